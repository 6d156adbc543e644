// shaders/fresnel.glsl against include/glance/fresnel/fresnel.h and the registry's dispatch
// (glance/fresnel/fresnel_model.h): the GL implementation evaluates every form over a grid of cos theta
// x surfaces x parameters into an RGBA32F framebuffer, read back with glReadPixels(GL_FLOAT),
// and each value must be within 1e-5 of the C++ in float. The inputs reach the shader as the
// bits the C++ gets (RGBA32F textures read with texelFetch).
#include "gl_harness.h"

#include <glance/fresnel/fresnel.h>
#include <glance/fresnel/fresnel_model.h>
#include <glance/fresnel/materials.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace {

namespace fr = glance::fresnel;
using glance::ChannelInterface;
using glance::FresnelModel;

constexpr double kTolerance = 1e-5;
constexpr int kGrid = 257;       // cos theta = -1, -1 + 1/128, ..., 1: exact in float, with 0 and +-1
constexpr int kNearCritical = 5; // the float cosine nearest the critical angle and two ulps each side
constexpr int kColumns = kGrid + kNearCritical;

std::string num(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.9g", v);
    return buf;
}

// One row of the grid: one channel of a surface, as the registry builds it, and the model's
// parameter (F90, tint or K).
struct Row {
    ChannelInterface<float> s;
    float param;
    std::string label;
};

std::vector<Row> grid_rows() {
    const float etas[] = {0.001f,  0.1f,   0.5f, 1.0f / 1.5f, 0.6667f, 0.9999f, 1.0f,
                          1.0001f, 1.333f, 1.5f, 2.4f,        10.0f,   1000.0f};
    const float f0s[] = {0.0f, 0.04f, 0.5f, 0.99f};
    const float params[] = {0.0f, 0.37f, 1.0f};
    std::vector<Row> rows;
    const auto add = [&](const glance::Interface& in, int channel, const std::string& label) {
        for (float p : params) rows.push_back({glance::channel(in, channel), p, label + ", param " + num(p)});
    };
    for (float eta : etas) add(glance::dielectric_interface(eta), 0, "eta " + num(eta));
    for (float f0 : f0s) add(glance::dielectric_interface_from_f0(f0), 0, "given F0 " + num(f0));
    for (const char* metal : {"gold", "silver", "copper", "aluminium"}) {
        const glance::OpticalMaterial& m = glance::find_material(metal);
        const glance::Interface in = glance::conductor_interface(m.eta, m.k);
        for (int c = 0; c < 3; ++c) add(in, c, std::string(metal) + " " + "RGB"[c]);
    }
    return rows;
}

// The grid, then the float cosines around where TIR begins for this eta: +sqrt(1 - eta^2) for
// eta < 1, -sqrt(1 - 1/eta^2) for eta > 1 (arrival from the denser side), 0 (and the two
// smallest denormals each side) for eta = 1.
std::array<float, kColumns> cosines(float eta) {
    std::array<float, kColumns> c{};
    for (int i = 0; i < kGrid; ++i) c[std::size_t(i)] = float(i - 128) / 128.0f;
    const double e = eta < 1.0f ? double(eta) : 1.0 / double(eta);
    const float critical = float(std::sqrt(1.0 - e * e)) * (eta > 1.0f ? -1.0f : 1.0f);
    float below = critical, above = critical;
    for (int k = 0; k < kNearCritical / 2; ++k) {
        below = std::nextafter(below, -2.0f);
        above = std::nextafter(above, 2.0f);
    }
    for (int k = 0; k < kNearCritical; ++k) {
        c[std::size_t(kGrid + k)] = below;
        below = std::nextafter(below, 2.0f);
    }
    return c;
}

