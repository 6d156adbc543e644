// Which camera a render uses (glance::place_camera): the model file's first, one named by
// --camera NAME|INDEX, or glance's framing (auto, or any other camera flag); the file camera's
// aspect ratio sets the image height unless --size was given. Messages as the program says them.
#include "cli/commands.h"

#include <glance/core/error.h>
#include <glance/options/options.h>
#include <glance/render/render.h>

#include <gtest/gtest.h>

#include <cmath>
#include <optional>

using namespace glance;

namespace {
Scene scene_with_cameras() {
    Scene s;
    s.spheres.push_back({});
    SceneCamera a;
    a.name = "front";
    a.camera.position = {0, 0, 6};
    a.camera.fov_deg = 30.0f;
    a.aspect = 2.0f;
    SceneCamera b;
    b.name = "side";
    b.camera.position = {5, 0, 0};
    b.camera.fov_deg = 50.0f;
    s.cameras = {a, b};
    return s;
}

// The options a test gives, as the program's flags would (unset: not given).
struct Args {
    std::optional<std::string> size, camera, fov, up, camera_pos, look_at;
    bool size_given = false, fov_given = false, up_given = false; // implied by the values above
};

RenderJob job_of(const Args& a) {
    RenderJob job = default_job(front::render);
    const std::pair<const char*, const std::optional<std::string>*> given[] = {
        {"size", &a.size}, {"camera", &a.camera}, {"fov", &a.fov}, {"up", &a.up}, {"camera_pos", &a.camera_pos}, {"look_at", &a.look_at}};
    for (const auto& [key, value] : given)
        if (*value) set_option(job, *option(key, front::render), **value);
    complete_job(job);
    return job;
}

// An error as glance render prints it.
std::string said(const Error& e) { return cli::message_for(cli::Command::Render, e); }

Camera placed(const Args& args, const Scene& scene, int* width = nullptr, int* height = nullptr) {
    const RenderJob job = job_of(args);
    ValidSettings settings(job.settings);
    place_camera(settings, job, scene);
    if (width) *width = settings.get().film.width;
    if (height) *height = settings.get().film.height;
    return settings.get().camera;
}
} // namespace

TEST(CameraChoice, TheFilesFirstCameraWhenNoCameraFlagIsGiven) {
    const Scene scene = scene_with_cameras();
    Args a;
    int w = 0, h = 0;
    const Camera c = placed(a, scene, &w, &h);
    EXPECT_EQ(c.position, glm::vec3(0, 0, 6));
    EXPECT_EQ(c.fov_deg, 30.0f);
    EXPECT_EQ(w, 800);
    EXPECT_EQ(h, 400); // aspect ratio 2 at the default width
    a.size = "300x300";
    a.size_given = true;
    placed(a, scene, &w, &h);
    EXPECT_EQ(h, 300); // --size wins
}

TEST(CameraChoice, ByNameByIndexOrAuto) {
    const Scene scene = scene_with_cameras();
    Args a;
    a.camera = "side";
    EXPECT_EQ(placed(a, scene).position, glm::vec3(5, 0, 0));
    a.camera = "1";
    EXPECT_EQ(placed(a, scene).fov_deg, 50.0f);
    a.camera = "auto";
    const Camera framed = frame_bounds(scene.bounds(), 40.0f, 1.0f);
    EXPECT_EQ(placed(a, scene).position, framed.position);
    a.camera = "top";
    try {
        placed(a, scene);
        ADD_FAILURE();
    } catch (const Error& e) {
        const std::string m = said(e);
        EXPECT_NE(m.find("--camera"), std::string::npos) << m;
        EXPECT_NE(m.find("'front'"), std::string::npos) << m; // the cameras it has are listed
    }
}

TEST(CameraChoice, AnotherCameraFlagMeansGlancesFraming) {
    const Scene scene = scene_with_cameras();
    Args a;
    a.fov = "25";
    a.fov_given = true;
    const Camera c = placed(a, scene);
    EXPECT_EQ(c.fov_deg, 25.0f);
    EXPECT_EQ(c.position, frame_bounds(scene.bounds(), 25.0f, 1.0f).position);
    // Named explicitly, the file's camera keeps the flags given with it.
    a.camera = "front";
    const Camera named = placed(a, scene);
    EXPECT_EQ(named.position, glm::vec3(0, 0, 6));
    EXPECT_EQ(named.fov_deg, 25.0f);
}

