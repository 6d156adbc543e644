// Internal to the render module: the Embree scene behind SceneAccel, and the two traversals
// render() uses (coherent streams of primary rays and of shadow rays).
#pragma once

#include "glance/render/render.h"

#include <embree3/rtcore.h>

#include <cstddef>

namespace glance {

struct SceneAccel::Impl {
    RTCDevice device = nullptr;
    RTCScene scene = nullptr;
    Impl() = default;
    Impl(const Impl&) = delete;
    Impl& operator=(const Impl&) = delete;
    ~Impl();
};

namespace render_detail {

/// Builds the BVH of every mesh (triangles) and sphere (Embree's analytic sphere), in the order
/// geometry IDs follow: meshes first, then spheres. Throws glance::Error on Embree's failures.
void build_embree_scene(const Scene& scene, SceneAccel::Impl& out);

/// Closest hits of n rays, in place (rtcIntersect1M with a coherent context).
void intersect(const SceneAccel::Impl& accel, RTCRayHit* rays, std::size_t n);
/// Occlusion of n rays, in place: tfar becomes −inf where something is hit (rtcOccluded1M).
void occluded(const SceneAccel::Impl& accel, RTCRay* rays, std::size_t n);

} // namespace render_detail
} // namespace glance
