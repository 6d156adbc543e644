// Finite numbers out of every image writer: the tone map is in [0, 1] for every float (inf and
// NaN included), the PNG encoder never indexes past its table, and the linear writers (.exr,
// .pfm, .hdr) never write NaN or infinity, whatever the pixels and the exposure.
#include "glance/image/image.h"
#include "support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr float kMax = std::numeric_limits<float>::max();
const float kNaN = std::numeric_limits<float>::quiet_NaN();

// The values that used to reach lround as NaN: overflow of ACES (x² past float's range), +inf,
// NaN, and their negatives.
const std::vector<float> kHostile = {kInf, -kInf, kNaN, kMax, -kMax, 1e38f, 3e38f, 1e20f, 1.1e19f, 1e19f, -1e20f,
                                     std::numeric_limits<float>::denorm_min(), 0.0f, -0.0f, 0.5f, 1.0f, 2.0f};

glance::Image hostile_image(int channels) {
    glance::Image img(int(kHostile.size()), 2, channels);
    for (int x = 0; x < img.width; ++x)
        for (int y = 0; y < 2; ++y)
            for (int c = 0; c < channels; ++c) img.at(x, y)[c] = kHostile[(x + y + c) % kHostile.size()];
    return img;
}

// The Narkowicz ACES fit as tonemap.cpp had it, for the values that were finite.
float aces_before(float v) {
    const float x = 0.6f * v;
    return std::clamp(x * (2.51f * x + 0.03f) / (x * (2.43f * x + 0.59f) + 0.14f), 0.0f, 1.0f);
}

} // namespace

TEST(FiniteImage, ToneMapIsInTheUnitIntervalForEveryFloat) {
    for (auto op : {glance::ToneMap::None, glance::ToneMap::Reinhard, glance::ToneMap::Aces}) {
        for (const float v : kHostile) {
            const float t = glance::tone_map(v, op);
            EXPECT_TRUE(std::isfinite(t) && t >= 0.0f && t <= 1.0f) << v << " -> " << t;
        }
        EXPECT_EQ(glance::tone_map(kInf, op), 1.0f);
        EXPECT_EQ(glance::tone_map(kMax, op), 1.0f);
        EXPECT_EQ(glance::tone_map(1e20f, op), 1.0f);
        EXPECT_EQ(glance::tone_map(-kInf, op), 0.0f);
        EXPECT_EQ(glance::tone_map(kNaN, op), 0.0f);
        // Monotone over the whole positive range, by octaves up to FLT_MAX.
        float prev = 0.0f;
        for (float v = 1e-30f; std::isfinite(v); v *= 2.0f) {
            const float t = glance::tone_map(v, op);
            EXPECT_GE(t, prev) << v;
            prev = t;
        }
    }
}

TEST(FiniteImage, ToneMapKeepsItsFormerValuesWhereTheyWereFinite) {
    for (float v = 1e-6f; v < 1e18f; v *= 1.37f) {
        EXPECT_EQ(glance::tone_map(v, glance::ToneMap::Aces), aces_before(v)) << v;
        EXPECT_EQ(glance::tone_map(v, glance::ToneMap::Reinhard), v / (1.0f + v)) << v;
        EXPECT_EQ(glance::tone_map(v, glance::ToneMap::None), std::min(v, 1.0f)) << v;
    }
}

TEST(FiniteImage, SrgbEncodingOfNaNIsZero) {
    EXPECT_EQ(glance::linear_to_srgb(kNaN), 0.0f);
    EXPECT_NEAR(glance::linear_to_srgb(kInf), 1.0f, 1e-6f);
    EXPECT_EQ(glance::linear_to_srgb(-kInf), 0.0f);
}

TEST(FiniteImage, PngOfHostilePixelsAndExposure) {
    test::ScratchDir d;
    for (const int channels : {3, 4})
        for (const float exposure : {0.0f, 64.0f, -64.0f, 1000.0f})
            for (auto op : {glance::ToneMap::None, glance::ToneMap::Reinhard, glance::ToneMap::Aces}) {
                const glance::Image img = hostile_image(channels);
                const std::string out = d / "h.png";
                ASSERT_NO_THROW(glance::write_image(out, img, {.exposure = exposure, .tone_map = op}));
                const glance::Image back = glance::load_image(out);
                ASSERT_EQ(back.width, img.width);
                for (std::size_t i = 0; i < back.pixels.size(); ++i) {
                    const float v = back.pixels[i];
                    ASSERT_TRUE(std::isfinite(v) && v >= 0.0f && v <= 1.0f) << i;
                    const float in = img.pixels[i];
                    if (std::isnan(in)) {
                        EXPECT_EQ(v, 0.0f) << "NaN is written as 0";
                    }
                    if (in == kInf) {
                        EXPECT_EQ(v, 1.0f) << "inf as the brightest code";
                    }
                }
            }
}

TEST(FiniteImage, LinearWritersNeverWriteNaNOrInfinity) {
    test::ScratchDir d;
    for (const char* ext : {".exr", ".pfm", ".hdr"})
        for (const float exposure : {0.0f, 64.0f}) {
            const glance::Image img = hostile_image(3);
            const std::string out = d / (std::string("h") + ext);
            ASSERT_NO_THROW(glance::write_image(out, img, {.exposure = exposure})) << ext;
            const glance::Image back = glance::load_image(out);
            ASSERT_EQ(back.pixels.size(), img.pixels.size()) << ext;
            const bool rgbe = std::string(ext) == ".hdr";
            for (std::size_t i = 0; i < back.pixels.size(); ++i) {
                const float in = img.pixels[i] * std::exp2(exposure), v = back.pixels[i];
                ASSERT_TRUE(std::isfinite(v)) << ext << " value " << i << " from " << img.pixels[i];
                // RGBE shares one exponent per pixel, so beside a huge channel a 0 reads back as
                // half a mantissa step: only finiteness and sign are checked there.
                if (rgbe) {
                    EXPECT_GE(v, 0.0f) << ext;
                }
                if (std::isnan(in) && !rgbe) {
                    EXPECT_EQ(v, 0.0f) << ext;
                }
                if (in == kInf) {
                    EXPECT_GT(v, 1e38f) << ext << ": an overflowed pixel stays the brightest";
                }
                if (in == -kInf && !rgbe) {
                    EXPECT_EQ(v, -kMax) << ext;
                }
                if (std::isfinite(in) && !rgbe) {
                    EXPECT_EQ(v, in) << ext << ": finite values are kept exactly";
                }
            }
        }
    // RGBA to EXR: alpha is never scaled, and sanitised the same way.
    glance::Image rgba = hostile_image(4);
    glance::write_image(d / "a.exr", rgba, {.exposure = 64.0f});
    for (const float v : glance::load_image(d / "a.exr").pixels) EXPECT_TRUE(std::isfinite(v));
}
