// A model file's materials on the note's two layers (src/render/surface.cpp, docs/MATERIALS.md):
// each mapping against the one shading definition called with the inputs the table gives, the
// texture sampler's wrap and filter modes, the look's overrides, vertex colours and opacity.
#include <glance/core/error.h>
#include <glance/fresnel/fresnel.h>
#include <glance/render/render.h>
#include <glance/render/surface.h>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include <cmath>

using namespace glance;

namespace {
constexpr int kSize = 32;

// A unit quad in z = 0 facing +Z, filling the image from (0, 0, 4) with fov 20.
Mesh quad(int material) {
    Mesh m;
    m.positions = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
    m.normals.assign(4, glm::vec3(0, 0, 1));
    m.indices = {0, 1, 2, 0, 2, 3};
    m.uvs = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};
    m.material = material;
    return m;
}

RenderSettings settings(const char* blend = "constant:0") {
    RenderSettings s;
    s.film.width = s.film.height = kSize;
    s.film.spp = 1;
    s.camera.position = {0, 0, 4};
    s.camera.fov_deg = 20.0f;
    s.look.fresnel = parse_fresnel_model(blend);
    s.look.material.specular = glm::vec3(0.0f);
    return s;
}

Environment grey_map() {
    Image img(64, 32, 3);
    for (std::size_t i = 0; i < img.pixels.size(); ++i) img.pixels[i] = 0.5f + 0.25f * float((i / 3) % 7) / 7.0f;
    return Environment(std::move(img));
}

// The centre pixel's colour as shade() gives it with kd replaced (the view is along −Z there).
glm::vec3 expected_with(const Environment& env, const RenderSettings& s, glm::vec3 kd) {
    ShadingInputs in = resolve_shading(s.look, env);
    in.kd = kd;
    const glm::vec3 n(0, 0, 1), v = glm::normalize(glm::vec3(0.0f, 0.0f, 4.0f) - glm::vec3(0.0f)); // not exact at a pixel centre
    return shade(in, n, v, env.radiance(mirror_direction(n, v)), 1.0f);
}

glm::vec3 at(const Image& img, int x, int y) { return {img.at(x, y)[0], img.at(x, y)[1], img.at(x, y)[2]}; }
} // namespace

TEST(SurfaceTextureSampler, WrapModesAndFilters) {
    SurfaceTexture t;
    t.width = 4, t.height = 1;
    t.texels = {{0, 0, 0, 1}, {1, 0, 0, 1}, {2, 0, 0, 1}, {3, 0, 0, 1}};
    t.nearest = true;
    EXPECT_EQ(sample(t, {0.30f, 0.5f}).x, 1.0f);
    EXPECT_EQ(sample(t, {1.30f, 0.5f}).x, 1.0f);  // repeat
    EXPECT_EQ(sample(t, {-0.70f, 0.5f}).x, 1.0f); // repeat below 0
    t.wrap_s = SurfaceTexture::Wrap::ClampToEdge;
    EXPECT_EQ(sample(t, {1.30f, 0.5f}).x, 3.0f);
    EXPECT_EQ(sample(t, {-5.0f, 0.5f}).x, 0.0f);
    t.wrap_s = SurfaceTexture::Wrap::MirroredRepeat;
    EXPECT_EQ(sample(t, {1.30f, 0.5f}).x, 2.0f); // 1.3 mirrors to 0.7
    t.nearest = false;
    t.wrap_s = SurfaceTexture::Wrap::ClampToEdge;
    EXPECT_FLOAT_EQ(sample(t, {0.25f, 0.5f}).x, 0.5f); // halfway between texel centres 0.125 and 0.375
    EXPECT_FLOAT_EQ(sample(t, {0.125f, 0.5f}).x, 0.0f);
    EXPECT_FLOAT_EQ(sample(t, {1.0f, 0.5f}).x, 3.0f); // clamped to the edge texel
    t.wrap_s = SurfaceTexture::Wrap::Repeat;
    EXPECT_FLOAT_EQ(sample(t, {0.0f, 0.5f}).x, 1.5f); // the seam blends the last and first texels
    EXPECT_EQ(sample(t, {std::nanf(""), 0.5f}).x, 1.5f); // NaN uv reads as (0, 0)
}

TEST(SurfaceMaterials, ObjMaterialGivesKdKsAndShininess) {
    Scene scene;
    scene.meshes.push_back(quad(0));
    SurfaceMaterial m;
    m.name = "green";
    m.base_colour = {0.1f, 0.7f, 0.2f};
    m.specular = glm::vec3(0.0f);
    scene.materials.push_back(m);
    const Environment env = grey_map();
    RenderSettings s = settings();
    const Image img = render(scene, env, s);
    const glm::vec3 want = expected_with(env, s, m.base_colour), got = at(img, kSize / 2, kSize / 2);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(got[k], want[k], 2e-3f * want[k]) << k;
    // With --diffuse given, the look's colour on every mesh.
    s.look.overrides.diffuse = true;
    const glm::vec3 over = at(render(scene, env, s), kSize / 2, kSize / 2), look = expected_with(env, s, s.look.material.diffuse);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(over[k], look[k], 2e-3f * look[k]) << k;
}

