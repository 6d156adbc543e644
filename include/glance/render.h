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

struct Material {
    glm::vec3 diffuse{0.30f, 0.05f, 0.035f};
    glm::vec3 specular{0.5f};
    float shininess = 80.0f;
    float ior = 1.5f;            ///< relative index eta = n_inside / n_outside
    std::optional<float> f0;     ///< when set, replaces ior (exact forms use ior_from_f0)
};

/// The Fresnel blend factor F for c = N·V (per channel, so conductors can differ later).
glm::vec3 blend_factor(const Blend& blend, const Material& material, float cos_theta);

struct Background {
    enum class Kind { Environment, Colour, Transparent } kind = Kind::Environment;
    glm::vec3 colour{0.0f};
};

struct RenderSettings {
    int width = 800, height = 800;
    int spp = 4;  ///< stratified samples per pixel; 1 = the pixel centre
    Camera camera;
    Blend blend;
    Material material;
    bool shadows = false;
    Background background;
    int threads = 0; ///< 0: all cores
    /// Called (serialised) as tiles finish: (tiles done, tiles total).
    std::function<void(int, int)> progress;
    /// When set and it becomes true, the render stops early and throws glance::Error.
    const std::atomic<bool>* cancel = nullptr;
};

/// Throws glance::Error for settings out of range (size, spp, camera, material).
void validate(const RenderSettings& settings);

/// Renders RGB, or RGBA with a transparent background (alpha = coverage).
Image render(const Scene& scene, const Environment& env, const RenderSettings& settings);

/// Shading of one hit (exposed for tests): n unit normal, v unit vector toward the viewer.
glm::vec3 shade(const Environment& env, const RenderSettings& settings, glm::vec3 n, glm::vec3 v, float light_visible);

} // namespace glance
