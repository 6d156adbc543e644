// A program built against the installed glance package: header-only Fresnel plus the library.
#include <glance/env.h>
#include <glance/fresnel.h>

#include <cmath>
#include <cstdio>

int main() {
    const double f0 = glance::fresnel::dielectric(1.0, 1.5);
    const glance::Environment env(glance::make_default_environment(64));
    const glm::vec3 up = env.radiance({0.0f, 1.0f, 0.0f});
    std::printf("F0(1.5) = %.4f, zenith radiance %.3f\n", f0, double(up.z));
    return std::abs(f0 - 0.04) < 1e-12 && up.z > 0.0f ? 0 : 1;
}
