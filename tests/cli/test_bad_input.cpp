// The glance program end to end: the default job, and every bad input it can meet, each of
// which must give one "glance: error:" line naming the file or option, a non-zero exit, and no
// output file. Under the sanitizer build these also prove there is no crash.
#include "support.h"

#include <glance/core/version.h>

#include <glance/image/image.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>

namespace {

struct BadCase {
    const char* name;
    std::string args;    ///< after "render"; {d} is replaced by the scratch folder
    const char* mention; ///< must appear in the message
};

void PrintTo(const BadCase& c, std::ostream* os) { *os << c.name; }

std::string expand(std::string s, const std::string& dir) {
    for (std::size_t p; (p = s.find("{d}")) != std::string::npos;) s.replace(p, 3, dir);
    return s;
}

void prepare_bad_files(const test::ScratchDir& d) {
    glance::Image img(32, 16, 3);
    std::fill(img.pixels.begin(), img.pixels.end(), 1.0f);
    glance::write_image(d / "good.hdr", img);
    glance::write_image(d / "good.exr", img);
    const std::string hdr = test::read_bytes(d / "good.hdr"), exr = test::read_bytes(d / "good.exr");
    test::write_bytes(d / "cut.hdr", hdr.substr(0, hdr.size() - 100));
    test::write_bytes(d / "cut.exr", exr.substr(0, exr.size() / 2));
    test::write_bytes(d / "junk.exr", std::string("\x76\x2f\x31\x01", 4) + std::string(300, 'x'));
    test::write_bytes(d / "junk.png", "\x89PNG\r\n\x1a\nnot really");
    test::write_bytes(d / "junk.jpg", "\xff\xd8\xff\xe0 not really");
    test::write_bytes(d / "empty.hdr", "");
    test::write_bytes(d / "text.hdr", "plain text");
    test::write_bytes(d / "huge.pfm", "PF\n50000 50000\n-1.0\n");
    test::write_bytes(d / "range.obj", "v 0 0 0\nv 1 0 0\nf 1 2 3\n");
    test::write_bytes(d / "empty.obj", "# no faces\nv 0 0 0\n");
    test::write_bytes(d / "flat.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n");
    test::write_bytes(d / "bad.gltf", "{\"asset\": ");
    test::write_bytes(d / "bad.glb", "glTF\x02\0\0\0\xff\xff\xff\x7f");
    test::write_bytes(d / "model.ply", "ply\n");
}

const BadCase kCases[] = {
    // Loaders.
    {"env_missing", "--env {d}/none.hdr", "none.hdr"},
    {"env_truncated_hdr", "--env {d}/cut.hdr", "truncated"},
    {"env_truncated_exr", "--env {d}/cut.exr", "cut.exr"},
    {"env_corrupt_exr", "--env {d}/junk.exr", "junk.exr"},
    {"env_corrupt_png", "--env {d}/junk.png", "junk.png"},
    {"env_corrupt_jpg", "--env {d}/junk.jpg", "junk.jpg"},
    {"env_empty", "--env {d}/empty.hdr", "empty"},
    {"env_unknown_format", "--env {d}/text.hdr", "unknown image format"},
    {"env_huge", "--env {d}/huge.pfm", "exceeds the limit"},
    {"env_directory", "--env {d}", "directory"},
    {"model_missing", "{d}/none.obj", "none.obj"},
    {"model_index_out_of_range", "{d}/range.obj", "range.obj"},
    {"model_no_faces", "{d}/empty.obj", "nothing to render"},
    {"model_only_degenerate", "{d}/flat.obj", "nothing to render"},
    {"model_bad_gltf", "{d}/bad.gltf", "bad.gltf"},
    {"model_bad_glb", "{d}/bad.glb", "bad.glb"},
    {"model_unknown_type", "{d}/model.ply", "unknown model type"},
    {"model_directory", "{d}", "is a directory"},
    {"model_missing_unknown_type", "{d}/none.ply", "none.ply: cannot open"},
    // Options.
    {"size_zero", "--size 0x10", "--size"},
    {"size_garbage", "--size big", "--size"},
    {"size_absurd", "--size 100000x100000", "--size"},
    {"size_past_pixel_limit", "--size 30000x30000", "--size"},
    {"spp_zero", "--spp 0", "--spp"},
    {"spp_garbage", "--spp many", "--spp"},
    {"fov_zero", "--fov 0", "fov: 0 degrees is outside [0.01, 179]"},
    {"fov_180", "--fov 180", "fov: 180 degrees is outside [0.01, 179]"},
    {"fov_nan", "--fov nan", "--fov"},
    {"camera_pos_short", "--camera-pos 1,2", "--camera-pos"},
    {"camera_pos_inf", "--camera-pos inf,0,0", "--camera-pos"},
    {"look_at_is_camera", "--camera-pos 1,1,1 --look-at 1,1,1", "--look-at"},
    {"up_zero", "--up 0,0,0", "--up"},
    {"up_along_view", "--up 0,0,1 --camera-pos 0,0,5 --look-at 0,0,0", "--up"},
    {"blend_unknown", "--blend fancy", "--blend"},
    {"blend_constant_out_of_range", "--blend constant:2", "--blend"},
    {"blend_f90_garbage", "--blend schlick:x", "--blend"},
    {"ior_negative", "--ior -1", "--ior"},
    {"ior_zero", "--ior 0", "--ior"},
    {"f0_above_one", "--f0 1.5", "--f0"},
    {"ior_and_f0", "--ior 1.5 --f0 0.04", "--f0"},
    {"diffuse_out_of_range", "--diffuse 2,0,0", "--diffuse"},
    {"specular_negative", "--specular -1,0,0", "--specular"},
    {"shininess_negative", "--shininess -3", "--shininess"},
    {"background_unknown", "--background sky", "--background"},
    {"background_negative", "--background -1,0,0", "--background"},
    {"exposure_inf", "--exposure inf", "--exposure"},
    {"tonemap_unknown", "--tonemap filmic", "--tonemap"},
    {"env_range_unknown", "--env-range 8bit", "--env-range"},
    {"env_rotate_nan", "--env-rotate nan", "--env-rotate"},
    {"threads_negative", "--threads -1", "--threads"},
    {"unknown_option", "--shiny", "--shiny"},
    {"output_over_pixel_limit", "--max-pixels 100 --size 20x20", "limit of 100 pixels"},
    {"input_over_side_limit", "--env {d}/good.hdr --max-side 16", "limit of 16 pixels per side"},
    {"max_pixels_garbage", "--max-pixels lots", "--max-pixels"},
    {"material_unknown", "--material mithril", "gold"},
    {"material_and_ior", "--material gold --ior 1.5", "--material"},
    {"conductor_cook_torrance", "--material gold --blend cook-torrance", "cook-torrance"},
};

class BadInput : public ::testing::TestWithParam<BadCase> {};

} // namespace

