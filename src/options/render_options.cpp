// The options table of render, compare, view, the Python module and job files (glance/options/options.h),
// and what a value of each does to a RenderJob.
#include "glance/options/options.h"

#include "glance/core/error.h"
#include "glance/fresnel/fresnel.h"
#include "glance/fresnel/fresnel_model.h"
#include "glance/image/image.h"
#include "glance/fresnel/materials.h"
#include "glance/scene/scene.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace glance {

namespace {

namespace f = front;
constexpr unsigned kEvery = f::program | f::python | f::batch;

// What set_option hands a setter, of the row's type (checked there).
float real(const OptionValue& v) { return float(std::get<double>(v)); }
int whole(const OptionValue& v) { return int(std::get<double>(v)); }
glm::vec3 vec3(const OptionValue& v) {
    const std::vector<double>& n = std::get<std::vector<double>>(v);
    return {float(n[0]), float(n[1]), float(n[2])};
}
const std::string& text(const OptionValue& v) { return std::get<std::string>(v); }
bool flag(const OptionValue& v) { return std::get<bool>(v); }

std::vector<std::string_view> tone_map_words() {
    std::vector<std::string_view> words;
    for (const ToneMapInfo& t : tone_maps()) words.push_back(t.name);
    return words;
}

std::string layer_names() {
    std::string out;
    for (const LayerInfo& l : layer_table()) out += (out.empty() ? "" : ", ") + std::string(l.name);
    return out;
}

// The rows name only the members they set; the others keep OptionInfo's defaults (GCC 12 warns for
// every member a designated initializer leaves out).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
std::vector<OptionInfo> make_table() {
    using T = OptionType;
    std::vector<OptionInfo> t;
    const auto add = [&t](OptionInfo o) { t.push_back(std::move(o)); };

    add({.key = "model", .form = "MODEL", .default_text = "teapot",
         .help = "Model: .obj, .gltf, .glb, built-in " + builtin_model_names("|") + ", or - (standard input)",
         .fronts = f::program | f::batch, .set = [](RenderJob& j, const OptionValue& v) { j.model = text(v); },
         .positional = true});
    add({.key = "env", .form = "FILE|default", .default_text = "default",
         .help = "Environment map (.hdr .exr .pfm .png .jpg), 'default', or - (standard input)",
         .fronts = f::program | f::batch, .set = [](RenderJob& j, const OptionValue& v) { j.env = text(v); }});
    add({.key = "env_range", .form = "hdr|ldr", .default_text = "hdr", .help = "hdr (full range) or ldr (8-bit, the note's image c)",
         .fronts = f::render | f::view | f::batch, .choices = {"hdr", "ldr"},
         .set = [](RenderJob& j, const OptionValue& v) { j.range = parse_env_range(text(v)); }});
    add({.key = "env_rotate", .type = T::Number, .form = "DEG", .unit = "degrees", .default_text = "0",
         .help = "Turn the environment about +Y, degrees", .fronts = f::program | f::batch, .fields = {"env rotation"},
         .set = [](RenderJob& j, const OptionValue& v) { j.env_rotate = real(v); }});
    add({.key = "output", .form = "FILE", .default_text = "glance.png",
         .help = "Output image: .png .exr .hdr .pfm, or - (PNG to standard output)", .fronts = f::render | f::batch,
         .set = [](RenderJob& j, const OptionValue& v) { j.output = text(v); }, .short_flag = 'o'});
    add({.key = "output", .form = "FILE", .default_text = "compare.png", .help = "Output sheet (.png)", .fronts = f::compare,
         .set = [](RenderJob& j, const OptionValue& v) { j.output = text(v); }, .short_flag = 'o'});

    const auto set_size = [](RenderJob& j, const OptionValue& v) {
        const std::vector<double>& n = std::get<std::vector<double>>(v);
        j.settings.film.width = int(n[0]), j.settings.film.height = int(n[1]);
    };
    add({.key = "size", .type = T::Size, .form = "WxH", .default_text = "800x800", .help = "Image size WIDTHxHEIGHT",
         .fronts = f::render | f::python | f::batch, .fields = {"size"}, .set = set_size});
    add({.key = "size", .type = T::Size, .form = "WxH", .default_text = "400x400", .help = "Size of each panel WIDTHxHEIGHT",
         .fronts = f::compare, .fields = {"size"}, .set = set_size});
    add({.key = "size", .type = T::Size, .form = "WxH", .default_text = "800x800",
         .help = "Initial framebuffer size WIDTHxHEIGHT, in pixels at any screen scale", .fronts = f::view, .fields = {"size"},
         .set = set_size});

    const auto set_spp = [](RenderJob& j, const OptionValue& v) { j.settings.film.spp = whole(v); };
    add({.key = "spp", .type = T::Int, .form = "N", .min = 1, .max = kMaxSpp, .default_text = "4",
         .help = "Stratified samples per pixel (1 = pixel centre)", .fronts = kEvery & ~f::view, .fields = {"spp"},
         .set = set_spp});
    add({.key = "spp", .type = T::Int, .form = "N", .min = 1, .max = kMaxSpp, .default_text = "4",
         .help = "Stratified samples per pixel, one added per frame while the view is still", .fronts = f::view,
         .fields = {"spp"}, .set = set_spp});
    add({.key = "fov", .type = T::Number, .form = "DEG", .unit = "degrees", .min = kMinFovDeg, .max = kMaxFovDeg,
         .default_text = "40", .help = "Vertical field of view, degrees, in " + range_text(kMinFovDeg, kMaxFovDeg),
         .fronts = kEvery, .fields = {"fov"}, .set = [](RenderJob& j, const OptionValue& v) { j.settings.camera.fov_deg = real(v); }});
    add({.key = "camera", .form = "NAME|INDEX|auto",
         .help = "Which of the model file's cameras: NAME, INDEX (from 0) or auto (glance's framing); default: the file's "
                 "first camera when no other camera option is given",
         .fronts = kEvery, .fields = {"camera"}, .set = [](RenderJob& j, const OptionValue& v) { j.camera = text(v); }});
    add({.key = "camera_pos", .type = T::Vec3, .form = "X,Y,Z",
         .help = "Camera position x,y,z (default: on +Z, framing the model); within 1e5 model radii of its centre",
         .fronts = kEvery, .fields = {"camera position"},
         .set = [](RenderJob& j, const OptionValue& v) { j.camera_pos = vec3(v); }});
    add({.key = "look_at", .type = T::Vec3, .form = "X,Y,Z",
         .help = "Point the camera looks at x,y,z (default: the model's centre); same range", .fronts = kEvery,
         .fields = {"look-at"}, .set = [](RenderJob& j, const OptionValue& v) { j.look_at = vec3(v); }});
    add({.key = "up", .type = T::Vec3, .form = "X,Y,Z", .default_text = "0,1,0", .help = "Camera up vector x,y,z",
         .fronts = kEvery, .fields = {"up"}, .set = [](RenderJob& j, const OptionValue& v) { j.settings.camera.up = vec3(v); }});
    add({.key = "blend", .form = "MODEL", .default_text = "schlick", .help = "Fresnel model of the blend factor F:\n" + model_help(),
         .fronts = kEvery & ~f::compare, .fields = {"fresnel"},
         .set = [](RenderJob& j, const OptionValue& v) { j.settings.look.fresnel = parse_fresnel_model(text(v)); }});

    add({.key = "ior", .type = T::Number, .form = "ETA", .min = fresnel::kMinEta, .max = fresnel::kMaxEta, .default_text = "1.5",
         .help = "Relative index of refraction eta in " + range_text(fresnel::kMinEta, fresnel::kMaxEta), .fronts = kEvery,
         .fields = {"ior"}, .set = [](RenderJob& j, const OptionValue& v) { j.settings.look.material.surface = DielectricIndex{real(v)}; }});
    add({.key = "f0", .type = T::Number, .form = "F0", .min = 0, .max = fresnel::kMaxF0,
         .help = "Reflectance at normal incidence in " + f0_range_text() + ", instead of {ior}", .fronts = kEvery, .fields = {"f0"},
         .set = [](RenderJob& j, const OptionValue& v) { j.settings.look.material.surface = DielectricF0{real(v)}; }});
    add({.key = "material", .form = "NAME", .help = "Named material, instead of {ior}: " + material_names(),
         .fronts = kEvery, .fields = {"material", "conductor eta", "conductor k"},
         .set = [](RenderJob& j, const OptionValue& v) { apply_named_material(j.settings.look.material, text(v)); }});
    add({.key = "diffuse", .type = T::Vec3, .form = "R,G,B", .min = 0, .max = 1, .default_text = "0.3,0.05,0.035",
         .help = "Blinn-Phong kd r,g,b, each in [0, 1]. This and the other look options, when given, replace the model "
                 "file's own values on every mesh (docs/MATERIALS.md)",
         .fronts = kEvery, .fields = {"diffuse"},
         .set = [](RenderJob& j, const OptionValue& v) { j.settings.look.material.diffuse = vec3(v); }});
    add({.key = "specular", .type = T::Vec3, .form = "R,G,B", .min = 0, .max = 1, .default_text = "0.5,0.5,0.5",
         .help = "Blinn-Phong ks r,g,b, each in [0, 1]", .fronts = kEvery, .fields = {"specular"},
         .set = [](RenderJob& j, const OptionValue& v) { j.settings.look.material.specular = vec3(v); }});
    add({.key = "shininess", .type = T::Number, .form = "S", .min = 0, .max = kMaxShininess, .default_text = "80",
         .help = "Blinn-Phong exponent in [0, 1e6]", .fronts = kEvery, .fields = {"shininess"},
         .set = [](RenderJob& j, const OptionValue& v) { j.settings.look.material.shininess = real(v); }});
    add({.key = "polarizer", .type = T::Number, .form = "DEG", .unit = "degrees", .min = -kMaxPolarizerDeg, .max = kMaxPolarizerDeg,
         .help = "An ideal linear polarizing filter in front of the lens, its axis DEG from the image's horizontal, "
                 "counter-clockwise; needs {blend} exact (or a conductor)",
         .fronts = kEvery & ~f::compare, // compare's filters are panels: --panels polarizer:DEG
         .fields = {"polarizer"}, .set = [](RenderJob& j, const OptionValue& v) { j.settings.look.polarizer_deg = real(v); }});
    const auto set_shadows = [](RenderJob& j, const OptionValue& v) { j.settings.look.shadows = flag(v); };
    add({.key = "shadows", .type = T::Flag, .help = "Cast a shadow ray toward the light", .fronts = kEvery & ~f::view,
         .set = set_shadows});
    add({.key = "shadows", .type = T::Flag, .help = "Shadows toward the light (a shadow map)", .fronts = f::view, .set = set_shadows});
    add({.key = "background", .form = "env|R,G,B|transparent", .max = kMaxBackground, .default_text = "env",
         .help = "env | r,g,b (each in [0, 1e6]) | transparent", .fronts = kEvery, .fields = {"background"},
         .set = [](RenderJob& j, const OptionValue& v) {
             if (const auto* rgb = std::get_if<std::vector<double>>(&v)) {
                 if (rgb->size() != 3) throw Error("background", "give env, transparent or three numbers r,g,b");
                 j.settings.film.background = {Background::Kind::Colour, vec3(v)};
             } else {
                 j.settings.film.background = parse_background(text(v));
             }
         }});
    add({.key = "exposure", .type = T::Number, .form = "STOPS", .unit = "stops", .min = kMinExposure, .max = kMaxExposure,
         .default_text = "0", .help = "Exposure in stops, in [-64, 64] (all formats)", .fronts = f::program | f::batch,
         .fields = {"exposure"}, .set = [](RenderJob& j, const OptionValue& v) { j.write.exposure = real(v); }});
    static const std::string tone_map_form = tone_map_names("|");
    add({.key = "tonemap", .form = tone_map_form, .default_text = "aces", .help = "PNG tone map: " + tone_map_names(" | "),
         .fronts = f::program | f::batch, .fields = {"tone map"}, .choices = tone_map_words(),
         .set = [](RenderJob& j, const OptionValue& v) { j.write.tone_map = parse_tone_map(text(v)); }});
    add({.key = "threads", .type = T::Int, .form = "N", .min = 0, .max = kMaxThreads, .default_text = "0",
         .help = "Worker threads (0 = all cores)", .fronts = kEvery & ~f::view, .fields = {"threads"},
         .set = [](RenderJob& j, const OptionValue& v) { j.settings.runtime.threads = whole(v); }});
    add({.key = "max_side", .type = T::Int, .form = "N", .min = 1, .max = 1 << 20, .default_text = "32768",
         .help = "Refuse images (inputs and output) wider or taller than this", .fronts = kEvery,
         .set = [](RenderJob& j, const OptionValue& v) { j.settings.film.limits.max_side = whole(v); }});
    add({.key = "max_pixels", .type = T::Int, .form = "N", .min = 1, .max = std::numeric_limits<int>::max(),
         .default_text = "268435456", .help = "Refuse images (inputs and output) with more pixels than this", .fronts = kEvery,
         .set = [](RenderJob& j, const OptionValue& v) { j.settings.film.limits.max_pixels = whole(v); }});
    add({.key = "max_file_mib", .type = T::Int, .form = "MIB", .unit = "MiB", .min = 1, .max = 1 << 20, .default_text = "1024",
         .help = "Refuse input files (the model, the map, a glTF's buffers) larger than this, MiB", .fronts = f::program | f::batch,
         .set = [](RenderJob& j, const OptionValue& v) { j.read.max_file_bytes = std::uint64_t(whole(v)) << 20; }});
    add({.key = "quiet", .type = T::Flag, .help = "No progress or warnings on stderr", .fronts = f::program | f::batch,
         .set = [](RenderJob& j, const OptionValue& v) { j.quiet = flag(v); }, .short_flag = 'q'});
    add({.key = "timings", .type = T::Flag, .help = "With {frames}: print the frame times on stderr (JSON)", .fronts = f::view,
         .set = [](RenderJob& j, const OptionValue& v) { j.timings = flag(v); }});
    add({.key = "timings", .type = T::Flag, .help = "Print the wall time of each stage on stderr (JSON)", .fronts = f::render,
         .set = [](RenderJob& j, const OptionValue& v) { j.timings = flag(v); }});
    add({.key = "trace_only", .type = T::Flag, .help = "Trace the primary and shadow rays only, write nothing (benchmarks)",
         .fronts = f::render, .set = [](RenderJob& j, const OptionValue& v) { j.settings.runtime.trace_only = flag(v); }});
    add({.key = "aov", .type = T::List, .form = "LAYER,...",
         .help = "Layers written beside the beauty as named layers of the .exr output: " + layer_names(),
         .fronts = f::render | f::batch, .fields = {"aov"}, .set = [](RenderJob& j, const OptionValue& v) {
             std::vector<Layer>& layers = j.settings.film.layers;
             layers.clear();
             for (const std::string& name : std::get<std::vector<std::string>>(v)) layers.push_back(parse_layer(name));
             if (layers.empty()) throw Error("aov", "give at least one layer: " + layer_names());
         }});
    add({.key = "backend", .form = "cpu|gl", .default_text = "cpu", .help = "cpu (Embree) or gl (OpenGL 3.3, headless through EGL)",
         .fronts = f::render | f::python | f::batch, .fields = {"backend"}, .choices = {"cpu", "gl"},
         .set = [](RenderJob& j, const OptionValue& v) { j.backend = text(v) == "gl" ? Backend::Gl : Backend::Cpu; }});
    return t;
}
#pragma GCC diagnostic pop

std::string shown(const OptionValue& v) {
    if (const double* d = std::get_if<double>(&v)) return fmt::format("{:g}", *d);
    if (const std::string* s = std::get_if<std::string>(&v)) return "'" + cut(*s) + "'";
    return "the value";
}

// A number the option's type takes: finite, within float (the library's values are floats), and
// for an Int whole and in its range.
void check_number(const OptionInfo& o, double v, const std::string& as_given) {
    const std::string field(o.key);
    if (!std::isfinite(v)) throw Error(field, as_given + " must be finite");
    if (std::abs(v) > double(std::numeric_limits<float>::max())) throw Error(field, as_given + " is out of range");
    if (o.type == OptionType::Int || o.type == OptionType::Size) {
        if (v != std::floor(v)) throw Error(field, as_given + " is not a whole number");
        const double lo = o.type == OptionType::Size ? 1.0 : o.min, hi = o.type == OptionType::Size ? double(1 << 30) : o.max;
        if (v < lo || v > hi) throw Error(field, fmt::format("{} must be between {:.0f} and {:.0f}", as_given, lo, hi));
    }
}

} // namespace

