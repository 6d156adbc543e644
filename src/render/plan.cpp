// A render resolved once (glance/render/plan.h): the pinhole camera, the polarizer, the look's shading
// inputs under the map, the output variable's forms and the file materials against the look.
#include "glance/render/plan.h"

#include "glance/core/angles.h"

#include <glm/glm.hpp>

#include <cmath>

namespace glance {

PinholeCamera pinhole_camera(const Camera& cam, int width, int height) {
    // In double from a validated camera (a non-zero view and an up vector not along it; no finite
    // float input overflows or underflows a squared length there).
    const glm::dvec3 wd = glm::normalize(glm::dvec3(cam.position) - glm::dvec3(cam.look_at));
    const glm::dvec3 ud = glm::normalize(glm::cross(glm::dvec3(cam.up), wd));
    return {cam.position,         glm::vec3(ud), glm::vec3(glm::cross(wd, ud)), glm::vec3(wd), std::tan(radians(0.5f * cam.fov_deg)),
            float(width) / float(height), width, height};
}

Polarizer polarizer_of(const std::optional<float>& deg) {
    if (!deg) return {};
    const double t = radians(double(*deg));
    return {true, float(std::cos(t)), float(std::sin(t))};
}

ShadingInputs resolve_shading(const Look& look, const FresnelParams& fresnel, const Environment& env) {
    ShadingInputs in;
    in.kd = look.material.diffuse;
    in.ks = look.material.specular;
    in.shininess = look.material.shininess;
    in.fresnel = fresnel;
    in.light_direction = env.light().direction;
    in.light_irradiance = env.light().irradiance;
    in.ambient_sh = env.ambient_sh().coeffs;
    in.map_cos = std::cos(-env.rotation());
    in.map_sin = std::sin(-env.rotation());
    return in;
}

ShadingInputs resolve_shading(const Look& look, const Environment& env) {
    return resolve_shading(look, resolve_fresnel(look.fresnel, interface_of(look.material)), env);
}

RenderPlan plan_render(const ValidSettings& valid, const Environment& env, const Scene& materials, const Bounds& bounds) {
    const RenderSettings& s = valid.get();
    check_camera_placement(s.camera, bounds);
    RenderPlan plan;
    plan.camera = pinhole_camera(s.camera, s.film.width, s.film.height);
    plan.look = resolve_shading(s.look, valid.look_fresnel(), env);
    const Interface& surface = valid.look_fresnel().surface;
    plan.aov = {s.look.aov, resolve_fresnel({FresnelModel::Schlick}, surface), resolve_fresnel({FresnelModel::Exact}, surface)};
    plan.polarizer = polarizer_of(s.look.polarizer_deg);
    plan.background_pass = plan.polarizer.on ? kUnpolarizedPass : 1.0f;
    plan.surfaces = resolve_surfaces(materials, s.look, plan.look);
    return plan;
}

} // namespace glance
