// glance's PNG writer (src/image/png_writer.cpp) against libpng, the reference reader: every
// file reads back to the same 8-bit values, its chunks are the ones the writer documents, and
// each chunk's CRC is that of its bytes.
#include "../../src/image/formats.h"

#include <glance/core/error.h>

#include <gtest/gtest.h>
#include <png.h>
#include <zlib.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace {

std::vector<unsigned char> read_with_libpng(const std::vector<unsigned char>& file, int channels, int& w, int& h) {
    png_image img{};
    img.version = PNG_IMAGE_VERSION;
    EXPECT_TRUE(png_image_begin_read_from_memory(&img, file.data(), file.size())) << img.message;
    img.format = channels == 4 ? PNG_FORMAT_RGBA : PNG_FORMAT_RGB;
    std::vector<unsigned char> out(PNG_IMAGE_SIZE(img));
    EXPECT_TRUE(png_image_finish_read(&img, nullptr, out.data(), 0, nullptr)) << img.message;
    w = int(img.width);
    h = int(img.height);
    return out;
}

std::uint32_t be32(const unsigned char* p) { return std::uint32_t(p[0]) << 24 | p[1] << 16 | p[2] << 8 | p[3]; }

} // namespace

TEST(PngWriter, LibpngReadsBackTheSameValuesAndValidChunks) {
    std::mt19937 rng(7);
    for (const int channels : {3, 4})
        for (const auto& [w, h] : {std::pair{1, 1}, std::pair{37, 23}, std::pair{600, 3}}) {
            std::vector<unsigned char> pixels(std::size_t(w) * h * channels);
            for (std::size_t i = 0; i < pixels.size(); ++i) // noise and smooth ramps: both filters' cases
                pixels[i] = i % 5 == 0 ? static_cast<unsigned char>(rng()) : static_cast<unsigned char>(i / 7);
            const std::vector<unsigned char> file = glance::detail::encode_png8(pixels, w, h, channels, "glance render \x01 x");
            int rw = 0, rh = 0;
            EXPECT_EQ(read_with_libpng(file, channels, rw, rh), pixels) << w << "x" << h << "x" << channels;
            EXPECT_EQ(rw, w);
            EXPECT_EQ(rh, h);

            // The chunks in order, each CRC over its type and data (zlib's crc32, independent of the
            // writer's libdeflate).
            std::vector<std::string> types;
            std::string comment;
            for (std::size_t at = 8; at + 12 <= file.size();) {
                const std::uint32_t n = be32(&file[at]);
                ASSERT_LE(at + 12 + n, file.size());
                types.emplace_back(reinterpret_cast<const char*>(&file[at + 4]), 4);
                EXPECT_EQ(be32(&file[at + 8 + n]), std::uint32_t(crc32(0, &file[at + 4], n + 4))) << types.back();
                if (types.back() == "tEXt") comment.assign(reinterpret_cast<const char*>(&file[at + 8]), n);
                at += 12 + n;
            }
            ASSERT_GE(types.size(), 6u);
            EXPECT_EQ(types.front(), "IHDR");
            EXPECT_EQ(types.back(), "IEND");
            for (const char* t : {"cHRM", "gAMA", "sRGB", "tEXt", "IDAT"})
                EXPECT_NE(std::find(types.begin(), types.end(), t), types.end()) << t;
            EXPECT_EQ(comment.substr(0, 8), std::string("Comment\0", 8));
            EXPECT_EQ(comment.find('\x01'), std::string::npos) << "a control character reached the file";
        }
}

TEST(PngWriter, PixelsThatDoNotMatchTheSizeAreAnError) {
    EXPECT_THROW(glance::detail::encode_png8(std::vector<unsigned char>(11), 2, 2, 3, ""), glance::Error);
    EXPECT_THROW(glance::detail::encode_png8(std::vector<unsigned char>(12), 2, 2, 2, ""), glance::Error);
    EXPECT_THROW(glance::detail::encode_png8({}, 0, 0, 3, ""), glance::Error);
}