std::span<const OptionInfo> render_options() {
    static const std::vector<OptionInfo> table = make_table();
    return table;
}

const OptionInfo* option(std::string_view key, unsigned fr) {
    for (const OptionInfo& o : render_options())
        if (o.key == key && (o.fronts & fr)) return &o;
    return nullptr;
}

const OptionInfo* option_for_field(std::string_view field, unsigned fr) {
    for (const OptionInfo& o : render_options()) {
        if (!(o.fronts & fr)) continue;
        if (o.key == field || std::find(o.fields.begin(), o.fields.end(), field) != o.fields.end()) return &o;
    }
    return nullptr;
}

OptionValue parse_option_text(const OptionInfo& o, std::string_view t) {
    const std::string field(o.key);
    switch (o.type) {
    case OptionType::Flag:
        if (t == "true") return true;
        if (t == "false") return false;
        throw Error(field, "'" + cut(t) + "' is not true or false");
    case OptionType::Int: return double(parse_int(t, field, int(o.min), int(o.max)));
    case OptionType::Number: return double(parse_float(t, field));
    case OptionType::Vec3: {
        const glm::vec3 v = parse_vec3(t, field);
        return std::vector<double>{v.x, v.y, v.z};
    }
    case OptionType::Size: {
        const auto [w, h] = parse_size(t, field);
        return std::vector<double>{double(w), double(h)};
    }
    case OptionType::Text: return std::string(t);
    case OptionType::List: return split_list(t);
    }
    return std::string(t);
}

