// Maps with huge texels: the light is still found at the brightest texel, and the light, the
// ambient SH, the statistics and a render stay finite.
#include "glance/env/env.h"
#include "glance/render/render.h"
#include "glance/scene/scene.h"

#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace {

bool finite(glm::vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

glance::Image sky_with(int w, int h, float level) {
    glance::Image img(w, h, 3);
    std::fill(img.pixels.begin(), img.pixels.end(), level);
    return img;
}

void set(glance::Image& img, int x, int y, float v) {
    for (int c = 0; c < 3; ++c) img.at(x, y)[c] = v;
}

glm::vec3 texel_direction(int x, int y, int w, int h) { return glance::uv_to_direction({(x + 0.5f) / w, (y + 0.5f) / h}); }

void expect_finite_environment(const glance::Environment& env) {
    const glance::EnvLight& l = env.light();
    EXPECT_TRUE(finite(l.direction));
    EXPECT_TRUE(finite(l.irradiance));
    EXPECT_TRUE(finite(l.colour()));
    EXPECT_TRUE(std::isfinite(l.intensity()));
    EXPECT_TRUE(std::isfinite(l.solid_angle));
    const glance::EnvStats& s = env.stats();
    EXPECT_TRUE(std::isfinite(s.min_luminance) && std::isfinite(s.max_luminance));
    EXPECT_TRUE(std::isfinite(s.dynamic_range_stops) && std::isfinite(s.sky_level));
    for (const glm::vec3 n : {glm::vec3(0, 1, 0), glm::vec3(0, -1, 0), glm::vec3(1, 0, 0), glm::normalize(glm::vec3(1, 1, 1))}) {
        EXPECT_TRUE(finite(env.ambient_irradiance(n)));
        EXPECT_TRUE(finite(env.radiance(n)));
    }
}

} // namespace

TEST(EnvFinite, HugeTexelsKeepTheLightAtTheBrightest) {
    constexpr int w = 64, h = 32;
    glance::Image img = sky_with(w, h, 1.0f);
    set(img, 20, 10, 1e30f);
    set(img, 45, 20, 3e38f); // the brightest: its 5 × 5 blur alone used to overflow to inf
    const glance::Environment env(img);
    expect_finite_environment(env);
    EXPECT_GT(glm::dot(env.light().direction, texel_direction(45, 20, w, h)), 0.9999f);
    EXPECT_GT(env.light().intensity(), 1e28f);
    EXPECT_EQ(env.stats().replaced_texels, 3) << "the three channels of the 3e38 texel were lowered";
    EXPECT_EQ(env.stats().max_luminance, 0x1p104f) << "to the largest radiance a map keeps";
    EXPECT_EQ(env.image().at(20, 10)[0], 1e30f) << "texels below the limit are kept";
}

TEST(EnvFinite, EveryTexelAtFloatMaxStaysFinite) {
    glance::Image img = sky_with(32, 16, std::numeric_limits<float>::max());
    const glance::Environment env(img);
    expect_finite_environment(env);
    EXPECT_EQ(env.stats().replaced_texels, 32 * 16 * 3);
    // Shading with the whole Blinn-Phong layer and Fresnel, and a render of the sphere.
    glance::RenderSettings s;
    s.film.width = s.film.height = 8;
    s.film.spp = 16;
    s.look.shadows = true;
    const glance::ShadingInputs in = glance::resolve_shading(s.look, env);
    const glm::vec3 view(0, 0, 1);
    for (const glm::vec3 n : {glm::vec3(0, 0, 1), glm::normalize(glm::vec3(1, 1, 1))})
        EXPECT_TRUE(finite(glance::shade(in, n, view, env.radiance(glance::mirror_direction(n, view)), 1.0f)));
    const glance::Scene scene = glance::load_scene("sphere");
    s.camera = glance::frame_bounds(scene.bounds(), 40.0f, 1.0f);
    const glance::Image out = glance::render(scene, env, s);
    for (const float v : out.pixels) ASSERT_TRUE(std::isfinite(v));
}

TEST(EnvFinite, AHugeRotationKeepsTheLightFiniteAndShadowsTraceable) {
    // fuzz_render_options: --env-rotate 2e38 made the angle in radians overflow to inf, the light
    // direction NaN, and a shadow ray with it abort in Embree's ray.valid() assertion.
    const glance::Image img = sky_with(32, 16, 1.0f);
    for (const float deg : {2e38f, -3e38f, 1e30f, 7200.0f + 30.0f}) {
        const glance::Environment env(img, deg);
        const glm::vec3 d = env.light().direction;
        ASSERT_TRUE(finite(d)) << deg;
        EXPECT_NEAR(glm::length(d), 1.0f, 1e-5f) << deg;
        glance::RenderSettings s;
        s.film.width = s.film.height = 8;
        s.film.spp = 1;
        s.look.shadows = true;
        const glance::Scene scene = glance::load_scene("sphere");
        s.camera = glance::frame_bounds(scene.bounds(), 40.0f, 1.0f);
        for (const float v : glance::render(scene, env, s).pixels) ASSERT_TRUE(std::isfinite(v)) << deg;
    }
    // A whole number of turns is no turn at all, to the bit.
    EXPECT_EQ(glance::Environment(img, 720.0f + 30.0f).light().direction, glance::Environment(img, 30.0f).light().direction);
}
