// The polarizing filter (--polarizer, glance/render/shading.h shade_layers_polarized) against its closed
// form on the analytic sphere, written here from the conventions of docs/FRESNEL.md alone: the
// camera basis projected per ray, s = normalize(N × V), Malus's law on each part, R_s and R_p in
// Hecht's angle form.
#include "sphere_view.h"

#include <glance/core/error.h>
#include <glance/fresnel/fresnel.h>
#include <glance/render/render.h>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

using namespace glance;

namespace {
constexpr int kSize = 160;
constexpr double kPiD = std::numbers::pi, kFov = 40.0, kDistance = 4.0, kEta = 1.5;

Environment white_map() {
    Image img(64, 32, 3);
    std::fill(img.pixels.begin(), img.pixels.end(), 1.0f);
    return Environment(std::move(img));
}

Scene unit_sphere() {
    Scene s;
    s.spheres.push_back({});
    return s;
}

RenderSettings mirror_only(std::optional<float> deg, int spp = 1) {
    RenderSettings s;
    s.film.width = s.film.height = kSize;
    s.film.spp = spp;
    s.camera.position = {0, 0, float(kDistance)};
    s.camera.fov_deg = float(kFov);
    s.look.material.diffuse = s.look.material.specular = glm::vec3(0.0f);
    s.look.material.surface = DielectricIndex{float(kEta)};
    s.look.fresnel = parse_fresnel_model("exact");
    s.look.polarizer_deg = deg;
    return s;
}

// Hecht, Optics, Eqs. 4.42–4.43: r_s = −sin(θi − θt)/sin(θi + θt), r_p = tan(θi − θt)/tan(θi + θt).
struct Rsp {
    double s, p;
};
Rsp hecht(double cos_i, double eta) {
    const double ti = std::acos(std::clamp(cos_i, 0.0, 1.0));
    if (ti < 1e-6) {
        const double r = std::pow((eta - 1) / (eta + 1), 2);
        return {r, r};
    }
    const double tt = std::asin(std::sin(ti) / eta);
    const double s = std::sin(ti - tt) / std::sin(ti + tt), p = std::tan(ti - tt) / std::tan(ti + tt);
    return {s * s, p * p};
}

// What a pixel centre sees on the sphere, from the geometry alone.
struct PixelGeometry {
    bool hit = false, silhouette = false;
    double cos_i = 0, cos_alpha = 0; ///< N·V, and the filter axis · s for the given angle
};
PixelGeometry geometry(int px, int py, double deg) {
    const test::SphereView view = test::sphere_view(px, py, kSize, kFov, kDistance);
    PixelGeometry g;
    g.silhouette = std::abs(view.impact - 1.0) < 0.03;
    if (!view.hit) return g;
    g.hit = true;
    const glm::dvec3 n = view.point(), v = -view.dir;
    g.cos_i = glm::dot(n, v);
    const glm::dvec3 right(1, 0, 0), up(0, 1, 0);
    const glm::dvec3 r = glm::normalize(right - glm::dot(right, v) * v);
    glm::dvec3 u = up - glm::dot(up, v) * v - glm::dot(up, r) * r; // Gram–Schmidt: on up's side by construction
    u = glm::normalize(u);
    const double t = deg * kPiD / 180.0;
    const glm::dvec3 axis = std::cos(t) * r + std::sin(t) * u;
    const glm::dvec3 s = glm::cross(n, v);
    g.cos_alpha = glm::length(s) > 0 ? glm::dot(axis, glm::normalize(s)) : 1.0;
    return g;
}

double expected(const PixelGeometry& g) {
    if (!g.hit) return 0.5; // the white map through the filter
    const Rsp r = hecht(g.cos_i, kEta);
    const double c2 = g.cos_alpha * g.cos_alpha;
    return 0.5 * (r.s * c2 + r.p * (1 - c2));
}
} // namespace

TEST(Polarizer, SphereUnderAWhiteMapIsTheClosedForm) {
    const Scene scene = unit_sphere();
    const Environment env = white_map();
    for (const double deg : {0.0, 30.0, 90.0, 135.0, -60.0}) {
        const Image img = render(scene, env, mirror_only(float(deg)));
        double se = 0;
        long n = 0;
        for (int py = 0; py < kSize; ++py)
            for (int px = 0; px < kSize; ++px) {
                const PixelGeometry g = geometry(px, py, deg);
                if (g.silhouette) continue;
                for (int k = 0; k < 3; ++k) se += std::pow(double(img.at(px, py)[k]) - expected(g), 2);
                n += 3;
            }
        const double psnr = 10 * std::log10(1.0 / (se / double(n)));
        EXPECT_GT(psnr, 60.0) << "filter at " << deg << " degrees";
    }
}

