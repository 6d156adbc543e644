// render_gl(): glance's render with OpenGL 3.3 core, headless through EGL (docs/GL.md): a
// GlRenderer in a context of its own, one sample pass per --spp, read back and resolved.
#include "glance/gl/gl.h"

#include "glance/core/error.h"
#include "gl/context.h"

#include <epoxy/gl.h>

namespace glance {

Image render_gl(const Scene& scene, const Environment& env, const ValidSettings& settings) {
    const RenderSettings& s = settings.get();
    check_camera_placement(s.camera, scene.bounds());
    const gl_detail::HeadlessContext context;
    GlRenderer renderer(scene, env);
    for (int k = 0; k < s.film.spp; ++k) {
        if (s.runtime.cancel && s.runtime.cancel->load(std::memory_order_relaxed)) throw Error("render cancelled");
        renderer.render_pass(settings, k);
        glFinish(); // so that progress follows the GPU
        if (s.runtime.progress) s.runtime.progress(k + 1, s.film.spp);
    }
    return renderer.resolve();
}

} // namespace glance
