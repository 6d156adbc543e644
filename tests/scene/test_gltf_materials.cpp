// glTF materials, textures, vertex attributes and cameras, from files built in memory: factors
// and KHR_materials_ior per primitive, baseColorTexture with its sampler decoded from sRGB,
// TEXCOORD_n and normalized COLOR_0, cameras placed by their nodes, and the example model.
#include "support.h"
#include "texture_support.h"

#include <glance/core/error.h>
#include <glance/io/file_access.h>
#include <glance/scene/scene.h>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>

namespace {

using nlohmann::json;

std::vector<unsigned char> bytes_of(const std::string& s) { return {s.begin(), s.end()}; }

// 2 x 2 RGB, sRGB codes on both sides of the EOTF's linear segment.
const std::vector<unsigned char> kPixels = {0, 10, 11, 128, 200, 255, 64, 1, 2, 3, 177, 51};

// A quad (4 vertices, 2 triangles) with uv sets 0 and 1, colours as normalized bytes and as
// floats, and a PNG, all in one buffer; bufferViews 0..6 and accessors 0..6 in that order.
struct QuadBuffer {
    std::string bytes;
    json views = json::array(), accessors = json::array();
    template <class T> void add(const std::vector<T>& values, json accessor) {
        while (bytes.size() % 4) bytes.push_back('\0');
        views.push_back({{"buffer", 0}, {"byteOffset", bytes.size()}, {"byteLength", values.size() * sizeof(T)}});
        bytes.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
        accessor["bufferView"] = views.size() - 1;
        accessors.push_back(accessor);
    }
    QuadBuffer() {
        add(std::vector<float>{0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0},
            {{"componentType", 5126}, {"count", 4}, {"type", "VEC3"}, {"min", {0, 0, 0}}, {"max", {1, 1, 0}}});
        add(std::vector<std::uint16_t>{0, 1, 2, 0, 2, 3}, {{"componentType", 5123}, {"count", 6}, {"type", "SCALAR"}});
        add(std::vector<float>{0, 1, 1, 1, 1, 0, 0.25f, 0.5f}, {{"componentType", 5126}, {"count", 4}, {"type", "VEC2"}});
        add(std::vector<std::uint8_t>{255, 128, 0, 51, 0, 0, 0, 255, 1, 2, 3, 4, 255, 255, 255, 255},
            {{"componentType", 5121}, {"normalized", true}, {"count", 4}, {"type", "VEC4"}});
        add(std::vector<float>{0.5f, 0.5f, 0.5f, 0.5f, 0.5f, 0.5f, 0.5f, 0.5f}, {{"componentType", 5126}, {"count", 4}, {"type", "VEC2"}});
        add(std::vector<float>{0.1f, 0.2f, 0.3f, 1, 1, 1, 0, 0, 0, 0.5f, 0.5f, 0.5f},
            {{"componentType", 5126}, {"count", 4}, {"type", "VEC3"}});
        const std::string png = test::png_of(2, 2, 3, kPixels);
        while (bytes.size() % 4) bytes.push_back('\0');
        views.push_back({{"buffer", 0}, {"byteOffset", bytes.size()}, {"byteLength", png.size()}});
        bytes += png;
    }
};

/// The quad as primitives of one mesh on one node; the caller adds materials, textures, images.
// (Lists are built with json::array: nlohmann reads a braced list of one element as that element.)
json quad_gltf(const std::vector<json>& primitives) {
    const QuadBuffer b;
    json g = json::parse(R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}]})");
    json mesh = json::object();
    mesh["primitives"] = primitives;
    g["meshes"] = json::array({mesh});
    json buffer = json::object();
    buffer["byteLength"] = b.bytes.size();
    buffer["uri"] = "data:application/octet-stream;base64," + test::base64(b.bytes);
    g["buffers"] = json::array({buffer});
    g["bufferViews"] = b.views;
    g["accessors"] = b.accessors;
    return g;
}
json primitive(int material, json attributes = {{"POSITION", 0}}) {
    json p = {{"attributes", attributes}, {"indices", 1}};
    if (material >= 0) p["material"] = material;
    return p;
}

