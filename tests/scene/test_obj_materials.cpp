// OBJ materials: mtllib and usemtl, the .mtl parser (values, ranges, "<file>:<line>" errors),
// map_Kd decoded from sRGB, vt as uvs, and the file policy for every file an OBJ names.
#include "support.h"
#include "texture_support.h"

#include <glance/core/error.h>
#include <glance/io/file_access.h>
#include <glance/scene/scene.h>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <string>
#include <vector>

namespace {

const std::string kTriangles = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvt 0.25 0.75\nvt 1 0\nvt 0 1\n";

/// A model folder on disk holding m.obj and the given files.
struct ObjFolder {
    test::ScratchDir dir;
    ObjFolder(const std::string& obj, const std::vector<std::pair<std::string, std::string>>& files = {}) {
        test::write_bytes(dir / "m.obj", obj);
        for (const auto& [name, bytes] : files) test::write_bytes(dir / name, bytes);
    }
    glance::Scene load() const { return glance::load_scene(dir / "m.obj"); }
    std::string error() const {
        return test::error_of([&] { load(); });
    }
};

std::vector<unsigned char> bytes_of(const std::string& s) { return {s.begin(), s.end()}; }

} // namespace

TEST(ObjMaterials, MtlValuesAreRead) {
    const ObjFolder f(kTriangles + "mtllib a.mtl\nusemtl shiny\nf 1 2 3\nusemtl clear\nf 2 4 3\nusemtl both\nf 1 2 4\n"
                                   "usemtl grey\nf 1 4 3\n",
                      {{"a.mtl", "# a library\nnewmtl shiny\nKd 0.1 0.2 0.3\nKs 0.5 0.25 1\nNs 250\nNi 1.45\nd 0.75\n"
                                 "illum 2\nKa 9 9 9\nmap_Ks never-opened.png\n"
                                 "newmtl clear\nTr 0.25\n"
                                 "newmtl both\nTr 0.5\nd 0.9\n"
                                 "newmtl grey\nKd 0.5\nd 0.9\r\nTr 0.5\r\n"
                                 "newmtl unused\nKd 1 0 0\n"}});
    const glance::Scene s = f.load();
    ASSERT_EQ(s.materials.size(), 4u) << "only the materials faces use, in order of first use";
    const glance::SurfaceMaterial& m = s.materials[0];
    EXPECT_EQ(m.name, "shiny");
    EXPECT_EQ(m.base_colour, glm::vec3(0.1f, 0.2f, 0.3f));
    ASSERT_TRUE(m.specular);
    EXPECT_EQ(*m.specular, glm::vec3(0.5f, 0.25f, 1.0f));
    EXPECT_EQ(m.shininess, 250.0f);
    EXPECT_EQ(m.ior, 1.45f);
    EXPECT_EQ(m.opacity, 0.75f);
    EXPECT_FALSE(m.gltf);
    EXPECT_EQ(m.base_colour_texture, -1);
    EXPECT_EQ(s.materials[1].opacity, 0.75f) << "d = 1 - Tr";
    EXPECT_FALSE(s.materials[1].specular);
    EXPECT_FALSE(s.materials[1].ior);
    EXPECT_EQ(s.materials[2].opacity, 0.9f) << "d wins over Tr given before it";
    EXPECT_EQ(s.materials[3].opacity, 0.9f) << "d wins over Tr given after it";
    EXPECT_EQ(s.materials[3].base_colour, glm::vec3(0.5f)) << "Kd r: g and b default to r";
    EXPECT_TRUE(s.textures.empty()) << "map_Ks is not read";
}

TEST(ObjMaterials, UsemtlSplitsMeshesPerGroupAndMaterial) {
    const ObjFolder f(kTriangles + "usemtl red\nmtllib a.mtl\no a\nf 1 2 3\nusemtl blue\nf 2 4 3\nf 1 2 4\no b\nf 1 4 3\n"
                                   "usemtl red\nusemtl blue\ng c\nusemtl red\nf 1 2 3\n",
                      {{"a.mtl", "newmtl red\nKd 1 0 0\nnewmtl blue\nKd 0 0 1\nnewmtl red\nKd 0 1 0\n"}});
    const glance::Scene s = f.load();
    ASSERT_EQ(s.meshes.size(), 4u);
    ASSERT_EQ(s.materials.size(), 2u);
    EXPECT_EQ(s.materials[0].name, "red");
    EXPECT_EQ(s.materials[0].base_colour, glm::vec3(1, 0, 0)) << "a name defined twice keeps its first definition";
    EXPECT_EQ(s.materials[1].name, "blue");
    const std::pair<std::string, int> expected[] = {{"a", 0}, {"a", 1}, {"b", 1}, {"c", 0}};
    for (std::size_t i = 0; i < 4; ++i) {
        EXPECT_EQ(s.meshes[i].name, expected[i].first) << i;
        EXPECT_EQ(s.meshes[i].material, expected[i].second) << i;
    }
    EXPECT_EQ(s.meshes[1].triangle_count(), 2u);
}

