// A job file's TOML into a Job (glance/batch/job.h): the keys, each value's type, the axes.
#include "glance/batch/job.h"

#include "glance/core/error.h"
#include "glance/io/file_access.h"

#include <fmt/core.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>

namespace glance {

namespace {

// A table's entries in the order the file writes them (toml++ keeps them sorted by key).
std::vector<std::pair<std::string, const toml::node*>> in_file_order(const toml::table& table) {
    std::vector<std::pair<std::string, const toml::node*>> out;
    for (const auto& [key, node] : table) out.emplace_back(std::string(key.str()), &node);
    std::stable_sort(out.begin(), out.end(), [](const auto& a, const auto& b) {
        const toml::source_position pa = a.second->source().begin, pb = b.second->source().begin;
        return std::pair(pa.line, pa.column) < std::pair(pb.line, pb.column);
    });
    return out;
}

int line_of(const toml::node& node) { return int(node.source().begin.line); }

// Reads one job file: every error names the file and the line.
class Reader {
  public:
    explicit Reader(std::string name) : name_(std::move(name)) {}

    [[noreturn]] void fail(int line, const std::string& problem) const {
        throw Error(line > 0 ? fmt::format("{}:{}: {}", name_, line, problem) : fmt::format("{}: {}", name_, problem));
    }

    Job read(const toml::table& root) {
        Job job;
        job.file = name_;
        const toml::node *models = nullptr, *maps = nullptr, *looks = nullptr, *vary = nullptr, *cameras = nullptr;
        int model_line = 0, env_line = 0; // of the model and env keys, when given
        for (const auto& [key, node] : in_file_order(root)) {
            if (key == "models") models = node;
            else if (key == "maps") maps = node;
            else if (key == "looks") looks = node;
            else if (key == "vary") vary = node;
            else if (key == "cameras") cameras = node;
            else if (key == "output") {
                const std::string* text = node->as_string() ? &node->as_string()->get() : nullptr;
                if (!text) fail(line_of(*node), "output: give the output name pattern as a string");
                job.output = *text, job.output_line = line_of(*node);
            } else {
                job.settings.push_back(setting(key, *node));
                if (key == "model") model_line = job.settings.back().line;
                if (key == "env") env_line = job.settings.back().line;
            }
        }
        // The axes default to the job's own model and map (the options' defaults: the teapot, the sky).
        if (model_line && models) fail(model_line, "model: give model or models, not both");
        if (env_line && maps) fail(env_line, "env: give env or maps, not both");
        job.models = models ? axis(*models, "models", "model") : std::vector<AxisValue>{single(job.settings, "model", "teapot")};
        job.maps = maps ? axis(*maps, "maps", "env") : std::vector<AxisValue>{single(job.settings, "env", "default")};
        std::erase_if(job.settings, [](const JobSetting& s) { return s.option->key == "model" || s.option->key == "env"; });
        job.looks = looks_axis(looks, vary);
        job.cameras = cameras ? cameras_axis(*cameras) : std::vector<JobCamera>(1);
        if (!cameras) job.cameras[0].name = "camera";
        return job;
    }

  private:
    // A TOML value as the options table's front ends have values: numbers as double, arrays of
    // numbers or of strings, strings, booleans; then set_option's checks on the batch defaults.
    JobSetting setting(const std::string& key, const toml::node& node) const { return checked(key, value_of(key, node), line_of(node)); }

    JobSetting checked(const std::string& key, OptionValue value, int line) const {
        const OptionInfo* o = option(key, front::batch);
        if (!o) fail(line, fmt::format("'{}' is not a key of a job (docs/BATCH.md lists the keys)", printable(cut(key))));
        RenderJob scratch = default_job(front::batch);
        try {
            set_option(scratch, *o, value);
        } catch (const Error& e) {
            fail(line, message_for(e, front::batch, [](std::string_view k) { return std::string(k); }));
        }
        return {o, std::move(value), line};
    }

