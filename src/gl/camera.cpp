// The jittered projection and the light's box of camera.h.
#include "gl/camera.h"

#include "glance/core/angles.h"
#include "gl/limits.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace glance::gl_detail {

glm::mat4 view_projection(const PinholeCamera& f, const Bounds& b, glm::vec2 jitter) {
    const int width = f.width, height = f.height;
    const glm::dvec3 o(f.origin), c(b.center());
    const double r = std::max(double(b.radius()), 1e-6 * std::max(1.0, glm::length(c)));
    const double d = glm::length(c - o);
    const double far = d + 1.01 * r + 1e-6 * d;
    const double near = std::max(d - 1.01 * r, far * 1e-5);
    glm::dmat4 view(1.0); // rows u, v, w; columns in glm are [col][row]
    const glm::dvec3 u(f.u), v(f.v), w(f.w);
    for (int i = 0; i < 3; ++i) {
        view[i][0] = u[i];
        view[i][1] = v[i];
        view[i][2] = w[i];
    }
    view[3][0] = -glm::dot(u, o);
    view[3][1] = -glm::dot(v, o);
    view[3][2] = -glm::dot(w, o);
    glm::dmat4 proj(0.0);
    proj[0][0] = 1.0 / (double(f.tan_half) * double(f.aspect));
    proj[1][1] = 1.0 / double(f.tan_half);
    proj[2][2] = -(far + near) / (far - near);
    proj[3][2] = -2.0 * far * near / (far - near);
    proj[2][3] = -1.0;
    // NDC shift: the sample at (px + jx, py + jy), image row 0 at the top, lands on the centre.
    glm::dmat4 shift(1.0);
    shift[3][0] = 2.0 * (0.5 - double(jitter.x)) / width;
    shift[3][1] = 2.0 * (double(jitter.y) - 0.5) / height;
    return glm::mat4(shift * proj * view);
}

LightBox light_box(glm::vec3 light, const Bounds& b) {
    const glm::dvec3 l = glm::normalize(glm::dvec3(light));
    const glm::dvec3 helper = std::abs(l.y) < 0.9 ? glm::dvec3(0, 1, 0) : glm::dvec3(1, 0, 0);
    const glm::dvec3 u = glm::normalize(glm::cross(helper, l)), v = glm::cross(l, u);
    const glm::dvec3 c(b.center());
    const double r = 1.01 * std::max(double(b.radius()), 1e-6);
    glm::dmat4 m(1.0); // x = u·(p − c)/r, y = v·(p − c)/r, z = −l·(p − c)/r
    for (int i = 0; i < 3; ++i) {
        m[i][0] = u[i] / r;
        m[i][1] = v[i] / r;
        m[i][2] = -l[i] / r;
    }
    m[3][0] = -glm::dot(u, c) / r;
    m[3][1] = -glm::dot(v, c) / r;
    m[3][2] = glm::dot(l, c) / r;
    return {glm::mat4(m), glm::vec3(c + r * l), glm::vec3(r * u), glm::vec3(r * v), float(2.0 * r / kShadowMapSize),
            float(0.5 / r)};
}

} // namespace glance::gl_detail