TEST_P(BadInput, OneLineErrorNonZeroExitNoOutput) {
    test::ScratchDir d;
    prepare_bad_files(d);
    const BadCase& c = GetParam();
    const bool sized = c.args.find("--size") != std::string::npos;
    const auto r = test::run_glance("render " + expand(c.args, d.path.string()) + (sized ? "" : " --size 32x32") + " -o '" +
                                        d / "out.png" + "'",
                                    d.path.string());
    EXPECT_EQ(r.err.find("required but received"), std::string::npos) << "an option given twice: " << r.err;
    EXPECT_NE(r.status, 0);
    EXPECT_LT(r.status, 128) << "killed by a signal: " << r.err;
    EXPECT_EQ(r.err.rfind("glance: error: ", 0), 0u) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find(c.mention), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(d / "out.png"));
    for (const auto& e : std::filesystem::directory_iterator(d.path))
        EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << "temporary left: " << e.path();
}

INSTANTIATE_TEST_SUITE_P(Cli, BadInput, ::testing::ValuesIn(kCases),
                         [](const auto& p) { return std::string(p.param.name); });

TEST(CliBadInput, UnwritableOutputIsRefusedBeforeRendering) {
    test::ScratchDir d;
    for (const std::string& out : {d / "no/such/dir/out.png", d / "out.tiff", d.path.string()}) {
        const auto r = test::run_glance("render sphere --size 8x8 --quiet -o '" + out + "'");
        EXPECT_NE(r.status, 0) << out;
        EXPECT_EQ(r.err.rfind("glance: error: ", 0), 0u) << r.err;
    }
    EXPECT_EQ(d.file_count(), 0u);
}