    OptionValue value_of(const std::string& key, const toml::node& node) const {
        if (const auto* v = node.as_integer()) return double(v->get());
        if (const auto* v = node.as_floating_point()) return v->get();
        if (const auto* v = node.as_boolean()) return v->get();
        if (const auto* v = node.as_string()) return v->get();
        if (const toml::array* a = node.as_array()) {
            if (a->empty()) return std::vector<std::string>{};
            if (a->is_homogeneous(toml::node_type::string)) {
                std::vector<std::string> words;
                for (const toml::node& n : *a) words.push_back(n.as_string()->get());
                return words;
            }
            std::vector<double> numbers;
            for (const toml::node& n : *a) {
                if (const auto* i = n.as_integer()) numbers.push_back(double(i->get()));
                else if (const auto* f = n.as_floating_point()) numbers.push_back(f->get());
                else fail(line_of(n), fmt::format("{}: give an array of numbers or of strings", key));
            }
            return numbers;
        }
        fail(line_of(node), fmt::format("{}: a TOML table, date or time is not a value of an option", key));
    }

    // A name in output paths and ids: letters, digits and - _ . + , = @ : only.
    static std::string clean(std::string_view name) {
        std::string out;
        for (const char c : name)
            out += std::isalnum(static_cast<unsigned char>(c)) || std::string_view("-_.+,=@:").find(c) != std::string_view::npos ? c : '_';
        return out;
    }
    void check_name(const std::string& name, int line, std::string_view axis) const {
        if (name.empty() || name != clean(name) || name.front() == '.')
            fail(line, fmt::format("{}: name '{}': use letters, digits and - _ . + , = @ : (not first a '.')", axis, printable(cut(name))));
    }
    template <class T>
    void check_unique(const std::vector<T>& values, std::string_view axis) const {
        for (std::size_t i = 0; i < values.size(); ++i)
            for (std::size_t j = 0; j < i; ++j)
                if (values[i].name == values[j].name)
                    fail(values[i].line, fmt::format("{}: the name '{}' is taken (line {}); give each a name", axis, values[i].name, values[j].line));
    }

    // The name of a model or map not named: a built-in's or "default" as it is, a file's stem.
    static std::string name_of(const std::string& path) {
        return clean(path == "default" || is_builtin_model(path) ? path : std::filesystem::path(path).stem().string());
    }

    // models or maps: strings (paths, built-in names) or tables {path, name, rotations, options...}.
    std::vector<AxisValue> axis(const toml::node& node, std::string_view axis_key, std::string_view option_key) const {
        const toml::array* list = node.as_array();
        if (!list || list->empty()) fail(line_of(node), fmt::format("{}: give an array of paths or of tables", axis_key));
        std::vector<AxisValue> out;
        for (const toml::node& entry : *list) {
            const int line = line_of(entry);
            std::string path, name;
            std::vector<JobSetting> settings;
            std::vector<double> rotations;
            const toml::node* rotations_node = nullptr;
            if (const auto* text = entry.as_string()) {
                path = text->get();
            } else if (const toml::table* table = entry.as_table()) {
                for (const auto& [key, value] : in_file_order(*table)) {
                    const std::string* text_value = value->as_string() ? &value->as_string()->get() : nullptr;
                    if (key == "path" || key == "name") {
                        if (!text_value) fail(line_of(*value), fmt::format("{}: {}: give a string", axis_key, key));
                        (key == "path" ? path : name) = *text_value;
                    } else if (key == "rotations" && option_key == "env") {
                        rotations_node = value;
                        const OptionValue v = value_of(key, *value);
                        const auto* numbers = std::get_if<std::vector<double>>(&v);
                        if (!numbers || numbers->empty()) fail(line_of(*value), "rotations: give an array of degrees");
                        rotations = *numbers;
                    } else {
                        settings.push_back(entry_setting(key, *value, axis_key));
                    }
                }
                if (path.empty()) fail(line, fmt::format("{}: give each a path", axis_key));
            } else {
                fail(line, fmt::format("{}: give a path or a table", axis_key));
            }
            const OptionInfo* o = option(option_key, front::batch);
            settings.insert(settings.begin(), JobSetting{o, path, line});
            if (name.empty()) name = name_of(path);
            check_name(name, line, axis_key);
            if (rotations.empty()) {
                out.push_back({name, std::move(settings), line});
                continue;
            }
            for (const double deg : rotations) {
                AxisValue v{fmt::format("{}-r{:g}", name, deg), settings, line};
                v.settings.push_back(checked("env_rotate", deg, line_of(*rotations_node)));
                out.push_back(std::move(v));
            }
        }
        check_unique(out, axis_key);
        return out;
    }

