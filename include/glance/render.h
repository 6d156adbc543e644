// glance/render.h — the Fresnel environment shading of Olano's note, traced with Embree.
//
// Per hit, with N the interpolated normal turned toward the viewer, V toward the viewer,
// R = 2(N·V)N − V the mirror direction and L toward the environment's light:
//   colour = (1 − F)·BlinnPhong(N, V, L) + F·Env(R)
//   BlinnPhong = kd ⊙ (E_ambient(N)/π + I_L max(N·L, 0)) + ks ⊙ I_L max(N·H, 0)^s   (N·L > 0 for ks)
// with I_L = E_light/π (the light's irradiance as the radiance a white Lambertian surface facing
// it would reflect) and E_ambient the irradiance of the map without the light's region, from nine
// spherical harmonics. F comes from the blend mode, with c = N·V.
#pragma once

#include "glance/env.h"
#include "glance/image.h"
#include "glance/scene.h"

#include <glm/vec3.hpp>

#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <string_view>

namespace glance {

enum class BlendMode { Constant, Exact, CookTorrance, Schlick, SchlickF90 };

struct Blend {
    BlendMode mode = BlendMode::Schlick;
    float constant = 0.0f; ///< for Constant
    float f90 = 1.0f;      ///< for SchlickF90: reflectance at 90°
};

/// Parses "constant:K", "exact", "cook-torrance", "schlick", "schlick:F90" (K, F90 in [0, 1]).
Blend parse_blend(std::string_view spec);

/// A complex index n + ik per RGB channel (650, 550, 450 nm), relative to the outside medium.
struct ConductorIndex {
    glm::vec3 eta{1.0f};
    glm::vec3 k{0.0f};
};

struct Material {
    glm::vec3 diffuse{0.30f, 0.05f, 0.035f};
    glm::vec3 specular{0.5f};
    float shininess = 80.0f;
    float ior = 1.5f;            ///< relative index eta = n_inside / n_outside
    std::optional<float> f0;     ///< when set, replaces ior (exact forms use ior_from_f0)
    /// When set, the surface is a conductor: exact uses the complex Fresnel per channel and
    /// Schlick uses each channel's F0; Cook–Torrance's form is for dielectrics only.
    std::optional<ConductorIndex> conductor;
};

/// Sets ior or conductor from a named material (glance/materials.h); throws for unknown names.
void apply_named_material(Material& material, std::string_view name);

/// The Fresnel blend factor F for c = N·V (per channel, so conductors can differ later).
glm::vec3 blend_factor(const Blend& blend, const Material& material, float cos_theta);

struct Background {
    enum class Kind { Environment, Colour, Transparent } kind = Kind::Environment;
    glm::vec3 colour{0.0f};
};

/// What each pixel holds: the shaded colour, or an arbitrary output variable for inspection.
enum class Aov {
    Shaded,
    Fresnel,      ///< F itself (per channel), 0 where rays miss
    SchlickError, ///< |Schlick − exact| for the material, 0 where rays miss
};

struct RenderSettings {
    int width = 800, height = 800;
    int spp = 4;  ///< stratified samples per pixel; 1 = the pixel centre
    Camera camera;
    Blend blend;
    Material material;
    bool shadows = false;
    Background background;
    Aov aov = Aov::Shaded;
    /// Trace the primary and shadow rays only: no shading, the image stays black (the floor).
    bool trace_only = false;
    int threads = 0; ///< 0: all cores
    ImageLimits limits; ///< the output size must fit these too
    /// Called (serialised) as tiles finish: (tiles done, tiles total).
    std::function<void(int, int)> progress;
    /// When set and it becomes true, the render stops early and throws glance::Error.
    const std::atomic<bool>* cancel = nullptr;
};

/// Throws glance::Error for settings out of range (size, spp, camera, material).
void validate(const RenderSettings& settings);

/// A scene prepared for tracing (its Embree BVH): build once, render many times. It refers to
/// the scene, which must outlive it.
class SceneAccel {
  public:
    explicit SceneAccel(const Scene& scene);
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

/// Renders RGB, or RGBA with a transparent background (alpha = coverage).
Image render(const SceneAccel& accel, const Environment& env, const RenderSettings& settings);
Image render(const Scene& scene, const Environment& env, const RenderSettings& settings);

/// Shading of one hit (exposed for tests): n unit normal, v unit vector toward the viewer.
glm::vec3 shade(const Environment& env, const RenderSettings& settings, glm::vec3 n, glm::vec3 v, float light_visible);

} // namespace glance