TEST(CameraChoice, ADefaultCameraThatCannotSeeTheModelGivesWayToTheFraming) {
    Scene scene = scene_with_cameras();
    scene.cameras[0].camera.position = {0, 0, 1e9f}; // valid, but 1e9 radii away
    scene.cameras[0].camera.look_at = {0, 0, 0};
    Args a;
    EXPECT_EQ(placed(a, scene).position, frame_bounds(scene.bounds(), 40.0f, 1.0f).position);
    a.camera = "front"; // chosen by name: its problem is said
    try {
        placed(a, scene);
        ADD_FAILURE();
    } catch (const Error& e) {
        EXPECT_NE(said(e).find("--camera: the file's camera 'front'"), std::string::npos) << e.what();
    }
}


// Issue 22: "unusable cameras are skipped, never fatal" held for the camera's placement but not
// for its aspect ratio: 1e-6, 0.002 or 1e5 ended in "--camera: ..." or "--size: image size
// 800x400000 exceeds ..." though no flag was given.
TEST(CameraChoice, ADefaultCameraWhoseAspectRatioMakesNoImageIsSkippedWithAWarning) {
    for (const float aspect : {1e-6f, 0.002f, 1e5f}) {
        Scene scene = scene_with_cameras();
        scene.cameras[0].aspect = aspect;
        Args a;
        const RenderJob job = job_of(a);
        ValidSettings settings(job.settings);
        const std::string warning = place_camera(settings, job, scene);
        EXPECT_NE(warning.find("'front'"), std::string::npos) << aspect << ": " << warning;
        EXPECT_NE(warning.find("aspect ratio"), std::string::npos) << warning;
        EXPECT_EQ(settings.get().film.width, 800) << aspect;
        EXPECT_EQ(settings.get().film.height, 800) << aspect; // the film as asked for
        EXPECT_EQ(settings.get().camera.position, frame_bounds(scene.bounds(), 40.0f, 1.0f).position) << aspect;
        a.camera = "front"; // named by the user: an error, naming the camera
        try {
            placed(a, scene);
            ADD_FAILURE() << aspect;
        } catch (const Error& e) {
            EXPECT_NE(said(e).find("--camera: the file's camera 'front'"), std::string::npos) << e.what();
        }
    }
    // A usable default camera gives no warning.
    const Scene scene = scene_with_cameras();
    const RenderJob job = job_of({});
    ValidSettings settings(job.settings);
    EXPECT_EQ(place_camera(settings, job, scene), "");
}

// Issue 22: `--up 0,0,1 --camera-pos 5,0,0 --look-at 0,0,0` was refused ("--up: must not be
// parallel to the view direction") for every camera position: the up vector was checked against
// the placeholder camera before the real one was placed.
TEST(CameraChoice, EveryAxisAlignedUpWorksWithCamerasValidForIt) {
    Scene scene;
    scene.spheres.push_back({});
    const glm::vec3 axes[] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (const glm::vec3 up : axes) {
        for (const glm::vec3 side : axes) {
            if (std::abs(glm::dot(up, side)) > 0.5f) continue; // a camera along the up axis is invalid for it
            Args a;
            a.up = fmt::format("{},{},{}", up.x, up.y, up.z);
            a.up_given = true;
            a.camera_pos = fmt::format("{},{},{}", 5 * side.x, 5 * side.y, 5 * side.z);
            a.look_at = "0,0,0";
            const Camera c = placed(a, scene);
            EXPECT_EQ(c.position, 5.0f * side) << *a.up << " from " << *a.camera_pos;
            EXPECT_EQ(c.up, up);
            // Only the position: the look-at is the framing's.
            a.look_at.reset();
            EXPECT_EQ(placed(a, scene).position, 5.0f * side) << *a.up;
        }
        // No camera flag but --up: the framing stands where the up vector allows.
        Args a;
        a.up = fmt::format("{},{},{}", up.x, up.y, up.z);
        a.up_given = true;
        const Camera framed = placed(a, scene);
        const glm::vec3 view = glm::normalize(framed.look_at - framed.position);
        EXPECT_LT(std::abs(glm::dot(view, up)), 0.1f) << *a.up;
    }
    // A camera that is parallel to its up is still refused, naming --up.
    Args a;
    a.up = "0,0,1";
    a.camera_pos = "0,0,5";
    a.look_at = "0,0,0";
    try {
        placed(a, scene);
        ADD_FAILURE();
    } catch (const Error& e) {
        EXPECT_NE(cli::message_for(cli::Command::Render, e).find("--up"), std::string::npos) << e.what();
    }
}
