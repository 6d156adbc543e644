#include "glance/cli.h"

#include "glance/error.h"

#include <charconv>
#include <cmath>
#include <limits>
#include <string>

namespace glance::cli {

namespace {
std::string quoted(std::string_view option, std::string_view text) {
    return std::string(option) + ": '" + std::string(text.substr(0, 64)) + "'";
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
    if (x == std::string_view::npos) throw Error(quoted(option, text) + " must be WIDTHxHEIGHT, e.g. 800x600");
    constexpr int big = 1 << 30; // the renderer applies the real limit with its own message
    return {parse_int(text.substr(0, x), option, 1, big), parse_int(text.substr(x + 1), option, 1, big)};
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
    if (b.colour.x < 0.0f || b.colour.y < 0.0f || b.colour.z < 0.0f)
        throw Error(quoted("--background", text) + " must not be negative");
    // Radiance like a map's texels: 1e6 is 30 times the built-in sun, far past any backdrop.
    constexpr float kMaxBackground = 1e6f;
    if (b.colour.x > kMaxBackground || b.colour.y > kMaxBackground || b.colour.z > kMaxBackground)
        throw Error(quoted("--background", text) + " must be at most 1e6 in each component");
    return b;
}

EnvRange parse_env_range(std::string_view text) {
    if (text == "hdr") return EnvRange::Hdr;
    if (text == "ldr") return EnvRange::Ldr;
    throw Error(quoted("--env-range", text) + " must be hdr or ldr");
}

} // namespace glance::cli
