// glance render, glance compare and glance info.
#include "commands.h"

#include "glance/canvas.h"
#include "glance/error.h"
#include "glance/fresnel.h"
#include "glance/gl.h"
#include "glance/materials.h"
#include "glance/note_panels.h"

#include <fmt/core.h>
#include <glm/glm.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <malloc.h>
#include <filesystem>
#include <limits>
#include <sstream>
#include <exception>
#include <optional>
#include <string_view>
#include <unistd.h>

#include <tbb/task_arena.h>
#include <tbb/task_group.h>

namespace glance::cli {

void warn(bool quiet, const std::string& message) {
    if (!quiet) fmt::print(stderr, "glance: warning: {}\n", printable(message));
}

void add_render_options(CLI::App& cmd, RenderArgs& a, OptionSet set) {
    const bool blend_and_range = set != OptionSet::Compare, image = set == OptionSet::Render;
    cmd.add_option("model", a.model, "Model: .obj, .gltf, .glb, built-in sphere|torus|teapot, or - (standard input)")
        ->capture_default_str();
    cmd.add_option("--env", a.env, "Environment map (.hdr .exr .pfm .png .jpg), 'default', or - (standard input)")->capture_default_str();
    if (blend_and_range)
        cmd.add_option("--env-range", a.env_range, "hdr (full range) or ldr (8-bit, the note's image c)")->capture_default_str();
    cmd.add_option("--env-rotate", a.env_rotate, "Turn the environment about +Y, degrees")->capture_default_str();
    if (set != OptionSet::View)
        cmd.add_option("-o,--output", a.output, image ? "Output image: .png .exr .hdr .pfm, or - (PNG to standard output)" : "Output sheet (.png)")
            ->capture_default_str();
    cmd.add_option("--size", a.size,
                   set == OptionSet::Render    ? "Image size WIDTHxHEIGHT"
                   : set == OptionSet::Compare ? "Size of each panel WIDTHxHEIGHT"
                                               : "Initial framebuffer size WIDTHxHEIGHT, in pixels at any screen scale")
        ->capture_default_str()
        ->each([&a](const std::string&) { a.size_given = true; });
    cmd.add_option("--spp", a.spp,
                   set == OptionSet::View ? "Stratified samples per pixel, one added per frame while the view is still"
                                          : "Stratified samples per pixel (1 = pixel centre)")
        ->capture_default_str();
    cmd.add_option("--fov", a.fov, "Vertical field of view, degrees, in [0.01, 179]")
        ->capture_default_str()
        ->each([&a](const std::string&) { a.fov_given = true; });
    cmd.add_option("--camera", a.camera,
                   "Which of the model file's cameras: NAME, INDEX (from 0) or auto (glance's framing); default: the "
                   "file's first camera when no other camera flag is given");
    cmd.add_option("--camera-pos", a.camera_pos,
                   "Camera position x,y,z (default: on +Z, framing the model); within 1e5 model radii of its centre");
    cmd.add_option("--look-at", a.look_at, "Point the camera looks at x,y,z (default: the model's centre); same range");
    cmd.add_option("--up", a.up, "Camera up vector x,y,z")->capture_default_str()->each([&a](const std::string&) { a.up_given = true; });
    if (blend_and_range)
        cmd.add_option("--blend", a.blend, "Fresnel model of the blend factor F:\n" + model_help())->capture_default_str();
    cmd.add_option("--ior", a.ior, "Relative index of refraction eta in " + eta_range() + " (default 1.5)");
    cmd.add_option("--f0", a.f0, "Reflectance at normal incidence in " + f0_range() + ", instead of --ior");
    cmd.add_option("--material", a.material, "Named material, instead of --ior (see glance fresnel --help)");
    cmd.add_option("--diffuse", a.diffuse,
                   "Blinn-Phong kd r,g,b, each in [0, 1] (default 0.3,0.05,0.035). This and the other look flags, when "
                   "given, replace the model file's own values on every mesh (docs/MATERIALS.md)");
    cmd.add_option("--specular", a.specular, "Blinn-Phong ks r,g,b, each in [0, 1] (default 0.5,0.5,0.5)");
    cmd.add_option("--shininess", a.shininess, "Blinn-Phong exponent in [0, 1e6] (default 80)");
    if (set != OptionSet::Compare) // compare's filters are panels: --panels polarizer:DEG
        cmd.add_option("--polarizer", a.polarizer,
                   "An ideal linear polarizing filter in front of the lens, its axis DEG from the image's horizontal, "
                   "counter-clockwise; needs --blend exact (or a conductor)");
    cmd.add_flag("--shadows", a.shadows, set == OptionSet::View ? "Shadows toward the light (a shadow map)" : "Cast a shadow ray toward the light");
    cmd.add_option("--background", a.background, "env | r,g,b (each in [0, 1e6]) | transparent")->capture_default_str();
    cmd.add_option("--exposure", a.exposure, "Exposure in stops, in [-64, 64] (all formats)")->capture_default_str();
    cmd.add_option("--tonemap", a.tonemap, "PNG tone map: none | reinhard | aces (default aces)");
    if (set != OptionSet::View) cmd.add_option("--threads", a.threads, "Worker threads (0 = all cores)")->capture_default_str();
    cmd.add_option("--max-side", a.max_side, "Refuse images (inputs and output) wider or taller than this")->capture_default_str();
    cmd.add_option("--max-pixels", a.max_pixels, "Refuse images (inputs and output) with more pixels than this")->capture_default_str();
    cmd.add_option("--max-file-mib", a.max_file_mib, "Refuse input files (the model, the map, a glTF's buffers) larger than this, MiB")
        ->capture_default_str();
    cmd.add_flag("-q,--quiet", a.quiet, "No progress or warnings on stderr");
    if (set == OptionSet::View)
        cmd.add_flag("--timings", a.timings, "With --frames: print the frame times on stderr (JSON)");
    if (image) {
        cmd.add_flag("--timings", a.timings, "Print the wall time of each stage on stderr (JSON)");
        cmd.add_flag("--trace-only", a.trace_only, "Trace the primary and shadow rays only, write nothing (benchmarks)");
        cmd.add_option("--aov", a.aov, "Layers written beside the beauty as named layers of the .exr output: " + layer_names())
            ->expected(1);
        cmd.add_option("--backend", a.backend, "cpu (Embree) or gl (OpenGL 3.3, headless through EGL)")
            ->check(CLI::IsMember({"cpu", "gl"}))
            ->capture_default_str();
    }
}

RenderJob parse_render_args(const RenderArgs& a) {
    if (a.model == "-" && a.env == "-") throw Error("the model and --env: only one of them can be read from standard input");
    RenderJob job;
    RenderSettings& s = job.settings;
    std::tie(s.film.width, s.film.height) = parse_size(a.size, "--size");
    s.film.spp = parse_int(a.spp, "--spp", 1, 4096);
    s.film.background = parse_background(a.background);
    s.film.limits.max_side = parse_int(a.max_side, "--max-side", 1, 1 << 20);
    s.film.limits.max_pixels = parse_int(a.max_pixels, "--max-pixels", 1, std::numeric_limits<int>::max());
    s.look.fresnel = parse_fresnel_model(a.blend);
    if (int(a.ior.has_value()) + int(a.f0.has_value()) + int(a.material.has_value()) > 1)
        throw Error("--ior, --f0 and --material: give only one of them");
    Material& m = s.look.material;
    if (a.ior) m.ior = parse_number(*a.ior, "--ior");
    if (a.f0) m.f0 = parse_number(*a.f0, "--f0");
    if (a.material) apply_named_material(m, *a.material);
    if (a.diffuse) m.diffuse = parse_vec3(*a.diffuse, "--diffuse");
    if (a.specular) m.specular = parse_vec3(*a.specular, "--specular");
    if (a.shininess) m.shininess = parse_number(*a.shininess, "--shininess");
    s.look.overrides = {a.diffuse.has_value(), a.specular.has_value(), a.shininess.has_value(),
                        a.ior.has_value() || a.f0.has_value() || a.material.has_value()};
    s.look.shadows = a.shadows;
    s.runtime.threads = parse_int(a.threads, "--threads", 0, 1024);
    s.runtime.trace_only = a.trace_only;
    job.read.max_file_bytes = std::uint64_t(parse_int(a.max_file_mib, "--max-file-mib", 1, 1 << 20)) << 20;
    s.camera.fov_deg = parse_number(a.fov, "--fov");
    s.camera.up = parse_vec3(a.up, "--up");
    // The camera is placed once the model is loaded (place_camera); until then a stand-in of
    // the user's position and look-at, or one the up vector allows, so that ValidSettings checks
    // the up vector against the view the user will have and not against a placeholder's.
    if (a.camera_pos && a.look_at) {
        s.camera.position = parse_vec3(*a.camera_pos, "--camera-pos");
        s.camera.look_at = parse_vec3(*a.look_at, "--look-at");
    } else {
        s.camera.position = s.camera.look_at + framing_direction(s.camera.up);
    }
    job.range = parse_env_range(a.env_range);
    job.env_rotate = parse_number(a.env_rotate, "--env-rotate");
    job.output.exposure = parse_number(a.exposure, "--exposure");
    if (!(job.output.exposure >= kMinExposure && job.output.exposure <= kMaxExposure))
        throw Error(fmt::format("--exposure: {:g} is outside [{:g}, {:g}] stops", job.output.exposure, kMinExposure, kMaxExposure));
    if (a.tonemap) job.output.tone_map = parse_tone_map(*a.tonemap);
    job.output.comment = a.command_line;
    if (a.polarizer) s.look.polarizer_deg = parse_number(*a.polarizer, "--polarizer");
    if (a.aov) {
        for (const std::string& name : split_list(*a.aov)) s.film.layers.push_back(parse_layer(name));
        if (s.film.layers.empty()) throw Error("--aov: give at least one layer: " + layer_names());
    }
    if (a.camera_pos) job.camera_pos = parse_vec3(*a.camera_pos, "--camera-pos");
    if (a.look_at) job.look_at = parse_vec3(*a.look_at, "--look-at");
    job.camera = a.camera;
    job.size_given = a.size_given, job.fov_given = a.fov_given, job.up_given = a.up_given;
    return job;
}

namespace {
// The file's camera that --camera names (or the first, when it was not given and no other camera
// flag was), or none: glance frames the scene.
const SceneCamera* file_camera(const RenderJob& job, const Scene& scene) {
    const bool flags = job.camera_pos || job.look_at || job.fov_given || job.up_given;
    if (!job.camera) return flags || scene.cameras.empty() ? nullptr : &scene.cameras.front();
    const std::string& want = *job.camera;
    if (want == "auto") return nullptr;
    for (const SceneCamera& c : scene.cameras)
        if (c.name == want) return &c;
    const bool digits = !want.empty() && want.size() < 10 && std::all_of(want.begin(), want.end(), [](char ch) { return ch >= '0' && ch <= '9'; });
    if (digits && std::size_t(std::stoul(want)) < scene.cameras.size()) return &scene.cameras[std::stoul(want)];
    std::string names;
    for (std::size_t i = 0; i < scene.cameras.size() && i < 20; ++i) names += fmt::format("{}{} '{}'", i ? ", " : "", i, printable(scene.cameras[i].name));
    throw Error(fmt::format("--camera: the model has no camera '{}' ({})", printable(want),
                            scene.cameras.empty() ? std::string("it has none; auto frames it") : "it has: " + names + ", or auto"));
}
} // namespace

std::string place_camera(ValidSettings& settings, const RenderJob& job, const Scene& scene) {
    std::string warning;
    if (const SceneCamera* file = file_camera(job, scene)) {
        Camera cam = file->camera;
        if (job.camera_pos) cam.position = *job.camera_pos;
        if (job.look_at) cam.look_at = *job.look_at;
        if (job.fov_given) cam.fov_deg = settings.get().camera.fov_deg;
        if (job.up_given) cam.up = settings.get().camera.up;
        bool placed = true;
        try {
            check_camera_placement(cam, scene.bounds());
        } catch (const Error& e) {
            // Chosen by name, the camera's problem is the user's to hear; taken by default, a
            // camera that cannot see the model costs nothing: glance frames it instead.
            if (job.camera) throw Error(fmt::format("--camera: the file's camera '{}': {}", printable(file->name), e.problem()));
            placed = false;
        }
        if (placed && file->aspect && !job.size_given) {
            // The file's aspect ratio at the width asked for (the default's, 800).
            const int w = settings.get().film.width;
            const double h = std::round(double(w) / double(*file->aspect));
            std::string problem;
            if (!(h >= 1.0 && h <= double(1 << 20))) {
                problem = "makes no image";
            } else {
                try {
                    settings.set_film_size(w, int(h)); // checked first: a refused size changes nothing
                } catch (const Error& e) {
                    problem = fmt::format("makes a {}x{:.0f} image: {}", w, h, e.problem().empty() ? e.what() : e.problem());
                }
            }
            if (!problem.empty()) {
                const std::string what = fmt::format("the file's camera '{}': its aspect ratio {:g} {}", printable(file->name),
                                                     *file->aspect, problem);
                if (job.camera) throw Error("--camera: " + what);
                warning = what + "; glance frames the model instead"; // a default that cannot make an image is skipped
                placed = false;
            }
        }
        if (placed) {
            settings.set_camera(cam);
            return warning;
        }
    }
    const Film& film = settings.get().film;
    Camera cam = settings.get().camera;
    const Camera framed = frame_bounds(scene.bounds(), cam.fov_deg, float(film.width) / float(film.height), cam.up);
    cam.position = job.camera_pos.value_or(framed.position);
    cam.look_at = job.look_at.value_or(framed.look_at);
    try {
        check_camera_placement(cam, scene.bounds());
    } catch (const Error& e) {
        // The framing camera is glance's choice, not a flag the user gave: say so.
        const bool framed_position = e.field() == "camera position" && !job.camera_pos;
        const bool framed_look_at = e.field() == "look-at" && !job.look_at;
        if (framed_position || framed_look_at)
            throw Error(std::string(framed_position ? "the camera framing the model" : "the model's centre, where the camera looks,") + ": " +
                        e.problem());
        throw;
    }
    settings.set_camera(cam);
    return warning;
}

void report_loading(const RenderArgs& a, const Scene& scene, const Environment& env) {
    if (scene.report.degenerate_triangles > 0)
        warn(a.quiet, fmt::format("{}: skipped {} degenerate triangles", a.model, scene.report.degenerate_triangles));
    if (scene.report.repaired_normals > 0)
        warn(a.quiet, fmt::format("{}: recomputed {} unusable normals", a.model, scene.report.repaired_normals));
    if (scene.report.skipped_cameras > 0)
        warn(a.quiet, fmt::format("{}: skipped {} cameras (orthographic, or unusable: glance info lists the rest)", a.model,
                                  scene.report.skipped_cameras));
    if (env.stats().replaced_texels > 0)
        warn(a.quiet, fmt::format("{}: replaced {} NaN, infinite, negative or out-of-range values", a.env,
                                  env.stats().replaced_texels));
}

namespace {
// Wall-clock stage times for --timings.
class Stopwatch {
  public:
    double lap() {
        const auto now = std::chrono::steady_clock::now();
        const double s = std::chrono::duration<double>(now - last_).count();
        last_ = now;
        return s;
    }
    /// From the start to the last lap: the sum of the laps.
    double total() const { return std::chrono::duration<double>(last_ - start_).count(); }

