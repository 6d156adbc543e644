#include "support.h"

#include <glance/core/error.h>
#include <glance/scene/scene.h>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>

namespace {

std::string base64(const std::string& in) {
    static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    int val = 0, bits = -6;
    for (unsigned char c : in) {
        val = (val << 8) + c;
        bits += 8;
        while (bits >= 0) {
            out.push_back(t[(val >> bits) & 0x3F]);
            bits -= 6;
        }
    }
    if (bits > -6) out.push_back(t[((val << 8) >> (bits + 8)) & 0x3F]);
    while (out.size() % 4) out.push_back('=');
    return out;
}

// One triangle in a glTF buffer: 3 float positions and 3 ushort indices (+ 2 bytes padding).
std::string triangle_buffer() {
    const float pos[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    const std::uint16_t idx[4] = {0, 1, 2, 0};
    std::string b(reinterpret_cast<const char*>(pos), 36);
    b.append(reinterpret_cast<const char*>(idx), 8);
    return b;
}

std::string triangle_gltf_json(const std::string& uri, int pos_count = 3) {
    return R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],
      "nodes":[{"mesh":0,"translation":[0,0,5]}],
      "meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1}]}],
      "buffers":[{"byteLength":44)" + (uri.empty() ? std::string() : R"(,"uri":")" + uri + "\"") + R"(}],
      "bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":6}],
      "accessors":[{"bufferView":0,"componentType":5126,"count":)" + std::to_string(pos_count) +
           R"(,"type":"VEC3","min":[0,0,0],"max":[1,1,0]},
                   {"bufferView":1,"componentType":5123,"count":3,"type":"SCALAR"}]})";
}
} // namespace

TEST(Obj, QuadBecomesTwoTrianglesWithComputedNormals) {
    test::ScratchDir dir;
    test::write_bytes(dir / "quad.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n");
    const glance::Scene s = glance::load_scene(dir / "quad.obj");
    ASSERT_EQ(s.meshes.size(), 1u);
    EXPECT_EQ(s.triangle_count(), 2u);
    for (const glm::vec3 n : s.meshes[0].normals) EXPECT_NEAR(std::abs(n.z), 1.0f, 1e-6);
}

TEST(Obj, FileNormalsAreKept) {
    test::ScratchDir dir;
    test::write_bytes(dir / "t.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 2\nf 1//1 2//1 3//1\n");
    const glance::Scene s = glance::load_scene(dir / "t.obj");
    ASSERT_EQ(s.triangle_count(), 1u);
    EXPECT_FLOAT_EQ(s.meshes[0].normals[0].z, 1.0f) << "normalised";
}

TEST(Obj, DegenerateTrianglesAreSkippedAndCounted) {
    test::ScratchDir dir;
    test::write_bytes(dir / "d.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 2 0 0\nf 1 2 3\nf 1 2 4\nf 1 1 2\n");
    const glance::Scene s = glance::load_scene(dir / "d.obj");
    EXPECT_EQ(s.triangle_count(), 1u);
    EXPECT_EQ(s.report.degenerate_triangles, 2);
}

TEST(Obj, UnweldedSeamsShadeSmoothly) {
    // Two triangles that share an edge by position only (separate vertices, as the Utah patches).
    test::ScratchDir dir;
    test::write_bytes(dir / "s.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 0 0\nv 0 1 0\nv 1 1 1\nf 1 2 3\nf 4 6 5\n");
    const glance::Scene scene = glance::load_scene(dir / "s.obj");
    const glance::Mesh& m = scene.meshes[0];
    EXPECT_NEAR(glm::dot(m.normals[1], m.normals[3]), 1.0f, 1e-6);
    EXPECT_LT(glm::dot(m.normals[0], m.normals[5]), 0.9999f);
}

TEST(ObjBadInput, Errors) {
    test::ScratchDir dir;
    test::write_bytes(dir / "range.obj", "v 0 0 0\nv 1 0 0\nf 1 2 9\n");
    test::write_bytes(dir / "empty.obj", "# nothing\n");
    test::write_bytes(dir / "junk.obj", std::string("\x00\x01\x02garbage\xff\xfe", 12));
    EXPECT_NE(test::error_of([&] { glance::load_scene(dir / "range.obj"); }).find("range.obj"), std::string::npos);
    EXPECT_NE(test::error_of([&] { glance::load_scene(dir / "empty.obj"); }).find("nothing to render"), std::string::npos);
    EXPECT_NE(test::error_of([&] { glance::load_scene(dir / "junk.obj"); }).find("junk.obj"), std::string::npos);
    EXPECT_NE(test::error_of([&] { glance::load_scene(dir / "none.obj"); }).find("cannot open"), std::string::npos);
    test::write_bytes(dir / "model.stl", "solid x\nendsolid x\n");
    EXPECT_NE(test::error_of([&] { glance::load_scene(dir / "model.stl"); }).find("unknown model type"), std::string::npos);
    // Whatever its name, a path that is not there or not a file says so before its type is judged.
    EXPECT_NE(test::error_of([&] { glance::load_scene(dir / "none.stl"); }).find("none.stl: cannot open"), std::string::npos);
    EXPECT_NE(test::error_of([&] { glance::load_scene(dir.path.string()); }).find(": is a directory"), std::string::npos);
}

