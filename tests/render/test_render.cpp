#include <glance/core/error.h>
#include <glance/fresnel/fresnel.h>
#include <glance/fresnel/materials.h>
#include <glance/render/render.h>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <limits>

using namespace glance;

namespace {
Image constant_map(float v) {
    Image img(64, 32, 3);
    std::fill(img.pixels.begin(), img.pixels.end(), v);
    return img;
}
RenderSettings small(int size = 48) {
    RenderSettings s;
    s.film.width = s.film.height = size;
    s.film.spp = 1;
    s.camera.position = {0, 0, 4};
    return s;
}
// The one shading definition (glance/render/shading.h) with a look resolved under env, as render() calls it.
glm::vec3 shade_look(const Environment& env, const Look& look, glm::vec3 n, glm::vec3 v, float visibility) {
    return shade(resolve_shading(look, env), n, v, env.radiance(mirror_direction(n, v)), visibility);
}
} // namespace

TEST(Shade, BlinnPhongLayerIsExactlyZeroWithoutDiffuseAndSpecular) {
    const Environment env(make_default_environment(128));
    Look s;
    s.material.diffuse = s.material.specular = glm::vec3(0.0f);
    s.fresnel = parse_fresnel_model("constant:0");
    for (float a = 0.0f; a < 6.0f; a += 0.37f) {
        const glm::vec3 n = glm::normalize(glm::vec3(std::cos(a), 0.3f, std::sin(a)));
        EXPECT_EQ(shade_look(env, s, n, glm::normalize(n + glm::vec3(0, 0, 1)), 1.0f), glm::vec3(0.0f));
    }
}

TEST(Shade, WhiteFurnace) {
    // A white Lambertian surface (kd = 1, ks = 0, F = 0) under radiance 1 reflects radiance 1.
    const Environment env(constant_map(1.0f));
    Look s;
    s.material.diffuse = glm::vec3(1.0f);
    s.material.specular = glm::vec3(0.0f);
    s.fresnel = parse_fresnel_model("constant:0");
    for (glm::vec3 n : {env.light().direction, glm::vec3(0, 1, 0), glm::vec3(0, 0, 1), glm::vec3(-1, 0, 0)})
        EXPECT_NEAR(shade_look(env, s, n, n, 1.0f).x, 1.0f, 0.03f);
}

TEST(Shade, BlendIsTheFresnelOfTheViewAngle) {
    const Environment env(constant_map(2.0f));
    Look s;
    s.material.diffuse = s.material.specular = glm::vec3(0.0f);
    s.fresnel = parse_fresnel_model("exact");
    const glm::vec3 n(0, 0, 1);
    for (float t = 0.0f; t < 1.5f; t += 0.1f) {
        const glm::vec3 v(std::sin(t), 0.0f, std::cos(t));
        EXPECT_NEAR(shade_look(env, s, n, v, 1.0f).y, 2.0f * fresnel::dielectric(std::cos(t), 1.5f), 1e-5);
    }
    s.material.surface = DielectricF0{0.04f};
    s.fresnel = parse_fresnel_model("schlick:0.5");
    EXPECT_NEAR(shade_look(env, s, n, glm::normalize(glm::vec3(1, 0, 1e-4f)), 1.0f).x, 2.0f * 0.5f, 1e-3);
}

TEST(Render, ShadowsDarkenWhatTheLightCannotSee) {
    const Environment env(make_default_environment(256));
    const glm::vec3 l = env.light().direction;
    Scene scene;
    scene.spheres.push_back({glm::vec3(0.0f), 1.0f});
    scene.spheres.push_back({-3.0f * l, 1.0f}); // behind the first, seen from the light
    RenderSettings s = small();
    s.camera.position = -3.0f * l + 4.0f * glm::normalize(glm::cross(l, glm::vec3(0, 1, 0)) + l);
    s.camera.look_at = -3.0f * l;
    s.camera.fov_deg = 30.0f;
    s.look.fresnel = parse_fresnel_model("constant:0");
    const auto mean = [](const Image& img) {
        double m = 0;
        for (float v : img.pixels) m += v;
        return m / double(img.pixels.size());
    };
    const double lit = mean(render(scene, env, s));
    s.look.shadows = true;
    const double shadowed = mean(render(scene, env, s));
    EXPECT_LT(shadowed, 0.8 * lit);
}

