// render_gl (glance/gl/gl.h, docs/GL.md) against render (glance/render/render.h): the same scenes, 1 spp,
// no shadows, linear float, compared by PSNR on the object and on the background separately,
// away from the silhouette (coverage differs there); the shadow map against the ray-traced
// shadows; and `glance render --backend gl` through the CLI. Without a GL context a test skips,
// or fails where the environment variable CI is set (as tests/gl/gl_harness.h).
#include <glance/env/env.h>
#include <glance/core/error.h>
#include <glance/gl/gl.h>
#include <glance/image/image.h>
#include <glance/render/render.h>
#include <glance/scene/scene.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <optional>
#include <string>
#include <vector>

#include <unistd.h>

namespace {

constexpr int kSize = 256;

bool no_context(const glance::Error& e) {
    const std::string m = e.what();
    return m.rfind("OpenGL: no ", 0) == 0 || m.rfind("OpenGL: libEGL", 0) == 0 || m.rfind("OpenGL: EGL has no", 0) == 0;
}

// render_gl, or a skip (a failure where CI is set) when no context can be made.
#define RENDER_GL_OR_SKIP(out, scene, env, settings)                                                                   \
    do {                                                                                                               \
        try {                                                                                                          \
            out = glance::render_gl(scene, env, glance::ValidSettings(settings));                                      \
        } catch (const glance::Error& e) {                                                                             \
            if (!no_context(e)) throw;                                                                                 \
            if (std::getenv("CI")) FAIL() << e.what() << " (CI is set, so this fails)";                                \
            GTEST_SKIP() << e.what();                                                                                  \
        }                                                                                                              \
    } while (false)

glance::RenderSettings settings_for(const glance::Scene& scene, const std::string& blend) {
    glance::RenderSettings s;
    s.film.width = s.film.height = kSize;
    s.film.spp = 1;
    s.look.fresnel = glance::parse_fresnel_model(blend);
    const glance::Camera framed = glance::frame_bounds(scene.bounds(), s.camera.fov_deg, 1.0f);
    s.camera.position = framed.position;
    s.camera.look_at = framed.look_at;
    return s;
}

struct Psnr {
    double object = 0, background = 0;
    long object_pixels = 0, background_pixels = 0;
};

// 10 log10(peak² / MSE) over the region's RGB values, peak the CPU's largest value there.
double psnr(const glance::Image& cpu, const glance::Image& gl, const std::vector<char>& region, long& count) {
    double peak = 0, se = 0;
    count = 0;
    for (int y = 0; y < cpu.height; ++y)
        for (int x = 0; x < cpu.width; ++x) {
            if (!region[std::size_t(y) * cpu.width + x]) continue;
            ++count;
            for (int c = 0; c < 3; ++c) {
                const double a = cpu.at(x, y)[c], b = gl.at(x, y)[c];
                peak = std::max(peak, a);
                se += (a - b) * (a - b);
            }
        }
    if (count == 0) return std::numeric_limits<double>::quiet_NaN();
    const double mse = se / double(3 * count);
    return mse == 0 ? std::numeric_limits<double>::infinity() : 10.0 * std::log10(peak * peak / mse);
}

// Object and background, each without the pixels within 2 px of a pixel whose coverage differs
// (on the CPU, or between the backends).
std::vector<char> regions(const glance::Image& cpu_alpha, const glance::Image& gl_alpha, bool object) {
    const int w = cpu_alpha.width, h = cpu_alpha.height;
    const auto covered = [&](const glance::Image& i, int x, int y) { return i.at(x, y)[3] > 0.5f; };
    std::vector<char> out(std::size_t(w) * h, 0);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const bool c = covered(cpu_alpha, x, y);
            if (c != object) continue;
            bool keep = true;
            for (int dy = -2; dy <= 2 && keep; ++dy)
                for (int dx = -2; dx <= 2 && keep; ++dx) {
                    const int xx = std::clamp(x + dx, 0, w - 1), yy = std::clamp(y + dy, 0, h - 1);
                    keep = covered(cpu_alpha, xx, yy) == c && covered(gl_alpha, xx, yy) == c;
                }
            out[std::size_t(y) * w + x] = keep ? 1 : 0;
        }
    return out;
}

