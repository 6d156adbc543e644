// Internal to glance_gl: where the backend's passes look from. The CPU's camera frame (a copy of
// src/render/render.cpp's camera_frame), the pinhole's jittered projection, the orthographic box
// toward the light the shadow map is drawn in, and the sample offsets of the passes.
#pragma once

#include "glance/render.h"
#include "glance/scene.h"

#include <glm/glm.hpp>

#include <vector>

namespace glance::gl_detail {

/// render.cpp's camera_frame: u, v, w in double from the validated camera, then float.
struct Frame {
    glm::vec3 origin, u, v, w;
    float tan_half, aspect;
};

Frame camera_frame(const Camera& cam, const Film& film);

/// World → clip of the pinhole, with its near and far planes around the scene's bounding
/// sphere, shifted in x and y so that the pixel centres the rasteriser samples see the points at
/// offset jitter in each pixel (the depth is unchanged by the shift).
glm::mat4 view_projection(const Frame& f, const Bounds& b, int width, int height, glm::vec2 jitter);

/// The orthographic box toward the light around the scene's bounding sphere.
struct LightBox {
    glm::mat4 matrix;            ///< world → the light's NDC
    glm::vec3 origin, u, v;      ///< the face toward the light: centre and half extents
    float texel, depth_scale;    ///< one shadow-map texel in world units; NDC depth per world unit
};

LightBox light_box(glm::vec3 light, const Bounds& b);

/// One stratified pattern for every pixel: the centre for 1, a jittered grid (fixed jitter from a
/// hash) for a square count, otherwise n-rooks with a fixed permutation. n offsets in [0, 1)².
std::vector<glm::vec2> sample_offsets(int n);

} // namespace glance::gl_detail
