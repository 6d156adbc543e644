// A job's items (glance/batch/job.h): the product of its axes, each item's output names, its
// RenderJob and settings, the errors about them by the job file's lines, its parameters.
#include "glance/batch/job.h"

#include "glance/core/error.h"
#include "glance/image/image.h"

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <charconv>
#include <map>

namespace glance {

namespace {

// The settings of an item's levels, in the order they apply: the job's, its model's, map's,
// look's, camera's.
std::array<const std::vector<JobSetting>*, 5> levels(const Job& job, const JobItem& item) {
    return {&job.settings, &job.models[item.model].settings, &job.maps[item.map].settings, &job.looks[item.look].settings,
            &job.cameras[item.camera].settings};
}

const JobSetting* last_setting(const Job& job, const JobItem& item, std::string_view key) {
    const JobSetting* found = nullptr;
    for (const std::vector<JobSetting>* level : levels(job, item))
        for (const JobSetting& s : *level)
            if (s.option->key == key) found = &s;
    return found;
}

[[noreturn]] void pattern_error(const Job& job, const std::string& problem) {
    throw Error(fmt::format("{}:{}: output: {}", job.file, job.output_line, problem));
}

// The pattern with each {name} or {name:0N} replaced by the item's value.
std::string format_output(const Job& job, const JobItem& item) {
    const std::string& pattern = job.output;
    std::string out;
    for (std::size_t i = 0; i < pattern.size(); ++i) {
        if (pattern[i] != '{') {
            if (pattern[i] == '}') pattern_error(job, "a '}' without its '{': write names as {model}");
            out += pattern[i];
            continue;
        }
        const std::size_t close = pattern.find('}', i);
        if (close == std::string::npos) pattern_error(job, "a '{' without its '}'");
        const std::string_view field = std::string_view(pattern).substr(i + 1, close - i - 1);
        const std::string_view name = field.substr(0, field.find(':'));
        const std::string_view spec = field.find(':') == std::string_view::npos ? "" : field.substr(field.find(':') + 1);
        int width = 0;
        if (!spec.empty()) {
            const std::string_view digits = spec.front() == '0' ? spec.substr(1) : spec;
            const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), width);
            if (ec != std::errc() || end != digits.data() + digits.size() || width < 1 || width > 16)
                pattern_error(job, fmt::format("'{{{}}}': a width is written :04", field));
        }
        if (name == "frame" || name == "view") out += fmt::format("{:0{}}", name == "frame" ? item.frame : item.view, width);
        else if (name == "model") out += job.models[item.model].name;
        else if (name == "map") out += job.maps[item.map].name;
        else if (name == "look") out += job.looks[item.look].name;
        else if (name == "camera") out += job.cameras[item.camera].name;
        else pattern_error(job, fmt::format("'{{{}}}' is none of {{model}} {{map}} {{look}} {{camera}} {{frame}} {{view}}", field));
        i = close;
    }
    return out;
}

// An output path stays inside the output folder: relative, without "..", naming a file.
void check_output_path(const Job& job, const std::string& path) {
    if (path.empty() || path.front() == '/' || path.back() == '/') pattern_error(job, fmt::format("'{}' must be a relative file name", printable(path)));
    for (std::size_t at = 0; at <= path.size();) {
        const std::size_t slash = std::min(path.find('/', at), path.size());
        const std::string_view part = std::string_view(path).substr(at, slash - at);
        if (part == ".." || part == "." || part.empty()) pattern_error(job, fmt::format("'{}' must stay inside the output folder", printable(path)));
        at = slash + 1;
    }
    try {
        format_from_path(path);
    } catch (const Error& e) {
        pattern_error(job, e.what()); // names the path
    }
}

// An aov setting names at least one layer (set_option has checked the names).
bool writes_layers(const JobSetting* aov) {
    if (!aov) return false;
    if (const auto* text = std::get_if<std::string>(&aov->value)) return !text->empty();
    const auto* words = std::get_if<std::vector<std::string>>(&aov->value);
    return words && !words->empty();
}

bool is_surface_key(std::string_view key) { return key == "ior" || key == "f0" || key == "material"; }

nlohmann::ordered_json to_json(const OptionValue& v) {
    return std::visit([](const auto& x) { return nlohmann::ordered_json(x); }, v);
}

} // namespace

