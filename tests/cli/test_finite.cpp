// The reproducers of the review of non-finite values, end to end: each either succeeds with
// valid output (a PNG that loads, JSON that parses with every number finite) or exits 1 with one
// "glance: error:" line naming the field or option and its range. Never a signal (SIGSEGV in the
// PNG encoder, SIGABRT in an Embree assertion were the findings).
#include "support.h"

#include <glance/image/image.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace {

// A PFM written byte by byte, so it can hold what glance's writers refuse to write (+inf).
void write_raw_pfm(const std::string& path, const glance::Image& img) {
    std::string bytes = "PF\n" + std::to_string(img.width) + " " + std::to_string(img.height) + "\n-1.0\n";
    for (int y = img.height - 1; y >= 0; --y)
        for (int x = 0; x < img.width; ++x)
            for (int c = 0; c < 3; ++c) {
                char b[4];
                std::memcpy(b, &img.at(x, y)[c], 4); // little-endian hosts only, as the tests run
                bytes.append(b, 4);
            }
    test::write_bytes(path, bytes);
}

glance::Image sky(int w, int h) {
    glance::Image img(w, h, 3);
    std::fill(img.pixels.begin(), img.pixels.end(), 1.0f);
    return img;
}

void set(glance::Image& img, int x, int y, float v) {
    for (int c = 0; c < 3; ++c) img.at(x, y)[c] = v;
}

// Exit 0, or exit 1 with one error line that contains mention.
void expect_ok(const test::RunResult& r, const std::string& what) {
    EXPECT_EQ(r.status, 0) << what << ": " << r.err;
}
void expect_refused(const test::RunResult& r, const std::string& what, const std::string& mention) {
    EXPECT_EQ(r.status, 1) << what << " (128+ is a signal): " << r.err;
    EXPECT_EQ(r.err.rfind("glance: error: ", 0), 0u) << what << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << what << ": " << r.err;
    EXPECT_NE(r.err.find(mention), std::string::npos) << what << ": " << r.err;
}

// Every number in a JSON document is finite (null would mark one that was not).
void expect_all_finite(const nlohmann::json& j, const std::string& where) {
    if (j.is_null()) ADD_FAILURE() << where << " is null";
    if (j.is_number()) {
        EXPECT_TRUE(std::isfinite(j.get<double>())) << where;
    }
    if (j.is_object())
        for (const auto& [k, v] : j.items()) expect_all_finite(v, where + "." + k);
    if (j.is_array())
        for (std::size_t i = 0; i < j.size(); ++i) expect_all_finite(j[i], where + "[" + std::to_string(i) + "]");
}

nlohmann::json parse_json(const std::string& text, const std::string& what) {
    try {
        return nlohmann::json::parse(text);
    } catch (const std::exception& e) {
        ADD_FAILURE() << what << ": not JSON (" << e.what() << "): " << text;
        return {};
    }
}

std::string render_png(const test::ScratchDir& d, const std::string& args) {
    return "render sphere --size 16x16 --spp 1 --quiet " + args + " -o '" + d / "out.png" + "'";
}

} // namespace

// ---- A. finite numbers at every float-to-int conversion and in every printed number ----------

TEST(Finite, HugeTexelExposureAndBackgroundGiveAValidPng) {
    test::ScratchDir d;
    glance::Image map = sky(64, 32);
    set(map, 20, 10, 2e19f); // ACES of 2e19 was inf/inf = NaN, and lround(NaN) an index of 2^63
    glance::write_image(d / "hot.pfm", map);
    for (const std::string& args : {std::string("--env '") + d / "hot.pfm" + "'", std::string("--env '") + d / "hot.pfm" + "' --blend exact",
                                    std::string("--exposure 64"), std::string("--exposure -64"), std::string("--background 1e6,0,0"),
                                    std::string("--background 1e6,1e6,1e6 --exposure 64 --tonemap reinhard"),
                                    std::string("--exposure 64 --tonemap none"), std::string("--background transparent --exposure 64")}) {
        std::filesystem::remove(d / "out.png");
        const auto r = test::run_glance(render_png(d, args));
        expect_ok(r, args);
        const glance::Image img = glance::load_image(d / "out.png");
        EXPECT_EQ(img.width, 16) << args;
        for (const float v : img.pixels) ASSERT_TRUE(std::isfinite(v)) << args;
    }
}

