// glance/fresnel/fresnel_model.h — the registry of Fresnel models: each one listed once, with its name,
// its parameter, that parameter's range and default, the surfaces it applies to, whether it
// splits into s and p, and how the plot draws it. Every user of a model — render's blend,
// compare's panels, `glance fresnel`, `glance plot`, the help texts, the GLSL constants — takes
// its grammar, validation, defaults and dispatch from here; the formulas live in glance/fresnel/fresnel.h.
//
// A model is written "name" or "name:PARAM" (e.g. "schlick:0.8", "f82-tint:0.9,0.8,0.7"). The
// surface is an Interface: a dielectric (a real relative index eta, or only its F0) or a
// conductor (a complex index eta + ik per RGB channel). reflectance() gives F per channel.
//
// To add a model: a form in fresnel.h, an enumerator here, a row in kFresnelModels below and a
// case in reflectance(); every command picks it up (docs/ARCHITECTURE.md).
#pragma once

#include "glance/core/export.h"
#include "glance/fresnel/fresnel.h"

#include <glm/vec3.hpp>

#include <array>
#include <cstddef>
#include <span>
#include <string>
#include <string_view>

namespace glance {

enum class FresnelModel { Constant, Exact, CookTorrance, Schlick, Conductor, F82Tint };

/// Which surfaces a model is defined for.
enum class Applies { Both, Dielectrics, Conductors };

/// A model's one optional or required parameter, after the colon.
struct ModelParameter {
    std::string_view name;    ///< as written in the syntax: "K", "F90", "TINT"; empty: none
    std::string_view meaning; ///< for help texts
    double lo = 0.0, hi = 0.0;
    bool required = false;
    bool per_channel = false; ///< accepts "r,g,b" as well as one number
    /// An omitted parameter's value, for every surface (F90 = 1; 0 for the models without one) ...
    double default_value = 0.0;
    /// ... unless it is fitted to the channel's exact curve by this (the F82 tint: fresnel::f82_tint_fit).
    double (*fit)(double eta, double k) = nullptr;
};

/// How `glance plot --models` draws a model (at its default parameter) beside the others.
enum class PlotRole {
    None,          ///< not drawn: constant has no curve, and exact draws a conductor's
    Reference,     ///< the exact curve: a solid line with its s and p parts dashed (a polarized model)
    Coincident,    ///< equal to the reference where it applies: a thin dark line over it (Cook-Torrance)
    Approximation, ///< a lighter solid line beside the reference (Schlick, F82-tint)
};

struct GLANCE_API ModelInfo {
    FresnelModel id;
    std::string_view name;    ///< e.g. "cook-torrance"
    std::string_view label;   ///< for captions: "Cook-Torrance"
    std::string_view summary; ///< one line for help texts
    std::string_view reference;
    Applies applies;
    /// It splits F into s and p parts, (R_s + R_p) / 2 (reflectance_sp gives them; a polarizing
    /// filter needs them): the one statement of which models do.
    bool polarized;
    ModelParameter parameter;
    PlotRole plot;
    constexpr bool has_parameter() const { return !parameter.name.empty(); }
    /// "name", "name[:P]" or "name:P", as help texts show it.
    std::string syntax() const;
};

/// The registry: one row per model, in the order of the enum and of the help texts.
inline constexpr std::array<ModelInfo, 6> kFresnelModels = {{
    {FresnelModel::Constant, "constant", "constant", "a constant blend, the note's images (a) and (b)", "Olano 2010",
     Applies::Both, false, {"K", "the blend factor", 0.0, 1.0, true, false}, PlotRole::None},
    {FresnelModel::Exact, "exact", "exact Fresnel", "exact unpolarized Fresnel: s and p by Snell's law with TIR; complex for a conductor",
     "Born & Wolf, Principles of Optics, 1.5.2 and 14.2", Applies::Both, true, {}, PlotRole::Reference},
    {FresnelModel::CookTorrance, "cook-torrance", "Cook-Torrance", "Cook and Torrance's closed form, g = sqrt(eta^2 + c^2 - 1)",
     "Cook & Torrance 1982, ACM TOG 1(1)", Applies::Dielectrics, false, {}, PlotRole::Coincident},
    {FresnelModel::Schlick, "schlick", "Schlick", "Schlick's approximation F0 + (F90 - F0)(1 - c)^5",
     "Schlick 1994, Eq. 24; F90 as Filament F_Schlick", Applies::Both, false,
     {"F90", "the reflectance at 90 degrees", 0.0, fresnel::kMaxF90, false, false, 1.0}, PlotRole::Approximation},
    {FresnelModel::Conductor, "conductor", "exact conductor", "exact Fresnel for a complex index eta + ik",
     "Born & Wolf 14.2; Lagarde 2013", Applies::Conductors, true, {}, PlotRole::None},
    {FresnelModel::F82Tint, "f82-tint", "F82-tint", "Schlick with a tint at 82 degrees, for metals",
     "Hoffman 2019, Fresnel Equations Considered Harmful; Cycles 4, Adobe/Autodesk standard surface", Applies::Conductors, false,
     {"TINT", "F(82 deg) / Schlick(82 deg), one number or r,g,b", 0.0, fresnel::kMaxTint, false, true, 0.0,
      &fresnel::f82_tint_fit},
     PlotRole::Approximation},
}};

/// A model's row (a constant expression: the table is in the enum's order).
constexpr const ModelInfo& model_info(FresnelModel model) { return kFresnelModels[std::size_t(model)]; }

namespace detail {
constexpr bool registry_is_consistent() {
    for (std::size_t i = 0; i < kFresnelModels.size(); ++i) {
        const ModelInfo& m = kFresnelModels[i];
        if (m.id != FresnelModel(i)) return false;                              // model_info indexes by the enum
        if (m.plot == PlotRole::Reference && !m.polarized) return false;       // the plot dashes its s and p
        // (That a fit is a default, never of a required or absent parameter, is checked at run time,
        // tests/fresnel/test_fresnel_registry.cpp: GCC's sanitizers make a function pointer's
        // comparison with null no constant expression.)
    }
    return true;
}
static_assert(registry_is_consistent(), "kFresnelModels: a row out of the enum's order, or a row that contradicts itself");
} // namespace detail

/// Every model, in the order help texts list them.
constexpr std::span<const ModelInfo> fresnel_models() { return kFresnelModels; }
/// "constant:K | exact | cook-torrance | schlick[:F90] | conductor | f82-tint[:TINT]".
GLANCE_API std::string model_syntax_list(std::string_view separator = " | ");
/// One line per model (no final newline): syntax, summary, what it applies to, its parameter's range and default.
GLANCE_API std::string model_help();

/// A model as the user chose it: which one, and its parameter if one was given.
struct FresnelChoice {
    FresnelModel model = FresnelModel::Schlick;
    int given = 0;                   ///< numbers after the colon: 0, 1, or 3 (per channel)
    std::array<double, 3> values{};  ///< the parameter per channel (one number fills all three)
    bool operator==(const FresnelChoice&) const = default;
};

/// Whether a model is defined for a conductor (true) or a dielectric (false).
GLANCE_API bool applies_to(FresnelModel model, bool conductor);
/// Throws glance::Error (field "fresnel") saying which surfaces the model is for, unless it
/// applies_to the surface: the one wording of the refusal, for every caller.
GLANCE_API void check_applies(FresnelModel model, bool conductor);

/// Parses "name" or "name:PARAM". Throws glance::Error with field "fresnel" naming the problem
/// (unknown name, a parameter missing, not allowed, not a number, or outside its range).
GLANCE_API FresnelChoice parse_fresnel_model(std::string_view spec);
/// The choice written back in the grammar: parse_fresnel_model(to_string(c)) == c.
GLANCE_API std::string to_string(const FresnelChoice& choice);
/// Throws glance::Error (field "fresnel") unless the choice is one parse_fresnel_model could
/// give: a parameter where the model has one (1 number, or 3 where per channel), in its range,
/// and present where required. Choices built in code pass through it in resolve_fresnel.
GLANCE_API void check_choice(const FresnelChoice& choice);

/// What the light meets, per RGB channel (650, 550, 450 nm). A dielectric uses channel 0 only.
struct Interface {
    bool conductor = false;
    bool f0_given = false;        ///< a dielectric given by F0 alone: Schlick takes F0 as given
    glm::vec3 eta{1.5f};          ///< relative index n_inside / n_outside (real part, conductors)
    glm::vec3 k{0.0f};            ///< extinction coefficient (conductors)
    glm::vec3 f0{0.04f};          ///< reflectance at normal incidence, from eta and k
};
/// A dielectric of relative index eta (checked against fresnel::check_eta, field "ior").
GLANCE_API Interface dielectric_interface(float eta);
/// A dielectric given by F0 (field "f0"); its index is fresnel::ior_from_f0(f0) ≥ 1.
GLANCE_API Interface dielectric_interface_from_f0(float f0);
/// A conductor of complex index eta + ik per channel (fields "conductor eta", "conductor k").
GLANCE_API Interface conductor_interface(glm::vec3 eta, glm::vec3 k);

/// A choice resolved against a surface, once per render: what reflectance() reads.
struct FresnelParams {
    FresnelModel model = FresnelModel::Schlick;
    Interface surface;
    glm::vec3 param{1.0f}; ///< K, F90 or the F82 tint per channel (unused by the others)
};

/// Checks that the model applies to the surface (field "fresnel") and fills the default of an
/// omitted parameter per channel (parameter(): the registry's default_value or fit).
GLANCE_API FresnelParams resolve_fresnel(const FresnelChoice& choice, const Interface& surface);

/// One channel of a surface, in the precision of the caller (float renders, double tables).
template <class T> struct ChannelInterface {
    bool conductor = false;
    bool f0_given = false;
    T eta = T(1.5), k = T(0), f0 = T(0.04);
};

/// The model's parameter for channel i: the value given (one number serves all channels), or
/// the registry's default of an omitted one: fitted to the channel's exact curve where the
/// parameter has a fit (the F82 tint), else its default_value (F90 = 1; 0 for the models without
/// one). The choice is check_choice()'d.
template <class T> T parameter(const FresnelChoice& choice, const ChannelInterface<T>& s, int i) {
    if (choice.given == 3) return T(choice.values[std::size_t(i)]);
    if (choice.given == 1) return T(choice.values[0]);
    const ModelParameter& p = model_info(choice.model).parameter;
    if (p.fit) return T(p.fit(double(s.eta), double(s.k)));
    return T(p.default_value);
}

/// F of one channel for c = N·V (the model's dispatch, written once). Models that do not apply
/// to the surface are refused by resolve_fresnel before this is reached.
template <class T> T reflectance(FresnelModel model, T param, const ChannelInterface<T>& s, T c) {
    namespace fr = glance::fresnel;
    switch (model) {
    case FresnelModel::Constant: return param;
    case FresnelModel::Exact:
    case FresnelModel::Conductor: return s.conductor ? fr::conductor(c, s.eta, s.k) : fr::dielectric(c, s.eta);
    case FresnelModel::CookTorrance: return fr::cook_torrance(c, s.eta);
    case FresnelModel::Schlick:
        // A conductor's or a given F0 is used as it is; a dielectric's index also decides the
        // side (below eta = 1 the transmitted cosine, and TIR).
        return s.conductor || s.f0_given ? fr::schlick(s.f0, param, c) : fr::schlick_dielectric(c, s.eta, param);
    case FresnelModel::F82Tint: return fr::f82_tint(s.f0, param, c);
    }
    return T(0);
}

/// s and p parts for the registry's polarized models (exact Fresnel's, by Snell's law or the
/// complex index); {F, F} for the others.
template <class T> fresnel::Polarized<T> reflectance_sp(FresnelModel model, T param, const ChannelInterface<T>& s, T c) {
    namespace fr = glance::fresnel;
    if (model_info(model).polarized)
        return s.conductor ? fr::conductor_sp(c, s.eta, s.k) : fr::dielectric_sp(c, s.eta);
    const T f = reflectance(model, param, s, c);
    return {f, f};
}

inline ChannelInterface<float> channel(const Interface& s, int i) {
    return {s.conductor, s.f0_given, s.eta[i], s.k[i], s.f0[i]};
}

/// F per channel for c = N·V; a dielectric's three channels are one value.
inline glm::vec3 reflectance(const FresnelParams& p, float c) {
    if (p.model == FresnelModel::Constant) return p.param;
    if (!p.surface.conductor) return glm::vec3(reflectance(p.model, p.param.x, channel(p.surface, 0), c));
    glm::vec3 f;
    for (int i = 0; i < 3; ++i) f[i] = reflectance(p.model, p.param[i], channel(p.surface, i), c);
    return f;
}

/// R_s and R_p per channel for c = N·V (ModelInfo::polarized models; the others give {F, F}).
inline fresnel::Polarized<glm::vec3> reflectance_sp(const FresnelParams& p, float c) {
    fresnel::Polarized<glm::vec3> r;
    for (int i = 0; i < 3; ++i) {
        const fresnel::Polarized<float> ch = reflectance_sp(p.model, p.param[i], channel(p.surface, i), c);
        r.s[i] = ch.s;
        r.p[i] = ch.p;
    }
    return r;
}

} // namespace glance
