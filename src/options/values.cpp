// The grammar of option values as text (the program's flags, a job file's strings): numbers,
// x,y,z, WxH, lists, the background and the map's range. Every error names the field and
// quotes the text, cut short (glance::cut).
#include "glance/options/options.h"

#include "glance/core/error.h"

#include <fmt/core.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <string>

namespace glance {

namespace {
std::string quoted(std::string_view text) { return fmt::format("'{}'", cut(text)); }
} // namespace

double parse_real(std::string_view text, std::string_view field) {
    double v = 0.0;
    const char* end = text.data() + text.size();
    const char* begin = text.data() + (text.starts_with('+') ? 1 : 0);
    const auto [ptr, ec] = std::from_chars(begin, end, v);
    if (text.empty() || ec != std::errc() || ptr != end) throw Error(std::string(field), quoted(text) + " is not a number");
    if (!std::isfinite(v)) throw Error(std::string(field), quoted(text) + " must be finite");
    return v;
}

float parse_float(std::string_view text, std::string_view field) {
    const double v = parse_real(text, field);
    if (std::abs(v) > double(std::numeric_limits<float>::max())) throw Error(std::string(field), quoted(text) + " is out of range");
    return float(v);
}

int parse_int(std::string_view text, std::string_view field, int lo, int hi) {
    long long v = 0;
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, v);
    if (text.empty() || ec != std::errc() || ptr != end) throw Error(std::string(field), quoted(text) + " is not a whole number");
    if (v < lo || v > hi)
        throw Error(std::string(field), quoted(text) + " must be between " + std::to_string(lo) + " and " + std::to_string(hi));
    return int(v);
}

glm::vec3 parse_vec3(std::string_view text, std::string_view field) {
    glm::vec3 out;
    std::string_view rest = text;
    for (int i = 0; i < 3; ++i) {
        const auto comma = rest.find(',');
        if ((i < 2) != (comma != std::string_view::npos))
            throw Error(std::string(field), quoted(text) + " must be three comma-separated numbers x,y,z");
        out[i] = parse_float(rest.substr(0, comma), field);
        rest = comma == std::string_view::npos ? std::string_view{} : rest.substr(comma + 1);
    }
    return out;
}

std::pair<int, int> parse_size(std::string_view text, std::string_view field) {
    const auto x = text.find('x');
    const auto digits = [](std::string_view t) {
        return !t.empty() && std::all_of(t.begin(), t.end(), [](char c) { return c >= '0' && c <= '9'; });
    };
    if (x == std::string_view::npos || !digits(text.substr(0, x)) || !digits(text.substr(x + 1)))
        throw Error(std::string(field), quoted(text) + " must be WIDTHxHEIGHT, e.g. 800x600");
    constexpr int big = 1 << 30; // the film applies the real limit with its own message
    return {parse_int(text.substr(0, x), field, 1, big), parse_int(text.substr(x + 1), field, 1, big)};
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

Background parse_background(std::string_view text, std::string_view field) {
    // The kinds' words (kBackgroundKinds), else a colour r,g,b.
    std::string words;
    std::string_view colour;
    for (const BackgroundKindInfo& k : kBackgroundKinds) {
        if (k.kind == Background::Kind::Colour) {
            colour = k.name;
            continue;
        }
        if (text == k.name) return {k.kind, glm::vec3(0.0f)};
        words += (words.empty() ? "" : ", ") + std::string(k.name);
    }
    if (text.find(',') == std::string_view::npos)
        throw Error(std::string(field), quoted(text) + " must be " + words + " or " + std::string(colour));
    return {Background::Kind::Colour, parse_vec3(text, field)};
}

EnvRange parse_env_range(std::string_view text, std::string_view field) {
    if (text == "hdr") return EnvRange::Hdr;
    if (text == "ldr") return EnvRange::Ldr;
    throw Error(std::string(field), quoted(text) + " must be hdr or ldr");
}

} // namespace glance