// Each pass writes four values per texel: its GLSL expression over (c, eta, k, f0, param, s) in
// kForms, the same in C++ in evaluate() below, case for case. sp2 and f_sp spread a Polarized
// into the vec4. An empty name is an unused channel.
struct Form {
    std::array<const char*, 4> names;
    const char* glsl;
};
// One form a line, GLSL beside C++ (clang-format would break them).
// clang-format off
const Form kForms[] = {
    {{"clamp_cos", "refracted_cos", "is_tir", "f0_from_ior"},
     "vec4(clamp_cos(c), refracted_cos(c, eta), is_tir(c, eta) ? 1.0 : 0.0, f0_from_ior(eta))"},
    {{"dielectric_sp.s", "dielectric_sp.p", "dielectric", "cook_torrance"},
     "sp2(dielectric_sp(c, eta), dielectric(c, eta), cook_torrance(c, eta))"},
    {{"dielectric_sp(n1,n2).s", "dielectric_sp(n1,n2).p", "dielectric(n1,n2)", "ior_from_f0"},
     "sp2(dielectric_sp(c, 1.333, eta), dielectric(c, 1.333, eta), ior_from_f0(f0))"},
    {{"schlick(f0,c)", "schlick(f0,f90,c)", "schlick_dielectric(c,eta)", "schlick_dielectric(c,eta,f90)"},
     "vec4(schlick(f0, c), schlick(f0, param, c), schlick_dielectric(c, eta), schlick_dielectric(c, eta, param))"},
    {{"conductor_sp.s", "conductor_sp.p", "conductor", "conductor_f0"},
     "sp2(conductor_sp(c, eta, k), conductor(c, eta, k), conductor_f0(eta, k))"},
    {{"f82_tint", "f82_dip", "f82_weight", ""},
     "vec4(f82_tint(f0, param, c), f82_dip(c), f82_weight(f0, param), 0.0)"},
    {{"reflectance(constant)", "reflectance_sp(constant).s", "reflectance_sp(constant).p", ""},
     "f_sp(reflectance(FRESNEL_MODEL_CONSTANT, param, s, c), reflectance_sp(FRESNEL_MODEL_CONSTANT, param, s, c))"},
    {{"reflectance(exact)", "reflectance_sp(exact).s", "reflectance_sp(exact).p", ""},
     "f_sp(reflectance(FRESNEL_MODEL_EXACT, param, s, c), reflectance_sp(FRESNEL_MODEL_EXACT, param, s, c))"},
    {{"reflectance(cook-torrance)", "reflectance_sp(cook-torrance).s", "reflectance_sp(cook-torrance).p", ""},
     "f_sp(reflectance(FRESNEL_MODEL_COOK_TORRANCE, param, s, c), reflectance_sp(FRESNEL_MODEL_COOK_TORRANCE, param, s, c))"},
    {{"reflectance(schlick)", "reflectance_sp(schlick).s", "reflectance_sp(schlick).p", ""},
     "f_sp(reflectance(FRESNEL_MODEL_SCHLICK, param, s, c), reflectance_sp(FRESNEL_MODEL_SCHLICK, param, s, c))"},
    {{"reflectance(conductor)", "reflectance_sp(conductor).s", "reflectance_sp(conductor).p", ""},
     "f_sp(reflectance(FRESNEL_MODEL_CONDUCTOR, param, s, c), reflectance_sp(FRESNEL_MODEL_CONDUCTOR, param, s, c))"},
    {{"reflectance(f82-tint)", "reflectance_sp(f82-tint).s", "reflectance_sp(f82-tint).p", ""},
     "f_sp(reflectance(FRESNEL_MODEL_F82_TINT, param, s, c), reflectance_sp(FRESNEL_MODEL_F82_TINT, param, s, c))"},
    {{"FRESNEL_MODEL_CONSTANT", "FRESNEL_MODEL_EXACT", "FRESNEL_MODEL_COOK_TORRANCE", "FRESNEL_MODEL_SCHLICK"},
     "vec4(FRESNEL_MODEL_CONSTANT, FRESNEL_MODEL_EXACT, FRESNEL_MODEL_COOK_TORRANCE, FRESNEL_MODEL_SCHLICK)"},
    {{"FRESNEL_MODEL_CONDUCTOR", "FRESNEL_MODEL_F82_TINT", "kF82Cos", ""},
     "vec4(FRESNEL_MODEL_CONDUCTOR, FRESNEL_MODEL_F82_TINT, kF82Cos, 0.0)"},
};
constexpr int kFormCount = int(std::size(kForms));

