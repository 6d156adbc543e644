// shaders/envmap.glsl and shaders/shading.glsl against the C++ they mirror: Environment::radiance
// (src/env/envmap.cpp), the SH ambient of glance/env/sh.h, and shade(), shade_layers() and
// shade_layers_polarized() of glance/render/shading.h, evaluated by the GL implementation per texel of
// float input textures and read back. And the example program of shaders/ compiles, links and
// has the uniforms docs/GLSL.md names.
#include "gl_harness.h"

#include <glance/env/env.h>
#include <glance/image/image.h>
#include <glance/fresnel/materials.h>
#include <glance/render/render.h>

#include <glm/geometric.hpp>
#include <glm/vec4.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace {

// Relative to the value's size (radiances here reach ~200): |GLSL - C++| <= kTolerance max(1, |C++|).
constexpr double kTolerance = 1e-5;
// shade() adds the error of GLSL's pow(x, s), which is exp2(s log2 x) with log2's absolute error
// up to 2^-21 for x in [0.5, 2] (GLSL 4.60 spec, Sec. 4.7.1): s 2^-21 relative, 3.8e-5 for s = 80.
double shade_tolerance(float shininess) { return kTolerance + double(shininess) * std::ldexp(1.0, -21); }

// A 64 x 32 map: smooth sky, noise a texel wide (so a misplaced texel shows), and a 3 x 3 sun
// that the light search finds.
glance::Image test_map() {
    glance::Image map(64, 32, 3);
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> noise(0.0f, 0.5f);
    for (int j = 0; j < map.height; ++j)
        for (int i = 0; i < map.width; ++i)
            for (int c = 0; c < 3; ++c)
                map.at(i, j)[c] =
                    0.2f + 0.1f * float(c) + 0.6f * float(map.height - j) / float(map.height) + noise(rng);
    for (int j = 5; j < 8; ++j)
        for (int i = 40; i < 43; ++i)
            for (int c = 0; c < 3; ++c) map.at(i, j)[c] = 200.0f;
    return map;
}

// Unit directions: a Fibonacci sphere, the axes and poles, and the seam u = 0/1 (map-space -X)
// approached from both sides, turned into world space by the map's rotation.
std::vector<glm::vec3> test_directions(float rotate_deg) {
    std::vector<glm::vec3> d;
    constexpr int n = 2000;
    for (int i = 0; i < n; ++i) {
        const float y = 1.0f - 2.0f * (float(i) + 0.5f) / float(n), r = std::sqrt(1.0f - y * y);
        const float phi = 2.399963f * float(i);
        d.emplace_back(r * std::cos(phi), y, r * std::sin(phi));
    }
    const float a = glance::radians(rotate_deg);
    for (glm::vec3 m :
         {glm::vec3(1, 0, 0), glm::vec3(-1, 0, 0), glm::vec3(0, 1, 0), glm::vec3(0, -1, 0), glm::vec3(0, 0, 1),
          glm::vec3(0, 0, -1), glm::vec3(-1, 0.3f, 1e-4f), glm::vec3(-1, 0.3f, -1e-4f), glm::vec3(-1, -0.5f, 1e-7f),
          glm::vec3(-1, -0.5f, -1e-7f), glm::vec3(-1, 0.8f, 0)})
        d.push_back(glance::rotate_y(glm::normalize(m), std::cos(a), std::sin(a)));
    return d;
}

struct MaxError {
    double error = 0.0; ///< |GLSL - C++| / max(1, |C++|)
    std::string where;
    void add(double gpu, double cpu, const std::string& at) {
        const double e = std::isnan(gpu) != std::isnan(cpu) ? std::numeric_limits<double>::infinity()
                                                            : std::abs(gpu - cpu) / std::max(1.0, std::abs(cpu));
        if (e > error || where.empty()) error = e, where = at;
    }
};

std::string vec(glm::vec3 v) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "(%.9g, %.9g, %.9g)", v.x, v.y, v.z);
    return buf;
}

