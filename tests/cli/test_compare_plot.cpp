#include "support.h"

#include <glance/image/image.h>

#include <gtest/gtest.h>
#include <tinyxml2.h>

#include <algorithm>

namespace {
float panel_max(const glance::Image& sheet, int px, int py, int w, int h) {
    float m = 0.0f;
    for (int y = py; y < py + h; ++y)
        for (int x = px; x < px + w; ++x)
            for (int c = 0; c < 3; ++c) m = std::max(m, sheet.at(x, y)[c]);
    return m;
}
float panel_mean(const glance::Image& sheet, int px, int py, int w, int h) {
    double s = 0;
    for (int y = py; y < py + h; ++y)
        for (int x = px; x < px + w; ++x) s += sheet.at(x, y)[1];
    return float(s / (double(w) * h));
}
} // namespace

TEST(Compare, FourLabelledPanelsAndTheHdrSunSurvivesOnlyInD) {
    test::ScratchDir d;
    const auto r = test::run_glance("compare sphere --size 120x120 --spp 16 --quiet -o '" + d / "sheet.png" + "'");
    ASSERT_EQ(r.status, 0) << r.err;
    const glance::Image sheet = glance::load_image(d / "sheet.png");
    const int label = 20;
    ASSERT_EQ(sheet.width, 240);
    ASSERT_EQ(sheet.height, 2 * (120 + label));
    // Each label bar is dark with white text in it.
    for (int i = 0; i < 4; ++i) {
        const int ox = (i % 2) * 120, oy = (i / 2) * 140 + 120;
        EXPECT_GT(panel_max(sheet, ox, oy, 120, label), 0.9f) << "label text in panel " << i;
        EXPECT_LT(panel_mean(sheet, ox, oy, 120, label), 0.2f) << "label bar in panel " << i;
    }
    // (c) and (d) differ only in the map's range: the 8-bit panel lost the sun's highlight.
    const float c_max = panel_max(sheet, 0, 140, 120, 120), d_max = panel_max(sheet, 120, 140, 120, 120);
    EXPECT_GT(d_max, 0.95f);
    EXPECT_LT(c_max, d_max - 0.1f);
}

TEST(Compare, ExtraPanels) {
    test::ScratchDir d;
    const auto r = test::run_glance("compare sphere --size 60x60 --spp 1 --quiet --panels exact,cook-torrance,fresnel-aov,diff -o '" +
                                    d / "sheet.png" + "'");
    ASSERT_EQ(r.status, 0) << r.err;
    const glance::Image sheet = glance::load_image(d / "sheet.png");
    EXPECT_EQ(sheet.width, 3 * 60) << "eight panels in three columns";
    EXPECT_EQ(sheet.height, 3 * (60 + 20));
}

TEST(CompareBadInput, Errors) {
    test::ScratchDir d;
    for (const std::string& args : {std::string("--panels exact,sparkle"), std::string("-o '") + d / "s.exr" + "'",
                                    std::string("-o '") + d / "no/dir/s.png" + "'", std::string("--size 0x4"),
                                    std::string("--material vibranium"), std::string("--blend exact")}) {
        const auto r = test::run_glance("compare sphere --quiet --size 16x16 " + args, d.path.string());
        EXPECT_NE(r.status, 0) << args;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    }
    EXPECT_EQ(d.file_count(), 0u);
}

TEST(Plot, SvgIsXmlWithCurvesMarksAndTextAsText) {
    test::ScratchDir d;
    const auto r = test::run_glance("plot --ior 1.5,0.6667 --models exact,schlick,cook-torrance --material gold -o '" + d / "f.svg" + "'");
    ASSERT_EQ(r.status, 0) << r.err;
    tinyxml2::XMLDocument doc;
    ASSERT_EQ(doc.LoadFile((d / "f.svg").c_str()), tinyxml2::XML_SUCCESS);
    const tinyxml2::XMLElement* svg = doc.RootElement();
    ASSERT_STREQ(svg->Name(), "svg");
    EXPECT_STREQ(svg->Attribute("version"), "1.1");
    int polylines = 0, dashed = 0;
    std::string text;
    for (const auto* e = svg->FirstChildElement(); e; e = e->NextSiblingElement()) {
        if (std::string(e->Name()) == "polyline") {
            ++polylines;
            dashed += e->Attribute("stroke-dasharray") != nullptr;
        }
        if (std::string(e->Name()) == "text" && e->GetText()) text += std::string(e->GetText()) + "\n";
    }
    EXPECT_GT(polylines, 20);
    EXPECT_GT(dashed, 4) << "s and p are dashed";
    EXPECT_NE(text.find("θB 56.3°"), std::string::npos) << "Brewster's angle for 1.5";
    EXPECT_NE(text.find("θc 41.8°"), std::string::npos) << "the critical angle for 1/1.5";
    EXPECT_NE(text.find("gold 650 nm"), std::string::npos);
    EXPECT_NE(text.find("Schlick − exact"), std::string::npos);
}

TEST(Plot, PngUsesTheSameDrawing) {
    test::ScratchDir d;
    const auto r = test::run_glance("plot -o '" + d / "f.png" + "'");
    ASSERT_EQ(r.status, 0) << r.err;
    const glance::Image img = glance::load_image(d / "f.png");
    EXPECT_EQ(img.width, 960);
    EXPECT_EQ(img.height, 700);
    EXPECT_LT(panel_mean(img, 0, 0, 960, 700), 0.99f) << "something is drawn on the white page";
}

TEST(PlotBadInput, Errors) {
    test::ScratchDir d;
    for (const std::string& args : {std::string("--ior 0"), std::string("--ior 1.5,x"), std::string("--models exact,phong"),
                                    std::string("--material unobtainium"), std::string("-o '") + d / "f.pdf" + "'",
                                    std::string("-o '") + d / "no/dir/f.svg" + "'", std::string("--ior ''")}) {
        const auto r = test::run_glance("plot " + args, d.path.string());
        EXPECT_EQ(r.status, 1) << args << ": " << r.err;
        EXPECT_EQ(r.err.rfind("glance: error: ", 0), 0u) << r.err;
    }
    EXPECT_EQ(d.file_count(), 0u);
}

// The schlick:F90 fix at the level the bug was seen: `--blend schlick:1` is `--blend schlick` to
// the byte, from the denser side (eta < 1, TIR past 41.8°) as from outside.
TEST(Render, BlendSchlickOneIsSchlickInEveryMedium) {
    test::ScratchDir d;
    for (const char* ior : {"0.6667", "1.5"}) {
        std::string images[2];
        int i = 0;
        for (const char* blend : {"schlick", "schlick:1"}) {
            const std::string out = d / (std::string(blend) == "schlick" ? "plain.pfm" : "f90.pfm");
            const auto r = test::run_glance(std::string("render sphere --quiet --size 48x48 --spp 1 --ior ") + ior + " --blend " + blend +
                                            " -o '" + out + "'");
            ASSERT_EQ(r.status, 0) << r.err;
            images[i++] = test::read_bytes(out);
        }
        EXPECT_FALSE(images[0].empty());
        EXPECT_TRUE(images[0] == images[1]) << "--ior " << ior;
    }
}
