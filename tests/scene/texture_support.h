// Helpers for the material tests: a PNG written from given bytes (so the texels' sRGB values are
// known exactly), the closed-form sRGB EOTF to check them against, and base64 for data: URIs.
#pragma once

#include <zlib.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace test {

/// An 8-bit PNG (colour type 2 RGB or 6 RGBA) of w × h pixels, rows top first.
inline std::string png_of(int w, int h, int channels, const std::vector<unsigned char>& pixels) {
    const auto be32 = [](std::uint32_t v) {
        return std::string{char(v >> 24), char(v >> 16), char(v >> 8), char(v)};
    };
    const auto chunk = [&](const std::string& type, const std::string& data) {
        const std::string td = type + data;
        const auto crc = std::uint32_t(crc32(0, reinterpret_cast<const Bytef*>(td.data()), uInt(td.size())));
        return be32(std::uint32_t(data.size())) + td + be32(crc);
    };
    std::string raw;
    for (int y = 0; y < h; ++y) {
        raw.push_back('\0'); // filter: none
        raw.append(reinterpret_cast<const char*>(pixels.data()) + std::size_t(y) * w * channels, std::size_t(w) * channels);
    }
    uLongf size = compressBound(uLong(raw.size()));
    std::string z(size, '\0');
    compress(reinterpret_cast<Bytef*>(z.data()), &size, reinterpret_cast<const Bytef*>(raw.data()), uLong(raw.size()));
    z.resize(size);
    const std::string ihdr = be32(std::uint32_t(w)) + be32(std::uint32_t(h)) + std::string{8, char(channels == 4 ? 6 : 2), 0, 0, 0};
    return std::string("\x89PNG\r\n\x1a\n", 8) + chunk("IHDR", ihdr) + chunk("IDAT", z) + chunk("IEND", "");
}

/// The sRGB EOTF (IEC 61966-2-1), in double: an 8-bit code to linear.
inline double srgb_eotf(int code) {
    const double c = code / 255.0;
    return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

inline std::string base64(const std::string& in) {
    static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    std::size_t i = 0;
    for (; i + 2 < in.size(); i += 3) {
        const std::uint32_t v = std::uint32_t(std::uint8_t(in[i])) << 16 | std::uint32_t(std::uint8_t(in[i + 1])) << 8 | std::uint8_t(in[i + 2]);
        for (int s = 18; s >= 0; s -= 6) out.push_back(k[(v >> s) & 63]);
    }
    if (i + 1 == in.size()) {
        const std::uint32_t v = std::uint32_t(std::uint8_t(in[i])) << 16;
        out += {k[v >> 18], k[(v >> 12) & 63], '=', '='};
    } else if (i + 2 == in.size()) {
        const std::uint32_t v = std::uint32_t(std::uint8_t(in[i])) << 16 | std::uint32_t(std::uint8_t(in[i + 1])) << 8;
        out += {k[v >> 18], k[(v >> 12) & 63], k[(v >> 6) & 63], '='};
    }
    return out;
}

} // namespace test
