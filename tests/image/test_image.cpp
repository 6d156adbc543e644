#include "support.h"

#include <glance/core/error.h>
#include <glance/image/image.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

using glance::Image;

namespace {
Image gradient(int w, int h, int channels = 3) {
    Image img(w, h, channels);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            float* p = img.at(x, y);
            p[0] = 0.01f + float(x) / float(w) * 100.0f; // up to 100: HDR range
            p[1] = float(y) / float(h);
            p[2] = 0.25f + 0.001f * float(x * y);
            if (channels == 4) p[3] = float(x % 2);
        }
    return img;
}

} // namespace

TEST(Image, PfmRoundTripIsExactAndBottomUp) {
    test::ScratchDir dir;
    const Image img = gradient(7, 5);
    glance::write_image(dir / "a.pfm", img);
    const std::string bytes = test::read_bytes(dir / "a.pfm");
    ASSERT_EQ(bytes.rfind("PF\n7 5\n-1.0\n", 0), 0u) << "PF header with a negative (little-endian) scale";
    float first;
    std::memcpy(&first, bytes.data() + std::strlen("PF\n7 5\n-1.0\n"), 4);
    EXPECT_EQ(first, img.at(0, 4)[0]) << "the first stored row is the bottom one";
    const Image back = glance::load_image(dir / "a.pfm");
    ASSERT_EQ(back.width, 7);
    ASSERT_EQ(back.height, 5);
    EXPECT_EQ(back.pixels, img.pixels);
}

TEST(Image, ExrRoundTripIsExact) {
    test::ScratchDir dir;
    const Image img = gradient(9, 4);
    glance::write_image(dir / "a.exr", img);
    const Image back = glance::load_image(dir / "a.exr");
    ASSERT_EQ(back.width, 9);
    EXPECT_EQ(back.pixels, img.pixels);
}

TEST(Image, RadianceHdrRoundTripWithinRgbePrecision) {
    test::ScratchDir dir;
    const Image img = gradient(40, 6); // wide enough for run-length scanlines
    glance::write_image(dir / "a.hdr", img);
    const Image back = glance::load_image(dir / "a.hdr");
    ASSERT_EQ(back.width, 40);
    for (std::size_t i = 0; i < img.pixels.size(); ++i) {
        // RGBE shares one exponent: each channel is exact to 1/256 of the largest channel.
        const float* p = &img.pixels[i / 3 * 3];
        const float scale = std::max({p[0], p[1], p[2]});
        EXPECT_NEAR(back.pixels[i], img.pixels[i], scale / 128.0f) << i;
    }
}

TEST(Image, LinearOutputsHoldRadianceTimesTwoToTheExposure) {
    test::ScratchDir dir;
    const Image img = gradient(4, 4);
    glance::write_image(dir / "e.pfm", img, {.exposure = 2.0f, .tone_map = glance::ToneMap::Aces});
    const Image back = glance::load_image(dir / "e.pfm");
    for (std::size_t i = 0; i < img.pixels.size(); ++i) EXPECT_FLOAT_EQ(back.pixels[i], 4.0f * img.pixels[i]);
}

TEST(Image, PngIsSrgbEncodedAndDecodedToLinear) {
    test::ScratchDir dir;
    Image img(2, 1, 3);
    for (int c = 0; c < 3; ++c) {
        img.at(0, 0)[c] = 0.5f;   // linear mid grey: sRGB code 188
        img.at(1, 0)[c] = 0.214f; // sRGB code 128
    }
    glance::write_image(dir / "g.png", img, {.exposure = 0.0f, .tone_map = glance::ToneMap::None});
    const Image back = glance::load_image(dir / "g.png");
    EXPECT_NEAR(back.at(0, 0)[0], glance::srgb_to_linear(188.0f / 255.0f), 1e-6);
    EXPECT_NEAR(back.at(0, 0)[0], 0.5f, 0.005f);
    EXPECT_NEAR(back.at(1, 0)[1], 0.214f, 0.004f);
}

TEST(Image, PngKeepsAlpha) {
    test::ScratchDir dir;
    const Image img = gradient(4, 2, 4);
    glance::write_image(dir / "a.png", img);
    const Image back = glance::load_image(dir / "a.png");
    ASSERT_EQ(back.channels, 4);
    EXPECT_EQ(back.at(0, 0)[3], 0.0f);
    EXPECT_EQ(back.at(1, 0)[3], 1.0f);
}

TEST(Image, SrgbTransferRoundTrips) {
    for (int i = 0; i <= 100; ++i) {
        const float v = float(i) / 100.0f;
        EXPECT_NEAR(glance::srgb_to_linear(glance::linear_to_srgb(v)), v, 1e-5);
    }
}

