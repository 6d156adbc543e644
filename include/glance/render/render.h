// glance/render/render.h — the Fresnel environment shading of Olano's note (glance/render/shading.h), traced
// with Embree on the CPU.
//
// A render is a sequence of named steps per 16 × 16 tile (src/render/render.cpp): camera rays,
// trace, shading normals, shadow visibility, shade, resolve. Its settings are split by concern:
// the film (size, samples, background), the camera, the look (material, Fresnel model, shadows,
// output variable) and the runtime (threads, progress, cancellation); each step reads only its
// part. Settings are validated once, where they enter the library (ValidSettings).
#pragma once

#include "glance/env/env.h"
#include "glance/core/export.h"
#include "glance/fresnel/fresnel_model.h"
#include "glance/image/image.h"
#include "glance/scene/scene.h"
#include "glance/render/shading.h"

#include <glm/vec3.hpp>

#include <array>
#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <variant>
#include <vector>
#include <string_view>

namespace glance {

// What the light meets at the surface, one of three kinds: a material has exactly one, so "an
// index or an F0 or a metal" is the type, not a rule to check.

/// A dielectric by its relative index eta = n_inside / n_outside (below 1: seen from the
/// denser side).
struct DielectricIndex {
    float eta = 1.5f;
    bool operator==(const DielectricIndex&) const = default;
};
/// A dielectric given by its reflectance at normal incidence alone: Schlick's forms take F0 as
/// given, the exact forms the index fresnel::ior_from_f0(F0) ≥ 1.
struct DielectricF0 {
    float f0 = 0.04f;
    bool operator==(const DielectricF0&) const = default;
};
/// A conductor: a complex index n + ik per RGB channel (650, 550, 450 nm), relative to the
/// outside medium. Exact uses the complex Fresnel per channel, Schlick each channel's F0;
/// Cook–Torrance's form is for dielectrics only.
struct ConductorIndex {
    glm::vec3 eta{1.0f};
    glm::vec3 k{0.0f};
    bool operator==(const ConductorIndex&) const = default;
};
using SurfaceIndex = std::variant<DielectricIndex, DielectricF0, ConductorIndex>;

struct Material {
    glm::vec3 diffuse{0.30f, 0.05f, 0.035f};
    glm::vec3 specular{0.5f};
    float shininess = 80.0f;
    SurfaceIndex surface = DielectricIndex{};
    /// The conductor's index, or nullptr for a dielectric.
    const ConductorIndex* conductor() const { return std::get_if<ConductorIndex>(&surface); }
};

/// The Fresnel interface a material presents (checks its indices: fields "ior", "f0",
/// "conductor eta", "conductor k").
GLANCE_API Interface interface_of(const Material& material);

/// Sets the surface from a named material (glance/fresnel/materials.h): its index, or a conductor's
/// complex index; throws for unknown names.
GLANCE_API void apply_named_material(Material& material, std::string_view name);

struct Background {
    enum class Kind { Environment, Colour, Transparent } kind = Kind::Environment;
    glm::vec3 colour{0.0f};
};
/// A background kind as users write it: a word ("env", "transparent"), or the colour's form "r,g,b".
struct BackgroundKindInfo {
    Background::Kind kind;
    std::string_view name;  ///< as parse_background (glance/options/options.h) reads it
    std::string_view label; ///< as a panel shows it
};
/// Every kind, in the enum's order.
inline constexpr std::array<BackgroundKindInfo, 3> kBackgroundKinds = {{
    {Background::Kind::Environment, "env", "environment"},
    {Background::Kind::Colour, "r,g,b", "colour"},
    {Background::Kind::Transparent, "transparent", "transparent"},
}};

/// What each pixel holds: the shaded colour, or an arbitrary output variable for inspection.
enum class Aov {
    Shaded,
    Fresnel,      ///< F itself (per channel), 0 where rays miss
    SchlickError, ///< |Schlick − exact| for the material, 0 where rays miss
};

/// A named per-pixel layer rendered beside the beauty (an AOV), for an EXR file's
/// "<name>.<channel>" channels (the OpenEXR / Blender multi-layer naming; docs/AOV.md).
enum class Layer {
    Fresnel,         ///< F per channel (.R .G .B)
    FresnelS,        ///< R_s per channel
    FresnelP,        ///< R_p per channel
    Mirror,          ///< the mirror layer alone, F ⊙ Env(r) (through the polarizer when there is one)
    BlinnPhong,      ///< the Blinn-Phong layer alone, (1 − F) ⊙ BlinnPhong
    Normal,          ///< world-space shading normal toward the viewer (.X .Y .Z)
    Position,        ///< world-space hit point (.X .Y .Z)
    Depth,           ///< distance from the camera along the ray (.Z)
    LightVisibility, ///< of the environment's light, 1 lit, 0 shadowed (.Y)
    Uv,              ///< texture coordinates (.U .V)
    MaterialId,      ///< Mesh::material + 1 (0: the render's own look), −1 where nothing was hit (.X)
    Alpha,           ///< coverage (.A)
};

/// How a layer is named and filtered.
struct LayerInfo {
    Layer layer;
    std::string_view name;     ///< as in --aov and the EXR layer name
    std::string_view channels; ///< one letter per channel: "RGB", "XYZ", "Z", "Y", "UV", "X", "A"
    std::string_view meaning;  ///< for help texts
};
/// Every layer, in the order of the enum.
GLANCE_API std::span<const LayerInfo> layer_table();
/// A layer by its name; throws glance::Error (field "aov") listing the names for any other.
GLANCE_API Layer parse_layer(std::string_view name);
GLANCE_API const LayerInfo& layer_info(Layer layer);

/// The image: its size, samples per pixel and what rays that miss see.
struct Film {
    int width = 800, height = 800;
    int spp = 4; ///< stratified samples per pixel; 1 = the pixel centre
    Background background;
    ImageLimits limits; ///< the output size must fit these too
    /// Layers rendered beside the beauty (render_layers). Each pixel's value: the light layers
    /// (mirror, blinn_phong) the mean over all its samples, 0 for a miss, so that they add up to
    /// the beauty's surface share; depth and material_id those of its nearest hit; alpha the
    /// coverage; the others the mean over the samples that hit (0 where none did).
    std::vector<Layer> layers;
};

/// Which of Look::material's fields replace, on every mesh, what the model file's own materials
/// give (glance/scene/scene.h SurfaceMaterial; the CLI sets one for each look flag given). A mesh with
/// no material of the file's, and every sphere, uses Look::material whole.
struct LookOverrides {
    bool diffuse = false, specular = false, shininess = false;
    bool surface = false; ///< the Fresnel surface: ior, f0 or conductor
};

/// What the surface looks like.
struct Look {
    Material material;
    LookOverrides overrides;
    FresnelChoice fresnel; ///< the blend factor's model (glance/fresnel/fresnel_model.h); default schlick
    bool shadows = false;  ///< cast a shadow ray toward the light
    Aov aov = Aov::Shaded;
    /// An ideal linear polarizer in front of the lens, its axis at this many degrees from the
    /// image's horizontal axis, counter-clockwise as the viewer sees the image (glance/render/shading.h
    /// polarizer_axis, docs/FRESNEL.md). Needs a Fresnel model with an s/p split (exact, or a
    /// conductor); unpolarized light passes at ½.
    std::optional<float> polarizer_deg;
};

/// How the render runs; changes no pixel.
struct Runtime {
    int threads = 0; ///< 0: all cores; otherwise the render runs in a task arena of this many
    /// Trace the primary and shadow rays only: no shading, the image stays black (the floor).
    bool trace_only = false;
    /// Called (serialised) as tiles finish: (tiles done, tiles total).
    std::function<void(int, int)> progress;
    /// When set and it becomes true, the render stops early and throws glance::Error.
    const std::atomic<bool>* cancel = nullptr;
};

struct RenderSettings {
    Film film;
    Camera camera;
    Look look;
    Runtime runtime;
};

/// The ranges validate() accepts beyond those of the Fresnel parameters (glance/fresnel/fresnel.h) and
/// the camera (glance/scene/scene.h), for front ends to state (glance/options/options.h).
inline constexpr int kMaxSpp = 4096, kMaxThreads = 1024;
inline constexpr float kMaxShininess = 1e6f;
inline constexpr float kMaxBackground = 1e6f; ///< radiance: 30 times the built-in sun, far past any backdrop
inline constexpr float kMaxPolarizerDeg = 360.0f;

/// Throws glance::Error naming the field ("size", "spp", "diffuse", "ior", "fresnel", "threads",
/// the camera's fields, ...) for settings out of range.
GLANCE_API void validate(const RenderSettings& settings);

/// Settings that validate() accepted: the only way to make one is to pass the check, so render()
/// takes them without checking again. The camera (often placed after the scene is loaded) and
/// the progress and cancellation hooks can be changed afterwards; a new camera is checked.
class GLANCE_API ValidSettings {
  public:
    explicit ValidSettings(RenderSettings settings);
    const RenderSettings& get() const { return settings_; }
    void set_camera(const Camera& camera);
    /// A new film size (a model file's camera's aspect ratio), checked as validate() checks it.
    void set_film_size(int width, int height);
    void set_progress(std::function<void(int, int)> progress) { settings_.runtime.progress = std::move(progress); }
    void set_cancel(const std::atomic<bool>* cancel) { settings_.runtime.cancel = cancel; }
    /// The look's Fresnel model on its material's interface, as the checks resolved it
    /// (resolve_fresnel(look.fresnel, interface_of(look.material))): a render plan's, once.
    const FresnelParams& look_fresnel() const { return look_fresnel_; }

