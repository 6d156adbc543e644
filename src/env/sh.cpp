#include "glance/env.h"

#include "light_search.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace glance {

// Real spherical harmonics up to l = 2 (Ramamoorthi & Hanrahan 2001, Eq. 3).
std::array<float, 9> sh_basis(glm::vec3 d) {
    const float x = d.x, y = d.y, z = d.z;
    return {0.282095f,
            0.488603f * y, 0.488603f * z, 0.488603f * x,
            1.092548f * x * y, 1.092548f * y * z, 0.315392f * (3.0f * z * z - 1.0f),
            1.092548f * x * z, 0.546274f * (x * x - y * y)};
}

glm::vec3 IrradianceSH::irradiance(glm::vec3 n) const {
    // Convolution with the clamped cosine: A0 = π, A1 = 2π/3, A2 = π/4 (Eq. 8 there).
    constexpr float pi = std::numbers::pi_v<float>;
    constexpr float band[9] = {pi, 2 * pi / 3, 2 * pi / 3, 2 * pi / 3, pi / 4, pi / 4, pi / 4, pi / 4, pi / 4};
    const std::array<float, 9> y = sh_basis(n);
    glm::vec3 e(0.0f);
    for (int i = 0; i < 9; ++i) e += band[i] * y[i] * coeffs[i];
    return glm::max(e, glm::vec3(0.0f)); // nine bands can ring slightly negative
}

namespace detail {

IrradianceSH project_sh(const Image& map, const std::vector<std::uint8_t>& mask) {
    std::array<glm::dvec3, 9> acc{};
    for (int j = 0; j < map.height; ++j) {
        const double w = texel_solid_angle(j, map.width, map.height);
        for (int i = 0; i < map.width; ++i) {
            if (mask[std::size_t(j) * map.width + i]) continue;
            const glm::vec3 d = uv_to_direction({(i + 0.5f) / map.width, (j + 0.5f) / map.height});
            const float* p = map.at(i, j);
            const glm::dvec3 l(p[0], p[1], p[2]);
            const std::array<float, 9> y = sh_basis(d);
            for (int k = 0; k < 9; ++k) acc[k] += w * double(y[k]) * l;
        }
    }
    IrradianceSH sh;
    for (int k = 0; k < 9; ++k) sh.coeffs[k] = glm::vec3(acc[k]);
    return sh;
}

} // namespace detail
} // namespace glance
