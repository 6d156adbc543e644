// Internal to glance_gl: a headless OpenGL 3.3 core context through EGL (no display, no X),
// used by render_gl() and by the GL tests (tests/gl/gl_harness.h).
#pragma once

#include <epoxy/egl.h>

#include <string>

namespace glance::gl_detail {

/// A GL 3.3 core context without a surface, current on the constructing thread while it lives:
/// Mesa's surfaceless platform (EGL_MESA_platform_surfaceless; llvmpipe where there is no GPU),
/// else each EGL device (EGL_EXT_platform_device). Throws glance::Error with one line saying
/// what was tried and what to install where none works.
class HeadlessContext {
  public:
    HeadlessContext();
    ~HeadlessContext();
    HeadlessContext(const HeadlessContext&) = delete;
    HeadlessContext& operator=(const HeadlessContext&) = delete;

  private:
    bool try_display(EGLDisplay display, const std::string& name, std::string& why);
    EGLDisplay display_ = EGL_NO_DISPLAY; ///< initialised, never terminated (see try_display)
    EGLContext context_ = EGL_NO_CONTEXT;
};

/// GL_RENDERER and GL_VERSION of the current context, for messages and benchmark reports.
std::string renderer_name();

} // namespace glance::gl_detail
