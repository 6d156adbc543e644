// A model file's materials as the note's two layers (docs/MATERIALS.md, "From the file to the
// note's two layers"):
//   OBJ   kd = Kd ⊙ map_Kd, ks = Ks, s = Ns, a dielectric of index Ni.
//   glTF  base = baseColorFactor ⊙ baseColorTexture ⊙ COLOR_0; kd = base (1 − metallic);
//         F0 = mix(((ior − 1)/(ior + 1))², base, metallic), shaded with Schlick's form when
//         metallic > 0 (the render's own form otherwise); α = roughness², s = 2/α² − 2;
//         ks = min(1, F0 (s + 8)/8), the peak of the normalised Blinn-Phong lobe (Akenine-Möller
//         et al., Real-Time Rendering, 4th ed., §9.8).
//   Both  opacity (d; base alpha) multiplies coverage only: glance traces no refraction.
#include "glance/render/surface.h"

#include "glance/core/error.h"
#include "glance/fresnel/fresnel.h"

#include <fmt/core.h>
#include <glm/common.hpp>
#include <glm/exponential.hpp>

#include <algorithm>
#include <cmath>

namespace glance {

namespace {

// The Blinn-Phong exponent of a glTF roughness: α = roughness², s = 2/α² − 2 (Walter et al.
// 2007's Beckmann ↔ Phong correspondence, as Filament's documentation states it), α ≥ 1e-3.
float shininess_of_roughness(float roughness) {
    const float alpha = std::max(roughness * roughness, 1e-3f);
    return std::min(2.0f / (alpha * alpha) - 2.0f, 1e6f);
}

glm::vec3 specular_of(glm::vec3 f0, float shininess) { return glm::min(f0 * ((shininess + 8.0f) / 8.0f), glm::vec3(1.0f)); }

// A glTF metal's (or an ior-0 surface's) Fresnel: Schlick's form on a per-channel F0.
FresnelParams schlick_on(glm::vec3 f0) {
    FresnelParams p;
    p.model = FresnelModel::Schlick;
    p.surface.conductor = true; // per channel, F0 as given (fresnel_model.h's Schlick case)
    p.surface.f0 = glm::clamp(f0, glm::vec3(0.0f), glm::vec3(1.0f));
    p.param = glm::vec3(1.0f); // F90
    return p;
}

float wrap(float t, SurfaceTexture::Wrap mode) {
    switch (mode) {
    case SurfaceTexture::Wrap::Repeat: return t - std::floor(t);
    case SurfaceTexture::Wrap::ClampToEdge: return std::clamp(t, 0.0f, 1.0f);
    case SurfaceTexture::Wrap::MirroredRepeat: {
        const float m = t - 2.0f * std::floor(0.5f * t); // [0, 2)
        return m <= 1.0f ? m : 2.0f - m;
    }
    }
    return 0.0f;
}

int texel_index(float x, int size, SurfaceTexture::Wrap mode) {
    // Integer wrap of a texel index (the bilinear footprint's neighbours).
    const int i = int(std::floor(x));
    if (mode == SurfaceTexture::Wrap::Repeat) return ((i % size) + size) % size;
    if (mode == SurfaceTexture::Wrap::MirroredRepeat) {
        const int period = 2 * size, m = ((i % period) + period) % period;
        return m < size ? m : period - 1 - m;
    }
    return std::clamp(i, 0, size - 1);
}

} // namespace

glm::vec4 sample(const SurfaceTexture& t, glm::vec2 uv) {
    if (t.width <= 0 || t.height <= 0 || t.texels.size() != std::size_t(t.width) * std::size_t(t.height)) return glm::vec4(1.0f);
    if (!(std::isfinite(uv.x) && std::isfinite(uv.y))) uv = glm::vec2(0.0f);
    const auto at = [&](int x, int y) { return t.texels[std::size_t(y) * std::size_t(t.width) + std::size_t(x)]; };
    // Texel (i, j) covers [i, i + 1) × [j, j + 1) in texel units: u·W, v·H (v = 0 the top row).
    const float u = wrap(uv.x, t.wrap_s) * float(t.width), v = wrap(uv.y, t.wrap_t) * float(t.height);
    if (t.nearest) return at(texel_index(std::min(u, float(t.width) - 0.5f), t.width, t.wrap_s),
                             texel_index(std::min(v, float(t.height) - 0.5f), t.height, t.wrap_t));
    const float x = u - 0.5f, y = v - 0.5f;
    const float fx = x - std::floor(x), fy = y - std::floor(y);
    const int x0 = texel_index(x, t.width, t.wrap_s), x1 = texel_index(x + 1.0f, t.width, t.wrap_s);
    const int y0 = texel_index(y, t.height, t.wrap_t), y1 = texel_index(y + 1.0f, t.height, t.wrap_t);
    return glm::mix(glm::mix(at(x0, y0), at(x1, y0), fx), glm::mix(at(x0, y1), at(x1, y1), fx), fy);
}

std::vector<ResolvedSurface> resolve_surfaces(const Scene& scene, const Look& look, const ShadingInputs& base) {
    std::vector<ResolvedSurface> out;
    out.reserve(scene.materials.size());
    const LookOverrides& keep = look.overrides;
    for (const SurfaceMaterial& m : scene.materials) {
        const auto fail = [&](const std::string& why) {
            return Error(fmt::format("material '{}': {}", printable(m.name), why));
        };
        ResolvedSurface r;
        r.shading = base; // the environment's parts, and the look's where it overrides
        r.gltf = m.gltf;
        r.base_factor = glm::vec4(m.base_colour, m.opacity);
        r.alpha_cutoff = m.alpha_cutoff;
        r.alpha_from_colour = m.alpha_from_colour;
        r.metallic = m.gltf ? std::clamp(m.metallic, 0.0f, 1.0f) : 0.0f;
        r.keep_kd = keep.diffuse, r.keep_ks = keep.specular, r.keep_fresnel = keep.surface;
        if (m.base_colour_texture >= 0 && std::size_t(m.base_colour_texture) < scene.textures.size())
            r.texture = &scene.textures[std::size_t(m.base_colour_texture)];
        const bool ior_zero = m.ior && *m.ior == 0.0f; // KHR_materials_ior: F0 = 1
        if (m.ior && !ior_zero && !(*m.ior >= fresnel::kMinEta && *m.ior <= fresnel::kMaxEta))
            throw fail(fmt::format("ior {:g} is outside [{:g}, {:g}]", *m.ior, fresnel::kMinEta, fresnel::kMaxEta));
        // An OBJ material without an index takes the look's, or 1.5 where the look is no index.
        const auto* look_index = std::get_if<DielectricIndex>(&look.material.surface);
        const float ior = m.ior.value_or(m.gltf || !look_index ? 1.5f : look_index->eta);
        r.f0_dielectric = glm::vec3(ior_zero ? 1.0f : float(fresnel::f0_from_ior(double(ior))));
        if (keep.surface) { // --ior, --f0 or --material: the look's surface, and no metal of the file's
            r.metallic = 0.0f;
            r.f0_dielectric = base.fresnel.surface.f0; // the look's interface, resolved once
        }
        if (!keep.surface) {
            if (ior_zero || r.metallic > 0.0f) {
                r.shading.fresnel = schlick_on(r.f0_dielectric); // per hit again when the base varies
            } else if (m.ior || m.gltf) {
                // The render's own form at the file's index (its parameter, checked for this surface).
                r.shading.fresnel = resolve_fresnel(look.fresnel, dielectric_interface(ior));
            }
            if (look.polarizer_deg && !model_info(r.shading.fresnel.model).polarized)
                throw fail("is metallic (Schlick's form on its base colour), which has no s/p split for the polarizing "
                           "filter; give the surface as a named material or an ior");
        }
        if (!keep.shininess) r.shading.shininess = m.gltf ? shininess_of_roughness(m.roughness) : m.shininess.value_or(base.shininess);
        // kd, ks and F0 from the base colour factor alone; varying surfaces redo this per hit.
        float opacity = 1.0f;
        shade_inputs_at(r, r.base_factor, r.shading, opacity);
        if (!keep.specular && !m.gltf) r.shading.ks = m.specular.value_or(base.ks);
        out.push_back(r);
    }
    return out;
}

void shade_inputs_at(const ResolvedSurface& s, glm::vec4 base, ShadingInputs& out, float& opacity) {
    opacity = s.coverage(s.alpha_from_colour ? base.w : s.base_factor.w);
    const glm::vec3 colour = glm::clamp(glm::vec3(base), glm::vec3(0.0f), glm::vec3(1.0f));
    if (!s.keep_kd) out.kd = s.gltf ? colour * (1.0f - s.metallic) : colour;
    if (!s.gltf) return; // OBJ: ks and the Fresnel surface do not depend on the colour
    const glm::vec3 f0 = glm::mix(s.f0_dielectric, colour, s.metallic);
    if (!s.keep_fresnel && s.metallic > 0.0f) out.fresnel = schlick_on(f0);
    if (!s.keep_ks) out.ks = specular_of(f0, out.shininess);
}

} // namespace glance
