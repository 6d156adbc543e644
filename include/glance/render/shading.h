// glance/render/shading.h — the one shading definition of glance: Olano's Fresnel environment blend at a
// surface point. Pure: plain inputs resolved once per render, no allocation, no callbacks, no
// optional values, written so that a GLSL translation can mirror it line for line (with the
// forms of fresnel.h and the dispatch of fresnel_model.h, the only other code it calls) and every
// backend computes the same colour: the CPU renderer, and shaders/shading.glsl for the OpenGL
// backend, the viewer and your own GLSL (the Python module calls the CPU renderer).
//
// With n the unit normal turned toward the viewer, v the unit vector toward the viewer,
// c = clamp(n·v, 0, 1), r = 2c n − v the mirror direction and l toward the environment's light:
//   colour = (1 − F) ⊙ BlinnPhong(n, v, l) + F ⊙ Env(r)
//   BlinnPhong = kd ⊙ (E_ambient(n)/π + I_L max(n·l, 0)) + ks ⊙ I_L max(n·h, 0)^s   (ks only for n·l > 0)
// with h = normalize(l + v), I_L = E_light · visibility / π (the light's irradiance as the
// radiance a white Lambertian surface facing it reflects), E_ambient the irradiance of the map
// without the light's region from nine spherical harmonics, and F = reflectance(fresnel, c).
//
// Seen through an ideal linear polarizer (shade_polarized, docs/FRESNEL.md "The polarizing
// filter"), the unpolarized Blinn-Phong layer passes at ½ and the mirror layer, polarized by the
// reflection, as ½ (R_s cos²α + R_p sin²α) ⊙ Env(r), α the angle between the filter's axis and s.
#pragma once

#include "glance/core/angles.h"
#include "glance/core/export.h"
#include "glance/fresnel/fresnel_model.h"
#include "glance/env/sh.h"

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <array>
#include <cmath>

