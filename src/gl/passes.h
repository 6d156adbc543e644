// Internal to glance_gl: the backend's passes (docs/GL.md, "Passes"), drawn once everything
// they need was made and checked: the shadow map, the G-buffer, the shading of each material,
// the background, and the presentation; and the sum read back. Each changes GL state (programs,
// bindings, blending, depth) and leaves framebuffer 0 bound.
#pragma once

#include "glance/image/image.h"
#include "glance/render/render.h"
#include "glance/render/surface.h"
#include "gl/camera.h"
#include "gl/programs.h"
#include "gl/scene.h"
#include "gl/targets.h"
#include "gl/uniform_blocks.h"

#include <vector>

namespace glance::gl_detail {

/// What every surface stage reads (render.glsl's uniforms), for one sample pass.
struct PassUniforms {
    ShadingInputs shading;        ///< the look's (a file material's pass replaces it)
    FresnelParams schlick, exact; ///< Aov::SchlickError's two forms
    PinholeCamera camera;
    glm::vec2 film, jitter;
    glm::mat4 view_projection;
    LightBox light;
    glm::vec2 polarizer;          ///< cos, sin of the polarizer's angle (0 without one)
};

/// u's members that render.glsl's uniform block GlanceFrame holds, laid out as std140 has them.
FrameBlock frame_block(const PassUniforms& u);

/// Makes p current and uploads u's members outside the block (the shading inputs, the output
/// variable's two forms) and the texture units of u_env and u_shadow_map. The block is uploaded
/// once per pass (FrameUniformBuffer::upload of frame_block(u)), before the first draw.
void set_pass_uniforms(const Program& p, const PassUniforms& u);

/// The spheres in batches of kSpheresPerDraw, the program current.
void draw_spheres(const Program& p, const std::vector<Sphere>& spheres, GLuint empty_vao);

/// The shadow map of the scene toward the light, into target (the frame block uploaded, with
/// light's box).
void draw_shadow_map(const ShadowTarget& target, const ShadowPrograms& programs, const SceneObjects& scene,
                     const LightBox& light, const ShadingInputs& shading, GLuint empty_vao);

/// 1. The G-buffer: surfaces nearest first by depth, each writing its normal (and the hit flag),
///    position and base colour.
void draw_gbuffer(const Targets& t, const Programs& programs, const SceneObjects& scene, const PassUniforms& u,
                  GLuint empty_vao);

/// 2. Shading, written into the sum (pass 0) or added to it (k > 0): one pass per material drawn
///    (scene.drawn_materials; 0 the look's), with programs[i] and surfaces[id - 1]'s inputs.
/// 3. The background where no surface was drawn.
void draw_shading(const Targets& t, const std::vector<const Program*>& programs, const Program& background,
                  const SceneObjects& scene, const std::vector<ResolvedSurface>& surfaces, const PassUniforms& u,
                  const Film& film, bool transparent, int k, GLuint empty_vao);

/// The sum of passes samples read back and resolved as render() resolves them: the mean, or with
/// a transparent background the mean over the samples that hit and alpha = coverage.
Image read_sum(const Targets& t, int passes, bool transparent);

/// The sum as write_image() encodes a PNG, into the viewport (x, y, w, h) of the bound framebuffer.
void draw_present(const Program& present, const Targets& t, int passes, bool transparent, const WriteOptions& options,
                  int x, int y, int w, int h, GLuint empty_vao);

} // namespace glance::gl_detail
