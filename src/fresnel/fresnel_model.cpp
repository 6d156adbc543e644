// The registry of Fresnel models (glance/fresnel/fresnel_model.h, kFresnelModels): its grammar, checks and help texts.
#include "glance/fresnel/fresnel_model.h"

#include "glance/core/error.h"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace glance {

namespace {

namespace fr = glance::fresnel;

std::string number_text(double v) {
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
}

// What an omitted parameter means, for help texts: ", default 1", ", default fitted to the exact curve".
std::string default_text(const ModelParameter& p) {
    if (p.required) return "";
    return ", default " + (p.fit ? std::string("fitted to the exact curve") : number_text(p.default_value));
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

std::string model_help() {
    std::string out;
    for (const ModelInfo& m : kFresnelModels) {
        if (!out.empty()) out += "\n";
        out += "  " + m.syntax() + ": " + std::string(m.summary) + " (" + std::string(applies_text(m.applies));
        if (m.has_parameter())
            out += "; " + std::string(m.parameter.name) + " in [" + number_text(m.parameter.lo) + ", " + number_text(m.parameter.hi) +
                   "]" + default_text(m.parameter);
        out += ")";
    }
    return out;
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
    for (const ModelInfo& m : kFresnelModels) out += (out.empty() ? "" : std::string(separator)) + m.syntax();
    return out;
}

FresnelChoice parse_fresnel_model(std::string_view spec) {
    const auto colon = spec.find(':');
    const std::string_view name = spec.substr(0, colon);
    const auto it = std::find_if(kFresnelModels.begin(), kFresnelModels.end(), [&](const ModelInfo& m) { return m.name == name; });
    if (it == kFresnelModels.end())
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
