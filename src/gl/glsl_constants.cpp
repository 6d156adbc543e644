// glance_glsl_constants: prints the GLSL header of the ids, array sizes and numbers the shaders share
// with the C++, from the C++ itself, so that no number is written on both sides (issue 23).
// Numbers are printed so that GLSL reads back the C++'s float exactly (checked here).
// Run at build time (CMakeLists.txt):
//   glance_glsl_constants library  > shaders/constants.glsl     (the take-away GLSL, docs/GLSL.md)
//   glance_glsl_constants backend  > shaders/gl/constants.glsl  (the OpenGL backend's stages)
// A name below is the GLSL's; its value is always the C++'s. A switch without a default names
// every enumerator, so a new one fails the build (-Wswitch under -Werror) until it has a name.
#include "glance/render/aov.h"
#include "glance/fresnel/fresnel_model.h"
#include "glance/image/image.h"
#include "glance/render/render.h"
#include "glance/render/shading.h"
#include "gl/limits.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <string_view>
#include <tuple>

namespace {

using namespace glance;

void define(const std::string& name, long long value) { std::printf("#define %s %lld\n", name.c_str(), value); }

// A GLSL float literal that reads back as v: an integral value in full ("4294967296.0"), any
// other as the shortest text that round-trips. Exits if the text does not read back as v.
void define_float(const std::string& name, float value) {
    char text[64];
    if (std::isfinite(value) && std::floor(value) == value && std::fabs(value) < 0x1p53f) {
        std::snprintf(text, sizeof text, "%.1f", double(value));
    } else {
        const auto r = std::to_chars(text, text + sizeof text - 3, value);
        *r.ptr = '\0';
        if (std::string_view(text).find_first_of(".e") == std::string_view::npos) std::strcat(text, ".0");
    }
    if (!std::isfinite(value) || std::strtof(text, nullptr) != value) {
        std::fprintf(stderr, "glance_glsl_constants: %s = %s does not read back as the C++'s float\n", name.c_str(), text);
        std::exit(1);
    }
    std::printf("#define %s %s\n", name.c_str(), text);
}

// "cook-torrance" -> "COOK_TORRANCE": the tables' own names (fresnel_models(), tone_maps(), kAovs).
std::string macro(std::string_view name) {
    std::string m;
    for (const char c : name) m += c == '-' ? '_' : char(std::toupper(static_cast<unsigned char>(c)));
    return m;
}

const char* name(gl_detail::BackgroundDraw b) {
    switch (b) {
    case gl_detail::BackgroundDraw::Environment: return "ENVIRONMENT";
    case gl_detail::BackgroundDraw::Colour: return "COLOUR";
    case gl_detail::BackgroundDraw::None: return "NONE";
    }
    return nullptr;
}

// Every enumerator of E from 0 while name() knows it (BackgroundDraw is 0, 1, 2, ...).
template <class E> void define_all(const char* prefix) {
    for (int i = 0; const char* n = name(E(i)); ++i) define(std::string(prefix) + n, i);
}

void library() {
    std::printf("// The ids of glance::FresnelModel (fresnel_model.h's registry): int(glance::FresnelModel::X).\n");
    for (const ModelInfo& m : fresnel_models()) define("FRESNEL_MODEL_" + macro(m.name), int(m.id));
    std::printf("// The models whose reflectance_sp() splits F into s and p (the registry's ModelInfo::polarized):\n"
                "// bit FRESNEL_MODEL_X set for each.\n");
    std::string mask;
    for (const ModelInfo& m : fresnel_models()) {
        if (int(m.id) < 0 || int(m.id) > 30) {
            std::fprintf(stderr, "glance_glsl_constants: model %d does not fit a bit of a GLSL int\n", int(m.id));
            std::exit(1);
        }
        if (m.polarized) mask += (mask.empty() ? "" : " | ") + std::string("(1 << FRESNEL_MODEL_") + macro(m.name) + ")";
    }
    std::printf("#define FRESNEL_MODEL_POLARIZED_MASK (%s)\n", mask.empty() ? "0" : mask.c_str());
    std::printf("// The ids of glance::ToneMap (image.h): int(glance::ToneMap::X).\n");
    for (const ToneMapInfo& t : tone_maps()) define("TONE_MAP_" + macro(t.name), int(t.id));
    std::printf("// tone_map()'s largest input (image.h's kToneMapInputMax).\n");
    define_float("TONE_MAP_INPUT_MAX", kToneMapInputMax);
    std::printf("// The share of unpolarized light an ideal linear polarizer passes (shading.h's kUnpolarizedPass).\n");
    define_float("UNPOLARIZED_PASS", kUnpolarizedPass);
    std::printf("// The ambient's spherical-harmonic coefficients: glance::ShadingInputs::ambient_sh's size.\n");
    define("SH_COEFFICIENTS", std::tuple_size_v<decltype(ShadingInputs::ambient_sh)>);
}

void backend() {
    std::printf("// The output variables the backend draws (GLANCE_AOV): int(glance::Aov::X).\n");
    for (const AovInfo& a : kAovs) define("AOV_" + macro(a.name), int(a.aov));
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
