// GlRenderer's strong guarantee (glance/gl/gl.h, docs/GL.md "Failures"): a scene, map or film that
// the backend or OpenGL refuses leaves the renderer exactly as it was. For each kind of failure
// (more than 256 materials drawn, a texture or a map wider than GL_MAX_TEXTURE_SIZE, a film past
// the limits, targets llvmpipe cannot allocate) the resolved sum after the refused call, and
// after the passes rendered again, is byte for byte the one before; then a property test: a
// seeded random sequence of good and bad calls, after each bad one the picture unchanged, after
// each good one the picture of a fresh GlRenderer made for that state. Headless (EGL); without a
// context a test skips, or fails where CI is set (gl_harness.h).
#include "gl_harness.h"

#include <glance/env/env.h>
#include <glance/core/error.h>
#include <glance/gl/gl.h>
#include <glance/image/image.h>
#include <glance/render/render.h>
#include <glance/scene/scene.h>

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <functional>
#include <cstdlib>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <tuple>
#include <vector>

namespace {

using gltest::GlTest;

int max_texture_size() {
    GLint n = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &n);
    return n;
}

bool on_llvmpipe() {
    const char* name = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    return name && std::string(name).find("llvmpipe") != std::string::npos;
}

glance::Mesh triangle(float x, float y, float size, int material) {
    glance::Mesh m;
    m.positions = {{x, y, 0}, {x + size, y, 0}, {x, y + size, 0}};
    m.normals.assign(3, glm::vec3(0, 0, 1));
    m.uvs = {{0, 0}, {1, 0}, {0, 1}};
    m.indices = {0, 1, 2};
    m.material = material;
    return m;
}

// n meshes, each its own material (a colour of its own): n shading passes.
glance::Scene many_materials(int n) {
    glance::Scene scene;
    const int side = 1 + int(std::sqrt(double(n)));
    for (int i = 0; i < n; ++i) {
        scene.meshes.push_back(triangle(float(i % side), float(i / side), 0.9f, i));
        glance::SurfaceMaterial m;
        m.base_colour = glm::vec3(float(i % 7) / 7.0f, float(i % 5) / 5.0f, float(i % 3) / 3.0f);
        scene.materials.push_back(m);
    }
    return scene;
}

// Two triangles, the second with a w × h base colour texture (a gradient, so it shows).
glance::Scene textured(int w, int h) {
    glance::Scene scene;
    scene.meshes.push_back(triangle(-1.0f, -1.0f, 1.5f, -1));
    scene.meshes.push_back(triangle(0.0f, 0.0f, 1.0f, 0));
    glance::SurfaceMaterial m;
    m.base_colour_texture = 0;
    scene.materials.push_back(m);
    glance::SurfaceTexture t;
    t.name = std::to_string(w) + "x" + std::to_string(h) + ".png";
    t.width = w;
    t.height = h;
    t.texels.resize(std::size_t(w) * std::size_t(h));
    for (std::size_t i = 0; i < t.texels.size(); ++i) t.texels[i] = glm::vec4(float(i % 97) / 97.0f, 0.5f, 0.2f, 1.0f);
    scene.textures.push_back(std::move(t));
    return scene;
}

// A w × h map: a checkerboard with a bright spot (its light).
glance::Environment map(int w, int h) {
    glance::Image img(w, h, 3);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < 3; ++c)
                img.at(x, y)[c] = 0.2f + 0.5f * float(((x * 8 / std::max(w, 1)) + (y * 4 / std::max(h, 1)) + c) % 2);
    img.at(w / 3, h / 4)[0] = img.at(w / 3, h / 4)[1] = img.at(w / 3, h / 4)[2] = 300.0f;
    return glance::Environment(std::move(img), 0.0f, "checker");
}

glance::RenderSettings settings_for(const glance::Scene& scene, int w, int h, int spp) {
    glance::RenderSettings s;
    s.film.width = w;
    s.film.height = h;
    s.film.spp = spp;
    const glance::Camera framed = glance::frame_bounds(scene.bounds(), s.camera.fov_deg, float(w) / float(h));
    s.camera.position = framed.position;
    s.camera.look_at = framed.look_at;
    return s;
}

void render_all(glance::GlRenderer& r, const glance::ValidSettings& s) {
    for (int k = 0; k < s.get().film.spp; ++k) r.render_pass(s, k);
}

// The message of the glance::Error that fn throws, or "" where it throws none.
std::string error_of(const std::function<void()>& fn) {
    try {
        fn();
    } catch (const glance::Error& e) {
        return e.what();
    }
    return "";
}

class GlRendererFailures : public GlTest {};

