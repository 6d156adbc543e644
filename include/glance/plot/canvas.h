// glance/plot/canvas.h — a small 2-D drawing surface with two back ends: SVG text, and a raster image
// (antialiased lines, rectangles, and text in stb_easy_font's built-in bitmap font). The plots
// and the labels of the comparison sheet are drawn once and rendered by either.
//
// Coordinates are pixels, origin at the top-left, y down. Colours are display values (sRGB
// encoded, 0..1), not radiance.
#pragma once

#include "glance/core/export.h"

#include "glance/image/image.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <span>
#include <string>
#include <string_view>

namespace glance {

enum class TextAnchor { Start, Middle, End };

class GLANCE_API Canvas {
  public:
    virtual ~Canvas() = default;
    virtual void polyline(std::span<const glm::vec2> points, glm::vec3 colour, float width, bool dashed) = 0;
    virtual void rect(glm::vec2 corner, glm::vec2 size, glm::vec3 fill) = 0;
    virtual void text(glm::vec2 baseline, std::string_view s, float size, glm::vec3 colour,
                      TextAnchor anchor = TextAnchor::Start) = 0;
    void line(glm::vec2 a, glm::vec2 b, glm::vec3 colour, float width, bool dashed = false) {
        const glm::vec2 p[2] = {a, b};
        polyline(p, colour, width, dashed);
    }
};

/// SVG 1.1, text kept as <text> elements.
class GLANCE_API SvgCanvas : public Canvas {
  public:
    SvgCanvas(int width, int height);
    void polyline(std::span<const glm::vec2> points, glm::vec3 colour, float width, bool dashed) override;
    void rect(glm::vec2 corner, glm::vec2 size, glm::vec3 fill) override;
    void text(glm::vec2 baseline, std::string_view s, float size, glm::vec3 colour, TextAnchor anchor) override;
    std::string finish() const; ///< the whole document
  private:
    int width_, height_;
    std::string body_;
};

/// Draws into an RGB image of display values.
class GLANCE_API RasterCanvas : public Canvas {
  public:
    explicit RasterCanvas(Image& target) : img_(target) {}
    void polyline(std::span<const glm::vec2> points, glm::vec3 colour, float width, bool dashed) override;
    void rect(glm::vec2 corner, glm::vec2 size, glm::vec3 fill) override;
    void text(glm::vec2 baseline, std::string_view s, float size, glm::vec3 colour, TextAnchor anchor) override;

  private:
    void blend(int x, int y, glm::vec3 colour, float coverage);
    Image& img_;
};

/// Writes display values as an 8-bit PNG, atomically.
GLANCE_API void write_display_png(const std::string& path, const Image& display);

} // namespace glance