glance::Scene parse(const json& g, const glance::ReferencedFiles* files = nullptr) {
    return glance::parse_gltf(bytes_of(g.dump()), "m.gltf", false, files);
}
std::string error_of(const json& g, const glance::ReferencedFiles* files = nullptr) {
    return test::error_of([&] { parse(g, files); });
}

const std::string kPngDataUri = "data:image/png;base64," + test::base64(test::png_of(2, 2, 3, kPixels));

} // namespace

TEST(GltfMaterials, EachPrimitiveKeepsItsMaterialWithItsFactors) {
    json g = quad_gltf({primitive(1), primitive(0), primitive(-1)});
    g["extensionsUsed"] = json::array({"KHR_materials_ior"});
    g["extensionsRequired"] = json::array({"KHR_materials_ior"}); // implemented: accepted
    g["materials"] = json::parse(R"([
      {"name":"glass","alphaMode":"BLEND","extensions":{"KHR_materials_ior":{"ior":1.45}},
       "pbrMetallicRoughness":{"baseColorFactor":[0.1,0.2,0.3,0.4],"metallicFactor":0.25,"roughnessFactor":0.75}},
      {"name":"default","pbrMetallicRoughness":{"baseColorFactor":[1,1,1,0.5]}},
      {"name":"cut","alphaMode":"MASK","alphaCutoff":0.3,"pbrMetallicRoughness":{"baseColorFactor":[1,1,1,0.6]}},
      {"name":"zero","extensions":{"KHR_materials_ior":{"ior":0}}}])");
    const glance::Scene s = parse(g);
    ASSERT_EQ(s.meshes.size(), 3u);
    EXPECT_EQ(s.meshes[0].material, 1);
    EXPECT_EQ(s.meshes[1].material, 0);
    EXPECT_EQ(s.meshes[2].material, -1) << "a primitive without a material takes the render's look";
    ASSERT_EQ(s.materials.size(), 4u) << "every material, at its index, used or not";
    const glance::SurfaceMaterial& glass = s.materials[0];
    EXPECT_EQ(glass.name, "glass");
    EXPECT_TRUE(glass.gltf);
    EXPECT_EQ(glass.base_colour, glm::vec3(0.1f, 0.2f, 0.3f));
    EXPECT_EQ(glass.opacity, 0.4f) << "BLEND: alpha is coverage";
    EXPECT_FALSE(glass.alpha_cutoff);
    EXPECT_EQ(glass.metallic, 0.25f);
    EXPECT_EQ(glass.roughness, 0.75f);
    EXPECT_EQ(glass.ior, 1.45f);
    EXPECT_FALSE(glass.specular);
    EXPECT_FALSE(glass.shininess);
    const glance::SurfaceMaterial& def = s.materials[1];
    EXPECT_EQ(def.opacity, 1.0f) << "OPAQUE ignores the alpha";
    EXPECT_EQ(def.metallic, 1.0f) << "glTF's defaults";
    EXPECT_EQ(def.roughness, 1.0f);
    EXPECT_EQ(def.ior, 1.5f);
    EXPECT_EQ(s.materials[2].opacity, 0.6f);
    EXPECT_EQ(s.materials[2].alpha_cutoff, 0.3f);
    EXPECT_EQ(s.materials[3].ior, 0.0f) << "the schema's special value, kept";
    EXPECT_TRUE(s.textures.empty());
}

