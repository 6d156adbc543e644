// Polygons into triangles by ear clipping (polygon.h's EarClipper), in the plane of the polygon's
// Newell normal, so that a non-planar polygon of a scan or an exporter is cut as its projection is.
#include "scene/polygon.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace glance::detail {

bool EarClipper::triangulate(const glm::vec3* corners, int n, std::vector<std::uint16_t>& tris) {
    tris.clear();
    const std::size_t size = std::size_t(n);
    x_.resize(size);
    y_.resize(size);
    prev_.resize(size);
    next_.resize(size);
    reflex_.resize(size);
    ear_.resize(size);
    removed_.assign(size, 0);
    glm::dvec3 normal(0.0);
    const glm::dvec3 origin = corners[0];
    for (int i = 0; i < n; ++i) { // Newell's normal, about the first corner for precision
        const glm::dvec3 a = glm::dvec3(corners[i]) - origin;
        const glm::dvec3 b = glm::dvec3(corners[(i + 1) % n]) - origin;
        normal += glm::dvec3((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y));
    }
    const double len = glm::length(normal);
    if (!(len > 0.0) || !std::isfinite(len)) return false;
    normal /= len;
    const glm::dvec3 u = glm::normalize(glm::cross(normal, std::abs(normal.x) > 0.9 ? glm::dvec3(0, 1, 0) : glm::dvec3(1, 0, 0)));
    const glm::dvec3 w = glm::cross(normal, u); // (u, w, normal) right-handed: the polygon winds counter-clockwise
    for (int i = 0; i < n; ++i) {
        const glm::dvec3 d = glm::dvec3(corners[i]) - origin;
        x_[i] = glm::dot(d, u);
        y_[i] = glm::dot(d, w);
        prev_[i] = std::uint16_t((i + n - 1) % n);
        next_[i] = std::uint16_t((i + 1) % n);
    }
    refresh(0, n);
    int remaining = n, i = 1, scanned = 0, refreshes = 0; // from corner 1: a convex polygon becomes a fan from 0
    while (remaining > 3) {
        if (ear_[i]) {
            const int a = prev_[i], b = next_[i];
            tris.insert(tris.end(), {std::uint16_t(a), std::uint16_t(i), std::uint16_t(b)});
            next_[a] = std::uint16_t(b);
            prev_[b] = std::uint16_t(a);
            removed_[i] = 1;
            --remaining;
            update_reflex(a);
            update_reflex(b);
            ear_[a] = is_ear(a);
            ear_[b] = is_ear(b);
            i = b;
            scanned = 0;
            continue;
        }
        i = next_[i];
        if (++scanned >= remaining) { // no ear flagged: refresh all flags (at most twice), then give up
            if (refreshes++ == 2) return false;
            refresh(i, remaining);
            scanned = 0;
        }
    }
    tris.insert(tris.end(), {std::uint16_t(prev_[i]), std::uint16_t(i), std::uint16_t(next_[i])});
    return true;
}

void EarClipper::update_reflex(int i) {
    const bool r = !convex(i);
    if (r && !reflex_[i]) reflex_list_.push_back(std::uint16_t(i));
    reflex_[i] = r;
}

/// All flags of the `count` corners from `first` on, from scratch.
void EarClipper::refresh(int first, int count) {
    reflex_list_.clear();
    for (int k = 0, j = first; k < count; ++k, j = next_[j]) {
        reflex_[j] = !convex(j);
        if (reflex_[j]) reflex_list_.push_back(std::uint16_t(j));
    }
    for (int k = 0, j = first; k < count; ++k, j = next_[j]) ear_[j] = is_ear(j);
}

/// Convex, and no reflex corner inside or on the triangle (prev, i, next) other than at its corners.
bool EarClipper::is_ear(int i) const {
    if (reflex_[i]) return false;
    const int a = prev_[i], b = next_[i];
    const double x0 = std::min({x_[a], x_[i], x_[b]}), x1 = std::max({x_[a], x_[i], x_[b]});
    const double y0 = std::min({y_[a], y_[i], y_[b]}), y1 = std::max({y_[a], y_[i], y_[b]});
    for (const int j : reflex_list_) {
        if (x_[j] < x0 || x_[j] > x1 || y_[j] < y0 || y_[j] > y1) continue; // outside the triangle's box
        if (!reflex_[j] || removed_[j] || j == a || j == b) continue;
        if (same_point(j, a) || same_point(j, i) || same_point(j, b)) continue;
        if (cross(a, i, j) >= 0.0 && cross(i, b, j) >= 0.0 && cross(b, a, j) >= 0.0) return false;
    }
    return true;
}

} // namespace glance::detail
