// What the EXR and PNG writers say besides the pixels (primaries, premultiplied alpha, the
// command line), and the EXR channel layouts the reader accepts.
#include "glance/image/image.h"
#include "support.h"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStandardAttributes.h>

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace {

// A w × h EXR with the given channel names, every sample set to value.
void write_channels(const std::string& path, const std::vector<const char*>& names, float value) {
    const int w = 4, h = 3;
    std::vector<float> data(std::size_t(w) * h, value);
    Imf::Header header(w, h);
    for (const char* n : names) header.channels().insert(n, Imf::Channel(Imf::FLOAT));
    Imf::OutputFile out(path.c_str(), header);
    Imf::FrameBuffer fb;
    for (const char* n : names) fb.insert(n, Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(data.data()), sizeof(float), sizeof(float) * w));
    out.setFrameBuffer(fb);
    out.writePixels(h);
}

} // namespace

TEST(ExrMetadata, AlphaIsPremultipliedAndThePrimariesAreRec709) {
    test::ScratchDir d;
    glance::Image img(2, 2, 4);
    for (int i = 0; i < 4; ++i) {
        float* p = img.pixels.data() + i * 4;
        p[0] = 0.5f, p[1] = 1.0f, p[2] = 2.0f, p[3] = i == 0 ? 0.25f : 1.0f;
    }
    glance::WriteOptions options;
    options.comment = "glance render sphere --background transparent";
    glance::write_image(d / "a.exr", img, options);

    Imf::InputFile in((d / "a.exr").c_str());
    std::vector<float> r(4), a(4);
    Imf::FrameBuffer fb;
    fb.insert("R", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(r.data()), sizeof(float), 2 * sizeof(float)));
    fb.insert("A", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(a.data()), sizeof(float), 2 * sizeof(float)));
    in.setFrameBuffer(fb);
    in.readPixels(0, 1);
    EXPECT_FLOAT_EQ(a[0], 0.25f);
    EXPECT_FLOAT_EQ(r[0], 0.125f) << "colour premultiplied by alpha, as OpenEXR's convention is";
    EXPECT_FLOAT_EQ(r[1], 0.5f);
    ASSERT_TRUE(Imf::hasChromaticities(in.header()));
    const Imf::Chromaticities c = Imf::chromaticities(in.header());
    EXPECT_FLOAT_EQ(c.red.x, 0.64f);
    EXPECT_FLOAT_EQ(c.green.y, 0.60f);
    EXPECT_FLOAT_EQ(c.blue.x, 0.15f);
    EXPECT_NEAR(c.white.x, 0.3127f, 1e-6);
    ASSERT_TRUE(Imf::hasComments(in.header()));
    EXPECT_EQ(Imf::comments(in.header()), options.comment);
}

TEST(ExrMetadata, PngCarriesTheCommentAsText) {
    test::ScratchDir d;
    glance::WriteOptions options;
    options.comment = "glance compare --panels exact";
    glance::write_image(d / "a.png", glance::Image(3, 2, 3), options);
    const std::string bytes = test::read_bytes(d / "a.png");
    EXPECT_NE(bytes.find(std::string("tEXtComment") + '\0' + options.comment), std::string::npos);
    glance::write_image(d / "b.png", glance::Image(3, 2, 3));
    EXPECT_EQ(test::read_bytes(d / "b.png").find("tEXt"), std::string::npos) << "no comment, no chunk";
}

TEST(ExrMetadata, OneColourChannelOrYIsGreyAndOthersAreNamed) {
    test::ScratchDir d;
    for (const char* only : {"R", "G", "Y"}) {
        const std::string path = d / (std::string(only) + ".exr");
        write_channels(path, {only}, 0.75f);
        const glance::Image img = glance::load_image(path);
        ASSERT_EQ(img.channels, 3);
        for (const float v : img.pixels) ASSERT_EQ(v, 0.75f) << only;
    }
    write_channels(d / "rg.exr", {"R", "G"}, 0.5f);
    const glance::Image rg = glance::load_image(d / "rg.exr");
    EXPECT_EQ(rg.pixels[0], 0.5f);
    EXPECT_EQ(rg.pixels[1], 0.5f);
    EXPECT_EQ(rg.pixels[2], 0.0f) << "a missing third channel reads as 0";
    write_channels(d / "z.exr", {"Z", "A"}, 1.0f);
    const std::string e = test::error_of([&] { glance::load_image(d / "z.exr"); });
    EXPECT_NE(e.find("z.exr: EXR has no R, G, B or Y channel (it has: A, Z)"), std::string::npos) << e;
}