TEST(Image, ToneMapsAreMonotoneAndBounded) {
    for (auto op : {glance::ToneMap::None, glance::ToneMap::Reinhard, glance::ToneMap::Aces}) {
        float prev = glance::tone_map(0.0f, op);
        EXPECT_EQ(prev, 0.0f);
        for (float v = 0.01f; v < 1e5f; v *= 1.2f) {
            const float t = glance::tone_map(v, op);
            EXPECT_GE(t, prev);
            EXPECT_LE(t, 1.0f);
            prev = t;
        }
        EXPECT_EQ(glance::tone_map(std::nanf(""), op), 0.0f);
    }
    EXPECT_NEAR(glance::tone_map(1.0f, glance::ToneMap::Reinhard), 0.5f, 1e-6);
    EXPECT_GT(glance::tone_map(1e4f, glance::ToneMap::Aces), 0.99f);
}

TEST(Image, UnknownOutputExtensionIsRefused) {
    EXPECT_NE(test::error_of([] { glance::format_from_path("x.tiff"); }).find("unknown output type"), std::string::npos);
}

TEST(ImageBadInput, MissingFileNamesTheFile) {
    const std::string e = test::error_of([] { glance::load_image("/nonexistent/map.hdr"); });
    EXPECT_NE(e.find("/nonexistent/map.hdr"), std::string::npos) << e;
}

TEST(ImageBadInput, EmptyAndUnknownFiles) {
    test::ScratchDir dir;
    test::write_bytes(dir / "empty.hdr", "");
    test::write_bytes(dir / "text.png", "hello, world");
    EXPECT_NE(test::error_of([&] { glance::load_image(dir / "empty.hdr"); }).find("empty"), std::string::npos);
    EXPECT_NE(test::error_of([&] { glance::load_image(dir / "text.png"); }).find("unknown image format"), std::string::npos);
}

TEST(ImageBadInput, TruncatedRadianceHdrSaysWhere) {
    test::ScratchDir dir;
    glance::write_image(dir / "a.hdr", gradient(64, 32));
    const std::string bytes = test::read_bytes(dir / "a.hdr");
    test::write_bytes(dir / "cut.hdr", bytes.substr(0, bytes.size() / 2));
    const std::string e = test::error_of([&] { glance::load_image(dir / "cut.hdr"); });
    EXPECT_NE(e.find("truncated at scanline"), std::string::npos) << e;
    test::write_bytes(dir / "head.hdr", "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n");
    EXPECT_NE(test::error_of([&] { glance::load_image(dir / "head.hdr"); }).find("truncated Radiance header"), std::string::npos);
    test::write_bytes(dir / "xyze.hdr", "#?RADIANCE\nFORMAT=32-bit_rle_xyze\n\n-Y 1 +X 1\nabcd");
    EXPECT_NE(test::error_of([&] { glance::load_image(dir / "xyze.hdr"); }).find("unsupported"), std::string::npos);
}

// Issue 22's review: within raised limits, an image whose pixels alone would not fit this
// machine's memory is refused from its header (a 100-byte PFM declaring 2^21 x 2^20 pixels).
TEST(ImageBadInput, AnImageLargerThanMemoryIsRefusedFromItsHeader) {
    glance::ImageLimits raised;
    raised.max_side = 1 << 22;
    raised.max_pixels = std::int64_t(1) << 42;
    const std::string problem = glance::image_size_problem(std::int64_t(1) << 21, std::int64_t(1) << 20, raised);
    EXPECT_NE(problem.find("more than this machine's memory allows"), std::string::npos) << problem;
    EXPECT_EQ(glance::image_size_problem(64, 64, raised), ""); // small images pass as before
    test::ScratchDir dir;
    test::write_bytes(dir / "vast.pfm", "PF\n2097152 1048576\n-1.0\n");
    const std::string e = test::error_of([&] { glance::load_image(dir / "vast.pfm", raised); });
    EXPECT_NE(e.find("vast.pfm: image size 2097152x1048576 needs"), std::string::npos) << e;
}

TEST(ImageBadInput, AbsurdSizesAreRefusedBeforeAllocation) {
    test::ScratchDir dir;
    test::write_bytes(dir / "huge.hdr", "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 2000000000 +X 2000000000\n");
    test::write_bytes(dir / "huge.pfm", "PF\n100000 100000\n-1.0\n");
    test::write_bytes(dir / "neg.pfm", "PF\n-4 4\n-1.0\n");
    EXPECT_NE(test::error_of([&] { glance::load_image(dir / "huge.hdr"); }).find("exceeds the limit"), std::string::npos);
    EXPECT_NE(test::error_of([&] { glance::load_image(dir / "huge.pfm"); }).find("exceeds the limit"), std::string::npos);
    EXPECT_NE(test::error_of([&] { glance::load_image(dir / "neg.pfm"); }).find("invalid image size"), std::string::npos);
}