template <class T> std::array<T, 4> evaluate(int form, T c, const ChannelInterface<T>& s, T param) {
    const T eta = s.eta, k = s.k, f0 = s.f0;
    const auto sp2 = [](fr::Polarized<T> r, T a, T b) { return std::array<T, 4>{r.s, r.p, a, b}; };
    const auto model = [&](FresnelModel m) {
        const fr::Polarized<T> r = glance::reflectance_sp(m, param, s, c);
        return std::array<T, 4>{glance::reflectance(m, param, s, c), r.s, r.p, T(0)};
    };
    switch (form) {
    case 0: return {fr::clamp_cos(c), fr::refracted_cos(c, eta), fr::is_tir(c, eta) ? T(1) : T(0), fr::f0_from_ior(eta)};
    case 1: return sp2(fr::dielectric_sp(c, eta), fr::dielectric(c, eta), fr::cook_torrance(c, eta));
    case 2: return sp2(fr::dielectric_sp(c, T(1.333f), eta), fr::dielectric(c, T(1.333f), eta), fr::ior_from_f0(f0));
    case 3: return {fr::schlick(f0, c), fr::schlick(f0, param, c), fr::schlick_dielectric(c, eta), fr::schlick_dielectric(c, eta, param)};
    case 4: return sp2(fr::conductor_sp(c, eta, k), fr::conductor(c, eta, k), fr::conductor_f0(eta, k));
    case 5: return {fr::f82_tint(f0, param, c), fr::f82_dip(c), fr::f82_weight(f0, param), T(0)};
    case 6: return model(FresnelModel::Constant);
    case 7: return model(FresnelModel::Exact);
    case 8: return model(FresnelModel::CookTorrance);
    case 9: return model(FresnelModel::Schlick);
    case 10: return model(FresnelModel::Conductor);
    case 11: return model(FresnelModel::F82Tint);
    case 12: return {T(int(FresnelModel::Constant)), T(int(FresnelModel::Exact)), T(int(FresnelModel::CookTorrance)), T(int(FresnelModel::Schlick))};
    case 13: return {T(int(FresnelModel::Conductor)), T(int(FresnelModel::F82Tint)), T(fr::kF82Cos), T(0)};
    }
    return {};
}
// clang-format on

std::string forms_shader() {
    std::string main = "uniform sampler2D u_surface; // per texel: cos_i, eta, k, f0\n"
                       "uniform sampler2D u_choice;  // per texel: param, conductor, f0_given\n"
                       "uniform int u_form;\n"
                       "layout(location = 0) out vec4 result;\n"
                       "vec4 sp2(Polarized r, float a, float b) { return vec4(r.s, r.p, a, b); }\n"
                       "vec4 f_sp(float f, Polarized r) { return vec4(f, r.s, r.p, 0.0); }\n"
                       "void main() {\n"
                       "    ivec2 at = ivec2(gl_FragCoord.xy);\n"
                       "    vec4 a = texelFetch(u_surface, at, 0), b = texelFetch(u_choice, at, 0);\n"
                       "    float c = a.x, eta = a.y, k = a.z, f0 = a.w, param = b.x;\n"
                       "    ChannelInterface s = ChannelInterface(b.y != 0.0, b.z != 0.0, eta, k, f0);\n"
                       "    switch (u_form) {\n";
    for (int f = 0; f < kFormCount; ++f)
        main += "    case " + std::to_string(f) + ": result = " + kForms[f].glsl + "; break;\n";
    main += "    default: result = vec4(-1.0);\n    }\n}\n";
    return main;
}

// Quantities that are not reflectances (an index up to 1000, the F82 weight up to ~18) are held
// to 1e-5 relative; everything in [0, 1] to 1e-5 absolute.
double scale(const std::string& name, double expected) {
    return name == "ior_from_f0" || name == "f82_weight" ? std::max(1.0, std::abs(expected)) : 1.0;
}

// The conditioning: how far the exact value (the C++ in double) moves while cos theta moves by
// up to 2 float ulps either way, which no float evaluation can resolve. Below 1e-5 everywhere
// but within a few ulps of a critical angle, where F ~ 1 - K sqrt(cos - cos_critical).
std::array<double, 4> conditioning(int form, float c, const ChannelInterface<double>& s, float param) {
    const std::array<double, 4> at = evaluate<double>(form, c, s, param);
    std::array<double, 4> range{};
    float lo = c, hi = c;
    for (int step = 0; step < 2; ++step) {
        lo = std::nextafter(lo, -2.0f);
        hi = std::nextafter(hi, 2.0f);
        for (float near : {lo, hi}) {
            const std::array<double, 4> v = evaluate<double>(form, near, s, param);
            for (std::size_t ch = 0; ch < 4; ++ch) range[ch] = std::max(range[ch], std::abs(v[ch] - at[ch]));
        }
    }
    return range;
}

// One value compared: GLSL, the C++ in float (the reference), the C++ in double (the exact
// value), and the conditioning there.
struct Sample {
    float gpu = 0.0f, cpu = 0.0f;
    double exact = 0.0, conditioning = 0.0;
    float c = 0.0f;
    std::string where;
};
std::string describe(const Sample& s) {
    return s.where + ", cos " + num(s.c) + ": GLSL " + num(s.gpu) + ", C++ float " + num(s.cpu) + ", double " +
           num(s.exact);
}

double difference(double a, double b) {
    if (std::isnan(a) && std::isnan(b)) return 0.0;
    return std::isnan(a) || std::isnan(b) ? std::numeric_limits<double>::infinity() : std::abs(a - b);
}

