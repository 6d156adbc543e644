#include <glance/error.h>
#include <glance/fresnel.h>
#include <glance/materials.h>
#include <glance/render.h>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include <cmath>

using namespace glance;

namespace {
Image constant_map(float v) {
    Image img(64, 32, 3);
    std::fill(img.pixels.begin(), img.pixels.end(), v);
    return img;
}
RenderSettings small(int size = 48) {
    RenderSettings s;
    s.width = s.height = size;
    s.spp = 1;
    s.camera.position = {0, 0, 4};
    return s;
}
} // namespace

TEST(Shade, BlinnPhongLayerIsExactlyZeroWithoutDiffuseAndSpecular) {
    const Environment env(make_default_environment(128));
    RenderSettings s;
    s.material.diffuse = s.material.specular = glm::vec3(0.0f);
    s.blend = parse_blend("constant:0");
    for (float a = 0.0f; a < 6.0f; a += 0.37f) {
        const glm::vec3 n = glm::normalize(glm::vec3(std::cos(a), 0.3f, std::sin(a)));
        EXPECT_EQ(shade(env, s, n, glm::normalize(n + glm::vec3(0, 0, 1)), 1.0f), glm::vec3(0.0f));
    }
}

TEST(Shade, WhiteFurnace) {
    // A white Lambertian surface (kd = 1, ks = 0, F = 0) under radiance 1 reflects radiance 1.
    const Environment env(constant_map(1.0f));
    RenderSettings s;
    s.material.diffuse = glm::vec3(1.0f);
    s.material.specular = glm::vec3(0.0f);
    s.blend = parse_blend("constant:0");
    for (glm::vec3 n : {env.light().direction, glm::vec3(0, 1, 0), glm::vec3(0, 0, 1), glm::vec3(-1, 0, 0)})
        EXPECT_NEAR(shade(env, s, n, n, 1.0f).x, 1.0f, 0.03f);
}

TEST(Shade, BlendIsTheFresnelOfTheViewAngle) {
    const Environment env(constant_map(2.0f));
    RenderSettings s;
    s.material.diffuse = s.material.specular = glm::vec3(0.0f);
    s.blend = parse_blend("exact");
    const glm::vec3 n(0, 0, 1);
    for (float t = 0.0f; t < 1.5f; t += 0.1f) {
        const glm::vec3 v(std::sin(t), 0.0f, std::cos(t));
        EXPECT_NEAR(shade(env, s, n, v, 1.0f).y, 2.0f * fresnel::dielectric(std::cos(t), 1.5f), 1e-5);
    }
    s.material.f0 = 0.04f;
    s.blend = parse_blend("schlick:0.5");
    EXPECT_NEAR(shade(env, s, n, glm::normalize(glm::vec3(1, 0, 1e-4f)), 1.0f).x, 2.0f * 0.5f, 1e-3);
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
    s.blend = parse_blend("constant:0");
    const auto mean = [](const Image& img) {
        double m = 0;
        for (float v : img.pixels) m += v;
        return m / double(img.pixels.size());
    };
    const double lit = mean(render(scene, env, s));
    s.shadows = true;
    const double shadowed = mean(render(scene, env, s));
    EXPECT_LT(shadowed, 0.8 * lit);
}

TEST(Render, TransparentBackgroundGivesCoverageAlpha) {
    const Environment env(make_default_environment(128));
    Scene scene;
    scene.spheres.push_back({});
    RenderSettings s = small();
    s.spp = 4;
    s.background.kind = Background::Kind::Transparent;
    const Image img = render(scene, env, s);
    ASSERT_EQ(img.channels, 4);
    EXPECT_EQ(img.at(0, 0)[3], 0.0f);
    EXPECT_EQ(img.at(24, 24)[3], 1.0f);
    s.background = {Background::Kind::Colour, glm::vec3(0.25f, 0.5f, 1.0f)};
    const Image solid = render(scene, env, s);
    EXPECT_EQ(solid.channels, 3);
    EXPECT_FLOAT_EQ(solid.at(0, 0)[2], 1.0f);
}

TEST(Render, DeterministicAcrossThreadCounts) {
    const Environment env(make_default_environment(128));
    const Scene scene = load_scene("torus");
    RenderSettings s = small(40);
    s.spp = 3; // n-rooks strata
    s.camera = frame_bounds(scene.bounds(), 40.0f, 1.0f);
    s.threads = 1;
    const Image one = render(scene, env, s);
    s.threads = 2;
    EXPECT_EQ(render(scene, env, s).pixels, one.pixels);
}

TEST(Render, CancelStopsWithAnError) {
    const Environment env(make_default_environment(64));
    Scene scene;
    scene.spheres.push_back({});
    RenderSettings s = small();
    const std::atomic<bool> stop{true};
    s.cancel = &stop;
    EXPECT_THROW(render(scene, env, s), Error);
}

TEST(RenderBadInput, SettingsOutOfRange) {
    RenderSettings s;
    s.width = 0;
    EXPECT_THROW(validate(s), Error);
    s = {};
    s.width = s.height = 32768; // 2^30 pixels: past the 2^28 limit, refused before allocation
    EXPECT_THROW(validate(s), Error);
    s = {};
    s.spp = 0;
    EXPECT_THROW(validate(s), Error);
    s = {};
    s.material.ior = -1.0f;
    EXPECT_THROW(validate(s), Error);
    s = {};
    s.material.f0 = 1.0f;
    EXPECT_THROW(validate(s), Error);
    s = {};
    s.material.diffuse.x = 2.0f;
    EXPECT_THROW(validate(s), Error);
    s = {};
    s.material.shininess = NAN;
    EXPECT_THROW(validate(s), Error);
}

TEST(Shade, NamedConductorUsesComplexFresnelPerChannel) {
    const Environment env(constant_map(1.0f));
    RenderSettings s;
    apply_named_material(s.material, "gold");
    s.material.diffuse = s.material.specular = glm::vec3(0.0f);
    s.blend = parse_blend("exact");
    const glm::vec3 n(0, 0, 1);
    const glm::vec3 c = shade(env, s, n, n, 1.0f);
    EXPECT_NEAR(c.x, fresnel::conductor(1.0f, 0.168f, 3.138f), 1e-5);
    EXPECT_NEAR(c.z, fresnel::conductor(1.0f, 1.508f, 1.879f), 1e-5);
    EXPECT_GT(c.x, c.z + 0.4f) << "gold is yellow";
    s.blend = parse_blend("cook-torrance");
    EXPECT_THROW(validate(s), Error) << "the closed form is for dielectrics";
    apply_named_material(s.material, "water");
    EXPECT_FALSE(s.material.conductor.has_value());
    EXPECT_FLOAT_EQ(s.material.ior, 1.333f);
    EXPECT_THROW(apply_named_material(s.material, "mithril"), Error);
}
