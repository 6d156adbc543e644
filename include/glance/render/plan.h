// glance/render/plan.h — a render resolved once: from validated settings, a map and a scene's materials,
// everything a backend reads and nothing it would compute again. The CPU renderer makes one per
// render and reads it per tile; the OpenGL backend (glance/gl/gl.h), and through it the viewer and
// the Python module's backend='gl', one per pass. docs/ARCHITECTURE.md draws where it sits.
//
// What is resolved here and nowhere else: the look's Fresnel surface (an Interface, once, in
// ValidSettings) and its parameters; the output variable's two forms; the polarizer's cos and sin;
// the pinhole camera; the file materials against the look (glance/render/surface.h); the sample pattern.
#pragma once

#include "glance/env/env.h"
#include "glance/core/export.h"
#include "glance/render/render.h"
#include "glance/scene/scene.h"
#include "glance/render/shading.h"
#include "glance/render/surface.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <cstdint>
#include <optional>
#include <vector>

namespace glance {

/// The pinhole camera both backends see through: the frame of a validated camera (computed in
/// double, then float), its vertical half-angle's tangent and the film's aspect ratio. A sample
/// at (x, y) in pixels, y down, looks along normalize(sx u + sy v − w) with
/// sx = (2x/width − 1) tan_half aspect, sy = (1 − 2y/height) tan_half.
struct PinholeCamera {
    glm::vec3 origin{0.0f};
    glm::vec3 u{1.0f, 0.0f, 0.0f}, v{0.0f, 1.0f, 0.0f}, w{0.0f, 0.0f, 1.0f}; ///< right, up, back
    float tan_half = 1.0f, aspect = 1.0f;
    int width = 1, height = 1;
};
GLANCE_API PinholeCamera pinhole_camera(const Camera& camera, int width, int height);

/// The ideal linear polarizer of Look::polarizer_deg: its angle's cosine and sine (in double,
/// then float). Off, it passes everything; on, unpolarized light passes at ½ (shading.h).
struct Polarizer {
    bool on = false;
    float cos_t = 1.0f, sin_t = 0.0f;
};
GLANCE_API Polarizer polarizer_of(const std::optional<float>& degrees);

/// What an output variable other than the shaded colour reads: Aov::Fresnel the surface's own F;
/// Aov::SchlickError |Schlick − exact| on the look's surface.
struct AovForms {
    Aov aov = Aov::Shaded;
    FresnelParams schlick, exact;
};

/// Where in a pixel each of its samples lies (Film::spp of them): the centre for one, a jittered
/// grid for a square count, otherwise n-rooks. The CPU renderer seeds the pattern per pixel; the
/// OpenGL backend draws one pass per sample and so takes one pattern for every pixel.
GLANCE_API std::uint32_t pcg_hash(std::uint32_t v);
GLANCE_API std::uint32_t pixel_seed(int px, int py);
/// The n-rooks rows' permutation of [0, perm.size()), a Fisher–Yates shuffle by pcg_hash(seed + k).
GLANCE_API void shuffle_rows(std::uint32_t seed, std::vector<int>& perm);
/// Sample k of n in [0, 1)², jittered by pcg_hash(seed ^ ...), its n-rooks row perm[k].
GLANCE_API glm::vec2 stratified(int k, int n, std::uint32_t seed, const std::vector<int>& perm);
/// The one pattern of every pixel (the OpenGL backend's passes): n offsets in [0, 1)².
GLANCE_API std::vector<glm::vec2> shared_pattern(int n);

struct RenderPlan {
    PinholeCamera camera;
    ShadingInputs look;                    ///< the look under the map (spheres, meshes without a file material)
    std::vector<ResolvedSurface> surfaces; ///< the file's materials against the look (Scene::materials' order)
    AovForms aov;
    Polarizer polarizer;
    /// The background's share that reaches the film: ½ through the polarizer, else 1.
    float background_pass = 1.0f;
};

/// The plan of a render: the camera checked against the scene's bounds (check_camera_placement),
/// the look resolved under env, the scene's materials against the look. materials is read for
/// its materials and textures (the plan's surfaces point into its textures: keep it alive).
GLANCE_API RenderPlan plan_render(const ValidSettings& settings, const Environment& env, const Scene& materials,
                                  const Bounds& bounds);

} // namespace glance
