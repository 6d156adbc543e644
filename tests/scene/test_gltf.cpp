// glTF under hostile input: the file-access policy for buffers and images, checked offsets,
// bounded expansion of the node graph, required extensions. Each reproducer of the review in
// "Hostile input, round 2" is a case here.
#include "support.h"

#include <glance/core/error.h>
#include <glance/io/file_access.h>
#include <glance/scene/scene.h>

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstring>

namespace {

using nlohmann::json;

std::vector<unsigned char> bytes_of(const std::string& s) { return {s.begin(), s.end()}; }

// One triangle: 36 bytes of float positions, then 3 ushort indices and 2 bytes of padding.
std::vector<unsigned char> triangle_bin() {
    const float pos[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    const std::uint16_t idx[4] = {0, 1, 2, 0};
    std::vector<unsigned char> b(44);
    std::memcpy(b.data(), pos, 36);
    std::memcpy(b.data() + 36, idx, 8);
    return b;
}

json triangle_gltf(const std::string& uri, std::uint64_t byte_length = 44) {
    json g = json::parse(R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],
      "meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1}]}],
      "bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":6}],
      "accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]},
                   {"bufferView":1,"componentType":5123,"count":3,"type":"SCALAR"}]})");
    g["buffers"] = json::array({{{"byteLength", byte_length}, {"uri", uri}}});
    return g;
}

// A .glb holding the JSON chunk only (its buffers external).
std::vector<unsigned char> glb_of(const json& g) {
    std::string text = g.dump();
    while (text.size() % 4) text += ' ';
    std::string out(20, '\0');
    const auto put = [&](std::size_t at, std::uint32_t v) { std::memcpy(out.data() + at, &v, 4); };
    std::memcpy(out.data(), "glTF", 4);
    put(4, 2);
    put(8, std::uint32_t(20 + text.size()));
    put(12, std::uint32_t(text.size()));
    put(16, 0x4E4F534Au);
    return bytes_of(out + text);
}

// The model's folder /m in memory, with a secret beside it and every kind of trap inside.
struct Folder {
    glance::MemoryFileSystem fs;
    Folder() {
        fs.add_folder("/m");
        fs.add_folder("/m/sub");
        fs.add_folder("/etc");
        fs.add_file("/etc/shadow", bytes_of("root:$6$secret"));
        fs.add_file("/m/tri.bin", triangle_bin());
        fs.add_file("/m/sub/tri.bin", triangle_bin());
        fs.add_link("/m/escape.bin", "/etc/shadow");
        fs.add_link("/m/up", "..");
        fs.add_link("/m/inside.bin", "sub/tri.bin");
        fs.add_link("/m/loop.bin", "loop.bin");
        fs.add_special("/m/fifo.bin", glance::FileKind::Fifo);
        fs.add_special("/m/zero.bin", glance::FileKind::CharDevice);
        fs.add_folder("/m/folder.bin");
    }
    std::string load(const json& g, bool binary = false) {
        const glance::ReferencedFiles refs(&fs, "/m", "m.gltf");
        return test::error_of([&] {
            glance::parse_gltf(binary ? glb_of(g) : bytes_of(g.dump()), "m.gltf", binary, &refs);
        });
    }
};

} // namespace

TEST(GltfFiles, BuffersInsideTheFolderLoad) {
    Folder f;
    const glance::ReferencedFiles refs(&f.fs, "/m", "m.gltf");
    for (const std::string uri : {"tri.bin", "sub/tri.bin", "./sub/tri.bin", "inside.bin", "sub%2ftri.bin"}) {
        const glance::Scene s = glance::parse_gltf(bytes_of(triangle_gltf(uri).dump()), "m.gltf", false, &refs);
        EXPECT_EQ(s.triangle_count(), 1u) << uri;
    }
}

TEST(GltfFiles, EscapesAreRefusedAndNeverRead) {
    const struct {
        std::string uri, rule;
    } cases[] = {
        {"../../../../etc/shadow", "'..' leaves the model's folder"},
        {"..%2f..%2f..%2fetc%2fshadow", "'..' leaves the model's folder"},
        {"%2e%2e/etc/shadow", "'..' leaves the model's folder"},
        {"/etc/shadow", "an absolute path"},
        {"file:///etc/shadow", "a URI scheme"},
        {"escape.bin", "not found in the model's folder"},
        {"up/etc/shadow", "not found in the model's folder"},
        {"fifo.bin", "a FIFO, not a regular file"},
        {"zero.bin", "a character device, not a regular file"},
        {"folder.bin", "a directory, not a regular file"},
        {"loop.bin", "not found in the model's folder"},
        {"missing.bin", "not found in the model's folder"},
        {"tri.bin%00.png", "NUL"},
    };
    for (const bool binary : {false, true}) {
        for (const auto& c : cases) {
            Folder f;
            const std::string e = f.load(triangle_gltf(c.uri, 1), binary);
            EXPECT_NE(e.find("m.gltf: buffer"), std::string::npos) << c.uri << ": " << e;
            EXPECT_NE(e.find(c.rule), std::string::npos) << c.uri << ": " << e;
            EXPECT_EQ(f.fs.reads("/etc/shadow"), 0u) << c.uri;
            // Nothing of the secret, not even its size, reaches the message.
            EXPECT_EQ(e.find("root"), std::string::npos) << e;
            EXPECT_EQ(e.find("14"), std::string::npos) << e;
        }
    }
}