TEST(ObjMaterials, MapKdIsDecodedFromSrgbOncePerFile) {
    // 3 x 2 RGBA: codes chosen on both sides of the EOTF's linear segment (10 < 0.04045 * 255 < 11).
    const std::vector<unsigned char> px = {0, 10, 11, 255, 128, 200, 255, 0, 64, 1, 2, 3,
                                           255, 255, 255, 128, 7, 77, 177, 51, 12, 34, 56, 78};
    const std::string png = test::png_of(3, 2, 4, px);
    const ObjFolder f(kTriangles + "mtllib a.mtl\nusemtl one\nf 1/1 2/2 3/3\nusemtl two\nf 2 4 3\nusemtl three\nf 1 2 4\n",
                      {{"a.mtl", "newmtl one\nmap_Kd t.png\nnewmtl two\nKd 1 1 1\nmap_Kd ./t.png\n"
                                 "newmtl three\nmap_Kd -s 2 2 -o 0.5 -bm 1 -blendu off -imfchan r -mm 0 1 -texres 512 -clamp on my t.png\n"},
                       {"t.png", png},
                       {"my t.png", png}});
    const glance::Scene s = f.load();
    ASSERT_EQ(s.materials.size(), 3u);
    ASSERT_EQ(s.textures.size(), 2u) << "t.png and ./t.png are one file, decoded once; 'my t.png' (clamped) another";
    EXPECT_EQ(s.materials[0].base_colour_texture, 0);
    EXPECT_EQ(s.materials[1].base_colour_texture, 0);
    EXPECT_EQ(s.materials[2].base_colour_texture, 1);
    const glance::SurfaceTexture& t = s.textures[0];
    EXPECT_EQ(t.name, "t.png");
    ASSERT_EQ(t.width, 3);
    ASSERT_EQ(t.height, 2);
    ASSERT_EQ(t.texels.size(), 6u);
    for (std::size_t i = 0; i < 6; ++i) // row 0 is the file's first (top) row
        for (int c = 0; c < 4; ++c) {
            const double want = c == 3 ? px[i * 4 + 3] / 255.0 : test::srgb_eotf(px[i * 4 + std::size_t(c)]);
            EXPECT_NEAR(t.texels[i][c], want, 1e-6) << "texel " << i << " channel " << c;
        }
    EXPECT_EQ(t.wrap_s, glance::SurfaceTexture::Wrap::Repeat);
    EXPECT_FALSE(t.nearest);
    EXPECT_EQ(s.textures[1].name, "my t.png") << "the rest of the line after the options";
    EXPECT_EQ(s.textures[1].wrap_s, glance::SurfaceTexture::Wrap::ClampToEdge);
    EXPECT_EQ(s.textures[1].wrap_t, glance::SurfaceTexture::Wrap::ClampToEdge);
}

TEST(ObjMaterials, VtBecomesUvsFlippedAndWeldedPerCorner) {
    const glance::Scene s = glance::parse_obj(kTriangles + "o a\nf 1/1 2/2 3/3\nf 2/1 4/2 3/3\nf 1 2 4\no b\nf 1 2 3\n", "mem.obj");
    ASSERT_EQ(s.meshes.size(), 2u);
    const glance::Mesh& a = s.meshes[0];
    ASSERT_EQ(a.uvs.size(), a.positions.size());
    // Corners (1/1, 2/2, 3/3, 2/1, 4/2, 3/3, 1, 2, 4): vertex 2 with vt 2, vt 1 and none is three
    // mesh vertices; 3/3 is one; 1 is two (vt 1 and none); 4 is two.
    EXPECT_EQ(a.positions.size(), 8u);
    EXPECT_EQ(a.uvs[a.indices[0]], glm::vec2(0.25f, 0.25f)) << "uv = (u, 1 - v)";
    EXPECT_EQ(a.uvs[a.indices[1]], glm::vec2(1.0f, 1.0f));
    EXPECT_EQ(a.uvs[a.indices[3]], glm::vec2(0.25f, 0.25f));
    EXPECT_EQ(a.positions[a.indices[3]], glm::vec3(1, 0, 0));
    EXPECT_NE(a.indices[1], a.indices[3]) << "one position with two vt is two vertices";
    EXPECT_EQ(a.uvs[a.indices[6]], glm::vec2(0.0f, 0.0f)) << "a corner without vt, in a mesh with some: (0, 0)";
    EXPECT_NE(a.indices[6], a.indices[0]);
    EXPECT_TRUE(s.meshes[1].uvs.empty()) << "a mesh without any vt has no uvs";
    EXPECT_TRUE(glance::parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "mem.obj").meshes[0].uvs.empty());
}

