// libFuzzer harness: the render path from option values to PNG bytes. The input is split at '\n'
// into the values of glance render's options, in this order (a missing or empty line keeps the
// option's default; for the optional ones, leaves it unset):
//    0 --size         1 --spp          2 --fov          3 --camera-pos   4 --look-at
//    5 --up           6 --blend        7 Fresnel: "ior:V", "f0:V" or "material:NAME" (any other
//    text is given to --ior)           8 --diffuse      9 --specular    10 --shininess
//   11 --background  12 --exposure    13 --tonemap     14 --env-rotate  15 --shadows (non-empty
//   and not "0"/"off": on)            16 --env-range
//   17 the scene: "sphere" (the built-in), "tri" (one triangle), or "x,y,z;x,y,z;x,y,z" (a
//      triangle with those corners, each parsed as --camera-pos is; degenerate ones are removed
//      and normals computed as the loaders do)
//   18 the environment: "default" (make_default_environment(64)), or "r,g,b;R,G,B[;X,Y]": a
//      16 × 8 map of sky colour r,g,b with one texel (X, Y) of R,G,B, read with strtof so NaN,
//      ±inf and huge values reach glance::Environment as a map file's texels would
//   19 the AOV: "fresnel", "diff" (Schlick error), anything else shaded.
//   20 --polarizer   21 --aov (the layers, rendered by render_layers beside the beauty)
// The values go through the options table (glance/options/options.h: parse_option_text, set_option and
// complete_job, then the settings' validate()), then the size is clamped to 16 × 16 and spp to 4
// so a run is fast, glance::place_camera frames the scene, and the image is rendered (one thread)
// and encoded as PNG with the parsed exposure and tone map.
//
// Traps (crashes the fuzzer reports), besides the sanitizers: any abort (an Embree assertion),
// an exception other than glance::Error, a rendered value that is NaN or infinite, an alpha
// outside [0, 1], an image of another size or channel count, or PNG bytes that do not decode to
// the image's size.

#include <glance/env/env.h>
#include <glance/core/error.h>
#include <glance/image/image.h>
#include <glance/options/options.h>
#include <glance/render/render.h>
#include <glance/scene/scene.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace {

[[noreturn]] void fail(const char* what) {
    std::fprintf(stderr, "fuzz_render_options: %s\n", what);
    std::abort();
}

std::vector<std::string> split_lines(std::string_view in) {
    std::vector<std::string> lines;
    std::size_t start = 0;
    while (start <= in.size() && lines.size() < 32) {
        const std::size_t end = std::min(in.find('\n', start), in.size());
        lines.emplace_back(in.substr(start, end - start));
        start = end + 1;
    }
    return lines;
}

// Up to n floats separated by ',' (strtof: "nan", "inf", "1e999" all read); missing ones are 0.
std::vector<float> raw_floats(const std::string& text, std::size_t n) {
    std::vector<float> v(n, 0.0f);
    const char* p = text.c_str();
    for (std::size_t i = 0; i < n && *p; ++i) {
        char* end = nullptr;
        v[i] = std::strtof(p, &end);
        if (end == p) break;
        p = end;
        if (*p == ',') ++p;
    }
    return v;
}

glance::Image small_map(const std::string& spec) {
    static const glance::Image default_map = glance::make_default_environment(64);
    if (spec.empty() || spec == "default") return default_map;
    std::vector<std::string> parts;
    std::size_t start = 0;
    while (parts.size() < 3) {
        const std::size_t end = std::min(spec.find(';', start), spec.size());
        parts.push_back(spec.substr(start, end - start));
        if (end == spec.size()) break;
        start = end + 1;
    }
    const std::vector<float> sky = raw_floats(parts[0], 3);
    const std::vector<float> sun = raw_floats(parts.size() > 1 ? parts[1] : "", 3);
    const std::vector<float> at = raw_floats(parts.size() > 2 ? parts[2] : "", 2);
    glance::Image map(16, 8, 3);
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 16; ++x)
            for (int c = 0; c < 3; ++c) map.at(x, y)[c] = sky[c];
    const auto index = [](float f, int n) { return f >= 0.0f && f < float(n) ? int(f) : 0; };
    float* texel = map.at(index(at[0], 16), index(at[1], 8));
    for (int c = 0; c < 3; ++c) texel[c] = sun[c];
    return map;
}

