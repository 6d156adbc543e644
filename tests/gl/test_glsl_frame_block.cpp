// shaders/gl/render.glsl's uniform block GlanceFrame against src/gl/uniform_blocks.h's FrameBlock:
// the driver lays the block out where the C++ struct's static_asserts say (every member's
// GL_UNIFORM_OFFSET, the matrices' stride and order, the block's size), and a pass's uniforms
// written through the backend's own path (frame_block of passes.h, FrameUniformBuffer::upload,
// bind_frame_block after linking) are read back by a stage, bit for bit.
#include "gl_harness.h"

#include "gl/passes.h"
#include "gl/programs.h"
#include "gl/uniform_blocks.h"

#include <cstddef>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

namespace {

using glance::gl_detail::FrameBlock;

// Every member of the block: its GLSL name and its offset in the C++ struct.
const std::vector<std::pair<std::string, std::size_t>>& members() {
    static const std::vector<std::pair<std::string, std::size_t>> m = {
        {"u_view_projection", offsetof(FrameBlock, view_projection)},
        {"u_light_matrix", offsetof(FrameBlock, light_matrix)},
        {"u_camera_position", offsetof(FrameBlock, camera_position)},
        {"u_tan_half", offsetof(FrameBlock, tan_half)},
        {"u_camera_u", offsetof(FrameBlock, camera_u)},
        {"u_aspect", offsetof(FrameBlock, aspect)},
        {"u_camera_v", offsetof(FrameBlock, camera_v)},
        {"u_shadow_texel", offsetof(FrameBlock, shadow_texel)},
        {"u_camera_w", offsetof(FrameBlock, camera_w)},
        {"u_shadow_depth_scale", offsetof(FrameBlock, shadow_depth_scale)},
        {"u_film", offsetof(FrameBlock, film)},
        {"u_jitter", offsetof(FrameBlock, jitter)},
        {"u_polarizer", offsetof(FrameBlock, polarizer)},
    };
    return m;
}

using GlslFrameBlock = gltest::GlTest;

// Each surface stage of the backend, as it builds them (surface_files, the built-in shaders):
// the block is there, tied to kFrameBinding, every member where FrameBlock has it.
TEST_F(GlslFrameBlock, EveryStageLaysTheBlockOutAsFrameBlock) {
    for (const char* stage : {"gl/render_sphere.frag", "gl/render_shade.frag", "gl/render_background.frag",
                              "gl/shadow_sphere.frag"}) {
        SCOPED_TRACE(stage);
        const glance::gl_detail::Program program({"gl/render_fullscreen.vert"},
                                                 glance::gl_detail::surface_files(stage));
        const GLuint p = program.id();
        const GLuint block = glGetUniformBlockIndex(p, glance::gl_detail::kFrameBlockName);
        ASSERT_NE(block, GL_INVALID_INDEX);
        GLint binding = -1, size = 0, count = 0;
        glGetActiveUniformBlockiv(p, block, GL_UNIFORM_BLOCK_BINDING, &binding);
        glGetActiveUniformBlockiv(p, block, GL_UNIFORM_BLOCK_DATA_SIZE, &size);
        glGetActiveUniformBlockiv(p, block, GL_UNIFORM_BLOCK_ACTIVE_UNIFORMS, &count);
        EXPECT_EQ(binding, GLint(glance::gl_detail::kFrameBinding));
        // std140 rounds the block's size up to a multiple of 16 (a driver may report the last
        // member's end): within FrameBlock, past its last member.
        EXPECT_LE(size, GLint(sizeof(FrameBlock)));
        EXPECT_GE(size, GLint(offsetof(FrameBlock, polarizer) + sizeof(glm::vec2)));
        EXPECT_EQ(count, GLint(members().size())) << "a member of GlanceFrame that FrameBlock lacks, or the reverse";
        for (const auto& [name, offset] : members()) {
            const char* names[] = {name.c_str()};
            GLuint index = GL_INVALID_INDEX;
            glGetUniformIndices(p, 1, names, &index);
            ASSERT_NE(index, GL_INVALID_INDEX) << name;
            GLint at = -1, in_block = -1, matrix_stride = 0, row_major = 1;
            glGetActiveUniformsiv(p, 1, &index, GL_UNIFORM_OFFSET, &at);
            glGetActiveUniformsiv(p, 1, &index, GL_UNIFORM_BLOCK_INDEX, &in_block);
            glGetActiveUniformsiv(p, 1, &index, GL_UNIFORM_MATRIX_STRIDE, &matrix_stride);
            glGetActiveUniformsiv(p, 1, &index, GL_UNIFORM_IS_ROW_MAJOR, &row_major);
            EXPECT_EQ(at, GLint(offset)) << name;
            EXPECT_EQ(in_block, GLint(block)) << name;
            if (name == "u_view_projection" || name == "u_light_matrix") {
                EXPECT_EQ(matrix_stride, 16) << name << ": glm::mat4's columns are 16 bytes apart";
                EXPECT_EQ(row_major, 0) << name << ": glm::mat4 is column-major";
            }
        }
        EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    }
}

// A pass's uniforms, every float distinct, packed by frame_block and uploaded by
// FrameUniformBuffer into a program tied to the block by bind_frame_block: a stage that reads
// the block (render.glsl after the surface files, as the backend concatenates them) writes every
// member back, 14 texels, and each equals the C++'s value exactly.
TEST_F(GlslFrameBlock, APassUploadedByTheBackendIsReadBackBitForBit) {
    glance::gl_detail::PassUniforms u{};
    float next = 1.0f;
    const auto value = [&] { return next += 0.125f; };
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) u.view_projection[c][r] = value();
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) u.light.matrix[c][r] = value();
    const auto vec3 = [&] { return glm::vec3(value(), value(), value()); };
    u.camera.origin = vec3();
    u.camera.u = vec3();
    u.camera.v = vec3();
    u.camera.w = vec3();
    u.camera.tan_half = value();
    u.camera.aspect = value();
    u.light.texel = value();
    u.light.depth_scale = value();
    u.film = glm::vec2(value(), value());
    u.jitter = glm::vec2(value(), value());
    u.polarizer = glm::vec2(value(), value());

    const std::string main = "layout(location = 0) out vec4 result;\n"
                             "void main() {\n"
                             "    int i = int(gl_FragCoord.x);\n"
                             "    if (i < 4) result = u_view_projection[i];\n"
                             "    else if (i < 8) result = u_light_matrix[i - 4];\n"
                             "    else if (i == 8) result = vec4(u_camera_position, u_tan_half);\n"
                             "    else if (i == 9) result = vec4(u_camera_u, u_aspect);\n"
                             "    else if (i == 10) result = vec4(u_camera_v, u_shadow_texel);\n"
                             "    else if (i == 11) result = vec4(u_camera_w, u_shadow_depth_scale);\n"
                             "    else if (i == 12) result = vec4(u_film, u_jitter);\n"
                             "    else result = vec4(u_polarizer, 0.0, 0.0);\n"
                             "}\n";
    const GLuint program = gltest::fullscreen_program(gltest::shader_sources(
        {"fresnel.glsl", "envmap.glsl", "shading.glsl", "gl/constants.glsl", "gl/render.glsl"}, main));
    glance::gl_detail::bind_frame_block(program);
    glUseProgram(program);
    const glance::gl_detail::FrameUniformBuffer buffer;
    buffer.upload(glance::gl_detail::frame_block(u));
    constexpr int kTexels = 14;
    gltest::FloatTarget target(kTexels, 1);
    gltest::draw_fullscreen();
    const std::vector<float> out = target.read();

    std::vector<float> want;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) want.push_back(u.view_projection[c][r]);
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) want.push_back(u.light.matrix[c][r]);
    const auto push = [&](glm::vec3 v, float w) { want.insert(want.end(), {v.x, v.y, v.z, w}); };
    push(u.camera.origin, u.camera.tan_half);
    push(u.camera.u, u.camera.aspect);
    push(u.camera.v, u.light.texel);
    push(u.camera.w, u.light.depth_scale);
    want.insert(want.end(), {u.film.x, u.film.y, u.jitter.x, u.jitter.y, u.polarizer.x, u.polarizer.y, 0.0f, 0.0f});
    ASSERT_EQ(out.size(), want.size());
    for (std::size_t i = 0; i < want.size(); ++i)
        EXPECT_EQ(std::memcmp(&out[i], &want[i], sizeof(float)), 0)
            << "texel " << i / 4 << ", component " << i % 4 << ": GLSL " << out[i] << ", C++ " << want[i];
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    glDeleteProgram(program);
}

} // namespace
