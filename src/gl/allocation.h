// Internal to glance_gl: allocations that succeed whole or leave what is in use (docs/GL.md,
// "Failures"). Each change clears the errors recorded before it, makes its objects aside and
// checks each allocation, so a refusal names what could not be had and changes nothing.
#pragma once

#include <epoxy/gl.h>

#include <cstdint>
#include <string>

namespace glance::gl_detail {

/// bytes in MiB, rounded up, for messages.
std::string mib(std::uint64_t bytes);
/// A GL enum as 0x%04x, for messages.
std::string hex(GLenum code);

/// GL errors recorded before a call are the caller's, not this renderer's: cleared, so that the
/// checks after each allocation see only what the allocation caused.
void clear_errors();

/// Throws glance::Error if OpenGL refused an allocation of what (about bytes). What was asked is
/// checked against the limits first, so what is left to lack is memory (GL_OUT_OF_MEMORY);
/// another error is named by its code.
void check_allocation(const std::string& what, std::uint64_t bytes);

} // namespace glance::gl_detail