TEST(Finite, LinearOutputsOfAnOverflowingExposureAreFinite) {
    test::ScratchDir d;
    glance::Image map = sky(64, 32);
    set(map, 45, 20, 3e38f);
    glance::write_image(d / "hot.pfm", map);
    for (const char* ext : {".exr", ".pfm", ".hdr"}) {
        const std::string out = d / (std::string("out") + ext);
        const auto r = test::run_glance("render sphere --size 16x16 --spp 4 --quiet --shadows --exposure 64 --env '" + d / "hot.pfm" +
                                        "' --background 1e6,1e6,1e6 -o '" + out + "'");
        expect_ok(r, ext);
        for (const float v : glance::load_image(out).pixels) ASSERT_TRUE(std::isfinite(v)) << ext;
    }
}

TEST(Finite, CompareSheetWithHugeTexelsAndExposure) {
    test::ScratchDir d;
    glance::Image map = sky(64, 32);
    set(map, 45, 20, 3e38f);
    glance::write_image(d / "hot.pfm", map);
    const auto r = test::run_glance("compare sphere --size 16x16 --spp 1 --quiet --exposure 64 --env '" + d / "hot.pfm" +
                                    "' --panels exact,cook-torrance,fresnel-aov,diff -o '" + d / "sheet.png" + "'");
    expect_ok(r, "compare");
    EXPECT_GT(glance::load_image(d / "sheet.png").width, 0);
}

TEST(Finite, InfoJsonOfAMapWithHugeTexelsIsValidAndFindsTheBrightest) {
    test::ScratchDir d;
    constexpr int w = 64, h = 32;
    glance::Image map = sky(w, h);
    set(map, 20, 10, 1e30f);
    set(map, 45, 20, 3e38f);
    set(map, 5, 5, std::numeric_limits<float>::infinity()); // replaced by 0, as before
    write_raw_pfm(d / "huge.pfm", map);
    const auto r = test::run_glance("info '" + d / "huge.pfm" + "' --json");
    expect_ok(r, "info --json");
    const nlohmann::json j = parse_json(r.out, "info --json");
    expect_all_finite(j, "info");
    const auto& dir = j["light"]["direction"];
    ASSERT_EQ(dir.size(), 3u);
    // Texel (45, 20): u = 45.5/64, v = 20.5/32 (glance/env/env.h's convention).
    const double pi = 3.14159265358979323846, phi = (45.5 / w - 0.5) * 2 * pi, theta = 20.5 / h * pi;
    const double expect[3] = {std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi)};
    double dot = 0;
    for (int i = 0; i < 3; ++i) dot += dir[i].get<double>() * expect[i];
    EXPECT_GT(dot, 0.9999) << j.dump();
    EXPECT_GT(j["light"]["intensity"].get<double>(), 1e28);
    EXPECT_EQ(j["replaced_texels"].get<int>(), 6) << "3 channels of inf, 3 of the lowered 3e38";
    // The text form and a render with that map work too.
    expect_ok(test::run_glance("info '" + d / "huge.pfm" + "'"), "info");
    expect_ok(test::run_glance(render_png(d, "--shadows --env '" + d / "huge.pfm" + "'")), "render");
}

TEST(Finite, TimingsAreJson) {
    test::ScratchDir d;
    const auto r = test::run_glance(render_png(d, "--timings"));
    expect_ok(r, "--timings");
    const auto at = r.err.find("timings: ");
    ASSERT_NE(at, std::string::npos) << r.err;
    const std::string line = r.err.substr(at + 9, r.err.find('\n', at) - at - 9);
    const nlohmann::json j = parse_json(line, "--timings");
    expect_all_finite(j, "timings");
    EXPECT_GT(j["total"].get<double>(), 0.0);
}

TEST(Finite, FresnelOutsideTheRangesIsRefused) {
    const std::pair<const char*, const char*> cases[] = {
        {"--ior 1e155 --model cook-torrance", "--ior"}, {"--model conductor --k 1e308", "--k"},
        {"--ior 1001", "--ior: 1001 is outside [0.001, 1000]"}, {"--ior 0.0009", "--ior"},
        {"--model conductor --ior 0.2 --k 1000.5", "--k"},      {"--model schlick --f0 0.999", "--f0"},
        {"--model schlick --f0 0.5 --f90 1.5", "--f90"},
    };
    for (const auto& [args, mention] : cases) expect_refused(test::run_glance(std::string("fresnel ") + args), args, mention);
    const auto p = test::run_glance("plot --ior 1e155");
    expect_refused(p, "plot --ior 1e155", "--ior");
}

