// glance info: what an environment map or a model holds, as text or JSON; and the JSON writing
// the commands share.
#include "commands.h"

#include "glance/core/error.h"
#include "glance/scene/scene.h"

#include <fmt/core.h>
#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <string_view>

namespace glance::cli {

std::string json_string(std::string_view raw) {
    // Through printable() first, so a name with escape sequences, C1 controls or bytes that are
    // not UTF-8 is valid JSON and harmless on a terminal.
    const std::string s = printable(raw);
    std::string out = "\"";
    for (const unsigned char ch : s) {
        if (ch == '"' || ch == '\\') {
            out += '\\';
            out += char(ch);
        } else if (ch < 0x20 || ch == 0x7f) {
            out += fmt::format("\\u{:04x}", ch);
        } else {
            out += char(ch);
        }
    }
    return out + "\"";
}

std::string json_number(double v, int digits, bool fixed) {
    if (!std::isfinite(v)) return "null";
    return fixed ? fmt::format("{:.{}f}", v, digits) : fmt::format("{:.{}g}", v, digits);
}

namespace {
std::string json_vec(glm::vec3 v) { return fmt::format("[{}, {}, {}]", json_number(v.x, 6), json_number(v.y, 6), json_number(v.z, 6)); }

// A model by its name (built-in or extension); anything else is read once as an image, so a
// FIFO or standard input is not opened twice.
bool is_model(const std::string& path) {
    if (is_builtin_model(path)) return true;
    const std::string ext = lower_extension(path);
    return ext == ".obj" || ext == ".gltf" || ext == ".glb";
}

// An EXR's channels by layer, in the order the file lists them: "" for the unprefixed (the
// beauty's R, G, B, A), otherwise the name before the last '.' (OpenEXR's layer naming).
std::vector<std::pair<std::string, std::vector<std::string>>> exr_layers(const std::string& path) {
    std::vector<std::pair<std::string, std::vector<std::string>>> layers;
    for (const std::string& channel : exr_channel_names(read_user_file(path), path)) {
        const std::size_t dot = channel.rfind('.');
        const std::string layer = dot == std::string::npos ? "" : channel.substr(0, dot);
        const std::string name = dot == std::string::npos ? channel : channel.substr(dot + 1);
        auto it = std::find_if(layers.begin(), layers.end(), [&](const auto& l) { return l.first == layer; });
        if (it == layers.end()) it = layers.insert(layers.end(), {layer, {}});
        it->second.push_back(name);
    }
    return layers;
}

// What the model file gives its surfaces (docs/MATERIALS.md): materials, textures, cameras.
template <class T, class Fn> std::string json_list(const std::vector<T>& items, Fn&& item) {
    if (items.empty()) return "[]";
    std::string out = "[";
    for (std::size_t i = 0; i < items.size(); ++i) out += (i ? ",\n    " : "\n    ") + item(items[i]);
    return out + "\n  ]";
}
std::string optional_json(const std::optional<float>& v) { return v ? json_number(*v, 6) : "null"; }

std::string materials_json(const Scene& scene) {
    return json_list(scene.materials, [](const SurfaceMaterial& m) {
        return fmt::format("{{\"name\": {}, \"format\": \"{}\", \"base_colour\": {}, \"opacity\": {}, \"alpha_cutoff\": {}, "
                           "\"specular\": {}, \"shininess\": {}, \"metallic\": {}, \"roughness\": {}, \"ior\": {}, \"texture\": {}}}",
                           json_string(m.name), m.gltf ? "gltf" : "obj", json_vec(m.base_colour), json_number(m.opacity, 6),
                           optional_json(m.alpha_cutoff), m.specular ? json_vec(*m.specular) : "null", optional_json(m.shininess),
                           json_number(m.metallic, 6), json_number(m.roughness, 6), optional_json(m.ior),
                           m.base_colour_texture >= 0 ? std::to_string(m.base_colour_texture) : "null");
    });
}
std::string textures_json(const Scene& scene) {
    return json_list(scene.textures, [](const SurfaceTexture& t) {
        return fmt::format("{{\"name\": {}, \"width\": {}, \"height\": {}, \"wrap_s\": \"{}\", \"wrap_t\": \"{}\", \"filter\": \"{}\"}}",
                           json_string(t.name), t.width, t.height, wrap_name(t.wrap_s), wrap_name(t.wrap_t),
                           t.nearest ? "nearest" : "linear");
    });
}
std::string cameras_json(const Scene& scene) {
    return json_list(scene.cameras, [](const SceneCamera& c) {
        return fmt::format("{{\"name\": {}, \"position\": {}, \"look_at\": {}, \"up\": {}, \"yfov_deg\": {}, \"aspect\": {}}}",
                           json_string(c.name), json_vec(c.camera.position), json_vec(c.camera.look_at), json_vec(c.camera.up),
                           json_number(c.camera.fov_deg, 6), optional_json(c.aspect));
    });
}
void print_surfaces(const Scene& scene) {
    for (std::size_t i = 0; i < scene.materials.size(); ++i) {
        const SurfaceMaterial& m = scene.materials[i];
        std::string line = fmt::format("  material {} '{}': base colour {}, opacity {:.4g}", i, printable(m.name),
                                       json_vec(m.base_colour), m.opacity);
        if (m.alpha_cutoff) line += fmt::format(" (cutoff {:.4g})", *m.alpha_cutoff);
        if (m.gltf) line += fmt::format(", metallic {:.4g}, roughness {:.4g}", m.metallic, m.roughness);
        if (m.specular) line += fmt::format(", specular {}", json_vec(*m.specular));
        if (m.shininess) line += fmt::format(", shininess {:.4g}", *m.shininess);
        if (m.ior) line += fmt::format(", ior {:.4g}", *m.ior);
        line += m.base_colour_texture >= 0 ? fmt::format(", texture {}", m.base_colour_texture) : std::string(", no texture");
        fmt::print("{}\n", line);
    }
    for (std::size_t i = 0; i < scene.textures.size(); ++i) {
        const SurfaceTexture& t = scene.textures[i];
        fmt::print("  texture {} '{}': {}x{}, wrap {}/{}, {}\n", i, printable(t.name), t.width, t.height, wrap_name(t.wrap_s),
                   wrap_name(t.wrap_t), t.nearest ? "nearest" : "linear");
    }
    for (std::size_t i = 0; i < scene.cameras.size(); ++i) {
        const SceneCamera& c = scene.cameras[i];
        fmt::print("  camera {} '{}': position {}, look-at {}, yfov {:.4g} degrees{}\n", i, printable(c.name),
                   json_vec(c.camera.position), json_vec(c.camera.look_at), c.camera.fov_deg,
                   c.aspect ? fmt::format(", aspect {:.4g}", *c.aspect) : std::string());
    }
    if (scene.report.skipped_cameras > 0)
        fmt::print("  skipped {} cameras (orthographic, or unusable)\n", scene.report.skipped_cameras);
}

void print_model_info(const Scene& scene, const std::string& path, bool json);

int info_command(const std::string& path, bool json) {
    std::optional<Environment> from_stdin;
    if (path == "-") { // told by its content: an image, or else a model
        const std::vector<unsigned char> bytes = read_user_file("-");
        if (!is_image_data(bytes)) {
            print_model_info(parse_model(bytes, "standard input"), path, json);
            return 0;
        }
        from_stdin.emplace(decode_image(bytes, "standard input"), 0.0f, "standard input");
    }
    if (!is_model(path)) {
        const Environment env = from_stdin ? std::move(*from_stdin) : load_environment(path);
        // A multi-layer EXR (glance render --aov): its layers too. Read again by name: a FIFO or
        // standard input, which cannot be, is not taken as EXR by its name.
        std::vector<std::pair<std::string, std::vector<std::string>>> layers;
        if (lower_extension(path) == ".exr") layers = exr_layers(path);
        std::string layers_json, layers_text;
        for (const auto& [layer, channels] : layers) {
            std::string list;
            for (const std::string& c : channels) list += (list.empty() ? "" : ", ") + json_string(c);
            layers_json += fmt::format("{}{{\"name\": {}, \"channels\": [{}]}}", layers_json.empty() ? "" : ", ", json_string(layer), list);
            std::string plain;
            for (const std::string& c : channels) plain += (plain.empty() ? "" : ",") + printable(c);
            layers_text += fmt::format("\n    {} ({})", layer.empty() ? "(beauty)" : printable(layer), plain);
        }
        const EnvStats& st = env.stats();
        const EnvLight& l = env.light();
        if (json) {
            fmt::print("{{\n  \"file\": {},\n  \"width\": {},\n  \"height\": {},\n  \"min_luminance\": {},\n"
                       "  \"max_luminance\": {},\n  \"dynamic_range_stops\": {},\n  \"sky_level\": {},\n"
                       "  \"brightest_direction\": {},\n  \"light\": {{\n    \"direction\": {},\n    \"colour\": {},\n"
                       "    \"irradiance\": {},\n    \"intensity\": {},\n    \"solid_angle_sr\": {}\n  }},\n"
                       "  \"replaced_texels\": {}{}\n}}\n",
                       json_string(path), env.image().width, env.image().height, json_number(st.min_luminance, 6),
                       json_number(st.max_luminance, 6), json_number(st.dynamic_range_stops, 4), json_number(st.sky_level, 6),
                       json_vec(l.direction), json_vec(l.direction), json_vec(l.colour()), json_vec(l.irradiance),
                       json_number(l.intensity(), 6), json_number(l.solid_angle, 6), st.replaced_texels,
                       layers.empty() ? std::string() : ",\n  \"layers\": [" + layers_json + "]");
        } else {
            fmt::print("{}: environment map {}x{}\n  luminance {:.4g} .. {:.4g} ({:.1f} stops), sky level {:.4g}\n"
                       "  light toward {} (solid angle {:.3g} sr)\n  light irradiance {} (colour {}, intensity {:.4g})\n",
                       printable(path), env.image().width, env.image().height, st.min_luminance, st.max_luminance,
                       st.dynamic_range_stops, st.sky_level, json_vec(l.direction), l.solid_angle,
                       json_vec(l.irradiance), json_vec(l.colour()), l.intensity());
            if (!layers.empty()) fmt::print("  layers:{}\n", layers_text);
        }
        return 0;
    }
    print_model_info(load_scene(path), path, json);
    return 0;
}

void print_model_info(const Scene& scene, const std::string& path, bool json) {
    std::size_t vertices = 0;
    for (const Mesh& m : scene.meshes) vertices += m.positions.size();
    const Bounds b = scene.bounds();
    if (json) {
        fmt::print("{{\n  \"file\": {},\n  \"meshes\": {},\n  \"spheres\": {},\n  \"triangles\": {},\n  \"vertices\": {},\n"
                   "  \"bounds_min\": {},\n  \"bounds_max\": {},\n  \"degenerate_triangles\": {},\n  \"repaired_normals\": {},\n"
                   "  \"materials\": {},\n  \"textures\": {},\n  \"cameras\": {},\n  \"skipped_cameras\": {}\n}}\n",
                   json_string(path), scene.meshes.size(), scene.spheres.size(), scene.triangle_count(), vertices, json_vec(b.lo),
                   json_vec(b.hi), scene.report.degenerate_triangles, scene.report.repaired_normals, materials_json(scene),
                   textures_json(scene), cameras_json(scene), scene.report.skipped_cameras);
    } else {
        fmt::print("{}: {} meshes, {} spheres, {} triangles, {} vertices\n  bounds {} .. {}\n  skipped {} degenerate triangles\n",
                   printable(path), scene.meshes.size(), scene.spheres.size(), scene.triangle_count(), vertices, json_vec(b.lo),
                   json_vec(b.hi), scene.report.degenerate_triangles);
        print_surfaces(scene);
    }
}

} // namespace

int do_info(const std::string& path, bool json) { return info_command(path, json); }

} // namespace glance::cli
