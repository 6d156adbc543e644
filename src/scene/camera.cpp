#include "glance/core/angles.h"
#include "glance/core/error.h"
#include "glance/scene/scene.h"

#include <fmt/core.h>
#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace glance {

namespace {
bool finite(glm::vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
double max_abs(glm::vec3 v) { return std::max({std::abs(double(v.x)), std::abs(double(v.y)), std::abs(double(v.z))}); }

// Position and look-at must differ by this fraction of their distance from the origin (about
// eight float steps there), or the view direction is rounding noise.
constexpr double kMinSeparation = 1e-6;
} // namespace

void Camera::validate() const {
    if (!finite(position)) throw Error("camera position", "must be finite");
    if (!finite(look_at)) throw Error("look-at", "must be finite");
    if (!finite(up)) throw Error("up", "must be finite");
    if (!(fov_deg >= kMinFovDeg && fov_deg <= kMaxFovDeg))
        throw Error("fov", fmt::format("{:g} degrees is outside [{:g}, {:g}]", fov_deg, kMinFovDeg, kMaxFovDeg));
    // In double, where no finite float vector's squared length overflows or underflows.
    const glm::dvec3 view = glm::dvec3(look_at) - glm::dvec3(position);
    const double distance = glm::length(view);
    if (!(distance > 0.0)) throw Error("look-at", "must differ from the camera position");
    const double magnitude = std::max(max_abs(position), max_abs(look_at));
    if (distance < kMinSeparation * magnitude)
        throw Error("look-at", fmt::format("{:.3g} from the camera position, less than {:g} of their distance from the "
                                           "origin ({:.3g}), too close for a view direction",
                                           distance, kMinSeparation, magnitude));
    const glm::dvec3 up_d(up);
    if (!(glm::length(up_d) > 0.0)) throw Error("up", "must not be zero");
    const double c = std::abs(glm::dot(view / distance, glm::normalize(up_d)));
    if (!(c < 0.9999)) throw Error("up", "must not be parallel to the view direction");
}

// glance's rays: origins within kMaxSceneCoordinate, unit directions built in double from a
// validated camera, tnear 0, tfar +inf (which Embree accepts; it also asserts on a NaN tnear or
// tfar). Float resolution at the camera's distance must also stay well below the scene's size,
// so the camera position and look-at point must lie within kMaxCameraDistance scene radii of the
// scene's centre; the radius counts as at least kMinSceneRadius, so a tiny scene can still be
// seen from up to 100 units away.
constexpr double kMaxCameraDistance = 1e5; // scene radii
constexpr double kMinSceneRadius = 1e-3;

void check_camera_placement(const Camera& cam, const Bounds& bounds) {
    const glm::dvec3 centre = 0.5 * (glm::dvec3(bounds.lo) + glm::dvec3(bounds.hi));
    // The bounding sphere's radius in double (a float radius overflows for coordinates past 1e19).
    const double scene_radius = bounds.valid() ? 0.5 * glm::length(glm::dvec3(bounds.hi) - glm::dvec3(bounds.lo)) : 0.0;
    const double radius = std::max(scene_radius, kMinSceneRadius);
    const double limit = kMaxCameraDistance * radius;
    const auto check = [&](glm::vec3 p, const char* field) {
        const std::string where = fmt::format("({:g}, {:g}, {:g})", p.x, p.y, p.z);
        const auto in_range = [](float v) { return std::abs(double(v)) <= kMaxSceneCoordinate; }; // false for NaN
        if (!(in_range(p.x) && in_range(p.y) && in_range(p.z)))
            throw Error(field, fmt::format("{} has a coordinate beyond ±{:g}, outside the tracer's range", where, kMaxSceneCoordinate));
        if (!bounds.valid()) return;
        const double d = glm::length(glm::dvec3(p) - centre);
        if (!(d <= limit))
            throw Error(field, fmt::format("{} is {:.3g} from the scene's centre, more than {:g} times the scene's radius ({:.3g})",
                                           where, d, kMaxCameraDistance, radius));
    };
    check(cam.position, "camera position");
    check(cam.look_at, "look-at");
}

glm::vec3 framing_direction(glm::vec3 up) {
    const float length = glm::length(up);
    if (!(length > 0.0f) || !std::isfinite(length)) return {0.0f, 0.0f, 1.0f}; // Camera::validate says why
    const glm::vec3 u = up / length;
    if (std::abs(u.z) < 0.9f) return {0.0f, 0.0f, 1.0f};
    return -glm::normalize(glm::cross(u, glm::vec3(1.0f, 0.0f, 0.0f)));
}

Camera frame_bounds(const Bounds& bounds, float fov_deg, float aspect, glm::vec3 up) {
    Camera cam;
    cam.fov_deg = fov_deg;
    cam.up = up;
    const float r = std::max(bounds.radius(), 1e-6f);
    const float half_v = radians(0.5f * fov_deg);
    const float half_h = std::atan(std::tan(half_v) * aspect);
    const float half = std::min(half_v, half_h);
    const float distance = 1.05f * r / std::sin(half); // 5% margin around the sphere
    cam.look_at = bounds.center();
    cam.position = cam.look_at + framing_direction(up) * distance;
    return cam;
}

} // namespace glance
