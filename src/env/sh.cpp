#include "glance/env/env.h"

#include "light_search.h"
#include "rows.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace glance {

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
    // Each row's sums in parallel, then the rows added in order: the same bits on any number of
    // threads.
    std::vector<std::array<glm::dvec3, 9>> rows(h);
    for_each_row(h, [&](int j) {
        const double theta = (double(j) + 0.5) / h * std::numbers::pi;
        const float st = float(std::sin(theta)), ct = float(std::cos(theta));
        std::array<glm::dvec3, 9> row{};
        for (int i = 0; i < w; ++i) {
            if (mask[std::size_t(j) * w + i]) continue;
            const float* p = map.at(i, j);
            const glm::dvec3 l(p[0], p[1], p[2]);
            const std::array<float, 9> y = sh_basis({st * cos_phi[i], ct, st * sin_phi[i]});
            for (int k = 0; k < 9; ++k) row[k] += double(y[k]) * l;
        }
        rows[j] = row;
    });
    std::array<glm::dvec3, 9> acc{};
    for (int j = 0; j < h; ++j) {
        const double om = texel_solid_angle(j, w, h);
        for (int k = 0; k < 9; ++k) acc[k] += om * rows[j][k];
    }
    IrradianceSH sh;
    for (int k = 0; k < 9; ++k) sh.coeffs[k] = glm::vec3(acc[k]);
    return sh;
}

} // namespace detail
} // namespace glance