TEST(GltfFiles, DeclaredSizeIsCheckedBeforeReading) {
    Folder f;
    const std::string e = f.load(triangle_gltf("tri.bin", 42));
    EXPECT_NE(e.find("is 44 bytes, but the model declares 42"), std::string::npos) << e;
    EXPECT_EQ(f.fs.reads("/m/tri.bin"), 0u);
}

TEST(GltfFiles, ImageFilesAreNeverOpened) {
    Folder f;
    json g = triangle_gltf("tri.bin");
    g["images"] = json::array({{{"uri", "../../etc/shadow"}}, {{"uri", "fifo.bin"}}, {{"uri", "sub/tri.bin"}}});
    EXPECT_EQ(f.load(g), "");
    EXPECT_EQ(f.fs.reads("/etc/shadow"), 0u);
    EXPECT_EQ(f.fs.reads("/m/sub/tri.bin"), 0u);
    EXPECT_EQ(f.fs.reads("/m/tri.bin"), 1u);
}

TEST(GltfFiles, OnDiskTrapsAreRefusedQuickly) {
    // The real file system: a FIFO would block a reader forever, a folder once said "out of
    // memory", a 5 GB sparse buffer declared as 42 bytes was read in full.
    test::ScratchDir dir;
    test::write_bytes(dir / "tri.bin", std::string(44, '\0'));
    ASSERT_EQ(mkfifo((dir / "fifo.bin").c_str(), 0600), 0);
    std::filesystem::create_directory(dir / "folder.bin");
    {
        std::ofstream big(dir / "big.bin");
    }
    std::filesystem::resize_file(dir / "big.bin", 5'000'000'000ull);
    symlink("/etc/passwd", (dir / "link.bin").c_str());
    const auto t0 = std::chrono::steady_clock::now();
    for (const auto& [uri, rule] : std::vector<std::pair<std::string, std::string>>{
             {"fifo.bin", "a FIFO"}, {"folder.bin", "a directory"}, {"big.bin", "is 5000000000 bytes, but the model declares 42"},
             {"link.bin", "not found in the model's folder"}, {"../tri.bin", "'..'"}}) {
        test::write_bytes(dir / "m.gltf", triangle_gltf(uri, 42).dump());
        const std::string e = test::error_of([&] { glance::load_scene(dir / "m.gltf"); });
        EXPECT_NE(e.find(rule), std::string::npos) << uri << ": " << e;
    }
    EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(10));
}

TEST(GltfNumbers, OffsetsThatWouldWrapAreRefused) {
    // An accessor byteOffset near 2^64 overflowed the old bounds check: an out-of-bounds read.
    for (const std::uint64_t offset : {18446744073709551600ull, 18446744073709551615ull, (1ull << 63)}) {
        Folder f;
        json g = triangle_gltf("tri.bin");
        g["accessors"][0]["byteOffset"] = offset;
        const std::string e = f.load(g);
        EXPECT_NE(e.find("byteOffset"), std::string::npos) << e;
    }
    // Within 2^53 but past the buffer: refused by the checked span, not read.
    Folder f;
    json g = triangle_gltf("tri.bin");
    g["accessors"][0]["byteOffset"] = (1ull << 53) - 4;
    EXPECT_NE(f.load(g).find("reads past the end of its bufferView"), std::string::npos);
    g = triangle_gltf("tri.bin");
    g["accessors"][0]["count"] = (1ull << 53); // refused by the memory check before it is read
    EXPECT_NE(f.load(g).find("more than this machine has"), std::string::npos);
    g["accessors"][0]["count"] = 4;
    EXPECT_NE(f.load(g).find("reads past the end"), std::string::npos);
}

TEST(GltfNumbers, NegativeFractionalAndHugeNumbersAreErrorsNotZero) {
    const std::vector<std::pair<std::string, json>> cases = {
        {"/accessors/0/byteOffset", -4}, {"/accessors/0/byteOffset", 1e300}, {"/bufferViews/0/byteOffset", -1},
        {"/bufferViews/0/byteLength", 0.5}, {"/accessors/0/count", -3},     {"/bufferViews/0/byteStride", 1000},
        {"/buffers/0/byteLength", -44},     {"/nodes/0/mesh", -7.5},        {"/accessors/1/bufferView", 1e20},
    };
    for (const auto& [pointer, value] : cases) {
        Folder f;
        json g = triangle_gltf("tri.bin");
        g[json::json_pointer(pointer)] = value;
        const std::string e = f.load(g);
        EXPECT_NE(e.find("is not a whole number"), std::string::npos) << pointer << " = " << value << ": " << e;
    }
}