TEST(Polarizer, MirrorVanishesAtBrewstersAngleWhereOnlyPPassesAndNowhereElse) {
    const Scene scene = unit_sphere();
    const Environment env = white_map();
    const double brewster = std::atan(kEta); // 56.31 degrees
    const Image img = render(scene, env, mirror_only(0.0f));
    int near_ring = 0, elsewhere = 0;
    for (int py = 0; py < kSize; ++py)
        for (int px = 0; px < kSize; ++px) {
            const PixelGeometry g = geometry(px, py, 0.0);
            if (!g.hit || g.silhouette) continue;
            const double theta = std::acos(g.cos_i), value = img.at(px, py)[0];
            const bool p_only = std::abs(g.cos_alpha) < 0.03;
            if (p_only && std::abs(theta - brewster) < 0.5 * kPiD / 180) {
                EXPECT_LT(value, 2e-4) << px << "," << py;
                ++near_ring;
            } else if (std::abs(theta - brewster) > 5 * kPiD / 180 || std::abs(g.cos_alpha) > 0.3) {
                EXPECT_GT(value, 5e-4) << px << "," << py; // R_s > 0 everywhere, R_p only at Brewster's angle
                ++elsewhere;
            }
        }
    EXPECT_GE(near_ring, 2);
    EXPECT_GT(elsewhere, 5000);
}

TEST(Polarizer, TurningTheFilterBy90DegreesSwapsSAndP) {
    const Scene scene = unit_sphere();
    const Environment env = white_map();
    RenderSettings s0 = mirror_only(0.0f), s90 = mirror_only(90.0f);
    s0.film.layers = {Layer::FresnelS, Layer::FresnelP};
    const SceneAccel accel(scene);
    const RenderedLayers r0 = render_layers(accel, env, ValidSettings(s0));
    const Image i90 = render(accel, env, s90);
    // Along the horizontal diameter s is vertical: 0 degrees passes p only and 90 s only; along
    // the vertical diameter the other way round.
    int checked = 0;
    for (int i = 4; i < kSize - 4; ++i) {
        for (const bool horizontal : {true, false}) {
            const int px = horizontal ? i : kSize / 2, py = horizontal ? kSize / 2 : i;
            const PixelGeometry g = geometry(px, py, 0.0);
            if (!g.hit || g.silhouette) continue;
            const float rs = r0.layers[0].at(px, py)[0], rp = r0.layers[1].at(px, py)[0];
            const float at0 = r0.beauty.at(px, py)[0], at90 = i90.at(px, py)[0];
            const double c2 = g.cos_alpha * g.cos_alpha;
            ASSERT_NEAR(at0, 0.5 * (rs * c2 + rp * (1 - c2)), 1e-5);
            ASSERT_NEAR(at90, 0.5 * (rp * c2 + rs * (1 - c2)), 1e-5);
            ++checked;
        }
    }
    EXPECT_GT(checked, 100);
}

TEST(Polarizer, MeanOfComplementaryFiltersIsHalfTheUnfilteredImage) {
    Scene scene = unit_sphere();
    scene.spheres.push_back({glm::vec3(1.2f, -0.6f, 0.8f), 0.5f});
    const Environment env(make_default_environment(256));
    for (const char* material : {"", "gold"}) {
        RenderSettings s = mirror_only(std::nullopt, 4);
        s.look.material = Material{}; // the default Blinn-Phong layer too
        if (*material) apply_named_material(s.look.material, material);
        s.look.shadows = true;
        const Image plain = render(scene, env, s);
        for (const float deg : {0.0f, 37.0f}) {
            s.look.polarizer_deg = deg;
            const Image a = render(scene, env, s);
            s.look.polarizer_deg = deg + 90.0f;
            const Image b = render(scene, env, s);
            double worst = 0;
            for (std::size_t i = 0; i < plain.pixels.size(); ++i) {
                const double mean = 0.5 * (double(a.pixels[i]) + double(b.pixels[i])), half = 0.5 * double(plain.pixels[i]);
                worst = std::max(worst, std::abs(mean - half) / std::max(half, 1e-3));
            }
            EXPECT_LT(worst, 1e-5) << material << " " << deg;
        }
        s.look.polarizer_deg.reset();
    }
}

// Without a filter the plain render and the layered one (which carries the filter's code) agree
// bit for bit.
TEST(Polarizer, WithoutAFilterThePlainAndTheLayeredPathsAgree) {
    const Scene scene = unit_sphere();
    const Environment env(make_default_environment(128));
    RenderSettings s = mirror_only(std::nullopt);
    s.look.material = Material{};
    const Image a = render(scene, env, s);
    s.film.layers = {Layer::Mirror}; // the layered path computes the same beauty
    const SceneAccel accel(scene);
    const RenderedLayers b = render_layers(accel, env, ValidSettings(s));
    EXPECT_EQ(a.pixels, b.beauty.pixels);
}

TEST(PolarizerBadInput, FormsWithoutAnSPSplitAreRefused) {
    for (const char* form : {"schlick", "constant:0.5", "cook-torrance", "f82-tint"}) {
        RenderSettings s = mirror_only(0.0f);
        s.look.fresnel = parse_fresnel_model(form);
        if (std::string(form) == "f82-tint") apply_named_material(s.look.material, "gold");
        try {
            validate(s);
            ADD_FAILURE() << form << " accepted";
        } catch (const Error& e) {
            EXPECT_EQ(e.field(), "polarizer");
            EXPECT_NE(std::string(e.problem()).find("exact"), std::string::npos) << e.problem();
        }
    }
    RenderSettings s = mirror_only(0.0f);
    apply_named_material(s.look.material, "gold");
    EXPECT_NO_THROW(validate(s)); // exact on a conductor has R_s and R_p
    for (const float bad : {std::nanf(""), 400.0f, -1e30f}) {
        s.look.polarizer_deg = bad;
        EXPECT_THROW(validate(s), Error);
    }
}
