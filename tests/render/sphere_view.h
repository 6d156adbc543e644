// The analytic unit sphere at the origin seen through a pixel centre: the camera at (0, 0, distance)
// looking down −Z with +Y up, vertical fov, a square film of size² pixels, as the render places
// its primary rays (render.cpp, camera_rays). Shared by the tests of the layers and the filter.
#pragma once

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace test {

struct SphereView {
    glm::dvec3 origin{0.0}, dir{0.0}; ///< the ray through the pixel centre, dir unit
    double impact = 0.0;              ///< the ray's distance from the centre: 1 is the silhouette
    bool hit = false;
    double t = 0.0;                   ///< to the near hit, when hit
    glm::dvec3 point() const { return origin + t * dir; } ///< = the outward unit normal there
};

inline SphereView sphere_view(int px, int py, int size, double fov_deg, double distance) {
    const double tan_half = std::tan(0.5 * fov_deg * std::numbers::pi / 180.0);
    const double sx = (2.0 * (px + 0.5) / size - 1.0) * tan_half, sy = (1.0 - 2.0 * (py + 0.5) / size) * tan_half;
    SphereView v;
    v.origin = {0, 0, distance};
    v.dir = glm::normalize(glm::dvec3(sx, sy, -1.0));
    const double b = glm::dot(v.origin, v.dir), oo = glm::dot(v.origin, v.origin), disc = b * b - (oo - 1.0);
    v.impact = std::sqrt(std::max(0.0, oo - b * b));
    v.hit = disc > 0;
    if (v.hit) v.t = -b - std::sqrt(disc);
    return v;
}

} // namespace test