TEST(Render, TransparentBackgroundGivesCoverageAlpha) {
    const Environment env(make_default_environment(128));
    Scene scene;
    scene.spheres.push_back({});
    RenderSettings s = small();
    s.film.spp = 4;
    s.film.background.kind = Background::Kind::Transparent;
    const Image img = render(scene, env, s);
    ASSERT_EQ(img.channels, 4);
    EXPECT_EQ(img.at(0, 0)[3], 0.0f);
    EXPECT_EQ(img.at(24, 24)[3], 1.0f);
    s.film.background = {Background::Kind::Colour, glm::vec3(0.25f, 0.5f, 1.0f)};
    const Image solid = render(scene, env, s);
    EXPECT_EQ(solid.channels, 3);
    EXPECT_FLOAT_EQ(solid.at(0, 0)[2], 1.0f);
}

TEST(Render, DeterministicAcrossThreadCounts) {
    const Environment env(make_default_environment(128));
    const Scene scene = load_scene("torus");
    RenderSettings s = small(40);
    s.film.spp = 3; // n-rooks strata
    s.camera = frame_bounds(scene.bounds(), 40.0f, 1.0f);
    s.runtime.threads = 1;
    const Image one = render(scene, env, s);
    s.runtime.threads = 2;
    EXPECT_EQ(render(scene, env, s).pixels, one.pixels);
}

TEST(Render, CancelStopsWithAnError) {
    const Environment env(make_default_environment(64));
    Scene scene;
    scene.spheres.push_back({});
    RenderSettings s = small();
    const std::atomic<bool> stop{true};
    s.runtime.cancel = &stop;
    EXPECT_THROW(render(scene, env, s), Error);
}

TEST(RenderBadInput, SettingsOutOfRange) {
    RenderSettings s;
    s.film.width = 0;
    EXPECT_THROW(validate(s), Error);
    s = {};
    s.film.width = s.film.height = 32768; // 2^30 pixels: past the 2^28 limit, refused before allocation
    EXPECT_THROW(validate(s), Error);
    s = {};
    s.film.spp = 0;
    EXPECT_THROW(validate(s), Error);
    s = {};
    s.look.material.surface = DielectricIndex{-1.0f};
    EXPECT_THROW(validate(s), Error);
    s = {};
    s.look.material.surface = DielectricF0{1.0f};
    EXPECT_THROW(validate(s), Error);
    s = {};
    s.look.material.diffuse.x = 2.0f;
    EXPECT_THROW(validate(s), Error);
    s = {};
    s.look.material.shininess = NAN;
    EXPECT_THROW(validate(s), Error);
}

TEST(Shade, NamedConductorUsesComplexFresnelPerChannel) {
    const Environment env(constant_map(1.0f));
    Look s;
    apply_named_material(s.material, "gold");
    s.material.diffuse = s.material.specular = glm::vec3(0.0f);
    s.fresnel = parse_fresnel_model("exact");
    const glm::vec3 n(0, 0, 1);
    const glm::vec3 c = shade_look(env, s, n, n, 1.0f);
    EXPECT_NEAR(c.x, fresnel::conductor(1.0f, 0.168f, 3.138f), 1e-5);
    EXPECT_NEAR(c.z, fresnel::conductor(1.0f, 1.508f, 1.879f), 1e-5);
    EXPECT_GT(c.x, c.z + 0.4f) << "gold is yellow";
    s.fresnel = parse_fresnel_model("cook-torrance");
    EXPECT_THROW(validate(RenderSettings{{}, {}, s, {}}), Error) << "the closed form is for dielectrics";
    apply_named_material(s.material, "water");
    EXPECT_EQ(s.material.conductor(), nullptr);
    EXPECT_FLOAT_EQ(std::get<DielectricIndex>(s.material.surface).eta, 1.333f);
    EXPECT_THROW(apply_named_material(s.material, "mithril"), Error);
}

