#include "support.h"

#include <glance/env/env.h>
#include <glance/core/error.h>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include <tbb/task_arena.h>

#include <cmath>
#include <cstring>
#include <optional>
#include <limits>
#include <numbers>
#include <random>
#include <set>

using glance::Environment;
using glance::Image;

namespace {
constexpr float kPi = std::numbers::pi_v<float>;

Image constant_map(int w, int h, float v) {
    Image img(w, h, 3);
    std::fill(img.pixels.begin(), img.pixels.end(), v);
    return img;
}

// A map whose radiance is a smooth function of direction, built from the convention alone.
template <class Fn> Image map_of(int w, int h, Fn&& fn) {
    Image img(w, h, 3);
    for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i) {
            const float theta = kPi * (float(j) + 0.5f) / float(h), phi = 2.0f * kPi * ((float(i) + 0.5f) / float(w) - 0.5f);
            const glm::vec3 d(std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi));
            const glm::vec3 c = fn(d);
            img.at(i, j)[0] = c.x;
            img.at(i, j)[1] = c.y;
            img.at(i, j)[2] = c.z;
        }
    return img;
}

void expect_vec_near(glm::vec3 a, glm::vec3 b, float tol) {
    EXPECT_NEAR(a.x, b.x, tol);
    EXPECT_NEAR(a.y, b.y, tol);
    EXPECT_NEAR(a.z, b.z, tol);
}
} // namespace

TEST(EnvConvention, AxesLandWhereBlenderAndThreeJsPutThem) {
    const auto uv = [](float x, float y, float z) { return glance::direction_to_uv({x, y, z}); };
    EXPECT_NEAR(uv(1, 0, 0).x, 0.5f, 1e-6);   // the panorama's centre faces +X
    EXPECT_NEAR(uv(1, 0, 0).y, 0.5f, 1e-6);
    EXPECT_NEAR(uv(0, 0, -1).x, 0.25f, 1e-6); // the default camera looks toward −Z: u = 0.25
    EXPECT_NEAR(uv(0, 0, 1).x, 0.75f, 1e-6);
    EXPECT_NEAR(uv(0, 1, 0).y, 0.0f, 1e-6);   // row 0 is straight up
    EXPECT_NEAR(uv(0, -1, 0).y, 1.0f, 1e-6);
    for (float u = 0.05f; u < 1.0f; u += 0.1f)
        for (float v = 0.05f; v < 1.0f; v += 0.1f) {
            const glm::vec2 back = glance::direction_to_uv(glance::uv_to_direction({u, v}));
            EXPECT_NEAR(back.x, u, 1e-5);
            EXPECT_NEAR(back.y, v, 1e-5);
        }
}

TEST(EnvConvention, TexelSolidAnglesCoverTheSphere) {
    double total = 0.0;
    for (int j = 0; j < 256; ++j) total += 512 * glance::texel_solid_angle(j, 512, 256);
    EXPECT_NEAR(total, 4.0 * std::numbers::pi, 1e-9);
}

TEST(EnvLookup, TexelCentresAndWrapInU) {
    Image img(4, 2, 3);
    for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 4; ++i) img.at(i, j)[0] = float(i + 10 * j);
    const Environment env(img);
    const glm::vec3 centre = glance::uv_to_direction({(1 + 0.5f) / 4, 0.25f});
    EXPECT_NEAR(env.radiance(centre).x, 1.0f, 1e-4);
    // At u = 0 (the −X seam) the lookup blends the last and first columns.
    EXPECT_NEAR(env.radiance(glance::uv_to_direction({0.0f, 0.25f})).x, 1.5f, 1e-3);
}

