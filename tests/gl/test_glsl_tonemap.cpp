// shaders/tonemap.glsl against src/image/tonemap.cpp (glance::tone_map, glance::linear_to_srgb):
// each operator, chosen by int(glance::ToneMap) as the backend's present pass uploads it, and the
// sRGB encoding, evaluated by the GL implementation per texel of a float texture and read back.
// A constant or an id written differently on the two sides (kToneMapInputMax, the ACES fit's
// coefficients, TONE_MAP_*) shows here, not only in an image test.
#include "gl_harness.h"

#include <glance/image/image.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

namespace {

// |GLSL - C++| on outputs in [0, 1]. tone_map is a few float operations, equal but for rounding
// (the division); linear_to_srgb adds GLSL's pow(x, 1/2.4) = exp2(log2(x) / 2.4), whose log2 has
// an absolute error up to 2^-21 (GLSL 4.60, Sec. 4.7.1): ~1.1e-6 relative at most.
constexpr double kToneMapTolerance = 1e-6;
constexpr double kSrgbTolerance = 4e-6;

// Negative, zero, denormal, the sRGB knee at 0.0031308 from both sides, 1e-8 .. 1e12 in steps of
// 1.02x (every operator's knee and shoulder), past kToneMapInputMax = 2^32, the largest float,
// and +inf.
std::vector<float> test_values() {
    std::vector<float> v = {-1e30f, -2.0f, -1e-20f, -0.0f, 0.0f, 1e-40f, 0.0031308f,
                            std::nextafter(0.0031308f, 0.0f), std::nextafter(0.0031308f, 1.0f), 1.0f,
                            4294967296.0f, 4294967296.0f * 4.0f, std::numeric_limits<float>::max(),
                            std::numeric_limits<float>::infinity()};
    for (double x = 1e-8; x < 1e12; x *= 1.02) v.push_back(float(x));
    return v;
}

using GlslToneMap = gltest::GlTest;

TEST_F(GlslToneMap, EveryOperatorAndTheSrgbEncodingMatchTonemapCpp) {
    const std::vector<float> values = test_values();
    const int n = int(values.size());
    const std::string main = "uniform sampler2D u_in;\n"
                             "uniform int u_op;\n"
                             "layout(location = 0) out vec4 frag_colour;\n"
                             "void main() {\n"
                             "    float v = texelFetch(u_in, ivec2(gl_FragCoord.xy), 0).r;\n"
                             "    frag_colour = vec4(tone_map(v, u_op), linear_to_srgb(v), display_encode(vec3(v), u_op).r, 0.0);\n"
                             "}\n";
    const GLuint program = gltest::fullscreen_program(gltest::shader_sources({"tonemap.glsl"}, main));
    glUseProgram(program);
    std::vector<glm::vec4> texels;
    for (float x : values) texels.emplace_back(x, 0.0f, 0.0f, 1.0f);
    glActiveTexture(GL_TEXTURE0);
    const GLuint input = gltest::float_texture(n, 1, 4, &texels[0].x);
    glUniform1i(gltest::location(program, "u_in"), 0);
    gltest::FloatTarget target(n, 1);
    for (const glance::ToneMap op : {glance::ToneMap::None, glance::ToneMap::Reinhard, glance::ToneMap::Aces}) {
        glUniform1i(gltest::location(program, "u_op"), int(op));
        gltest::draw_fullscreen();
        const std::vector<float> out = target.read();
        double tone_error = 0.0, srgb_error = 0.0, encode_error = 0.0;
        float tone_at = 0.0f, srgb_at = 0.0f, encode_at = 0.0f;
        for (int i = 0; i < n; ++i) {
            const float x = values[std::size_t(i)];
            const float* gpu = &out[std::size_t(i) * 4];
            const float tone = glance::tone_map(x, op);
            const double e_tone = std::abs(double(gpu[0]) - tone);
            const double e_srgb = std::abs(double(gpu[1]) - glance::linear_to_srgb(x));
            const double e_encode = std::abs(double(gpu[2]) - glance::linear_to_srgb(tone));
            if (!(e_tone <= tone_error)) tone_error = e_tone, tone_at = x;
            if (!(e_srgb <= srgb_error)) srgb_error = e_srgb, srgb_at = x;
            if (!(e_encode <= encode_error)) encode_error = e_encode, encode_at = x;
        }
        std::printf("tone map %d: max |GLSL - C++| tone_map %.3g (at %.9g), linear_to_srgb %.3g (at %.9g), "
                    "display_encode %.3g (at %.9g), %d values\n",
                    int(op), tone_error, double(tone_at), srgb_error, double(srgb_at), encode_error, double(encode_at), n);
        EXPECT_LE(tone_error, kToneMapTolerance) << "tone_map, op " << int(op) << ", at " << tone_at;
        EXPECT_LE(srgb_error, kSrgbTolerance) << "linear_to_srgb at " << srgb_at;
        EXPECT_LE(encode_error, kSrgbTolerance) << "display_encode, op " << int(op) << ", at " << encode_at;
    }
    glDeleteTextures(1, &input);
    glDeleteProgram(program);
}

} // namespace
