// The registry of Fresnel models (glance/fresnel_model.h): one row per model.
#include "glance/fresnel_model.h"

#include "glance/error.h"

#include <algorithm>
#include <cassert>
#include <charconv>
#include <cmath>

namespace glance {

namespace {

namespace fr = glance::fresnel;

constexpr ModelParameter kNoParameter{};

constexpr std::array kModels = {
    ModelInfo{FresnelModel::Constant, "constant", "constant", "a constant blend, the note's images (a) and (b)", "Olano 2010",
              Applies::Both, false, {"K", "the blend factor", 0.0, 1.0, true, false, ""}, false},
    ModelInfo{FresnelModel::Exact, "exact", "exact Fresnel",
              "exact unpolarized Fresnel: s and p by Snell's law with TIR; complex for a conductor",
              "Born & Wolf, Principles of Optics, 1.5.2 and 14.2", Applies::Both, true, kNoParameter, true},
    ModelInfo{FresnelModel::CookTorrance, "cook-torrance", "Cook-Torrance", "Cook and Torrance's closed form, g = sqrt(eta^2 + c^2 - 1)",
              "Cook & Torrance 1982, ACM TOG 1(1)", Applies::Dielectrics, false, kNoParameter, true},
    ModelInfo{FresnelModel::Schlick, "schlick", "Schlick", "Schlick's approximation F0 + (F90 - F0)(1 - c)^5",
              "Schlick 1994, Eq. 24; F90 as Filament F_Schlick", Applies::Both, false,
              {"F90", "the reflectance at 90 degrees", 0.0, fr::kMaxF90, false, false, "1"}, true},
    ModelInfo{FresnelModel::Conductor, "conductor", "exact conductor", "exact Fresnel for a complex index eta + ik",
              "Born & Wolf 14.2; Lagarde 2013", Applies::Conductors, true, kNoParameter, false},
    ModelInfo{FresnelModel::F82Tint, "f82-tint", "F82-tint", "Schlick with a tint at 82 degrees, for metals",
              "Hoffman 2019, Fresnel Equations Considered Harmful; Cycles 4, Adobe/Autodesk standard surface",
              Applies::Conductors, false,
              {"TINT", "F(82 deg) / Schlick(82 deg), one number or r,g,b", 0.0, fr::kMaxTint, false, true,
               "fitted to the exact curve"},
              true},
};

std::string number_text(double v) {
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
}

std::string_view applies_text(Applies a) {
    return a == Applies::Dielectrics ? "dielectrics" : a == Applies::Conductors ? "conductors" : "both";
}

// One number of a parameter: the whole text must be a finite number in the parameter's range.
double parse_value(std::string_view text, std::string_view spec, const ModelParameter& p) {
    double v = 0.0;
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, v);
    std::string quoted = "'";
    quoted.append(spec.substr(0, 64)).append("'");
    if (text.empty() || ec != std::errc() || ptr != end || !std::isfinite(v))
        throw Error("fresnel", quoted + ": " + std::string(p.name) + " must be a number");
    if (!(v >= p.lo && v <= p.hi))
        throw Error("fresnel", quoted + ": " + std::string(p.name) + " = " + number_text(v) + " is outside [" +
                                   number_text(p.lo) + ", " + number_text(p.hi) + "]");
    return v;
}

} // namespace

std::string ModelInfo::syntax() const {
    if (!has_parameter()) return std::string(name);
    const std::string p = std::string(parameter.name) + (parameter.per_channel ? "|R,G,B" : "");
    return std::string(name) + (parameter.required ? ":" + p : "[:" + p + "]");
}

std::span<const ModelInfo> fresnel_models() { return kModels; }

std::string model_help() {
    std::string out;
    for (const ModelInfo& m : kModels) {
        if (!out.empty()) out += "\n";
        out += "  " + m.syntax() + ": " + std::string(m.summary) + " (" + std::string(applies_text(m.applies));
        if (m.has_parameter())
            out += "; " + std::string(m.parameter.name) + " in [" + number_text(m.parameter.lo) + ", " + number_text(m.parameter.hi) +
                   "]" + (m.parameter.default_text.empty() ? "" : ", default " + std::string(m.parameter.default_text));
        out += ")";
    }
    return out;
}

const ModelInfo& model_info(FresnelModel model) {
    const auto it = std::find_if(kModels.begin(), kModels.end(), [&](const ModelInfo& m) { return m.id == model; });
    assert(it != kModels.end() && "every FresnelModel has a row in kModels");
    return *it;
}

bool applies_to(FresnelModel model, bool conductor) {
    const Applies a = model_info(model).applies;
    return a == Applies::Both || (a == Applies::Conductors) == conductor;
}