namespace glance {

/// The share of unpolarized light an ideal linear polarizer passes (Malus's law averaged over
/// the angle): the Blinn-Phong layer's and the background's.
inline constexpr float kUnpolarizedPass = 0.5f;

/// Everything shade() reads, resolved once per render (resolve_shading in glance/render/render.h).
struct ShadingInputs {
    glm::vec3 kd{0.0f}, ks{0.0f}; ///< Blinn-Phong diffuse and specular colours
    float shininess = 0.0f;       ///< Blinn-Phong exponent s
    FresnelParams fresnel;        ///< the blend factor's model, surface and parameter per channel
    glm::vec3 light_direction{0.0f, 1.0f, 0.0f}; ///< unit, toward the light
    glm::vec3 light_irradiance{0.0f};            ///< E_light, RGB, at normal incidence
    std::array<glm::vec3, 9> ambient_sh{};       ///< radiance SH without the light, map space
    float map_cos = 1.0f, map_sin = 0.0f;        ///< world → map turn about +Y: cos(−a), sin(−a)
};

/// The clamped cosine c = clamp(n·v, 0, 1) that F and the mirror direction use.
inline float view_cosine(glm::vec3 n, glm::vec3 v) { return std::clamp(glm::dot(n, v), 0.0f, 1.0f); }

/// The mirror direction r = 2c n − v, along which Env(r) is looked up.
inline glm::vec3 mirror_direction(glm::vec3 n, glm::vec3 v) { return 2.0f * view_cosine(n, v) * n - v; }

/// Blinn-Phong lit by the environment's light and its ambient SH (Blinn 1977, "Models of Light
/// Reflection for Computer Synthesized Pictures"; the note's diffuse + specular layer).
inline glm::vec3 blinn_phong(const ShadingInputs& in, glm::vec3 n, glm::vec3 v, float light_visibility) {
    if (in.kd == glm::vec3(0.0f) && in.ks == glm::vec3(0.0f)) return glm::vec3(0.0f);
    const glm::vec3 l = in.light_direction;
    const glm::vec3 i_l = in.light_irradiance * (light_visibility / kPi);
    const float nl = glm::dot(n, l);
    const glm::vec3 ambient = sh_irradiance(in.ambient_sh, rotate_y(n, in.map_cos, in.map_sin));
    glm::vec3 colour = in.kd * (ambient / kPi + i_l * std::max(nl, 0.0f));
    if (nl > 0.0f) {
        const glm::vec3 h = glm::normalize(l + v);
        // pow(x, 0) is 1 for every x here; GLSL leaves pow(0, 0) undefined, so s = 0 is explicit.
        const float lobe = in.shininess == 0.0f ? 1.0f : std::pow(std::max(glm::dot(n, h), 0.0f), in.shininess);
        colour += in.ks * i_l * lobe;
    }
    return colour;
}

/// The note's two layers at a surface point, each with its weight: shade() is their sum.
struct ShadedLayers {
    glm::vec3 blinn_phong; ///< (1 − F) ⊙ BlinnPhong
    glm::vec3 mirror;      ///< F ⊙ Env(r)
};

/// The layers at a surface point: n unit normal toward the viewer, v unit vector toward the
/// viewer, env_radiance_at_r = Env(mirror_direction(n, v)), light_visibility in [0, 1].
inline ShadedLayers shade_layers(const ShadingInputs& in, glm::vec3 n, glm::vec3 v, glm::vec3 env_radiance_at_r,
                                 float light_visibility) {
    const glm::vec3 f = reflectance(in.fresnel, view_cosine(n, v));
    return {(glm::vec3(1.0f) - f) * blinn_phong(in, n, v, light_visibility), f * env_radiance_at_r};
}

/// The colour at a surface point (arguments as shade_layers).
inline glm::vec3 shade(const ShadingInputs& in, glm::vec3 n, glm::vec3 v, glm::vec3 env_radiance_at_r, float light_visibility) {
    const ShadedLayers l = shade_layers(in, n, v, env_radiance_at_r, light_visibility);
    return l.blinn_phong + l.mirror;
}

/// The transmission axis, for one camera ray, of an ideal linear polarizer in front of the lens
/// turned by an angle θ (cos_t, sin_t) from the image's horizontal axis, counter-clockwise as the
/// viewer sees the image. right, up: the camera's basis; v: unit, toward the viewer. With r' the
/// camera's right projected onto the plane perpendicular to v and u' the unit vector of that
/// plane perpendicular to r' on up's side, the axis is cos θ r' + sin θ u' (so θ and θ + 90° are
/// complementary filters).
inline glm::vec3 polarizer_axis(glm::vec3 right, glm::vec3 up, glm::vec3 v, float cos_t, float sin_t) {
    const glm::vec3 r = glm::normalize(right - glm::dot(right, v) * v);
    glm::vec3 u = glm::cross(v, r);
    if (glm::dot(u, up) < 0.0f) u = -u;
    return cos_t * r + sin_t * u;
}

/// shade_layers() seen through the polarizer whose axis polarizer_axis() gave for this ray. The
/// reflected light's E field is split along s = normalize(n × v), perpendicular to the plane of
/// incidence, and p (Fresnel's R_s, R_p: in.fresnel must be a model with an s/p split); the
/// filter passes the s part by cos²α and the p part by sin²α, cos α = axis·s (Malus's law, Born &
/// Wolf, Principles of Optics, §1.5.2, for each of the two incoherent parts), and any
/// unpolarized light by ½. At normal incidence R_s = R_p and α does not matter.
inline ShadedLayers shade_layers_polarized(const ShadingInputs& in, glm::vec3 n, glm::vec3 v, glm::vec3 env_radiance_at_r,
                                           float light_visibility, glm::vec3 axis) {
    const fresnel::Polarized<glm::vec3> r = reflectance_sp(in.fresnel, view_cosine(n, v));
    const glm::vec3 s = glm::cross(n, v);
    const float len = glm::length(s);
    const float cos_a = len > 0.0f ? glm::dot(axis, s) / len : 1.0f;
    const float cos2 = std::min(cos_a * cos_a, 1.0f), sin2 = 1.0f - cos2;
    const glm::vec3 f = 0.5f * (r.s + r.p);
    return {kUnpolarizedPass * (glm::vec3(1.0f) - f) * blinn_phong(in, n, v, light_visibility),
            kUnpolarizedPass * (r.s * cos2 + r.p * sin2) * env_radiance_at_r};
}

/// The colour seen through the polarizer (arguments as shade_layers_polarized).
inline glm::vec3 shade_polarized(const ShadingInputs& in, glm::vec3 n, glm::vec3 v, glm::vec3 env_radiance_at_r,
                                 float light_visibility, glm::vec3 axis) {
    const ShadedLayers l = shade_layers_polarized(in, n, v, env_radiance_at_r, light_visibility, axis);
    return l.blinn_phong + l.mirror;
}

} // namespace glance
