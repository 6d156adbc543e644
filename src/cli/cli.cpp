#include "glance/cli.h"

#include "glance/env.h"
#include "glance/error.h"
#include "glance/image.h"
#include "glance/scene.h"

#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <unistd.h>
#include <vector>

namespace glance::cli {

namespace {

struct RenderArgs {
    std::string model = "teapot";
    std::string env = "default";
    std::string env_range = "hdr";
    std::string env_rotate = "0";
    std::string output = "glance.png";
    std::string size = "800x800";
    std::string spp = "4";
    std::string fov = "40";
    std::optional<std::string> camera_pos, look_at;
    std::string up = "0,1,0";
    std::string blend = "schlick";
    std::optional<std::string> ior, f0;
    std::optional<std::string> diffuse, specular, shininess;
    bool shadows = false;
    std::string background = "env";
    std::string exposure = "0";
    std::optional<std::string> tonemap;
    std::string threads = "0";
    bool quiet = false;
};

void warn(bool quiet, const std::string& message) {
    if (!quiet) fmt::print(stderr, "glance: warning: {}\n", message);
}

// A one-line progress bar, redrawn in place; only on a terminal.
class Progress {
  public:
    explicit Progress(bool enabled) : enabled_(enabled && isatty(fileno(stderr))) {}
    void operator()(int done, int total) {
        if (!enabled_) return;
        const int percent = total > 0 ? done * 100 / total : 100;
        if (percent == last_) return;
        last_ = percent;
        const int filled = percent * 30 / 100;
        fmt::print(stderr, "\rrendering [{}{}] {:3d}%", std::string(filled, '#'), std::string(30 - filled, '.'), percent);
        if (done == total) fmt::print(stderr, "\n");
        std::fflush(stderr);
    }

