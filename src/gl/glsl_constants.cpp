// glance_glsl_constants: prints the GLSL header of the ids and array sizes the shaders share
// with the C++, from the C++ itself, so that no number is written on both sides (issue 23).
// Run at build time (CMakeLists.txt):
//   glance_glsl_constants library  > shaders/constants.glsl     (the take-away GLSL, docs/GLSL.md)
//   glance_glsl_constants backend  > shaders/gl/constants.glsl  (the OpenGL backend's stages)
// A name below is the GLSL's; its value is always the C++'s. A switch without a default names
// every enumerator, so a new one fails the build (-Wswitch under -Werror) until it has a name.
#include "glance/fresnel_model.h"
#include "glance/image.h"
#include "glance/render.h"
#include "glance/shading.h"
#include "gl/limits.h"

#include <cctype>
#include <cstdio>
#include <string>
#include <string_view>
#include <tuple>

namespace {

using namespace glance;

void define(const std::string& name, long long value) { std::printf("#define %s %lld\n", name.c_str(), value); }

// "cook-torrance" -> "COOK_TORRANCE": the registry's own names (fresnel_models()).
std::string macro(std::string_view name) {
    std::string m;
    for (const char c : name) m += c == '-' ? '_' : char(std::toupper(static_cast<unsigned char>(c)));
    return m;
}

const char* name(ToneMap t) {
    switch (t) {
    case ToneMap::None: return "NONE";
    case ToneMap::Reinhard: return "REINHARD";
    case ToneMap::Aces: return "ACES";
    }
    return nullptr;
}

const char* name(Aov a) {
    switch (a) {
    case Aov::Shaded: return "SHADED";
    case Aov::Fresnel: return "FRESNEL";
    case Aov::SchlickError: return "SCHLICK_ERROR";
    }
    return nullptr;
}

const char* name(gl_detail::BackgroundDraw b) {
    switch (b) {
    case gl_detail::BackgroundDraw::Environment: return "ENVIRONMENT";
    case gl_detail::BackgroundDraw::Colour: return "COLOUR";
    case gl_detail::BackgroundDraw::None: return "NONE";
    }
    return nullptr;
}

// Every enumerator of E from 0 while name() knows it (the enums above are 0, 1, 2, ...).
template <class E> void define_all(const char* prefix) {
    for (int i = 0; const char* n = name(E(i)); ++i) define(std::string(prefix) + n, i);
}

void library() {
    std::printf("// The ids of glance::FresnelModel (fresnel_model.h's registry): int(glance::FresnelModel::X).\n");
    for (const ModelInfo& m : fresnel_models()) define("FRESNEL_MODEL_" + macro(m.name), int(m.id));
    std::printf("// The ids of glance::ToneMap (image.h): int(glance::ToneMap::X).\n");
    define_all<ToneMap>("TONE_MAP_");
    std::printf("// The ambient's spherical-harmonic coefficients: glance::ShadingInputs::ambient_sh's size.\n");
    define("SH_COEFFICIENTS", std::tuple_size_v<decltype(ShadingInputs::ambient_sh)>);
}

void backend() {
    std::printf("// The output variables the backend draws (GLANCE_AOV): int(glance::Aov::X).\n");
    define_all<Aov>("AOV_");
    std::printf("// What render_background.frag draws (GLANCE_BACKGROUND): src/gl/limits.h's BackgroundDraw.\n");
    define_all<gl_detail::BackgroundDraw>("BACKGROUND_");
    std::printf("// Spheres per draw, render.glsl's u_spheres: src/gl/limits.h's kSpheresPerDraw.\n");
    define("SPHERES_PER_DRAW", gl_detail::kSpheresPerDraw);
}

} // namespace

int main(int argc, char** argv) {
    const std::string_view which = argc == 2 ? argv[1] : "";
    if (which != "library" && which != "backend") {
        std::fprintf(stderr, "usage: glance_glsl_constants library|backend\n");
        return 2;
    }
    std::printf("// glance/shaders/%s -- generated at build time by src/gl/glsl_constants.cpp from the\n"
                "// C++'s enums and sizes: do not edit. Concatenated after the version file, before %s.\n",
                which == "library" ? "constants.glsl" : "gl/constants.glsl",
                which == "library" ? "fresnel.glsl (docs/GLSL.md)" : "render.glsl (docs/GL.md)");
    if (which == "library") library();
    else backend();
    return std::ferror(stdout) ? 1 : 0;
}
