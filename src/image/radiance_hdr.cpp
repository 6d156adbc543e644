// Radiance RGBE (.hdr) reader and writer.
//
// Why not stb_image's reader: on a truncated file it fills the missing scanlines with black and
// reports success, so a damaged map would render silently wrong. This reader says which scanline
// is missing. Format: G. Ward, "Real Pixels", Graphics Gems II (1991), and the Radiance file
// format notes: a text header ("#?RADIANCE", "FORMAT=32-bit_rle_rgbe", blank line), a resolution
// line "-Y H +X W", then H scanlines, each flat RGBE or "new" run-length encoded per channel.
#include "formats.h"

#include "glance/core/error.h"

#include <stb_image_write.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>

namespace glance::detail {

namespace {

struct Cursor {
    const std::vector<unsigned char>& bytes;
    std::size_t pos = 0;
    bool at_end() const { return pos >= bytes.size(); }
    std::size_t left() const { return bytes.size() - pos; }
    // One header line without its '\n'; false at end of file.
    bool line(std::string& out) {
        out.clear();
        while (pos < bytes.size() && bytes[pos] != '\n') {
            if (out.size() > 4096) return false; // no header line is this long
            out.push_back(static_cast<char>(bytes[pos++]));
        }
        if (pos >= bytes.size()) return false;
        ++pos;
        return true;
    }
};

// Radiance's colr_color: the mantissa's centre, (m + 0.5) · 2^(e − 136).
void rgbe_to_float(const unsigned char* rgbe, float* rgb) {
    if (rgbe[3] == 0) {
        rgb[0] = rgb[1] = rgb[2] = 0.0f;
        return;
    }
    const float f = std::ldexp(1.0f, int(rgbe[3]) - 136);
    for (int c = 0; c < 3; ++c) rgb[c] = (float(rgbe[c]) + 0.5f) * f;
}

} // namespace

Image decode_radiance_hdr(const std::string& path, const std::vector<unsigned char>& bytes,
                          const ImageLimits& limits) {
    Cursor in{bytes};
    std::string line;
    if (!in.line(line) || (line.rfind("#?", 0) != 0))
        throw Error(path + ": not a Radiance .hdr file (no '#?' signature)");
    bool format_ok = true;
    for (;;) {
        if (!in.line(line)) throw Error(path + ": truncated Radiance header (no blank line before the size)");
        if (line.empty()) break;
        if (line.rfind("FORMAT=", 0) == 0) format_ok = line == "FORMAT=32-bit_rle_rgbe";
    }
    if (!format_ok) throw Error(path + ": unsupported Radiance pixel format (only 32-bit_rle_rgbe)");
    if (!in.line(line)) throw Error(path + ": truncated Radiance header (no resolution line)");
    char ysign = 0, xsign = 0;
    long long h = 0, w = 0;
    char tail = 0;
    if (std::sscanf(line.c_str(), "%cY %lld %cX %lld %c", &ysign, &h, &xsign, &w, &tail) != 4 ||
        (ysign != '-' && ysign != '+') || xsign != '+')
        throw Error(path + ": unsupported Radiance resolution line '" + line.substr(0, 40) +
                    "' (expected '-Y H +X W')");
    check_image_size(path, w, h, limits);
    const int width = int(w), height = int(h);
    // Allocation follows evidence: the smallest scanline is flat RGBE (4 bytes a pixel) or, when
    // run-length encoding applies, a 4-byte start and per channel one 2-byte run per 127 pixels.
    const bool rle_possible = width >= 8 && width < 32768;
    const std::uint64_t min_scanline = rle_possible ? std::min<std::uint64_t>(4ull * width, 4 + 4 * 2 * ((width + 126) / 127))
                                                    : 4ull * width;
    if (min_scanline * std::uint64_t(height) > in.left())
        throw Error(path + ": truncated: " + std::to_string(height) + " scanlines of " + std::to_string(width) +
                    " pixels need at least " + std::to_string(min_scanline * std::uint64_t(height)) + " bytes, the file has " +
                    std::to_string(in.left()) + " after its header");

    Image img(width, height, 3);
    std::vector<unsigned char> scan(std::size_t(width) * 4);
    for (int y = 0; y < height; ++y) {
        const auto missing = [&] {
            return Error(path + ": truncated at scanline " + std::to_string(y) + " of " + std::to_string(height));
        };
        if (in.left() < 4) throw missing();
        const unsigned char* p = bytes.data() + in.pos;
        const bool rle = width >= 8 && width < 32768 && p[0] == 2 && p[1] == 2 && (p[2] & 0x80) == 0;
        if (!rle) { // flat scanline
            if (in.left() < scan.size()) throw missing();
            std::memcpy(scan.data(), p, scan.size());
            in.pos += scan.size();
        } else {
            if ((int(p[2]) << 8 | p[3]) != width)
                throw Error(path + ": corrupt run-length scanline " + std::to_string(y) + " (wrong length)");
            in.pos += 4;
            for (int c = 0; c < 4; ++c) {
                int x = 0;
                while (x < width) {
                    if (in.at_end()) throw missing();
                    int count = bytes[in.pos++];
                    const bool run = count > 128;
                    if (run) count -= 128;
                    if (count == 0 || x + count > width)
                        throw Error(path + ": corrupt run-length scanline " + std::to_string(y));
                    if (run) {
                        if (in.at_end()) throw missing();
                        const unsigned char v = bytes[in.pos++];
                        for (int i = 0; i < count; ++i) scan[std::size_t(x++) * 4 + c] = v;
                    } else {
                        if (in.left() < std::size_t(count)) throw missing();
                        for (int i = 0; i < count; ++i) scan[std::size_t(x++) * 4 + c] = bytes[in.pos++];
                    }
                }
            }
        }
        const int row = ysign == '-' ? y : height - 1 - y; // "+Y" stores the bottom row first
        for (int x = 0; x < width; ++x) rgbe_to_float(&scan[std::size_t(x) * 4], img.at(x, row));
    }
    return img;
}

// RGBE holds no negatives, NaN or infinity, and its largest value is just under 2^127 (stb's
// writer turns an exponent of 128, from FLT_MAX, into 0: black). As the other linear writers:
// NaN and negatives are written as 0, +inf and anything past the range as that largest value.
constexpr float kMaxRgbe = 0x1.fffffep126f;

std::vector<unsigned char> encode_radiance_hdr(const Image& image, float scale) {
    std::vector<float> rgb(std::size_t(image.width) * image.height * 3);
    for (std::size_t i = 0, n = std::size_t(image.width) * image.height; i < n; ++i)
        for (int c = 0; c < 3; ++c) {
            const float v = image.pixels[i * image.channels + c] * scale;
            rgb[i * 3 + c] = v > 0.0f ? std::min(v, kMaxRgbe) : 0.0f; // NaN fails v > 0
        }
    std::vector<unsigned char> out;
    const auto sink = [](void* ctx, void* data, int size) {
        auto* o = static_cast<std::vector<unsigned char>*>(ctx);
        o->insert(o->end(), static_cast<unsigned char*>(data), static_cast<unsigned char*>(data) + size);
    };
    if (!stbi_write_hdr_to_func(sink, &out, image.width, image.height, 3, rgb.data()))
        throw Error("cannot encode Radiance .hdr");
    return out;
}

} // namespace glance::detail