// The two backends on a scene: the colour under the environment background, and the coverage
// from a transparent background.
void compare(const glance::Scene& scene, const glance::Environment& env, const std::string& blend, const char* name,
             double min_db = 40.0, std::optional<float> polarizer = std::nullopt, const char* material = nullptr) {
    glance::RenderSettings s = settings_for(scene, blend);
    s.look.polarizer_deg = polarizer;
    if (material) glance::apply_named_material(s.look.material, material);
    glance::Image gl, gl_alpha;
    RENDER_GL_OR_SKIP(gl, scene, env, s);
    const glance::Image cpu = glance::render(scene, env, s);
    s.film.background.kind = glance::Background::Kind::Transparent;
    RENDER_GL_OR_SKIP(gl_alpha, scene, env, s);
    const glance::Image cpu_alpha = glance::render(scene, env, s);
    ASSERT_EQ(gl.width, cpu.width);
    ASSERT_EQ(gl.channels, 3);
    ASSERT_EQ(gl_alpha.channels, 4);
    Psnr p;
    p.object = psnr(cpu, gl, regions(cpu_alpha, gl_alpha, true), p.object_pixels);
    p.background = psnr(cpu, gl, regions(cpu_alpha, gl_alpha, false), p.background_pixels);
    std::printf("%s: PSNR object %.2f dB (%ld px), background %.2f dB (%ld px)\n", name, p.object, p.object_pixels,
                p.background, p.background_pixels);
    ::testing::Test::RecordProperty("psnr_object_db", std::to_string(p.object));
    ::testing::Test::RecordProperty("psnr_background_db", std::to_string(p.background));
    EXPECT_GT(p.object_pixels, 1000);
    EXPECT_GT(p.background_pixels, 1000);
    EXPECT_GE(p.object, min_db) << name << " object";
    EXPECT_GE(p.background, min_db) << name << " background";
}

glance::Environment default_env() { return glance::load_environment("default"); }

TEST(GlRender, MirrorSphereMatchesCpu) { compare(glance::load_scene("sphere"), default_env(), "constant:1", "sphere constant:1"); }
TEST(GlRender, ExactSphereMatchesCpu) { compare(glance::load_scene("sphere"), default_env(), "exact", "sphere exact"); }
TEST(GlRender, PolarizedSphereMatchesCpu) {
    compare(glance::load_scene("sphere"), default_env(), "exact", "sphere exact, polarizer 30", 40.0, 30.0f);
}
TEST(GlRender, PolarizedGoldTeapotMatchesCpu) {
    compare(glance::load_scene("teapot"), default_env(), "exact", "teapot gold, polarizer 90", 40.0, 90.0f, "gold");
}
// A model file's own materials (a texture, KHR_materials_ior), then the same with a metal whose
// base colour varies by vertex colours, and a half-transparent surface: each backend's mapping
// (surface.cpp, render.glsl's surface_inputs) against the other.
TEST(GlRender, FileMaterialsTexturesAndVertexColoursMatchCpu) {
    glance::Scene scene = glance::load_scene(std::string(GLANCE_TEST_DIR) + "/../../examples/models/blender-style.gltf");
    ASSERT_EQ(scene.materials.size(), 2u);
    ASSERT_EQ(scene.textures.size(), 1u);
    compare(scene, default_env(), "exact", "blender-style glTF");
    scene.materials[0].metallic = 1.0f;
    glance::Mesh& sphere = scene.meshes[0].material == 0 ? scene.meshes[0] : scene.meshes[1];
    sphere.colours.resize(sphere.positions.size());
    for (std::size_t i = 0; i < sphere.colours.size(); ++i)
        sphere.colours[i] = glm::vec4(0.5f + 0.5f * glm::normalize(sphere.normals[i]), 1.0f);
    scene.materials[1].opacity = 0.5f;
    scene.materials[1].alpha_from_colour = true; // BLEND
    compare(scene, default_env(), "schlick", "glTF metal with vertex colours");
    // The half-transparent cube on a transparent background: both backends premultiply by the
    // opacity and divide by the coverage, so colour and alpha agree pixel for pixel.
    glance::RenderSettings s = settings_for(scene, "schlick");
    s.film.background.kind = glance::Background::Kind::Transparent;
    glance::Image gl;
    RENDER_GL_OR_SKIP(gl, scene, default_env(), s);
    const glance::Image cpu = glance::render(scene, default_env(), s);
    ASSERT_EQ(gl.channels, 4);
    int half = 0;
    double se = 0;
    long n = 0;
    for (int y = 2; y < kSize - 2; ++y)
        for (int x = 2; x < kSize - 2; ++x) {
            const float a = cpu.at(x, y)[3];
            if (std::abs(a - 0.5f) < 1e-6f) ++half;
            if (a != gl.at(x, y)[3]) continue; // an edge pixel where the two rasterise differently
            for (int k = 0; k < 4; ++k) se += std::pow(double(cpu.at(x, y)[k]) - gl.at(x, y)[k], 2);
            n += 4;
        }
    EXPECT_GT(half, 1000); // the cube's interior has alpha 0.5
    EXPECT_GT(10 * std::log10(1.0 / (se / double(n))), 40.0);
}
// One shading pass per drawn material: past 256 the GL backend refuses at once, naming the CPU.
TEST(GlRender, TooManyMaterialsAreRefusedNamingTheCpuBackend) {
    glance::Scene scene;
    for (int i = 0; i < 300; ++i) {
        glance::Mesh m;
        const float x = float(i % 20), y = float(i / 20);
        m.positions = {{x, y, 0}, {x + 0.5f, y, 0}, {x, y + 0.5f, 0}};
        m.normals.assign(3, glm::vec3(0, 0, 1));
        m.indices = {0, 1, 2};
        m.material = i;
        scene.meshes.push_back(m);
        scene.materials.push_back({});
    }
    glance::RenderSettings s = settings_for(scene, "schlick");
    s.film.width = s.film.height = 16;
    try {
        glance::Image img;
        RENDER_GL_OR_SKIP(img, scene, default_env(), s);
        ADD_FAILURE() << "300 materials accepted";
    } catch (const glance::Error& e) {
        EXPECT_NE(std::string(e.what()).find("300 materials"), std::string::npos) << e.what();
        // The library names its field; the program says "--backend: ...", Python "backend: ...".
        EXPECT_EQ(e.field(), "backend") << e.what();
        EXPECT_NE(e.problem().find("the cpu backend"), std::string::npos) << e.what();
    }
}
TEST(GlRender, TeapotMatchesCpu) { compare(glance::load_scene("teapot"), default_env(), "schlick", "teapot schlick"); }

