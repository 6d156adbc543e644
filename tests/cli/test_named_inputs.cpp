// Issue 22 (hostile input, round 3), the command line's part: the files a model names are inputs
// too (an output never replaces them, nor does standard output appended to an input), standard
// input is told by its content, and messages say what happened in one short line.
#include "../scene/texture_support.h"
#include "support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <string>

#include <sys/wait.h>

namespace {

namespace fs = std::filesystem;

// A shell command line (for redirections the program's own runner does not make): its exit
// status and what it wrote on stderr.
test::RunResult shell(const std::string& command, const test::ScratchDir& d) {
    const std::string cmd = "cd '" + d.path.string() + "' && " + command + " 2>'" + (d / "stderr") + "'";
    const int raw = std::system(cmd.c_str());
    test::RunResult r;
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
    r.err = test::read_bytes(d / "stderr");
    fs::remove(d / "stderr");
    return r;
}

const std::string kGlance = "'" GLANCE_EXE "'";

// An OBJ whose material names tex.png (mtllib m.mtl, map_Kd tex.png), and a glTF whose material
// names img.png beside its buffer tri.bin.
void write_models(const test::ScratchDir& d) {
    test::write_bytes(d / "tex.png", test::png_of(2, 2, 3, std::vector<unsigned char>(12, 200)));
    test::write_bytes(d / "img.png", test::png_of(2, 2, 3, std::vector<unsigned char>(12, 90)));
    test::write_bytes(d / "m.mtl", "newmtl a\nKd 1 1 1\nmap_Kd tex.png\n");
    test::write_bytes(d / "m.obj", "mtllib m.mtl\nv -1 -1 0\nv 1 -1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nusemtl a\nf 1/1 2/2 3/3\n");
    std::string bin;
    const float p[9] = {-1, -1, 0, 1, -1, 0, 0, 1, 0};
    const float uv[6] = {0, 0, 1, 0, 0, 1};
    bin.append(reinterpret_cast<const char*>(p), sizeof p);
    bin.append(reinterpret_cast<const char*>(uv), sizeof uv);
    test::write_bytes(d / "tri.bin", bin);
    test::write_bytes(d / "g.gltf", R"({"asset": {"version": "2.0"},
  "buffers": [{"uri": "tri.bin", "byteLength": 60}],
  "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 24}],
  "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [-1, -1, 0], "max": [1, 1, 0]},
                {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC2"}],
  "images": [{"uri": "img.png"}], "textures": [{"source": 0}],
  "materials": [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}],
  "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "TEXCOORD_0": 1}, "material": 0}]}],
  "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}]})");
}

} // namespace

// `glance render m.obj -o tex.png` replaced the model's own texture and exited 0, as did a glTF's
// image and `view m.obj --screenshot tex.png`. Every command that writes an image refuses it,
// by device and inode (a hard link or a symbolic link to the texture too), and the file stays.
TEST(NamedInputs, AnOutputIsNeverAFileTheModelNamed) {
    test::ScratchDir d;
    write_models(d);
    fs::create_hard_link(d / "tex.png", d / "hard.png");
    fs::create_symlink("img.png", d / "soft.png");
    const std::string tex = test::read_bytes(d / "tex.png"), img = test::read_bytes(d / "img.png");
    struct Case {
        std::string args, named;
    };
    const Case cases[] = {
        {"render m.obj -o tex.png", "tex.png"},   {"render m.obj -o hard.png", "tex.png"},
        {"render g.gltf -o img.png", "img.png"},  {"render g.gltf -o soft.png", "img.png"},
        {"compare m.obj -o tex.png", "tex.png"},  {"render g.gltf --backend gl -o img.png", "img.png"},
    };
    for (const Case& c : cases) {
        const auto r = test::run_glance(c.args + " --size 16x16 --spp 1 -q", d.path.string());
        EXPECT_EQ(r.status, 1) << c.args << ": " << r.err;
        EXPECT_NE(r.err.find("is the same file as the input"), std::string::npos) << c.args << ": " << r.err;
        EXPECT_NE(r.err.find(c.named), std::string::npos) << c.args << ": " << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    }
    EXPECT_EQ(test::read_bytes(d / "tex.png"), tex);
    EXPECT_EQ(test::read_bytes(d / "img.png"), img);
    // The class, not the examples: every image a model names, by every name that reaches it
    // (itself, ./, a path through a folder link, an absolute path), from every command that
    // writes one.
    fs::create_directory(d / "sub");
    fs::create_directory_symlink(d.path, fs::path(d / "sub") / "up");
    for (const std::string model : {"m.obj", "g.gltf"}) {
        const std::string named = model == "m.obj" ? "tex.png" : "img.png";
        for (const std::string& alias : {named, "./" + named, "sub/up/" + named, d / named}) {
            for (const std::string command : {"render", "compare"}) {
                const std::string args = command + " " + model + " -o '" + alias + "' --size 8x8 --spp 1 -q";
                const auto r = test::run_glance(args, d.path.string());
                EXPECT_EQ(r.status, 1) << args << ": " << r.err;
                EXPECT_NE(r.err.find("is the same file as the input"), std::string::npos) << args << ": " << r.err;
            }
        }
    }
    EXPECT_EQ(test::read_bytes(d / "tex.png"), tex);
    EXPECT_EQ(test::read_bytes(d / "img.png"), img);
    // A file beside them that the model does not name is written as before.
    const auto ok = test::run_glance("render m.obj --size 16x16 --spp 1 -q -o other.png", d.path.string());
    EXPECT_EQ(ok.status, 0) << ok.err;
}