// The render places every lookup first and fetches it later (render.cpp, shade_samples): the
// footprint must stay inside the map for any direction, wrap at the seam, and weigh in [0, 1].
TEST(EnvLookup, FootprintsStayInsideTheMapAndWrapAtTheSeam) {
    const Image img = map_of(7, 3, [](glm::vec3 d) { return 0.5f + 0.5f * d; });
    const Environment env(img, 33.0f);
    const std::size_t last = img.pixels.size() - 3; // the offset of the last texel
    std::mt19937 rng(7);
    std::normal_distribution<float> g;
    for (int k = 0; k < 20000; ++k) {
        const glm::vec3 d = k < 6 ? glm::vec3(k == 0 ? 1 : k == 1 ? -1 : 0, k == 2 ? 1 : k == 3 ? -1 : 0, k == 4 ? 1 : k == 5 ? -1 : 0)
                                  : glm::vec3(g(rng), g(rng), g(rng));
        const glance::EnvFootprint f = env.footprint(d);
        for (const std::size_t t : {f.t00, f.t10, f.t01, f.t11}) {
            ASSERT_LE(t, last) << k;
            ASSERT_EQ(t % 3, 0u) << k;
        }
        ASSERT_TRUE(f.tx >= 0.0f && f.tx <= 1.0f && f.ty >= 0.0f && f.ty <= 1.0f) << k;
        ASSERT_EQ(env.fetch(f), env.radiance(d)) << k; // the two halves are the lookup, bit for bit
    }
    const Environment plain(img);
    const glance::EnvFootprint seam = plain.footprint(glance::uv_to_direction({0.01f, 0.5f}));
    EXPECT_EQ(seam.t00 / 3 % 7, 6u); // the last column …
    EXPECT_EQ(seam.t10 / 3 % 7, 0u); // … blended with the first
}

// The batch (SIMD lanes, render.cpp's path) and the scalar lookup are one definition: the same
// footprint bit for bit, for odd directions too, with and without a turn, any count.
TEST(EnvLookup, BatchFootprintsAreTheScalarOnesBitForBit) {
    const Image img = map_of(64, 32, [](glm::vec3 d) { return 0.5f + 0.5f * d; });
    const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
    std::vector<glm::vec3> dirs = {{0, 0, 0}, {1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1},
                                   {-1, 0, -0.0f}, {-1, 0, 1e-30f}, {nan, 0, 0}, {0, nan, 1}, {inf, 1, 0}, {inf, inf, -inf}, {1e30f, -1e30f, 3}};
    std::mt19937 rng(11);
    std::normal_distribution<float> g;
    while (dirs.size() < 1003) dirs.push_back(glm::normalize(glm::vec3(g(rng), g(rng), g(rng))));
    const auto same = [](const glance::EnvFootprint& a, const glance::EnvFootprint& b) {
        return a.t00 == b.t00 && a.t10 == b.t10 && a.t01 == b.t01 && a.t11 == b.t11 &&
               std::memcmp(&a.tx, &b.tx, sizeof(float)) == 0 && std::memcmp(&a.ty, &b.ty, sizeof(float)) == 0;
    };
    for (const float deg : {0.0f, 41.0f, -170.0f}) {
        const Environment env(img, deg);
        for (const std::size_t count : {dirs.size(), std::size_t(3), std::size_t(0)}) {
            std::vector<glance::EnvFootprint> batch(count);
            env.footprints(std::span(dirs.data(), count), batch.data());
            for (std::size_t i = 0; i < count; ++i) ASSERT_TRUE(same(batch[i], env.footprint(dirs[i]))) << deg << " " << i;
        }
    }
}

TEST(EnvLookup, RotationTurnsTheMapAboutY) {
    const Image img = map_of(256, 128, [](glm::vec3 d) { return 0.5f + 0.5f * d; });
    const Environment plain(img), turned(img, 90.0f);
    // Turning by +90° about +Y carries what was toward +X to −Z.
    expect_vec_near(turned.radiance({0, 0, -1}), plain.radiance({1, 0, 0}), 2e-3f);
    expect_vec_near(turned.radiance({1, 0, 0}), plain.radiance({0, 0, 1}), 2e-3f);
}

TEST(EnvLookup, RotatedEqualsConstructingTurned) {
    const glm::vec3 sun = glm::normalize(glm::vec3(-0.3f, 0.5f, 0.8f));
    const Image img = map_of(256, 128, [&](glm::vec3 d) { return glm::vec3(glm::dot(d, sun) > 0.999f ? 500.0f : 0.5f + 0.4f * d.x); });
    const Environment plain(img, 10.0f);
    for (const float deg : {0.0f, 37.5f, -200.0f, 725.0f}) {
        const Environment fresh(img, deg), turned = plain.rotated(deg);
        EXPECT_EQ(turned.rotation(), fresh.rotation()) << deg;
        EXPECT_EQ(turned.light().direction, fresh.light().direction) << deg; // bit for bit
        EXPECT_EQ(turned.light().irradiance, fresh.light().irradiance) << deg;
        for (const glm::vec3 d : {glm::vec3(1, 0, 0), glm::vec3(0.3f, 0.6f, -0.74f)}) {
            EXPECT_EQ(turned.radiance(d), fresh.radiance(d)) << deg;
            EXPECT_EQ(turned.ambient_irradiance(d), fresh.ambient_irradiance(d)) << deg;
        }
    }
    EXPECT_THROW((void)plain.rotated(std::numeric_limits<float>::infinity()), glance::Error);
}

