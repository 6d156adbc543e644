// glance/gl/gl.h — the OpenGL backend (libglance_gl): the render of glance/render/render.h with OpenGL 3.3
// core, the shaders of shaders/ built into the library. render_gl() is headless through EGL
// (Mesa's surfaceless platform, else an EGL device; no display, no X); GlRenderer draws in a
// context the program already has (a window's: `glance view`). docs/GL.md has the design and
// how close it comes to the CPU's render.
#pragma once

#include "glance/env/env.h"
#include "glance/core/export.h"
#include "glance/image/image.h"
#include "glance/render/render.h"
#include "glance/scene/scene.h"

#include <memory>
#include <string>

namespace glance {

/// Renders as render() of glance/render/render.h does (RGB, or RGBA with a transparent background:
/// alpha = coverage, colour straight): the same camera, shading inputs, map, meshes and exact
/// spheres, rasterised and ray-cast in fragment shaders; shadows from a shadow map. Each call
/// makes its own context, current on the calling thread while it runs. Throws glance::Error,
/// with one line saying what is missing, where no OpenGL 3.3 core context can be made, and for
/// a film or map past the implementation's limits. Runtime::threads and trace_only are not
/// used; progress is reported per sample pass, and cancel is checked between passes.
GLANCE_API Image render_gl(const Scene& scene, const Environment& env, const ValidSettings& settings);

/// The same backend in an OpenGL 3.3 core context the caller owns, current on the calling thread
/// for every call and for the destructor: the scene and the map are uploaded once, then sample
/// passes are added up (progressively, one per frame in a viewer) and read back as render_gl()
/// returns them, or drawn into the bound framebuffer as a PNG would show them. render_gl() is
/// this class in a headless context. The renderer keeps its own copies of what it uploads; it
/// changes GL state (programs, bindings, viewport, blending, depth) and leaves framebuffer 0 bound.
///
/// Every change gives the strong guarantee: set_scene, set_environment and render_pass check
/// everything first (the limits, the shading inputs), make their GL objects aside (buffers,
/// textures, targets, programs), check them for GL errors (GL_OUT_OF_MEMORY included) and swap
/// them in only when all succeeded, so a call that throws leaves the scene, the map, the sum and
/// what present() and resolve() give exactly as they were. The one exception: a GL error while a
/// pass draws (a driver's failure, after every allocation succeeded) discards the sum (passes()
/// is 0). GL errors recorded before a call are the caller's and are cleared by it.
class GLANCE_API GlRenderer {
  public:
    GlRenderer(const Scene& scene, const Environment& env);
    ~GlRenderer();
    GlRenderer(const GlRenderer&) = delete;
    GlRenderer& operator=(const GlRenderer&) = delete;

    /// Replaces the scene (uploads its meshes and textures); the next pass must be pass 0.
    /// Throws glance::Error, changing nothing, for more than 256 materials drawn, a texture past
    /// GL_MAX_TEXTURE_SIZE, or an upload OpenGL refuses ("not enough memory").
    void set_scene(const Scene& scene);
    /// Replaces the environment: its light, ambient SH and rotation, and (upload_map) its map.
    /// upload_map = false keeps the texture of the map last uploaded: for env.rotated() or
    /// another Environment holding the same image. The renderer refers to env, which must
    /// outlive it or be replaced; after a throw (a map past GL_MAX_TEXTURE_SIZE, or not enough
    /// memory) it still refers to the previous one, which must then stay alive and unchanged.
    void set_environment(const Environment& env, bool upload_map = true);

    /// Renders sample pass k in [0, settings.film.spp) at the film's size and adds it to the
    /// sum; k = 0 starts a new sum (and a new shadow map, when the light or scene changed); a
    /// new film size must start at k = 0. Throws glance::Error, changing nothing, for a film
    /// past this OpenGL's limits, targets it cannot allocate ("the render targets for WxH
    /// (about N MiB) could not be allocated: not enough memory"), or a program that does not
    /// compile. Does not wait for the GPU.
    void render_pass(const ValidSettings& settings, int k);
    /// How many passes the sum holds.
    int passes() const;
    /// The sum resolved as render() resolves samples: RGB, or RGBA with a transparent background.
    Image resolve() const;
    /// Draws the resolved sum into the viewport (x, y, w, h) of the bound draw framebuffer as
    /// write_image() encodes a PNG (exposure, tone map, sRGB), scaled to fill it; a transparent
    /// background shows as a checkerboard.
    void present(const WriteOptions& options, int x, int y, int w, int h) const;
    /// "<GL_RENDERER>, OpenGL <GL_VERSION>" of the current context.
    std::string renderer_name() const;

    struct Impl;

  private:
    std::unique_ptr<Impl> impl_;
};

} // namespace glance