TEST(RenderBadInput, SettingsUseTheFresnelRangesAndNameTheirFields) {
    RenderSettings s;
    s.look.material.surface = DielectricIndex{1000.0f};
    EXPECT_NO_THROW(validate(s));
    s.look.material.surface = DielectricIndex{0.001f};
    EXPECT_NO_THROW(validate(s));
    const auto field_of = [](const RenderSettings& bad) {
        try {
            validate(bad);
        } catch (const Error& e) {
            EXPECT_EQ(std::string(e.what()), e.field() + ": " + e.problem());
            return e.field();
        }
        return std::string("(accepted)");
    };
    s.look.material.surface = DielectricIndex{1001.0f};
    EXPECT_EQ(field_of(s), "ior");
    // An F0 or a conductor replaces the index: the material holds one kind of surface, and only
    // it is checked (issue 23's review found an unused ior refused).
    s.look.material.surface = DielectricF0{0.04f};
    EXPECT_EQ(field_of(s), "(accepted)");
    apply_named_material(s.look.material, "gold");
    EXPECT_EQ(field_of(s), "(accepted)");
    EXPECT_NE(s.look.material.conductor(), nullptr);
    s = {};
    s.look.material.surface = DielectricF0{0.999f};
    EXPECT_EQ(field_of(s), "f0");
    s = {};
    s.look.material.surface = ConductorIndex{glm::vec3(0.2f), glm::vec3(1e4f)};
    EXPECT_EQ(field_of(s), "conductor k");
    s.look.material.surface = ConductorIndex{glm::vec3(0.0f), glm::vec3(3.0f)};
    EXPECT_EQ(field_of(s), "conductor eta");
    s = {};
    s.look.fresnel = {FresnelModel::Schlick, 1, {std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0}};
    EXPECT_EQ(field_of(s), "fresnel");
    s = {};
    s.look.fresnel = parse_fresnel_model("f82-tint");
    EXPECT_EQ(field_of(s), "fresnel") << "F82-tint is for conductors";
    s = {};
    s.film.width = 0;
    EXPECT_EQ(field_of(s), "size");
    s = {};
    s.film.spp = 5000;
    EXPECT_EQ(field_of(s), "spp");
    s = {};
    s.film.background = {Background::Kind::Colour, glm::vec3(0.0f, -1.0f, 0.0f)};
    EXPECT_EQ(field_of(s), "background");
    s.film.background = {Background::Kind::Colour, glm::vec3(2e6f)};
    EXPECT_EQ(field_of(s), "background");
    s = {};
    s.look.material.specular.z = -0.5f;
    EXPECT_EQ(field_of(s), "specular");
    s = {};
    s.runtime.threads = -1;
    EXPECT_EQ(field_of(s), "threads");
    s = {};
    s.camera.look_at = s.camera.position;
    EXPECT_EQ(field_of(s), "look-at");
    s = {};
    s.camera.fov_deg = 180.0f;
    EXPECT_EQ(field_of(s), "fov");
}

TEST(Render, ValidSettingsAreCheckedOnceAndKeepTheirCamera) {
    RenderSettings bad = small();
    bad.film.spp = 0;
    EXPECT_THROW(ValidSettings{bad}, Error);
    ValidSettings valid(small());
    Camera moved = valid.get().camera;
    moved.look_at = moved.position;
    EXPECT_THROW(valid.set_camera(moved), Error);
    EXPECT_EQ(valid.get().camera.look_at, small().camera.look_at) << "a refused camera leaves the old one";
    // A render from valid settings is the render from the same plain settings.
    const Environment env(make_default_environment(64));
    Scene scene;
    scene.spheres.push_back({});
    const SceneAccel accel(scene);
    EXPECT_EQ(render(accel, env, valid).pixels, render(accel, env, small()).pixels);
}

TEST(Render, ThreadCountIsTheRendersOwn) {
    // The render runs in a task arena of its size: the process's own parallelism is untouched.
    const Environment env(make_default_environment(64));
    Scene scene;
    scene.spheres.push_back({});
    RenderSettings s = small(32);
    s.runtime.threads = 1;
    int max_seen = 0;
    s.runtime.progress = [&](int, int) { max_seen = std::max(max_seen, tbb::this_task_arena::max_concurrency()); };
    const int before = tbb::this_task_arena::max_concurrency();
    render(scene, env, s);
    EXPECT_EQ(max_seen, 1) << "progress is reported from inside the render's one-thread arena";
    EXPECT_EQ(tbb::this_task_arena::max_concurrency(), before);
}

TEST(Render, ProgressNeverStepsBackwards) {
    // Tiles finish on several threads; their count is taken and reported under one lock.
    const Environment env(make_default_environment(64));
    Scene scene;
    scene.spheres.push_back({});
    RenderSettings s = small(256); // 256 tiles
    s.runtime.threads = 2;
    std::vector<int> seen;
    s.runtime.progress = [&](int done, int total) {
        EXPECT_EQ(total, 256);
        seen.push_back(done);
    };
    render(scene, env, s);
    ASSERT_EQ(seen.size(), 256u);
    for (std::size_t i = 0; i < seen.size(); ++i) EXPECT_EQ(seen[i], int(i) + 1);
}