// Per form. The GLSL is the C++'s expression in float; the two differ only in rounding, which
// GLSL leaves to the compiler (no `precise` before GLSL 4.00: Mesa rewrites (a + b) - 1 as
// b + (a - 1), for one). A value passes within 1e-5 of the C++ in float; or, where float
// rounding matters more than that, when the GLSL is no further from the exact value than float
// allows there: the C++ float's own error, or the conditioning, whichever is larger, plus 1e-5.
// Such values are counted and reported; any other value fails.
struct Summary {
    long long count = 0, float_limited = 0;
    double worst = -1.0, worst_within = 0.0; ///< of all values; of those within 1e-5
    Sample worst_at;
    std::vector<Sample> failures;
    void add(const std::string& name, const Sample& s) {
        ++count;
        const double diff = difference(s.gpu, s.cpu), strict = kTolerance * scale(name, s.cpu);
        const double float_error = std::max(difference(s.cpu, s.exact), s.conditioning);
        if (diff <= strict)
            worst_within = std::max(worst_within, diff);
        else if (difference(s.gpu, s.exact) <= strict + float_error)
            ++float_limited;
        else
            failures.push_back(s);
        if (diff > worst) worst = diff, worst_at = s;
    }
};

void report(const std::map<std::string, Summary>& forms, const char* title) {
    std::printf("%s: worst |GLSL - C++ float| per form, where, and the C++ in double there\n", title);
    for (const auto& [name, f] : forms) {
        std::string note;
        if (f.float_limited)
            note += "  [" + std::to_string(f.float_limited) +
                    " beyond 1e-5, within float's error there; all others within " + num(f.worst_within) + "]";
        if (!f.failures.empty()) note += "  <- " + std::to_string(f.failures.size()) + " FAIL";
        std::printf("  %-32s %9.3g  %s%s\n", name.c_str(), f.worst, describe(f.worst_at).c_str(), note.c_str());
    }
}

void expect_within_tolerance(const std::map<std::string, Summary>& forms) {
    for (const auto& [name, f] : forms) {
        std::string first;
        for (std::size_t i = 0; i < f.failures.size() && i < 5; ++i)
            first += "\n  " + describe(f.failures[i]) + " (conditioning " + num(f.failures[i].conditioning) + ")";
        EXPECT_TRUE(f.failures.empty()) << name << ": " << f.failures.size() << " of " << f.count
                                        << " values differ from the C++ by more than " << kTolerance << first;
    }
}

using GlslFresnel = gltest::GlTest;

TEST_F(GlslFresnel, EveryFormMatchesFresnelH) {
    const std::vector<Row> rows = grid_rows();
    const int height = int(rows.size());
    std::vector<float> surface, choice;
    for (const Row& r : rows)
        for (float c : cosines(r.s.eta)) {
            surface.insert(surface.end(), {c, r.s.eta, r.s.k, r.s.f0});
            choice.insert(choice.end(), {r.param, r.s.conductor ? 1.0f : 0.0f, r.s.f0_given ? 1.0f : 0.0f, 0.0f});
        }

    const GLuint program = gltest::fullscreen_program(gltest::shader_sources({"fresnel.glsl"}, forms_shader()));
    glUseProgram(program);
    glActiveTexture(GL_TEXTURE0);
    const GLuint surface_texture = gltest::float_texture(kColumns, height, 4, surface.data());
    glActiveTexture(GL_TEXTURE1);
    const GLuint choice_texture = gltest::float_texture(kColumns, height, 4, choice.data());
    glUniform1i(gltest::location(program, "u_surface"), 0);
    glUniform1i(gltest::location(program, "u_choice"), 1);
    gltest::FloatTarget target(kColumns, height);
    std::printf("GL: %s\n", context_.renderer().c_str());

    std::map<std::string, Summary> forms;
    for (int f = 0; f < kFormCount; ++f) {
        glUniform1i(gltest::location(program, "u_form"), f);
        gltest::draw_fullscreen();
        const std::vector<float> pixels = target.read();
        for (int j = 0; j < height; ++j) {
            const Row& r = rows[std::size_t(j)];
            const ChannelInterface<double> sd{r.s.conductor, r.s.f0_given, r.s.eta, r.s.k, r.s.f0};
            const std::array<float, kColumns> cos = cosines(r.s.eta);
            for (int i = 0; i < kColumns; ++i) {
                const float c = cos[std::size_t(i)];
                const std::array<float, 4> cpu = evaluate<float>(f, c, r.s, r.param);
                const std::array<double, 4> exact = evaluate<double>(f, c, sd, r.param);
                const std::array<double, 4> cond = conditioning(f, c, sd, r.param);
                for (std::size_t ch = 0; ch < 4; ++ch) {
                    const std::string name = kForms[f].names[ch];
                    if (name.empty()) continue;
                    const float gpu = pixels[(std::size_t(j) * kColumns + std::size_t(i)) * 4 + ch];
                    forms[name].add(
                        name, {gpu, cpu[ch], exact[ch], cond[ch], c, r.label + (i >= kGrid ? " (near critical)" : "")});
                }
            }
        }
    }
    report(forms, "fresnel.glsl");
    expect_within_tolerance(forms);
    glDeleteTextures(1, &surface_texture);
    glDeleteTextures(1, &choice_texture);
    glDeleteProgram(program);
}

