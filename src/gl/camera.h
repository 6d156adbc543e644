// Internal to glance_gl: where the backend's passes look from. The plan's pinhole camera
// (glance/render/plan.h) as a jittered projection, and the orthographic box toward the light the shadow
// map is drawn in. The passes' sample offsets are the plan's shared_pattern.
#pragma once

#include "glance/render/plan.h"
#include "glance/render/render.h"
#include "glance/scene/scene.h"

#include <glm/glm.hpp>

#include <vector>

namespace glance::gl_detail {

/// World → clip of the pinhole, with its near and far planes around the scene's bounding
/// sphere, shifted in x and y so that the pixel centres the rasteriser samples see the points at
/// offset jitter in each pixel (the depth is unchanged by the shift).
glm::mat4 view_projection(const PinholeCamera& f, const Bounds& b, glm::vec2 jitter);

/// The orthographic box toward the light around the scene's bounding sphere.
struct LightBox {
    glm::mat4 matrix;            ///< world → the light's NDC
    glm::vec3 origin, u, v;      ///< the face toward the light: centre and half extents
    float texel, depth_scale;    ///< one shadow-map texel in world units; NDC depth per world unit
};

LightBox light_box(glm::vec3 light, const Bounds& b);

} // namespace glance::gl_detail
