// glance/scene/scene.h — what is rendered: triangle meshes (OBJ, glTF 2.0, built-in) or an exact sphere,
// and the pinhole camera that looks at them. +Y is up, right-handed, as in the env convention.
#pragma once

#include "glance/core/export.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "glance/io/file_access.h"
#include "glance/image/image.h"

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace glance {

/// The field of view, degrees: 0.01° still frames a scene from 1.2e4 radii (inside render's
/// limit of 1e5 radii); 179° keeps tan(fov/2) at 115, so the outermost rays stay finite.
inline constexpr float kMinFovDeg = 0.01f, kMaxFovDeg = 179.0f;

struct GLANCE_API Camera {
    glm::vec3 position{0.0f, 0.0f, 5.0f};
    glm::vec3 look_at{0.0f};
    glm::vec3 up{0.0f, 1.0f, 0.0f};
    float fov_deg = 40.0f; ///< vertical

    /// Throws glance::Error if the camera is degenerate (non-finite, position = look-at,
    /// up parallel to the view direction, fov outside [0.01, 179] degrees); render() also
    /// refuses positions farther than 1e5 scene radii from the scene.
    void validate() const;
};

/// An indexed triangle mesh with one unit normal per vertex, and what the file gave its
/// surface: a material and, per vertex, texture coordinates and colours.
struct Mesh {
    std::string name;
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals; ///< same size as positions
    std::vector<std::uint32_t> indices; ///< three per triangle
    /// empty, or one per position: glTF TEXCOORD_n (n: the base colour texture's texCoord, else 0)
    /// or OBJ vt as (u, 1 − v); v down, as in glTF. A mesh with a texture but no uvs samples (0, 0).
    std::vector<glm::vec2> uvs;
    std::vector<glm::vec4> colours; ///< empty, or one per position: linear RGBA (glTF COLOR_0)
    int material = -1;              ///< index into Scene::materials; −1: the render's own look
    std::size_t triangle_count() const { return indices.size() / 3; }
};

/// A texture that a material names, decoded by the hardened image readers (glance/image/image.h)
/// under the file policy (glance/io/file_access.h). Colour textures are decoded from sRGB.
struct SurfaceTexture {
    std::string name; ///< the reference as the file wrote it, or "image N" for an embedded one
    int width = 0, height = 0;
    std::vector<glm::vec4> texels; ///< linear RGBA, row 0 the image's top row (glTF's v = 0)
    enum class Wrap { Repeat, ClampToEdge, MirroredRepeat };
    Wrap wrap_s = Wrap::Repeat, wrap_t = Wrap::Repeat;
    bool nearest = false; ///< the sampler's magnification filter is NEAREST; otherwise bilinear
};
/// "repeat", "clamp" or "mirrored": a wrap mode as `glance info` and the Python module name it.
GLANCE_API const char* wrap_name(SurfaceTexture::Wrap w);

/// A surface's material as the model file states it, in the file's own terms. How each field
/// becomes the note's two layers is render's business (docs/MATERIALS.md has the table).
struct SurfaceMaterial {
    std::string name;
    glm::vec3 base_colour{0.8f};   ///< OBJ Kd; glTF baseColorFactor's RGB
    float opacity = 1.0f;          ///< OBJ d (or 1 − Tr); glTF baseColorFactor's alpha (alphaMode BLEND/MASK)
    /// glTF alphaMode MASK's alphaCutoff (default 0.5): coverage is 1 where alpha ≥ it, else 0.
    std::optional<float> alpha_cutoff;
    /// glTF alphaMode BLEND or MASK: the base colour texture's and COLOR_0's alpha multiply the
    /// opacity too. OPAQUE (glTF 2.0 §3.9.4) and OBJ (map_Kd's alpha is not MTL's dissolve) ignore them.
    bool alpha_from_colour = false;
    int base_colour_texture = -1;  ///< index into Scene::textures (OBJ map_Kd; glTF baseColorTexture)
    std::optional<glm::vec3> specular; ///< OBJ Ks (glTF: none, made from F0 and roughness)
    std::optional<float> shininess;    ///< OBJ Ns (glTF: none, made from roughness)
    float metallic = 0.0f;         ///< glTF metallicFactor (OBJ: 0)
    float roughness = 1.0f;        ///< glTF roughnessFactor (OBJ: unused)
    std::optional<float> ior;      ///< OBJ Ni; glTF KHR_materials_ior (else 1.5 for glTF; 0: its F0 = 1 case)
    bool gltf = false;             ///< which file format's mapping applies
};

/// A camera the file defines (glTF perspective cameras, placed by their node).
struct SceneCamera {
    std::string name;             ///< the camera's name, or its node's, or "camera N"
    Camera camera;                ///< position, look-at along the node's −Z, up its +Y, yfov
    std::optional<float> aspect;  ///< aspectRatio (width / height) when the file gives one
};

/// An exact sphere, intersected analytically.
struct Sphere {
    glm::vec3 center{0.0f};
    float radius = 1.0f;
};

struct GLANCE_API Bounds {
    glm::vec3 lo{1e30f}, hi{-1e30f};
    void extend(glm::vec3 p);
    bool valid() const { return lo.x <= hi.x; }
    glm::vec3 center() const { return 0.5f * (lo + hi); }
    float radius() const; ///< of the bounding sphere around center()
};

struct LoadReport {
    long long degenerate_triangles = 0; ///< skipped: zero area or non-finite positions
    long long repaired_normals = 0;     ///< zero-length or non-finite normals recomputed
    long long skipped_cameras = 0;      ///< glTF cameras not kept: orthographic, or unusable (Camera::validate)
};

struct GLANCE_API Scene {
    std::vector<Mesh> meshes;
    std::vector<Sphere> spheres;
    std::vector<SurfaceMaterial> materials;
    std::vector<SurfaceTexture> textures;
    std::vector<SceneCamera> cameras;
    LoadReport report;
    /// Every file read to make the scene: the model as named ("-" for standard input; none for a
    /// built-in), then the canonical path of each file it named (.mtl, textures, glTF buffers and
    /// images). An output must not replace any of them (check_not_an_input).
    std::vector<std::string> files;
    Bounds bounds() const;
    std::size_t triangle_count() const;
};

/// The built-in models, load_scene's names that are not paths ("sphere": the exact sphere,
/// "torus", "teapot"), in the order help texts list them: the one list of their names.
GLANCE_API std::span<const std::string_view> builtin_models();
/// Whether name is one of builtin_models().
GLANCE_API bool is_builtin_model(std::string_view name);
/// The names joined by separator: "sphere|torus|teapot" for separator "|".
GLANCE_API std::string builtin_model_names(std::string_view separator);
/// The built-in model of that name; throws glance::Error for a name not in builtin_models().
GLANCE_API Scene make_builtin_model(std::string_view name);

/// Built-in names: builtin_models(); "-": standard input, told by its content (GLB,
/// glTF JSON with embedded buffers only, else OBJ); otherwise a path to .obj, .gltf or .glb, read
/// by the policy of glance/io/file_access.h. Throws glance::Error naming the file and the problem; a
/// model with nothing renderable is an error.
/// textures: the image limits of the textures it names (the CLI passes --max-side/--max-pixels,
/// as for the map); all of one model's textures together hold at most textures.max_pixels.
GLANCE_API Scene load_scene(const std::string& spec, const ReadLimits& limits = {}, const ImageLimits& textures = {});
/// A model from memory told by its content, as load_scene("-") tells standard input: a GLB's
/// magic "glTF", a glTF's JSON object (embedded buffers only), else OBJ text (no mtllib). Throws
/// glance::Error naming it for empty bytes, an image, or text with no OBJ faces.
GLANCE_API Scene parse_model(const std::vector<unsigned char>& bytes, const std::string& name);
/// Throws glance::Error if rendering the scene would need more than 75% of available_bytes
/// (default: the machine's physical memory); its texels, uvs and colours count too.
GLANCE_API void check_memory_for(const Scene& scene, const std::string& name, double available_bytes = 0.0);
/// The same from counts, before a model is expanded (a glTF node graph).
GLANCE_API void check_memory_for_counts(std::uint64_t triangles, std::uint64_t vertices, const std::string& name,
                             double available_bytes = 0.0);

/// Limits on what a glTF's node graph may expand to, computed before anything is expanded.
struct GltfLimits {
    std::uint64_t max_node_instances = std::uint64_t(1) << 22; ///< node visits, all instances counted
    ImageLimits textures; ///< as load_scene's
};

GLANCE_API Scene load_obj(const std::string& path, const ReadLimits& limits = {}, const ImageLimits& textures = {});
GLANCE_API Scene load_gltf(const std::string& path, const ReadLimits& limits = {}, const ImageLimits& textures = {});
/// The same from memory (name for messages). An OBJ's mtllib files, and the map_Kd textures of
/// the materials its faces use, are read through files (the policy, rooted at the model's
/// folder); with files null (a model from memory or standard input) mtllib is an error.
GLANCE_API Scene parse_obj(std::string_view text, const std::string& name);
GLANCE_API Scene parse_obj(std::string_view text, const std::string& name, const ReferencedFiles* files,
                           const ImageLimits& textures = {});
/// A .gltf's external buffers and images are read through files (the policy, rooted at the
/// model's folder); with files null only embedded (data: or GLB) buffers and images are allowed.
GLANCE_API Scene parse_gltf(const std::vector<unsigned char>& bytes, const std::string& name, bool binary,
                 const ReferencedFiles* files = nullptr, const GltfLimits& limits = {});
GLANCE_API Mesh make_torus(float major_radius = 1.0f, float minor_radius = 0.4f, int segments = 128, int sides = 64);
GLANCE_API Mesh make_teapot();

/// Smooth normals: area-weighted face normals accumulated over vertices that share a position
/// (so unwelded patch seams, as in the Utah teapot's, shade smoothly). Degenerate triangles are
/// removed first and counted in report.
GLANCE_API void compute_smooth_normals(Mesh& mesh, LoadReport& report);
/// Removes triangles with non-finite or coincident corners or zero area; returns how many.
GLANCE_API long long remove_degenerate_triangles(Mesh& mesh);

/// The tracer's coordinate range: Embree asserts (SIGABRT) on a ray origin or direction with a
/// component beyond 1.844e18 (its FLT_LARGE); glance keeps every origin within this.
inline constexpr double kMaxSceneCoordinate = 1e18;

/// Throws glance::Error (field "camera position" or "look-at") when the camera cannot see the
/// scene in float: a coordinate beyond kMaxSceneCoordinate, or farther than 1e5 scene radii from
/// its centre (the radius counting as at least 1e-3). render() checks it; call it to know sooner.
GLANCE_API void check_camera_placement(const Camera& camera, const Bounds& bounds);

/// A camera on +Z of the model's bounding sphere looking toward −Z, at a distance that frames
/// the sphere in both the vertical fov and the horizontal fov of the given aspect (width/height);
/// with an up vector (nearly) along Z, where +Z would look along it, in front of the model as
/// Blender's front view stands for Z up (on −Y for +Z). The camera's up is `up`.
GLANCE_API Camera frame_bounds(const Bounds& bounds, float fov_deg, float aspect, glm::vec3 up = {0.0f, 1.0f, 0.0f});
/// Where frame_bounds stands, seen from the model's centre: +Z, or the front for an up near Z.
GLANCE_API glm::vec3 framing_direction(glm::vec3 up);

} // namespace glance