TEST(Gltf, EmbeddedBufferWithNodeTransform) {
    test::ScratchDir dir;
    test::write_bytes(dir / "t.gltf", triangle_gltf_json("data:application/octet-stream;base64," + base64(triangle_buffer())));
    const glance::Scene s = glance::load_scene(dir / "t.gltf");
    ASSERT_EQ(s.triangle_count(), 1u);
    EXPECT_FLOAT_EQ(s.meshes[0].positions[1].x, 1.0f);
    EXPECT_FLOAT_EQ(s.meshes[0].positions[1].z, 5.0f) << "the node's translation applies";
    EXPECT_NEAR(std::abs(s.meshes[0].normals[0].z), 1.0f, 1e-6);
}

TEST(Gltf, BinaryGlb) {
    test::ScratchDir dir;
    std::string json = triangle_gltf_json("");
    while (json.size() % 4) json.push_back(' ');
    std::string bin = triangle_buffer();
    const auto u32 = [](std::uint32_t v) { return std::string(reinterpret_cast<const char*>(&v), 4); };
    const std::string glb = "glTF" + u32(2) + u32(std::uint32_t(12 + 8 + json.size() + 8 + bin.size())) +
                            u32(std::uint32_t(json.size())) + "JSON" + json + u32(std::uint32_t(bin.size())) +
                            std::string("BIN\0", 4) + bin;
    test::write_bytes(dir / "t.glb", glb);
    EXPECT_EQ(glance::load_scene(dir / "t.glb").triangle_count(), 1u);
}

TEST(GltfBadInput, Errors) {
    test::ScratchDir dir;
    test::write_bytes(dir / "json.gltf", "{ this is not json");
    // The accessor claims 1000 positions in a 36-byte view.
    test::write_bytes(dir / "over.gltf", triangle_gltf_json("data:application/octet-stream;base64," + base64(triangle_buffer()), 1000));
    test::write_bytes(dir / "nobuf.gltf", triangle_gltf_json("missing.bin"));
    test::write_bytes(dir / "bad.glb", "glTF\x02\0\0\0garbage");
    for (const char* name : {"json.gltf", "over.gltf", "nobuf.gltf", "bad.glb"}) {
        const std::string e = test::error_of([&] { glance::load_scene(dir / name); });
        EXPECT_NE(e.find(name), std::string::npos) << name << ": " << e;
    }
}

TEST(Builtin, SphereIsExact) {
    const glance::Scene s = glance::load_scene("sphere");
    ASSERT_EQ(s.spheres.size(), 1u);
    EXPECT_EQ(s.spheres[0].radius, 1.0f);
    EXPECT_EQ(s.spheres[0].center, glm::vec3(0.0f));
}

TEST(Builtin, TorusAndTeapotHaveUnitNormalsAndSaneBounds) {
    for (const char* name : {"torus", "teapot"}) {
        const glance::Scene s = glance::load_scene(name);
        EXPECT_GT(s.triangle_count(), 5000u) << name;
        for (const glm::vec3 n : s.meshes[0].normals) ASSERT_NEAR(glm::length(n), 1.0f, 1e-4) << name;
        const glance::Bounds b = s.bounds();
        EXPECT_GT(b.radius(), 0.5f);
        EXPECT_LT(b.radius(), 3.0f);
    }
    // The teapot is wider (spout to handle) than tall, as Newell's is.
    const glance::Bounds b = glance::load_scene("teapot").bounds();
    EXPECT_GT(b.hi.x - b.lo.x, 1.5f * (b.hi.y - b.lo.y));
}

TEST(Camera, FramesTheBoundingSphere) {
    glance::Bounds b;
    b.extend({-1, -2, -3});
    b.extend({3, 2, 1});
    for (float aspect : {0.5f, 1.0f, 2.0f}) {
        const glance::Camera cam = glance::frame_bounds(b, 40.0f, aspect);
        cam.validate();
        EXPECT_EQ(cam.look_at, b.center());
        EXPECT_GT(cam.position.z, b.center().z) << "on +Z, looking toward -Z";
        const float d = glm::length(cam.position - cam.look_at);
        const float half_v = 20.0f * std::numbers::pi_v<float> / 180.0f;
        const float half = std::min(half_v, std::atan(std::tan(half_v) * aspect));
        EXPECT_LE(std::asin(b.radius() / d), half + 1e-5f) << aspect;
    }
}

