#include "gl_harness.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace gltest {

Context::Context() {
    try {
        context_ = std::make_unique<glance::gl_detail::HeadlessContext>();
    } catch (const std::exception& e) {
        why_ = e.what();
    }
}

std::string Context::renderer() const { return glance::gl_detail::renderer_name(); }

std::string shader_file(const std::string& name) {
    std::ifstream in(std::string(GLANCE_SHADER_DIR) + "/" + name, std::ios::binary);
    if (!in) in.open(std::string(GLANCE_GENERATED_SHADER_DIR) + "/" + name, std::ios::binary);
    if (!in) throw std::runtime_error("cannot read shaders/" + name);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

std::vector<std::string> shader_sources(const std::vector<std::string>& files, const std::string& main) {
    std::vector<std::string> sources{shader_file("version_330.glsl"), shader_file("constants.glsl")};
    for (const std::string& f : files) sources.push_back(shader_file(f));
    if (!main.empty()) sources.push_back(main);
    return sources;
}

GLuint compile(GLenum stage, const std::vector<std::string>& sources) {
    std::vector<const GLchar*> strings;
    for (const std::string& s : sources) strings.push_back(s.c_str());
    const GLuint shader = glCreateShader(stage);
    glShaderSource(shader, GLsizei(strings.size()), strings.data(), nullptr);
    glCompileShader(shader);
    GLint ok = GL_FALSE, length = 0;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
    if (ok == GL_TRUE) return shader;
    std::string log(std::size_t(length > 0 ? length : 1), '\0');
    GLsizei written = 0;
    glGetShaderInfoLog(shader, GLsizei(log.size()), &written, log.data());
    log.resize(std::size_t(written));
    glDeleteShader(shader);
    // Compilers number lines through the concatenation ("0:394" in Mesa): say where each string lies.
    std::string where;
    int first = 1;
    for (std::size_t i = 0; i < sources.size(); ++i) {
        const int lines = int(std::count(sources[i].begin(), sources[i].end(), '\n'));
        where += "  string " + std::to_string(i) + ": lines " + std::to_string(first) + "-" +
                 std::to_string(first + lines - 1) + "\n";
        first += lines;
    }
    throw std::runtime_error("shader compilation failed:\n" + log + where);
}

GLuint link_program(GLuint vertex, GLuint fragment) {
    const GLuint program = glCreateProgram();
    glAttachShader(program, vertex);
    glAttachShader(program, fragment);
    glLinkProgram(program);
    glDeleteShader(vertex);
    glDeleteShader(fragment);
    GLint ok = GL_FALSE, length = 0;
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
    if (ok == GL_TRUE) return program;
    std::string log(std::size_t(length > 0 ? length : 1), '\0');
    GLsizei written = 0;
    glGetProgramInfoLog(program, GLsizei(log.size()), &written, log.data());
    log.resize(std::size_t(written));
    glDeleteProgram(program);
    throw std::runtime_error("program link failed:\n" + log);
}

GLuint fullscreen_program(const std::vector<std::string>& fragment_sources) {
    // Vertices 0, 1, 2 at (-1, -1), (3, -1), (-1, 3): one triangle covering the viewport.
    const std::string vertex =
        "void main() {\n"
        "    gl_Position = vec4(float((gl_VertexID & 1) << 2) - 1.0, float((gl_VertexID & 2) << 1) - 1.0, 0.0, 1.0);\n"
        "}\n";
    return link_program(compile(GL_VERTEX_SHADER, {shader_file("version_330.glsl"), vertex}),
                        compile(GL_FRAGMENT_SHADER, fragment_sources));
}

void draw_fullscreen() {
    GLuint vao = 0; // core profile draws need a vertex array object, even with no attributes
    glGenVertexArrays(1, &vao);
    glBindVertexArray(vao);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
    glDeleteVertexArrays(1, &vao);
}

GLuint float_texture(int w, int h, int channels, const float* data) {
    GLuint texture = 0;
    glGenTextures(1, &texture);
    glBindTexture(GL_TEXTURE_2D, texture);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    const bool rgb = channels == 3;
    glTexImage2D(GL_TEXTURE_2D, 0, rgb ? GL_RGB32F : GL_RGBA32F, w, h, 0, rgb ? GL_RGB : GL_RGBA, GL_FLOAT, data);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST); // no mipmaps: complete at level 0
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    return texture;
}

FloatTarget::FloatTarget(int w, int h) : w_(w), h_(h) {
    GLint bound = 0; // the active unit's texture, which may be a shader's input: left as it was
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &bound);
    glGenTextures(1, &colour_);
    glBindTexture(GL_TEXTURE_2D, colour_);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, w, h, 0, GL_RGBA, GL_FLOAT, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glBindTexture(GL_TEXTURE_2D, GLuint(bound));
    glGenFramebuffers(1, &fbo_);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, colour_, 0);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        throw std::runtime_error("the RGBA32F framebuffer is incomplete");
    glViewport(0, 0, w, h);
}

FloatTarget::~FloatTarget() {
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDeleteFramebuffers(1, &fbo_);
    glDeleteTextures(1, &colour_);
}

std::vector<float> FloatTarget::read() const {
    std::vector<float> pixels(std::size_t(w_) * h_ * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(0, 0, w_, h_, GL_RGBA, GL_FLOAT, pixels.data());
    if (glGetError() != GL_NO_ERROR) throw std::runtime_error("a GL error before or in glReadPixels");
    return pixels;
}

GLint location(GLuint program, const std::string& name) {
    const GLint at = glGetUniformLocation(program, name.c_str());
    if (at < 0) throw std::runtime_error("the program has no uniform " + name);
    return at;
}

void set_uniform(GLuint program, const std::string& name, const glance::FresnelParams& p) {
    if (const int missing = glance::gl_detail::upload(program, name, p))
        throw std::runtime_error("the program has no location for " + std::to_string(missing) + " fields of " + name);
}

void set_uniform(GLuint program, const std::string& name, const glance::ShadingInputs& in) {
    if (const int missing = glance::gl_detail::upload(program, name, in))
        throw std::runtime_error("the program has no location for " + std::to_string(missing) + " fields of " + name);
}

} // namespace gltest
