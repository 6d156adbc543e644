// Portable float map (.pfm), as the format defines it (P. Debevec's HDRShop / netpbm PFM):
// "PF" (RGB) or "Pf" (grey), "W H", then a scale whose sign gives the byte order (negative:
// little-endian), each on its own line; then 32-bit floats, rows from bottom to top.
#include "formats.h"

#include "glance/core/error.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>

namespace glance::detail {

namespace {
// A whitespace-separated header token.
std::string token(const std::vector<unsigned char>& b, std::size_t& pos) {
    while (pos < b.size() && std::isspace(b[pos])) ++pos;
    std::string t;
    while (pos < b.size() && !std::isspace(b[pos]) && t.size() < 64) t.push_back(char(b[pos++]));
    return t;
}
float read_float(const unsigned char* p, bool little_endian) {
    std::uint32_t u;
    std::memcpy(&u, p, 4);
    if (little_endian != (std::endian::native == std::endian::little)) u = __builtin_bswap32(u);
    return std::bit_cast<float>(u);
}
} // namespace

Image decode_pfm(const std::string& path, const std::vector<unsigned char>& bytes, const ImageLimits& limits) {
    std::size_t pos = 0;
    const std::string magic = token(bytes, pos);
    if (magic != "PF" && magic != "Pf") throw Error(path + ": not a PFM file (no 'PF' or 'Pf' signature)");
    const int src_channels = magic == "PF" ? 3 : 1;
    const std::string ws = token(bytes, pos), hs = token(bytes, pos), ss = token(bytes, pos);
    long long w = 0, h = 0;
    double scale = 0.0;
    try {
        std::size_t used = 0;
        w = std::stoll(ws, &used);
        if (used != ws.size()) throw 0;
        h = std::stoll(hs, &used);
        if (used != hs.size()) throw 0;
        scale = std::stod(ss, &used);
        if (used != ss.size()) throw 0;
    } catch (...) {
        throw Error(path + ": corrupt PFM header");
    }
    if (scale == 0.0 || !std::isfinite(scale)) throw Error(path + ": corrupt PFM header (scale must be non-zero)");
    check_image_size(path, w, h, limits);
    ++pos; // exactly one whitespace byte ends the header
    const std::size_t need = std::size_t(w) * std::size_t(h) * src_channels * 4;
    if (pos > bytes.size() || bytes.size() - pos < need)
        throw Error(path + ": truncated PFM (" + std::to_string(need) + " bytes of pixels expected)");
    const bool le = scale < 0.0;
    Image img(int(w), int(h), 3);
    const unsigned char* p = bytes.data() + pos;
    for (int y = 0; y < img.height; ++y) {
        float* row = img.at(0, img.height - 1 - y); // bottom row first
        for (int x = 0; x < img.width; ++x)
            for (int c = 0; c < 3; ++c)
                row[x * 3 + c] = read_float(p + (std::size_t(y) * img.width + x) * src_channels * 4 +
                                                (src_channels == 3 ? c * 4 : 0), le);
    }
    return img;
}

// Never NaN or infinity (as encode_exr): NaN is written as 0, ±inf and beyond as ±FLT_MAX.
namespace {
float finite_for_pfm(float v) {
    if (std::isnan(v)) return 0.0f;
    return std::clamp(v, -std::numeric_limits<float>::max(), std::numeric_limits<float>::max());
}
} // namespace

std::vector<unsigned char> encode_pfm(const Image& image, float scale) {
    const std::string header = "PF\n" + std::to_string(image.width) + " " + std::to_string(image.height) + "\n-1.0\n";
    std::vector<unsigned char> out(header.begin(), header.end());
    out.reserve(out.size() + std::size_t(image.width) * image.height * 12);
    for (int y = image.height - 1; y >= 0; --y)
        for (int x = 0; x < image.width; ++x)
            for (int c = 0; c < 3; ++c) {
                std::uint32_t u = std::bit_cast<std::uint32_t>(finite_for_pfm(image.at(x, y)[c] * scale));
                if constexpr (std::endian::native != std::endian::little) u = __builtin_bswap32(u);
                const auto* b = reinterpret_cast<const unsigned char*>(&u);
                out.insert(out.end(), b, b + 4);
            }
    return out;
}

} // namespace glance::detail
