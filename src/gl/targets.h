// Internal to glance_gl: the render targets of the backend's passes, each made aside and
// checked whole (allocation.h), so that a size OpenGL cannot back leaves those in use as they were.
#pragma once

#include "gl/objects.h"

#include <cstdint>
#include <memory>

namespace glance::gl_detail {

/// The film's targets: the G-buffer (normal and hit flag, position, base colour, depth) the
/// surfaces are drawn into, and the sum the shading passes write (pass 0) or add to (later
/// passes), which shares the G-buffer's depth for their depth tests.
struct Targets {
    Texture normal, position, base, depth, sum;
    Framebuffer gbuffer, sum_fbo;
    int width = 0, height = 0;
};

/// Targets of w x h pixels. Throws glance::Error ("the render targets for WxH (about N MiB)
/// could not be allocated: ...") where OpenGL cannot back them; RGBA32F and DEPTH32F attachments
/// of one size are renderable in every OpenGL 3.3, so a framebuffer that is still incomplete is
/// one the driver could not back either.
std::unique_ptr<Targets> make_targets(int w, int h);

/// The shadow map (kShadowMapSize² DEPTH32F) and its framebuffer: made when shadows are first drawn.
struct ShadowTarget {
    Texture map;
    Framebuffer fbo;
};

std::unique_ptr<ShadowTarget> make_shadow_target();

} // namespace glance::gl_detail