TEST(Finite, FresnelAtTheRangeEdgesPrintsFiniteJson) {
    const char* cases[] = {
        "--model exact --ior 1000",         "--model exact --ior 0.001",          "--model cook-torrance --ior 1000",
        "--model cook-torrance --ior 0.001", "--model schlick --ior 0.001",       "--model schlick --f0 0.996 --f90 0",
        "--model conductor --ior 1000 --k 1000", "--model conductor --ior 0.001 --k 1000", "--model conductor --ior 1 --k 0",
        "--model exact --ior 1",
    };
    for (const char* args : cases) {
        const auto r = test::run_glance(std::string("fresnel --format json --steps 900 ") + args);
        expect_ok(r, args);
        const nlohmann::json j = parse_json(r.out, args);
        expect_all_finite(j, args);
        for (const auto& row : j["rows"])
            for (const char* key : {"F", "F_s", "F_p"})
                if (row.contains(key)) {
                    const double f = row[key].get<double>();
                    EXPECT_TRUE(f >= 0.0 && f <= 1.0) << args << " " << key << " = " << f;
                }
    }
    test::ScratchDir d;
    const auto p = test::run_glance("plot --ior 1000,0.001,1 --models exact,schlick,cook-torrance -o '" + d / "f.svg" + "'");
    expect_ok(p, "plot at the edges");
    const std::string svg = test::read_bytes(d / "f.svg");
    EXPECT_EQ(svg.find("nan"), std::string::npos);
    EXPECT_EQ(svg.find("inf"), std::string::npos);
}

// ---- B. options that can only produce inf or NaN are refused with their ranges ---------------

TEST(Finite, RenderOptionsOutsideTheirRangesAreRefused) {
    test::ScratchDir d;
    const std::pair<std::string, std::string> cases[] = {
        {"--exposure 65", "--exposure: 65 is outside [-64, 64]"},
        {"--exposure -1000", "--exposure"},
        {"--background 1e20,0,0", "--background"},
        {"--ior 1e4", "--ior: 10000 is outside [0.001, 1000]"},
        {"--f0 0.999", "--f0"},
        {"--shininess 1e7", "--shininess"},
        {"--diffuse 1.5,0,0", "--diffuse"},
    };
    for (const auto& [args, mention] : cases) expect_refused(test::run_glance(render_png(d, args)), args, mention);
    EXPECT_FALSE(std::filesystem::exists(d / "out.png"));
}

TEST(Finite, CameraOutsideTheTracersRangeIsRefusedNotAborted) {
    test::ScratchDir d;
    const std::pair<std::string, std::string> cases[] = {
        {"--camera-pos 1.9e18,0,0", "--camera-pos"},      // Embree asserted: origin past 1.844e18
        {"--look-at 1e30,0,0", "--look-at"},               // the view direction overflowed to NaN
        {"--fov 1e-20", "fov: 1e-20 degrees is outside [0.01, 179]"}, // the framing put the camera at 1e22
        {"--fov 1e-38", "fov"},                            // was blamed on --camera-pos
        {"--fov 179.5", "fov"},
        {"--camera-pos 1e10,0,0", "--camera-pos"},         // 1e10 from a unit sphere
        {"--camera-pos 0,0,5 --look-at 1e9,0,0", "--look-at"},
        {"--camera-pos 1,1,1 --look-at 1.0000001,1,1", "--look-at: 1.19e-07 from the camera position"},
    };
    for (const auto& [args, mention] : cases) {
        const auto r = test::run_glance(render_png(d, args));
        expect_refused(r, args, mention);
        if (args.find("--fov 1e-38") != std::string::npos) {
            EXPECT_EQ(r.err.find("camera"), std::string::npos) << r.err;
        }
    }
    // The same through compare.
    expect_refused(test::run_glance("compare sphere --size 16x16 --quiet --camera-pos 1.9e18,0,0 -o '" + d / "c.png" + "'"),
                   "compare", "--camera-pos");
}

TEST(Finite, CamerasAtTheEdgesOfTheRangesRender) {
    test::ScratchDir d;
    test::write_bytes(d / "tiny.obj", "v 0 0 0\nv 1e-6 0 0\nv 0 1e-6 0\nf 1 2 3\n");
    const std::string cases[] = {
        "--fov 0.01 --shadows",
        "--fov 179 --shadows",
        "--camera-pos 0,0,1e5",
        "--camera-pos 0,0,4 --up 1e30,1e30,0",      // a huge up vector: the frame is built in double
        "--camera-pos 0,0,4 --up 1e-38,1e-38,0",    // and a tiny one
        "--camera-pos 0,0,1e-3 --look-at 0,0,0",
    };
    for (const std::string& args : cases) expect_ok(test::run_glance(render_png(d, args)), args);
    // A scene a micron across is still seen from a few units away.
    expect_ok(test::run_glance("render '" + d / "tiny.obj" + "' --size 16x16 --quiet --camera-pos 0,0,5 --look-at 0,0,0 -o '" +
                               d / "tiny.png" + "'"),
              "tiny scene");
}