    AxisValue single(const std::vector<JobSetting>& settings, std::string_view key, std::string_view fallback) const {
        for (const JobSetting& s : settings)
            if (s.option->key == key) {
                AxisValue v{name_of(std::get<std::string>(s.value)), {s}, s.line};
                if (v.name.empty() || v.name.front() == '.') v.name = std::string(key); // "-", ".hidden.obj"
                return v;
            }
        return {std::string(fallback), {JobSetting{option(key, front::batch), std::string(fallback), 0}}, 0};
    }

    // An option in an axis entry: any of the table's but those the axes themselves give.
    JobSetting entry_setting(const std::string& key, const toml::node& value, std::string_view axis_key) const {
        if (key == "model" || key == "env" || key == "output")
            fail(line_of(value), fmt::format("{}: {}: {}", axis_key, key,
                                             key == "output" ? "the output name pattern is the job's, set once at the top"
                                                             : "models and maps are axes of their own"));
        return setting(key, value);
    }

    // [[looks]] (named sets of options) times the product of [vary]'s keys.
    std::vector<AxisValue> looks_axis(const toml::node* looks, const toml::node* vary) const {
        std::vector<AxisValue> base;
        if (looks) {
            const toml::array* list = looks->as_array();
            if (!list || list->empty() || !list->is_homogeneous(toml::node_type::table))
                fail(line_of(*looks), "looks: give [[looks]] tables, each a name and options");
            for (const toml::node& entry : *list) {
                AxisValue v{"", {}, line_of(entry)};
                for (const auto& [key, value] : in_file_order(*entry.as_table())) {
                    if (key == "name") {
                        if (!value->as_string()) fail(line_of(*value), "looks: name: give a string");
                        v.name = value->as_string()->get();
                    } else {
                        v.settings.push_back(entry_setting(key, *value, "looks"));
                    }
                }
                if (v.name.empty()) fail(v.line, "looks: give each look a name");
                check_name(v.name, v.line, "looks");
                base.push_back(std::move(v));
            }
        }
        std::vector<AxisValue> out = base.empty() ? std::vector<AxisValue>{AxisValue{"", {}, 0}} : base;
        if (vary) {
            const toml::table* table = vary->as_table();
            if (!table || table->empty()) fail(line_of(*vary), "vary: give a table of options, each an array of values");
            for (const auto& [key, node] : in_file_order(*table)) {
                const toml::array* values = node->as_array();
                if (!values || values->empty()) fail(line_of(*node), fmt::format("vary: {}: give an array of values", key));
                std::vector<AxisValue> next;
                for (const AxisValue& look : out)
                    for (const toml::node& value : *values) {
                        AxisValue v = look;
                        v.settings.push_back(entry_setting(key, value, "vary"));
                        if (!v.name.empty()) v.name += '-';
                        v.name += clean(value_name(v.settings.back().value));
                        v.line = v.line ? v.line : line_of(value);
                        next.push_back(std::move(v));
                    }
                out = std::move(next);
            }
        }
        if (out.size() == 1 && out[0].name.empty()) out[0].name = "default";
        check_unique(out, "looks");
        return out;
    }

    static std::string value_name(const OptionValue& v) {
        if (const auto* d = std::get_if<double>(&v)) return fmt::format("{:g}", *d);
        if (const auto* b = std::get_if<bool>(&v)) return *b ? "on" : "off";
        if (const auto* s = std::get_if<std::string>(&v)) return *s;
        std::string out;
        if (const auto* n = std::get_if<std::vector<double>>(&v))
            for (const double x : *n) out += fmt::format("{}{:g}", out.empty() ? "" : ",", x);
        if (const auto* w = std::get_if<std::vector<std::string>>(&v))
            for (const std::string& x : *w) {
                if (!out.empty()) out += ',';
                out += x;
            }
        return out;
    }

