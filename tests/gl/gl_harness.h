// tests/gl/gl_harness.h -- what the GLSL tests share: a headless OpenGL 3.3 core context through
// EGL (no display, no X), the shaders of shaders/ read and compiled as docs/GLSL.md says, a
// float render target, and glance_gl's uploads of FresnelParams and ShadingInputs.
#pragma once

#include <glance/fresnel/fresnel_model.h>
#include <glance/render/shading.h>

#include "gl/context.h"
#include "gl/objects.h"

#include <epoxy/gl.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

namespace gltest {

/// glance_gl's headless context (src/gl/context.h), current on this thread while the object
/// lives; ok() is false, and why() says what was tried, where none can be made.
class Context {
  public:
    Context();
    bool ok() const { return context_ != nullptr; }
    const std::string& why() const { return why_; }
    std::string renderer() const; ///< GL_RENDERER and GL_VERSION

  private:
    std::unique_ptr<glance::gl_detail::HeadlessContext> context_;
    std::string why_;
};

/// Each GL test: a fresh context, or (no context) a failure where the environment variable CI
/// is set and a skip elsewhere: in CI a GL test must fail, not skip.
class GlTest : public ::testing::Test {
  protected:
    void SetUp() override {
        if (context_.ok()) return;
        if (std::getenv("CI"))
            FAIL() << "no OpenGL 3.3 core context (" << context_.why() << "); CI is set, so this fails";
        GTEST_SKIP() << "no OpenGL 3.3 core context: " << context_.why();
    }
    Context context_;
};

/// shaders/<name>, as text: a file of the source tree, or one the build generated (constants.glsl).
std::string shader_file(const std::string& name);
/// version_330.glsl, constants.glsl, the named files, then main (the stage's own code): one
/// glShaderSource string each, as docs/GLSL.md says.
std::vector<std::string> shader_sources(const std::vector<std::string>& files, const std::string& main = "");

/// Compiles and links; throws std::runtime_error with the info log on failure.
GLuint compile(GLenum stage, const std::vector<std::string>& sources);
GLuint link_program(GLuint vertex, GLuint fragment);
/// A program drawing one triangle over the viewport (draw_fullscreen) with the given fragment stage.
GLuint fullscreen_program(const std::vector<std::string>& fragment_sources);
void draw_fullscreen();

/// A float texture (GL_RGB32F for 3 channels, GL_RGBA32F for 4) of w x h texels from rows in
/// order, row 0 first (texelFetch(t, ivec2(i, j), 0) is texel (i, j)), level 0, GL_NEAREST.
GLuint float_texture(int w, int h, int channels, const float* data);

/// An RGBA32F framebuffer of w x h pixels, bound while it lives; read() gives its pixels, row 0
/// (gl_FragCoord.y = 0.5) first, 4 floats each.
class FloatTarget {
  public:
    FloatTarget(int w, int h);
    ~FloatTarget();
    FloatTarget(const FloatTarget&) = delete;
    FloatTarget& operator=(const FloatTarget&) = delete;
    std::vector<float> read() const;

  private:
    int w_, h_;
    GLuint fbo_ = 0, colour_ = 0;
};

/// Uploads FresnelParams and ShadingInputs to the uniform structs of fresnel.glsl and
/// shading.glsl named `name` (e.g. "u_shading") through glance_gl's own upload (src/gl/objects.h,
/// the backend's path), and throws std::runtime_error if the program lacks a location for any
/// field. The program must be in use.
void set_uniform(GLuint program, const std::string& name, const glance::FresnelParams& p);
void set_uniform(GLuint program, const std::string& name, const glance::ShadingInputs& in);

/// The location of a uniform; throws std::runtime_error if the program has none of that name.
GLint location(GLuint program, const std::string& name);

} // namespace gltest