TEST(GltfMaterials, FactorsOutsideTheirRangesAreErrors) {
    const std::pair<std::string, std::string> cases[] = {
        {R"({"pbrMetallicRoughness":{"metallicFactor":1.5}})", "materials[0]: metallicFactor 1.5 is outside [0, 1]"},
        {R"({"pbrMetallicRoughness":{"roughnessFactor":-0.5}})", "materials[0]: roughnessFactor -0.5 is outside [0, 1]"},
        {R"({"pbrMetallicRoughness":{"baseColorFactor":[2,0,0,1]}})", "baseColorFactor 2 is outside [0, 1]"},
        {R"({"pbrMetallicRoughness":{"baseColorFactor":[1,0,0]}})", "materials[0]: baseColorFactor is not an array of 4 numbers"},
        {R"({"pbrMetallicRoughness":{"metallicFactor":"1"}})", "materials[0]: metallicFactor is not a number"},
        {R"({"alphaMode":"SOMETIMES"})", "alphaMode 'SOMETIMES' is not OPAQUE, MASK or BLEND"},
        {R"({"alphaMode":"MASK","alphaCutoff":-1})", "alphaCutoff -1 is not a finite number >= 0"},
        {R"({"extensions":{"KHR_materials_ior":{"ior":0.5}}})", "KHR_materials_ior's ior 0.5 is not 0 or in [1, 1000]"},
        {R"({"extensions":{"KHR_materials_ior":{"ior":"glass"}}})", "ior (not a number)"},
        // Issue 22: an extension that is not an object was accepted silently (its ior ignored).
        {R"({"extensions":{"KHR_materials_ior":5}})", "KHR_materials_ior is not an object"},
        {R"({"extensions":{"KHR_materials_ior":[1.45]}})", "KHR_materials_ior is not an object"},
        {R"({"extensions":5})", "extensions is not an object"},
        {R"({"pbrMetallicRoughness":5})", "pbrMetallicRoughness is not an object"},
        {R"({"pbrMetallicRoughness":{"baseColorTexture":{"index":3}}})", "refers to texture 3, which does not exist"},
        {R"({"pbrMetallicRoughness":{"baseColorTexture":{"index":-1}}})", "index -1 is not a whole number"},
    };
    for (const auto& [material, problem] : cases) {
        json g = quad_gltf({primitive(0)});
        g["materials"] = json::array({json::parse(material)});
        const std::string e = error_of(g);
        EXPECT_NE(e.find("m.gltf: "), std::string::npos) << material << ": " << e;
        EXPECT_NE(e.find(problem), std::string::npos) << material << ": " << e;
    }
    json g = quad_gltf({primitive(2)});
    g["materials"] = json::array({json::object()});
    EXPECT_NE(error_of(g).find("primitive refers to material 2, which does not exist"), std::string::npos);
}