void set_option(RenderJob& job, const OptionInfo& o, const OptionValue& value) {
    const std::string field(o.key);
    // Text for an option of another type is what a user typed: the grammar reads it.
    if (const std::string* s = std::get_if<std::string>(&value); s && o.type != OptionType::Text) {
        set_option(job, o, parse_option_text(o, *s));
        return;
    }
    switch (o.type) {
    case OptionType::Flag:
        if (!std::holds_alternative<bool>(value)) throw Error(field, "true or false");
        break;
    case OptionType::Int:
    case OptionType::Number:
        if (!std::holds_alternative<double>(value)) throw Error(field, "give a number");
        check_number(o, std::get<double>(value), shown(value));
        break;
    case OptionType::Vec3:
    case OptionType::Size: {
        const auto* n = std::get_if<std::vector<double>>(&value);
        const std::size_t count = o.type == OptionType::Vec3 ? 3 : 2;
        if (!n || n->size() != count)
            throw Error(field, o.type == OptionType::Vec3 ? "give three numbers x,y,z" : "give two whole numbers, width and height");
        for (const double v : *n) check_number(o, v, fmt::format("{:g}", v));
        break;
    }
    case OptionType::Text:
        // background also takes three numbers (Python's (r, g, b)); its setter reads either.
        if (!std::holds_alternative<std::string>(value) && !(o.key == "background" && std::holds_alternative<std::vector<double>>(value)))
            throw Error(field, "give a word or a path");
        if (const std::string* s = std::get_if<std::string>(&value); s && !o.choices.empty() &&
                                                                      std::find(o.choices.begin(), o.choices.end(), *s) == o.choices.end()) {
            std::string words;
            for (const std::string_view c : o.choices) words += (words.empty() ? "" : ", ") + std::string(c);
            throw Error(field, "'" + printable(cut(*s)) + "' is not one of " + words);
        }
        break;
    case OptionType::List:
        if (!std::holds_alternative<std::vector<std::string>>(value)) throw Error(field, "give a list of words");
        break;
    }
    o.set(job, value);
    if (!job.was_given(o.key)) job.given.push_back(o.key);
}

