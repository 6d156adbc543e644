#include "glance/plot/canvas.h"

#include "glance/core/error.h"
#include "glyphs.h"
#include "image/formats.h" // detail::encode_png

#include <fmt/core.h>
#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#include <stb_easy_font.h>
#pragma GCC diagnostic pop

namespace glance {

namespace plot_detail {
std::vector<GlyphQuad> glyph_quads(const std::string& text) {
    std::vector<char> buffer(std::max<std::size_t>(1024, text.size() * 1024));
    int quads = 0;
    for (;;) { // a quad takes 64 bytes; one more must fit, or the text may have been cut short
        quads = stb_easy_font_print(0.0f, 0.0f, const_cast<char*>(text.c_str()), nullptr, buffer.data(), int(buffer.size()));
        if (std::size_t(quads) * 64 + 64 <= buffer.size()) break;
        buffer.resize(buffer.size() * 2);
    }
    std::vector<GlyphQuad> out(static_cast<std::size_t>(quads));
    for (int q = 0; q < quads; ++q) {
        const float* v0 = reinterpret_cast<const float*>(buffer.data() + q * 64);      // first corner
        const float* v2 = reinterpret_cast<const float*>(buffer.data() + q * 64 + 32); // opposite corner
        out[std::size_t(q)] = {v0[0], v0[1], v2[0] - v0[0], v2[1] - v0[1]};
    }
    return out;
}
} // namespace plot_detail

namespace {
std::string svg_colour(glm::vec3 c) {
    const auto q = [](float v) { return int(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); };
    return fmt::format("rgb({},{},{})", q(c.x), q(c.y), q(c.z));
}
std::string xml_escape(std::string_view s) {
    std::string out;
    for (const char ch : s) {
        switch (ch) {
        case '<': out += "&lt;"; break;
        case '>': out += "&gt;"; break;
        case '&': out += "&amp;"; break;
        case '"': out += "&quot;"; break;
        default: out.push_back(ch);
        }
    }
    return out;
}
// stb_easy_font draws capitals 7 units tall; "size" is about 1.3 cap heights, as in a typeface.
constexpr float kFontUnits = 9.0f;

// stb_easy_font is ASCII only: spell out the few non-ASCII signs the plots use.
std::string ascii(std::string_view s) {
    std::string out(s);
    const std::pair<std::string_view, std::string_view> subs[] = {{"θ", "theta "}, {"°", ""}, {"−", "-"}, {"–", "-"}, {"×", "x"}};
    for (const auto& [from, to] : subs)
        for (std::size_t p; (p = out.find(from)) != std::string::npos;) out.replace(p, from.size(), to);
    for (char& ch : out)
        if (static_cast<unsigned char>(ch) >= 0x80) ch = '?';
    return out;
}
constexpr float kDash = 7.0f, kGap = 4.0f;
} // namespace

SvgCanvas::SvgCanvas(int width, int height) : width_(width), height_(height) {}

void SvgCanvas::polyline(std::span<const glm::vec2> points, glm::vec3 colour, float width, bool dashed) {
    std::string pts;
    for (const glm::vec2 p : points) pts += fmt::format("{:.2f},{:.2f} ", p.x, p.y);
    body_ += fmt::format("<polyline points=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"{:.2f}\"{}/>\n", pts,
                         svg_colour(colour), width, dashed ? fmt::format(" stroke-dasharray=\"{},{}\"", kDash, kGap) : "");
}

void SvgCanvas::rect(glm::vec2 corner, glm::vec2 size, glm::vec3 fill) {
    body_ += fmt::format("<rect x=\"{:.2f}\" y=\"{:.2f}\" width=\"{:.2f}\" height=\"{:.2f}\" fill=\"{}\"/>\n", corner.x,
                         corner.y, size.x, size.y, svg_colour(fill));
}

void SvgCanvas::text(glm::vec2 baseline, std::string_view s, float size, glm::vec3 colour, TextAnchor anchor) {
    const char* a = anchor == TextAnchor::Start ? "start" : anchor == TextAnchor::Middle ? "middle" : "end";
    body_ += fmt::format("<text x=\"{:.2f}\" y=\"{:.2f}\" font-family=\"DejaVu Sans, Arial, sans-serif\" "
                         "font-size=\"{:.1f}\" text-anchor=\"{}\" fill=\"{}\">{}</text>\n",
                         baseline.x, baseline.y, size * 0.8f, a, svg_colour(colour), xml_escape(s));
}

std::string SvgCanvas::finish() const {
    return fmt::format("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
                       "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"{}\" height=\"{}\" "
                       "viewBox=\"0 0 {} {}\">\n{}</svg>\n",
                       width_, height_, width_, height_, body_);
}

void RasterCanvas::blend(int x, int y, glm::vec3 colour, float coverage) {
    if (x < 0 || y < 0 || x >= img_.width || y >= img_.height || coverage <= 0.0f) return;
    float* p = img_.at(x, y);
    const float a = std::min(coverage, 1.0f);
    for (int c = 0; c < 3; ++c) p[c] = p[c] * (1.0f - a) + colour[c] * a;
}

void RasterCanvas::polyline(std::span<const glm::vec2> points, glm::vec3 colour, float width, bool dashed) {
    // Each pixel takes the coverage of its nearest segment (distance-based antialiasing), so
    // joints are not drawn twice.
    if (points.size() < 2) return;
    std::vector<float> start_len(points.size(), 0.0f);
    for (std::size_t i = 1; i < points.size(); ++i) start_len[i] = start_len[i - 1] + glm::length(points[i] - points[i - 1]);
    glm::vec2 lo = points[0], hi = points[0];
    for (const glm::vec2 p : points) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    const float r = 0.5f * width + 1.0f;
    const int x0 = std::max(0, int(std::floor(lo.x - r))), x1 = std::min(img_.width - 1, int(std::ceil(hi.x + r)));
    const int y0 = std::max(0, int(std::floor(lo.y - r))), y1 = std::min(img_.height - 1, int(std::ceil(hi.y + r)));
    if (x0 > x1 || y0 > y1) return;
    // A pixel centre farther than r from a segment's box is farther than r from the segment, where
    // the coverage is 0 whichever segment is nearest; so each pixel looks only at the segments
    // whose box, grown by r, holds its centre, kept per row in segment order (ties still go to
    // the first). The result is the search over every segment's, pixel for pixel.
    struct Box {
        float x_lo, x_hi;
        std::size_t segment;
    };
    std::vector<std::vector<Box>> rows(std::size_t(y1 - y0 + 1));
    for (std::size_t i = 0; i + 1 < points.size(); ++i) {
        const glm::vec2 a = glm::min(points[i], points[i + 1]) - r, b = glm::max(points[i], points[i + 1]) + r;
        // Rows whose centre y + 0.5 lies in [a.y, b.y] (none for a NaN), clamped before the casts.
        const float ya_f = std::ceil(a.y - 0.5f), yb_f = std::floor(b.y - 0.5f);
        if (!(ya_f <= yb_f) || yb_f < float(y0) || ya_f > float(y1)) continue;
        const int ya = int(std::max(ya_f, float(y0))), yb = int(std::min(yb_f, float(y1)));
        for (int y = ya; y <= yb; ++y) rows[std::size_t(y - y0)].push_back({a.x, b.x, i});
    }
    for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
            const glm::vec2 q(float(x) + 0.5f, float(y) + 0.5f);
            float best = 1e30f, along = 0.0f;
            for (const Box& box : rows[std::size_t(y - y0)]) {
                if (q.x < box.x_lo || q.x > box.x_hi) continue;
                const std::size_t i = box.segment;
                const glm::vec2 a = points[i], d = points[i + 1] - a;
                const float len2 = glm::dot(d, d);
                const float t = len2 > 0.0f ? std::clamp(glm::dot(q - a, d) / len2, 0.0f, 1.0f) : 0.0f;
                const float dist = glm::length(q - (a + t * d));
                if (dist < best) {
                    best = dist;
                    along = start_len[i] + t * std::sqrt(len2);
                }
            }
            if (best >= r) continue; // no segment near: nothing to draw
            if (dashed && std::fmod(along, kDash + kGap) > kDash) continue;
            blend(x, y, colour, std::clamp(0.5f * width + 0.5f - best, 0.0f, 1.0f));
        }
}