// The model and the map load side by side; when both are bad the message is still the model's,
// as it was when they loaded one after the other, whichever fails first (the map here fails at
// once, the model after parsing a thousand lines). Both commands that load both.
TEST(CliBadInput, BothInputsBadReportsTheModelFirst) {
    test::ScratchDir d;
    prepare_bad_files(d);
    std::string late_error;
    for (int i = 0; i < 1000; ++i) late_error += "v 0 0 " + std::to_string(i) + "\n";
    test::write_bytes(d / "late.obj", late_error + "f 1 2 9999\n");
    for (const std::string command : {"render", "compare"}) {
        const auto r = test::run_glance(command + " '" + (d / "late.obj") + "' --env '" + (d / "text.hdr") +
                                        "' --size 8x8 -q -o '" + (d / "out.png") + "'");
        EXPECT_EQ(r.status, 1) << command;
        EXPECT_NE(r.err.find("late.obj:1001:"), std::string::npos) << command << ": " << r.err;
        EXPECT_EQ(r.err.find("text.hdr"), std::string::npos) << command << ": " << r.err;
        EXPECT_FALSE(std::filesystem::exists(d / "out.png"));
    }
}

TEST(CliBadInput, InfoOnBadFiles) {
    test::ScratchDir d;
    prepare_bad_files(d);
    for (const char* f : {"none.hdr", "cut.hdr", "junk.exr", "range.obj", "bad.gltf"}) {
        const auto r = test::run_glance(std::string("info '") + (d / f) + "'");
        EXPECT_EQ(r.status, 1) << f;
        EXPECT_NE(r.err.find(f), std::string::npos) << r.err;
    }
}

TEST(Cli, NoArgumentsRendersTheTeapotToGlancePng) {
    test::ScratchDir d;
    const auto r = test::run_glance("", d.path.string());
    ASSERT_EQ(r.status, 0) << r.err;
    const glance::Image img = glance::load_image(d / "glance.png");
    EXPECT_EQ(img.width, 800);
    EXPECT_EQ(img.height, 800);
    EXPECT_EQ(d.file_count(), 1u);
}

TEST(Cli, RendersEveryOutputFormat) {
    test::ScratchDir d;
    for (const char* ext : {"png", "exr", "hdr", "pfm"}) {
        const std::string out = d / (std::string("t.") + ext);
        const auto r = test::run_glance("render torus --size 24x16 --spp 1 --quiet -o '" + out + "'");
        ASSERT_EQ(r.status, 0) << r.err;
        const glance::Image img = glance::load_image(out);
        EXPECT_EQ(img.width, 24) << ext;
        EXPECT_EQ(img.height, 16) << ext;
    }
}

TEST(Cli, InfoJsonDescribesTheDefaultEnvironment) {
    const auto r = test::run_glance("info default --json");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["width"], 1024);
    EXPECT_EQ(j["height"], 512);
    EXPECT_GT(j["max_luminance"].get<double>(), 1e4);
    EXPECT_GT(j["dynamic_range_stops"].get<double>(), 15);
    EXPECT_EQ(j["brightest_direction"].size(), 3u);
    EXPECT_EQ(j["light"]["colour"].size(), 3u);
}