// `glance render --env e.png -o - >> e.png` appended the output to the map. Standard output that
// is an input file is refused as cat refuses "input file is output file"; a pipe or a new file is not.
TEST(NamedInputs, StandardOutputThatIsAnInputIsRefused) {
    test::ScratchDir d;
    write_models(d);
    const std::string map = test::read_bytes(d / "img.png"), tex = test::read_bytes(d / "tex.png");
    const std::string render = kGlance + " render sphere --size 16x16 --spp 1 -q";
    for (const std::string& cmd : {render + " --env img.png -o - >> img.png", render + " --env img.png -o - >> img.png.link",
                                   kGlance + " render m.obj --size 16x16 --spp 1 -q -o - >> tex.png"}) {
        if (cmd.find(".link") != std::string::npos) fs::create_hard_link(d / "img.png", d / "img.png.link");
        const auto r = shell(cmd, d);
        EXPECT_EQ(r.status, 1) << cmd << ": " << r.err;
        EXPECT_NE(r.err.find("-o - (standard output): is the same file as the input"), std::string::npos) << cmd << ": " << r.err;
    }
    EXPECT_EQ(test::read_bytes(d / "img.png"), map);
    EXPECT_EQ(test::read_bytes(d / "tex.png"), tex);
    const auto piped = shell(render + " --env img.png -o - | cat > new.png", d);
    EXPECT_EQ(piped.status, 0) << piped.err;
    EXPECT_EQ(test::read_bytes(d / "new.png").substr(1, 3), "PNG");
}

// "`-` is PNG to standard output", yet `--aov normal -o -` wrote OpenEXR there and exited 0.
TEST(NamedInputs, LayersAreNeverWrittenToStandardOutput) {
    test::ScratchDir d;
    const auto r = shell(kGlance + " render sphere --size 8x8 --aov normal -o - > out.bin", d);
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_NE(r.err.find("-o -: standard output carries a PNG"), std::string::npos) << r.err;
    EXPECT_EQ(test::read_bytes(d / "out.bin"), "");
}

