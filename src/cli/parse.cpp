#include "cli.h"

#include "glance/error.h"

#include <cctype>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <string>

namespace glance::cli {

namespace {
std::string quoted(std::string_view option, std::string_view text) {
    return std::string(option) + ": '" + cut(text) + "'";
}
} // namespace

float parse_number(std::string_view text, std::string_view option) {
    const double v = parse_real(text, option);
    if (std::abs(v) > double(std::numeric_limits<float>::max())) throw Error(quoted(option, text) + " is out of range");
    return float(v);
}

double parse_real(std::string_view text, std::string_view option) {
    double v = 0.0;
    const char* end = text.data() + text.size();
    const char* begin = text.data() + (text.starts_with('+') ? 1 : 0);
    const auto [ptr, ec] = std::from_chars(begin, end, v);
    if (text.empty() || ec != std::errc() || ptr != end) throw Error(quoted(option, text) + " is not a number");
    if (!std::isfinite(v)) throw Error(quoted(option, text) + " must be finite");
    return v;
}

int parse_int(std::string_view text, std::string_view option, int lo, int hi) {
    long long v = 0;
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, v);
    if (text.empty() || ec != std::errc() || ptr != end) throw Error(quoted(option, text) + " is not a whole number");
    if (v < lo || v > hi)
        throw Error(quoted(option, text) + " must be between " + std::to_string(lo) + " and " + std::to_string(hi));
    return int(v);
}

glm::vec3 parse_vec3(std::string_view text, std::string_view option) {
    glm::vec3 out;
    std::string_view rest = text;
    for (int i = 0; i < 3; ++i) {
        const auto comma = rest.find(',');
        if ((i < 2) != (comma != std::string_view::npos))
            throw Error(quoted(option, text) + " must be three comma-separated numbers x,y,z");
        out[i] = parse_number(rest.substr(0, comma), option);
        rest = comma == std::string_view::npos ? std::string_view{} : rest.substr(comma + 1);
    }
    return out;
}

std::pair<int, int> parse_size(std::string_view text, std::string_view option) {
    const auto x = text.find('x');
    const auto digits = [](std::string_view t) {
        return !t.empty() && std::all_of(t.begin(), t.end(), [](char c) { return c >= '0' && c <= '9'; });
    };
    if (x == std::string_view::npos || !digits(text.substr(0, x)) || !digits(text.substr(x + 1)))
        throw Error(quoted(option, text) + " must be WIDTHxHEIGHT, e.g. 800x600");
    constexpr int big = 1 << 30; // the renderer applies the real limit with its own message
    return {parse_int(text.substr(0, x), option, 1, big), parse_int(text.substr(x + 1), option, 1, big)};
}

std::vector<std::string> split_list(std::string_view text) {
    std::vector<std::string> out;
    if (text.empty()) return out;
    for (std::size_t start = 0;;) {
        const std::size_t comma = text.find(',', start);
        out.emplace_back(text.substr(start, comma - start));
        if (comma == std::string_view::npos) return out;
        start = comma + 1;
    }
}

std::vector<std::string> split_model_list(std::string_view text) {
    std::vector<std::string> out;
    for (std::string& item : split_list(text)) {
        const bool number = !item.empty() && (std::isdigit(static_cast<unsigned char>(item[0])) || item[0] == '.' ||
                                              item[0] == '-' || item[0] == '+');
        if (number && !out.empty() && out.back().find(':') != std::string::npos) out.back() += "," + item;
        else if (!item.empty()) out.push_back(std::move(item));
    }
    return out;
}

Background parse_background(std::string_view text) {
    Background b;
    if (text == "env") return b;
    if (text == "transparent") {
        b.kind = Background::Kind::Transparent;
        return b;
    }
    if (text.find(',') == std::string_view::npos)
        throw Error(quoted("--background", text) + " must be env, transparent or r,g,b");
    b.kind = Background::Kind::Colour;
    b.colour = parse_vec3(text, "--background");
    return b;
}

EnvRange parse_env_range(std::string_view text) {
    if (text == "hdr") return EnvRange::Hdr;
    if (text == "ldr") return EnvRange::Ldr;
    throw Error(quoted("--env-range", text) + " must be hdr or ldr");
}

} // namespace glance::cli
