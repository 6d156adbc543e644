// Built-in models, generated in code: the exact sphere, a torus and a teapot, and the table of
// their names (builtin_models(), glance/scene/scene.h).
//
// The teapot follows the silhouette of Newell's Utah teapot (1975): a body of revolution with a
// bulging lip and a knobbed lid, a spout and a handle swept as tubes. It is built from cubic
// Bézier profiles, not from Newell's 32 patches, so it is watertight where it shows and needs no
// data table; the spout's and handle's roots are buried inside the body.
#include "glance/core/angles.h"
#include "glance/core/error.h"
#include "glance/scene/scene.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace glance {

namespace {

using Bezier2 = std::array<glm::vec2, 4>;

glm::vec2 bezier(const Bezier2& b, float t) {
    const float s = 1.0f - t;
    return s * s * s * b[0] + 3.0f * s * s * t * b[1] + 3.0f * s * t * t * b[2] + t * t * t * b[3];
}

// Adds a (rows × cols) grid of vertices with quads between neighbouring rows, the columns
// wrapping around; returns nothing, fills mesh.
void add_grid(Mesh& mesh, const std::vector<glm::vec3>& points, int rows, int cols) {
    const auto base = std::uint32_t(mesh.positions.size());
    mesh.positions.insert(mesh.positions.end(), points.begin(), points.end());
    for (int r = 0; r + 1 < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            const std::uint32_t a = base + r * cols + c, b = base + r * cols + (c + 1) % cols;
            const std::uint32_t d = a + cols, e = b + cols;
            mesh.indices.insert(mesh.indices.end(), {a, d, b, b, d, e});
        }
}

// A surface of revolution about +Y of a profile (radius, height) given as Bézier segments.
void add_revolution(Mesh& mesh, const std::vector<Bezier2>& profile, int steps_per_segment, int around) {
    std::vector<glm::vec2> curve;
    for (std::size_t s = 0; s < profile.size(); ++s)
        for (int i = (s == 0 ? 0 : 1); i <= steps_per_segment; ++i)
            curve.push_back(bezier(profile[s], float(i) / steps_per_segment));
    std::vector<glm::vec3> points;
    for (const glm::vec2 rc : curve)
        for (int a = 0; a < around; ++a) {
            const float phi = 2.0f * kPi * a / around;
            points.emplace_back(rc.x * std::cos(phi), rc.y, -rc.x * std::sin(phi));
        }
    add_grid(mesh, points, int(curve.size()), around);
}

// A tube of varying radius along Bézier segments that lie in the z = 0 plane.
void add_tube(Mesh& mesh, const std::vector<Bezier2>& path, float r0, float r1, int steps_per_segment, int around) {
    std::vector<glm::vec3> points;
    const int total = int(path.size()) * steps_per_segment;
    int row = 0;
    for (std::size_t s = 0; s < path.size(); ++s)
        for (int i = (s == 0 ? 0 : 1); i <= steps_per_segment; ++i, ++row) {
            const float t = float(i) / steps_per_segment;
            const glm::vec2 c = bezier(path[s], t);
            const glm::vec2 ahead = bezier(path[s], std::min(t + 1e-3f, 1.0f)), behind = bezier(path[s], std::max(t - 1e-3f, 0.0f));
            const glm::vec2 tangent = glm::normalize(ahead - behind);
            const glm::vec3 n(-tangent.y, tangent.x, 0.0f), b(0.0f, 0.0f, 1.0f);
            const float u = float(row) / total;
            const float r = r0 + (r1 - r0) * u;
            for (int a = 0; a < around; ++a) {
                const float phi = 2.0f * kPi * a / around;
                points.push_back(glm::vec3(c, 0.0f) + r * (std::cos(phi) * n + std::sin(phi) * b));
            }
        }
    add_grid(mesh, points, row, around);
}
} // namespace