TEST(ObjMaterialsBadInput, UsemtlOfAnUnknownMaterialIsAnErrorAtItsLine) {
    const ObjFolder f(kTriangles + "mtllib a.mtl\nusemtl red\nf 1 2 3\nusemtl nope\nf 1 2 4\n", {{"a.mtl", "newmtl red\n"}});
    const std::string e = f.error();
    EXPECT_NE(e.find("m.obj:11: usemtl 'nope': no such material in the mtllib files"), std::string::npos) << e;
    // Without any mtllib, usemtl names nothing and the faces take the render's look.
    const glance::Scene s = glance::parse_obj(kTriangles + "usemtl nope\nf 1 2 3\n", "mem.obj");
    EXPECT_EQ(s.meshes[0].material, -1);
}

TEST(ObjMaterialsBadInput, BadMtlValuesAreErrorsNamingTheFileAndLine) {
    const std::pair<std::string, std::string> cases[] = {
        {"Kd 1.5 0 0", "Kd '1.5' is outside [0, 1]"},
        {"Kd -0.1 0 0", "Kd '-0.1' is outside [0, 1]"},
        {"Kd abc", "'abc' is not a number"},
        {"Kd 0.5 0.5x 0.5", "'0.5x' is not a number"},
        {"Kd 0.1 0.2", "needs r, or r g b, but has 2 values"},
        {"Kd 0.1 0.2 0.3 0.4", "Kd has more values than r g b: '0.4'"},
        {"Kd", "Kd needs a value here"},
        {"Kd spectral curve.rfl", "Kd spectral is not supported"},
        {"Ks 0 0 2", "Ks '2' is outside [0, 1]"},
        {"Ns -1", "Ns '-1' is outside [0, 1e6]"},
        {"Ns 1e7", "Ns '1e7' is outside [0, 1e6]"},
        {"Ns 1e999", "'1e999' is out of range for a float"},
        {"Ni 0", "Ni '0' is outside [0.001, 1000]"},
        {"Ni 2000", "Ni '2000' is outside [0.001, 1000]"},
        {"Ni nan", "'nan' is not a finite number"},
        {"Ni inf", "'inf' is not a finite number"},
        {"d 1.5", "d '1.5' is outside [0, 1]"},
        {"Tr -0.5", "Tr '-0.5' is outside [0, 1]"},
        {"map_Kd -clamp maybe t.png", "map_Kd -clamp needs on or off, not 'maybe'"},
        {"map_Kd -zz 1 t.png", "map_Kd option '-zz' is not one of"},
        {"map_Kd -s 1 1 1", "map_Kd without a file name"},
        {"map_Kd", "map_Kd without a file name"},
        {"newmtl ", "newmtl without a name"},
    };
    for (const auto& [line, problem] : cases) {
        const ObjFolder f(kTriangles + "mtllib a.mtl\nusemtl m\nf 1 2 3\n", {{"a.mtl", "newmtl m\n\n" + line + "\n"}});
        const std::string e = f.error();
        EXPECT_NE(e.find(f.dir / "a.mtl:3: "), std::string::npos) << line << ": " << e;
        EXPECT_NE(e.find(problem), std::string::npos) << line << ": " << e;
        EXPECT_EQ(e.find('\n'), std::string::npos) << e;
    }
}

