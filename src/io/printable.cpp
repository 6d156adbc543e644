// printable(): text from files and the command line made safe to show on a terminal.
#include "glance/core/error.h"

#include <cstdint>
#include <cstdio>

namespace glance {

namespace {
// The length of the well-formed UTF-8 sequence at s[i] (RFC 3629: no overlongs, no surrogates,
// at most U+10FFFF) and its code point; 0 if the bytes there are not one.
int utf8_sequence(std::string_view s, std::size_t i, std::uint32_t& cp) {
    const auto b = [&](std::size_t k) { return static_cast<unsigned char>(s[i + k]); };
    const unsigned char c = b(0);
    int n = 0;
    if (c >= 0xc2 && c <= 0xdf) n = 2, cp = c & 0x1fu;
    else if (c >= 0xe0 && c <= 0xef) n = 3, cp = c & 0x0fu;
    else if (c >= 0xf0 && c <= 0xf4) n = 4, cp = c & 0x07u;
    else return 0;
    if (i + std::size_t(n) > s.size()) return 0;
    for (int k = 1; k < n; ++k) {
        if ((b(std::size_t(k)) & 0xc0) != 0x80) return 0;
        cp = cp << 6 | (b(std::size_t(k)) & 0x3fu);
    }
    const bool overlong = (n == 3 && cp < 0x800) || (n == 4 && cp < 0x10000);
    if (overlong || (cp >= 0xd800 && cp <= 0xdfff) || cp > 0x10ffff) return 0;
    return n;
}

bool acts_on_terminal(std::uint32_t cp) {
    return (cp >= 0x80 && cp <= 0x9f) || (cp >= 0x202a && cp <= 0x202e) || (cp >= 0x2066 && cp <= 0x2069);
}
} // namespace

std::string printable(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    char buf[16];
    for (std::size_t i = 0; i < text.size();) {
        const auto c = static_cast<unsigned char>(text[i]);
        if (c >= 0x20 && c < 0x7f) {
            out += char(c);
            ++i;
            continue;
        }
        if (c < 0x80) { // C0 control or DEL
            switch (c) {
            case '\n': out += "\\n"; break;
            case '\r': out += "\\r"; break;
            case '\t': out += "\\t"; break;
            case 0x1b: out += "\\e"; break;
            default: std::snprintf(buf, sizeof buf, "\\x%02x", c); out += buf;
            }
            ++i;
            continue;
        }
        std::uint32_t cp = 0;
        const int n = utf8_sequence(text, i, cp);
        if (n == 0) {
            std::snprintf(buf, sizeof buf, "\\x%02x", c);
            out += buf;
            ++i;
        } else if (acts_on_terminal(cp)) {
            std::snprintf(buf, sizeof buf, "\\u{%04x}", unsigned(cp));
            out += buf;
            i += std::size_t(n);
        } else {
            out.append(text, i, std::size_t(n));
            i += std::size_t(n);
        }
    }
    return out;
}

} // namespace glance