void RasterCanvas::rect(glm::vec2 corner, glm::vec2 size, glm::vec3 fill) {
    const float xa = corner.x, xb = corner.x + size.x, ya = corner.y, yb = corner.y + size.y;
    for (int y = std::max(0, int(std::floor(ya))); y < std::min(img_.height, int(std::ceil(yb))); ++y)
        for (int x = std::max(0, int(std::floor(xa))); x < std::min(img_.width, int(std::ceil(xb))); ++x) {
            const float cx = std::min(xb, float(x + 1)) - std::max(xa, float(x));
            const float cy = std::min(yb, float(y + 1)) - std::max(ya, float(y));
            blend(x, y, fill, std::max(cx, 0.0f) * std::max(cy, 0.0f));
        }
}

void RasterCanvas::text(glm::vec2 baseline, std::string_view s, float size, glm::vec3 colour, TextAnchor anchor) {
    std::string str = ascii(s);
    const float scale = size / kFontUnits;
    const float width = float(stb_easy_font_width(str.data())) * scale;
    float x = baseline.x;
    if (anchor == TextAnchor::Middle) x -= 0.5f * width;
    if (anchor == TextAnchor::End) x -= width;
    const float top = baseline.y - 7.0f * scale; // glyphs stand on the baseline
    for (const plot_detail::GlyphQuad& q : plot_detail::glyph_quads(str))
        rect({x + q.x * scale, top + q.y * scale}, {q.w * scale, q.h * scale}, colour);
}

void write_display_png(const std::string& path, const Image& display) {
    // The display values are already sRGB encoded: decode them, and the PNG writer's own encode
    // (tone map "none", exposure 0) gives them back exactly.
    // A PNG decodes them as it encodes, with no linear copy of the sheet beside it.
    const WriteOptions plain{.exposure = 0.0f, .tone_map = ToneMap::None};
    if (format_from_path(path) == ImageFormat::Png) return write_file(path, detail::encode_png(display, plain, true));
    Image linear = display;
    for (float& v : linear.pixels) v = srgb_to_linear(std::clamp(v, 0.0f, 1.0f));
    write_image(path, linear, plain);
}

} // namespace glance