// Each failure kind in turn, on one renderer holding the teapot's 2-pass sum under the default
// map: the refusal names the problem; the sum, and the sum rendered again, are as they were.
TEST_F(GlRendererFailures, EachRefusedChangeLeavesThePictureAsItWas) {
    const int limit = max_texture_size();
    ASSERT_GE(limit, 64);
    const glance::Scene teapot = glance::load_scene("teapot");
    const glance::Environment env = glance::load_environment("default");
    glance::GlRenderer r(teapot, env);
    glance::RenderSettings base = settings_for(teapot, 64, 48, 2);
    base.look.shadows = true;
    const glance::ValidSettings s(base);
    render_all(r, s);
    const glance::Image before = r.resolve();
    ASSERT_EQ(before.width, 64);

    const auto expect_unchanged = [&](const std::string& what) {
        SCOPED_TRACE(what);
        EXPECT_EQ(r.passes(), 2);
        const glance::Image now = r.resolve();
        EXPECT_EQ(now.channels, before.channels);
        EXPECT_EQ(now.pixels, before.pixels) << "the sum changed";
        render_all(r, s); // the old scene and map, drawn again
        EXPECT_EQ(r.resolve().pixels, before.pixels) << "the renderer holds part of the refused change";
    };

    EXPECT_NE(error_of([&] { r.set_scene(many_materials(257)); }).find("257 materials"), std::string::npos);
    expect_unchanged("257 materials");

    const std::string wide = error_of([&] { r.set_scene(textured(limit + 1, 1)); });
    EXPECT_NE(wide.find("larger than this OpenGL's " + std::to_string(limit)), std::string::npos) << wide;
    expect_unchanged("a texture past GL_MAX_TEXTURE_SIZE");

    {
        const glance::Environment too_wide = map(limit + 1, 2); // refused: the renderer must not keep it
        const std::string e = error_of([&] { r.set_environment(too_wide); });
        EXPECT_NE(e.find("past this OpenGL's texture limit"), std::string::npos) << e;
    }
    expect_unchanged("a map past GL_MAX_TEXTURE_SIZE");

    // A film past the limits, with a transparent background (which resolve() must not take up
    // either) and a new look (whose programs would be compiled).
    glance::RenderSettings big = base;
    big.film.width = limit + 1;
    big.film.height = 2;
    big.film.background.kind = glance::Background::Kind::Transparent;
    big.look.fresnel = glance::parse_fresnel_model("exact");
    const std::string film = error_of([&] { r.render_pass(glance::ValidSettings(big), 0); });
    EXPECT_NE(film.find("wider or taller than this OpenGL's"), std::string::npos) << film;
    expect_unchanged("a film past the limits");
}

// A 16384² render needs 17 GiB of targets; llvmpipe refuses any texture over 1 GiB at once
// (GL_OUT_OF_MEMORY). The message says so with the size, and nothing changes.
TEST_F(GlRendererFailures, TargetsThatCannotBeAllocatedSayNotEnoughMemory) {
    const int limit = max_texture_size();
    if (!on_llvmpipe()) GTEST_SKIP() << "the size that fails to allocate is llvmpipe's (its 1 GiB texture bound)";
    const glance::Scene sphere = glance::load_scene("sphere");
    const glance::Environment env = map(64, 32);
    glance::GlRenderer r(sphere, env);
    const glance::ValidSettings s(settings_for(sphere, 40, 30, 1));
    render_all(r, s);
    const glance::Image before = r.resolve();

    glance::RenderSettings huge = s.get();
    huge.film.width = huge.film.height = limit;
    const glance::ValidSettings h(huge);
    const auto start = std::chrono::steady_clock::now();
    const std::string e = error_of([&] { r.render_pass(h, 0); });
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const std::string size = std::to_string(limit) + "x" + std::to_string(limit);
    EXPECT_NE(e.find("the render targets for " + size + " (about "), std::string::npos) << e;
    EXPECT_NE(e.find(" MiB) could not be allocated: not enough memory"), std::string::npos) << e;
    EXPECT_EQ(e.find("incomplete"), std::string::npos) << e;
    EXPECT_LT(seconds, 30.0);
    EXPECT_EQ(r.passes(), 1);
    EXPECT_EQ(r.resolve().pixels, before.pixels);
    r.render_pass(s, 0);
    EXPECT_EQ(r.resolve().pixels, before.pixels);
}

