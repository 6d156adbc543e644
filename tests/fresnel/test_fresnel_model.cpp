// The Fresnel model registry (glance/fresnel/fresnel_model.h): names and grammar round trip, every
// model's grammar errors, the models' surfaces, and the dispatch against fresnel.h's forms.
#include "glance/core/error.h"
#include "glance/fresnel/fresnel.h"
#include "glance/fresnel/fresnel_model.h"
#include "glance/fresnel/materials.h"
#include "support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>
#include <set>
#include <string>

using namespace glance;
namespace fr = glance::fresnel;

namespace {
template <class T> bool same_bits(T a, T b) { return std::memcmp(&a, &b, sizeof(T)) == 0; }
} // namespace

TEST(FresnelModel, EveryNameParsesBackToItsModel) {
    std::set<std::string_view> names;
    for (const ModelInfo& m : fresnel_models()) {
        EXPECT_TRUE(names.insert(m.name).second) << "listed twice: " << m.name;
        EXPECT_EQ(&model_info(m.id), &m);
        EXPECT_FALSE(m.summary.empty() || m.label.empty() || m.reference.empty()) << m.name;
        // The bare name, and the name with a value of its parameter in range, parse to the model
        // and write back to the same text.
        std::string spec(m.name);
        if (m.parameter.required) spec += ":" + std::to_string(m.parameter.lo);
        const FresnelChoice c = parse_fresnel_model(spec);
        EXPECT_EQ(c.model, m.id) << spec;
        EXPECT_EQ(parse_fresnel_model(to_string(c)), c) << spec;
        if (m.has_parameter()) {
            const double mid = 0.5 * (m.parameter.lo + m.parameter.hi);
            const FresnelChoice p = parse_fresnel_model(std::string(m.name) + ":" + std::to_string(mid));
            EXPECT_EQ(p.given, 1);
            EXPECT_EQ(p.values[2], mid);
            EXPECT_EQ(parse_fresnel_model(to_string(p)), p);
            EXPECT_NE(model_syntax_list().find(m.syntax()), std::string::npos);
            EXPECT_NE(model_help().find(std::string(m.parameter.name)), std::string::npos);
        }
    }
    EXPECT_EQ(names.size(), 6u);
    const FresnelChoice tint = parse_fresnel_model("f82-tint:0.9,0.25,0.125");
    EXPECT_EQ(tint.given, 3);
    EXPECT_EQ(to_string(tint), "f82-tint:0.9,0.25,0.125");
    EXPECT_EQ(parse_fresnel_model(to_string(tint)), tint);
}

TEST(FresnelModel, GrammarErrorsNameTheFieldAndTheProblem) {
    struct Bad {
        const char* spec;
        const char* says;
    };
    for (const Bad& b : {Bad{"", "unknown model"}, Bad{"fancy", "unknown model"}, Bad{"Exact", "unknown model"},
                         Bad{"constant", "needs its parameter"}, Bad{"constant:", "must be a number"},
                         Bad{"constant:2", "outside [0, 1]"}, Bad{"constant:-1", "outside [0, 1]"},
                         Bad{"constant:nan", "must be a number"}, Bad{"constant:0.1,0.2,0.3", "one number"},
                         Bad{"exact:1", "takes no parameter"}, Bad{"cook-torrance:0", "takes no parameter"},
                         Bad{"conductor:1", "takes no parameter"}, Bad{"schlick:x", "must be a number"},
                         Bad{"schlick:1.5", "outside [0, 1]"}, Bad{"schlick:0.5,0.5", "one number"},
                         Bad{"schlick:0.5 ", "must be a number"}, Bad{"f82-tint:0.5,0.5", "three"},
                         Bad{"f82-tint:0.5,0.5,2", "outside [0, 1]"}, Bad{"f82-tint:,,", "must be a number"}}) {
        try {
            parse_fresnel_model(b.spec);
            ADD_FAILURE() << "accepted: '" << b.spec << "'";
        } catch (const Error& e) {
            EXPECT_EQ(e.field(), "fresnel") << b.spec;
            EXPECT_NE(e.problem().find(b.says), std::string::npos) << b.spec << ": " << e.what();
            EXPECT_EQ(std::string(e.what()).rfind("fresnel: ", 0), 0u) << e.what();
        }
    }
}

TEST(FresnelModel, ModelsApplyToTheirSurfaces) {
    const Interface glass = dielectric_interface(1.5f);
    const OpticalMaterial& gold = find_material("gold");
    const Interface metal = conductor_interface(gold.eta, gold.k);
    for (const ModelInfo& m : fresnel_models()) {
        FresnelChoice c{m.id};
        if (m.parameter.required) c = parse_fresnel_model(std::string(m.name) + ":0.5");
        const bool dielectric_ok = m.applies != Applies::Conductors, conductor_ok = m.applies != Applies::Dielectrics;
        if (dielectric_ok) EXPECT_NO_THROW(resolve_fresnel(c, glass)) << m.name;
        else EXPECT_THROW(resolve_fresnel(c, glass), Error) << m.name;
        if (conductor_ok) EXPECT_NO_THROW(resolve_fresnel(c, metal)) << m.name;
        else EXPECT_THROW(resolve_fresnel(c, metal), Error) << m.name;
    }
    EXPECT_THROW(dielectric_interface(0.0f), Error);
    EXPECT_THROW(dielectric_interface_from_f0(1.0f), Error);
    EXPECT_THROW(conductor_interface(glm::vec3(0.2f), glm::vec3(-1.0f)), Error);
}

