#include "glance/error.h"
#include "glance/scene.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace glance {

namespace {
bool finite(glm::vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
} // namespace

void Camera::validate() const {
    if (!finite(position)) throw Error("--camera-pos: must be finite");
    if (!finite(look_at)) throw Error("--look-at: must be finite");
    if (!finite(up)) throw Error("--up: must be finite");
    if (!(fov_deg > 0.0f && fov_deg < 180.0f)) throw Error("--fov: must be between 0 and 180 degrees (exclusive)");
    const glm::vec3 view = look_at - position;
    if (!(glm::length(view) > 0.0f)) throw Error("--camera-pos and --look-at: must differ");
    if (!(glm::length(up) > 0.0f)) throw Error("--up: must not be zero");
    const float c = std::abs(glm::dot(glm::normalize(view), glm::normalize(up)));
    if (!(c < 0.9999f)) throw Error("--up: must not be parallel to the view direction");
}

Camera frame_bounds(const Bounds& bounds, float fov_deg, float aspect) {
    Camera cam;
    cam.fov_deg = fov_deg;
    const float r = std::max(bounds.radius(), 1e-6f);
    const float half_v = 0.5f * fov_deg * std::numbers::pi_v<float> / 180.0f;
    const float half_h = std::atan(std::tan(half_v) * aspect);
    const float half = std::min(half_v, half_h);
    const float distance = 1.05f * r / std::sin(half); // 5% margin around the sphere
    cam.look_at = bounds.center();
    cam.position = cam.look_at + glm::vec3(0.0f, 0.0f, distance);
    return cam;
}

} // namespace glance
