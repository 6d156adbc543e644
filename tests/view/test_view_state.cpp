// The view's state (src/view/state.h) without a window or OpenGL: the keys of docs/VIEWER.md
// (1-4 the note's panels and nothing else of the look, F frames, R resets, H hides the panel),
// a drag turns by 0.3 degrees a pixel about the camera's up (+Y, and +Z), shift-drag pans,
// scroll zooms, drops are taken whole (a model framed afresh, a map) or refused with the state
// exactly as it was (a missing file, a folder, a FIFO, an unknown kind, a broken model, the
// renderer's refusal), a look the library refuses is undone, and the passes (a refused size is
// not tried again). The renderer's part is a fake Drawer that records and can refuse.
#include "support.h"
#include "view/state.h"

#include <glance/core/angles.h>
#include <glance/env/env.h>
#include <glance/core/error.h>
#include <glance/image/image.h>
#include <glance/render/note_panels.h>
#include <glance/render/render.h>
#include <glance/scene/scene.h>

#include <gtest/gtest.h>

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include <sys/stat.h>

namespace {

using glance::view::Button;
using glance::view::Key;
using glance::view::ViewState;

// Records what the state hands the renderer; refuses everything while refuse is set.
struct FakeDrawer final : glance::view::Drawer {
    bool refuse = false;
    int scenes = 0, maps = 0; ///< taken
    const glance::Environment* map = nullptr;
    void set_scene(const glance::Scene&) override {
        if (refuse) throw glance::Error("the renderer refuses the scene");
        ++scenes;
    }
    void set_environment(const glance::Environment& env, bool) override {
        if (refuse) throw glance::Error("the renderer refuses the map");
        ++maps;
        map = &env;
    }
};

constexpr int kWidth = 96, kHeight = 72;
constexpr float kDegreesPerPixel = 0.3f; // docs/VIEWER.md: a drag turns the turntable

// The job glance view makes for the teapot (or model) under a small built-in sky, with the
// camera render places by default for up.
glance::view::ViewJob job_for(const std::string& model = "teapot", glm::vec3 up = {0.0f, 1.0f, 0.0f}) {
    glance::RenderSettings s;
    s.film.width = kWidth;
    s.film.height = kHeight;
    s.film.spp = 2;
    glance::Scene scene = glance::load_scene(model);
    s.camera.up = up;
    const glance::Camera framed = glance::frame_bounds(scene.bounds(), s.camera.fov_deg, float(kWidth) / kHeight, up);
    s.camera.position = framed.position;
    s.camera.look_at = framed.look_at;
    return {.scene = std::move(scene),
            .model_name = model,
            .env = glance::Environment(glance::make_default_environment(64), 0.0f, "default"),
            .env_name = "default",
            .range = glance::EnvRange::Hdr,
            .env_rotate = 0.0f,
            .settings = s,
            .output = glance::WriteOptions(),
            .read = glance::ReadLimits(),
            .frames = 0,
            .screenshot = {},
            .spin = 0.0f,
            .drops = {},
            .keys = {},
            .drags = {},
            .timings = false,
            .quiet = true};
}

// A state as the window makes it: constructed, then its first change committed.
struct Made {
    FakeDrawer drawer;
    glance::view::ViewJob job;
    ViewState state;
    explicit Made(glance::view::ViewJob j) : job(std::move(j)), state(job, drawer) { state.look_changed(); }
};

// Everything a refused change must leave as it was.
struct Snapshot {
    std::string model, env, title;
    const glance::Environment* map;
    glance::EnvRange range;
    glance::Camera camera, accepted_camera;
    glance::FresnelChoice fresnel;
    std::size_t meshes;
    glm::vec3 centre;
    float radius;
};
Snapshot snapshot(const ViewState& s) {
    return {s.model_name(), s.env_name(), s.title(), &s.map(), s.map_range(), s.settings().camera,
            s.accepted()->get().camera, s.settings().look.fresnel, s.scene().meshes.size(),
            s.scene().bounds().center(), s.scene().bounds().radius()};
}
void expect_camera_eq(const glance::Camera& a, const glance::Camera& b) {
    EXPECT_EQ(a.position, b.position);
    EXPECT_EQ(a.look_at, b.look_at);
    EXPECT_EQ(a.up, b.up);
    EXPECT_EQ(a.fov_deg, b.fov_deg);
}
void expect_same(const Snapshot& a, const Snapshot& b) {
    EXPECT_EQ(a.model, b.model);
    EXPECT_EQ(a.env, b.env);
    EXPECT_EQ(a.title, b.title);
    EXPECT_EQ(a.map, b.map) << "the map was replaced";
    EXPECT_EQ(a.range, b.range);
    expect_camera_eq(a.camera, b.camera);
    expect_camera_eq(a.accepted_camera, b.accepted_camera);
    EXPECT_EQ(a.fresnel, b.fresnel);
    EXPECT_EQ(a.meshes, b.meshes);
    EXPECT_EQ(a.centre, b.centre);
    EXPECT_EQ(a.radius, b.radius);
}

float degrees_between(glm::vec3 a, glm::vec3 b) {
    return glance::degrees(std::acos(std::clamp(glm::dot(glm::normalize(a), glm::normalize(b)), -1.0f, 1.0f)));
}

TEST(ViewState, KeysAreNamedAsTheScriptAndTheWindowNameThem) {
    EXPECT_EQ(glance::view::key_named('1'), Key::Panel1);
    EXPECT_EQ(glance::view::key_named('4'), Key::Panel4);
    EXPECT_EQ(glance::view::key_named('f'), Key::Frame);
    EXPECT_EQ(glance::view::key_named('r'), Key::Reset);
    EXPECT_EQ(glance::view::key_named('s'), Key::Screenshot);
    EXPECT_EQ(glance::view::key_named('h'), Key::TogglePanel);
    EXPECT_EQ(glance::view::key_named('q'), Key::Close);
    for (const char c : {'0', '5', 'a', 'F', ' ', 'x'}) EXPECT_FALSE(glance::view::key_named(c)) << c;
}

// Keys 1-4: the note's panels exactly as glance compare makes them (their blend and map range);
// the rest of the look (the material, the shadows, the camera) stays.
TEST(ViewState, KeysOneToFourAreTheNotesPanelsAndChangeNothingElse) {
    glance::view::ViewJob job = job_for();
    job.settings.look.shadows = true;
    job.settings.look.material.surface = glance::DielectricIndex{1.33f};
    job.settings.look.fresnel = {glance::FresnelModel::Exact};
    Made m(std::move(job));
    ViewState& s = m.state;
    const glance::Environment hdr = s.map();
    const glance::Camera camera = s.settings().camera;
    const auto panels = glance::note_panels(s.settings().look.material);
    for (int i = 0; i < 4; ++i) {
        SCOPED_TRACE(panels[std::size_t(i)].label);
        s.press(Key(int(Key::Panel1) + i));
        EXPECT_EQ(s.settings().look.fresnel, panels[std::size_t(i)].fresnel);
        EXPECT_EQ(s.accepted()->get().look.fresnel, panels[std::size_t(i)].fresnel) << "not committed";
        EXPECT_EQ(s.map_range(), panels[std::size_t(i)].range);
        EXPECT_TRUE(s.settings().look.shadows);
        EXPECT_EQ(s.settings().look.material.surface, glance::SurfaceIndex{glance::DielectricIndex{1.33f}});
        expect_camera_eq(s.settings().camera, camera);
        EXPECT_EQ(s.messages.text, panels[std::size_t(i)].label);
        EXPECT_FALSE(s.messages.is_error);
        // The map the drawer was given, and holds: the 8-bit version for (c) only.
        const bool ldr = panels[std::size_t(i)].range == glance::EnvRange::Ldr;
        EXPECT_EQ(s.map().image().pixels, ldr ? hdr.to_ldr().image().pixels : hdr.image().pixels);
        if (m.drawer.map) {
            EXPECT_EQ(m.drawer.map, &s.map());
        }
    }
    EXPECT_EQ(m.drawer.maps, 2) << "to the 8-bit map for (c) and back for (d)";
}

TEST(ViewState, KeyHHidesAndShowsThePanelAndTheWindowsKeysChangeNothing) {
    Made m(job_for());
    ViewState& s = m.state;
    const Snapshot before = snapshot(s);
    EXPECT_TRUE(s.show_panel);
    s.press(Key::TogglePanel);
    EXPECT_FALSE(s.show_panel);
    s.press(Key::Screenshot);
    s.press(Key::Close);
    EXPECT_FALSE(s.show_panel);
    s.press(Key::TogglePanel);
    EXPECT_TRUE(s.show_panel);
    expect_same(snapshot(s), before);
}

// 40 px right and 12 px up turn the eye 12 degrees about +Y (yaw decreases: the model follows
// the cursor) and 3.6 degrees down, at the same distance from the same target.
TEST(ViewState, ALeftDragTurnsByPointThreeDegreesAPixel) {
    Made m(job_for());
    ViewState& s = m.state;
    const glance::Camera start = s.settings().camera;
    s.cursor(30, 40, kHeight);
    s.button(Button::Left, true, false);
    s.cursor(70, 28, kHeight);
    s.button(Button::Left, false, false);
    const glance::view::Orbit a = glance::view::orbit_of(start), b = glance::view::orbit_of(s.settings().camera);
    EXPECT_NEAR(glance::degrees(b.yaw - a.yaw), -40 * kDegreesPerPixel, 1e-3);
    EXPECT_NEAR(glance::degrees(b.pitch - a.pitch), -12 * kDegreesPerPixel, 1e-3);
    EXPECT_NEAR(b.distance, a.distance, 1e-4f * a.distance);
    EXPECT_EQ(s.settings().camera.look_at, start.look_at);
    expect_camera_eq(s.accepted()->get().camera, s.settings().camera); // committed
    // Released: a move turns nothing.
    const glance::Camera after = s.settings().camera;
    s.cursor(5, 5, kHeight);
    expect_camera_eq(s.settings().camera, after);
}

// Shift + left drag (and the right button) pans: the target moves, the direction and the
// distance stay.
TEST(ViewState, ShiftDragAndRightDragPan) {
    for (const bool right : {false, true}) {
        SCOPED_TRACE(right ? "right" : "shift + left");
        Made m(job_for());
        ViewState& s = m.state;
        const glance::Camera start = s.settings().camera;
        s.cursor(10, 10, kHeight);
        s.button(right ? Button::Right : Button::Left, true, !right);
        s.cursor(30, 10, kHeight);
        s.button(right ? Button::Right : Button::Left, false, false);
        const glance::Camera c = s.settings().camera;
        EXPECT_GT(glm::length(c.look_at - start.look_at), 1e-3f);
        EXPECT_LT(degrees_between(c.position - c.look_at, start.position - start.look_at), 1e-2f);
        EXPECT_NEAR(glm::length(c.position - c.look_at), glm::length(start.position - start.look_at), 1e-4f);
    }
}

TEST(ViewState, ScrollZoomsByPointNineAStep) {
    Made m(job_for());
    ViewState& s = m.state;
    const float d0 = glm::length(s.settings().camera.position - s.settings().camera.look_at);
    s.scroll(2.0);
    EXPECT_NEAR(glm::length(s.settings().camera.position - s.settings().camera.look_at), d0 * 0.81f, 1e-4f * d0);
}

// F frames the model as render places the camera; R goes back to the camera the view began with.
TEST(ViewState, FFramesTheModelAndRResetsTheCamera) {
    glance::view::ViewJob job = job_for();
    job.settings.camera.position = {3.0f, 2.0f, 9.0f}; // not the framing
    Made m(std::move(job));
    ViewState& s = m.state;
    const glance::Camera start = s.settings().camera;
    s.scroll(3.0);
    s.press(Key::Frame);
    const glance::Camera framed =
        glance::frame_bounds(s.scene().bounds(), start.fov_deg, float(kWidth) / kHeight, start.up);
    EXPECT_EQ(s.settings().camera.position, framed.position);
    EXPECT_EQ(s.settings().camera.look_at, framed.look_at);
    s.press(Key::Reset);
    expect_camera_eq(s.settings().camera, start);
    expect_camera_eq(s.accepted()->get().camera, start);
}

// With up +Z: F stands in front of the model (on -Y, Blender's front view), and a horizontal
// drag turns the eye about +Z: its height stays, and it turns by 0.3 degrees a pixel.
TEST(ViewState, FramingAndTurningWithUpZ) {
    const glm::vec3 up{0.0f, 0.0f, 1.0f};
    Made m(job_for("teapot", up));
    ViewState& s = m.state;
    s.scroll(1.0);
    s.press(Key::Frame);
    const glance::Camera framed = s.settings().camera;
    EXPECT_EQ(framed.position,
              glance::frame_bounds(s.scene().bounds(), framed.fov_deg, float(kWidth) / kHeight, up).position);
    EXPECT_LT(degrees_between(framed.position - framed.look_at, glm::vec3(0.0f, -1.0f, 0.0f)), 1e-3f);
    EXPECT_LT(degrees_between(framed.position - framed.look_at, glance::framing_direction(up)), 1e-3f);
    s.cursor(0, 0, kHeight);
    s.button(Button::Left, true, false);
    s.cursor(50, 0, kHeight);
    s.button(Button::Left, false, false);
    const glance::Camera turned = s.settings().camera;
    const glm::vec3 e0 = framed.position - framed.look_at, e1 = turned.position - turned.look_at;
    EXPECT_NEAR(e1.z, e0.z, 1e-4f * glm::length(e0)) << "the turn is not about +Z";
    EXPECT_NEAR(degrees_between(glm::vec3(e0.x, e0.y, 0.0f), glm::vec3(e1.x, e1.y, 0.0f)), 50 * kDegreesPerPixel, 1e-2f);
    EXPECT_EQ(turned.up, up);
}

// Every refused drop: one error naming the file, counted while counting, and the state exactly as
// it was (the scene, the map, the names, the camera, the look, what was committed).
TEST(ViewState, ARefusedDropLeavesTheStateAsItWas) {
    test::ScratchDir dir;
    const std::string folder = dir / "folder.obj", fifo = dir / "fifo.hdr", text = dir / "notes.txt",
                      broken = dir / "broken.obj", missing = dir / "missing.hdr";
    std::filesystem::create_directory(folder);
    ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
    test::write_bytes(text, "hello\n");
    test::write_bytes(broken, "v 1 2\nf 1 2 9\n");
    Made m(job_for());
    ViewState& s = m.state;
    s.press(Key::Panel3); // an 8-bit map, a blend of the panel's: a state that is not the start
    s.messages.counting = true;
    const Snapshot before = snapshot(s);
    const int scenes = m.drawer.scenes, maps = m.drawer.maps;
    int errors = 0;
    for (const std::string& path : {folder, fifo, text, broken, missing}) {
        SCOPED_TRACE(path);
        EXPECT_FALSE(s.drop(path));
        EXPECT_TRUE(s.messages.is_error);
        EXPECT_NE(s.messages.text.find(path), std::string::npos) << s.messages.text;
        EXPECT_EQ(s.messages.errors, ++errors);
        expect_same(snapshot(s), before);
    }
    EXPECT_NE(s.messages.text.find("missing.hdr"), std::string::npos);
    EXPECT_TRUE(s.drop(fifo) == false && s.messages.text.find("is a FIFO; only a regular file") != std::string::npos)
        << s.messages.text;
    // Files the renderer refuses: a good model and a good map.
    const std::string map = dir / "map.pfm";
    glance::Image image(16, 8, 3);
    std::fill(image.pixels.begin(), image.pixels.end(), 0.5f);
    glance::write_image(map, image);
    m.drawer.refuse = true;
    for (const std::string& path : {std::string("sphere"), map}) {
        SCOPED_TRACE(path);
        EXPECT_FALSE(s.drop(path));
        EXPECT_TRUE(s.messages.is_error);
        EXPECT_NE(s.messages.text.find("the renderer refuses"), std::string::npos) << s.messages.text;
        expect_same(snapshot(s), before);
    }
    EXPECT_EQ(m.drawer.scenes, scenes);
    EXPECT_EQ(m.drawer.maps, maps);
    // Not counted outside a script's step.
    s.messages.counting = false;
    const int counted = s.messages.errors;
    EXPECT_FALSE(s.drop(missing));
    EXPECT_EQ(s.messages.errors, counted);
}

// A dropped model is taken whole and framed afresh; a dropped map becomes the environment (in
// the view's range: the 8-bit version while (c) is shown).
TEST(ViewState, AnAcceptedDropIsTakenWhole) {
    test::ScratchDir dir;
    Made m(job_for());
    ViewState& s = m.state;
    s.scroll(4.0);
    EXPECT_TRUE(s.drop("sphere"));
    EXPECT_EQ(s.model_name(), "sphere");
    EXPECT_EQ(m.drawer.scenes, 1);
    EXPECT_EQ(s.messages.text, "loaded sphere");
    EXPECT_FALSE(s.messages.is_error);
    const glance::Camera framed = glance::frame_bounds(glance::load_scene("sphere").bounds(), s.settings().camera.fov_deg,
                                                       float(kWidth) / kHeight);
    EXPECT_EQ(s.settings().camera.position, framed.position);
    EXPECT_EQ(s.accepted()->get().camera.position, framed.position);
    EXPECT_NE(s.title().find("sphere"), std::string::npos);

    const std::string map = dir / "map.pfm";
    glance::Image image(16, 8, 3);
    for (std::size_t i = 0; i < image.pixels.size(); ++i) image.pixels[i] = 0.01f * float(i % 97);
    glance::write_image(map, image);
    EXPECT_TRUE(s.drop(map));
    EXPECT_EQ(s.env_name(), map);
    EXPECT_EQ(m.drawer.map, &s.map());
    EXPECT_EQ(s.map().image().pixels, glance::load_image(map).pixels);
    s.press(Key::Panel3);
    EXPECT_EQ(s.map().image().pixels, glance::load_environment(map).to_ldr().image().pixels);
}

// A change the library refuses (Cook-Torrance on a metal) is reported and undone.
TEST(ViewState, ALookTheLibraryRefusesIsUndone) {
    glance::view::ViewJob job = job_for();
    glance::apply_named_material(job.settings.look.material, "gold");
    Made m(std::move(job));
    ViewState& s = m.state;
    ASSERT_NE(s.accepted(), nullptr);
    EXPECT_EQ(s.fields().surface_mode, 2);
    const glance::FresnelChoice was = s.settings().look.fresnel;
    s.settings().look.fresnel = {glance::FresnelModel::CookTorrance};
    s.look_changed();
    EXPECT_TRUE(s.messages.is_error);
    EXPECT_EQ(s.settings().look.fresnel, was);
    EXPECT_EQ(s.accepted()->get().look.fresnel, was);
}

// The passes: a change restarts the sum; a still view stops at --spp; a size whose pass was
// refused goes back to the last drawn pass and is not tried again until the size changes.
TEST(ViewState, PassesRestartOnChangeAndARefusedSizeIsNotRetried) {
    Made m(job_for());
    ViewState& s = m.state;
    ASSERT_TRUE(s.pass_due(0));
    EXPECT_TRUE(s.restarting());
    s.pass_drawn();
    EXPECT_TRUE(s.pass_due(1));
    EXPECT_FALSE(s.restarting());
    EXPECT_FALSE(s.pass_due(2)); // --spp 2: converged
    EXPECT_TRUE(s.still(2));
    s.resize(80, 60);
    EXPECT_EQ(s.accepted()->get().film.width, 80);
    EXPECT_TRUE(s.restarting());
    EXPECT_FALSE(s.still(2));
    s.pass_refused(true, true); // the renderer cannot draw at 80x60; it holds the 96x72 sum
    EXPECT_EQ(s.settings().film.width, kWidth);
    EXPECT_EQ(s.accepted()->get().film.width, kWidth);
    EXPECT_FALSE(s.restarting());
    s.resize(80, 60); // the same size again: not tried
    EXPECT_EQ(s.settings().film.width, kWidth);
    EXPECT_TRUE(s.still(2));
    s.resize(64, 48); // another size is
    EXPECT_EQ(s.accepted()->get().film.width, 64);
    EXPECT_TRUE(s.pass_due(2));
    // A refused pass with no sum to go back to: nothing until the next change.
    s.pass_refused(true, false);
    EXPECT_FALSE(s.pass_due(0));
    EXPECT_TRUE(s.still(0));
    s.scroll(1.0);
    EXPECT_TRUE(s.pass_due(0));
}

} // namespace