RenderJob default_job(unsigned fr) {
    RenderJob job;
    for (const OptionInfo& o : render_options())
        if ((o.fronts & fr) && !o.default_text.empty()) o.set(job, parse_option_text(o, o.default_text));
    return job;
}

void complete_job(RenderJob& job) {
    if (job.model == "-" && job.env == "-") throw Error("model and env", "only one of them can be read from standard input");
    const bool ior = job.was_given("ior"), f0 = job.was_given("f0"), material = job.was_given("material");
    if (int(ior) + int(f0) + int(material) > 1) throw Error("ior, f0 and material", "give only one of them");
    if (!(job.write.exposure >= kMinExposure && job.write.exposure <= kMaxExposure))
        throw Error("exposure", fmt::format("{:g} is outside [{:g}, {:g}] stops", job.write.exposure, kMinExposure, kMaxExposure));
    RenderSettings& s = job.settings;
    s.look.overrides = {job.was_given("diffuse"), job.was_given("specular"), job.was_given("shininess"), ior || f0 || material};
    // The camera is placed once the model is loaded (place_camera); until then a stand-in of the
    // user's position and look-at, or one the up vector allows, so that ValidSettings checks the
    // up vector against the view the user will have and not against a placeholder's.
    if (job.camera_pos && job.look_at) {
        s.camera.position = *job.camera_pos;
        s.camera.look_at = *job.look_at;
    } else {
        s.camera.position = s.camera.look_at + framing_direction(s.camera.up);
    }
}