// Renders `main` (after the version file, fresnel.glsl, envmap.glsl and shading.glsl) once per
// texel of the inputs (RGBA32F textures u_in0, u_in1, ..., one row) and gives the outputs.
class Evaluator {
  public:
    Evaluator(const std::string& main, int count) : count_(count), target_(count, 1) {
        program_ =
            gltest::fullscreen_program(gltest::shader_sources({"fresnel.glsl", "envmap.glsl", "shading.glsl"}, main));
        glUseProgram(program_);
    }
    ~Evaluator() {
        for (GLuint t : textures_) glDeleteTextures(1, &t);
        glDeleteProgram(program_);
    }
    GLuint program() const { return program_; }
    void input(int unit, const std::vector<glm::vec4>& texels) {
        glActiveTexture(GLenum(GL_TEXTURE0 + unit));
        textures_.push_back(gltest::float_texture(count_, 1, 4, &texels[0].x));
        glUniform1i(gltest::location(program_, "u_in" + std::to_string(unit)), unit);
    }
    std::vector<glm::vec4> run() {
        gltest::draw_fullscreen();
        const std::vector<float> p = target_.read();
        std::vector<glm::vec4> out(p.size() / 4);
        for (std::size_t i = 0; i < out.size(); ++i) out[i] = {p[4 * i], p[4 * i + 1], p[4 * i + 2], p[4 * i + 3]};
        return out;
    }

  private:
    int count_;
    gltest::FloatTarget target_;
    GLuint program_ = 0;
    std::vector<GLuint> textures_;
};

using GlslShading = gltest::GlTest;

// env_radiance of envmap.glsl (texelFetch bilinear, wrapping in u) against Environment::radiance,
// for a map unturned and turned, across the seam and at the poles.
TEST_F(GlslShading, EnvRadianceMatchesEnvironment) {
    for (float rotate_deg : {0.0f, 37.5f}) {
        const glance::Environment env(test_map(), rotate_deg, "test");
        const glance::Image& map = env.image();
        const std::vector<glm::vec3> dirs = test_directions(rotate_deg);
        const std::string main = "uniform sampler2D u_in0;\n"
                                 "uniform sampler2D u_env;\n"
                                 "uniform float u_map_cos, u_map_sin;\n"
                                 "layout(location = 0) out vec4 result;\n"
                                 "void main() {\n"
                                 "    vec3 d = texelFetch(u_in0, ivec2(gl_FragCoord.xy), 0).xyz;\n"
                                 "    result = vec4(env_radiance(u_env, u_map_cos, u_map_sin, d), 0.0);\n"
                                 "}\n";
        Evaluator gpu(main, int(dirs.size()));
        std::vector<glm::vec4> in;
        for (glm::vec3 d : dirs) in.emplace_back(d, 0.0f);
        gpu.input(0, in);
        glActiveTexture(GL_TEXTURE3);
        const GLuint env_texture = gltest::float_texture(map.width, map.height, 3, map.pixels.data());
        glUniform1i(gltest::location(gpu.program(), "u_env"), 3);
        glUniform1f(gltest::location(gpu.program(), "u_map_cos"), std::cos(-env.rotation()));
        glUniform1f(gltest::location(gpu.program(), "u_map_sin"), std::sin(-env.rotation()));
        const std::vector<glm::vec4> out = gpu.run();
        MaxError worst;
        for (std::size_t i = 0; i < dirs.size(); ++i) {
            const glm::vec3 cpu = env.radiance(dirs[i]);
            for (int c = 0; c < 3; ++c)
                worst.add(out[i][c], cpu[c],
                          "direction " + vec(dirs[i]) + ", GLSL " + vec(out[i]) + ", C++ " + vec(cpu));
        }
        std::printf("env_radiance, map turned %g deg: worst relative difference %.3g at %s\n", rotate_deg, worst.error,
                    worst.where.c_str());
        EXPECT_LE(worst.error, kTolerance) << "map turned " << rotate_deg << " deg: " << worst.where;
        glDeleteTextures(1, &env_texture);
    }
}