TEST(SurfaceMaterials, TextureAndVertexColoursMultiplyTheBaseColour) {
    Scene scene;
    Mesh q = quad(0);
    q.colours.assign(4, glm::vec4(1.0f, 0.5f, 1.0f, 1.0f));
    scene.meshes.push_back(q);
    SurfaceTexture t;
    t.width = t.height = 2;
    t.texels = {{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}, {1, 1, 1, 1}}; // top-left red, top-right green, ...
    t.nearest = true;
    scene.textures.push_back(t);
    SurfaceMaterial m;
    m.base_colour = glm::vec3(0.8f);
    m.base_colour_texture = 0;
    m.specular = glm::vec3(0.0f);
    scene.materials.push_back(m);
    const Environment env = grey_map();
    const RenderSettings s = settings();
    const Image img = render(scene, env, s);
    // Lambertian under the same ambient everywhere (the quad is flat): colour ∝ kd per channel.
    const glm::vec3 white = at(img, 3 * kSize / 4, 3 * kSize / 4) / glm::vec3(0.8f, 0.4f, 0.8f);
    const glm::vec3 tl = at(img, kSize / 4, kSize / 4), tr = at(img, 3 * kSize / 4, kSize / 4), bl = at(img, kSize / 4, 3 * kSize / 4);
    EXPECT_NEAR(tl.x / white.x, 0.8f, 1e-3f);
    EXPECT_EQ(tl.y, 0.0f);
    EXPECT_NEAR(tr.y / white.y, 0.4f, 1e-3f); // green × the vertex colour's 0.5
    EXPECT_EQ(tr.x, 0.0f);
    EXPECT_NEAR(bl.z / white.z, 0.8f, 1e-3f);
    EXPECT_EQ(bl.y, 0.0f);
}

TEST(SurfaceMaterials, GltfMetalIsSchlickOnItsBaseColourAndRoughnessSetsTheLobe) {
    Scene scene;
    scene.meshes.push_back(quad(0));
    SurfaceMaterial m;
    m.gltf = true;
    m.base_colour = {1.0f, 0.5f, 0.25f};
    m.metallic = 1.0f;
    m.roughness = 0.7f;
    scene.materials.push_back(m);
    RenderSettings s = settings("exact");
    s.film.layers = {Layer::Fresnel};
    const SceneAccel accel(scene);
    const Environment env = grey_map();
    const RenderedLayers r = render_layers(accel, env, ValidSettings(s));
    // Near the centre c ≈ 1, so F ≈ F0 = the base colour (Schlick at c: F0 + (1 − F0)(1 − c)^5).
    const int mid = kSize / 2;
    const double tan_half = std::tan(10.0 * 3.14159265358979 / 180.0);
    const double sx = (2.0 * (mid + 0.5) / kSize - 1.0) * tan_half;
    const double c = 1.0 / std::sqrt(1.0 + 2 * sx * sx);
    for (int k = 0; k < 3; ++k)
        EXPECT_NEAR(r.layers[0].at(mid, mid)[k], fresnel::schlick(double(m.base_colour[k]), c), 1e-5) << k;
    // The table's inputs: kd = 0 for a metal; s = 2/α² − 2 with α = roughness²; ks = min(1, F0 (s + 8)/8).
    const float alpha = 0.7f * 0.7f, shininess = 2.0f / (alpha * alpha) - 2.0f;
    const std::vector<ResolvedSurface> resolved = resolve_surfaces(scene, s.look, resolve_shading(s.look, env));
    ASSERT_EQ(resolved.size(), 1u);
    EXPECT_EQ(resolved[0].shading.kd, glm::vec3(0.0f));
    EXPECT_FLOAT_EQ(resolved[0].shading.shininess, shininess);
    EXPECT_FLOAT_EQ(resolved[0].shading.ks.z, 0.25f * (shininess + 8.0f) / 8.0f);
    EXPECT_FLOAT_EQ(resolved[0].shading.ks.x, 1.0f);
    EXPECT_EQ(resolved[0].shading.fresnel.model, FresnelModel::Schlick);
    // A dielectric glTF material uses the render's own form at its index (KHR_materials_ior).
    scene.materials[0].metallic = 0.0f;
    scene.materials[0].ior = 1.45f;
    const auto dielectric = resolve_surfaces(scene, s.look, resolve_shading(s.look, env));
    EXPECT_EQ(dielectric[0].shading.fresnel.model, FresnelModel::Exact);
    EXPECT_FLOAT_EQ(dielectric[0].shading.fresnel.surface.eta.x, 1.45f);
    EXPECT_EQ(dielectric[0].shading.kd, m.base_colour);
}

