// The OpenGL objects of objects.h.
#include "gl/objects.h"

#include "glance/core/error.h"
#include "gl/shaders.h"
#include "gl/uniform_blocks.h"

#include <algorithm>
#include <cstdio>
#include <type_traits>

namespace glance::gl_detail {

std::string_view shader(std::string_view name) {
    for (std::size_t i = 0; i < kEmbeddedShaderCount; ++i)
        if (kEmbeddedShaders[i].name == name) return kEmbeddedShaders[i].text;
    throw Error("OpenGL: the built-in shader " + std::string(name) + " is missing");
}

namespace {

// The stage's files after version_330.glsl, one glShaderSource string each (docs/GLSL.md).
GLuint compile(GLenum stage, const std::vector<std::string_view>& files, const std::string& defines) {
    std::vector<const GLchar*> strings;
    std::vector<GLint> lengths;
    std::vector<std::string_view> texts{shader("version_330.glsl")};
    if (!defines.empty()) texts.push_back(defines);
    for (std::string_view f : files) texts.push_back(shader(f));
    for (std::string_view t : texts) {
        strings.push_back(t.data());
        lengths.push_back(GLint(t.size()));
    }
    const GLuint s = glCreateShader(stage);
    glShaderSource(s, GLsizei(strings.size()), strings.data(), lengths.data());
    glCompileShader(s);
    GLint ok = GL_FALSE, length = 0;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (ok == GL_TRUE) return s;
    glGetShaderiv(s, GL_INFO_LOG_LENGTH, &length);
    std::string log(std::size_t(std::max(length, 1)), '\0');
    GLsizei written = 0;
    glGetShaderInfoLog(s, GLsizei(log.size()), &written, log.data());
    log.resize(std::size_t(written));
    glDeleteShader(s);
    std::replace(log.begin(), log.end(), '\n', ' ');
    throw Error("OpenGL: compiling " + std::string(files.back()) + " failed: " + log);
}

} // namespace

Program::Program(const std::vector<std::string_view>& vertex, const std::vector<std::string_view>& fragment,
                 const std::string& defines) {
    const GLuint vs = compile(GL_VERTEX_SHADER, vertex, defines);
    GLuint fs = 0;
    try {
        fs = compile(GL_FRAGMENT_SHADER, fragment, defines);
    } catch (...) {
        glDeleteShader(vs);
        throw;
    }
    id_ = glCreateProgram();
    glAttachShader(id_, vs);
    glAttachShader(id_, fs);
    glLinkProgram(id_);
    glDeleteShader(vs);
    glDeleteShader(fs);
    GLint ok = GL_FALSE;
    glGetProgramiv(id_, GL_LINK_STATUS, &ok);
    if (ok != GL_TRUE) {
        glDeleteProgram(id_);
        throw Error("OpenGL: linking the program of " + std::string(fragment.back()) + " failed");
    }
    bind_frame_block(id_);
}

namespace {

// One field: its location, or a count of the missing.
struct Fields {
    GLuint program;
    int missing = 0;
    GLint at(const std::string& name) {
        const GLint location = glGetUniformLocation(program, name.c_str());
        if (location < 0) ++missing;
        return location;
    }
    void set(const std::string& name, int v) { glUniform1i(at(name), v); }
    void set(const std::string& name, float v) { glUniform1f(at(name), v); }
    void set(const std::string& name, glm::vec3 v) { glUniform3f(at(name), v.x, v.y, v.z); }
};

void upload(Fields& f, const std::string& name, const FresnelParams& p) {
    f.set(name + ".model", int(p.model));
    f.set(name + ".surface.conductor", p.surface.conductor ? 1 : 0);
    f.set(name + ".surface.f0_given", p.surface.f0_given ? 1 : 0);
    f.set(name + ".surface.eta", p.surface.eta);
    f.set(name + ".surface.k", p.surface.k);
    f.set(name + ".surface.f0", p.surface.f0);
    f.set(name + ".param", p.param);
}

} // namespace

int upload(GLuint program, const std::string& name, const FresnelParams& p) {
    Fields f{program};
    upload(f, name, p);
    return f.missing;
}

int upload(GLuint program, const std::string& name, const ShadingInputs& in) {
    Fields f{program};
    f.set(name + ".kd", in.kd);
    f.set(name + ".ks", in.ks);
    f.set(name + ".shininess", in.shininess);
    upload(f, name + ".fresnel", in.fresnel);
    f.set(name + ".light_direction", in.light_direction);
    f.set(name + ".light_irradiance", in.light_irradiance);
    for (std::size_t i = 0; i < in.ambient_sh.size(); ++i)
        f.set(name + ".ambient_sh[" + std::to_string(i) + "]", in.ambient_sh[i]);
    f.set(name + ".map_cos", in.map_cos);
    f.set(name + ".map_sin", in.map_sin);
    return f.missing;
}

MeshBuffers::MeshBuffers(const Mesh& m) {
    glGenVertexArrays(1, &vao_);
    glGenBuffers(4, vbo_);
    glGenBuffers(1, &ibo_);
    glBindVertexArray(vao_);
    const auto attribute = [&](GLuint index, const auto& data) {
        using T = typename std::decay_t<decltype(data)>::value_type;
        glBindBuffer(GL_ARRAY_BUFFER, vbo_[index]);
        glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(data.size() * sizeof(T)), data.data(), GL_STATIC_DRAW);
        glVertexAttribPointer(index, GLint(T::length()), GL_FLOAT, GL_FALSE, sizeof(T), nullptr);
        glEnableVertexAttribArray(index);
    };
    attribute(0, m.positions);
    attribute(1, m.normals);
    // Texture coordinates and vertex colours where the mesh has them; otherwise the constant
    // values draw() sets: uv (0, 0) and white.
    uvs_ = m.uvs.size() == m.positions.size();
    colours_ = m.colours.size() == m.positions.size();
    if (uvs_) attribute(2, m.uvs);
    if (colours_) attribute(3, m.colours);
    material_ = m.material;
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo_);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(m.indices.size() * sizeof(std::uint32_t)), m.indices.data(), GL_STATIC_DRAW);
    glBindVertexArray(0);
    count_ = GLsizei(m.indices.size());
}

MeshBuffers::~MeshBuffers() {
    glDeleteVertexArrays(1, &vao_);
    glDeleteBuffers(4, vbo_);
    glDeleteBuffers(1, &ibo_);
}

void MeshBuffers::draw() const {
    glBindVertexArray(vao_);
    if (!uvs_) glVertexAttrib2f(2, 0.0f, 0.0f); // current values: not the VAO's state, set per draw
    if (!colours_) glVertexAttrib4f(3, 1.0f, 1.0f, 1.0f, 1.0f);
    glDrawElements(GL_TRIANGLES, count_, GL_UNSIGNED_INT, nullptr);
}

void define_texture(GLuint id, int w, int h, GLenum internal, GLenum format, GLenum type, const void* data) {
    glBindTexture(GL_TEXTURE_2D, id);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glTexImage2D(GL_TEXTURE_2D, 0, GLint(internal), w, h, 0, format, type, data);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST); // level 0 only: complete
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

void check_complete(const char* what) {
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        throw Error(std::string("OpenGL: the ") + what + " framebuffer is incomplete");
}

void check_no_error(const char* during) {
    if (const GLenum e = glGetError(); e != GL_NO_ERROR) {
        char buf[96];
        std::snprintf(buf, sizeof buf, "OpenGL: error 0x%04x %s", unsigned(e), during);
        throw Error(buf);
    }
}

} // namespace glance::gl_detail