TEST(ImageBadInput, TruncatedPfm) {
    test::ScratchDir dir;
    test::write_bytes(dir / "cut.pfm", "PF\n4 4\n-1.0\n0123456789");
    EXPECT_NE(test::error_of([&] { glance::load_image(dir / "cut.pfm"); }).find("truncated PFM"), std::string::npos);
}

TEST(ImageBadInput, CorruptExrAndPng) {
    test::ScratchDir dir;
    glance::write_image(dir / "a.exr", gradient(32, 32));
    const std::string exr = test::read_bytes(dir / "a.exr");
    test::write_bytes(dir / "cut.exr", exr.substr(0, exr.size() / 2));
    test::write_bytes(dir / "junk.exr", std::string("\x76\x2f\x31\x01", 4) + std::string(200, '\x7f'));
    EXPECT_NE(test::error_of([&] { glance::load_image(dir / "cut.exr"); }).find("cut.exr"), std::string::npos);
    EXPECT_NE(test::error_of([&] { glance::load_image(dir / "junk.exr"); }).find("cannot read EXR"), std::string::npos);
    test::write_bytes(dir / "junk.png", "\x89PNG\r\n\x1a\n garbage garbage");
    test::write_bytes(dir / "junk.jpg", "\xff\xd8\xff garbage");
    EXPECT_NE(test::error_of([&] { glance::load_image(dir / "junk.png"); }).find("junk.png"), std::string::npos);
    EXPECT_NE(test::error_of([&] { glance::load_image(dir / "junk.jpg"); }).find("junk.jpg"), std::string::npos);
}

TEST(ImageWrite, FailedWriteLeavesNothingBehind) {
    test::ScratchDir dir;
    EXPECT_THROW(glance::write_image(dir / "missing/sub/out.png", gradient(2, 2)), glance::Error);
    EXPECT_EQ(dir.file_count(), 0u);
}

TEST(ImageWrite, ReplacesAnExistingFileWholeAndLeavesNoTemporary) {
    test::ScratchDir dir;
    test::write_bytes(dir / "out.pfm", "old contents");
    glance::write_image(dir / "out.pfm", gradient(3, 3));
    EXPECT_EQ(glance::load_image(dir / "out.pfm").width, 3);
    EXPECT_EQ(dir.file_count(), 1u) << "no temporary file left beside the output";
}

TEST(ImageSharedData, CityHdrAndExrAgree) {
    SKIP_WITHOUT_SHARED_DATA("env/city.exr");
    const Image hdr = glance::load_image(test::shared_data("env/city.hdr"));
    const Image exr = glance::load_image(test::shared_data("env/city.exr"));
    ASSERT_EQ(hdr.width, 1024);
    ASSERT_EQ(hdr.height, 512);
    ASSERT_EQ(exr.width, 1024);
    double diff = 0.0, sum = 0.0;
    for (std::size_t i = 0; i < hdr.pixels.size(); ++i) {
        diff += std::abs(hdr.pixels[i] - std::max(exr.pixels[i], 0.0f));
        sum += hdr.pixels[i];
    }
    EXPECT_LT(diff / sum, 0.02) << "the same pixels, up to RGBE rounding";
}

TEST(ImageRegression, FuzzFindingsAreErrorsNotCrashes) {
    // Inputs that once crashed a decoder (found by fuzz/); each must now load or fail cleanly.
    int files = 0;
    for (const auto& e : std::filesystem::directory_iterator(std::string(GLANCE_TEST_DIR) + "/image/regression")) {
        ++files;
        try {
            const Image img = glance::load_image(e.path().string());
            EXPECT_EQ(img.pixels.size(), std::size_t(img.width) * img.height * img.channels);
        } catch (const glance::Error& err) {
            EXPECT_NE(std::string(err.what()).find(e.path().filename().string()), std::string::npos);
        }
    }
    EXPECT_GT(files, 0);
}

TEST(ImageBadInput, TruncatedJpegIsAnError) {
    test::ScratchDir dir;
    const std::string jpg = test::read_bytes(std::string(GLANCE_TEST_DIR) + "/../fuzz/corpus/image/tiny.jpg");
    ASSERT_GT(jpg.size(), 100u);
    test::write_bytes(dir / "whole.jpg", jpg);
    EXPECT_EQ(glance::load_image(dir / "whole.jpg").width, 16);
    test::write_bytes(dir / "cut.jpg", jpg.substr(0, jpg.size() * 2 / 3));
    EXPECT_NE(test::error_of([&] { glance::load_image(dir / "cut.jpg"); }).find("JPEG"), std::string::npos);
}