// reflectance(FresnelParams, c) per RGB channel, with the params uploaded as the uniform struct
// (docs/GLSL.md) from resolve_fresnel over the registry's grammar: every model that applies to
// each surface, with and without its parameter.
TEST_F(GlslFresnel, RgbDispatchMatchesRegistry) {
    const auto metal = [](const char* name) {
        const glance::OpticalMaterial& m = glance::find_material(name);
        return glance::conductor_interface(m.eta, m.k);
    };
    const std::pair<const char*, glance::Interface> surfaces[] = {
        {"glass", glance::dielectric_interface(1.5f)},
        {"inside glass", glance::dielectric_interface(1.0f / 1.5f)},
        {"water", glance::dielectric_interface(1.333f)},
        {"F0 0.04", glance::dielectric_interface_from_f0(0.04f)},
        {"gold", metal("gold")},
        {"silver", metal("silver")},
        {"copper", metal("copper")},
        {"aluminium", metal("aluminium")}};
    const char* choices[] = {"constant:0.3", "exact",     "cook-torrance", "schlick",
                             "schlick:0.8",  "conductor", "f82-tint",      "f82-tint:0.9,0.8,0.7"};
    std::vector<std::pair<std::string, glance::FresnelParams>> cases;
    for (const auto& [surface_name, surface] : surfaces)
        for (const char* spec : choices) {
            const glance::FresnelChoice choice = glance::parse_fresnel_model(spec);
            if (glance::applies_to(choice.model, surface.conductor))
                cases.emplace_back(std::string(surface_name) + ", " + spec, glance::resolve_fresnel(choice, surface));
        }
    ASSERT_EQ(cases.size(), 4u * 5 + 4u * 7); // cook-torrance is for dielectrics, conductor and f82-tint for conductors

    const std::string main = "uniform FresnelParams u_params;\n"
                             "layout(location = 0) out vec4 result;\n"
                             "void main() {\n"
                             "    float c = float(int(gl_FragCoord.x) - 128) / 128.0; // -1 to 1, exact\n"
                             "    result = vec4(reflectance(u_params, c), 0.0);\n"
                             "}\n";
    const GLuint program = gltest::fullscreen_program(gltest::shader_sources({"fresnel.glsl"}, main));
    glUseProgram(program);
    gltest::FloatTarget target(kGrid, int(cases.size()));
    for (std::size_t j = 0; j < cases.size(); ++j) {
        gltest::set_uniform(program, "u_params", cases[j].second);
        glViewport(0, GLint(j), kGrid, 1);
        gltest::draw_fullscreen();
    }
    const std::vector<float> pixels = target.read();
    std::map<std::string, Summary> forms; // conditioning 0: no cosine of this grid lies within ulps of a critical angle
    for (std::size_t j = 0; j < cases.size(); ++j)
        for (int i = 0; i < kGrid; ++i) {
            const float c = float(i - 128) / 128.0f;
            const glance::FresnelParams& p = cases[j].second;
            const glm::vec3 cpu = glance::reflectance(p, c);
            for (int ch = 0; ch < 3; ++ch) {
                // The same in double: reflectance(FresnelParams)'s channel (0 for a dielectric).
                const int from = p.surface.conductor ? ch : 0;
                const glance::ChannelInterface<float> s = glance::channel(p.surface, from);
                const double exact = p.model == FresnelModel::Constant
                                         ? double(p.param[ch])
                                         : glance::reflectance<double>(p.model, p.param[from],
                                                                       {s.conductor, s.f0_given, s.eta, s.k, s.f0}, c);
                const std::string name = "reflectance(FresnelParams)";
                forms[name].add(name, {pixels[(j * kGrid + std::size_t(i)) * 4 + std::size_t(ch)], cpu[ch], exact, 0.0,
                                       c, cases[j].first + " " + "RGB"[ch]});
            }
        }
    report(forms, "fresnel.glsl RGB");
    expect_within_tolerance(forms);
    glDeleteProgram(program);
}

} // namespace