TEST(ObjFiles, MtllibAndMapKdThatLeaveTheFolderAreRefusedWithThePolicysMessage) {
    test::ScratchDir outside;
    test::write_bytes(outside / "x.mtl", "newmtl m\n");
    test::write_bytes(outside / "t.png", test::png_of(1, 1, 3, {1, 2, 3}));
    const auto with = [&](const std::string& setup) {
        ObjFolder f(kTriangles + "mtllib a.mtl\nusemtl m\nf 1 2 3\n");
        ::mkfifo((f.dir / "fifo").c_str(), 0600);
        ::symlink((outside / "x.mtl").c_str(), (f.dir / "link.mtl").c_str());
        ::symlink((outside / "t.png").c_str(), (f.dir / "link.png").c_str());
        test::write_bytes(f.dir / "a.mtl", setup);
        return f.error();
    };
    const auto t0 = std::chrono::steady_clock::now();
    const std::pair<std::string, std::string> mtllib_cases[] = {
        {"../" + outside.path.filename().string() + "/x.mtl", "'..' leaves the model's folder"},
        {outside / "x.mtl", "an absolute path"},
        {"fifo", "a FIFO, not a regular file"},
        {"link.mtl", "not found in the model's folder"},
        {"missing.mtl", "not found in the model's folder"},
    };
    for (const auto& [ref, rule] : mtllib_cases) {
        ObjFolder f(kTriangles + "mtllib " + ref + "\nusemtl m\nf 1 2 3\n");
        ::mkfifo((f.dir / "fifo").c_str(), 0600);
        ::symlink((outside / "x.mtl").c_str(), (f.dir / "link.mtl").c_str());
        const std::string e = f.error();
        EXPECT_NE(e.find(f.dir / "m.obj:8: mtllib '"), std::string::npos) << ref << ": " << e;
        EXPECT_NE(e.find(rule), std::string::npos) << ref << ": " << e;
    }
    const std::pair<std::string, std::string> map_cases[] = {
        {"../" + outside.path.filename().string() + "/t.png", "'..' leaves the model's folder"},
        {outside / "t.png", "an absolute path"},
        {"fifo", "a FIFO, not a regular file"},
        {"link.png", "not found in the model's folder"},
        {"a.mtl", "not a PNG or JPEG image"},
    };
    for (const auto& [ref, rule] : map_cases) {
        const std::string e = with("newmtl m\nKd 1 1 1\nmap_Kd " + ref + "\n");
        EXPECT_NE(e.find("a.mtl:3: map_Kd '"), std::string::npos) << ref << ": " << e;
        EXPECT_NE(e.find(rule), std::string::npos) << ref << ": " << e;
    }
    EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(10)) << "a FIFO is never opened";
}

TEST(ObjFiles, TexturesOfUnusedMaterialsAreNeverReadAndUsedOnesOnce) {
    glance::MemoryFileSystem fs;
    fs.add_folder("/m");
    fs.add_file("/m/a.mtl", bytes_of("newmtl used\nmap_Kd t.png\nnewmtl also\nmap_Kd t.png\nnewmtl unused\nmap_Kd u.png\n"));
    fs.add_file("/m/t.png", bytes_of(test::png_of(1, 1, 3, {200, 100, 50})));
    fs.add_file("/m/u.png", bytes_of(test::png_of(1, 1, 3, {1, 2, 3})));
    const glance::ReferencedFiles refs(&fs, "/m", "m.obj");
    const glance::Scene s = glance::parse_obj(kTriangles + "mtllib a.mtl\nmtllib a.mtl ./a.mtl\nusemtl used\nf 1 2 3\n"
                                                           "usemtl also\nf 2 4 3\nusemtl unused\n",
                                              "m.obj", &refs);
    EXPECT_EQ(s.materials.size(), 2u) << "a usemtl without faces after it uses nothing";
    EXPECT_EQ(s.textures.size(), 1u);
    EXPECT_EQ(fs.reads("/m/a.mtl"), 1u) << "one library, named three times";
    EXPECT_EQ(fs.reads("/m/t.png"), 1u);
    EXPECT_EQ(fs.reads("/m/u.png"), 0u);
}

TEST(ObjFiles, MtllibFromMemoryOrStandardInputIsRefused) {
    const std::string e = test::error_of([&] { glance::parse_obj(kTriangles + "mtllib a.mtl\nf 1 2 3\n", "standard input"); });
    EXPECT_NE(e.find("standard input:8: mtllib 'a.mtl' names a file, and a model read from memory or standard input has no "
                     "folder to read it from"),
              std::string::npos)
        << e;
}

TEST(ObjFiles, TexturesCountAgainstTheMemoryCheck) {
    glance::Scene s = glance::parse_obj(kTriangles + "f 1 2 3\n", "mem.obj");
    EXPECT_NO_THROW(glance::check_memory_for(s, "mem.obj", 1e6));
    glance::SurfaceTexture t;
    t.width = t.height = 256;
    t.texels.resize(256 * 256); // 1 MiB of texels
    s.textures.push_back(t);
    EXPECT_NE(test::error_of([&] { glance::check_memory_for(s, "mem.obj", 1e6); }).find("and their textures need about 1 MiB"),
              std::string::npos);
}