  private:
    bool enabled_;
    int last_ = -1;
};

void add_render_options(CLI::App& cmd, RenderArgs& a) {
    cmd.add_option("model", a.model, "Model: .obj, .gltf, .glb, or built-in sphere|torus|teapot")->capture_default_str();
    cmd.add_option("--env", a.env, "Environment map (.hdr .exr .pfm .png .jpg) or 'default'")->capture_default_str();
    cmd.add_option("--env-range", a.env_range, "hdr (full range) or ldr (8-bit, the note's image c)")->capture_default_str();
    cmd.add_option("--env-rotate", a.env_rotate, "Turn the environment about +Y, degrees")->capture_default_str();
    cmd.add_option("-o,--output", a.output, "Output image: .png .exr .hdr .pfm")->capture_default_str();
    cmd.add_option("--size", a.size, "Image size WIDTHxHEIGHT")->capture_default_str();
    cmd.add_option("--spp", a.spp, "Stratified samples per pixel (1 = pixel centre)")->capture_default_str();
    cmd.add_option("--fov", a.fov, "Vertical field of view, degrees")->capture_default_str();
    cmd.add_option("--camera-pos", a.camera_pos, "Camera position x,y,z (default: on +Z, framing the model)");
    cmd.add_option("--look-at", a.look_at, "Point the camera looks at x,y,z (default: the model's centre)");
    cmd.add_option("--up", a.up, "Camera up vector x,y,z")->capture_default_str();
    cmd.add_option("--blend", a.blend, "constant:K | exact | cook-torrance | schlick | schlick:F90")->capture_default_str();
    cmd.add_option("--ior", a.ior, "Relative index of refraction eta (default 1.5)");
    cmd.add_option("--f0", a.f0, "Reflectance at normal incidence, instead of --ior");
    cmd.add_option("--diffuse", a.diffuse, "Blinn-Phong kd r,g,b (default 0.3,0.05,0.035)");
    cmd.add_option("--specular", a.specular, "Blinn-Phong ks r,g,b (default 0.5,0.5,0.5)");
    cmd.add_option("--shininess", a.shininess, "Blinn-Phong exponent (default 80)");
    cmd.add_flag("--shadows", a.shadows, "Cast a shadow ray toward the light");
    cmd.add_option("--background", a.background, "env | r,g,b | transparent")->capture_default_str();
    cmd.add_option("--exposure", a.exposure, "Exposure in stops (all formats)")->capture_default_str();
    cmd.add_option("--tonemap", a.tonemap, "PNG tone map: none | reinhard | aces (default aces)");
    cmd.add_option("--threads", a.threads, "Worker threads (0 = all cores)")->capture_default_str();
    cmd.add_flag("-q,--quiet", a.quiet, "No progress or warnings on stderr");
}

int do_render(const RenderArgs& a) {
    RenderSettings s;
    std::tie(s.width, s.height) = parse_size(a.size, "--size");
    s.spp = parse_int(a.spp, "--spp", 1, 4096);
    s.blend = parse_blend(a.blend);
    if (a.ior) s.material.ior = parse_number(*a.ior, "--ior");
    if (a.f0) s.material.f0 = parse_number(*a.f0, "--f0");
    if (a.ior && a.f0) throw Error("--ior and --f0: give one or the other");
    if (a.diffuse) s.material.diffuse = parse_vec3(*a.diffuse, "--diffuse");
    if (a.specular) s.material.specular = parse_vec3(*a.specular, "--specular");
    if (a.shininess) s.material.shininess = parse_number(*a.shininess, "--shininess");
    s.shadows = a.shadows;
    s.background = parse_background(a.background);
    s.threads = parse_int(a.threads, "--threads", 0, 1024);
    const float fov = parse_number(a.fov, "--fov");
    const EnvRange range = parse_env_range(a.env_range);
    const float rotate = parse_number(a.env_rotate, "--env-rotate");
    WriteOptions out;
    out.exposure = parse_number(a.exposure, "--exposure");
    if (a.tonemap) out.tone_map = parse_tone_map(*a.tonemap);
    const std::optional<glm::vec3> cam_pos = a.camera_pos ? std::optional(parse_vec3(*a.camera_pos, "--camera-pos")) : std::nullopt;
    const std::optional<glm::vec3> look_at = a.look_at ? std::optional(parse_vec3(*a.look_at, "--look-at")) : std::nullopt;
    const glm::vec3 up = parse_vec3(a.up, "--up");
    s.camera.fov_deg = fov;
    s.camera.up = up;
    validate(s); // everything but the camera's placement, before any file is read
    check_writable(a.output);

    const Scene scene = load_scene(a.model);
    if (scene.report.degenerate_triangles > 0)
        warn(a.quiet, fmt::format("{}: skipped {} degenerate triangles", a.model, scene.report.degenerate_triangles));
    if (scene.report.repaired_normals > 0)
        warn(a.quiet, fmt::format("{}: recomputed {} unusable normals", a.model, scene.report.repaired_normals));
    const Environment env = load_environment(a.env, range, rotate);
    if (env.stats().replaced_texels > 0)
        warn(a.quiet, fmt::format("{}: replaced {} NaN, infinite or negative values with 0", a.env, env.stats().replaced_texels));

    s.camera = frame_bounds(scene.bounds(), fov, float(s.width) / float(s.height));
    s.camera.up = up;
    if (cam_pos) s.camera.position = *cam_pos;
    if (look_at) s.camera.look_at = *look_at;
    Progress progress(!a.quiet);
    s.progress = [&progress](int done, int total) { progress(done, total); };
    const Image img = render(scene, env, s);
    write_image(a.output, img, out);
    return 0;
}

std::string json_vec(glm::vec3 v) { return fmt::format("[{:.6g}, {:.6g}, {:.6g}]", v.x, v.y, v.z); }

bool looks_like_image(const std::string& path) {
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (!f) return false;
    unsigned char m[4] = {0, 0, 0, 0};
    const std::size_t n = std::fread(m, 1, 4, f);
    std::fclose(f);
    return n >= 2 && ((m[0] == '#' && m[1] == '?') || (m[0] == 0x76 && m[1] == 0x2f) || (m[0] == 'P' && (m[1] == 'F' || m[1] == 'f')) ||
                      (m[0] == 0x89 && m[1] == 'P') || (m[0] == 0xff && m[1] == 0xd8));
}

int do_info(const std::string& path, bool json) {
    if (path == "default" || looks_like_image(path)) {
        const Environment env = load_environment(path);
        const EnvStats& st = env.stats();
        const EnvLight& l = env.light();
        if (json) {
            fmt::print("{{\n  \"file\": \"{}\",\n  \"width\": {},\n  \"height\": {},\n  \"min_luminance\": {:.6g},\n"
                       "  \"max_luminance\": {:.6g},\n  \"dynamic_range_stops\": {:.4g},\n  \"sky_level\": {:.6g},\n"
                       "  \"brightest_direction\": {},\n  \"light\": {{\n    \"direction\": {},\n    \"colour\": {},\n"
                       "    \"irradiance\": {},\n    \"intensity\": {:.6g},\n    \"solid_angle_sr\": {:.6g}\n  }},\n"
                       "  \"replaced_texels\": {}\n}}\n",
                       path, env.image().width, env.image().height, st.min_luminance, st.max_luminance,
                       st.dynamic_range_stops, st.sky_level, json_vec(l.direction), json_vec(l.direction),
                       json_vec(l.colour()), json_vec(l.irradiance), l.intensity(), l.solid_angle, st.replaced_texels);
        } else {
            fmt::print("{}: environment map {}x{}\n  luminance {:.4g} .. {:.4g} ({:.1f} stops), sky level {:.4g}\n"
                       "  light toward {} (solid angle {:.3g} sr)\n  light irradiance {} (colour {}, intensity {:.4g})\n",
                       path, env.image().width, env.image().height, st.min_luminance, st.max_luminance,
                       st.dynamic_range_stops, st.sky_level, json_vec(l.direction), l.solid_angle,
                       json_vec(l.irradiance), json_vec(l.colour()), l.intensity());
        }
        return 0;
    }
    const Scene scene = load_scene(path);
    std::size_t vertices = 0;
    for (const Mesh& m : scene.meshes) vertices += m.positions.size();
    const Bounds b = scene.bounds();
    if (json) {
        fmt::print("{{\n  \"file\": \"{}\",\n  \"meshes\": {},\n  \"spheres\": {},\n  \"triangles\": {},\n  \"vertices\": {},\n"
                   "  \"bounds_min\": {},\n  \"bounds_max\": {},\n  \"degenerate_triangles\": {},\n  \"repaired_normals\": {}\n}}\n",
                   path, scene.meshes.size(), scene.spheres.size(), scene.triangle_count(), vertices, json_vec(b.lo),
                   json_vec(b.hi), scene.report.degenerate_triangles, scene.report.repaired_normals);
    } else {
        fmt::print("{}: {} meshes, {} spheres, {} triangles, {} vertices\n  bounds {} .. {}\n  skipped {} degenerate triangles\n",
                   path, scene.meshes.size(), scene.spheres.size(), scene.triangle_count(), vertices, json_vec(b.lo),
                   json_vec(b.hi), scene.report.degenerate_triangles);
    }
    return 0;
}

} // namespace

int run(int argc, char** argv) {
    CLI::App app{"glance: Fresnel-modulated environment reflections (after Olano 2010)", "glance"};
    app.set_version_flag("--version", GLANCE_VERSION);
    app.require_subcommand(0, 1);
    RenderArgs ra;
    CLI::App* render_cmd = app.add_subcommand("render", "Render a model under an environment map (the default command)");
    add_render_options(*render_cmd, ra);
    std::string info_path;
    bool info_json = false;
    CLI::App* info_cmd = app.add_subcommand("info", "Describe an environment map or a model");
    info_cmd->add_option("file", info_path, "Environment map, model file, or built-in name")->required();
    info_cmd->add_flag("--json", info_json, "Machine-readable output");

    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        fmt::print(stderr, "glance: error: {} (see glance --help)\n", e.what());
        return 2;
    }
    install_interrupt_cleanup();
    try {
        if (*info_cmd) return do_info(info_path, info_json);
        return do_render(ra); // "glance" alone renders the defaults
    } catch (const Error& e) {
        fmt::print(stderr, "glance: error: {}\n", e.what());
    } catch (const std::bad_alloc&) {
        fmt::print(stderr, "glance: error: out of memory\n");
    } catch (const std::exception& e) {
        fmt::print(stderr, "glance: error: {}\n", e.what());
    }
    return 1;
}

} // namespace glance::cli