TEST(CameraBadInput, DegenerateCamerasAreRefused) {
    glance::Camera c;
    c.look_at = c.position;
    EXPECT_THROW(c.validate(), glance::Error);
    c = {};
    c.up = {0, 0, 1}; // parallel to the view direction
    EXPECT_THROW(c.validate(), glance::Error);
    c = {};
    c.fov_deg = 180.0f;
    EXPECT_THROW(c.validate(), glance::Error);
    c = {};
    c.position.x = NAN;
    EXPECT_THROW(c.validate(), glance::Error);
}

TEST(SceneSharedData, TeapotSeamsAreWeldedAndBunnyLoads) {
    SKIP_WITHOUT_SHARED_DATA("mesh/bunny.obj");
    const glance::Scene teapot = glance::load_scene(test::shared_data("mesh/teapot.obj"));
    EXPECT_EQ(teapot.triangle_count(), 992u - std::size_t(teapot.report.degenerate_triangles));
    const glance::Mesh& m = teapot.meshes[0];
    // Vertices at the same position share one normal after welding.
    for (std::size_t i = 0; i < m.positions.size(); ++i)
        for (std::size_t j = i + 1; j < std::min(m.positions.size(), i + 40); ++j)
            if (m.positions[i] == m.positions[j]) {
                EXPECT_EQ(m.normals[i], m.normals[j]);
            }
    const glance::Scene bunny = glance::load_scene(test::shared_data("mesh/bunny.obj"));
    EXPECT_EQ(bunny.triangle_count(), 69666u);
}

TEST(SceneRegression, FuzzFindingsAreErrorsNotCrashes) {
    // Inputs that once triggered undefined behaviour in a parser (found by fuzz/).
    int files = 0;
    for (const auto& e : std::filesystem::directory_iterator(std::string(GLANCE_TEST_DIR) + "/scene/regression")) {
        ++files;
        try {
            const glance::Scene s = glance::load_scene(e.path().string());
            EXPECT_GT(s.triangle_count() + s.spheres.size(), 0u);
        } catch (const glance::Error& err) {
            EXPECT_NE(std::string(err.what()).find(e.path().filename().string()), std::string::npos);
        }
    }
    EXPECT_GT(files, 0);
}

TEST(Obj, StatementsGlanceDoesNotUseAreIgnored) {
    test::ScratchDir dir;
    test::write_bytes(dir / "t.obj", "vw 0 99999999999999999999 1\nvt 0 0\nv 0 0 0\nv 1 0 0\nv 0 1 0\n"
                                     "usemtl x\ns 1\nl 1 2\nf 1/1 2/1 3/1\n");
    EXPECT_EQ(glance::load_scene(dir / "t.obj").triangle_count(), 1u);
}

TEST(SceneBadInput, ModelsTooLargeForMemoryAreRefused) {
    const glance::Scene teapot = glance::load_scene("teapot"); // passed the check against this machine
    EXPECT_NO_THROW(glance::check_memory_for(teapot, "teapot", 1e9));
    try {
        glance::check_memory_for(teapot, "teapot", 1e5); // a machine with 100 kB
        FAIL();
    } catch (const glance::Error& e) {
        EXPECT_NE(std::string(e.what()).find("more than this machine has"), std::string::npos);
    }
}

TEST(ObjBadInput, ZeroLengthNormalsAreRecomputedAndCounted) {
    test::ScratchDir dir;
    test::write_bytes(dir / "z.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 0\nvn 0 0 1\nf 1//1 2//2 3//2\n");
    const glance::Scene s = glance::load_scene(dir / "z.obj");
    EXPECT_GT(s.report.repaired_normals, 0);
    for (const glm::vec3 n : s.meshes[0].normals) EXPECT_NEAR(std::abs(n.z), 1.0f, 1e-6);
}

// fuzz_gltf (issue 22's runs): a GLB whose BIN chunk claims 84 bytes where 80 remain. tinygltf
// checks the chunk's data against the file without its 8-byte header and copied past the end of
// the buffer (a heap overflow under ASan); glance refuses the chunk first.
TEST(SceneRegression, AGlbChunkPastTheEndIsRefusedBeforeTinygltfReadsIt) {
    const std::string file = std::string(GLANCE_TEST_DIR) + "/scene/regression/tinygltf-glb-bin-chunk-past-end.glb";
    const std::string e = test::error_of([&] { glance::load_scene(file); });
    EXPECT_NE(e.find("invalid GLB: the chunk after the JSON claims 84 bytes, past the end of the file"), std::string::npos) << e;
}
