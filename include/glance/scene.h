// glance/scene.h — what is rendered: triangle meshes (OBJ, glTF 2.0, built-in) or an exact sphere,
// and the pinhole camera that looks at them. +Y is up, right-handed, as in the env convention.
#pragma once

#include <glm/vec3.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace glance {

/// An indexed triangle mesh with one unit normal per vertex.
struct Mesh {
    std::string name;
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals; ///< same size as positions
    std::vector<std::uint32_t> indices; ///< three per triangle
    std::size_t triangle_count() const { return indices.size() / 3; }
};

/// An exact sphere, intersected analytically.
struct Sphere {
    glm::vec3 center{0.0f};
    float radius = 1.0f;
};

struct Bounds {
    glm::vec3 lo{1e30f}, hi{-1e30f};
    void extend(glm::vec3 p);
    bool valid() const { return lo.x <= hi.x; }
    glm::vec3 center() const { return 0.5f * (lo + hi); }
    float radius() const; ///< of the bounding sphere around center()
};

struct LoadReport {
    long long degenerate_triangles = 0; ///< skipped: zero area or non-finite positions
    long long repaired_normals = 0;     ///< zero-length or non-finite normals recomputed
};

struct Scene {
    std::vector<Mesh> meshes;
    std::vector<Sphere> spheres;
    LoadReport report;
    Bounds bounds() const;
    std::size_t triangle_count() const;
};

/// Built-in names: "sphere", "torus", "teapot"; otherwise a path to .obj, .gltf or .glb.
/// Throws glance::Error naming the file and the problem; a model with nothing renderable is an error.
Scene load_scene(const std::string& spec);
/// Throws glance::Error if rendering the scene would need more than 75% of available_bytes
/// (default: the machine's physical memory).
void check_memory_for(const Scene& scene, const std::string& name, double available_bytes = 0.0);

Scene load_obj(const std::string& path);
Scene load_gltf(const std::string& path);
/// The same from memory (name for messages). A .gltf's external buffers are looked up in base_dir;
/// an empty base_dir allows only embedded (data:) buffers.
Scene parse_obj(const std::string& text, const std::string& name);
Scene parse_gltf(const std::vector<unsigned char>& bytes, const std::string& name, bool binary, const std::string& base_dir);
Mesh make_torus(float major_radius = 1.0f, float minor_radius = 0.4f, int segments = 128, int sides = 64);
Mesh make_teapot();

/// Smooth normals: area-weighted face normals accumulated over vertices that share a position
/// (so unwelded patch seams, as in the Utah teapot's, shade smoothly). Degenerate triangles are
/// removed first and counted in report.
void compute_smooth_normals(Mesh& mesh, LoadReport& report);
/// Removes triangles with non-finite or coincident corners or zero area; returns how many.
long long remove_degenerate_triangles(Mesh& mesh);

struct Camera {
    glm::vec3 position{0.0f, 0.0f, 5.0f};
    glm::vec3 look_at{0.0f};
    glm::vec3 up{0.0f, 1.0f, 0.0f};
    float fov_deg = 40.0f; ///< vertical

    /// Throws glance::Error if the camera is degenerate (non-finite, position = look-at,
    /// up parallel to the view direction, fov outside (0, 180)).
    void validate() const;
};

/// A camera on +Z of the model's bounding sphere looking toward −Z, at a distance that frames
/// the sphere in both the vertical fov and the horizontal fov of the given aspect (width/height).
Camera frame_bounds(const Bounds& bounds, float fov_deg, float aspect);

} // namespace glance