std::vector<JobItem> job_items(const Job& job) {
    std::vector<std::vector<JobView>> views;
    for (const JobCamera& c : job.cameras) views.push_back(camera_views(c));
    std::vector<JobItem> items;
    for (std::size_t m = 0; m < job.models.size(); ++m)
        for (std::size_t e = 0; e < job.maps.size(); ++e)
            for (std::size_t l = 0; l < job.looks.size(); ++l) {
                int frame = 0;
                for (std::size_t c = 0; c < job.cameras.size(); ++c)
                    for (int v = 0; v < int(views[c].size()); ++v, ++frame) {
                        JobItem item;
                        item.model = m, item.map = e, item.look = l, item.camera = c, item.view = v, item.frame = frame;
                        if (job.cameras[c].path != CameraPath::Fixed) item.placed = views[c][std::size_t(v)];
                        item.id = fmt::format("{}/{}/{}/{}/{:04}", job.models[m].name, job.maps[e].name, job.looks[l].name,
                                              job.cameras[c].name, v);
                        item.output = format_output(job, item);
                        check_output_path(job, item.output);
                        if (writes_layers(last_setting(job, item, "aov"))) {
                            const std::string stem = item.output.substr(0, item.output.rfind('.'));
                            item.layers_output = lower_extension(item.output) == ".exr" ? item.output : stem + ".exr";
                        }
                        items.push_back(std::move(item));
                    }
            }
    // One file per output: two items writing one file would each undo the other.
    std::map<std::string, const JobItem*> owner;
    for (const JobItem& item : items)
        for (const std::string* path : {&item.output, &item.layers_output}) {
            if (path->empty() || (path == &item.layers_output && *path == item.output)) continue;
            const auto [at, fresh] = owner.emplace(*path, &item);
            if (!fresh)
                pattern_error(job, fmt::format("'{}' names one file '{}' for {} and {}: add {{camera}}, {{view}} or {{frame}}", printable(job.output),
                                               printable(*path), at->second->id, item.id));
        }
    return items;
}

Error job_error(const Job& job, const JobItem& item, const Error& e) {
    const auto key = [](std::string_view k) { return std::string(k); };
    const std::string message = message_for(e, front::batch, key);
    // The line of the item's last setting of an option the error's fields name.
    int line = 0;
    spell_error(e, [&](std::string_view field) {
        if (const OptionInfo* o = option_for_field(field, front::batch))
            if (const JobSetting* s = last_setting(job, item, o->key); s && s->line > line) line = s->line;
        return std::string();
    });
    return Error(line > 0 ? fmt::format("{}:{}: {}", job.file, line, message) : message);
}

RenderJob item_job(const Job& job, const JobItem& item) {
    RenderJob render = default_job(front::batch);
    // One of ior, f0 and material: a later level's replaces an earlier level's (a look's material
    // over the job's ior); within one level complete_job refuses two.
    int level_index = 0, surface_level = -1;
    for (const std::vector<JobSetting>* level : levels(job, item)) {
        for (const JobSetting& s : *level) {
            const bool surface = is_surface_key(s.option->key);
            if (surface && surface_level >= 0 && surface_level < level_index) std::erase_if(render.given, is_surface_key);
            if (surface) surface_level = level_index;
            try {
                set_option(render, *s.option, s.value);
            } catch (const Error& e) {
                throw job_error(job, item, e);
            }
        }
        ++level_index;
    }
    render.output = item.output;
    render.write.comment = "glance batch " + item.id; // the same bytes whoever runs it, however
    try {
        complete_job(render);
    } catch (const Error& e) {
        throw job_error(job, item, e);
    }
    return render;
}

ValidSettings item_settings(const Job& job, const JobItem& item, const RenderJob& render) {
    try {
        return ValidSettings(render.settings);
    } catch (const Error& e) {
        throw job_error(job, item, e);
    }
}

std::string item_parameters(const Job& job, const JobItem& item) {
    nlohmann::ordered_json p;
    p["model"] = job.models[item.model].name;
    p["map"] = job.maps[item.map].name;
    p["look"] = job.looks[item.look].name;
    p["camera"] = job.cameras[item.camera].name;
    p["frame"] = item.frame;
    const JobCamera& c = job.cameras[item.camera];
    if (item.placed) {
        p["azimuth"] = item.placed->azimuth_deg;
        p["elevation"] = item.placed->elevation_deg;
        if (c.distance) p["distance"] = *c.distance;
    }
    // Each option the item's levels set, its last value, in the order first set; not those that
    // change how it runs but no pixel (threads, quiet).
    // A later level's surface (ior, f0 or material) replaces an earlier level's, as in item_job.
    nlohmann::ordered_json settings = nlohmann::ordered_json::object();
    for (const std::vector<JobSetting>* level : levels(job, item)) {
        const bool sets_surface = std::any_of(level->begin(), level->end(), [](const JobSetting& s) { return is_surface_key(s.option->key); });
        if (sets_surface)
            for (const std::string_view k : {"ior", "f0", "material"}) settings.erase(std::string(k));
        for (const JobSetting& s : *level)
            if (s.option->key != "threads" && s.option->key != "quiet") settings[std::string(s.option->key)] = to_json(s.value);
    }
    p["settings"] = settings;
    return p.dump();
}

} // namespace glance