// The map's analysis runs over rows in parallel and sums across rows in row order: one thread
// and all threads give the same bits (a sum reordered by the scheduler would not, in general).
TEST(EnvLight, AnalysisIsTheSameOnOneThreadAsOnAll) {
    Image img = glance::make_default_environment(512);
    for (std::size_t k = 0; k < img.pixels.size(); k += 7) img.pixels[k] *= 1.0f + float(k % 13) / 5.0f; // texture
    std::optional<Environment> one;
    tbb::task_arena(1).execute([&] { one.emplace(img); });
    const Environment all(img);
    for (int c = 0; c < 3; ++c) {
        EXPECT_EQ(one->light().direction[c], all.light().direction[c]);
        EXPECT_EQ(one->light().irradiance[c], all.light().irradiance[c]);
        for (int k = 0; k < 9; ++k) EXPECT_EQ(one->ambient_sh().coeffs[k][c], all.ambient_sh().coeffs[k][c]) << k;
    }
    EXPECT_EQ(one->stats().sky_level, all.stats().sky_level);
    EXPECT_EQ(one->stats().dynamic_range_stops, all.stats().dynamic_range_stops);
    EXPECT_GT(all.ambient_sh().coeffs[0].x, 0.0f);
    // And the default map itself, generated over rows in parallel.
    Image in_one;
    tbb::task_arena(1).execute([&] { in_one = glance::make_default_environment(512); });
    EXPECT_EQ(in_one.pixels, glance::make_default_environment(512).pixels);
}

TEST(EnvLight, FindsTheDiskNotTheHotPixel) {
    const glm::vec3 sun = glm::normalize(glm::vec3(-0.3f, 0.5f, 0.8f));
    const float cos_r = std::cos(2.0f * kPi / 180.0f);
    Image img = map_of(512, 256, [&](glm::vec3 d) { return glm::vec3(glm::dot(d, sun) > cos_r ? 1000.0f : 0.5f); });
    img.at(400, 40)[0] = img.at(400, 40)[1] = img.at(400, 40)[2] = 4000.0f; // one hot texel, 4× the disk
    const Environment env(img);
    EXPECT_GT(glm::dot(env.light().direction, sun), std::cos(0.5f * kPi / 180.0f));
    // Its irradiance is the disk's: 1000 · 2π(1 − cos 2°), within texel quantisation.
    const float expected = 1000.0f * 2.0f * kPi * (1.0f - cos_r);
    EXPECT_NEAR(env.light().irradiance.x, expected, 0.1f * expected);
    EXPECT_NEAR(env.light().colour().x, 1.0f, 1e-3);
}

TEST(EnvLight, AmbientOfUniformMapIsPi) {
    const Environment env(constant_map(128, 64, 1.0f));
    // The light's 10° cone is taken out of the ambient and given to the light instead.
    for (glm::vec3 n : {glm::vec3(0, 1, 0), glm::vec3(1, 0, 0), glm::vec3(0, 0, -1)}) {
        const float total = env.ambient_irradiance(n).x + env.light().irradiance.x * std::max(glm::dot(n, env.light().direction), 0.0f);
        EXPECT_NEAR(total, kPi, 0.06f);
    }
}

TEST(EnvLight, HemisphereIrradianceIsLinearInCosine) {
    // Sky of radiance 1 over a black ground: E(n) = π (1 + n_y) / 2 exactly, and nine SH bands
    // represent it exactly. The light region is tiny (near the zenith) for this map.
    const Environment env(map_of(256, 128, [](glm::vec3 d) { return glm::vec3(d.y > 0 ? 1.0f : 0.0f); }));
    const auto e = [&](glm::vec3 n) {
        return env.ambient_irradiance(n).x + env.light().irradiance.x * std::max(glm::dot(n, env.light().direction), 0.0f);
    };
    EXPECT_NEAR(e({0, 1, 0}), kPi, 0.05f);
    EXPECT_NEAR(e({1, 0, 0}), kPi / 2, 0.05f);
    EXPECT_NEAR(e({0, -1, 0}), 0.0f, 0.05f);
}

