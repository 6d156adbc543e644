// The checked allocations of allocation.h.
#include "gl/allocation.h"

#include "glance/core/error.h"

#include <cstdio>

namespace glance::gl_detail {

namespace {

constexpr std::uint64_t kMiB = std::uint64_t(1) << 20;

} // namespace

std::string mib(std::uint64_t bytes) { return std::to_string((bytes + kMiB - 1) / kMiB); }

std::string hex(GLenum code) {
    char text[16];
    std::snprintf(text, sizeof text, "0x%04x", unsigned(code));
    return text;
}

void clear_errors() {
    for (int i = 0; i < 16 && glGetError() != GL_NO_ERROR; ++i) {
    }
}

void check_allocation(const std::string& what, std::uint64_t bytes) {
    if (const GLenum e = glGetError(); e != GL_NO_ERROR)
        throw Error("OpenGL: " + what + " (about " + mib(bytes) + " MiB) could not be allocated: " +
                    (e == GL_OUT_OF_MEMORY ? std::string("not enough memory") : "OpenGL error " + hex(e)));
}

} // namespace glance::gl_detail
