// The headless EGL context of context.h.
#include "gl/context.h"

#include "glance/core/error.h"

#include <epoxy/gl.h>

#include <cstdio>

namespace glance::gl_detail {

namespace {

std::string egl_error(const char* what) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "%s failed (EGL error 0x%04x)", what, unsigned(eglGetError()));
    return buf;
}

bool has_client_extension(const char* name) { return epoxy_has_egl_extension(EGL_NO_DISPLAY, name); }

} // namespace

// eglGetPlatformDisplayEXT (EGL_EXT_platform_base) rather than EGL 1.5's eglGetPlatformDisplay:
// the same call, but libepoxy tells an EGL version only from a display, and aborts the process
// when asked for a 1.5 entry point before there is one.
HeadlessContext::HeadlessContext() {
    if (!epoxy_has_egl())
        throw Error("OpenGL: libEGL.so.1 cannot be loaded (install libegl1, libegl-mesa0 and libgl1-mesa-dri)");
    if (!has_client_extension("EGL_EXT_platform_base"))
        throw Error("OpenGL: EGL has no EGL_EXT_platform_base (install libegl-mesa0 and libgl1-mesa-dri)");
    std::string why;
    if (has_client_extension("EGL_MESA_platform_surfaceless")) {
        if (try_display(eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr), "surfaceless",
                        why))
            return;
    } else {
        why += "surfaceless: no EGL_MESA_platform_surfaceless; ";
    }
    if (has_client_extension("EGL_EXT_platform_device") && has_client_extension("EGL_EXT_device_enumeration")) {
        EGLDeviceEXT devices[16];
        EGLint n = 0;
        if (!eglQueryDevicesEXT(16, devices, &n)) n = 0;
        for (EGLint i = 0; i < n; ++i)
            if (try_display(eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr), "device " + std::to_string(i),
                            why))
                return;
        if (n == 0) why += "no EGL device; ";
    } else {
        why += "device: no EGL_EXT_platform_device; ";
    }
    if (why.size() >= 2) why.resize(why.size() - 2);
    throw Error("OpenGL: no OpenGL 3.3 core context through EGL (" + why + "); install libegl-mesa0 and libgl1-mesa-dri");
}

// One display: initialise, bind desktop GL, create a 3.3 core context without a surface
// (EGL_KHR_surfaceless_context) and make it current; on failure the reason is appended to why.
// Displays are never terminated: eglTerminate unloads Mesa's driver, which leaves blocks that
// LeakSanitizer then reports (the CI's ASan run). An initialised display is the process's, and
// the next context's eglInitialize of it finds it so.
bool HeadlessContext::try_display(EGLDisplay display, const std::string& name, std::string& why) {
    const auto fail = [&](const std::string& reason) {
        why += name + ": " + reason + "; ";
        return false;
    };
    if (display == EGL_NO_DISPLAY) return fail(egl_error("eglGetPlatformDisplayEXT"));
    EGLint major = 0, minor = 0;
    if (!eglInitialize(display, &major, &minor)) return fail(egl_error("eglInitialize"));
    if (!epoxy_has_egl_extension(display, "EGL_KHR_surfaceless_context")) return fail("no EGL_KHR_surfaceless_context");
    if (!eglBindAPI(EGL_OPENGL_API)) return fail(egl_error("eglBindAPI(EGL_OPENGL_API)"));
    EGLConfig config = EGL_NO_CONFIG_KHR;
    if (!epoxy_has_egl_extension(display, "EGL_KHR_no_config_context")) {
        const EGLint want[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
        EGLint n = 0;
        if (!eglChooseConfig(display, want, &config, 1, &n) || n < 1) return fail("no EGL config for desktop OpenGL");
    }
    const EGLint attributes[] = {EGL_CONTEXT_MAJOR_VERSION,           3,       EGL_CONTEXT_MINOR_VERSION, 3,
                                 EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
    EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, attributes);
    if (context == EGL_NO_CONTEXT) return fail(egl_error("eglCreateContext(3.3 core)"));
    if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
        eglDestroyContext(display, context);
        return fail(egl_error("eglMakeCurrent"));
    }
    if (epoxy_gl_version() < 33) {
        eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        eglDestroyContext(display, context);
        return fail("OpenGL below 3.3");
    }
    display_ = display;
    context_ = context;
    return true;
}

HeadlessContext::~HeadlessContext() {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display_, context_);
    eglReleaseThread(); // and no eglTerminate (try_display)
}

std::string renderer_name() {
    const auto text = [](GLenum name) {
        const GLubyte* s = glGetString(name);
        return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
    };
    return text(GL_RENDERER) + ", OpenGL " + text(GL_VERSION);
}

} // namespace glance::gl_detail
