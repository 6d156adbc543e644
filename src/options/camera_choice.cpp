// Which camera a render sees through: a model file's own, or glance's framing, and the user's
// placement on top (glance/options/options.h place_camera).
#include "glance/options/options.h"

#include "glance/core/error.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace glance {

namespace {
// The file's camera that the camera option names (or the first, when it was not given and no
// other camera option was), or none: glance frames the scene.
const SceneCamera* file_camera(const RenderJob& job, const Scene& scene) {
    const bool flags = job.camera_pos || job.look_at || job.was_given("fov") || job.was_given("up");
    if (!job.camera) return flags || scene.cameras.empty() ? nullptr : &scene.cameras.front();
    const std::string& want = *job.camera;
    if (want == "auto") return nullptr;
    for (const SceneCamera& c : scene.cameras)
        if (c.name == want) return &c;
    const bool digits = !want.empty() && want.size() < 10 && std::all_of(want.begin(), want.end(), [](char ch) { return ch >= '0' && ch <= '9'; });
    if (digits && std::size_t(std::stoul(want)) < scene.cameras.size()) return &scene.cameras[std::stoul(want)];
    std::string names;
    for (std::size_t i = 0; i < scene.cameras.size() && i < 20; ++i) names += fmt::format("{}{} '{}'", i ? ", " : "", i, printable(scene.cameras[i].name));
    throw Error("camera", fmt::format("the model has no camera '{}' ({})", printable(want),
                            scene.cameras.empty() ? std::string("it has none; auto frames it") : "it has: " + names + ", or auto"));
}
} // namespace

std::string place_camera(ValidSettings& settings, const RenderJob& job, const Scene& scene) {
    std::string warning;
    if (const SceneCamera* file = file_camera(job, scene)) {
        Camera cam = file->camera;
        if (job.camera_pos) cam.position = *job.camera_pos;
        if (job.look_at) cam.look_at = *job.look_at;
        if (job.was_given("fov")) cam.fov_deg = settings.get().camera.fov_deg;
        if (job.was_given("up")) cam.up = settings.get().camera.up;
        bool placed = true;
        try {
            check_camera_placement(cam, scene.bounds());
        } catch (const Error& e) {
            // Chosen by name, the camera's problem is the user's to hear; taken by default, a
            // camera that cannot see the model costs nothing: glance frames it instead.
            if (job.camera) throw Error("camera", fmt::format("the file's camera '{}': {}", printable(file->name), e.problem()));
            placed = false;
        }
        if (placed && file->aspect && !job.was_given("size")) {
            // The file's aspect ratio at the width asked for (the default's, 800).
            const int w = settings.get().film.width;
            const double h = std::round(double(w) / double(*file->aspect));
            std::string problem;
            if (!(h >= 1.0 && h <= double(1 << 20))) {
                problem = "makes no image";
            } else {
                try {
                    settings.set_film_size(w, int(h)); // checked first: a refused size changes nothing
                } catch (const Error& e) {
                    problem = fmt::format("makes a {}x{:.0f} image: {}", w, h, e.problem().empty() ? e.what() : e.problem());
                }
            }
            if (!problem.empty()) {
                const std::string what = fmt::format("the file's camera '{}': its aspect ratio {:g} {}", printable(file->name),
                                                     *file->aspect, problem);
                if (job.camera) throw Error("camera", what);
                warning = what + "; glance frames the model instead"; // a default that cannot make an image is skipped
                placed = false;
            }
        }
        if (placed) {
            settings.set_camera(cam);
            return warning;
        }
    }
    const Film& film = settings.get().film;
    Camera cam = settings.get().camera;
    const Camera framed = frame_bounds(scene.bounds(), cam.fov_deg, float(film.width) / float(film.height), cam.up);
    cam.position = job.camera_pos.value_or(framed.position);
    cam.look_at = job.look_at.value_or(framed.look_at);
    try {
        check_camera_placement(cam, scene.bounds());
    } catch (const Error& e) {
        // The framing camera is glance's choice, not a flag the user gave: say so.
        const bool framed_position = e.field() == "camera position" && !job.camera_pos;
        const bool framed_look_at = e.field() == "look-at" && !job.look_at;
        if (framed_position || framed_look_at)
            throw Error(std::string(framed_position ? "the camera framing the model" : "the model's centre, where the camera looks,") + ": " +
                        e.problem());
        throw;
    }
    settings.set_camera(cam);
    return warning;
}

} // namespace glance
