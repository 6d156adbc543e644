// The passes of passes.h, in the order GlRenderer::render_pass draws them.
#include "gl/passes.h"

#include "gl/limits.h"

#include <epoxy/gl.h>

#include <algorithm>
#include <cmath>

namespace glance::gl_detail {

FrameBlock frame_block(const PassUniforms& u) {
    FrameBlock b{};
    b.view_projection = u.view_projection;
    b.light_matrix = u.light.matrix;
    b.camera_position = u.camera.origin;
    b.tan_half = u.camera.tan_half;
    b.camera_u = u.camera.u;
    b.aspect = u.camera.aspect;
    b.camera_v = u.camera.v;
    b.shadow_texel = u.light.texel;
    b.camera_w = u.camera.w;
    b.shadow_depth_scale = u.light.depth_scale;
    b.film = u.film;
    b.jitter = u.jitter;
    b.polarizer = u.polarizer;
    return b;
}

void set_pass_uniforms(const Program& p, const PassUniforms& u) {
    p.use();
    p.set("u_shading", u.shading);
    p.set("u_schlick", u.schlick);
    p.set("u_exact", u.exact);
    p.set("u_env", 0);
    p.set("u_shadow_map", 1);
}

void draw_spheres(const Program& p, const std::vector<Sphere>& spheres, GLuint empty_vao) {
    glBindVertexArray(empty_vao);
    for (std::size_t first = 0; first < spheres.size(); first += kSpheresPerDraw) {
        const std::size_t n = std::min<std::size_t>(kSpheresPerDraw, spheres.size() - first);
        std::vector<glm::vec4> data(n);
        for (std::size_t i = 0; i < n; ++i) data[i] = glm::vec4(spheres[first + i].center, spheres[first + i].radius);
        glUniform4fv(p.at("u_spheres[0]"), GLsizei(n), &data[0][0]);
        p.set("u_sphere_count", int(n));
        glDrawArrays(GL_TRIANGLES, 0, 3);
    }
}

void draw_shadow_map(const ShadowTarget& target, const ShadowPrograms& programs, const SceneObjects& scene,
                     const LightBox& light, const ShadingInputs& shading, GLuint empty_vao) {
    glBindFramebuffer(GL_FRAMEBUFFER, target.fbo.id);
    glViewport(0, 0, kShadowMapSize, kShadowMapSize);
    glDisable(GL_BLEND);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glClearDepth(1.0);
    glClear(GL_DEPTH_BUFFER_BIT);
    programs.mesh.use();
    programs.mesh.set("u_view_projection", light.matrix);
    for (const auto& m : scene.meshes) m->draw();
    programs.sphere.use();
    programs.sphere.set("u_shading", shading);
    programs.sphere.set("u_light_origin", light.origin);
    programs.sphere.set("u_light_u", light.u);
    programs.sphere.set("u_light_v", light.v);
    programs.sphere.set("u_map_size", glm::vec2(float(kShadowMapSize)));
    draw_spheres(programs.sphere, scene.spheres, empty_vao);
}

void draw_gbuffer(const Targets& t, const Programs& programs, const SceneObjects& scene, const PassUniforms& u,
                  GLuint empty_vao) {
    // Only the hit flag and the depth need clearing.
    glBindFramebuffer(GL_FRAMEBUFFER, t.gbuffer.id);
    glDisable(GL_BLEND);
    glEnable(GL_DEPTH_TEST);
    glDepthMask(GL_TRUE);
    glDepthFunc(GL_LESS);
    const GLfloat none[4] = {0.0f, 0.0f, 0.0f, 0.0f};
    glClearBufferfv(GL_COLOR, 0, none);
    glClearDepth(1.0);
    glClear(GL_DEPTH_BUFFER_BIT);
    const SceneObjects& sc = scene;
    if (!sc.meshes.empty()) {
        programs.mesh.use();
        programs.mesh.set("u_view_projection", u.view_projection);
        programs.mesh.set("u_base_texture", 4);
        for (const auto& m : sc.meshes) {
            const int material =
                m->material() >= 0 && std::size_t(m->material()) < sc.surfaces.materials.size() ? m->material() : -1;
            const SurfaceMaterial* file = material >= 0 ? &sc.surfaces.materials[std::size_t(material)] : nullptr;
            const int texture = file ? file->base_colour_texture : -1;
            const bool textured = texture >= 0 && std::size_t(texture) < sc.textures.size();
            programs.mesh.set("u_material", float(material + 1));
            programs.mesh.set("u_base_factor", file ? glm::vec4(file->base_colour, file->opacity) : glm::vec4(1.0f));
            programs.mesh.set("u_textured", textured ? 1 : 0);
            if (textured) {
                glActiveTexture(GL_TEXTURE4);
                glBindTexture(GL_TEXTURE_2D, sc.textures[std::size_t(texture)]->id);
                glActiveTexture(GL_TEXTURE0);
            }
            m->draw();
        }
    }
    if (!sc.spheres.empty()) {
        set_pass_uniforms(programs.sphere, u);
        draw_spheres(programs.sphere, sc.spheres, empty_vao);
    }
}

void draw_shading(const Targets& t, const std::vector<const Program*>& programs, const Program& background,
                  const SceneObjects& scene, const std::vector<ResolvedSurface>& surfaces, const PassUniforms& u,
                  const Film& film, bool transparent, int k, GLuint empty_vao) {
    // The surfaces where the depth is nearer than the far plane, then the background where it
    // is not. The depth test leaves
    // out whole blocks of pixels before any shading, which a branch in one pass would not:
    // llvmpipe runs both sides of a branch.
    glBindFramebuffer(GL_FRAMEBUFFER, t.sum_fbo.id);
    glDepthMask(GL_FALSE);
    if (k > 0) {
        glEnable(GL_BLEND);
        glBlendEquation(GL_FUNC_ADD);
        glBlendFunc(GL_ONE, GL_ONE);
    }
    glBindVertexArray(empty_vao);
    glActiveTexture(GL_TEXTURE5);
    glBindTexture(GL_TEXTURE_2D, t.base.id);
    glActiveTexture(GL_TEXTURE0);
    glDepthFunc(GL_GREATER);
    for (std::size_t i = 0; i < scene.drawn_materials.size(); ++i) {
        const int id = scene.drawn_materials[i];
        const ResolvedSurface* file = id > 0 ? &surfaces[std::size_t(id - 1)] : nullptr;
        const Program& pass = *programs[i];
        set_pass_uniforms(pass, u);
        pass.set("u_shading", file ? file->shading : u.shading);
        pass.set("u_gbuffer_normal", 2);
        pass.set("u_gbuffer_position", 3);
        pass.set("u_gbuffer_base", 5);
        pass.set("u_material", float(id));
        pass.set("u_transparent", transparent ? 1 : 0);
        const bool colours = scene.material_has_colours[std::size_t(id)] != 0;
        pass.set("u_surface_varies", file && file->varies(colours) ? 1 : 0);
        pass.set("u_surface_gltf", file && file->gltf ? 1 : 0);
        pass.set("u_keep_kd", file && file->keep_kd ? 1 : 0);
        pass.set("u_keep_ks", file && file->keep_ks ? 1 : 0);
        pass.set("u_keep_fresnel", file && file->keep_fresnel ? 1 : 0);
        pass.set("u_metallic", file ? file->metallic : 0.0f);
        pass.set("u_f0_dielectric", file ? file->f0_dielectric : glm::vec3(0.04f));
        pass.set("u_alpha_cutoff", file && file->alpha_cutoff ? *file->alpha_cutoff : -1.0f);
        pass.set("u_alpha_from_colour", file && file->alpha_from_colour ? 1 : 0);
        pass.set("u_opacity", file ? file->base_factor.w : 1.0f);
        glDrawArrays(GL_TRIANGLES, 0, 3);
    }
    set_pass_uniforms(background, u);
    background.set("u_background_colour", film.background.colour);
    glDepthFunc(GL_LEQUAL);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glDisable(GL_BLEND);
    glDepthMask(GL_TRUE);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

Image read_sum(const Targets& t, int passes, bool transparent) {
    const int width = t.width, height = t.height;
    std::vector<float> sum(std::size_t(width) * std::size_t(height) * 4);
    glBindFramebuffer(GL_FRAMEBUFFER, t.sum_fbo.id);
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_FLOAT, sum.data());
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    check_no_error("reading the render back");

    // The CPU's resolve: the mean, or with a transparent background the mean over the samples
    // that hit and alpha = coverage. GL's row 0 is the bottom: flipped.
    Image img(width, height, transparent ? 4 : 3);
    const float n = float(passes);
    for (int py = 0; py < height; ++py)
        for (int px = 0; px < width; ++px) {
            const float* in = &sum[(std::size_t(height - 1 - py) * std::size_t(width) + std::size_t(px)) * 4];
            float* out = img.at(px, py);
            const float coverage = in[3];
            const float inv = 1.0f / (transparent && coverage > 0.0f ? coverage : n);
            out[0] = in[0] * inv;
            out[1] = in[1] * inv;
            out[2] = in[2] * inv;
            if (transparent) out[3] = coverage / n;
        }
    return img;
}

void draw_present(const Program& present, const Targets& t, int passes, bool transparent, const WriteOptions& options,
                  int x, int y, int w, int h, GLuint empty_vao) {
    glViewport(x, y, w, h);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glDisable(GL_SCISSOR_TEST);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, t.sum.id);
    present.use();
    present.set("u_sum", 0);
    present.set("u_film", glm::vec2(float(t.width), float(t.height)));
    present.set("u_viewport", glm::vec4(float(x), float(y), float(w), float(h)));
    present.set("u_passes", float(passes));
    present.set("u_transparent", transparent ? 1 : 0);
    present.set("u_scale", std::exp2(options.exposure));
    present.set("u_tone_map", int(options.tone_map));
    glBindVertexArray(empty_vao);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
}

} // namespace glance::gl_detail
