// The orbit camera of `glance view` (src/view/orbit.h): round trips with glance::Camera, and
// what a drag, a scroll and a pan do, in closed form.
#include "view/orbit.h"

#include <glance/core/angles.h>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include <cmath>

using glance::Camera;
using glance::view::Orbit;

namespace {

void expect_near(glm::vec3 a, glm::vec3 b, float tol) {
    EXPECT_NEAR(a.x, b.x, tol);
    EXPECT_NEAR(a.y, b.y, tol);
    EXPECT_NEAR(a.z, b.z, tol);
}

Camera camera(glm::vec3 position, glm::vec3 look_at, glm::vec3 up = {0, 1, 0}) {
    Camera c;
    c.position = position;
    c.look_at = look_at;
    c.up = up;
    c.fov_deg = 35.0f;
    return c;
}

} // namespace

TEST(Orbit, RoundTripsAnyCameraNotOnItsUpAxis) {
    for (const Camera& c : {camera({0, 0, 5}, {0, 0, 0}), camera({3, 1, -2}, {0.5f, 0.2f, 0.1f}),
                            camera({-4, -3, 0.5f}, {1, 1, 1}), camera({0, 0.3f, 2}, {0, 0, 0}, {0, 0, 1}),
                            camera({2, 2, 2}, {0, 0, 0}, glm::normalize(glm::vec3(1, 1, 0)))}) {
        const Orbit o = glance::view::orbit_of(c);
        const Camera back = glance::view::camera_of(o, c);
        expect_near(back.position, c.position, 1e-5f * glm::length(c.position - c.look_at));
        expect_near(back.look_at, c.look_at, 0.0f);
        EXPECT_EQ(back.fov_deg, c.fov_deg);
        EXPECT_EQ(back.up, c.up);
        EXPECT_NEAR(o.distance, glm::length(c.position - c.look_at), 1e-6f * o.distance);
    }
}

TEST(Orbit, TheDefaultFramingIsYawAndPitchZero) {
    const Orbit o = glance::view::orbit_of(camera({0, 0, 5}, {0, 0, 0}));
    EXPECT_FLOAT_EQ(o.yaw, 0.0f);
    EXPECT_FLOAT_EQ(o.pitch, 0.0f);
}

TEST(Orbit, DraggingTurnsAboutUpAndKeepsTheDistance) {
    Orbit o = glance::view::orbit_of(camera({0, 0, 5}, {0, 0, 0}));
    // Dragging right by 300 px at 0.3°/px turns the eye 90° to the left of the model: onto -X.
    glance::view::turn(o, 300.0, 0.0, 0.3);
    const Camera c = glance::view::camera_of(o, camera({0, 0, 5}, {0, 0, 0}));
    expect_near(c.position, {-5, 0, 0}, 1e-5f);
    // Dragging down raises the eye; the pitch stops short of the up axis (89°).
    glance::view::turn(o, 0.0, 1e4, 0.3);
    EXPECT_NEAR(glance::degrees(o.pitch), 89.0f, 1e-4f);
    const Camera top = glance::view::camera_of(o, c);
    EXPECT_NEAR(glm::length(top.position - top.look_at), 5.0f, 1e-5f);
    EXPECT_LT(glm::length(glm::cross(glm::normalize(top.position - top.look_at), top.up)), 0.02f); // near, not on, up
    EXPECT_GT(glm::length(glm::cross(glm::normalize(top.position - top.look_at), top.up)), 0.01f);
}

TEST(Orbit, ScrollingScalesTheDistanceWithinLimits) {
    Orbit o = glance::view::orbit_of(camera({0, 0, 5}, {0, 0, 0}));
    glance::view::zoom(o, 2.0, 1.0f);
    EXPECT_NEAR(o.distance, 5.0f * 0.81f, 1e-5f);
    glance::view::zoom(o, -2.0, 1.0f);
    EXPECT_NEAR(o.distance, 5.0f, 1e-5f);
    glance::view::zoom(o, 1e4, 1.0f);
    EXPECT_FLOAT_EQ(o.distance, 1e-3f);
    glance::view::zoom(o, -1e4, 1.0f);
    EXPECT_FLOAT_EQ(o.distance, 1e3f);
}

TEST(Orbit, PanningMovesTheTargetWithTheCursor) {
    Orbit o = glance::view::orbit_of(camera({0, 0, 5}, {0, 0, 0}));
    const float tan_half = std::tan(glance::radians(20.0f));
    // Half the viewport's height is d tan(fov/2) in world units at the target: dragging the
    // cursor 300 px right and 300 px down in a 600 px tall view moves the target that far left
    // and up, so the point under the cursor stays under it.
    glance::view::pan(o, 300.0, 300.0, 600, tan_half);
    expect_near(o.target, glm::vec3(-5.0f * tan_half, 5.0f * tan_half, 0.0f), 1e-5f);
    EXPECT_FLOAT_EQ(o.distance, 5.0f);
}