// Empty or garbage standard input said "nothing to render (no valid triangles)"; `glance info -`
// read an OBJ or glTF on standard input as an image.
TEST(NamedInputs, StandardInputIsToldByItsContent) {
    test::ScratchDir d;
    write_models(d);
    test::write_bytes(d / "garbage", "\x01\x02 this is no model at all\n");
    test::write_bytes(d / "empty", "");
    test::write_bytes(d / "tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    const auto empty = shell(kGlance + " render - --size 8x8 -q -o out.png < empty", d);
    EXPECT_EQ(empty.status, 1);
    EXPECT_NE(empty.err.find("standard input: empty"), std::string::npos) << empty.err;
    const auto garbage = shell(kGlance + " render - --size 8x8 -q -o out.png < garbage", d);
    EXPECT_EQ(garbage.status, 1);
    EXPECT_NE(garbage.err.find("standard input: not a model"), std::string::npos) << garbage.err;
    const auto image = shell(kGlance + " render - --size 8x8 -q -o out.png < img.png", d);
    EXPECT_EQ(image.status, 1);
    EXPECT_NE(image.err.find("standard input: is an image, not a model"), std::string::npos) << image.err;
    EXPECT_FALSE(fs::exists(d / "out.png"));

    const auto obj = shell(kGlance + " info - < tri.obj > info.txt", d);
    EXPECT_EQ(obj.status, 0) << obj.err;
    EXPECT_NE(test::read_bytes(d / "info.txt").find("1 triangles"), std::string::npos) << test::read_bytes(d / "info.txt");
    const auto png = shell(kGlance + " info - < img.png > info.txt", d);
    EXPECT_EQ(png.status, 0) << png.err;
    EXPECT_NE(test::read_bytes(d / "info.txt").find("environment map 2x2"), std::string::npos) << test::read_bytes(d / "info.txt");
    const auto json = shell(kGlance + " info --json - < tri.obj > info.json", d);
    EXPECT_EQ(json.status, 0) << json.err;
    EXPECT_NE(test::read_bytes(d / "info.json").find("\"triangles\": 1"), std::string::npos);
}

// A 5,000-character --aov name was echoed whole; every quoted value is cut.
TEST(NamedInputs, LongValuesAreCutInMessages) {
    test::ScratchDir d;
    const std::string name(5000, 'x');
    for (const std::string& args : {"--aov " + name, "--size " + name, "--spp " + name, "--background " + name}) {
        const auto r = test::run_glance("render sphere -q -o out.exr " + args, d.path.string());
        EXPECT_EQ(r.status, 1) << r.err.substr(0, 200);
        EXPECT_LT(r.err.size(), 400u) << r.err.substr(0, 200);
        EXPECT_NE(r.err.find("xxx..."), std::string::npos) << r.err.substr(0, 200);
    }
}

// Issue 22: under a memory limit an allocation failure said "out of memory" naming no file. Within
// the image limits and the memory check (which counts the machine's memory, not a ulimit), a map
// or model too large for this process is refused naming it. The same limit renders without the
// map, so it is the map's memory that is refused.
TEST(NamedInputs, AnAllocationThatFailsNamesTheFile) {
#if defined(__SANITIZE_ADDRESS__)
    GTEST_SKIP() << "AddressSanitizer's shadow memory needs more address space than the limit this test sets";
#endif
    test::ScratchDir d;
    const int w = 4096, h = 2048;
    std::string pfm = "PF\n" + std::to_string(w) + " " + std::to_string(h) + "\n-1.0\n";
    const float one = 1.0f;
    std::string row;
    for (int i = 0; i < 3 * w; ++i) row.append(reinterpret_cast<const char*>(&one), 4);
    for (int y = 0; y < h; ++y) pfm += row;
    test::write_bytes(d / "big.pfm", pfm); // 100 MB: 400 MB of address space cannot read, decode and analyse it
    // One thread and one malloc arena: the address space glance takes for itself then does not
    // grow with the machine's cores.
    const std::string limit = "ulimit -v 400000 && MALLOC_ARENA_MAX=1 ";
    const auto ok = shell(limit + kGlance + " render sphere --size 8x8 --threads 1 -q -o small.png", d);
    ASSERT_EQ(ok.status, 0) << "the limit itself is too tight here: " << ok.err;
    for (const std::string& cmd : {kGlance + " render sphere --env big.pfm --size 8x8 --threads 1 -q -o out.png",
                                   kGlance + " compare sphere --env big.pfm --size 8x8 --threads 1 -q -o out.png"}) {
        const auto r = shell(limit + cmd + " > /dev/null", d);
        EXPECT_EQ(r.status, 1) << cmd << ": " << r.err;
        EXPECT_NE(r.err.find("big.pfm: not enough memory"), std::string::npos) << cmd << ": " << r.err;
    }
    EXPECT_FALSE(fs::exists(d / "out.png"));
}
