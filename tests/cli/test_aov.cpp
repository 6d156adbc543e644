// glance render --aov and --polarizer from the command line: the layers' names as OpenEXR,
// OpenImageIO and glance info read them, and the refusals.
#include "support.h"

#include <glance/image/image.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {
std::string read_text(const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}
bool have_oiiotool() { return std::system("command -v oiiotool > /dev/null 2>&1") == 0; }
} // namespace

TEST(CliAov, LayersAreNamedAsOpenExrLayersAndReadByOiioAndInfo) {
    test::ScratchDir dir;
    const auto r = test::run_glance("render sphere --blend exact --polarizer 30 --size 32x32 --spp 1 -q --aov "
                                    "fresnel,fresnel_s,fresnel_p,mirror,blinn_phong,normal,position,depth,light_visibility,uv,"
                                    "material_id,alpha -o '" + dir / "a.exr" + "'");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto info = test::run_glance("info --json '" + dir / "a.exr" + "'");
    ASSERT_EQ(info.status, 0) << info.err;
    for (const char* layer : {R"("name": "fresnel", "channels": ["B", "G", "R"])", R"("name": "normal", "channels": ["X", "Y", "Z"])",
                              R"("name": "depth", "channels": ["Z"])", R"("name": "uv", "channels": ["U", "V"])",
                              R"("name": "light_visibility", "channels": ["Y"])", R"("name": "alpha", "channels": ["A"])",
                              R"("name": "", "channels": ["B", "G", "R"])"})
        EXPECT_NE(info.out.find(layer), std::string::npos) << layer << "\n" << info.out;
    if (!have_oiiotool()) {
        if (std::getenv("CI")) FAIL() << "oiiotool missing (tools/install-deps.sh installs openimageio-tools)";
        GTEST_SKIP() << "no oiiotool";
    }
    const std::string list = dir / "oiio.txt";
    ASSERT_EQ(std::system(("oiiotool --info -v '" + dir / "a.exr" + "' > '" + list + "'").c_str()), 0);
    const std::string text = read_text(list);
    for (const char* channel : {"fresnel.R", "fresnel_s.G", "fresnel_p.B", "mirror.R", "blinn_phong.G", "normal.X", "position.Z",
                                "depth.Z", "light_visibility.Y", "uv.U", "uv.V", "material_id.X", "alpha.A"})
        EXPECT_NE(text.find(channel), std::string::npos) << channel << "\n" << text;
    EXPECT_NE(text.find("30 channel"), std::string::npos) << text; // R, G, B and the twelve layers' 27
}

TEST(CliAov, RefusedWhereTheyCannotBeWritten) {
    test::ScratchDir dir;
    const auto png = test::run_glance("render sphere --aov depth -o '" + dir / "a.png" + "'");
    EXPECT_EQ(png.status, 1);
    EXPECT_NE(png.err.find("only .exr can hold"), std::string::npos) << png.err;
    const auto gl = test::run_glance("render sphere --backend gl --aov depth -o '" + dir / "a.exr" + "'");
    EXPECT_EQ(gl.status, 1);
    EXPECT_NE(gl.err.find("--aov"), std::string::npos) << gl.err;
    const auto unknown = test::run_glance("render sphere --aov depth,normals -o '" + dir / "a.exr" + "'");
    EXPECT_EQ(unknown.status, 1);
    EXPECT_NE(unknown.err.find("unknown layer 'normals'"), std::string::npos) << unknown.err;
    for (const auto* f : {"a.png", "a.exr"}) EXPECT_FALSE(std::filesystem::exists(dir / f)) << f;
}

TEST(CliPolarizer, FormsWithoutAnSPSplitAreRefusedWithTheWayOut) {
    const auto r = test::run_glance("render sphere --polarizer 45 --blend schlick -o /dev/null");
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("--polarizer"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("exact"), std::string::npos) << r.err;
    const auto angle = test::run_glance("render sphere --polarizer 1e9 --blend exact -o /dev/null");
    EXPECT_EQ(angle.status, 1);
    EXPECT_NE(angle.err.find("--polarizer"), std::string::npos) << angle.err;
}

TEST(CliPolarizer, CompareShowsFilterAnglesAsPanels) {
    test::ScratchDir dir;
    const auto r = test::run_glance("compare sphere --size 48x48 --spp 1 -q --panels polarizer:0,polarizer:90 -o '" +
                                    dir / "c.png" + "'");
    ASSERT_EQ(r.status, 0) << r.err;
    const glance::Image sheet = glance::load_image(dir / "c.png");
    EXPECT_EQ(sheet.width, 3 * 48); // six panels: three columns
    const auto bad = test::run_glance("compare sphere --panels polarizer:x -o '" + dir / "d.png" + "'");
    EXPECT_EQ(bad.status, 1);
    EXPECT_NE(bad.err.find("polarizer:x"), std::string::npos) << bad.err;
}
