// PNG writing: the chunks written here (PNG specification, 3rd edition, W3C 2025), the image data
// compressed in one call by libdeflate.
//
// Why not libpng's writer: it compresses through zlib, whose fastest level took 0.057 s for the
// standard 1024x1024 render; libdeflate's level 1 makes a smaller file in about a third of that
// (bench/README.md, "What each change bought"). The file is what libpng wrote before: IHDR; the
// sRGB, gAMA and cHRM chunks that libpng's png_set_sRGB_gAMA_and_cHRM writes (rendering intent
// perceptual, gamma 1/2.2 and the Rec. 709 / sRGB chromaticities, for readers that ignore sRGB);
// the comment as a tEXt "Comment"; every row with the "Up" filter; IEND. libpng reads every file
// back in the tests (CRCs and the zlib checksum included), and fuzz_encode encodes random images.
#include "formats.h"

#include "glance/core/error.h"

#include <libdeflate.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <memory>
#include <string>
#include <string_view>

namespace glance::detail {

namespace {

// resize and memcpy rather than vector::insert, about which GCC 12 warns falsely
// (-Wstringop-overflow) at -O3.
void put_bytes(std::vector<unsigned char>& out, const void* data, std::size_t size) {
    if (size == 0) return;
    const std::size_t at = out.size();
    out.resize(at + size);
    std::memcpy(out.data() + at, data, size);
}
/// PNG's integers: four bytes, most significant first (spec, 7.1).
void store_u32(unsigned char* p, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) p[i] = static_cast<unsigned char>(v >> (24 - 8 * i));
}
void put_u32(std::vector<unsigned char>& out, std::uint32_t v) {
    unsigned char b[4];
    store_u32(b, v);
    put_bytes(out, b, 4);
}

/// One chunk: length, type, data, and the CRC-32 of type and data (PNG spec, 5.3).
void put_chunk(std::vector<unsigned char>& out, const char (&type)[5], const unsigned char* data, std::size_t size) {
    put_u32(out, std::uint32_t(size));
    const std::size_t start = out.size();
    put_bytes(out, type, 4);
    put_bytes(out, data, size);
    put_u32(out, std::uint32_t(libdeflate_crc32(0, out.data() + start, out.size() - start)));
}
void put_chunk(std::vector<unsigned char>& out, const char (&type)[5], std::string_view data) {
    put_chunk(out, type, reinterpret_cast<const unsigned char*>(data.data()), data.size());
}

std::string u32(std::uint32_t v) {
    std::string b(4, '\0');
    store_u32(reinterpret_cast<unsigned char*>(b.data()), v);
    return b;
}

} // namespace

std::vector<unsigned char> encode_png_rows(std::vector<unsigned char> rows, int width, int height, int channels,
                                           const std::string& comment) {
    if (width <= 0 || height <= 0 || (channels != 3 && channels != 4) ||
        rows.size() != std::size_t(height) * (std::size_t(width) * std::size_t(channels) + 1))
        throw Error("cannot encode PNG: the pixels do not match " + std::to_string(width) + "x" + std::to_string(height));
    const std::size_t row = std::size_t(width) * channels + 1; // with its filter byte

    // Every row with the "Up" filter (type 2): each byte less the byte above it, modulo 256; the
    // first row's "above" is zero (spec, 7.3 and 9.2). In place, from the bottom up, so each row
    // is filtered against its original neighbour.
    for (int y = height - 1; y >= 0; --y) {
        unsigned char* cur = rows.data() + std::size_t(y) * row;
        cur[0] = 2;
        if (y == 0) break;
        const unsigned char* up = cur - row;
        for (std::size_t i = 1; i < row; ++i) cur[i] = static_cast<unsigned char>(cur[i] - up[i]);
    }
    const std::unique_ptr<libdeflate_compressor, void (*)(libdeflate_compressor*)> compressor(libdeflate_alloc_compressor(1),
                                                                                              libdeflate_free_compressor);
    if (!compressor) throw Error("cannot start the PNG encoder (out of memory)");

    std::vector<unsigned char> out;
    static constexpr unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    put_bytes(out, kSignature, 8);
    // IHDR: width, height, bit depth 8, colour type 2 (RGB) or 6 (RGBA), deflate, adaptive
    // filtering, no interlace.
    put_chunk(out, "IHDR", u32(std::uint32_t(width)) + u32(std::uint32_t(height)) + std::string{8, char(channels == 4 ? 6 : 2), 0, 0, 0});
    // cHRM: white point and primaries of sRGB (Rec. 709, D65) times 100000; gAMA 1/2.2 × 100000;
    // sRGB intent 0 (perceptual): the values png_set_sRGB_gAMA_and_cHRM writes.
    put_chunk(out, "cHRM", u32(31270) + u32(32900) + u32(64000) + u32(33000) + u32(30000) + u32(60000) + u32(15000) + u32(6000));
    put_chunk(out, "gAMA", u32(45455));
    put_chunk(out, "sRGB", std::string(1, '\0'));
    if (const std::string text = stored_comment(comment); !text.empty())
        put_chunk(out, "tEXt", std::string("Comment") + '\0' + text); // printable ASCII: Latin-1 as tEXt requires

    // One IDAT, compressed straight into the file (no copy of the stream): length, type, data, CRC.
    const std::size_t bound = libdeflate_zlib_compress_bound(compressor.get(), rows.size());
    if (bound > 0x7fffffffu) { // past one chunk's 2^31 - 1 bytes (raised limits only): a copy, in chunks of 1 GiB
        std::vector<unsigned char> stream(bound);
        const std::size_t size = libdeflate_zlib_compress(compressor.get(), rows.data(), rows.size(), stream.data(), bound);
        if (size == 0) throw Error("cannot encode PNG (compression failed)");
        for (std::size_t at = 0; at < size; at += std::size_t(1) << 30)
            put_chunk(out, "IDAT", stream.data() + at, std::min(std::size_t(1) << 30, size - at));
        put_chunk(out, "IEND", std::string_view());
        return out;
    }
    const std::size_t at = out.size();
    out.resize(at + 8 + bound);
    std::memcpy(out.data() + at + 4, "IDAT", 4);
    const std::size_t size = libdeflate_zlib_compress(compressor.get(), rows.data(), rows.size(), out.data() + at + 8, bound);
    if (size == 0) throw Error("cannot encode PNG (compression failed)");
    rows = {};
    out.resize(at + 8 + size);
    store_u32(out.data() + at, std::uint32_t(size));
    put_u32(out, std::uint32_t(libdeflate_crc32(0, out.data() + at + 4, size + 4)));
    put_chunk(out, "IEND", std::string_view());
    return out;
}

std::vector<unsigned char> encode_png8(const std::vector<unsigned char>& pixels, int width, int height, int channels,
                                       const std::string& comment) {
    if (width <= 0 || height <= 0 || (channels != 3 && channels != 4) ||
        pixels.size() != std::size_t(width) * std::size_t(height) * std::size_t(channels))
        throw Error("cannot encode PNG: the pixels do not match " + std::to_string(width) + "x" + std::to_string(height));
    const std::size_t row = std::size_t(width) * channels;
    std::vector<unsigned char> rows(std::size_t(height) * (row + 1));
    for (int y = 0; y < height; ++y) std::memcpy(rows.data() + std::size_t(y) * (row + 1) + 1, pixels.data() + std::size_t(y) * row, row);
    return encode_png_rows(std::move(rows), width, height, channels, comment);
}

} // namespace glance::detail