// sh_irradiance(ambient_sh, rotate_y(n, map_cos, map_sin)) against Environment::ambient_irradiance.
TEST_F(GlslShading, ShIrradianceMatchesEnvironment) {
    const glance::Environment env(test_map(), 37.5f, "test");
    const std::vector<glm::vec3> normals = test_directions(37.5f);
    glance::ShadingInputs inputs;
    inputs.ambient_sh = env.ambient_sh().coeffs;
    inputs.map_cos = std::cos(-env.rotation());
    inputs.map_sin = std::sin(-env.rotation());
    const std::string main = "uniform sampler2D u_in0;\n"
                             "uniform vec3 u_sh[9];\n"
                             "uniform float u_map_cos, u_map_sin;\n"
                             "layout(location = 0) out vec4 result;\n"
                             "void main() {\n"
                             "    vec3 n = texelFetch(u_in0, ivec2(gl_FragCoord.xy), 0).xyz;\n"
                             "    result = vec4(sh_irradiance(u_sh, rotate_y(n, u_map_cos, u_map_sin)), 0.0);\n"
                             "}\n";
    Evaluator gpu(main, int(normals.size()));
    std::vector<glm::vec4> in;
    for (glm::vec3 n : normals) in.emplace_back(n, 0.0f);
    gpu.input(0, in);
    glUniform3fv(gltest::location(gpu.program(), "u_sh"), 9, &inputs.ambient_sh[0].x);
    glUniform1f(gltest::location(gpu.program(), "u_map_cos"), inputs.map_cos);
    glUniform1f(gltest::location(gpu.program(), "u_map_sin"), inputs.map_sin);
    const std::vector<glm::vec4> out = gpu.run();
    MaxError worst;
    for (std::size_t i = 0; i < normals.size(); ++i) {
        const glm::vec3 cpu = env.ambient_irradiance(normals[i]);
        for (int c = 0; c < 3; ++c)
            worst.add(out[i][c], cpu[c], "normal " + vec(normals[i]) + ", GLSL " + vec(out[i]) + ", C++ " + vec(cpu));
    }
    std::printf("sh_irradiance: worst relative difference %.3g at %s\n", worst.error, worst.where.c_str());
    EXPECT_LE(worst.error, kTolerance) << worst.where;
}

// shade() of shading.glsl, with ShadingInputs from resolve_shading uploaded as the uniform struct
// (docs/GLSL.md), against shade() of glance/render/shading.h: random normals and views (n toward the
// viewer), Env(r) values and light visibilities, for looks that reach every branch (a dielectric
// and a conductor, s = 0, kd = ks = 0, the light behind the surface).
TEST_F(GlslShading, ShadeMatchesShadingH) {
    const glance::Environment env(test_map(), 37.5f, "test");
    std::vector<std::pair<std::string, glance::Look>> looks(5);
    looks[0].first = "default look (schlick, glass)";
    looks[1].first = "gold, f82-tint";
    looks[1].second.material.surface =
        glance::ConductorIndex{glance::find_material("gold").eta, glance::find_material("gold").k};
    looks[1].second.fresnel = glance::parse_fresnel_model("f82-tint");
    looks[2].first = "exact, s = 0";
    looks[2].second.fresnel = glance::parse_fresnel_model("exact");
    looks[2].second.material.shininess = 0.0f;
    looks[3].first = "kd = ks = 0, cook-torrance";
    looks[3].second.material.diffuse = looks[3].second.material.specular = glm::vec3(0.0f);
    looks[3].second.fresnel = glance::parse_fresnel_model("cook-torrance");
    looks[4].first = "inside glass, schlick:0.8";
    looks[4].second.material.surface = glance::DielectricIndex{1.0f / 1.5f};
    looks[4].second.fresnel = glance::parse_fresnel_model("schlick:0.8");

    constexpr int kSamples = 4096;
    std::mt19937 rng(11);
    std::normal_distribution<float> gauss;
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    const auto direction = [&] { return glm::normalize(glm::vec3(gauss(rng), gauss(rng), gauss(rng))); };
    std::vector<glm::vec4> nv(kSamples), vv(kSamples), ev(kSamples);
    for (int i = 0; i < kSamples; ++i) {
        glm::vec3 n = direction(), v = direction();
        if (glm::dot(n, v) < 0.0f) n = -n;
        nv[std::size_t(i)] = glm::vec4(n, i % 3 == 0 ? 1.0f : i % 3 == 1 ? 0.0f : unit(rng));
        vv[std::size_t(i)] = glm::vec4(v, 0.0f);
        ev[std::size_t(i)] = glm::vec4(10.0f * unit(rng), unit(rng), 0.1f * unit(rng), 0.0f);
    }
    const std::string main = "uniform sampler2D u_in0, u_in1, u_in2; // (n, visibility), v, Env(r)\n"
                             "uniform ShadingInputs u_shading;\n"
                             "layout(location = 0) out vec4 result;\n"
                             "void main() {\n"
                             "    ivec2 at = ivec2(gl_FragCoord.xy);\n"
                             "    vec4 n = texelFetch(u_in0, at, 0);\n"
                             "    vec3 v = texelFetch(u_in1, at, 0).xyz, env_at_r = texelFetch(u_in2, at, 0).xyz;\n"
                             "    result = vec4(shade(u_shading, n.xyz, v, env_at_r, n.w), 0.0);\n"
                             "}\n";
    Evaluator gpu(main, kSamples);
    gpu.input(0, nv);
    gpu.input(1, vv);
    gpu.input(2, ev);
    for (const auto& [name, look] : looks) {
        const glance::ShadingInputs inputs = glance::resolve_shading(look, env);
        gltest::set_uniform(gpu.program(), "u_shading", inputs);
        const std::vector<glm::vec4> out = gpu.run();
        MaxError worst;
        for (std::size_t i = 0; i < out.size(); ++i) {
            const glm::vec3 n(nv[i]), v(vv[i]), e(ev[i]);
            const glm::vec3 cpu = glance::shade(inputs, n, v, e, nv[i].w);
            for (int c = 0; c < 3; ++c)
                worst.add(out[i][c], cpu[c],
                          "n " + vec(n) + ", v " + vec(v) + ", GLSL " + vec(out[i]) + ", C++ " + vec(cpu));
        }
        std::printf("shade, %s: worst relative difference %.3g (tolerance %.3g) at %s\n", name.c_str(), worst.error,
                    shade_tolerance(inputs.shininess), worst.where.c_str());
        EXPECT_LE(worst.error, shade_tolerance(inputs.shininess)) << name << ": " << worst.where;
    }
}

