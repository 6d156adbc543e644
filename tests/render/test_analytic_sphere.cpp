// The analytic scene: a unit sphere under a synthetic map whose radiance encodes direction,
// rendered by the glance program to PFM and compared with the image computed here from the
// conventions alone (lat-long mapping, pinhole camera through pixel centres, mirror direction,
// exact Fresnel written independently as sin/tan of angle sums).
#include "support.h"

#include <glance/image/image.h>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace {
constexpr double kPi = std::numbers::pi;
constexpr int kSize = 160;
constexpr double kFov = 40.0, kDistance = 4.0;

glm::dvec3 radiance_of(glm::dvec3 d) { return 0.5 + 0.5 * d; } // the map's defining function

// Hecht, Optics, Eqs. 4.42–4.43 in angle form, unpolarized, air to glass.
double fresnel_angle_form(double cos_i, double eta) {
    const double ti = std::acos(std::clamp(cos_i, 0.0, 1.0));
    if (ti < 1e-6) return std::pow((eta - 1) / (eta + 1), 2);
    const double tt = std::asin(std::sin(ti) / eta);
    const double s = std::sin(ti - tt) / std::sin(ti + tt), p = std::tan(ti - tt) / std::tan(ti + tt);
    return 0.5 * (s * s + p * p);
}

void write_direction_map(const std::string& path) {
    const int w = 1024, h = 512;
    glance::Image img(w, h, 3);
    for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i) {
            // Texel (i, j) is centred at ((i + 0.5)/W, (j + 0.5)/H); u = 0.5 + atan2(z, x)/2π, v = acos(y)/π.
            const double theta = kPi * (j + 0.5) / h, phi = 2 * kPi * ((i + 0.5) / w - 0.5);
            const glm::dvec3 d(std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi));
            const glm::dvec3 c = radiance_of(d);
            for (int k = 0; k < 3; ++k) img.at(i, j)[k] = float(c[k]);
        }
    glance::write_image(path, img);
}

struct Psnr {
    double sphere = 0, background = 0;
};

Psnr compare(const glance::Image& got, bool exact) {
    double se_s = 0, se_b = 0;
    long n_s = 0, n_b = 0;
    const double tan_half = std::tan(0.5 * kFov * kPi / 180.0);
    for (int py = 0; py < kSize; ++py)
        for (int px = 0; px < kSize; ++px) {
            // Camera at (0, 0, 4) looking at the origin, +Y up; pixel centres, square image.
            const double sx = (2.0 * (px + 0.5) / kSize - 1.0) * tan_half, sy = (1.0 - 2.0 * (py + 0.5) / kSize) * tan_half;
            const glm::dvec3 o(0, 0, kDistance), d = glm::normalize(glm::dvec3(sx, sy, -1.0));
            const double b = glm::dot(o, d), disc = b * b - (glm::dot(o, o) - 1.0);
            const double miss_distance = std::sqrt(std::max(0.0, glm::dot(o, o) - b * b)); // ray to centre
            if (std::abs(miss_distance - 1.0) < 0.06) continue; // the silhouette: two pixels either side
            glm::dvec3 expect;
            const bool hit = disc > 0;
            if (hit) {
                const glm::dvec3 p = o + (-b - std::sqrt(disc)) * d, n = p, v = -d;
                const double c = glm::dot(n, v);
                const glm::dvec3 r = 2.0 * c * n - v;
                expect = (exact ? fresnel_angle_form(c, 1.5) : 1.0) * radiance_of(r);
            } else {
                expect = radiance_of(d);
            }
            const float* g = got.at(px, py);
            for (int k = 0; k < 3; ++k) {
                const double e2 = std::pow(double(g[k]) - expect[k], 2);
                (hit ? se_s : se_b) += e2;
            }
            ++(hit ? n_s : n_b);
        }
    EXPECT_GT(n_s, 1000);
    EXPECT_GT(n_b, 1000);
    return {10 * std::log10(1.0 / (se_s / (3.0 * n_s))), 10 * std::log10(1.0 / (se_b / (3.0 * n_b)))};
}

void render_and_check(const std::string& blend, bool exact) {
    test::ScratchDir dir;
    write_direction_map(dir / "dirs.pfm");
    const auto r = test::run_glance("render sphere --env '" + dir / "dirs.pfm" + "' --blend " + blend +
                                    " --diffuse 0,0,0 --specular 0,0,0 --spp 1 --size 160x160 --fov 40"
                                    " --camera-pos 0,0,4 --look-at 0,0,0 --quiet -o '" + dir / "out.pfm" + "'");
    ASSERT_EQ(r.status, 0) << r.err;
    const glance::Image got = glance::load_image(dir / "out.pfm");
    ASSERT_EQ(got.width, kSize);
    const Psnr p = compare(got, exact);
    EXPECT_GT(p.sphere, 40.0) << blend;
    EXPECT_GT(p.background, 40.0) << blend;
}
} // namespace

TEST(AnalyticSphere, PureMirrorMatchesTheConventions) { render_and_check("constant:1", false); }

TEST(AnalyticSphere, ExactFresnelMatchesTheConventions) { render_and_check("exact", true); }

TEST(AnalyticSphere, AMirroredMapWouldFail) {
    // Guards the test itself: the same comparison against a map mirrored in u must fail.
    test::ScratchDir dir;
    write_direction_map(dir / "dirs.pfm");
    glance::Image img = glance::load_image(dir / "dirs.pfm");
    for (int j = 0; j < img.height; ++j)
        for (int i = 0; i < img.width / 2; ++i)
            for (int k = 0; k < 3; ++k) std::swap(img.at(i, j)[k], img.at(img.width - 1 - i, j)[k]);
    glance::write_image(dir / "mirrored.pfm", img);
    const auto r = test::run_glance("render sphere --env '" + dir / "mirrored.pfm" +
                                    "' --blend constant:1 --diffuse 0,0,0 --specular 0,0,0 --spp 1 --size 160x160"
                                    " --fov 40 --camera-pos 0,0,4 --look-at 0,0,0 --quiet -o '" + dir / "out.pfm" + "'");
    ASSERT_EQ(r.status, 0) << r.err;
    const Psnr p = compare(glance::load_image(dir / "out.pfm"), false);
    EXPECT_LT(p.background, 30.0);
}