TEST(GltfTextures, BaseColorTextureIsDecodedFromSrgbWithItsSampler) {
    json g = quad_gltf({primitive(0, {{"POSITION", 0}, {"TEXCOORD_0", 2}}), primitive(1, {{"POSITION", 0}, {"TEXCOORD_0", 2}}),
                        primitive(2, {{"POSITION", 0}, {"TEXCOORD_0", 2}})});
    g["materials"] = json::parse(R"([{"pbrMetallicRoughness":{"baseColorTexture":{"index":0}}},
      {"pbrMetallicRoughness":{"baseColorTexture":{"index":1}}}, {"pbrMetallicRoughness":{"baseColorTexture":{"index":0}}}])");
    g["samplers"] = json::parse(R"([{"wrapS":33071,"wrapT":33648,"magFilter":9728,"minFilter":9986}])");
    g["textures"] = json::parse(R"([{"source":0,"sampler":0},{"source":0}])");
    g["images"] = json::array({json{{"uri", kPngDataUri}}});
    const glance::Scene s = parse(g);
    ASSERT_EQ(s.textures.size(), 2u) << "one texture per glTF texture used";
    EXPECT_EQ(s.materials[0].base_colour_texture, 0);
    EXPECT_EQ(s.materials[1].base_colour_texture, 1);
    EXPECT_EQ(s.materials[2].base_colour_texture, 0) << "a texture two materials use is made once";
    const glance::SurfaceTexture& t = s.textures[0];
    EXPECT_EQ(t.name, "image 0");
    ASSERT_EQ(t.width, 2);
    ASSERT_EQ(t.height, 2);
    for (std::size_t i = 0; i < 4; ++i) {
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(t.texels[i][c], test::srgb_eotf(kPixels[i * 3 + std::size_t(c)]), 1e-6) << i;
        EXPECT_EQ(t.texels[i].a, 1.0f);
    }
    EXPECT_EQ(t.wrap_s, glance::SurfaceTexture::Wrap::ClampToEdge);
    EXPECT_EQ(t.wrap_t, glance::SurfaceTexture::Wrap::MirroredRepeat);
    EXPECT_TRUE(t.nearest);
    const glance::SurfaceTexture& d = s.textures[1];
    EXPECT_EQ(d.wrap_s, glance::SurfaceTexture::Wrap::Repeat) << "no sampler: repeat, linear";
    EXPECT_EQ(d.wrap_t, glance::SurfaceTexture::Wrap::Repeat);
    EXPECT_FALSE(d.nearest);
    EXPECT_EQ(d.texels, t.texels);
    // Bad sampler values are errors.
    g["samplers"][0]["wrapS"] = 1234;
    EXPECT_NE(error_of(g).find("samplers[0]: wrapS 1234 is not 33071"), std::string::npos);
    g["samplers"][0]["wrapS"] = 10497;
    g["samplers"][0]["magFilter"] = 9984;
    EXPECT_NE(error_of(g).find("magFilter 9984 is not 9728"), std::string::npos);
    g["samplers"][0]["magFilter"] = 9729;
    g["images"] = json::array({json{{"uri", "data:image/webp;base64,AAAA"}}});
    EXPECT_NE(error_of(g).find("images[0]: a data: URI of a media type other than image/png or image/jpeg"), std::string::npos);
    g["images"] = json::array({json{{"uri", "data:image/gif;base64,R0lGODlhAQABAAAAACw="}}});
    EXPECT_NE(error_of(g).find("m.gltf: image 0: not a PNG or JPEG image"), std::string::npos) << error_of(g);
}

TEST(GltfTextures, ImagesFromABufferViewAndFromFilesThroughThePolicy) {
    json g = quad_gltf({primitive(0, {{"POSITION", 0}, {"TEXCOORD_0", 2}})});
    g["materials"] = json::parse(R"([{"pbrMetallicRoughness":{"baseColorTexture":{"index":0}}},
                                     {"pbrMetallicRoughness":{"baseColorTexture":{"index":1}}}])");
    g["textures"] = json::parse(R"([{"source":0},{"source":1}])");
    g["images"] = json::parse(R"([{"bufferView":6,"mimeType":"image/png"},{"uri":"unused.png"}])");
    const glance::Scene s = parse(g);
    ASSERT_EQ(s.textures.size(), 1u) << "material 1 is unused: its image is never opened (here: no folder)";
    EXPECT_NEAR(s.textures[0].texels[3].g, test::srgb_eotf(kPixels[10]), 1e-6);

    // Files beside the model, in a simulated folder: read once however many textures use them.
    glance::MemoryFileSystem fs;
    fs.add_folder("/m");
    fs.add_folder("/m/sub");
    fs.add_file("/m/sub/t.png", bytes_of(test::png_of(2, 2, 3, kPixels)));
    fs.add_file("/secret.png", bytes_of(test::png_of(1, 1, 3, {9, 9, 9})));
    fs.add_link("/m/out.png", "/secret.png");
    fs.add_special("/m/fifo.png", glance::FileKind::Fifo);
    fs.add_file("/m/text.png", bytes_of("not an image"));
    const glance::ReferencedFiles refs(&fs, "/m", "m.gltf");
    g["images"] = json::parse(R"([{"uri":"sub/t.png"},{"uri":"./sub%2ft.png"}])");
    g["meshes"][0]["primitives"].push_back(primitive(1, {{"POSITION", 0}}));
    const glance::Scene f = parse(g, &refs);
    ASSERT_EQ(f.textures.size(), 2u);
    EXPECT_EQ(f.textures[0].name, "sub/t.png") << "named as the file writes it";
    EXPECT_EQ(f.textures[1].name, "./sub%2ft.png");
    EXPECT_EQ(f.textures[1].texels, f.textures[0].texels);
    EXPECT_EQ(fs.reads("/m/sub/t.png"), 2u) << "two images, one file: each image decoded once";
    const std::pair<std::string, std::string> cases[] = {
        {"../secret.png", "'..' leaves the model's folder"}, {"/secret.png", "an absolute path"},
        {"out.png", "not found in the model's folder"},   {"fifo.png", "a FIFO, not a regular file"},
        {"missing.png", "not found in the model's folder"},                      {"text.png", "not a PNG or JPEG image"},
        {"http://x/t.png", "a URI scheme"},
    };
    for (const auto& [uri, rule] : cases) {
        g["images"] = {{{"uri", uri}}, {{"uri", uri}}};
        const std::string e = error_of(g, &refs);
        EXPECT_NE(e.find("m.gltf: image 0 '"), std::string::npos) << uri << ": " << e;
        EXPECT_NE(e.find(rule), std::string::npos) << uri << ": " << e;
    }
    EXPECT_EQ(fs.reads("/secret.png"), 0u);
    g["images"] = {{{"uri", "sub/t.png"}}, {{"uri", "sub/t.png"}}};
    EXPECT_NE(error_of(g).find("image 'sub/t.png' is a file, and a model read from memory or standard input has no folder"),
              std::string::npos);
}

