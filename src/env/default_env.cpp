// The built-in environment: a clear-sky day made in code, so glance renders with no downloads.
//
// Sky: a gradient from a pale horizon (radiance ≈ 0.30) to a deeper blue zenith; ground: a warm
// grey that darkens toward the nadir; sun: a disk of radius 0.5° (about the real sun's 0.27°,
// enlarged to span a few texels of a 1024-wide map) at elevation 35°, behind and to the right of
// the default camera, with radiance 3·10^4, i.e. 10^5 × the horizon sky. Its irradiance,
// 3·10^4 · π (0.5°)² ≈ 7.2, is about ten times the sky's, as on a clear day. Texels on the
// sun's edge are supersampled 4 × 4 so the disk is antialiased.
#include "glance/core/angles.h"
#include "glance/env/env.h"
#include "rows.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace glance {

namespace {
constexpr float kSunRadiance = 3.0e4f;
constexpr float kSunRadiusDeg = 0.5f;

glm::vec3 sun_direction() {
    const float elev = radians(35.0f), azim = radians(50.0f); // azimuth from +Z toward +X
    return {std::cos(elev) * std::sin(azim), std::sin(elev), std::cos(elev) * std::cos(azim)};
}

glm::vec3 sky(glm::vec3 d) {
    const glm::vec3 horizon(0.30f, 0.31f, 0.33f), zenith(0.06f, 0.12f, 0.30f);
    const glm::vec3 ground_near(0.12f, 0.10f, 0.08f), ground_far(0.05f, 0.045f, 0.04f);
    if (d.y >= 0.0f) {
        const float t = std::pow(d.y, 0.5f);
        glm::vec3 c = horizon * (1.0f - t) + zenith * t;
        // A soft aureole around the sun, as forward scattering makes on a clear day.
        const float cos_sun = glm::dot(d, sun_direction());
        c += glm::vec3(0.6f, 0.55f, 0.45f) * std::exp((cos_sun - 1.0f) * 40.0f);
        return c;
    }
    const float t = std::min(1.0f, -d.y * 1.5f);
    const float blend = std::clamp(-d.y * 60.0f, 0.0f, 1.0f); // ~1° soft horizon
    const glm::vec3 ground = ground_near * (1.0f - t) + ground_far * t;
    return horizon * (1.0f - blend) + ground * blend;
}
} // namespace

Image make_default_environment(int width) {
    const int w = std::max(width, 16), h = w / 2;
    Image img(w, h, 3);
    const glm::vec3 sun = sun_direction();
    const float cos_radius = std::cos(radians(kSunRadiusDeg));
    const float texel_deg = 360.0f / float(w);
    const float cos_near = std::cos(radians(kSunRadiusDeg + 2.0f * texel_deg));
    const glm::vec3 sun_colour = glm::vec3(1.0f, 0.96f, 0.90f) * kSunRadiance;
    // Texels are independent: rows in parallel give the same image on any number of threads.
    detail::for_each_row(h, [&](int j) {
        for (int i = 0; i < w; ++i) {
            const glm::vec3 d = uv_to_direction({(i + 0.5f) / w, (j + 0.5f) / h});
            glm::vec3 c = sky(d);
            if (glm::dot(d, sun) > cos_near) { // near the sun: area coverage by 4 × 4 samples
                float covered = 0.0f;
                for (int sy = 0; sy < 4; ++sy)
                    for (int sx = 0; sx < 4; ++sx) {
                        const glm::vec3 ds = uv_to_direction({(i + (sx + 0.5f) / 4) / w, (j + (sy + 0.5f) / 4) / h});
                        covered += glm::dot(ds, sun) > cos_radius ? 1.0f / 16.0f : 0.0f;
                    }
                c = c * (1.0f - covered) + sun_colour * covered;
            }
            float* p = img.at(i, j);
            p[0] = c.x;
            p[1] = c.y;
            p[2] = c.z;
        }
    });
    return img;
}

} // namespace glance