TEST(GltfGraph, ExponentialNodeGraphsAreRefusedBeforeExpansion) {
    // 1.3 KB whose nodes each list the next one twice: 2^40 instances.
    Folder f;
    json g = triangle_gltf("tri.bin");
    g["nodes"] = json::array();
    for (int i = 0; i < 40; ++i) g["nodes"].push_back({{"children", {i + 1, i + 1}}});
    g["nodes"].push_back({{"mesh", 0}});
    const auto t0 = std::chrono::steady_clock::now();
    const std::string e = f.load(g);
    EXPECT_NE(e.find("expands to"), std::string::npos) << e;
    EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(2));
    // A graph that shares nodes within the limit still loads, each instance drawn.
    g["nodes"] = json::array();
    for (int i = 0; i < 4; ++i) g["nodes"].push_back({{"children", {i + 1, i + 1}}});
    g["nodes"].push_back({{"mesh", 0}});
    const glance::ReferencedFiles refs(&f.fs, "/m", "m.gltf");
    EXPECT_EQ(glance::parse_gltf(bytes_of(g.dump()), "m.gltf", false, &refs).triangle_count(), 16u);
}

TEST(GltfGraph, CyclesAndDeepChainsAreRefused) {
    Folder f;
    json g = triangle_gltf("tri.bin");
    g["nodes"] = json::array({{{"mesh", 0}, {"children", {1}}}, {{"children", {0}}}});
    EXPECT_NE(f.load(g).find("deeper than"), std::string::npos);
    g["nodes"] = json::array();
    for (int i = 0; i < 5000; ++i) g["nodes"].push_back({{"children", {i + 1}}});
    g["nodes"].push_back({{"mesh", 0}});
    EXPECT_NE(f.load(g).find("deeper than"), std::string::npos); // no stack overflow
}

TEST(GltfExtensions, RequiredExtensionsGlanceLacksAreRefused) {
    Folder f;
    json g = triangle_gltf("tri.bin");
    g["extensionsUsed"] = {"KHR_draco_mesh_compression"};
    g["extensionsRequired"] = {"KHR_draco_mesh_compression"};
    EXPECT_NE(f.load(g).find("requires the glTF extension KHR_draco_mesh_compression"), std::string::npos);
    g.erase("extensionsRequired"); // used but not required: the file still loads (without it)
    EXPECT_EQ(f.load(g), "");
}

TEST(GltfBinary, BrokenGlbHeadersAreErrors) {
    std::vector<unsigned char> glb = glb_of(triangle_gltf("tri.bin"));
    Folder f;
    const glance::ReferencedFiles refs(&f.fs, "/m", "m.glb");
    auto chunk_len = [&](std::uint32_t v) {
        std::vector<unsigned char> b = glb;
        std::memcpy(b.data() + 12, &v, 4);
        return test::error_of([&] { glance::parse_gltf(b, "m.glb", true, &refs); });
    };
    EXPECT_NE(chunk_len(0xfffffff0u).find("past the end"), std::string::npos);
    EXPECT_EQ(test::error_of([&] { glance::parse_gltf(glb, "m.glb", true, &refs); }), "");
    std::vector<unsigned char> v3 = glb;
    v3[4] = 3;
    EXPECT_NE(test::error_of([&] { glance::parse_gltf(v3, "m.glb", true, &refs); }).find("version 3"), std::string::npos);
}

TEST(MeshNumbers, HugeAndTinyValidTrianglesAreKeptWithTheirNormals) {
    // fuzz_render_options: the squared area in float overflowed for legs of 1e10 and underflowed
    // for legs of 1e-12, so valid triangles were dropped as degenerate.
    for (const float leg : {1e10f, 1e15f, 1e-12f, 1e-15f}) {
        glance::Mesh m;
        m.positions = {{0, 0, 0}, {leg, 0, 0}, {0, leg, 0}};
        m.indices = {0, 1, 2};
        glance::LoadReport report;
        glance::compute_smooth_normals(m, report);
        EXPECT_EQ(report.degenerate_triangles, 0) << leg;
        ASSERT_EQ(m.triangle_count(), 1u) << leg;
        for (const glm::vec3 n : m.normals) EXPECT_NEAR(n.z, 1.0f, 1e-6f) << leg;
    }
    glance::Mesh flat;
    flat.positions = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
    flat.indices = {0, 1, 2};
    EXPECT_EQ(glance::remove_degenerate_triangles(flat), 1); // a truly flat one still goes
}