TEST(EnvDefault, SunIsAbout1e5TimesTheSky) {
    const Environment env(glance::make_default_environment());
    EXPECT_EQ(env.image().width, 1024);
    EXPECT_EQ(env.image().height, 512);
    const float ratio = env.stats().max_luminance / env.radiance({1, 0.02f, 0}).y;
    EXPECT_GT(ratio, 3e4f);
    EXPECT_LT(ratio, 3e5f);
    EXPECT_GT(env.stats().dynamic_range_stops, 15.0f);
    EXPECT_GT(env.light().direction.y, 0.3f) << "the sun is up";
    EXPECT_GT(env.light().direction.z, 0.0f) << "behind the default camera, lighting the model's front";
    EXPECT_GT(env.light().intensity(), 3.0f * env.stats().sky_level * kPi) << "the sun outshines the sky";
}

TEST(EnvLdr, ClipsAtTheSkyAnd8Bits) {
    const Environment hdr(glance::make_default_environment(256));
    const Environment ldr = hdr.to_ldr();
    const float sky = hdr.stats().sky_level;
    std::set<float> levels;
    for (const float v : ldr.image().pixels) {
        EXPECT_LE(v, sky * 1.0001f);
        levels.insert(v);
    }
    EXPECT_LE(levels.size(), 256u) << "quantized to 8 bits";
    EXPECT_LT(ldr.light().intensity(), 0.05f * hdr.light().intensity()) << "the 8-bit sun loses its energy";
    // Below the sky level the map is kept, up to 8-bit rounding.
    const glm::vec3 d(0.0f, -0.5f, -0.866f);
    EXPECT_NEAR(ldr.radiance(d).x, hdr.radiance(d).x, 0.02f * sky);
}

TEST(EnvBadInput, NonFiniteAndNegativeRadianceIsReplacedAndCounted) {
    Image img = constant_map(16, 8, 1.0f);
    img.pixels[0] = std::nanf("");
    img.pixels[5] = INFINITY;
    img.pixels[9] = -3.0f;
    const Environment env(img);
    EXPECT_EQ(env.stats().replaced_texels, 3);
    for (const float v : env.image().pixels) EXPECT_TRUE(std::isfinite(v) && v >= 0.0f);
}

TEST(EnvBadInput, MissingFileIsAnError) {
    try {
        glance::load_environment("/nonexistent/sky.exr");
        FAIL();
    } catch (const glance::Error& e) {
        EXPECT_NE(std::string(e.what()).find("/nonexistent/sky.exr"), std::string::npos);
    }
    EXPECT_THROW(Environment(constant_map(4, 2, 1.0f), std::nanf("")), glance::Error);
}

TEST(EnvSharedData, CityLightMatchesTheDataReadme) {
    SKIP_WITHOUT_SHARED_DATA("env/city.hdr");
    const Environment env = glance::load_environment(test::shared_data("env/city.hdr"));
    // ../shared/data/README.md: brightest pixel toward (0.545, 0.739, 0.396); E_sun (3.03, 2.79, 1.94).
    EXPECT_GT(glm::dot(env.light().direction, glm::normalize(glm::vec3(0.545f, 0.739f, 0.396f))), std::cos(2.0f * kPi / 180.0f));
    EXPECT_NEAR(env.light().irradiance.x, 3.03f, 0.45f);
    EXPECT_NEAR(env.light().irradiance.z, 1.94f, 0.3f);
    EXPECT_GT(env.stats().dynamic_range_stops, 14.0f);
}

TEST(EnvSharedData, EveryMapLoadsWithALight) {
    for (const char* name : {"city", "sunrise", "studio", "interior"})
        for (const char* ext : {".hdr", ".exr"}) {
            const std::string path = test::shared_data(std::string("env/") + name + ext);
            if (!std::filesystem::exists(path)) GTEST_SKIP() << "no " << path;
            const Environment env = glance::load_environment(path);
            EXPECT_GT(env.light().intensity(), 0.0f) << path;
            EXPECT_NEAR(glm::length(env.light().direction), 1.0f, 1e-4) << path;
        }
}

TEST(EnvConvention, FastLookupMappingAgreesWithTheExactOne) {
    float worst = 0.0f;
    for (int i = 0; i < 200; ++i)
        for (int j = 1; j < 100; ++j) { // at the poles u is arbitrary
            const glm::vec3 d = glance::uv_to_direction({(float(i) + 0.37f) / 200.0f, float(j) / 100.0f});
            const glm::vec2 a = glance::direction_to_uv(d), b = glance::direction_to_uv_fast(d);
            float du = std::abs(a.x - b.x);
            du = std::min(du, 1.0f - du); // u wraps
            worst = std::max({worst, du, std::abs(a.y - b.y)});
        }
    EXPECT_LT(worst, 4e-6f);
}