glance::Scene make_scene(const std::string& spec) {
    glance::Scene scene;
    if (spec.empty() || spec == "sphere") {
        scene.spheres.push_back(glance::Sphere{});
        return scene;
    }
    glance::Mesh mesh;
    mesh.name = "triangle";
    if (spec == "tri") {
        mesh.positions = {{-1.0f, -1.0f, 0.0f}, {1.0f, -1.0f, 0.0f}, {0.0f, 1.0f, 0.0f}};
    } else {
        std::size_t start = 0;
        for (int i = 0; i < 3; ++i) {
            const std::size_t end = std::min(spec.find(';', start), spec.size());
            mesh.positions.push_back(glance::parse_vec3(spec.substr(start, end - start), "triangle"));
            start = std::min(end + 1, spec.size());
        }
    }
    mesh.indices = {0, 1, 2};
    glance::compute_smooth_normals(mesh, scene.report); // removes a degenerate triangle first
    if (mesh.triangle_count() == 0) throw glance::Error("fuzz: nothing to render (no valid triangles)");
    if (mesh.normals.size() != mesh.positions.size()) fail("compute_smooth_normals left normals missing");
    scene.meshes.push_back(std::move(mesh));
    return scene;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::vector<std::string> line = split_lines(std::string_view(reinterpret_cast<const char*>(data), size));
    const auto get = [&](std::size_t i) -> std::optional<std::string> {
        if (i < line.size() && !line[i].empty()) return line[i];
        return std::nullopt;
    };
    // Each line is the text a user types for its option: the options table's own grammar and
    // checks (glance/options/options.h) read it, as the program's flags and a job file's strings are read.
    static constexpr const char* kKeys[] = {"size",      "spp",        "fov",     "camera_pos", "look_at", "up",
                                            "blend",     nullptr,      "diffuse", "specular",   "shininess", "background",
                                            "exposure",  "tonemap",    "env_rotate", nullptr,   "env_range"};
    const std::string scene_spec = get(17).value_or("sphere");
    const std::string env_spec = get(18).value_or("default");
    const std::string aov = get(19).value_or("shaded");

    try {
        glance::RenderJob job = glance::default_job(glance::front::render);
        const auto set = [&job](const char* key, const std::string& text) {
            const glance::OptionInfo& row = *glance::option(key, glance::front::render);
            glance::set_option(job, row, glance::parse_option_text(row, text));
        };
        for (std::size_t i = 0; i < std::size(kKeys); ++i)
            if (const auto v = get(i); v && kKeys[i]) set(kKeys[i], *v);
        if (auto v = get(7)) {
            const std::string_view t = *v;
            if (t.starts_with("f0:")) set("f0", std::string(t.substr(3)));
            else if (t.starts_with("material:")) set("material", std::string(t.substr(9)));
            else set("ior", std::string(t.starts_with("ior:") ? t.substr(4) : t));
        }
        if (auto v = get(15)) set("shadows", *v != "0" && *v != "off" ? "true" : "false");
        if (auto v = get(20)) set("polarizer", *v);
        if (auto v = get(21)) set("aov", *v);
        glance::complete_job(job);
        glance::RenderSettings& rs = job.settings;
        rs.film.width = std::min(rs.film.width, 16);
        rs.film.height = std::min(rs.film.height, 16);
        rs.film.spp = std::min(rs.film.spp, 4);
        rs.runtime.threads = 1;
        rs.look.aov = aov == "fresnel" ? glance::Aov::Fresnel : aov == "diff" ? glance::Aov::SchlickError : glance::Aov::Shaded;
        glance::ValidSettings valid(rs);
        const glance::Scene scene = make_scene(scene_spec);
        glance::Environment env(small_map(env_spec), job.env_rotate, "fuzz-env");
        if (job.range == glance::EnvRange::Ldr) env = env.to_ldr();
        glance::place_camera(valid, job, scene);
        const glance::SceneAccel accel(scene, rs.runtime.threads);
        const glance::RenderSettings& s = valid.get();
        const glance::RenderedLayers rendered = glance::render_layers(accel, env, valid);
        const glance::Image& img = rendered.beauty;
        if (rendered.layers.size() != s.film.layers.size()) fail("render_layers gave another number of layers");
        for (std::size_t k = 0; k < rendered.layers.size(); ++k) {
            const glance::Image& l = rendered.layers[k];
            const glance::LayerInfo& info = glance::layer_info(s.film.layers[k]);
            if (l.width != img.width || l.height != img.height || l.channels != int(info.channels.size()))
                fail("a layer has another size or channel count than its LayerInfo");
            for (const float v : l.pixels) // depth is +inf where nothing was hit, and only there
                if (std::isnan(v) || (std::isinf(v) && !(s.film.layers[k] == glance::Layer::Depth && v > 0)))
                    fail("a layer value is NaN or infinite");
        }

        const bool transparent = s.film.background.kind == glance::Background::Kind::Transparent;
        if (img.width != s.film.width || img.height != s.film.height || img.channels != (transparent ? 4 : 3) ||
            img.pixels.size() != std::size_t(img.width) * img.height * img.channels)
            fail("the image has another size or channel count than the settings");
        for (std::size_t i = 0; i < img.pixels.size(); ++i) {
            const float v = img.pixels[i];
            if (!std::isfinite(v)) {
                std::fprintf(stderr, "fuzz_render_options: pixel %zu channel %zu is %g\n", i / img.channels,
                             i % img.channels, double(v));
                fail("a rendered value is NaN or infinite");
            }
            if (transparent && i % 4 == 3 && !(v >= 0.0f && v <= 1.0f)) fail("alpha outside [0, 1]");
        }
        const std::vector<unsigned char> png = glance::encode_image(glance::ImageFormat::Png, img, job.write);
        const glance::Image back = glance::decode_image(png, "fuzz.png");
        if (back.width != img.width || back.height != img.height) fail("the PNG decodes to another size");
        if (std::getenv("FUZZ_VERBOSE")) std::fprintf(stderr, "rendered %dx%d\n", img.width, img.height);
    } catch (const glance::Error& e) {
        static const bool verbose = std::getenv("FUZZ_VERBOSE") != nullptr; // to check what seeds reach
        if (verbose) std::fprintf(stderr, "refused: %s\n", e.what());
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "fuzz_render_options: non-glance exception: %s\n", e.what());
        std::abort();
    }
    return 0;
}