TEST(GltfAttributes, TexcoordsAndNormalizedColoursArePerVertex) {
    json g = quad_gltf({primitive(-1, {{"POSITION", 0}, {"TEXCOORD_0", 2}, {"COLOR_0", 3}}),
                        primitive(0, {{"POSITION", 0}, {"TEXCOORD_0", 2}, {"TEXCOORD_1", 4}, {"COLOR_0", 5}}),
                        primitive(-1, {{"POSITION", 0}})});
    g["materials"] = json::parse(R"([{"pbrMetallicRoughness":{"baseColorTexture":{"index":0,"texCoord":1}}}])");
    g["textures"] = json::parse(R"([{"source":0}])");
    g["images"] = json::array({json{{"uri", kPngDataUri}}});
    const glance::Scene s = parse(g);
    ASSERT_EQ(s.meshes.size(), 3u);
    const glance::Mesh& a = s.meshes[0];
    ASSERT_EQ(a.uvs.size(), 4u);
    EXPECT_EQ(a.uvs[3], glm::vec2(0.25f, 0.5f)) << "glTF's uvs as they are (v down)";
    ASSERT_EQ(a.colours.size(), 4u);
    EXPECT_EQ(a.colours[0], glm::vec4(1.0f, 128.0f / 255.0f, 0.0f, 0.2f)) << "normalized bytes: c / 255";
    EXPECT_EQ(a.colours[1], glm::vec4(0, 0, 0, 1));
    const glance::Mesh& b = s.meshes[1];
    EXPECT_EQ(b.uvs[0], glm::vec2(0.5f, 0.5f)) << "the set the base colour texture's texCoord names";
    EXPECT_EQ(b.colours[0], glm::vec4(0.1f, 0.2f, 0.3f, 1.0f)) << "VEC3 colours: alpha 1";
    EXPECT_TRUE(s.meshes[2].uvs.empty());
    EXPECT_TRUE(s.meshes[2].colours.empty());
    // Integers that are not normalized, and counts that do not match, are errors.
    json bad = g;
    bad["accessors"][3].erase("normalized");
    EXPECT_NE(error_of(bad).find("COLOR_0 must be float, or normalized unsigned byte or unsigned short"), std::string::npos);
    bad = g;
    bad["accessors"][2]["count"] = 3;
    EXPECT_NE(error_of(bad).find("TEXCOORD_0 has 3 elements for 4 vertices"), std::string::npos);
    bad = g;
    bad["accessors"][5]["type"] = "SCALAR";
    EXPECT_NE(error_of(bad).find("COLOR_0 accessor has the wrong type"), std::string::npos);
}