std::string shared(const std::string& path) { return std::string(GLANCE_SHARED_DATA) + "/" + path; }

TEST(GlRender, SharedDataBunnyMatchesCpu) {
    if (!std::filesystem::exists(shared("mesh/bunny.obj"))) GTEST_SKIP() << "no ../shared/data";
    const glance::Scene bunny = glance::load_scene(shared("mesh/bunny.obj"));
    for (const char* map : {"env/city.hdr", "env/studio.hdr"}) {
        SCOPED_TRACE(map);
        compare(bunny, glance::load_environment(shared(map)), "schlick", (std::string("bunny, ") + map).c_str());
    }
}

// A sphere over a ground square: the sphere's shadow falls on the ground, and the ground's
// facing side of the sphere is lit. With kd = 0, ks = 1, s = 0 and F = 0 a pixel's colour is
// I_L · visibility where n·l > 0 (and 0 elsewhere), so each backend's visibility reads off.
TEST(GlRender, ShadowMapMatchesTracedShadows) {
    glance::Scene scene;
    glance::Mesh ground;
    const float g = 4.0f, y = -1.0f;
    ground.positions = {{-g, y, -g}, {g, y, -g}, {g, y, g}, {-g, y, g}};
    ground.normals.assign(4, glm::vec3(0, 1, 0));
    ground.indices = {0, 2, 1, 0, 3, 2};
    scene.meshes.push_back(ground);
    scene.spheres.push_back({glm::vec3(0.0f, 0.2f, 0.0f), 1.0f});
    const glance::Environment env = default_env();
    glance::RenderSettings s = settings_for(scene, "constant:0");
    s.look.material.diffuse = glm::vec3(0.0f);
    s.look.material.specular = glm::vec3(1.0f);
    s.look.material.shininess = 0.0f;
    s.camera.position = {0.0f, 7.0f, 7.0f};
    s.camera.look_at = {0.0f, -0.5f, 0.0f};
    s.film.background.kind = glance::Background::Kind::Transparent;
    const glance::Image lit = glance::render(scene, env, s); // n·l > 0 where non-zero
    s.look.shadows = true;
    glance::Image gl;
    RENDER_GL_OR_SKIP(gl, scene, env, s);
    const glance::Image cpu = glance::render(scene, env, s);
    const float i_l = env.light().irradiance.y / 3.14159265f;
    ASSERT_GT(i_l, 0.0f);
    long facing = 0, shadowed = 0, differ = 0;
    double sum_abs = 0;
    const std::vector<char> interior = regions(cpu, gl, true);
    for (int py = 0; py < cpu.height; ++py)
        for (int px = 0; px < cpu.width; ++px) {
            if (!interior[std::size_t(py) * cpu.width + px] || !(lit.at(px, py)[1] > 1e-6f * i_l)) continue;
            ++facing;
            const float v_cpu = cpu.at(px, py)[1] / i_l, v_gl = gl.at(px, py)[1] / i_l;
            shadowed += v_cpu < 0.5f;
            differ += std::abs(v_gl - v_cpu) > 0.5f;
            sum_abs += std::abs(v_gl - v_cpu);
        }
    const double fraction = double(differ) / double(std::max(facing, 1L));
    std::printf("shadows: %ld lit-facing object px, %ld shadowed on the CPU; visibility differs (|dv| > 0.5) at %ld "
                "(%.3f%%), mean |dv| %.4f\n",
                facing, shadowed, differ, 100.0 * fraction, sum_abs / double(std::max(facing, 1L)));
    ::testing::Test::RecordProperty("shadow_differ_fraction", std::to_string(fraction));
    EXPECT_GT(facing, 5000);
    EXPECT_GT(shadowed, 500) << "the scene should hold a shadow";
    EXPECT_LE(fraction, 0.01); // measured: see docs/GL.md
}

