// The render's settings: a material's interface, the checks of validate() and ValidSettings,
// which keeps the look's Fresnel parameters its checks resolved (glance/render/render.h).
#include "glance/render/render.h"

#include "glance/core/error.h"
#include "glance/fresnel/fresnel.h"
#include "glance/fresnel/materials.h"
#include "io/memory.h"

#include <fmt/core.h>

#include <cmath>

namespace glance {

namespace fr = glance::fresnel;

Interface interface_of(const Material& m) {
    if (const auto* c = std::get_if<ConductorIndex>(&m.surface)) return conductor_interface(c->eta, c->k);
    if (const auto* f = std::get_if<DielectricF0>(&m.surface)) return dielectric_interface_from_f0(f->f0);
    return dielectric_interface(std::get<DielectricIndex>(m.surface).eta);
}

void apply_named_material(Material& material, std::string_view name) {
    const OpticalMaterial& m = find_material(name);
    if (m.conductor) material.surface = ConductorIndex{m.eta, m.k};
    else material.surface = DielectricIndex{m.ior};
}

namespace {

bool in_unit_cube(glm::vec3 v) {
    return v.x >= 0.0f && v.x <= 1.0f && v.y >= 0.0f && v.y <= 1.0f && v.z >= 0.0f && v.z <= 1.0f; // false for NaN
}

void validate_film(const Film& f) {
    if (const std::string problem = image_size_problem(f.width, f.height, f.limits); !problem.empty()) throw Error("size", problem);
    // The float image, the 8-bit copy and the encoder's buffer: about 24 bytes a pixel.
    const double need = double(f.width) * double(f.height) * 24.0;
    if (io::exceeds_memory(need))
        throw Error("size", fmt::format("{}x{} needs about {} MiB, more than this machine can give", f.width, f.height,
                                        int(need / (1 << 20))));
    if (f.spp < 1 || f.spp > kMaxSpp) throw Error("spp", fmt::format("must be between 1 and {}", kMaxSpp));
    const glm::vec3 bg = f.background.colour;
    if (f.background.kind == Background::Kind::Colour && !(in_unit_cube(bg / kMaxBackground)))
        throw Error("background", "each component must be in [0, 1e6]");
}

FresnelParams validate_look(const Look& look) {
    const Material& m = look.material;
    if (!in_unit_cube(m.diffuse)) throw Error("diffuse", "each component must be in [0, 1]");
    if (!in_unit_cube(m.specular)) throw Error("specular", "each component must be in [0, 1]");
    if (!(m.shininess >= 0.0f && m.shininess <= kMaxShininess)) throw Error("shininess", "must be in [0, 1e6]");
    // The kind of surface the material has is the only one checked: there is no other.
    if (const auto* f = std::get_if<DielectricF0>(&m.surface)) fr::check_f0(f->f0, "f0");
    if (const auto* d = std::get_if<DielectricIndex>(&m.surface)) fr::check_eta(d->eta, "ior");
    const FresnelParams blend = resolve_fresnel(look.fresnel, interface_of(m)); // the indices' ranges, the model's parameter and surface
    if (look.polarizer_deg) {
        if (!std::isfinite(*look.polarizer_deg) || std::abs(*look.polarizer_deg) > kMaxPolarizerDeg)
            throw Error("polarizer", "must be an angle in degrees in [-360, 360]");
        if (!model_info(blend.model).polarized)
            throw Error("polarizer", fmt::format("needs a Fresnel form with an s/p split: '{}' has none; use exact (or a "
                                                 "conductor, such as the named material gold)",
                                                 model_info(blend.model).name));
    }
    return blend;
}

// Every check of validate(); returns the look's Fresnel parameters, which the checks resolve.
FresnelParams checked(const RenderSettings& s) {
    validate_film(s.film);
    s.camera.validate();
    const FresnelParams look = validate_look(s.look);
    for (std::size_t i = 0; i < s.film.layers.size(); ++i)
        for (std::size_t j = 0; j < i; ++j)
            if (s.film.layers[i] == s.film.layers[j])
                throw Error("aov", fmt::format("'{}' is listed twice", layer_info(s.film.layers[i]).name));
    if (!s.film.layers.empty() && s.look.aov != Aov::Shaded) throw Error("aov", "layers are rendered beside the shaded image only");
    if (s.runtime.threads < 0 || s.runtime.threads > kMaxThreads)
        throw Error("threads", fmt::format("must be between 0 (all cores) and {}", kMaxThreads));
    return look;
}

} // namespace

void validate(const RenderSettings& s) { (void)checked(s); }

ValidSettings::ValidSettings(RenderSettings settings) : settings_(std::move(settings)), look_fresnel_(checked(settings_)) {}

void ValidSettings::set_film_size(int width, int height) {
    Film film = settings_.film;
    film.width = width, film.height = height;
    validate_film(film);
    settings_.film = film;
}

void ValidSettings::set_camera(const Camera& camera) {
    camera.validate();
    settings_.camera = camera;
}

} // namespace glance