  private:
    RenderSettings settings_;
    FresnelParams look_fresnel_;
};

/// The shading inputs of a look under an environment (glance/render/shading.h), resolved once.
GLANCE_API ShadingInputs resolve_shading(const Look& look, const Environment& env);
/// The same with the look's Fresnel parameters already resolved (ValidSettings::look_fresnel).
GLANCE_API ShadingInputs resolve_shading(const Look& look, const FresnelParams& fresnel, const Environment& env);

/// A scene prepared for tracing (its Embree BVH): build once, render many times. It refers to
/// the scene, which must outlive it unchanged (Embree reads the meshes' positions and indices in
/// place).
class GLANCE_API SceneAccel {
  public:
    /// threads: as Runtime::threads, for the BVH build (0: all cores).
    explicit SceneAccel(const Scene& scene, int threads = 0);
    ~SceneAccel();
    SceneAccel(SceneAccel&&) noexcept;
    SceneAccel& operator=(SceneAccel&&) = delete;
    const Scene& scene() const { return scene_; }
    struct Impl;
    const Impl& impl() const { return *impl_; }

  private:
    const Scene& scene_;
    std::unique_ptr<Impl> impl_;
};

/// Renders RGB, or RGBA with a transparent background (alpha = coverage). The overloads taking
/// RenderSettings validate them first.
GLANCE_API Image render(const SceneAccel& accel, const Environment& env, const ValidSettings& settings);
GLANCE_API Image render(const SceneAccel& accel, const Environment& env, const RenderSettings& settings);
GLANCE_API Image render(const Scene& scene, const Environment& env, const RenderSettings& settings);

/// The beauty and the layers of settings.film.layers, in that order (each Image has as many
/// channels as its layer's LayerInfo::channels).
struct RenderedLayers {
    Image beauty;
    std::vector<Image> layers;
};
GLANCE_API RenderedLayers render_layers(const SceneAccel& accel, const Environment& env, const ValidSettings& settings);

} // namespace glance
