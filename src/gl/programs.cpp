// The programs of programs.h.
#include "gl/programs.h"

#include "gl/limits.h"

namespace glance::gl_detail {

std::vector<std::string_view> surface_files(std::string_view main) {
    return {"constants.glsl", "fresnel.glsl", "envmap.glsl", "shading.glsl", "gl/constants.glsl", "gl/render.glsl", main};
}

namespace {

// The filter's own choice (render.glsl), shared by the shading and the background programs.
std::string polarizer_define(const Look& look) {
    return "\n#define GLANCE_POLARIZER " + std::to_string(look.polarizer_deg && look.aov == Aov::Shaded ? 1 : 0) + "\n";
}

} // namespace

std::string surface_defines(const ShadingInputs& shading, const Look& look) {
    const FresnelParams& f = shading.fresnel;
    return "#define GLANCE_FRESNEL_MODEL " + std::to_string(int(f.model)) + "\n#define GLANCE_FRESNEL_CONDUCTOR " +
           std::to_string(f.surface.conductor ? 1 : 0) + "\n#define GLANCE_FRESNEL_F0_GIVEN " +
           std::to_string(f.surface.f0_given ? 1 : 0) + "\n#define GLANCE_AOV " + std::to_string(int(look.aov)) +
           "\n#define GLANCE_SHADOWS " + std::to_string(look.shadows ? 1 : 0) + polarizer_define(look);
}

std::string background_defines(const Look& look, const Film& film) {
    const BackgroundDraw background = look.aov != Aov::Shaded || film.background.kind == Background::Kind::Transparent
                                          ? BackgroundDraw::None
                                      : film.background.kind == Background::Kind::Colour ? BackgroundDraw::Colour
                                                                                         : BackgroundDraw::Environment;
    return "#define GLANCE_BACKGROUND " + std::to_string(int(background)) + polarizer_define(look);
}

const Program& ProgramCache::get(const std::string& defines) {
    if (const auto it = by_defines_.find(defines); it != by_defines_.end()) return *it->second;
    auto p = std::make_unique<Program>(std::vector<std::string_view>{vertex_}, surface_files(fragment_), defines);
    return *by_defines_.emplace(defines, std::move(p)).first->second;
}

} // namespace glance::gl_detail
