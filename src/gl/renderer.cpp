// glance::GlRenderer (glance/gl/gl.h, docs/GL.md): the OpenGL backend's passes in a context the
// caller owns. Each call checks everything and makes what it needs aside (scene.h, targets.h,
// programs.h), then commits and draws (passes.h). What each pass reads is the render plan the CPU
// renderer reads too (glance/render/plan.h: the camera, the shading inputs, the file materials, the
// output variable's forms, the polarizer, the sample pattern), with the map and the meshes as the
// CPU has them (Environment::image, Scene); the shaders are those of shaders/ and shaders/gl/.
#include "glance/gl/gl.h"

#include "glance/core/error.h"
#include "glance/render/plan.h"
#include "glance/render/surface.h"
#include "gl/allocation.h"
#include "gl/camera.h"
#include "gl/context.h"
#include "gl/limits.h"
#include "gl/objects.h"
#include "gl/passes.h"
#include "gl/programs.h"
#include "gl/scene.h"
#include "gl/targets.h"
#include "gl/uniform_blocks.h"

#include <epoxy/gl.h>
#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

namespace glance {

using namespace gl_detail;

struct GlRenderer::Impl {
    Programs programs;
    FrameUniformBuffer frame; ///< render.glsl's GlanceFrame, uploaded once per pass
    VertexArray empty_vao;

    // Each change below is made aside and swapped in only when every part of it succeeded
    // (docs/GL.md, "Failures"): the scene, the map's texture, the targets, the shadow map.
    SceneObjects scene;
    const Environment* env = nullptr;
    std::unique_ptr<Texture> env_texture;
    int max_texture = 0, max_film = 0;

    // The shadow map, valid for one light direction and scene; until shadows are first drawn, a
    // 1 × 1 depth texture stands in for it on its unit (the shaders without shadows never read it).
    Texture shadow_placeholder;
    std::unique_ptr<ShadowTarget> shadow;
    bool shadow_valid = false;
    glm::vec3 shadow_light{0.0f};

    // The targets (none before the first pass) and what their sum holds.
    std::unique_ptr<Targets> targets;
    int passes = 0;
    bool transparent = false;

    Impl() {
        GLint max_renderbuffer = 0, max_viewport[2] = {0, 0};
        glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_texture);
        glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_renderbuffer);
        glGetIntegerv(GL_MAX_VIEWPORT_DIMS, max_viewport);
        max_film = std::min({max_texture, max_renderbuffer, max_viewport[0], max_viewport[1]});
        glActiveTexture(GL_TEXTURE1);
        define_texture(shadow_placeholder.id, 1, 1, GL_DEPTH_COMPONENT32F, GL_DEPTH_COMPONENT, GL_FLOAT, nullptr);
    }
};

GlRenderer::GlRenderer(const Scene& scene, const Environment& env) : impl_(std::make_unique<Impl>()) {
    set_scene(scene);
    set_environment(env);
}

GlRenderer::~GlRenderer() = default;

void GlRenderer::set_scene(const Scene& scene) {
    Impl& r = *impl_;
    // Made aside and checked (upload_scene), then swapped in: a refused scene leaves the scene
    // drawn and the sum as they were.
    SceneObjects next = upload_scene(scene, r.max_texture);
    r.scene = std::move(next); // the commit: nothing below can fail
    r.shadow_valid = false;
    r.passes = 0;
}

void GlRenderer::set_environment(const Environment& env, bool upload_map) {
    Impl& r = *impl_;
    // The new map's texture is made aside: a refused map leaves the one drawn as it was.
    if (upload_map || !r.env_texture) r.env_texture = gl_detail::upload_map(env.image(), r.max_texture);
    r.env = &env;
    r.passes = 0;
}

