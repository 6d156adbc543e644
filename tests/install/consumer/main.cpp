// A program built against the installed glance package, once through CMake's find_package and
// once through pkg-config: a Fresnel value, a render, the versions, and glm as a consumer
// configures it (glance imposes no GLM macros: .r is glm's alias of .x). The headers by module
// (glance/<module>/x.h), and one by its old path, which forwards.
#include <glance/env/env.h>
#include <glance/fresnel/fresnel.h>
#include <glance/fresnel/materials.h>
#include <glance/render/render.h>
#include <glance/version.h> // a header's 0.2 path: its forwarding header, kept for one release

#include <cmath>
#include <cstdio>
#include <string>

int main() {
    const double f0 = glance::fresnel::dielectric(1.0, 1.5);
    const glance::Scene scene = glance::load_scene("sphere");
    const glance::Environment env(glance::make_default_environment(64));
    glance::RenderSettings settings;
    settings.film.width = settings.film.height = 16;
    settings.film.spp = 1;
    settings.camera = glance::frame_bounds(scene.bounds(), 40.0f, 1.0f);
    glance::apply_named_material(settings.look.material, "gold");
    const glance::Image image = glance::render(scene, env, settings);
    const glm::vec3 centre(image.at(8, 8)[0], image.at(8, 8)[1], image.at(8, 8)[2]);
    const bool versions = std::string(glance::version()) == GLANCE_VERSION_STRING;
    std::printf("glance %s: F0(1.5) = %.4f, centre of a gold sphere (%.3f, %.3f, %.3f)\n", GLANCE_VERSION_STRING, f0,
                double(centre.r), double(centre.g), double(centre.b));
    return std::abs(f0 - 0.04) < 1e-12 && centre.r > centre.b && versions ? 0 : 1; // gold: more red than blue
}