std::string range_text(double lo, double hi) { return fmt::format("[{:g}, {:g}]", lo, hi); }
std::string f0_range_text() { return fmt::format("[0, {:.3f}]", fresnel::kMaxF0 - 0.0005); }

std::string spell_help(std::string_view help, std::string (*spell)(std::string_view key)) {
    std::string out;
    for (std::size_t i = 0; i < help.size(); ++i) {
        const std::size_t close = help[i] == '{' ? help.find('}', i) : std::string_view::npos;
        if (close == std::string_view::npos) {
            out += help[i];
            continue;
        }
        out += spell(help.substr(i + 1, close - i - 1));
        i = close;
    }
    return out;
}

std::string spell_error(const Error& e, const std::function<std::string(std::string_view field)>& word) {
    const std::string& field = e.field();
    if (field.empty()) return e.what();
    // "a", "a and b", "a, b and c": each name spelled, the separators kept.
    std::string out;
    for (std::size_t at = 0;;) {
        std::size_t next = field.size(), skip = 0;
        for (const std::string_view sep : {std::string_view(", "), std::string_view(" and ")})
            if (const std::size_t p = field.find(sep, at); p != std::string::npos && p < next) next = p, skip = sep.size();
        const std::string name = field.substr(at, next - at), spelled = word(name);
        out += spelled.empty() ? name : spelled;
        if (skip == 0) break;
        out += field.substr(next, skip);
        at = next + skip;
    }
    return out + ": " + e.problem();
}

std::string message_for(const Error& e, unsigned fr, std::string (*spell)(std::string_view key)) {
    return spell_error(e, [fr, spell](std::string_view field) {
        const OptionInfo* o = option_for_field(field, fr);
        return o ? spell(o->key) : std::string();
    });
}

} // namespace glance
