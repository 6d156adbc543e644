// Internal to glance_gl: the backend's programs (docs/GL.md, "Programs"). The stages of
// shaders/gl/ after the take-away files they need, and the compile-time choices of a pass as
// "#define" lines: one program per combination, compiled when first drawn and kept.
#pragma once

#include "glance/render/render.h"
#include "glance/render/shading.h"
#include "gl/objects.h"

#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace glance::gl_detail {

/// The files of a stage that shades or casts rays at surfaces, in order (after version_330.glsl
/// and the defines): constants.glsl, fresnel.glsl, envmap.glsl, shading.glsl, gl/constants.glsl,
/// gl/render.glsl, then main.
std::vector<std::string_view> surface_files(std::string_view main);

/// The compile-time choices of a shading pass: the blend's model and surface kind
/// (fresnel.glsl's specialised()), the output variable, shadows and the polarizer (render.glsl).
std::string surface_defines(const ShadingInputs& shading, const Look& look);
/// The background pass's: what it draws (GLANCE_BACKGROUND) and the polarizer.
std::string background_defines(const Look& look, const Film& film);

/// Programs of one stage by their defines; a variant that fails to compile leaves it as it was.
class ProgramCache {
  public:
    ProgramCache(std::string_view vertex, std::string_view fragment) : vertex_(vertex), fragment_(fragment) {}
    const Program& get(const std::string& defines);

  private:
    std::string_view vertex_, fragment_;
    std::map<std::string, std::unique_ptr<Program>> by_defines_;
};

/// The shadow map's programs, made when shadows are first drawn.
struct ShadowPrograms {
    Program mesh{{"gl/render_mesh.vert"}, {"gl/shadow_depth.frag"}};
    Program sphere{{"gl/render_fullscreen.vert"}, surface_files("gl/shadow_sphere.frag")};
};

/// Every program of the backend. The G-buffer's (meshes, spheres) and the presentation need no
/// compile-time choice; the shading and the background have one program per combination.
struct Programs {
    Program mesh{{"gl/render_mesh.vert"}, {"gl/render_mesh.frag"}};
    Program sphere{{"gl/render_fullscreen.vert"}, surface_files("gl/render_sphere.frag")};
    Program present{{"gl/render_fullscreen.vert"}, {"constants.glsl", "tonemap.glsl", "gl/present.frag"}};
    ProgramCache shades{"gl/render_fullscreen.vert", "gl/render_shade.frag"};
    ProgramCache backgrounds{"gl/render_fullscreen.vert", "gl/render_background.frag"};
    std::unique_ptr<ShadowPrograms> shadow;
};

} // namespace glance::gl_detail