TEST(SurfaceMaterials, OpacityScalesCoverageAndMaskCuts) {
    Scene scene;
    scene.meshes.push_back(quad(0));
    SurfaceMaterial m;
    m.opacity = 0.25f;
    scene.materials.push_back(m);
    RenderSettings s = settings();
    s.film.background.kind = Background::Kind::Transparent;
    const Environment env = grey_map();
    const Image blend = render(scene, env, s);
    EXPECT_FLOAT_EQ(blend.at(kSize / 2, kSize / 2)[3], 0.25f);
    const glm::vec3 colour = at(blend, kSize / 2, kSize / 2);
    scene.materials[0].opacity = 1.0f;
    const glm::vec3 opaque = at(render(scene, env, s), kSize / 2, kSize / 2);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(colour[k], opaque[k], 1e-6f); // straight colour: the same surface
    scene.materials[0].opacity = 0.4f;
    scene.materials[0].alpha_cutoff = 0.5f;
    EXPECT_EQ(render(scene, env, s).at(kSize / 2, kSize / 2)[3], 0.0f);
}

TEST(SurfaceMaterials, PolarizerIsRefusedOnAMetallicFileMaterial) {
    Scene scene;
    scene.meshes.push_back(quad(0));
    SurfaceMaterial m;
    m.name = "chrome";
    m.gltf = true;
    m.metallic = 1.0f;
    scene.materials.push_back(m);
    RenderSettings s = settings("exact");
    s.look.polarizer_deg = 10.0f;
    try {
        render(scene, grey_map(), s);
        ADD_FAILURE() << "accepted";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("material 'chrome'"), std::string::npos) << e.what();
    }
    s.look.overrides.surface = true; // --ior/--material given: the look's exact surface on every mesh
    EXPECT_NO_THROW(render(scene, grey_map(), s));
}

TEST(SurfaceMaterials, TextureAlphaCountsOnlyForBlendAndMask) {
    Scene scene;
    scene.meshes.push_back(quad(0));
    SurfaceTexture t;
    t.width = t.height = 1;
    t.texels = {{1, 1, 1, 0.3f}};
    scene.textures.push_back(t);
    SurfaceMaterial m;
    m.gltf = true;
    m.base_colour_texture = 0;
    scene.materials.push_back(m); // OPAQUE: alpha ignored (glTF 2.0 §3.9.4)
    RenderSettings s = settings();
    s.film.background.kind = Background::Kind::Transparent;
    const Environment env = grey_map();
    EXPECT_EQ(render(scene, env, s).at(kSize / 2, kSize / 2)[3], 1.0f);
    scene.materials[0].alpha_from_colour = true; // BLEND
    EXPECT_NEAR(render(scene, env, s).at(kSize / 2, kSize / 2)[3], 0.3f, 1e-6f);
    scene.materials[0].alpha_cutoff = 0.25f; // MASK: 0.3 passes the cut
    EXPECT_EQ(render(scene, env, s).at(kSize / 2, kSize / 2)[3], 1.0f);
}

TEST(SurfaceMaterials, AGivenSurfaceReplacesTheFilesMetalToo) {
    Scene scene;
    scene.meshes.push_back(quad(0));
    SurfaceMaterial m;
    m.gltf = true;
    m.metallic = 1.0f;
    m.base_colour = {0.9f, 0.6f, 0.3f};
    scene.materials.push_back(m);
    Look look = settings("exact").look;
    look.overrides.surface = true; // --ior 1.5
    const Environment env = grey_map();
    const auto r = resolve_surfaces(scene, look, resolve_shading(look, env));
    EXPECT_EQ(r[0].shading.kd, m.base_colour); // no metal left: kd is the base colour
    EXPECT_EQ(r[0].shading.fresnel.model, FresnelModel::Exact);
    EXPECT_FLOAT_EQ(r[0].shading.ks.x, std::min(1.0f, 0.04f * (r[0].shading.shininess + 8.0f) / 8.0f));
}

TEST(SurfaceTextureSampler, ATextureWhoseTexelsDoNotMatchItsSizeReadsWhite) {
    SurfaceTexture t;
    t.width = 4, t.height = 4;
    t.texels = {{0, 0, 0, 1}}; // a library-built texture short of texels
    EXPECT_EQ(sample(t, {0.5f, 0.5f}), glm::vec4(1.0f));
}