TEST(Cli, InfoJsonDescribesAModel) {
    const auto r = test::run_glance("info teapot --json");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_GT(j["triangles"].get<int>(), 5000);
}

TEST(Cli, VersionAndHelp) {
    const auto v = test::run_glance("--version");
    EXPECT_EQ(v.status, 0);
    // "glance 0.2.0", then the libraries it runs with, as they report themselves.
    EXPECT_EQ(v.out.rfind(std::string("glance ") + GLANCE_VERSION_STRING + "\n", 0), 0u) << v.out;
    EXPECT_NE(v.out.find("Embree 3."), std::string::npos) << v.out;
    EXPECT_NE(v.out.find("oneTBB 20"), std::string::npos) << v.out;
    EXPECT_NE(v.out.find("OpenEXR 3."), std::string::npos) << v.out;
    const auto h = test::run_glance("render --help");
    EXPECT_EQ(h.status, 0);
    EXPECT_NE(h.out.find("--blend"), std::string::npos);
}

TEST(Cli, LdrAndHdrDifferAtTheSunsReflection) {
    test::ScratchDir d;
    for (const char* range : {"hdr", "ldr"}) {
        const auto r = test::run_glance(std::string("render sphere --size 128x128 --spp 16 --quiet --env-range ") + range +
                                        " -o '" + d / (std::string(range) + ".pfm") + "'");
        ASSERT_EQ(r.status, 0) << r.err;
    }
    const glance::Image hdr = glance::load_image(d / "hdr.pfm"), ldr = glance::load_image(d / "ldr.pfm");
    float max_hdr = 0, max_ldr = 0;
    for (std::size_t i = 0; i < hdr.pixels.size(); ++i) {
        max_hdr = std::max(max_hdr, hdr.pixels[i]);
        max_ldr = std::max(max_ldr, ldr.pixels[i]);
    }
    EXPECT_GT(max_hdr, 50.0f * max_ldr) << "the HDR sun's reflection stays far above the sky";
}

TEST(CliSharedData, BunnyUnderEveryEnvironment) {
    SKIP_WITHOUT_SHARED_DATA("mesh/bunny.obj");
    test::ScratchDir d;
    for (const char* env : {"city", "sunrise", "studio", "interior"}) {
        const std::string out = d / (std::string(env) + ".pfm");
        const auto r = test::run_glance("render '" + test::shared_data("mesh/bunny.obj") + "' --env '" +
                                        test::shared_data(std::string("env/") + env + ".hdr") +
                                        "' --blend schlick --ior 1.5 --size 64x64 --spp 1 --shadows --quiet -o '" + out + "'");
        ASSERT_EQ(r.status, 0) << r.err;
        const glance::Image img = glance::load_image(out);
        for (float v : img.pixels) ASSERT_TRUE(std::isfinite(v) && v >= 0.0f) << env;
    }
}

