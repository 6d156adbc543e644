// The uniform block of uniform_blocks.h.
#include "gl/uniform_blocks.h"

namespace glance::gl_detail {

void bind_frame_block(GLuint program) {
    const GLuint index = glGetUniformBlockIndex(program, kFrameBlockName);
    if (index != GL_INVALID_INDEX) glUniformBlockBinding(program, index, kFrameBinding);
}

FrameUniformBuffer::FrameUniformBuffer() {
    glGenBuffers(1, &id_);
    glBindBuffer(GL_UNIFORM_BUFFER, id_);
    glBufferData(GL_UNIFORM_BUFFER, GLsizeiptr(sizeof(FrameBlock)), nullptr, GL_DYNAMIC_DRAW);
    glBindBuffer(GL_UNIFORM_BUFFER, 0);
}

FrameUniformBuffer::~FrameUniformBuffer() { glDeleteBuffers(1, &id_); }

void FrameUniformBuffer::upload(const FrameBlock& b) const {
    glBindBuffer(GL_UNIFORM_BUFFER, id_);
    glBufferSubData(GL_UNIFORM_BUFFER, 0, GLsizeiptr(sizeof(FrameBlock)), &b);
    glBindBuffer(GL_UNIFORM_BUFFER, 0);
    glBindBufferBase(GL_UNIFORM_BUFFER, kFrameBinding, id_);
}

} // namespace glance::gl_detail