Mesh make_torus(float major_radius, float minor_radius, int segments, int sides) {
    Mesh mesh;
    mesh.name = "torus";
    std::vector<glm::vec3> points;
    const float tilt = radians(60.0f); // axis tipped toward the default camera
    for (int i = 0; i <= segments; ++i)
        for (int j = 0; j < sides; ++j) {
            const float u = 2.0f * kPi * (i % segments) / segments, v = 2.0f * kPi * j / sides;
            const glm::vec3 p((major_radius + minor_radius * std::cos(v)) * std::cos(u), minor_radius * std::sin(v),
                              (major_radius + minor_radius * std::cos(v)) * std::sin(u));
            points.emplace_back(p.x, std::cos(tilt) * p.y - std::sin(tilt) * p.z, std::sin(tilt) * p.y + std::cos(tilt) * p.z);
        }
    add_grid(mesh, points, segments + 1, sides);
    LoadReport report;
    compute_smooth_normals(mesh, report);
    return mesh;
}

Mesh make_teapot() {
    Mesh mesh;
    mesh.name = "teapot";
    // Profile (radius, height), from the knob's top down to the centre of the base.
    const std::vector<Bezier2> profile = {
        {{{0.0f, 3.15f}, {0.8f, 3.15f}, {0.0f, 2.85f}, {0.2f, 2.7f}}},      // knob
        {{{0.2f, 2.7f}, {0.4f, 2.55f}, {1.3f, 2.55f}, {1.3f, 2.4f}}},       // lid
        {{{1.3f, 2.4f}, {1.42f, 2.42f}, {1.5f, 2.36f}, {1.5f, 2.25f}}},     // lip
        {{{1.5f, 2.25f}, {1.75f, 1.725f}, {2.0f, 1.2f}, {2.0f, 0.75f}}},    // upper body
        {{{2.0f, 0.75f}, {2.0f, 0.3f}, {1.5f, 0.075f}, {1.5f, 0.0f}}},      // lower body
        {{{1.5f, 0.0f}, {1.0f, 0.0f}, {0.5f, 0.0f}, {0.0f, 0.0f}}},         // base
    };
    add_revolution(mesh, profile, 24, 128);
    const std::vector<Bezier2> spout = {{{{1.5f, 0.8f}, {2.6f, 0.8f}, {2.4f, 2.0f}, {3.15f, 2.4f}}}};
    add_tube(mesh, spout, 0.42f, 0.14f, 64, 40);
    const std::vector<Bezier2> handle = {
        {{{-1.4f, 1.9f}, {-2.5f, 1.95f}, {-3.0f, 1.9f}, {-2.9f, 1.5f}}},
        {{{-2.9f, 1.5f}, {-2.8f, 1.05f}, {-2.4f, 0.8f}, {-1.7f, 0.65f}}},
    };
    add_tube(mesh, handle, 0.16f, 0.16f, 40, 32);
    for (glm::vec3& p : mesh.positions) p = (p - glm::vec3(0.0f, 1.575f, 0.0f)) / 2.0f; // about unit size, centred
    LoadReport report;
    compute_smooth_normals(mesh, report);
    return mesh;
}

namespace {
struct BuiltinModel {
    std::string_view name;
    Scene (*make)();
};
Scene sphere_scene() {
    Scene s;
    s.spheres.push_back(Sphere{});
    return s;
}
Scene torus_scene() {
    Scene s;
    s.meshes.push_back(make_torus());
    return s;
}
Scene teapot_scene() {
    Scene s;
    s.meshes.push_back(make_teapot());
    return s;
}
constexpr std::array kBuiltinModels = {
    BuiltinModel{"sphere", &sphere_scene},
    BuiltinModel{"torus", &torus_scene},
    BuiltinModel{"teapot", &teapot_scene},
};
constexpr auto kBuiltinNames = [] {
    std::array<std::string_view, kBuiltinModels.size()> names{};
    for (std::size_t i = 0; i < names.size(); ++i) names[i] = kBuiltinModels[i].name;
    return names;
}();
} // namespace

std::span<const std::string_view> builtin_models() { return kBuiltinNames; }

bool is_builtin_model(std::string_view name) {
    return std::find(kBuiltinNames.begin(), kBuiltinNames.end(), name) != kBuiltinNames.end();
}

std::string builtin_model_names(std::string_view separator) {
    std::string out;
    for (const std::string_view n : kBuiltinNames) out += (out.empty() ? "" : std::string(separator)) + std::string(n);
    return out;
}

Scene make_builtin_model(std::string_view name) {
    for (const BuiltinModel& m : kBuiltinModels)
        if (m.name == name) return m.make();
    throw Error("'" + std::string(name.substr(0, 64)) + "' is not a built-in model (" + builtin_model_names(", ") + ")");
}

} // namespace glance
