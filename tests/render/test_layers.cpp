// The layers rendered beside the beauty (Film::layers, --aov): their identities (the beauty is
// the sum of the two light layers) and, on the analytic sphere, their closed forms.
#include "sphere_view.h"

#include <glance/core/error.h>
#include <glance/fresnel/fresnel.h>
#include <glance/render/render.h>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace glance;

namespace {
constexpr int kSize = 96;
constexpr double kPiD = std::numbers::pi, kFov = 40.0, kDistance = 4.0;

RenderSettings sphere_settings(std::vector<Layer> layers) {
    RenderSettings s;
    s.film.width = s.film.height = kSize;
    s.film.spp = 1;
    s.film.layers = std::move(layers);
    s.camera.position = {0, 0, float(kDistance)};
    s.camera.fov_deg = float(kFov);
    s.look.fresnel = parse_fresnel_model("exact");
    return s;
}

RenderedLayers render_sphere(const RenderSettings& s, const Environment& env) {
    Scene scene;
    scene.spheres.push_back({});
    const SceneAccel accel(scene);
    return render_layers(accel, env, ValidSettings(s));
}

struct Hit {
    bool hit = false, edge = false;
    glm::dvec3 p{0.0}, n{0.0};
    double t = 0, cos_i = 0;
};
Hit closed_form(int px, int py) {
    const test::SphereView v = test::sphere_view(px, py, kSize, kFov, kDistance);
    Hit h;
    h.edge = std::abs(v.impact - 1.0) < 0.05;
    if (!v.hit) return h;
    h.hit = true;
    h.t = v.t;
    h.p = h.n = v.point();
    h.cos_i = glm::dot(h.n, -v.dir);
    return h;
}
} // namespace

TEST(Layers, BeautyIsTheSumOfTheBlinnPhongAndMirrorLayers) {
    Scene scene;
    scene.meshes.push_back(make_teapot());
    const Environment env(make_default_environment(256));
    for (const char* blend : {"schlick", "exact"})
        for (const bool filter : {false, true}) {
            if (filter && std::string(blend) == "schlick") continue;
            RenderSettings s;
            s.film.width = s.film.height = 64;
            s.film.spp = 4;
            s.film.background.kind = Background::Kind::Transparent;
            s.film.layers = {Layer::BlinnPhong, Layer::Mirror, Layer::Alpha};
            s.look.fresnel = parse_fresnel_model(blend);
            s.look.shadows = true;
            if (filter) s.look.polarizer_deg = 20.0f;
            ValidSettings valid(s);
            Camera cam = frame_bounds(scene.bounds(), 40.0f, 1.0f);
            valid.set_camera(cam);
            const SceneAccel accel(scene);
            const RenderedLayers r = render_layers(accel, env, valid);
            int covered = 0;
            for (int y = 0; y < 64; ++y)
                for (int x = 0; x < 64; ++x) {
                    const float alpha = r.beauty.at(x, y)[3];
                    ASSERT_EQ(alpha, r.layers[2].at(x, y)[0]);
                    if (alpha > 0) ++covered;
                    for (int k = 0; k < 3; ++k) {
                        // The beauty is straight (its mean over the hits); the layers are means over all samples.
                        const float sum = r.layers[0].at(x, y)[k] + r.layers[1].at(x, y)[k];
                        ASSERT_NEAR(r.beauty.at(x, y)[k] * alpha, sum, 1e-5f * std::max(1.0f, sum)) << x << "," << y;
                    }
                }
            EXPECT_GT(covered, 500);
        }
}