// The F90 form used to skip the transmitted cosine and TIR below eta = 1 (0.042 instead of 1 at
// 45° for eta = 1/1.5); now schlick:1 is schlick, to the bit, through the registry and in fresnel.h.
TEST(FresnelModel, SchlickWithF90OfOneIsSchlickAtEveryAngle) {
    for (const float eta : {0.6667f, 1.0f, 1.5f, 2.4f}) {
        const FresnelParams plain = resolve_fresnel(parse_fresnel_model("schlick"), dielectric_interface(eta));
        const FresnelParams f90 = resolve_fresnel(parse_fresnel_model("schlick:1"), dielectric_interface(eta));
        const ChannelInterface<double> d{false, false, double(eta), 0.0, fr::f0_from_ior(double(eta))};
        for (int i = 0; i <= 9000; ++i) {
            const double deg = i / 100.0;
            const float c = float(std::cos(deg * std::numbers::pi / 180.0));
            ASSERT_TRUE(same_bits(reflectance(plain, c).x, reflectance(f90, c).x)) << eta << " " << deg;
            ASSERT_TRUE(same_bits(reflectance(FresnelModel::Schlick, 1.0, d, double(c)), fr::schlick_dielectric(double(c), double(eta))))
                << eta << " " << deg;
            ASSERT_TRUE(same_bits(fr::schlick_dielectric(c, eta, 1.0f), fr::schlick_dielectric(c, eta))) << eta << " " << deg;
        }
    }
    // Against Schlick written out here: from the denser side F0 + (F90 − F0)(1 − cos θt)^5 with
    // Snell's cos θt, and 1 past the critical angle.
    const double eta = 1.0 / 1.5, f0 = std::pow((eta - 1.0) / (eta + 1.0), 2.0);
    for (const double f90 : {1.0, 0.6}) {
        const FresnelChoice choice = parse_fresnel_model("schlick:" + std::to_string(f90));
        const ChannelInterface<double> inside{false, false, eta, 0.0, f0};
        for (int i = 0; i <= 900; ++i) {
            const double c = std::cos(i / 10.0 * std::numbers::pi / 180.0), sin2_t = (1.0 - c * c) / (eta * eta);
            const double expected = sin2_t >= 1.0 ? 1.0 : f0 + (f90 - f0) * std::pow(1.0 - std::sqrt(1.0 - sin2_t), 5.0);
            EXPECT_NEAR(reflectance(FresnelModel::Schlick, parameter(choice, inside, 0), inside, c), expected, 1e-12) << f90 << " " << i;
        }
    }
    // Past the critical angle of eta = 1/1.5 (41.8°) the light is totally reflected, F90 or not.
    const FresnelParams inside = resolve_fresnel(parse_fresnel_model("schlick:0.8"), dielectric_interface(1.0f / 1.5f));
    EXPECT_EQ(reflectance(inside, float(std::cos(std::numbers::pi / 4))).x, 1.0f);
}

TEST(FresnelModel, DispatchIsTheFormsOfFresnelH) {
    const Interface glass = dielectric_interface(1.5f);
    const OpticalMaterial& cu = find_material("copper");
    const Interface copper = conductor_interface(cu.eta, cu.k);
    for (int i = 0; i <= 100; ++i) {
        const float c = float(i) / 100.0f;
        EXPECT_EQ(reflectance(resolve_fresnel({FresnelModel::Exact}, glass), c).y, fr::dielectric(c, 1.5f));
        EXPECT_EQ(reflectance(resolve_fresnel({FresnelModel::CookTorrance}, glass), c).z, fr::cook_torrance(c, 1.5f));
        EXPECT_EQ(reflectance(resolve_fresnel(parse_fresnel_model("constant:0.25"), copper), c), glm::vec3(0.25f));
        const glm::vec3 exact = reflectance(resolve_fresnel({FresnelModel::Exact}, copper), c);
        const glm::vec3 conductor = reflectance(resolve_fresnel({FresnelModel::Conductor}, copper), c);
        const glm::vec3 schlick = reflectance(resolve_fresnel({FresnelModel::Schlick}, copper), c);
        for (int ch = 0; ch < 3; ++ch) {
            EXPECT_EQ(exact[ch], fr::conductor(c, cu.eta[ch], cu.k[ch]));
            EXPECT_EQ(conductor[ch], exact[ch]);
            EXPECT_EQ(schlick[ch], fr::schlick(fr::conductor_f0(cu.eta[ch], cu.k[ch]), c));
        }
    }
}

TEST(FresnelModel, F82AtItsAngleIsTheTintTimesSchlick) {
    const OpticalMaterial& al = find_material("aluminium");
    const Interface metal = conductor_interface(al.eta, al.k);
    const float cbar = float(fr::kF82Cos);
    const FresnelParams given = resolve_fresnel(parse_fresnel_model("f82-tint:0.9,0.8,0.7"), metal);
    const FresnelParams fitted = resolve_fresnel({FresnelModel::F82Tint}, metal);
    const glm::vec3 f = reflectance(given, cbar), g = reflectance(fitted, cbar);
    for (int ch = 0; ch < 3; ++ch) {
        const float schlick = fr::schlick(metal.f0[ch], cbar);
        EXPECT_NEAR(f[ch], given.param[ch] * schlick, 1e-6f) << ch;
        EXPECT_NEAR(g[ch], fitted.param[ch] * schlick, 1e-6f) << ch;
        EXPECT_FLOAT_EQ(fitted.param[ch], float(fr::f82_tint_fit(al.eta[ch], al.k[ch]))) << ch;
        // Face on, F82-tint is the metal's F0.
        EXPECT_NEAR(reflectance(fitted, 1.0f)[ch], metal.f0[ch], 1e-6f) << ch;
    }
}
