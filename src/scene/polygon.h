// Internal to the scene module: mesh building from indexed polygons, for any format that states
// faces as corners of (position, texture coordinate, normal) indices (the OBJ builder,
// obj_build.cpp): one vertex per distinct index triple, and polygons cut into triangles
// (polygon.cpp).
#pragma once

#include <glm/glm.hpp>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace glance::detail {

/// (position, texture coordinate, normal) index triple -> mesh vertex, for one mesh at a time.
/// The first (vt, vn) seen with a position sits in a slot indexed by the position (no hashing,
/// local in memory); other pairs of that position go to an open-addressing table. Both are
/// stamped per mesh, so nothing is cleared.
class VertexWelder {
  public:
    /// positions: how many position indices the corners may name (0 to positions - 1).
    explicit VertexWelder(std::size_t positions) : slots_(positions) {}
    /// Forgets every vertex: the next corners belong to a new mesh.
    void next_mesh() {
        ++stamp_;
        live_ = 0;
    }
    /// The vertex of (v, vt, vn) in this mesh, or `fresh` after recording it as that vertex.
    std::uint32_t find_or_add(std::uint32_t v, std::uint32_t vt, std::uint32_t vn, std::uint32_t fresh) {
        Slot& s = slots_[v];
        if (s.stamp != stamp_) {
            s = {stamp_, vt, vn, fresh};
            return fresh;
        }
        if (s.vt == vt && s.vn == vn) return s.id;
        return find_or_add_other(v, std::uint64_t(vt) << 32 | vn, fresh);
    }

  private:
    struct Slot {
        std::uint32_t stamp = 0, vt = 0, vn = 0, id = 0;
    };
    struct Entry {
        std::uint64_t attributes = 0; // vt << 32 | vn
        std::uint32_t v = 0, id = 0, stamp = 0;
    };
    std::vector<Slot> slots_;
    std::vector<Entry> table_; // size a power of two, at most half full of this mesh's entries
    std::size_t live_ = 0;
    std::uint32_t stamp_ = 0;

    std::size_t home(std::uint32_t v, std::uint64_t attributes) const {
        const std::uint64_t h = (attributes ^ (std::uint64_t(v) * 0xC2B2AE3D27D4EB4Full)) * 0x9E3779B97F4A7C15ull;
        return std::size_t(h >> 32) & (table_.size() - 1);
    }
    std::uint32_t find_or_add_other(std::uint32_t v, std::uint64_t attributes, std::uint32_t fresh) {
        if (2 * (live_ + 1) > table_.size()) grow();
        for (std::size_t i = home(v, attributes);; i = (i + 1) & (table_.size() - 1)) {
            Entry& e = table_[i];
            if (e.stamp != stamp_) { // empty, or left by an earlier mesh
                e = {attributes, v, fresh, stamp_};
                ++live_;
                return fresh;
            }
            if (e.v == v && e.attributes == attributes) return e.id;
        }
    }
    void grow() {
        std::vector<Entry> old = std::move(table_);
        table_.assign(std::max<std::size_t>(64, old.size() * 2), Entry{});
        for (const Entry& e : old)
            if (e.stamp == stamp_) {
                std::size_t i = home(e.v, e.attributes);
                while (table_[i].stamp == stamp_) i = (i + 1) & (table_.size() - 1);
                table_[i] = e;
            }
    }
};

/// The two triangles of the quad p0 p1 p2 p3, as six of its corner numbers (0 to 3): split along
/// the shorter diagonal, as tinyobjloader splits, unless only the other one lies inside the quad
/// (a concave quad).
inline const std::array<int, 6>& quad_triangles(const glm::vec3& p0, const glm::vec3& p1, const glm::vec3& p2, const glm::vec3& p3) {
    const glm::vec3 e02 = p2 - p0, e13 = p3 - p1;
    bool split02 = glm::dot(e02, e02) < glm::dot(e13, e13);
    const glm::vec3 normal = glm::cross(e02, e13);
    const bool ok02 = glm::dot(glm::cross(p1 - p0, e02), normal) > 0.0f && glm::dot(glm::cross(e02, p3 - p0), normal) > 0.0f;
    const bool ok13 = glm::dot(glm::cross(p1 - p0, p3 - p0), normal) > 0.0f && glm::dot(glm::cross(p2 - p1, e13), normal) > 0.0f;
    if (split02 ? !ok02 && ok13 : !ok13 && ok02) split02 = !split02;
    static constexpr std::array<int, 6> kSplit[2] = {{{0, 1, 3, 1, 2, 3}}, {{0, 1, 2, 0, 2, 3}}};
    return kSplit[split02];
}

/// Ear clipping of a polygon in the plane of its Newell normal: O(n^2) at worst, O(n) for a
/// convex one. Cutting an ear changes the flags of only its two neighbours, and only reflex
/// corners can lie inside an ear, so only they are tested. Scratch space is reused from one
/// polygon to the next.
class EarClipper {
  public:
    /// The polygon's n corners (3 to 65535, in order) cut into n - 2 triangles, as corner numbers
    /// (0 to n - 1) counter-clockwise about its normal, into tris; false when the polygon is
    /// degenerate (no normal, or no ear left to cut).
    bool triangulate(const glm::vec3* corners, int n, std::vector<std::uint16_t>& tris);

  private:
    std::vector<double> x_, y_;
    std::vector<std::uint16_t> prev_, next_, reflex_list_; // reflex_list_: may hold stale entries
    std::vector<char> reflex_, ear_, removed_;            // reflex: interior angle >= 180 degrees (collinear included)

    double cross(int a, int b, int c) const {
        return (x_[b] - x_[a]) * (y_[c] - y_[a]) - (y_[b] - y_[a]) * (x_[c] - x_[a]);
    }
    bool convex(int i) const { return cross(prev_[i], i, next_[i]) > 0.0; }
    bool same_point(int a, int b) const { return x_[a] == x_[b] && y_[a] == y_[b]; }
    void update_reflex(int i);
    void refresh(int first, int count);
    bool is_ear(int i) const;
};

} // namespace glance::detail
