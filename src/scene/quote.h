// Internal to the scene module: how the text parsers (obj_parser.cpp, mtl.cpp) show a token of
// the file in a one-line message.
#pragma once

#include <cstddef>
#include <cstdio>
#include <string>
#include <string_view>

namespace glance::detail {

/// A token for a one-line message, in single quotes: at most 40 characters ("..." after a longer
/// one), control and non-ASCII bytes as \xNN.
inline std::string quote(std::string_view token) {
    constexpr std::size_t kQuoteChars = 40;
    std::string out = "'";
    for (std::size_t i = 0; i < token.size() && i < kQuoteChars; ++i) {
        const unsigned char c = static_cast<unsigned char>(token[i]);
        if (c >= 0x20 && c < 0x7f) {
            out.push_back(char(c));
        } else {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\x%02x", c);
            out += buf;
        }
    }
    if (token.size() > kQuoteChars) out += "...";
    out.push_back('\'');
    return out;
}

} // namespace glance::detail
