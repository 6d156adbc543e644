// glance/render/surface.h — a model file's materials (glance/scene/scene.h SurfaceMaterial) as the note's two
// layers, by the table of docs/MATERIALS.md (src/render/surface.cpp), resolved once per render;
// per hit only what a texture or the vertex colours change is computed again. Both backends use
// it: the CPU per sample, the OpenGL backend per pixel (shaders/gl/render.glsl surface_inputs, the
// GLSL of shade_inputs_at).
#pragma once

#include "glance/core/export.h"
#include "glance/render/render.h"

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include <vector>

namespace glance {

/// One file material, resolved against the render's look and environment.
struct ResolvedSurface {
    ShadingInputs shading;         ///< complete where nothing varies per hit
    const SurfaceTexture* texture = nullptr; ///< the base colour texture, or none
    glm::vec4 base_factor{1.0f};   ///< RGB colour factor and opacity (Kd, d; baseColorFactor)
    bool gltf = false;
    float metallic = 0.0f;
    glm::vec3 f0_dielectric{0.04f}; ///< ((ior − 1)/(ior + 1))², for a glTF metal's mix
    std::optional<float> alpha_cutoff;
    bool alpha_from_colour = false; ///< SurfaceMaterial::alpha_from_colour
    /// Which of the look's fields replace the file's (Look::overrides).
    bool keep_kd = false, keep_ks = false, keep_fresnel = false;
    /// Whether the base colour changes per hit (a texture or vertex colours): only then are kd,
    /// ks and the Fresnel F0 made again at each hit.
    bool varies(bool vertex_colours) const { return texture != nullptr || vertex_colours; }
    /// The coverage of a hit whose base alpha is alpha: glTF MASK's cut (1 at or above the
    /// cutoff, else 0; §3.9.4), or alpha itself.
    float coverage(float alpha) const { return alpha_cutoff ? (alpha >= *alpha_cutoff ? 1.0f : 0.0f) : alpha; }
};

/// Every material of the scene (index = Scene::materials' index). Throws glance::Error naming the
/// material for values the look's checks refuse, or for the polarizer on a metallic material.
GLANCE_API std::vector<ResolvedSurface> resolve_surfaces(const Scene& scene, const Look& look, const ShadingInputs& base);

/// The texture's colour at uv (bilinear, or nearest when the sampler says so; its wrap modes).
GLANCE_API glm::vec4 sample(const SurfaceTexture& texture, glm::vec2 uv);

/// The shading inputs at one hit of a varying surface: base = factor × texel × vertex colour.
/// opacity receives the base alpha (after the MASK cutoff).
GLANCE_API void shade_inputs_at(const ResolvedSurface& s, glm::vec4 base, ShadingInputs& out, float& opacity);

} // namespace glance
