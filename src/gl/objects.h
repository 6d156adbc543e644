// Internal to glance_gl: the OpenGL objects the backend's passes use, each owning its name
// (RAII), and the built-in shaders compiled as docs/GLSL.md concatenates them. Every call needs
// a current OpenGL 3.3 core context.
#pragma once

#include "glance/fresnel/fresnel_model.h"
#include "glance/scene/scene.h"
#include "glance/render/shading.h"

#include <epoxy/gl.h>
#include <glm/glm.hpp>

#include <string>
#include <string_view>
#include <vector>

namespace glance::gl_detail {

/// The text of a built-in shader (a file of shaders/); throws glance::Error if there is none.
std::string_view shader(std::string_view name);

/// Uploads p or in to the uniform struct `name` of fresnel.glsl's FresnelParams or shading.glsl's
/// ShadingInputs in program (in use), field by field as docs/GLSL.md lists them: the one upload
/// of these structs, which the backend and the GLSL tests (tests/gl) both use. Returns how many
/// fields the program has no location for (the compiler removed them, or the names differ):
/// glUniform* ignores those; a program that reads every field gets 0.
int upload(GLuint program, const std::string& name, const FresnelParams& p);
int upload(GLuint program, const std::string& name, const ShadingInputs& in);

/// A linked program of built-in shaders: each stage is version_330.glsl, then defines (lines of
/// "#define NAME VALUE", the compile-time choices of docs/GL.md), then the named files. Its
/// uniform block GlanceFrame, where it has one, reads the buffer bound to kFrameBinding
/// (uniform_blocks.h).
class Program {
  public:
    Program(const std::vector<std::string_view>& vertex, const std::vector<std::string_view>& fragment,
            const std::string& defines = {});
    ~Program() { glDeleteProgram(id_); }
    Program(const Program&) = delete;
    Program& operator=(const Program&) = delete;
    void use() const { glUseProgram(id_); }
    GLuint id() const { return id_; }
    // Uniforms the compiler removed have location -1, which glUniform* ignores.
    GLint at(const std::string& name) const { return glGetUniformLocation(id_, name.c_str()); }
    void set(const std::string& name, int v) const { glUniform1i(at(name), v); }
    void set(const std::string& name, float v) const { glUniform1f(at(name), v); }
    void set(const std::string& name, glm::vec2 v) const { glUniform2f(at(name), v.x, v.y); }
    void set(const std::string& name, glm::vec3 v) const { glUniform3f(at(name), v.x, v.y, v.z); }
    void set(const std::string& name, glm::vec4 v) const { glUniform4f(at(name), v.x, v.y, v.z, v.w); }
    void set(const std::string& name, const glm::mat4& m) const { glUniformMatrix4fv(at(name), 1, GL_FALSE, &m[0][0]); }
    /// The uniform structs of fresnel.glsl and shading.glsl, field by field (upload below).
    void set(const std::string& name, const FresnelParams& p) const { upload(id_, name, p); }
    void set(const std::string& name, const ShadingInputs& in) const { upload(id_, name, in); }

  private:
    GLuint id_ = 0;
};

struct Texture {
    GLuint id = 0;
    Texture() { glGenTextures(1, &id); }
    ~Texture() { glDeleteTextures(1, &id); }
    Texture(const Texture&) = delete;
    Texture& operator=(const Texture&) = delete;
};

struct Framebuffer {
    GLuint id = 0;
    Framebuffer() { glGenFramebuffers(1, &id); }
    ~Framebuffer() { glDeleteFramebuffers(1, &id); }
    Framebuffer(const Framebuffer&) = delete;
    Framebuffer& operator=(const Framebuffer&) = delete;
};

struct VertexArray {
    GLuint id = 0; ///< core profile draws need one, even with no attributes
    VertexArray() { glGenVertexArrays(1, &id); }
    ~VertexArray() { glDeleteVertexArrays(1, &id); }
    VertexArray(const VertexArray&) = delete;
    VertexArray& operator=(const VertexArray&) = delete;
};

/// A mesh's world positions, normals and indices (attributes 0 and 1), drawn as triangles.
class MeshBuffers {
  public:
    explicit MeshBuffers(const Mesh& m);
    ~MeshBuffers();
    MeshBuffers(const MeshBuffers&) = delete;
    MeshBuffers& operator=(const MeshBuffers&) = delete;
    void draw() const;
    int material() const { return material_; } ///< Mesh::material

  private:
    GLuint vao_ = 0, vbo_[4] = {0, 0, 0, 0}, ibo_ = 0;
    GLsizei count_ = 0;
    int material_ = -1;
    bool uvs_ = false, colours_ = false;
};

/// (Re)defines level 0 of texture id on the active unit: nearest filtering, clamped, no mipmaps.
void define_texture(GLuint id, int w, int h, GLenum internal, GLenum format, GLenum type, const void* data);

/// Throws glance::Error if the bound framebuffer is not complete.
void check_complete(const char* what);

/// Throws glance::Error if OpenGL has recorded an error.
void check_no_error(const char* during);

} // namespace glance::gl_detail
