// The registry's behaviour fields (glance/fresnel/fresnel_model.h, kFresnelModels) against what the
// models do: `polarized` is exactly the models whose s and p differ, an omitted parameter is the
// row's default_value or fit, and the table is a constant expression (what the header's
// reflectance_sp and parameter read without a call into the library).
#include "glance/fresnel/fresnel.h"
#include "glance/fresnel/fresnel_model.h"
#include "glance/fresnel/materials.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

using namespace glance;
namespace fr = glance::fresnel;

namespace {

// The surfaces the registry's models apply to, one channel each, in double precision: glass from
// outside and from inside (TIR), and each channel of gold and of aluminium.
std::vector<ChannelInterface<double>> surfaces() {
    std::vector<ChannelInterface<double>> out;
    for (const double eta : {1.5, 1.0 / 1.5}) out.push_back({false, false, eta, 0.0, fr::f0_from_ior(eta)});
    for (const char* metal : {"gold", "aluminium"}) {
        const OpticalMaterial& m = find_material(metal);
        for (int ch = 0; ch < 3; ++ch)
            out.push_back({true, false, double(m.eta[ch]), double(m.k[ch]), fr::conductor_f0(double(m.eta[ch]), double(m.k[ch]))});
    }
    return out;
}

// The model's choice as a user may write it bare: a required parameter gets a value in range.
FresnelChoice bare(const ModelInfo& m) {
    FresnelChoice c{m.id};
    if (m.parameter.required) c = parse_fresnel_model(std::string(m.name) + ":0.5");
    return c;
}

double cos_of(double deg) { return deg >= 90.0 ? 0.0 : std::cos(deg * std::numbers::pi / 180.0); }

} // namespace

// What reflectance_sp() and parameter() read in the header: no lookup at run time.
static_assert(model_info(FresnelModel::Exact).polarized && model_info(FresnelModel::Conductor).polarized);
static_assert(!model_info(FresnelModel::Schlick).polarized && model_info(FresnelModel::Schlick).parameter.default_value == 1.0);
static_assert(fresnel_models().size() == kFresnelModels.size());

// For every model and every surface it applies to, reflectance_sp gives s != p at some angle of
// incidence exactly when the registry says the model is polarized; and its s and p are F's parts,
// (s + p) / 2 = reflectance() (so `polarized` cannot be set on a form that is not exact Fresnel's).
TEST(FresnelRegistry, PolarizedIsExactlyTheModelsWhoseSAndPDiffer) {
    for (const ModelInfo& m : fresnel_models()) {
        int surfaces_tried = 0;
        for (const ChannelInterface<double>& s : surfaces()) {
            if (!applies_to(m.id, s.conductor)) continue;
            ++surfaces_tried;
            const double param = parameter(bare(m), s, 0);
            bool differs = false;
            for (int i = 0; i <= 180; ++i) {
                const double c = cos_of(i / 2.0);
                const fr::Polarized<double> sp = reflectance_sp(m.id, param, s, c);
                const double f = reflectance(m.id, param, s, c);
                differs = differs || std::abs(sp.s - sp.p) > 1e-6;
                if (m.polarized) EXPECT_NEAR(0.5 * (sp.s + sp.p), f, 1e-12) << m.name << " eta " << s.eta << " at " << i / 2.0;
                else EXPECT_TRUE(sp.s == f && sp.p == f) << m.name << " eta " << s.eta << " at " << i / 2.0;
            }
            EXPECT_EQ(differs, m.polarized) << m.name << " on eta " << s.eta << ", k " << s.k;
        }
        EXPECT_GT(surfaces_tried, 0) << m.name;
    }
}

// The same through the float API a render uses (FresnelParams, all three channels of a metal).
TEST(FresnelRegistry, PolarizedSplitsEveryChannelOfAResolvedModel) {
    const OpticalMaterial& gold = find_material("gold");
    const Interface metal = conductor_interface(gold.eta, gold.k), glass = dielectric_interface(1.5f);
    for (const ModelInfo& m : fresnel_models())
        for (const Interface& surface : {glass, metal}) {
            if (!applies_to(m.id, surface.conductor)) continue;
            const FresnelParams p = resolve_fresnel(bare(m), surface);
            const fr::Polarized<glm::vec3> sp = reflectance_sp(p, float(cos_of(60.0)));
            for (int ch = 0; ch < 3; ++ch) EXPECT_EQ(sp.s[ch] != sp.p[ch], m.polarized) << m.name << " channel " << ch;
        }
}

// An omitted parameter is the row's: fitted per channel where the row has a fit, else its
// default_value, through parameter() and resolve_fresnel alike; a given one is used as given.
TEST(FresnelRegistry, AnOmittedParameterIsTheRowsDefault) {
    for (const ModelInfo& m : fresnel_models()) { // a fit is a default: of an optional parameter that exists
        if (!m.parameter.fit) continue;
        EXPECT_FALSE(m.parameter.required) << m.name;
        EXPECT_TRUE(m.has_parameter()) << m.name;
    }
    for (const ModelInfo& m : fresnel_models()) {
        if (m.parameter.required) continue;
        const ModelParameter& p = m.parameter;
        for (const ChannelInterface<double>& s : surfaces()) {
            if (!applies_to(m.id, s.conductor)) continue;
            const double expected = p.fit ? p.fit(s.eta, s.k) : p.default_value;
            EXPECT_EQ(parameter(FresnelChoice{m.id}, s, 0), expected) << m.name << " eta " << s.eta;
            if (m.has_parameter()) {
                const FresnelChoice given = parse_fresnel_model(std::string(m.name) + ":0.25");
                EXPECT_EQ(parameter(given, s, 0), 0.25) << m.name;
            }
        }
    }
    // The rows' data is what the help text says an omitted parameter means.
    const std::string help = model_help();
    EXPECT_NE(help.find("F90 in [0, 1], default 1)"), std::string::npos) << help;
    EXPECT_NE(help.find("TINT in [0, 1], default fitted to the exact curve)"), std::string::npos) << help;
    EXPECT_NE(help.find("K in [0, 1])"), std::string::npos) << help; // required: no default
    // resolve_fresnel fills the same per channel of a metal.
    const OpticalMaterial& al = find_material("aluminium");
    const Interface metal = conductor_interface(al.eta, al.k);
    for (const ModelInfo& m : fresnel_models()) {
        if (m.parameter.required || !applies_to(m.id, true)) continue;
        const FresnelParams r = resolve_fresnel(FresnelChoice{m.id}, metal);
        for (int ch = 0; ch < 3; ++ch)
            EXPECT_EQ(r.param[ch], float(m.parameter.fit ? m.parameter.fit(al.eta[ch], al.k[ch]) : m.parameter.default_value))
                << m.name << " channel " << ch;
    }
}

// The plot's roles: one reference (the exact curve, drawn with its s and p), and every drawn
// model applies to a dielectric or a metal the reference also draws.
TEST(FresnelRegistry, ThePlotHasOneReferenceThatDrawsItsSAndP) {
    int references = 0;
    for (const ModelInfo& m : fresnel_models()) {
        if (m.plot != PlotRole::Reference) continue;
        ++references;
        EXPECT_TRUE(m.polarized) << m.name;
        EXPECT_EQ(m.applies, Applies::Both) << m.name;
    }
    EXPECT_EQ(references, 1);
    EXPECT_EQ(model_info(FresnelModel::Constant).plot, PlotRole::None); // a constant has no curve against the angle
}