TEST(GltfCameras, ACameraIsPlacedByItsNodesTransforms) {
    // The camera's node: rotated 90 degrees about +Y under a parent translated by (1, 2, 3), so it
    // stands at (1, 2, 3) and looks along R_y(90°)(0, 0, -1) = (-1, 0, 0), up (0, 1, 0).
    json g = quad_gltf({primitive(-1)});
    const double h = std::sqrt(0.5);
    g["nodes"] = {{{"mesh", 0}, {"translation", {1, 2, 3}}, {"children", {1, 2, 3}}},
                  {{"camera", 0}, {"rotation", {0, h, 0, h}}, {"name", "node"}},
                  {{"camera", 1}, {"name", "node of unnamed"}},
                  {{"camera", 2}}};
    g["cameras"] = json::parse(R"([{"name":"Camera","type":"perspective","perspective":{"aspectRatio":1.7778,"yfov":0.3995,"znear":0.1,"zfar":100}},
      {"type":"perspective","perspective":{"yfov":1.0,"znear":0.1}},
      {"type":"perspective","perspective":{"yfov":0.5,"znear":0.1}}])");
    const glance::Scene s = parse(g);
    ASSERT_EQ(s.cameras.size(), 3u);
    const glance::SceneCamera& c = s.cameras[0];
    EXPECT_EQ(c.name, "Camera");
    const glm::vec3 p(1, 2, 3);
    EXPECT_NEAR(glm::length(c.camera.position - p), 0.0f, 1e-6f);
    const glm::vec3 forward = glm::normalize(c.camera.look_at - c.camera.position);
    EXPECT_NEAR(glm::length(forward - glm::vec3(-1, 0, 0)), 0.0f, 1e-6f);
    EXPECT_NEAR(glm::length(c.camera.look_at - c.camera.position), std::sqrt(14.0f), 1e-5f) << "as far ahead as from the origin";
    EXPECT_NEAR(glm::length(glm::normalize(c.camera.up) - glm::vec3(0, 1, 0)), 0.0f, 1e-6f);
    EXPECT_NEAR(c.camera.fov_deg, 0.3995 * 180.0 / std::numbers::pi, 1e-4);
    ASSERT_TRUE(c.aspect);
    EXPECT_FLOAT_EQ(*c.aspect, 1.7778f);
    EXPECT_EQ(s.cameras[1].name, "node of unnamed") << "an unnamed camera takes its node's name";
    EXPECT_FALSE(s.cameras[1].aspect);
    EXPECT_NEAR(glm::length(s.cameras[1].camera.look_at - s.cameras[1].camera.position -
                            std::sqrt(14.0f) * glm::vec3(0, 0, -1)),
                0.0f, 1e-5f)
        << "an unrotated camera looks along -Z";
    EXPECT_EQ(s.cameras[2].name, "camera 2");
    EXPECT_EQ(s.report.skipped_cameras, 0);
}

TEST(GltfCameras, OrthographicAndUnusableCamerasAreSkippedNotFatal) {
    json g = quad_gltf({primitive(-1)});
    g["nodes"] = {{{"mesh", 0}, {"children", {1, 2, 3, 4}}},
                  {{"camera", 0}},
                  {{"camera", 1}, {"scale", {0, 0, 0}}},
                  {{"camera", 2}},
                  {{"camera", 3}}};
    g["cameras"] = json::parse(R"([{"type":"orthographic","orthographic":{"xmag":1,"ymag":1,"znear":0.1,"zfar":10}},
      {"type":"perspective","perspective":{"yfov":0.5,"znear":0.1}},
      {"type":"perspective","perspective":{"yfov":3.14,"znear":0.1}},
      {"type":"perspective","perspective":{"yfov":0.5,"znear":0.1}}])");
    const glance::Scene s = parse(g);
    EXPECT_EQ(s.triangle_count(), 2u);
    ASSERT_EQ(s.cameras.size(), 1u) << "orthographic, a zero scale and a 179.9 degree fov are skipped";
    EXPECT_EQ(s.cameras[0].name, "camera 3");
    EXPECT_EQ(s.report.skipped_cameras, 3);
    g["nodes"][1]["camera"] = 7;
    EXPECT_NE(error_of(g).find("node refers to camera 7, which does not exist"), std::string::npos);
}

