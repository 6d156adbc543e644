// Which camera a render uses (glance::cli::place_camera): the model file's first, one named by
// --camera NAME|INDEX, or glance's framing (auto, or any other camera flag); the file camera's
// aspect ratio sets the image height unless --size was given.
#include "cli/commands.h"

#include <glance/error.h>
#include <glance/render.h>

#include <gtest/gtest.h>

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

Camera placed(const cli::RenderArgs& args, const Scene& scene, int* width = nullptr, int* height = nullptr) {
    const cli::RenderJob job = cli::parse_render_args(args);
    ValidSettings settings(job.settings);
    cli::place_camera(settings, job, scene);
    if (width) *width = settings.get().film.width;
    if (height) *height = settings.get().film.height;
    return settings.get().camera;
}
} // namespace

TEST(CameraChoice, TheFilesFirstCameraWhenNoCameraFlagIsGiven) {
    const Scene scene = scene_with_cameras();
    cli::RenderArgs a;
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
    cli::RenderArgs a;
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
        const std::string m = e.what();
        EXPECT_NE(m.find("--camera"), std::string::npos) << m;
        EXPECT_NE(m.find("'front'"), std::string::npos) << m; // the cameras it has are listed
    }
}

TEST(CameraChoice, AnotherCameraFlagMeansGlancesFraming) {
    const Scene scene = scene_with_cameras();
    cli::RenderArgs a;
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
    cli::RenderArgs a;
    EXPECT_EQ(placed(a, scene).position, frame_bounds(scene.bounds(), 40.0f, 1.0f).position);
    a.camera = "front"; // chosen by name: its problem is said
    try {
        placed(a, scene);
        ADD_FAILURE();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("--camera: the file's camera 'front'"), std::string::npos) << e.what();
    }
}

