// glance fresnel's surface and model, from its options (glance/options/options.h fresnel_surface): the
// rules the program's fresnel command and the Python module's glance.fresnel.reflectance share.
#include "glance/options/options.h"

#include "glance/core/error.h"
#include "glance/fresnel/fresnel.h"
#include "glance/fresnel/fresnel_model.h"
#include "glance/fresnel/materials.h"

#include <fmt/core.h>

#include <string>

namespace glance {

namespace {
namespace fr = glance::fresnel;
// A table's float constant as the decimal it was written as (1.333f is 1.333, not 1.33299994).
double decimal(float v) { return std::stod(fmt::format("{}", v)); }
} // namespace

FresnelSurface fresnel_surface(const FresnelRequest& r) {
    FresnelSurface s;
    FresnelChoice& choice = s.choice;
    choice = parse_fresnel_model(r.model);
    const ModelInfo& model = model_info(choice.model);
    if (int(r.ior.has_value()) + int(r.f0.has_value()) + int(r.material.has_value()) > 1)
        throw Error("ior, f0 and material", "give only one of them");
    if (r.f90) {
        if (model.parameter.name != "F90") throw Error("f90", "only with a model whose parameter is F90 (schlick)");
        if (choice.given) throw Error("f90", "F90 is already given in the model " + printable(cut(r.model)));
        fr::check_f90(*r.f90, "f90");
        choice.given = 1;
        choice.values = {*r.f90, *r.f90, *r.f90};
    }

    // The surface: a named material, or an index (a conductor when k is given or the model is
    // for conductors only), or an F0.
    const bool conductor_model = model.applies == Applies::Conductors;
    if (r.material) {
        const OpticalMaterial& m = find_material(*r.material);
        if (m.conductor) {
            s.channels = 3;
            for (int i = 0; i < 3; ++i) s.channel[i] = {true, false, decimal(m.eta[i]), decimal(m.k[i]), 0.0};
        } else {
            s.channel[0] = {false, false, decimal(m.ior), 0.0, 0.0};
        }
    } else if (r.f0) {
        if (conductor_model || r.k) throw Error("f0", "a conductor needs an index and k (or a named material)");
        fr::check_f0(*r.f0, "f0");
        s.channel[0] = {false, true, fr::ior_from_f0(*r.f0), 0.0, *r.f0};
    } else {
        const double eta = r.ior.value_or(1.5);
        fr::check_eta(eta, "ior");
        const double k = r.k.value_or(0.0);
        if (r.k) fr::check_k(k, "k");
        s.channel[0] = {conductor_model || r.k.has_value(), false, eta, k, 0.0};
    }
    if (r.material && r.k) throw Error("k", "a named material has its own index; give an index and k instead");
    for (int i = 0; i < s.channels; ++i) {
        ChannelInterface<double>& c = s.channel[i];
        if (!c.f0_given) c.f0 = c.conductor ? fr::conductor_f0(c.eta, c.k) : fr::f0_from_ior(c.eta);
    }
    // The model against the surface and its parameter, by the registry's rules, in double.
    check_applies(choice.model, s.channel[0].conductor);
    check_choice(choice);
    for (int i = 0; i < s.channels; ++i) s.param[i] = parameter(choice, s.channel[i], i);
    return s;
}

} // namespace glance