TEST(GltfExample, TheBlenderStyleModelLoadsWithItsMaterialsTextureAndCamera) {
    const glance::Scene s = glance::load_scene(std::string(GLANCE_TEST_DIR) + "/../examples/models/blender-style.gltf");
    ASSERT_EQ(s.meshes.size(), 2u);
    ASSERT_EQ(s.materials.size(), 2u);
    EXPECT_EQ(s.materials[0].name, "Blue");
    EXPECT_EQ(s.materials[0].metallic, 0.0f);
    EXPECT_EQ(s.materials[0].roughness, 0.5f);
    EXPECT_EQ(s.materials[0].ior, 1.45f);
    EXPECT_EQ(s.materials[1].name, "Checker");
    ASSERT_EQ(s.textures.size(), 1u);
    EXPECT_EQ(s.materials[1].base_colour_texture, 0);
    EXPECT_EQ(s.textures[0].name, "checker.png");
    EXPECT_EQ(s.textures[0].width, 64);
    EXPECT_EQ(s.textures[0].height, 64);
    for (const glance::Mesh& m : s.meshes) EXPECT_EQ(m.uvs.size(), m.positions.size()) << m.name;
    ASSERT_EQ(s.cameras.size(), 1u);
    EXPECT_EQ(s.cameras[0].name, "Camera");
    EXPECT_NEAR(*s.cameras[0].aspect, 1.7778f, 1e-4f);
    // Blender's default camera looks at the origin, where the models stand.
    const glance::Camera& c = s.cameras[0].camera;
    const glm::vec3 forward = glm::normalize(c.look_at - c.position), to_origin = glm::normalize(-c.position);
    EXPECT_GT(glm::dot(forward, to_origin), 0.99f);
    EXPECT_NO_THROW(glance::check_camera_placement(c, s.bounds()));
}

TEST(GltfExample, InfoListsMaterialsTexturesAndCameras) {
    const std::string model = std::string(GLANCE_TEST_DIR) + "/../examples/models/blender-style.gltf";
    const test::RunResult text = test::run_glance("info '" + model + "'");
    ASSERT_EQ(text.status, 0) << text.err;
    EXPECT_NE(text.out.find("material 0 'Blue'"), std::string::npos) << text.out;
    EXPECT_NE(text.out.find("ior 1.45"), std::string::npos) << text.out;
    EXPECT_NE(text.out.find("texture 0 'checker.png': 64x64"), std::string::npos) << text.out;
    EXPECT_NE(text.out.find("camera 0 'Camera'"), std::string::npos) << text.out;
    const test::RunResult j = test::run_glance("info --json '" + model + "'");
    ASSERT_EQ(j.status, 0) << j.err;
    const json info = json::parse(j.out);
    ASSERT_EQ(info["materials"].size(), 2u);
    EXPECT_EQ(info["materials"][0]["name"], "Blue");
    EXPECT_NEAR(info["materials"][0]["ior"].get<double>(), 1.45, 1e-6);
    EXPECT_TRUE(info["materials"][0]["texture"].is_null());
    EXPECT_EQ(info["materials"][1]["texture"], 0);
    EXPECT_EQ(info["textures"][0]["width"], 64);
    EXPECT_EQ(info["textures"][0]["wrap_s"], "repeat");
    EXPECT_EQ(info["cameras"][0]["name"], "Camera");
    EXPECT_NEAR(info["cameras"][0]["aspect"].get<double>(), 1.7778, 1e-4);
    EXPECT_EQ(info["skipped_cameras"], 0);
}