  private:
    std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now(), last_ = start_;
};

/// The model (with its BVH for the CPU backend) and the map, loaded side by side in the run's
/// arena (--threads): they are independent, and each is mostly one thread's work (parsing the
/// model's text; decoding the map, searching its light, projecting its SH) while the BVH build,
/// which is parallel, overlaps the map's tail. Errors come out in the serial order, the model's
/// first, whichever failed first. Not movable: accel refers to scene.
struct Inputs {
    std::optional<Scene> scene;
    std::optional<SceneAccel> accel;
    std::optional<Environment> env;
    double model_s = 0, bvh_s = 0, env_s = 0; ///< each stage's own wall time

    Inputs(const RenderArgs& a, const RenderJob& job, EnvRange range, bool build_bvh) {
        const int threads = job.settings.runtime.threads; // checked by ValidSettings before
        std::exception_ptr model_error, env_error;
        tbb::task_arena arena(threads > 0 ? threads : tbb::task_arena::automatic);
        arena.execute([&] {
            tbb::task_group group;
            group.run([&] {
                try {
                    Stopwatch clock;
                    env.emplace(load_environment(a.env, range, job.env_rotate, job.settings.film.limits, job.read));
                    env_s = clock.lap();
                } catch (...) {
                    env_error = std::current_exception();
                }
            });
            try {
                Stopwatch clock;
                scene.emplace(load_scene(a.model, job.read, job.settings.film.limits)); // textures: --max-side/--max-pixels
                model_s = clock.lap();
                if (build_bvh) {
                    accel.emplace(*scene, threads);
                    bvh_s = clock.lap();
                }
            } catch (...) {
                model_error = std::current_exception();
            }
            group.wait();
        });
        if (model_error) std::rethrow_exception(model_error);
        if (env_error) std::rethrow_exception(env_error);
        // The loaders' scratch (the model's text, the parser's arrays, the map's file) is freed
        // but partly kept by malloc in the middle of its heap; handed back, the render's image
        // takes its place instead of adding to it (the bunny's peak: 43 MiB without, 39 with).
        malloc_trim(0);
    }
    void release() {
        accel.reset();
        env.reset();
        scene.reset();
    }
    Inputs(const Inputs&) = delete;
    Inputs& operator=(const Inputs&) = delete;
};

// -o -: the whole encoded image at once, after the render, so a failed render writes nothing.
void write_stdout(const std::vector<unsigned char>& bytes) {
    if (std::fwrite(bytes.data(), 1, bytes.size(), stdout) != bytes.size() || std::fflush(stdout) != 0)
        throw Error("-o -: writing standard output failed");
}
} // namespace

ImageFormat check_output_image(const std::string& path, const RenderArgs& a, const RenderJob& job) {
    const ImageFormat format = format_from_path(path);
    if (format == ImageFormat::Pfm && job.settings.film.background.kind == Background::Kind::Transparent)
        throw Error(path + ": PFM has no alpha channel; write .exr or .png for --background transparent");
    if (!job.settings.film.layers.empty() && format != ImageFormat::Exr)
        throw Error(path + ": --aov writes named layers, which only .exr can hold");
    check_writable(path);
    check_not_an_input(path, {a.model, a.env});
    return format;
}

void check_not_a_model_file(const std::string& output, const Scene& scene) { check_not_an_input(output, scene.files); }

std::string layer_names() {
    std::string out;
    for (const LayerInfo& l : layer_table()) out += (out.empty() ? "" : ", ") + std::string(l.name);
    return out;
}

int do_render(const RenderArgs& a) {
    Stopwatch clock;
    std::vector<std::pair<const char*, double>> stages;
    const bool gl = a.backend == "gl";
    if (gl && a.trace_only) throw Error("--trace-only: the gl backend traces no rays; use --backend cpu");
    if (gl && a.aov) throw Error("--aov: the gl backend renders the beauty only; use --backend cpu");
    const RenderJob job = parse_render_args(a);
    ValidSettings settings(job.settings); // every setting but the camera's placement, before any file is read
    const bool to_stdout = a.output == "-";
    if (to_stdout && !a.trace_only && isatty(STDOUT_FILENO))
        throw Error("-o -: standard output is a terminal; pipe or redirect it (the image is binary PNG)");
    if (to_stdout && a.aov)
        throw Error("-o -: standard output carries a PNG, which has no layers; write --aov to a .exr file");
    if (to_stdout && !a.trace_only) check_not_an_input("-", {a.model, a.env});
    const ImageFormat format = to_stdout      ? ImageFormat::Png
                               : a.trace_only ? format_from_path(a.output)
                                              : check_output_image(a.output, a, job);
    stages.emplace_back("setup", clock.lap());
    Inputs in(a, job, job.range, !gl);
    const double loading = clock.lap(); // the three stages below overlap: their sum can exceed it, and the total counts this
    stages.emplace_back("load_model", in.model_s);
    stages.emplace_back("load_env", in.env_s);
    if (!gl) stages.emplace_back("bvh", in.bvh_s);
    const Scene& scene = *in.scene;
    const Environment& env = *in.env;
    report_loading(a, scene, env);
    if (!a.trace_only) check_not_a_model_file(a.output, scene); // the files it named are known only now
    if (const std::string w = place_camera(settings, job, scene); !w.empty()) warn(a.quiet, a.model + ": " + w);
    Progress progress(!a.quiet);
    settings.set_progress([&progress](int done, int total) { progress(done, total); });
    const std::vector<Layer>& layers = job.settings.film.layers;
    RenderedLayers out = gl ? RenderedLayers{render_gl(scene, env, settings), {}} : render_layers(*in.accel, env, settings);
    in.release(); // before encoding: the peak holds the image and its encoding, not the inputs too
    stages.emplace_back(a.trace_only ? "trace" : "render", clock.lap());
    if (!a.trace_only) {
        std::vector<ImageLayer> named;
        for (std::size_t i = 0; i < layers.size(); ++i) {
            const LayerInfo& l = layer_info(layers[i]);
            named.push_back({std::string(l.name), std::string(l.channels), &out.layers[i],
                             layers[i] == Layer::Mirror || layers[i] == Layer::BlinnPhong});
        }
        const std::vector<unsigned char> bytes =
            layers.empty() ? encode_image(format, out.beauty, job.output) : encode_exr_layers(out.beauty, named, job.output);
        stages.emplace_back("encode", clock.lap());
        if (to_stdout) write_stdout(bytes);
        else write_file(a.output, bytes);
        stages.emplace_back("write", clock.lap());
    }
    if (a.timings) {
        std::string line = "{";
        for (const auto& [name, s] : stages) line += fmt::format("\"{}\": {}, ", name, json_number(s, 6, true));
        line += fmt::format("\"loading\": {}, ", json_number(loading, 6, true));
        fmt::print(stderr, "timings: {}\"total\": {}, \"megapixels\": {}}}\n", line, json_number(clock.total(), 6, true),
                   json_number(double(job.settings.film.width) * job.settings.film.height / 1e6, 6, true));
    }
    return 0;
}

// ---- compare: the note's four panels, and optional extras, on one labelled sheet -----------

namespace {

struct Panel {
    std::string label;
    FresnelChoice fresnel;
    bool ldr = false;
    Aov aov = Aov::Shaded;
    std::optional<float> polarizer = std::nullopt;
};

// Viridis (van der Walt & Smith, matplotlib 2015), five stops: a perceptually even false colour.
glm::vec3 false_colour(float t) {
    constexpr glm::vec3 stops[5] = {{0.267f, 0.005f, 0.329f}, {0.229f, 0.322f, 0.546f}, {0.128f, 0.567f, 0.551f},
                                    {0.369f, 0.789f, 0.383f}, {0.993f, 0.906f, 0.144f}};
    t = (t > 0.0f ? std::min(t, 1.0f) : 0.0f) * 4.0f; // NaN to 0 before the index conversion
    const int i = std::min(int(t), 3);
    return glm::mix(stops[i], stops[i + 1], t - float(i));
}

// The note's four panels (glance/note_panels.h), then the extras: any Fresnel model of the registry, F itself
// (fresnel-aov) or |Schlick − exact| (diff).
std::vector<Panel> panels_for(const std::string& extra, const Material& m, bool extra_only) {
    const FresnelChoice schlick{FresnelModel::Schlick};
    std::vector<Panel> p;
    if (!extra_only)
        for (const NotePanel& n : note_panels(m)) p.push_back({n.label, n.fresnel, n.range == EnvRange::Ldr});
    for (const std::string& name : split_model_list(extra)) {
        if (name == "fresnel-aov") p.push_back({"F (Schlick) as an image", schlick, false, Aov::Fresnel});
        else if (name == "diff") p.push_back({"|Schlick - exact| x 10", schlick, false, Aov::SchlickError});
        else if (name.starts_with("polarizer:")) {
            const float deg = parse_number(name.substr(10), "--panels " + name);
            p.push_back({fmt::format("polarizer {:g} deg, exact, HDR", deg), {FresnelModel::Exact}, false, Aov::Shaded, deg});
        } else {
            const FresnelChoice c = parse_fresnel_model(name);
            const std::string param = c.given ? " " + to_string(c).substr(model_info(c.model).name.size() + 1) : "";
            p.push_back({std::string(model_info(c.model).label) + param + ", HDR", c});
        }
    }
    return p;
}

} // namespace

int do_compare(const RenderArgs& a, const std::string& extra, bool panels_only) {
    const RenderJob job = parse_render_args(a);
    if (format_from_path(a.output) != ImageFormat::Png) throw Error(a.output + ": the comparison sheet is written as .png");
    const std::vector<Panel> panels = panels_for(extra, job.settings.look.material, panels_only);
    if (panels.empty()) throw Error("--panels-only: give the panels with --panels");
    std::vector<ValidSettings> settings;
    for (const Panel& p : panels) { // each panel's settings checked once, before any file is read
        RenderSettings s = job.settings;
        s.look.fresnel = p.fresnel;
        s.look.aov = p.aov;
        if (p.polarizer) s.look.polarizer_deg = p.polarizer;
        settings.emplace_back(std::move(s));
    }
    check_writable(a.output);
    check_not_an_input(a.output, {a.model, a.env});
    const Inputs in(a, job, EnvRange::Hdr, true);
    const Scene& scene = *in.scene;
    check_not_a_model_file(a.output, scene);
    const Environment& hdr = *in.env;
    const SceneAccel& accel = *in.accel;
    const Environment ldr = hdr.to_ldr();
    report_loading(a, scene, hdr);

    std::string camera_warning;
    for (ValidSettings& panel : settings) camera_warning = place_camera(panel, job, scene); // a file camera may set the panels' height
    if (!camera_warning.empty()) warn(a.quiet, a.model + ": " + camera_warning);
    const int pw = settings.front().get().film.width, ph = settings.front().get().film.height, label_h = std::max(20, ph / 16);
    const int n = int(panels.size()), cols = n <= 4 ? std::min(n, 2) : 3, rows = (n + cols - 1) / cols;
    const std::int64_t sheet_w = std::int64_t(cols) * pw, sheet_h = std::int64_t(rows) * (ph + label_h);
    if (const std::string problem = image_size_problem(sheet_w, sheet_h, job.settings.film.limits); !problem.empty())
        throw Error("--size (the whole sheet): " + problem);
    Image sheet(cols * pw, rows * (ph + label_h), 3);
    RasterCanvas canvas(sheet);
    Progress progress(!a.quiet);
    const float scale = std::exp2(job.output.exposure);
    for (int i = 0; i < n; ++i) {
        settings[i].set_progress([&progress, i, n](int done, int total) { progress(i * total + done, n * total); });
        const Image img = render(accel, panels[i].ldr ? ldr : hdr, settings[i]);
        const int ox = (i % cols) * pw, oy = (i / cols) * (ph + label_h);
        for (int y = 0; y < ph; ++y)
            for (int x = 0; x < pw; ++x) {
                const float* src = img.at(x, y);
                float* dst = sheet.at(ox + x, oy + y);
                glm::vec3 c;
                if (panels[i].aov == Aov::Fresnel) c = glm::clamp(glm::vec3(src[0], src[1], src[2]), 0.0f, 1.0f);
                else if (panels[i].aov == Aov::SchlickError) c = false_colour(10.0f * std::max({src[0], src[1], src[2]}));
                else
                    for (int k = 0; k < 3; ++k) c[k] = linear_to_srgb(tone_map(src[k] * scale, job.output.tone_map));
                dst[0] = c.x;
                dst[1] = c.y;
                dst[2] = c.z;
            }
        canvas.rect({float(ox), float(oy + ph)}, {float(pw), float(label_h)}, glm::vec3(0.08f));
        canvas.text({float(ox) + 8.0f, float(oy + ph) + 0.5f * float(label_h) + 0.3f * float(label_h)}, panels[i].label,
                    0.75f * float(label_h), glm::vec3(1.0f), TextAnchor::Start);
    }
    write_display_png(a.output, sheet);
    return 0;
}

// ---- info -----------------------------------------------------------------------------------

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
    if (path == "sphere" || path == "torus" || path == "teapot") return true;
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
