// 8-bit inputs: PNG through libpng's simplified API, JPEG through libjpeg-turbo's TurboJPEG API
// (PNG output: png_writer.cpp).
//
// Why not stb_image here: its decoders are not hardened against hostile files. Fuzzing glance
// found an out-of-bounds read in stb_image's JPEG Huffman decoder within seconds (the input is
// kept in tests/image/regression/). libpng and libjpeg-turbo are the reference decoders, fuzzed
// upstream (OSS-Fuzz) and maintained by Debian's security team. A truncated JPEG is an error here
// (TJFLAG_STOPONWARNING), not an image padded with grey.
#include "formats.h"

#include "glance/core/error.h"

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

namespace {
// The PNG's header, read by libpng (nothing decoded yet), with the file's evidence checked:
// deflate expands at most 1032:1 (zlib's technical details), so fewer bytes than one per 1032
// of the smallest decoded size (1 bit a pixel, a filter byte a row) cannot hold the image.
struct PngReader {
    png_image png;
    explicit PngReader(const std::string& path, const std::vector<unsigned char>& bytes, const ImageLimits& limits) {
        std::memset(&png, 0, sizeof png);
        png.version = PNG_IMAGE_VERSION;
        if (!png_image_begin_read_from_memory(&png, bytes.data(), bytes.size()))
            throw Error(path + ": corrupt PNG (" + png.message + ")");
        // A refusal below leaves the constructor, so the destructor will not free libpng's state.
        try {
            check_image_size(path, png.width, png.height, limits);
            const std::uint64_t least = (std::uint64_t(png.width) / 8 + 1) * png.height / 1032;
            if (bytes.size() < least)
                throw Error(path + ": truncated PNG: " + std::to_string(png.width) + "x" + std::to_string(png.height) +
                            " pixels need at least " + std::to_string(least) + " bytes, the file has " +
                            std::to_string(bytes.size()));
        } catch (...) {
            png_image_free(&png);
            throw;
        }
    }
    ~PngReader() { png_image_free(&png); }
    PngReader(const PngReader&) = delete;
    PngReader& operator=(const PngReader&) = delete;
    bool alpha() const { return (png.format & PNG_FORMAT_FLAG_ALPHA) != 0; }
};

// The JPEG's header, by TurboJPEG, with the file's evidence checked: Huffman coding spends at
// least one bit on the DC term of each 8x8 luminance block, so a file smaller than one byte per 8
// blocks cannot hold the image (arithmetic-coded JPEGs can be smaller, and such extreme ones are
// refused with this rule).
struct JpegReader {
    std::unique_ptr<void, int (*)(tjhandle)> tj{tjInitDecompress(), tjDestroy};
    int w = 0, h = 0;
    unsigned long size = 0;
    std::string why() const { return std::string(tjGetErrorStr2(tj.get())); }
    JpegReader(const std::string& path, const std::vector<unsigned char>& bytes, const ImageLimits& limits) {
        if (!tj) throw Error(path + ": cannot start the JPEG decoder");
        if (bytes.size() > 0xffffffffu) throw Error(path + ": file too large");
        size = static_cast<unsigned long>(bytes.size());
        int subsamp = 0, colorspace = 0;
        if (tjDecompressHeader3(tj.get(), bytes.data(), size, &w, &h, &subsamp, &colorspace) != 0)
            throw Error(path + ": corrupt JPEG (" + why() + ")");
        check_image_size(path, w, h, limits);
        const std::uint64_t blocks = std::uint64_t((w + 7) / 8) * std::uint64_t((h + 7) / 8);
        if (bytes.size() < blocks / 8)
            throw Error(path + ": truncated JPEG: " + std::to_string(w) + "x" + std::to_string(h) + " pixels need at least " +
                        std::to_string(blocks / 8) + " bytes, the file has " + std::to_string(bytes.size()));
    }
};
} // namespace

LdrHeader ldr_header(const std::string& path, const std::vector<unsigned char>& bytes, const ImageLimits& limits) {
    if (bytes.size() >= 8 && std::memcmp(bytes.data(), "\x89PNG\r\n\x1a\n", 8) == 0) {
        const PngReader r(path, bytes, limits);
        return {int(r.png.width), int(r.png.height), r.alpha() ? 4 : 3};
    }
    if (bytes.size() >= 3 && std::memcmp(bytes.data(), "\xff\xd8\xff", 3) == 0) {
        const JpegReader r(path, bytes, limits);
        return {r.w, r.h, 3};
    }
    throw Error(path + ": not a PNG or JPEG image");
}

Ldr8 decode_ldr8(const std::string& path, const std::vector<unsigned char>& bytes, const ImageLimits& limits) {
    Ldr8 out;
    if (bytes.size() >= 8 && std::memcmp(bytes.data(), "\x89PNG\r\n\x1a\n", 8) == 0) {
        PngReader r(path, bytes, limits);
        out.width = int(r.png.width), out.height = int(r.png.height), out.channels = r.alpha() ? 4 : 3;
        r.png.format = r.alpha() ? PNG_FORMAT_RGBA : PNG_FORMAT_RGB; // 8-bit sRGB
        out.pixels.resize(PNG_IMAGE_SIZE(r.png));
        if (!png_image_finish_read(&r.png, nullptr, out.pixels.data(), 0, nullptr))
            throw Error(path + ": corrupt PNG (" + r.png.message + ")");
        return out;
    }
    const JpegReader r(path, bytes, limits);
    out.width = r.w, out.height = r.h, out.channels = 3;
    out.pixels.resize(std::size_t(r.w) * std::size_t(r.h) * 3);
    if (tjDecompress2(r.tj.get(), bytes.data(), r.size, out.pixels.data(), r.w, 0, r.h, TJPF_RGB, TJFLAG_STOPONWARNING) != 0)
        throw Error(path + ": corrupt or truncated JPEG (" + r.why() + ")");
    return out;
}

Image decode_png(const std::string& path, const std::vector<unsigned char>& bytes, const ImageLimits& limits) {
    const Ldr8 p = decode_ldr8(path, bytes, limits);
    return to_linear(p.pixels.data(), p.width, p.height, p.channels);
}

Image decode_jpeg(const std::string& path, const std::vector<unsigned char>& bytes, const ImageLimits& limits) {
    const Ldr8 p = decode_ldr8(path, bytes, limits);
    return to_linear(p.pixels.data(), p.width, p.height, p.channels);
}

} // namespace glance::detail
