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
    // Directions of texel centres from per-row and per-column sines and cosines (the convention
    // of uv_to_direction, separated).
    const int w = map.width, h = map.height;
    std::vector<float> cos_phi(w), sin_phi(w);
    for (int i = 0; i < w; ++i) {
        const double phi = (double(i) + 0.5) / w * 2.0 * std::numbers::pi - std::numbers::pi;
        cos_phi[i] = float(std::cos(phi));
        sin_phi[i] = float(std::sin(phi));
    }
    std::array<glm::dvec3, 9> acc{};
    for (int j = 0; j < h; ++j) {
        const double theta = (double(j) + 0.5) / h * std::numbers::pi;
        const float st = float(std::sin(theta)), ct = float(std::cos(theta));
        const double om = texel_solid_angle(j, w, h);
        std::array<glm::dvec3, 9> row{};
        for (int i = 0; i < w; ++i) {
            if (mask[std::size_t(j) * w + i]) continue;
            const float* p = map.at(i, j);
            const glm::dvec3 l(p[0], p[1], p[2]);
            const std::array<float, 9> y = sh_basis({st * cos_phi[i], ct, st * sin_phi[i]});
            for (int k = 0; k < 9; ++k) row[k] += double(y[k]) * l;
        }
        for (int k = 0; k < 9; ++k) acc[k] += om * row[k];
    }
    IrradianceSH sh;
    for (int k = 0; k < 9; ++k) sh.coeffs[k] = glm::vec3(acc[k]);
    return sh;
}

} // namespace detail
} // namespace glance
