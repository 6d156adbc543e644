// The camera, the light's box and the sample offsets of camera.h.
#include "gl/camera.h"

#include "glance/angles.h"
#include "gl/limits.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace glance::gl_detail {

Frame camera_frame(const Camera& cam, const Film& film) {
    const glm::dvec3 wd = glm::normalize(glm::dvec3(cam.position) - glm::dvec3(cam.look_at));
    const glm::dvec3 ud = glm::normalize(glm::cross(glm::dvec3(cam.up), wd));
    return {cam.position, glm::vec3(ud), glm::vec3(glm::cross(wd, ud)), glm::vec3(wd),
            std::tan(radians(0.5f * cam.fov_deg)), float(film.width) / float(film.height)};
}

glm::mat4 view_projection(const Frame& f, const Bounds& b, int width, int height, glm::vec2 jitter) {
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

std::vector<glm::vec2> sample_offsets(int n) {
    if (n == 1) return {{0.5f, 0.5f}};
    const auto hash = [](std::uint32_t x) {
        const std::uint32_t state = x * 747796405u + 2891336453u;
        const std::uint32_t word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
        return (word >> 22u) ^ word;
    };
    const auto unit = [](std::uint32_t x) { return float(x >> 8) * (1.0f / 16777216.0f); };
    std::vector<glm::vec2> s(static_cast<std::size_t>(n));
    const int root = int(std::lround(std::sqrt(float(n))));
    std::vector<int> perm(static_cast<std::size_t>(n));
    for (int k = 0; k < n; ++k) perm[std::size_t(k)] = k;
    for (int k = n - 1; k > 0; --k) std::swap(perm[std::size_t(k)], perm[hash(0x51ed27u + std::uint32_t(k)) % std::uint32_t(k + 1)]);
    for (int k = 0; k < n; ++k) {
        const float jx = unit(hash(std::uint32_t(k) * 2u + 1u)), jy = unit(hash((std::uint32_t(k) * 2u + 2u) * 0x9e3779b9u));
        s[std::size_t(k)] = root * root == n ? glm::vec2((float(k % root) + jx) / float(root), (float(k / root) + jy) / float(root))
                                             : glm::vec2((float(k) + jx) / float(n), (float(perm[std::size_t(k)]) + jy) / float(n));
    }
    return s;
}

} // namespace glance::gl_detail