// The property: from a seeded random sequence of set_scene, set_environment and render_pass
// calls, good and bad, each bad call throws and leaves the picture (and the passes) as they were,
// and the passes rendered again give it again; each good call leads to the picture a fresh
// GlRenderer makes for the state reached.
TEST_F(GlRendererFailures, RandomSequencesOfGoodAndBadChanges) {
    const int limit = max_texture_size();
    const bool oom = on_llvmpipe(); // a film llvmpipe cannot allocate is a bad call there
    std::vector<glance::Scene> scenes;
    scenes.push_back(glance::load_scene("sphere"));
    scenes.push_back(glance::load_scene("teapot"));
    scenes.push_back(textured(8, 4));
    scenes.push_back(many_materials(12));
    scenes.push_back(many_materials(257));    // bad
    scenes.push_back(textured(limit + 1, 1)); // bad
    const std::size_t good_scenes = 4;
    std::vector<glance::Environment> envs;
    envs.push_back(glance::load_environment("default"));
    envs.push_back(envs[0].rotated(60.0f)); // the same image: set without uploading it when envs[0] is current
    envs.push_back(map(64, 32));
    envs.push_back(map(limit + 1, 2)); // bad
    const std::size_t good_envs = 3;
    std::vector<glance::RenderSettings> films;
    const auto film = [&](int w, int h, int spp, glance::Background::Kind bg, bool shadows, const char* blend) {
        glance::RenderSettings s;
        s.film.width = w;
        s.film.height = h;
        s.film.spp = spp;
        s.film.background.kind = bg;
        s.film.background.colour = glm::vec3(0.1f, 0.2f, 0.3f);
        s.look.shadows = shadows;
        s.look.fresnel = glance::parse_fresnel_model(blend);
        s.camera.position = {0.3f, 1.0f, 4.0f};
        s.camera.look_at = {0.0f, 0.0f, 0.0f};
        films.push_back(s);
    };
    using Kind = glance::Background::Kind;
    film(32, 24, 1, Kind::Environment, false, "schlick");
    film(24, 24, 2, Kind::Transparent, true, "exact");
    film(40, 20, 1, Kind::Colour, false, "constant:0.5");
    const std::size_t good_films = films.size();
    film(limit + 1, 2, 1, Kind::Transparent, false, "exact");      // bad: past the limits
    if (oom) film(limit, limit, 1, Kind::Colour, true, "schlick"); // bad: not enough memory

    std::size_t scene = 0, env = 0, settings = 0;
    glance::GlRenderer r(scenes[scene], envs[env]);
    // The picture a fresh renderer makes of a state, each state rendered once.
    std::map<std::tuple<std::size_t, std::size_t, std::size_t>, std::vector<float>> fresh;
    const auto expected = [&]() -> const std::vector<float>& {
        auto& slot = fresh[{scene, env, settings}];
        if (slot.empty()) {
            glance::GlRenderer f(scenes[scene], envs[env]);
            render_all(f, glance::ValidSettings(films[settings]));
            slot = f.resolve().pixels;
        }
        return slot;
    };
    render_all(r, glance::ValidSettings(films[settings]));
    std::vector<float> picture = r.resolve().pixels;
    ASSERT_EQ(picture, expected());

    // 36 steps from a fixed seed in every ctest; GLANCE_PROPERTY_STEPS and GLANCE_PROPERTY_SEED
    // make the long runs docs/RELIABILITY.md reports.
    const char* steps_env = std::getenv("GLANCE_PROPERTY_STEPS");
    const char* seed_env = std::getenv("GLANCE_PROPERTY_SEED");
    const int steps = steps_env ? std::atoi(steps_env) : 36;
    std::mt19937 random(seed_env ? unsigned(std::strtoul(seed_env, nullptr, 10)) : 20240522u);
    int good = 0, bad = 0;
    for (int step = 0; step < steps; ++step) {
        const int call = int(random() % 3);
        const bool refused_call = random() % 3 == 0;
        std::string what;
        std::function<void()> change;
        std::size_t next_scene = scene, next_env = env, next_settings = settings;
        if (call == 0) {
            next_scene = refused_call ? good_scenes + random() % (scenes.size() - good_scenes) : random() % good_scenes;
            change = [&r, &scenes, next_scene] { r.set_scene(scenes[next_scene]); };
            what = "set_scene " + std::to_string(next_scene);
        } else if (call == 1) {
            next_env = refused_call ? good_envs + random() % (envs.size() - good_envs) : random() % good_envs;
            // The rotated default needs no upload when the default's image is on the GPU.
            const bool upload = !((next_env == 0 || next_env == 1) && (env == 0 || env == 1)) || next_env >= good_envs;
            change = [&r, &envs, next_env, upload] { r.set_environment(envs[next_env], upload); };
            what = "set_environment " + std::to_string(next_env) + (upload ? "" : " (no upload)");
        } else {
            next_settings = refused_call ? good_films + random() % (films.size() - good_films) : random() % good_films;
            change = [&r, &films, next_settings] { render_all(r, glance::ValidSettings(films[next_settings])); };
            what = "render_pass with settings " + std::to_string(next_settings);
        }
        SCOPED_TRACE("step " + std::to_string(step) + ": " + what);
        const int passes = r.passes();
        const std::string error = error_of(change);
        if (refused_call) {
            ++bad;
            EXPECT_NE(error, "") << "accepted";
            EXPECT_EQ(r.passes(), passes);
            EXPECT_EQ(r.resolve().pixels, picture) << "a refused call changed the picture";
            render_all(r, glance::ValidSettings(films[settings]));
            EXPECT_EQ(r.resolve().pixels, picture) << "a refused call left part of itself behind";
        } else {
            ++good;
            ASSERT_EQ(error, "");
            scene = next_scene;
            env = next_env;
            settings = next_settings;
            if (call != 2) render_all(r, glance::ValidSettings(films[settings])); // a new scene or map starts again
            picture = r.resolve().pixels;
            EXPECT_EQ(picture, expected()) << "not the picture of a fresh renderer";
        }
    }
    std::printf("%d good and %d refused calls, %zu states\n", good, bad, fresh.size());
    EXPECT_GE(good, 10);
    EXPECT_GE(bad, 6);
}

} // namespace