// A command line without a command renders; options before a command, misspelled commands and
// misspelled flags get one line saying what to type instead, and exit 2.
TEST(CliCommandLine, NoCommandMeansRenderAndTyposGetASuggestion) {
    test::ScratchDir d;
    const auto plain = test::run_glance("sphere --quiet --size 8x8 --spp 1 -o '" + d / "a.pfm" + "'");
    ASSERT_EQ(plain.status, 0) << plain.err;
    const auto with = test::run_glance("render sphere --quiet --size 8x8 --spp 1 -o '" + d / "b.pfm" + "'");
    ASSERT_EQ(with.status, 0) << with.err;
    EXPECT_EQ(test::read_bytes(d / "a.pfm"), test::read_bytes(d / "b.pfm"));
    EXPECT_EQ(test::run_glance("-q --size 8x8 -o '" + d / "c.png" + "'").status, 0);

    struct Case {
        const char* args;
        const char* says;
    };
    for (const Case& c : {Case{"--size 10x10 render", "options go after the command: glance render --size"},
                          Case{"rendr", "unknown command 'rendr'; did you mean 'render'?"},
                          Case{"render --sise 10x10", "--sise: unknown option of glance render; did you mean --size?"},
                          Case{"fresnel --modle exact", "did you mean --model?"},
                          Case{"plot --outptu x.svg", "did you mean --output?"},
                          Case{"render --zzzzzz", "--zzzzzz: unknown option of glance render (see glance render --help)"}}) {
        const auto r = test::run_glance(c.args, d.path.string());
        EXPECT_EQ(r.status, 2) << c.args;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
        EXPECT_NE(r.err.find(c.says), std::string::npos) << c.args << ": " << r.err;
    }
    const auto help = test::run_glance("--help");
    EXPECT_NE(help.out.find("Exit status: 0 done; 1 bad input"), std::string::npos) << help.out;
}

// --help shows each value's form; the image records the command line; "-o -" is standard output;
// a PFM, which has no alpha, is refused a transparent background before anything is rendered.
TEST(CliCommandLine, HelpFormsCommentStdoutAndPfmAlpha) {
    for (const char* cmd : {"render", "compare", "fresnel", "plot", "info"}) {
        const auto h = test::run_glance(std::string(cmd) + " --help");
        EXPECT_EQ(h.status, 0);
        EXPECT_EQ(h.out.find("TEXT"), std::string::npos) << cmd << ":\n" << h.out;
    }
    const auto render_help = test::run_glance("render --help");
    for (const char* form : {"--size WxH", "--camera-pos X,Y,Z", "--backend cpu|gl", "--env FILE|default", "--blend MODEL"})
        EXPECT_NE(render_help.out.find(form), std::string::npos) << form;

    test::ScratchDir d;
    const auto r = test::run_glance("render sphere --quiet --size 8x8 --spp 1 -o out.png", d.path.string());
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(test::read_bytes(d / "out.png").find(std::string("tEXtComment") + '\0' + "glance render sphere --quiet --size 8x8"),
              std::string::npos);

    const auto f = test::run_glance("fresnel --steps 2 --format csv -o -", d.path.string());
    ASSERT_EQ(f.status, 0) << f.err;
    EXPECT_EQ(f.out.rfind("angle_deg,cos_theta", 0), 0u) << f.out;
    EXPECT_FALSE(std::filesystem::exists(d / "-"));

    const auto p = test::run_glance("render sphere --quiet --size 8x8 --background transparent -o out.pfm", d.path.string());
    EXPECT_EQ(p.status, 1);
    EXPECT_NE(p.err.find("out.pfm: PFM has no alpha channel"), std::string::npos) << p.err;
    EXPECT_FALSE(std::filesystem::exists(d / "out.pfm"));
}

namespace {
// The program with standard input from a file, standard output to another.
test::RunResult run_with_stdin(const std::string& args, const std::string& in, const std::string& out) {
    const std::string err = out + ".err";
    const int raw = std::system(("'" GLANCE_EXE "' " + args + " <'" + in + "' >'" + out + "' 2>'" + err + "'").c_str());
    test::RunResult r;
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
    r.out = test::read_bytes(out);
    r.err = test::read_bytes(err);
    return r;
}
} // namespace

