// glance/env/sh.h — nine spherical harmonics: the ambient irradiance of an environment map.
// Shared by the CPU renderer (glance/render/shading.h) and mirrored by the GLSL shaders.
#pragma once

#include "glance/core/angles.h"
#include "glance/core/export.h"

#include <glm/common.hpp>
#include <glm/vec3.hpp>

#include <array>

namespace glance {

/// Real spherical harmonics up to l = 2 (Ramamoorthi & Hanrahan 2001, "An Efficient
/// Representation for Irradiance Environment Maps", Eq. 3).
inline std::array<float, 9> sh_basis(glm::vec3 d) {
    const float x = d.x, y = d.y, z = d.z;
    return {0.282095f,
            0.488603f * y, 0.488603f * z, 0.488603f * x,
            1.092548f * x * y, 1.092548f * y * z, 0.315392f * (3.0f * z * z - 1.0f),
            1.092548f * x * z, 0.546274f * (x * x - y * y)};
}

/// Irradiance at normal n from nine coefficients of radiance L_lm (in the order of sh_basis):
/// the convolution with the clamped cosine, A0 = π, A1 = 2π/3, A2 = π/4 (ibid., Eqs. 7–8, 13).
inline glm::vec3 sh_irradiance(const std::array<glm::vec3, 9>& coeffs, glm::vec3 n) {
    constexpr float band[9] = {kPi, 2 * kPi / 3, 2 * kPi / 3, 2 * kPi / 3, kPi / 4, kPi / 4, kPi / 4, kPi / 4, kPi / 4};
    const std::array<float, 9> y = sh_basis(n);
    glm::vec3 e(0.0f);
    for (int i = 0; i < 9; ++i) e += band[i] * y[i] * coeffs[i];
    return glm::max(e, glm::vec3(0.0f)); // nine bands can ring slightly negative
}

/// Nine SH coefficients of radiance, and the irradiance they give.
struct IrradianceSH {
    std::array<glm::vec3, 9> coeffs{}; ///< L_lm for l ≤ 2, in the order of sh_basis()
    glm::vec3 irradiance(glm::vec3 n) const { return sh_irradiance(coeffs, n); }
};

/// Rotation of d about +Y by the angle whose cosine and sine are given (right-handed):
/// x' = x cos a + z sin a, z' = −x sin a + z cos a.
inline glm::vec3 rotate_y(glm::vec3 d, float cos_a, float sin_a) {
    return {cos_a * d.x + sin_a * d.z, d.y, -sin_a * d.x + cos_a * d.z};
}

} // namespace glance
