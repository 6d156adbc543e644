// Internal to the view module: the orbit camera of `glance view`: a point looked at, a distance,
// and two angles about the camera's up vector. Pure arithmetic on glance::Camera (no window).
#pragma once

#include "glance/scene/scene.h"

#include <glm/vec3.hpp>

namespace glance::view {

struct Orbit {
    glm::vec3 target{0.0f};   ///< the point looked at
    float distance = 1.0f;    ///< from the target to the eye
    float yaw = 0.0f;         ///< radians about up; 0 puts the eye toward the basis' forward (+Z for up +Y)
    float pitch = 0.0f;       ///< radians above the plane normal to up, in (−89°, 89°)
    glm::vec3 up{0.0f, 1.0f, 0.0f}; ///< unit
};

/// The orbit through a camera's eye and look-at point, about its up vector.
Orbit orbit_of(const Camera& camera);
/// The camera at the orbit's eye, looking at its target, with base's field of view and up.
Camera camera_of(const Orbit& orbit, const Camera& base);

/// Drag to orbit: dx, dy in window pixels turn yaw and pitch by degrees_per_pixel each.
void turn(Orbit& orbit, double dx, double dy, double degrees_per_pixel = 0.3);
/// Scroll to zoom: each step scales the distance by 0.9 (toward) or 1/0.9 (away), kept within
/// [1e-3, 1e3] × scale (the scene's radius).
void zoom(Orbit& orbit, double steps, float scale);
/// Right-drag to pan: the target moves in the view plane so that the point under the cursor
/// follows it; dx, dy in pixels of a viewport height pixels tall, tan_half = tan(fov/2).
void pan(Orbit& orbit, double dx, double dy, int height, float tan_half);

} // namespace glance::view