// The output variables and the other backgrounds agree too (a coarse check: 30 dB).
TEST(GlRender, AovsAndBackgroundsMatchCpu) {
    const glance::Scene scene = glance::load_scene("teapot");
    const glance::Environment env = default_env();
    for (glance::Aov aov : {glance::Aov::Fresnel, glance::Aov::SchlickError}) {
        glance::RenderSettings s = settings_for(scene, "schlick");
        s.film.width = s.film.height = 96;
        s.look.aov = aov;
        glance::Image gl;
        RENDER_GL_OR_SKIP(gl, scene, env, s);
        const glance::Image cpu = glance::render(scene, env, s);
        double se = 0, peak = 0;
        long n = 0;
        for (std::size_t i = 0; i < cpu.pixels.size(); ++i) {
            se += (cpu.pixels[i] - gl.pixels[i]) * (cpu.pixels[i] - gl.pixels[i]);
            peak = std::max(peak, double(cpu.pixels[i]));
            ++n;
        }
        EXPECT_GT(10.0 * std::log10(peak * peak / (se / double(n) + 1e-30)), 30.0) << int(aov);
    }
    glance::RenderSettings s = settings_for(scene, "schlick");
    s.film.width = 120;
    s.film.height = 80;
    s.film.spp = 4;
    s.film.background = {glance::Background::Kind::Colour, glm::vec3(0.25f, 0.5f, 1.0f)};
    glance::Image gl;
    RENDER_GL_OR_SKIP(gl, scene, env, s);
    ASSERT_EQ(gl.width, 120);
    ASSERT_EQ(gl.height, 80);
    EXPECT_FLOAT_EQ(gl.at(0, 0)[0], 0.25f);
    EXPECT_FLOAT_EQ(gl.at(119, 79)[2], 1.0f);
}

TEST(GlRender, CliWritesAPfm) {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("glance_gl_cli_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const std::string out = (dir / "sphere.pfm").string(), err = (dir / "stderr.txt").string();
    const std::string cmd = std::string("\"") + GLANCE_EXE + "\" render sphere --backend gl --size 64x48 --spp 4 -q --timings -o \"" +
                            out + "\" 2> \"" + err + "\"";
    const int rc = std::system(cmd.c_str());
    std::ifstream in(err);
    std::stringstream text;
    text << in.rdbuf();
    if (rc != 0 && text.str().find("OpenGL: no ") != std::string::npos) {
        std::filesystem::remove_all(dir);
        if (std::getenv("CI")) FAIL() << text.str() << " (CI is set, so this fails)";
        GTEST_SKIP() << text.str();
    }
    ASSERT_EQ(rc, 0) << text.str();
    EXPECT_NE(text.str().find("timings: {"), std::string::npos) << text.str();
    const glance::Image img = glance::load_image(out);
    std::filesystem::remove_all(dir);
    EXPECT_EQ(img.width, 64);
    EXPECT_EQ(img.height, 48);
    for (float v : img.pixels) ASSERT_TRUE(std::isfinite(v) && v >= 0.0f);
    // --trace-only has no meaning on the GPU: refused with one line.
    const int refused = std::system((std::string("\"") + GLANCE_EXE + "\" render sphere --backend gl --trace-only -q 2>/dev/null").c_str());
    EXPECT_NE(refused, 0);
}

} // namespace
