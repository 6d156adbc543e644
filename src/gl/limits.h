// Internal to glance_gl: the backend's own sizes and ids, which its C++ and its stages of
// shaders/gl/ share. The stages read them from gl/constants.glsl, which glsl_constants.cpp prints
// from these at build time, so each number is written once.
#pragma once

#include <cstddef>

namespace glance::gl_detail {

/// The shadow map's side, texels (DEPTH32F).
constexpr int kShadowMapSize = 2048;
/// Spheres per draw: render.glsl's u_spheres[SPHERES_PER_DRAW]; more are drawn in batches.
constexpr int kSpheresPerDraw = 64;
/// Materials one scene may draw (GlRenderer::set_scene refuses more).
constexpr std::size_t kMaxGlMaterials = 256;

/// What render_background.frag draws where no surface was (GLANCE_BACKGROUND): the map along
/// the view ray, the film's colour, or nothing (a transparent film, or an output variable).
enum class BackgroundDraw { Environment, Colour, None };

} // namespace glance::gl_detail
