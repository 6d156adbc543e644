// The orbit camera of orbit.h.
#include "view/orbit.h"

#include "glance/core/angles.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>

namespace glance::view {

namespace {

constexpr float kMaxPitch = 89.0f * kPi / 180.0f;

// Forward and right of the plane normal to up: +Z and +X for up +Y.
struct Basis {
    glm::vec3 forward, right;
};

Basis basis(glm::vec3 up) {
    const glm::vec3 helper = std::abs(up.z) < 0.9f ? glm::vec3(0, 0, 1) : glm::vec3(1, 0, 0);
    const glm::vec3 forward = glm::normalize(helper - up * glm::dot(up, helper));
    return {forward, glm::cross(up, forward)};
}

glm::vec3 eye_direction(const Orbit& o) {
    const Basis b = basis(o.up);
    return std::cos(o.pitch) * (std::cos(o.yaw) * b.forward + std::sin(o.yaw) * b.right) + std::sin(o.pitch) * o.up;
}

} // namespace

Orbit orbit_of(const Camera& camera) {
    Orbit o;
    o.up = glm::normalize(camera.up);
    o.target = camera.look_at;
    const glm::vec3 d = camera.position - camera.look_at;
    o.distance = glm::length(d);
    const glm::vec3 e = d / o.distance;
    const Basis b = basis(o.up);
    o.pitch = std::clamp(std::asin(std::clamp(glm::dot(e, o.up), -1.0f, 1.0f)), -kMaxPitch, kMaxPitch);
    o.yaw = std::atan2(glm::dot(e, b.right), glm::dot(e, b.forward));
    return o;
}

Camera camera_of(const Orbit& o, const Camera& base) {
    Camera c = base;
    c.look_at = o.target;
    c.position = o.target + o.distance * eye_direction(o);
    return c;
}

void turn(Orbit& o, double dx, double dy, double degrees_per_pixel) {
    const float k = float(degrees_per_pixel) * kPi / 180.0f;
    o.yaw = std::remainder(o.yaw - float(dx) * k, 2.0f * kPi);
    o.pitch = std::clamp(o.pitch + float(dy) * k, -kMaxPitch, kMaxPitch);
}

void zoom(Orbit& o, double steps, float scale) {
    const float lo = 1e-3f * scale, hi = 1e3f * scale;
    o.distance = std::clamp(o.distance * std::pow(0.9f, float(steps)), lo, hi);
}

void pan(Orbit& o, double dx, double dy, int height, float tan_half) {
    const glm::vec3 w = eye_direction(o);
    const glm::vec3 u = glm::normalize(glm::cross(o.up, w)), v = glm::cross(w, u);
    const float world_per_pixel = 2.0f * o.distance * tan_half / float(std::max(height, 1));
    o.target += (-float(dx) * u + float(dy) * v) * world_per_pixel;
}

} // namespace glance::view
