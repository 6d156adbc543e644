// The render targets of targets.h.
#include "gl/targets.h"

#include "glance/core/error.h"
#include "gl/allocation.h"
#include "gl/limits.h"

#include <string>

namespace glance::gl_detail {

namespace {

constexpr std::uint64_t kTargetBytesPerPixel = 3 * 16 + 4 + 16; // three RGBA32F, DEPTH32F, the RGBA32F sum

} // namespace

std::unique_ptr<Targets> make_targets(int w, int h) {
    const std::string what = "the render targets for " + std::to_string(w) + "x" + std::to_string(h);
    const std::uint64_t bytes = std::uint64_t(w) * std::uint64_t(h) * kTargetBytesPerPixel;
    clear_errors();
    auto t = std::make_unique<Targets>();
    glActiveTexture(GL_TEXTURE2);
    const struct {
        GLuint id;
        GLenum internal, format;
    } layers[] = {{t->normal.id, GL_RGBA32F, GL_RGBA},
                  {t->position.id, GL_RGBA32F, GL_RGBA},
                  {t->base.id, GL_RGBA32F, GL_RGBA},
                  {t->depth.id, GL_DEPTH_COMPONENT32F, GL_DEPTH_COMPONENT},
                  {t->sum.id, GL_RGBA32F, GL_RGBA}};
    for (const auto& l : layers) {
        define_texture(l.id, w, h, l.internal, l.format, GL_FLOAT, nullptr);
        check_allocation(what, bytes); // at the first the driver refuses
    }
    const auto check_complete = [&](const char* name) {
        const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        check_allocation(what, bytes);
        if (status != GL_FRAMEBUFFER_COMPLETE)
            throw Error("OpenGL: " + what + " (about " + mib(bytes) +
                        " MiB) could not be allocated: not enough memory (the " + name +
                        " framebuffer is incomplete, " + hex(status) + ")");
    };
    glBindFramebuffer(GL_FRAMEBUFFER, t->gbuffer.id);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, t->normal.id, 0);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_TEXTURE_2D, t->position.id, 0);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT2, GL_TEXTURE_2D, t->base.id, 0);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, t->depth.id, 0);
    const GLenum all[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2};
    glDrawBuffers(3, all);
    check_complete("G-buffer");
    glBindFramebuffer(GL_FRAMEBUFFER, t->sum_fbo.id);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, t->sum.id, 0);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, t->depth.id, 0);
    glDrawBuffer(GL_COLOR_ATTACHMENT0);
    check_complete("RGBA32F sum");
    t->width = w;
    t->height = h;
    return t;
}

std::unique_ptr<ShadowTarget> make_shadow_target() {
    const std::string what = "the shadow map";
    const std::uint64_t bytes = std::uint64_t(kShadowMapSize) * kShadowMapSize * 4;
    clear_errors();
    auto t = std::make_unique<ShadowTarget>();
    glActiveTexture(GL_TEXTURE1);
    define_texture(t->map.id, kShadowMapSize, kShadowMapSize, GL_DEPTH_COMPONENT32F, GL_DEPTH_COMPONENT, GL_FLOAT,
                   nullptr);
    check_allocation(what, bytes);
    glBindFramebuffer(GL_FRAMEBUFFER, t->fbo.id);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, t->map.id, 0);
    glDrawBuffer(GL_NONE);
    glReadBuffer(GL_NONE);
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    check_allocation(what, bytes);
    if (status != GL_FRAMEBUFFER_COMPLETE)
        throw Error("OpenGL: " + what + " (about " + mib(bytes) +
                    " MiB) could not be allocated: not enough memory (its framebuffer is incomplete, " + hex(status) +
                    ")");
    return t;
}

} // namespace glance::gl_detail