void GlRenderer::render_pass(const ValidSettings& valid, int k) {
    Impl& r = *impl_;
    const RenderSettings& s = valid.get();
    const Film& film = s.film;
    // Everything that can fail comes first: the checks, the shading inputs, the programs, the
    // targets and the shadow map (made aside). Until the commit below, the renderer, its sum and
    // what present() shows are as they were.
    if (k < 0 || k >= film.spp) throw Error("spp", "pass " + std::to_string(k) + " is not one of the film's samples");
    if (k != 0 && k != r.passes) throw Error("spp", "passes are added in order, from pass 0");
    const bool resize = !r.targets || r.targets->width != film.width || r.targets->height != film.height;
    if (resize && k != 0) throw Error("spp", "a new film size starts at pass 0");
    if (film.width > r.max_film || film.height > r.max_film)
        throw Error("size", "wider or taller than this OpenGL's " + std::to_string(r.max_film) + " pixels");
    const RenderPlan plan = plan_render(valid, *r.env, r.scene.surfaces, r.scene.bounds);
    const ShadingInputs& shading = plan.look;
    const std::vector<ResolvedSurface>& surfaces = plan.surfaces;
    const LightBox light = light_box(shading.light_direction, r.scene.bounds);
    const bool transparent = film.background.kind == Background::Kind::Transparent;

    const Program& background_program = r.programs.backgrounds.get(background_defines(s.look, film));
    // One full-screen pass per material drawn (0: the look's), each shading only its own pixels,
    // with its resolved inputs and its own compile-time Fresnel form.
    std::vector<const Program*> shade_programs;
    for (const int id : r.scene.drawn_materials) {
        const ShadingInputs& inputs = id > 0 ? surfaces[std::size_t(id - 1)].shading : shading;
        shade_programs.push_back(&r.programs.shades.get(surface_defines(inputs, s.look)));
    }
    const bool draw_shadow_map =
        s.look.shadows && k == 0 && !(r.shadow_valid && r.shadow_light == shading.light_direction);
    std::unique_ptr<ShadowPrograms> shadow_programs =
        s.look.shadows && !r.programs.shadow ? std::make_unique<ShadowPrograms>() : nullptr;
    std::unique_ptr<ShadowTarget> shadow = s.look.shadows && !r.shadow ? make_shadow_target() : nullptr;
    std::unique_ptr<Targets> targets = resize ? make_targets(film.width, film.height) : nullptr;

    // The commit: from here on nothing depends on the input. A GL error while drawing (only a
    // driver's failure: every allocation was checked above) leaves the sum empty.
    if (shadow_programs) r.programs.shadow = std::move(shadow_programs);
    if (shadow) r.shadow = std::move(shadow);
    if (targets) {
        r.targets = std::move(targets);
        r.passes = 0;
    }
    r.transparent = transparent;
    clear_errors();
    // What every surface stage reads for this pass, the shadow map's sphere stage included.
    const glm::vec2 jitter = shared_pattern(film.spp)[std::size_t(k)];
    const PassUniforms u{shading,
                         plan.aov.schlick,
                         plan.aov.exact,
                         plan.camera,
                         glm::vec2(float(film.width), float(film.height)),
                         jitter,
                         view_projection(plan.camera, r.scene.bounds, jitter),
                         light,
                         glm::vec2(plan.polarizer.cos_t, plan.polarizer.sin_t)};
    r.frame.upload(frame_block(u));
    if (draw_shadow_map) {
        gl_detail::draw_shadow_map(*r.shadow, *r.programs.shadow, r.scene, light, shading, r.empty_vao.id);
        r.shadow_valid = true;
        r.shadow_light = shading.light_direction;
    }
    const Targets& t = *r.targets;

    glActiveTexture(GL_TEXTURE3);
    glBindTexture(GL_TEXTURE_2D, t.position.id);
    glActiveTexture(GL_TEXTURE2);
    glBindTexture(GL_TEXTURE_2D, t.normal.id);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, r.shadow ? r.shadow->map.id : r.shadow_placeholder.id);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, r.env_texture->id);
    glViewport(0, 0, film.width, film.height);
    draw_gbuffer(t, r.programs, r.scene, u, r.empty_vao.id);
    draw_shading(t, shade_programs, background_program, r.scene, surfaces, u, film, transparent, k, r.empty_vao.id);
    if (const GLenum e = glGetError(); e != GL_NO_ERROR) {
        r.passes = 0;
        r.shadow_valid = false;
        throw Error("OpenGL: error " + hex(e) + (e == GL_OUT_OF_MEMORY ? " (not enough memory)" : "") +
                    " during the render; the sum is discarded");
    }
    r.passes = k + 1;
}

int GlRenderer::passes() const { return impl_->passes; }

Image GlRenderer::resolve() const {
    const Impl& r = *impl_;
    if (r.passes == 0) throw Error("OpenGL: nothing rendered yet");
    return read_sum(*r.targets, r.passes, r.transparent);
}

void GlRenderer::present(const WriteOptions& options, int x, int y, int w, int h) const {
    const Impl& r = *impl_;
    if (r.passes == 0 || w <= 0 || h <= 0) return;
    draw_present(r.programs.present, *r.targets, r.passes, r.transparent, options, x, y, w, h, r.empty_vao.id);
}

std::string GlRenderer::renderer_name() const { return gl_detail::renderer_name(); }

} // namespace glance