    // [[cameras]]: fixed (options), turntable = N or orbit = N, with their placement keys.
    std::vector<JobCamera> cameras_axis(const toml::node& node) const {
        const toml::array* list = node.as_array();
        if (!list || list->empty() || !list->is_homogeneous(toml::node_type::table))
            fail(line_of(node), "cameras: give [[cameras]] tables");
        std::vector<JobCamera> out;
        for (const toml::node& entry : *list) {
            JobCamera c;
            c.line = line_of(entry);
            bool placed_by_option = false;
            const toml::node* turntable_only = nullptr;
            const toml::node* orbit_only = nullptr;
            for (const auto& field : in_file_order(*entry.as_table())) {
                const std::string& key = field.first; // not a structured binding: lambdas capture it (clang 14)
                const toml::node* value = field.second;
                const int line = line_of(*value);
                const auto number = [&](double lo, double hi) {
                    const OptionValue v = value_of(key, *value);
                    const double* d = std::get_if<double>(&v);
                    if (!d || !(*d >= lo && *d <= hi)) fail(line, fmt::format("cameras: {}: give a number in [{:g}, {:g}]", key, lo, hi));
                    return *d;
                };
                if (key == "name") {
                    if (!value->as_string()) fail(line, "cameras: name: give a string");
                    c.name = value->as_string()->get();
                } else if (key == "turntable" || key == "orbit") {
                    if (c.path != CameraPath::Fixed) fail(line, "cameras: give turntable or orbit, not both");
                    const double n = number(1, 100000);
                    if (n != std::floor(n)) fail(line, fmt::format("cameras: {}: give a whole number of views", key));
                    c.path = key == "turntable" ? CameraPath::Turntable : CameraPath::Orbit;
                    c.views = int(n);
                } else if (key == "elevation" || key == "azimuth") {
                    turntable_only = value;
                    (key == "elevation" ? c.elevation_deg : c.azimuth_deg) = float(key == "elevation" ? number(-89, 89) : number(-360, 360));
                } else if (key == "hemisphere") {
                    if (!value->as_boolean()) fail(line, "cameras: hemisphere: give true or false");
                    orbit_only = value;
                    c.hemisphere = value->as_boolean()->get();
                } else if (key == "distance") {
                    c.distance = float(number(1e-6, 1e6));
                } else {
                    c.settings.push_back(entry_setting(key, *value, "cameras"));
                    placed_by_option |= key == "camera_pos" || key == "camera";
                }
            }
            if (turntable_only && c.path != CameraPath::Turntable) fail(line_of(*turntable_only), "cameras: elevation and azimuth are a turntable's");
            if (orbit_only && c.path != CameraPath::Orbit) fail(line_of(*orbit_only), "cameras: hemisphere is an orbit's");
            if (c.path == CameraPath::Fixed && c.distance) fail(c.line, "cameras: distance is a turntable's or an orbit's");
            if (c.path != CameraPath::Fixed && placed_by_option)
                fail(c.line, "cameras: a turntable or orbit places its own views: give distance and look_at, not camera_pos or camera");
            if (c.name.empty()) c.name = c.path == CameraPath::Turntable ? "turntable" : c.path == CameraPath::Orbit ? "orbit" : "camera";
            check_name(c.name, c.line, "cameras");
            out.push_back(std::move(c));
        }
        check_unique(out, "cameras");
        return out;
    }

    std::string name_;
};

} // namespace

Job parse_job(std::string_view text, const std::string& name) {
    toml::table root;
    try {
        root = toml::parse(text, name);
    } catch (const toml::parse_error& e) {
        throw Error(fmt::format("{}:{}: {}", name, e.source().begin.line, first_line(e.description())));
    }
    Job job = Reader(name).read(root);
    job_items(job); // the output names: the pattern's placeholders, one file per item
    return job;
}

Job read_job(const std::string& path) {
    const std::vector<unsigned char> bytes = read_user_file(path); // the one policy: what a user-named file may be
    return parse_job(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()), path);
}

} // namespace glance
