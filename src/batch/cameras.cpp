// The views of a job's cameras (glance/batch/job.h): turntables, orbit spheres, and their
// placement once the model's bounds are known.
#include "glance/batch/job.h"

#include "glance/core/angles.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace glance {

glm::vec3 view_direction(glm::vec3 up, glm::vec3 forward, float azimuth_deg, float elevation_deg) {
    const glm::dvec3 u = glm::normalize(glm::dvec3(up));
    const glm::dvec3 f = glm::normalize(glm::dvec3(forward) - glm::dot(glm::dvec3(forward), u) * u);
    const glm::dvec3 side = glm::cross(u, f); // f turned +90° about u (right-handed)
    const double az = double(azimuth_deg) * std::numbers::pi / 180.0, el = double(elevation_deg) * std::numbers::pi / 180.0;
    return glm::vec3(std::cos(el) * (std::cos(az) * f + std::sin(az) * side) + std::sin(el) * u);
}

std::vector<JobView> camera_views(const JobCamera& camera) {
    std::vector<JobView> views;
    const int n = camera.views;
    switch (camera.path) {
    case CameraPath::Fixed: views.push_back({}); break;
    case CameraPath::Turntable:
        for (int i = 0; i < n; ++i)
            views.push_back({float(std::fmod(double(camera.azimuth_deg) + 360.0 * i / n, 360.0)), camera.elevation_deg});
        break;
    case CameraPath::Orbit: {
        // The Fibonacci lattice: equal areas in height (y = sin elevation), the golden angle in
        // azimuth. Within 89° of the horizon, so that no view looks along the up vector.
        const double golden = 180.0 * (3.0 - std::sqrt(5.0)); // degrees
        for (int i = 0; i < n; ++i) {
            const double t = (i + 0.5) / n;
            const double y = camera.hemisphere ? 1.0 - t : 1.0 - 2.0 * t;
            const double elevation = std::clamp(std::asin(y) * 180.0 / std::numbers::pi, -89.0, 89.0);
            views.push_back({float(std::fmod(golden * i, 360.0)), float(elevation)});
        }
        break;
    }
    }
    return views;
}

std::string place_item_camera(ValidSettings& settings, const RenderJob& render, const Job& job, const JobItem& item, const Scene& scene) {
    const std::string warning = place_camera(settings, render, scene);
    if (!item.placed) return warning;
    try {
        // Around the point looked at, at the camera's distance or the framing's, which fits the
        // model's bounding sphere in the view from every side.
        Camera cam = settings.get().camera;
        const Film& film = settings.get().film;
        const Camera framed = frame_bounds(scene.bounds(), cam.fov_deg, float(film.width) / float(film.height), cam.up);
        const float distance = job.cameras[item.camera].distance.value_or(glm::length(framed.position - framed.look_at));
        cam.look_at = render.look_at.value_or(framed.look_at);
        cam.position = cam.look_at + distance * view_direction(cam.up, framing_direction(cam.up), item.placed->azimuth_deg,
                                                               item.placed->elevation_deg);
        check_camera_placement(cam, scene.bounds());
        settings.set_camera(cam);
    } catch (const Error& e) {
        throw job_error(job, item, e);
    }
    return warning;
}

} // namespace glance