TEST(Layers, OnTheSphereFresnelNormalPositionAndDepthAreTheirClosedForms) {
    const Environment env(make_default_environment(128));
    RenderSettings s = sphere_settings({Layer::Fresnel, Layer::FresnelS, Layer::FresnelP, Layer::Normal, Layer::Position,
                                        Layer::Depth, Layer::MaterialId, Layer::LightVisibility});
    const RenderedLayers r = render_sphere(s, env);
    ASSERT_EQ(r.layers.size(), 8u);
    EXPECT_EQ(r.layers[0].channels, 3);
    EXPECT_EQ(r.layers[5].channels, 1);
    int hits = 0;
    for (int py = 0; py < kSize; ++py)
        for (int px = 0; px < kSize; ++px) {
            const Hit h = closed_form(px, py);
            if (h.edge) continue;
            if (!h.hit) {
                EXPECT_TRUE(std::isinf(r.layers[5].at(px, py)[0])); // depth of the background
                EXPECT_EQ(r.layers[6].at(px, py)[0], -1.0f);
                EXPECT_EQ(r.layers[0].at(px, py)[0], 0.0f);
                continue;
            }
            ++hits;
            const float c = float(h.cos_i);
            const fresnel::Polarized<float> sp = fresnel::dielectric_sp(c, 1.5f);
            EXPECT_NEAR(r.layers[0].at(px, py)[1], fresnel::dielectric(c, 1.5f), 2e-5);
            EXPECT_NEAR(r.layers[1].at(px, py)[2], sp.s, 2e-5);
            EXPECT_NEAR(r.layers[2].at(px, py)[0], sp.p, 2e-5);
            for (int k = 0; k < 3; ++k) {
                EXPECT_NEAR(r.layers[3].at(px, py)[k], h.n[k], 1e-4);
                EXPECT_NEAR(r.layers[4].at(px, py)[k], h.p[k], 1e-4);
            }
            EXPECT_NEAR(r.layers[5].at(px, py)[0], h.t, 1e-4);
            EXPECT_EQ(r.layers[6].at(px, py)[0], 0.0f); // a sphere has no file material
            EXPECT_EQ(r.layers[7].at(px, py)[0], 1.0f); // no shadows asked for: lit
        }
    EXPECT_GT(hits, 1000);
}

TEST(Layers, UvAndMaterialIdComeFromTheMesh) {
    Scene scene;
    Mesh m;
    m.positions = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
    m.normals.assign(4, glm::vec3(0, 0, 1));
    m.indices = {0, 1, 2, 0, 2, 3};
    m.uvs = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};
    m.material = 2;
    scene.meshes.push_back(m);
    RenderSettings s = sphere_settings({Layer::Uv, Layer::MaterialId});
    s.camera.fov_deg = 20.0f; // the square fills the image
    const SceneAccel accel(scene);
    const RenderedLayers r = render_layers(accel, Environment(make_default_environment(64)), ValidSettings(s));
    const double half = kDistance * std::tan(0.5 * 20.0 * kPiD / 180.0);
    for (int py = 0; py < kSize; py += 7)
        for (int px = 0; px < kSize; px += 7) {
            const double x = (2.0 * (px + 0.5) / kSize - 1.0) * half, y = (1.0 - 2.0 * (py + 0.5) / kSize) * half;
            EXPECT_NEAR(r.layers[0].at(px, py)[0], 0.5 * (x + 1), 1e-4);
            EXPECT_NEAR(r.layers[0].at(px, py)[1], 0.5 * (1 - y), 1e-4);
            EXPECT_EQ(r.layers[1].at(px, py)[0], 3.0f);
        }
}

TEST(LayersBadInput, DuplicatesUnknownNamesAndOutputVariablesAreRefused) {
    RenderSettings s = sphere_settings({Layer::Depth, Layer::Depth});
    EXPECT_THROW(validate(s), Error);
    s.film.layers = {Layer::Depth};
    s.look.aov = Aov::Fresnel;
    EXPECT_THROW(validate(s), Error);
    try {
        parse_layer("normals");
        ADD_FAILURE();
    } catch (const Error& e) {
        EXPECT_EQ(e.field(), "aov");
        EXPECT_NE(e.problem().find("light_visibility"), std::string::npos); // the names are listed
    }
    for (const LayerInfo& l : layer_table()) EXPECT_EQ(parse_layer(l.name), l.layer);
}