TEST(CliStreams, ModelAndMapFromStandardInputAndPngToStandardOutput) {
    test::ScratchDir dir;
    // An OBJ on standard input renders as the same OBJ from its file.
    const std::string obj = dir / "quad.obj";
    test::write_bytes(obj, "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nf 1 2 3 4\n");
    const std::string from_file = dir / "file.pfm", from_stdin = dir / "stdin.pfm";
    ASSERT_EQ(test::run_glance("render '" + obj + "' --size 48x40 --spp 1 -o '" + from_file + "' -q").status, 0);
    const auto r = run_with_stdin("render - --size 48x40 --spp 1 -o '" + from_stdin + "' -q", obj, dir / "out");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(test::read_bytes(from_stdin), test::read_bytes(from_file));

    // A glTF on standard input: embedded buffers load; an external one has no folder to come from.
    const std::string embedded = dir / "tri.gltf", external = dir / "ext.gltf";
    test::write_bytes(embedded, R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],
      "meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],
      "buffers":[{"byteLength":36,"uri":"data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA"}],
      "bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":36}],
      "accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]}]})");
    std::string text = test::read_bytes(embedded);
    test::write_bytes(external, text.replace(text.find("data:"), text.find('"', text.find("data:")) - text.find("data:"), "tri.bin"));
    EXPECT_EQ(run_with_stdin("render - --size 16x16 --spp 1 -o '" + (dir / "g.pfm") + "' -q", embedded, dir / "out").status, 0);
    const auto ext = run_with_stdin("render - --size 16x16 --spp 1 -o '" + (dir / "e.pfm") + "' -q", external, dir / "out");
    EXPECT_EQ(ext.status, 1);
    EXPECT_NE(ext.err.find("standard input"), std::string::npos) << ext.err;

    // A map on standard input is the same map as its file.
    const std::string map = dir / "sky.hdr", env_file = dir / "env_file.pfm", env_stdin = dir / "env_stdin.pfm";
    glance::Image sky(32, 16, 3);
    for (std::size_t i = 0; i < sky.pixels.size(); ++i) sky.pixels[i] = 0.1f + float(i % 7) * 0.2f;
    glance::write_image(map, sky);
    ASSERT_EQ(test::run_glance("render sphere --env '" + map + "' --size 32x32 --spp 1 -o '" + env_file + "' -q").status, 0);
    ASSERT_EQ(run_with_stdin("render sphere --env - --size 32x32 --spp 1 -o '" + env_stdin + "' -q", map, dir / "out").status, 0);
    EXPECT_EQ(test::read_bytes(env_stdin), test::read_bytes(env_file));

    // -o -: the PNG on standard output, the same pixels as the file (and nothing written to "-").
    const std::string png = dir / "file.png";
    ASSERT_EQ(test::run_glance("render teapot --size 40x30 --spp 1 -o '" + png + "' -q").status, 0);
    const auto piped = run_with_stdin("render teapot --size 40x30 --spp 1 -o - -q", "/dev/null", dir / "piped.png");
    ASSERT_EQ(piped.status, 0) << piped.err;
    EXPECT_EQ(piped.out.rfind("\x89PNG\r\n\x1a\n", 0), 0u);
    EXPECT_EQ(glance::load_image(dir / "piped.png").pixels, glance::load_image(png).pixels);
    EXPECT_FALSE(std::filesystem::exists("-"));

    // Both from standard input: one line, exit 1.
    const auto both = run_with_stdin("render - --env - -q", obj, dir / "out");
    EXPECT_EQ(both.status, 1);
    EXPECT_NE(both.err.find("only one of them can be read from standard input"), std::string::npos) << both.err;
}

TEST(CliStreams, PngToATerminalIsRefused) {
    // script(1) (util-linux, in every Debian) runs the command with a terminal as its output.
    if (std::system("command -v script >/dev/null 2>&1") != 0) GTEST_SKIP() << "no script(1)";
    test::ScratchDir dir;
    const std::string log = dir / "log";
    const int raw = std::system(("script -qec \"'" GLANCE_EXE "' render teapot --size 8x8 -o - -q\" /dev/null >'" + log + "' 2>&1").c_str());
    EXPECT_EQ(WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, 1);
    const std::string out = test::read_bytes(log);
    EXPECT_NE(out.find("standard output is a terminal"), std::string::npos) << out;
    EXPECT_EQ(out.find("PNG\r\n"), std::string::npos); // no image bytes reached the terminal
}