// shade_layers() and shade_layers_polarized() of shading.glsl against shading.h's: each layer
// (Blinn-Phong, mirror) on its own, one draw per layer (u_layer), with ShadingInputs uploaded as
// the backend does. Random normals, views, Env(r) values, visibilities and polarizer axes (from
// polarizer_axis of a random camera and angle, as a pass gives them); looks with an s/p split
// (exact on glass, inside glass past the critical angle, a conductor) and without ({F, F}:
// schlick, f82-tint), so the filter's cos^2 alpha / sin^2 alpha split and its 1/2 both show.
TEST_F(GlslShading, LayersMatchShadingH) {
    const glance::Environment env(test_map(), 37.5f, "test");
    std::vector<std::pair<std::string, glance::Look>> looks(5);
    looks[0].first = "exact, glass";
    looks[0].second.fresnel = glance::parse_fresnel_model("exact");
    looks[1].first = "exact, inside glass";
    looks[1].second.material.surface = glance::DielectricIndex{1.0f / 1.5f};
    looks[1].second.fresnel = glance::parse_fresnel_model("exact");
    looks[2].first = "gold, conductor";
    looks[2].second.material.surface =
        glance::ConductorIndex{glance::find_material("gold").eta, glance::find_material("gold").k};
    looks[2].second.fresnel = glance::parse_fresnel_model("conductor");
    looks[3].first = "default look (schlick, glass)";
    looks[4].first = "copper, f82-tint";
    looks[4].second.material.surface =
        glance::ConductorIndex{glance::find_material("copper").eta, glance::find_material("copper").k};
    looks[4].second.fresnel = glance::parse_fresnel_model("f82-tint");

    constexpr int kSamples = 4096;
    std::mt19937 rng(13);
    std::normal_distribution<float> gauss;
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    const auto direction = [&] { return glm::normalize(glm::vec3(gauss(rng), gauss(rng), gauss(rng))); };
    std::vector<glm::vec4> nv(kSamples), vv(kSamples), ev(kSamples), av(kSamples);
    for (int i = 0; i < kSamples; ++i) {
        glm::vec3 n = direction(), v = direction();
        if (glm::dot(n, v) < 0.0f) n = -n;
        if (i % 64 == 0) n = v; // normal incidence: n x v = 0, alpha does not matter
        const glm::vec3 right = glm::normalize(glm::cross(direction(), v)), up = glm::cross(v, right);
        const float theta = 6.2831853f * unit(rng);
        const glm::vec3 axis = glance::polarizer_axis(right, up, v, std::cos(theta), std::sin(theta));
        nv[std::size_t(i)] = glm::vec4(n, i % 3 == 0 ? 1.0f : i % 3 == 1 ? 0.0f : unit(rng));
        vv[std::size_t(i)] = glm::vec4(v, 0.0f);
        ev[std::size_t(i)] = glm::vec4(10.0f * unit(rng), unit(rng), 0.1f * unit(rng), 0.0f);
        av[std::size_t(i)] = glm::vec4(axis, 0.0f);
    }
    const std::string main =
        "uniform sampler2D u_in0, u_in1, u_in2, u_in3; // (n, visibility), v, Env(r), the polarizer's axis\n"
        "uniform ShadingInputs u_shading;\n"
        "uniform int u_polarized, u_layer; // 1: shade_layers_polarized; 0: the Blinn-Phong layer, 1: the mirror\n"
        "layout(location = 0) out vec4 result;\n"
        "void main() {\n"
        "    ivec2 at = ivec2(gl_FragCoord.xy);\n"
        "    vec4 n = texelFetch(u_in0, at, 0);\n"
        "    vec3 v = texelFetch(u_in1, at, 0).xyz, env_at_r = texelFetch(u_in2, at, 0).xyz;\n"
        "    vec3 axis = texelFetch(u_in3, at, 0).xyz;\n"
        "    ShadedLayers l;\n"
        "    if (u_polarized == 1) l = shade_layers_polarized(u_shading, n.xyz, v, env_at_r, n.w, axis);\n"
        "    else l = shade_layers(u_shading, n.xyz, v, env_at_r, n.w);\n"
        "    result = vec4(u_layer == 0 ? l.blinn_phong : l.mirror, 0.0);\n"
        "}\n";
    Evaluator gpu(main, kSamples);
    gpu.input(0, nv);
    gpu.input(1, vv);
    gpu.input(2, ev);
    gpu.input(3, av);
    for (const auto& [name, look] : looks) {
        const glance::ShadingInputs inputs = glance::resolve_shading(look, env);
        gltest::set_uniform(gpu.program(), "u_shading", inputs);
        for (const bool polarized : {false, true})
            for (const int layer : {0, 1}) {
                glUniform1i(gltest::location(gpu.program(), "u_polarized"), polarized ? 1 : 0);
                glUniform1i(gltest::location(gpu.program(), "u_layer"), layer);
                const std::vector<glm::vec4> out = gpu.run();
                MaxError worst;
                double largest = 0.0; // the layer's largest value: a layer that is 0 everywhere tests nothing
                for (std::size_t i = 0; i < out.size(); ++i) {
                    const glm::vec3 n(nv[i]), v(vv[i]), e(ev[i]), axis(av[i]);
                    const glance::ShadedLayers l = polarized
                                                       ? glance::shade_layers_polarized(inputs, n, v, e, nv[i].w, axis)
                                                       : glance::shade_layers(inputs, n, v, e, nv[i].w);
                    const glm::vec3 cpu = layer == 0 ? l.blinn_phong : l.mirror;
                    for (int c = 0; c < 3; ++c) {
                        largest = std::max(largest, double(cpu[c]));
                        worst.add(out[i][c], cpu[c],
                                  "n " + vec(n) + ", v " + vec(v) + ", axis " + vec(axis) + ", GLSL " + vec(out[i]) +
                                      ", C++ " + vec(cpu));
                    }
                }
                const std::string what = std::string(polarized ? "shade_layers_polarized" : "shade_layers") + ", " +
                                         (layer == 0 ? "blinn_phong" : "mirror") + ", " + name;
                std::printf("%s: worst relative difference %.3g (tolerance %.3g) at %s\n", what.c_str(), worst.error,
                            shade_tolerance(inputs.shininess), worst.where.c_str());
                EXPECT_GT(largest, 0.0) << what;
                EXPECT_LE(worst.error, shade_tolerance(inputs.shininess)) << what << ": " << worst.where;
            }
    }
}

// example.vert and example.frag compile and link as docs/GLSL.md concatenates them, and every
// uniform it lists is there.
TEST_F(GlslShading, ExampleProgramLinksWithItsUniforms) {
    const GLuint program = gltest::link_program(
        gltest::compile(GL_VERTEX_SHADER, gltest::shader_sources({"example.vert"})),
        gltest::compile(GL_FRAGMENT_SHADER,
                        gltest::shader_sources({"fresnel.glsl", "envmap.glsl", "shading.glsl", "example.frag"})));
    glUseProgram(program);
    for (const char* name : {"u_model", "u_normal_matrix", "u_view_projection", "u_env", "u_camera_position"})
        EXPECT_GE(glGetUniformLocation(program, name), 0) << name;
    const glance::Environment env(test_map(), 0.0f, "test");
    EXPECT_NO_THROW(gltest::set_uniform(program, "u_shading", glance::resolve_shading(glance::Look{}, env)));
    EXPECT_EQ(glGetAttribLocation(program, "a_position"), 0);
    EXPECT_EQ(glGetAttribLocation(program, "a_normal"), 1);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    glDeleteProgram(program);
}

} // namespace
