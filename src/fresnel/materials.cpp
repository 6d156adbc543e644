// The named materials. Dielectric indices are at about 589 nm (sodium D); conductor indices
// (n + ik) at 650, 550 and 450 nm, used as the R, G and B channels.
#include "glance/fresnel/materials.h"

#include "glance/core/error.h"
#include "glance/fresnel/fresnel.h"

#include <algorithm>
#include <array>
#include <cctype>

namespace glance {

namespace {

// Conductor n and k: pbrt-v4 src/pbrt/util/spectrum.cpp metal tables (Au, Ag, Cu, Al; the
// pbrt-v3 measured data), linearly interpolated at 650/550/450 nm. Checked against their F0 and
// F(82°) in tests/fresnel (Fresnel.ConductorMatchesMetalReferenceValues).
constexpr std::array kMaterials = {
    OpticalMaterial{"vacuum", false, 1.0f, {}, {}, "definition"},
    OpticalMaterial{"air", false, 1.000277f, {}, {}, "Hecht, Optics (5th ed.), Table 4.1, 15 °C, 1 atm (as Mitsuba 3 ior.h)"},
    OpticalMaterial{"water", false, 1.333f, {}, {}, "Hecht, Optics, Table 4.1, 20 °C (Hale & Querry 1973 give 1.3325 at 25 °C)"},
    OpticalMaterial{"ice", false, 1.309f, {}, {}, "Warren 1984, Appl. Opt. 23(8), at 589 nm, -7 °C"},
    OpticalMaterial{"ethanol", false, 1.361f, {}, {}, "Hecht, Optics, Table 4.1 (as Mitsuba 3 ior.h)"},
    OpticalMaterial{"fused-quartz", false, 1.4585f, {}, {}, "Malitson 1965, JOSA 55(10), fused silica at 587.6 nm"},
    OpticalMaterial{"pyrex", false, 1.470f, {}, {}, "Hecht, Optics, borosilicate glass (as Mitsuba 3 ior.h)"},
    OpticalMaterial{"glycerol", false, 1.473f, {}, {}, "Hecht, Optics, Table 4.1 (as Mitsuba 3 ior.h)"},
    OpticalMaterial{"acrylic", false, 1.4905f, {}, {}, "Sultanova et al. 2009, Acta Phys. Pol. A 116, PMMA at 589 nm"},
    OpticalMaterial{"glass", false, 1.5f, {}, {}, "the customary round figure for crown glass (the note's value)"},
    OpticalMaterial{"bk7", false, 1.5168f, {}, {}, "SCHOTT N-BK7 data sheet, n_d at 587.6 nm"},
    OpticalMaterial{"salt", false, 1.5443f, {}, {}, "Li 1976, J. Phys. Chem. Ref. Data 5, NaCl at 589 nm"},
    OpticalMaterial{"pet", false, 1.575f, {}, {}, "Mitsuba 3 ior.h (polyethylene terephthalate)"},
    OpticalMaterial{"polycarbonate", false, 1.5855f, {}, {}, "Sultanova et al. 2009, at 589 nm"},
    OpticalMaterial{"sapphire", false, 1.7682f, {}, {}, "Malitson & Dodge 1972, JOSA 62, ordinary ray at 589 nm"},
    OpticalMaterial{"diamond", false, 2.4175f, {}, {}, "Phillip & Taft 1964, Phys. Rev. 136, at 589 nm"},
    OpticalMaterial{"gold", true, 0.0f, {0.168f, 0.350f, 1.508f}, {3.138f, 2.714f, 1.879f}, "pbrt-v4 spectrum.cpp Au_eta/Au_k at 650/550/450 nm"},
    OpticalMaterial{"silver", true, 0.0f, {0.139f, 0.125f, 0.152f}, {4.129f, 3.340f, 2.470f}, "pbrt-v4 spectrum.cpp Ag_eta/Ag_k at 650/550/450 nm"},
    OpticalMaterial{"copper", true, 0.0f, {0.217f, 0.958f, 1.166f}, {3.638f, 2.577f, 2.394f}, "pbrt-v4 spectrum.cpp Cu_eta/Cu_k at 650/550/450 nm"},
    OpticalMaterial{"aluminium", true, 0.0f, {1.475f, 0.959f, 0.618f}, {7.794f, 6.687f, 5.469f}, "pbrt-v4 spectrum.cpp Al_eta/Al_k at 650/550/450 nm"},
};

// Every entry lies in the parameter ranges of glance/fresnel/fresnel.h, so a named material never needs
// the checks that user-given indices get.
constexpr bool in_fresnel_range(const OpticalMaterial& m) {
    const auto eta_ok = [](double v) { return v >= fresnel::kMinEta && v <= fresnel::kMaxEta; };
    const auto k_ok = [](double v) { return v >= 0.0 && v <= fresnel::kMaxK; };
    if (!m.conductor) return eta_ok(m.ior);
    return eta_ok(m.eta.x) && eta_ok(m.eta.y) && eta_ok(m.eta.z) && k_ok(m.k.x) && k_ok(m.k.y) && k_ok(m.k.z);
}
static_assert(std::all_of(kMaterials.begin(), kMaterials.end(), in_fresnel_range),
              "a named material lies outside the Fresnel parameter ranges");

struct Alias {
    std::string_view alias, name;
};
constexpr std::array kAliases = {Alias{"aluminum", "aluminium"}, Alias{"au", "gold"}, Alias{"ag", "silver"},
                                 Alias{"cu", "copper"}, Alias{"al", "aluminium"}, Alias{"water-ice", "ice"},
                                 Alias{"fused-silica", "fused-quartz"}, Alias{"pmma", "acrylic"},
                                 Alias{"borosilicate", "pyrex"}, Alias{"nacl", "salt"}};

std::string lower(std::string_view s) {
    std::string out(s);
    std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return std::tolower(c); });
    return out;
}

} // namespace

std::span<const OpticalMaterial> optical_materials() { return kMaterials; }

std::string material_names() {
    std::string names;
    for (const OpticalMaterial& m : kMaterials) names += (names.empty() ? "" : ", ") + std::string(m.name);
    return names;
}

const OpticalMaterial& find_material(std::string_view name) {
    std::string key = lower(name);
    for (const Alias& a : kAliases)
        if (key == a.alias) key = a.name;
    for (const OpticalMaterial& m : kMaterials)
        if (key == m.name) return m;
    throw Error("material", "unknown material '" + std::string(name.substr(0, 64)) + "' (valid: " + material_names() + ")");
}

} // namespace glance
