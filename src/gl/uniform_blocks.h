// Internal to glance_gl: the uniform block of shaders/gl/render.glsl, GlanceFrame, mirrored by a
// C++ struct byte for byte (std140, GLSL 3.30 / ES 3.00 spec, "Standard Uniform Block Layout";
// Filament's UibStructs pattern), and the buffer that holds it. Every surface stage reads it: the
// pass's camera, film and sample offset, its jittered projection, the shadow map's light box and
// the polarizer. One upload per pass (glBufferSubData), bound to a fixed binding point that every
// program's block is tied to after linking (glUniformBlockBinding: layout(binding) needs 4.20).
//
// std140, as it applies here: float 4 bytes, aligned 4; vec2 8, aligned 8; vec3 12, aligned 16
// (a float may fill the 4 bytes after it); mat4 four vec4 columns, 64, aligned 16; the block's
// size a multiple of 16. The static_asserts below fix every offset; tests/gl checks them against
// the driver's (GL_UNIFORM_OFFSET, GL_UNIFORM_BLOCK_DATA_SIZE).
#pragma once

#include <epoxy/gl.h>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <cstddef>

namespace glance::gl_detail {

/// render.glsl's `layout(std140) uniform GlanceFrame`, member for member (the GLSL names are
/// the members' with u_ before them).
struct FrameBlock {
    glm::mat4 view_projection;             ///< world -> clip, jittered by jitter (depth unaffected)
    glm::mat4 light_matrix;                ///< world -> the light's NDC (orthographic)
    alignas(16) glm::vec3 camera_position; ///< the pinhole's origin
    float tan_half;                        ///< tan(fov / 2)
    alignas(16) glm::vec3 camera_u;        ///< the camera's right
    float aspect;                          ///< width / height
    alignas(16) glm::vec3 camera_v;        ///< the camera's up
    float shadow_texel;                    ///< one shadow-map texel's width in world units
    alignas(16) glm::vec3 camera_w;        ///< toward the viewer (the camera looks down -w)
    float shadow_depth_scale;              ///< light NDC depth [0, 1] per world unit along the light
    glm::vec2 film;                        ///< width, height in pixels
    glm::vec2 jitter;                      ///< this pass's sample offset in the pixel, [0, 1)^2
    glm::vec2 polarizer;                   ///< cos, sin of the polarizer's angle (0 without one)
};

static_assert(sizeof(glm::mat4) == 64 && sizeof(glm::vec3) == 12 && sizeof(glm::vec2) == 8, "glm packs its types");
static_assert(offsetof(FrameBlock, view_projection) == 0);
static_assert(offsetof(FrameBlock, light_matrix) == 64);
static_assert(offsetof(FrameBlock, camera_position) == 128);
static_assert(offsetof(FrameBlock, tan_half) == 140);
static_assert(offsetof(FrameBlock, camera_u) == 144);
static_assert(offsetof(FrameBlock, aspect) == 156);
static_assert(offsetof(FrameBlock, camera_v) == 160);
static_assert(offsetof(FrameBlock, shadow_texel) == 172);
static_assert(offsetof(FrameBlock, camera_w) == 176);
static_assert(offsetof(FrameBlock, shadow_depth_scale) == 188);
static_assert(offsetof(FrameBlock, film) == 192);
static_assert(offsetof(FrameBlock, jitter) == 200);
static_assert(offsetof(FrameBlock, polarizer) == 208);
static_assert(sizeof(FrameBlock) == 224, "std140 rounds the block up to a multiple of 16");

/// The block's name in the GLSL and its binding point.
inline constexpr const char* kFrameBlockName = "GlanceFrame";
inline constexpr GLuint kFrameBinding = 0;

/// Ties program's GlanceFrame, if it has one, to kFrameBinding (after linking).
void bind_frame_block(GLuint program);

/// A uniform buffer of one FrameBlock.
class FrameUniformBuffer {
  public:
    FrameUniformBuffer();
    ~FrameUniformBuffer();
    FrameUniformBuffer(const FrameUniformBuffer&) = delete;
    FrameUniformBuffer& operator=(const FrameUniformBuffer&) = delete;
    /// Writes b into the buffer and binds it to kFrameBinding: what every program drawn after
    /// reads, until the next upload.
    void upload(const FrameBlock& b) const;

  private:
    GLuint id_ = 0;
};

} // namespace glance::gl_detail