void check_choice(const FresnelChoice& choice) {
    const ModelInfo& m = model_info(choice.model);
    const bool count_ok = choice.given == 0 || (m.has_parameter() && (choice.given == 1 || (choice.given == 3 && m.parameter.per_channel)));
    if (!count_ok)
        throw Error("fresnel", std::string(m.name) + ": " + std::to_string(choice.given) + " parameter values given (" + m.syntax() + ")");
    if (m.parameter.required && choice.given == 0) throw Error("fresnel", std::string(m.name) + " needs its parameter: " + m.syntax());
    for (int i = 0; i < choice.given; ++i) {
        const double v = choice.values[std::size_t(i)];
        if (!(v >= m.parameter.lo && v <= m.parameter.hi))
            throw Error("fresnel", std::string(m.name) + ": " + std::string(m.parameter.name) + " = " + number_text(v) + " is outside [" +
                                       number_text(m.parameter.lo) + ", " + number_text(m.parameter.hi) + "]");
    }
}

std::string model_syntax_list(std::string_view separator) {
    std::string out;
    for (const ModelInfo& m : kModels) out += (out.empty() ? "" : std::string(separator)) + m.syntax();
    return out;
}

FresnelChoice parse_fresnel_model(std::string_view spec) {
    const auto colon = spec.find(':');
    const std::string_view name = spec.substr(0, colon);
    const auto it = std::find_if(kModels.begin(), kModels.end(), [&](const ModelInfo& m) { return m.name == name; });
    if (it == kModels.end())
        throw Error("fresnel", "unknown model '" + std::string(spec.substr(0, 64)) + "' (valid: " + model_syntax_list(", ") + ")");
    const ModelInfo& m = *it;
    FresnelChoice c;
    c.model = m.id;
    if (colon == std::string_view::npos) {
        if (m.parameter.required)
            throw Error("fresnel", "'" + std::string(name) + "' needs its parameter: " + m.syntax());
        return c;
    }
    if (!m.has_parameter()) throw Error("fresnel", "'" + std::string(name) + "' takes no parameter");
    std::string_view rest = spec.substr(colon + 1);
    const int commas = int(std::count(rest.begin(), rest.end(), ','));
    if (commas != 0 && !(commas == 2 && m.parameter.per_channel))
        throw Error("fresnel", "'" + std::string(spec.substr(0, 64)) + "': " + std::string(m.parameter.name) +
                                   (m.parameter.per_channel ? " is one number or three (r,g,b)" : " is one number"));
    c.given = commas + 1;
    for (int i = 0; i < c.given; ++i) {
        const auto comma = rest.find(',');
        c.values[i] = parse_value(rest.substr(0, comma), spec, m.parameter);
        rest = comma == std::string_view::npos ? std::string_view{} : rest.substr(comma + 1);
    }
    if (c.given == 1) c.values = {c.values[0], c.values[0], c.values[0]};
    return c;
}

std::string to_string(const FresnelChoice& c) {
    std::string out(model_info(c.model).name);
    for (int i = 0; i < c.given; ++i) {
        out += i == 0 ? ':' : ',';
        out += number_text(c.values[i]);
    }
    return out;
}

Interface dielectric_interface(float eta) {
    fr::check_eta(eta, "ior");
    Interface s;
    s.eta = glm::vec3(eta);
    s.f0 = glm::vec3(fr::f0_from_ior(eta));
    return s;
}

Interface dielectric_interface_from_f0(float f0) {
    fr::check_f0(f0, "f0");
    Interface s;
    s.f0_given = true;
    s.eta = glm::vec3(fr::ior_from_f0(f0));
    s.f0 = glm::vec3(f0);
    return s;
}

Interface conductor_interface(glm::vec3 eta, glm::vec3 k) {
    Interface s;
    s.conductor = true;
    s.eta = eta;
    s.k = k;
    for (int i = 0; i < 3; ++i) {
        fr::check_eta(eta[i], "conductor eta");
        fr::check_k(k[i], "conductor k");
        s.f0[i] = fr::conductor_f0(eta[i], k[i]);
    }
    return s;
}

void check_applies(FresnelModel model, bool conductor) {
    if (applies_to(model, conductor)) return;
    const ModelInfo& m = model_info(model);
    throw Error("fresnel", m.applies == Applies::Dielectrics
                               ? std::string(m.name) + " is for dielectrics; use exact or schlick for a conductor"
                               : std::string(m.name) + " is for conductors (a complex index, e.g. a named metal); the surface is a dielectric");
}

FresnelParams resolve_fresnel(const FresnelChoice& choice, const Interface& surface) {
    check_applies(choice.model, surface.conductor);
    check_choice(choice);
    FresnelParams p;
    p.model = choice.model;
    p.surface = surface;
    for (int i = 0; i < 3; ++i)
        p.param[i] = float(parameter(choice, channel(surface, i), i));
    return p;
}

} // namespace glance
