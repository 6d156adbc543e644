// 8-bit inputs: PNG through libpng's simplified API, JPEG through libjpeg-turbo's TurboJPEG API
// (PNG output: png_writer.cpp).
//
// Why not stb_image here: its decoders are not hardened against hostile files. Fuzzing glance
// found an out-of-bounds read in stb_image's JPEG Huffman decoder within seconds (the input is
// kept in tests/image/regression/). libpng and libjpeg-turbo are the reference decoders, fuzzed
// upstream (OSS-Fuzz) and maintained by Debian's security team. A truncated JPEG is an error here
// (TJFLAG_STOPONWARNING), not an image padded with grey.
#include "formats.h"

#include "glance/error.h"

#include <png.h>
#include <turbojpeg.h>

#include <array>
#include <csetjmp>
#include <cstdint>
#include <string>
#include <cstring>
#include <memory>

namespace glance::detail {

namespace {
Image to_linear(const unsigned char* data, int w, int h, int channels) {
    std::array<float, 256> lut{};
    for (int i = 0; i < 256; ++i) lut[i] = srgb_to_linear(float(i) / 255.0f);
    Image img(w, h, channels);
    for (std::size_t i = 0; i < img.pixels.size(); ++i)
        img.pixels[i] = (channels == 4 && i % 4 == 3) ? float(data[i]) / 255.0f : lut[data[i]];
    return img;
}
} // namespace

Image decode_png(const std::string& path, const std::vector<unsigned char>& bytes, const ImageLimits& limits) {
    png_image png;
    std::memset(&png, 0, sizeof png);
    png.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_memory(&png, bytes.data(), bytes.size()))
        throw Error(path + ": corrupt PNG (" + png.message + ")");
    const std::unique_ptr<png_image, void (*)(png_image*)> guard(&png, png_image_free);
    check_image_size(path, png.width, png.height, limits);
    // Allocation follows evidence: deflate expands at most 1032:1 (zlib's technical details), so
    // fewer bytes than one per 1032 of the smallest decoded size (1 bit a pixel, a filter byte
    // a row) cannot hold the image.
    const std::uint64_t least = (std::uint64_t(png.width) / 8 + 1) * png.height / 1032;
    if (bytes.size() < least)
        throw Error(path + ": truncated PNG: " + std::to_string(png.width) + "x" + std::to_string(png.height) +
                    " pixels need at least " + std::to_string(least) + " bytes, the file has " + std::to_string(bytes.size()));
    const bool alpha = (png.format & PNG_FORMAT_FLAG_ALPHA) != 0;
    png.format = alpha ? PNG_FORMAT_RGBA : PNG_FORMAT_RGB; // 8-bit sRGB
    std::vector<unsigned char> pixels(PNG_IMAGE_SIZE(png));
    if (!png_image_finish_read(&png, nullptr, pixels.data(), 0, nullptr))
        throw Error(path + ": corrupt PNG (" + png.message + ")");
    return to_linear(pixels.data(), int(png.width), int(png.height), alpha ? 4 : 3);
}

Image decode_jpeg(const std::string& path, const std::vector<unsigned char>& bytes, const ImageLimits& limits) {
    const std::unique_ptr<void, int (*)(tjhandle)> tj(tjInitDecompress(), tjDestroy);
    if (!tj) throw Error(path + ": cannot start the JPEG decoder");
    const auto why = [&] { return std::string(tjGetErrorStr2(tj.get())); };
    int w = 0, h = 0, subsamp = 0, colorspace = 0;
    if (bytes.size() > 0xffffffffu) throw Error(path + ": file too large");
    const auto size = static_cast<unsigned long>(bytes.size());
    if (tjDecompressHeader3(tj.get(), bytes.data(), size, &w, &h, &subsamp, &colorspace) != 0)
        throw Error(path + ": corrupt JPEG (" + why() + ")");
    check_image_size(path, w, h, limits);
    // Allocation follows evidence: Huffman coding spends at least one bit on the DC term of each
    // 8x8 luminance block, so a file smaller than one byte per 8 blocks cannot hold the image
    // (arithmetic-coded JPEGs can be smaller, and such extreme ones are refused with this rule).
    const std::uint64_t blocks = std::uint64_t((w + 7) / 8) * std::uint64_t((h + 7) / 8);
    if (bytes.size() < blocks / 8)
        throw Error(path + ": truncated JPEG: " + std::to_string(w) + "x" + std::to_string(h) + " pixels need at least " +
                    std::to_string(blocks / 8) + " bytes, the file has " + std::to_string(bytes.size()));
    std::vector<unsigned char> pixels(std::size_t(w) * h * 3);
    if (tjDecompress2(tj.get(), bytes.data(), size, pixels.data(), w, 0, h, TJPF_RGB, TJFLAG_STOPONWARNING) != 0)
        throw Error(path + ": corrupt or truncated JPEG (" + why() + ")");
    return to_linear(pixels.data(), w, h, 3);
}

} // namespace glance::detail
