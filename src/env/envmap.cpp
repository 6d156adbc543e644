#include "glance/angles.h"
#include "glance/env.h"

#include "glance/error.h"
#include "light_search.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace glance {

namespace {

glm::vec3 rotate_y(glm::vec3 d, float a) { return glance::rotate_y(d, std::cos(a), std::sin(a)); }

// NaN, Inf and negative radiance cannot be rendered; they become 0 and are counted. Finite
// texels above detail::kMaxRadiance (a sum of them would overflow float, and the light search
// would lose the brightest one) are lowered to it and counted too.
long long sanitize(Image& map) {
    long long replaced = 0;
    for (float& v : map.pixels)
        if (!std::isfinite(v) || v < 0.0f) {
            replaced += !(v < 0.0f && v > -0.01f); // DWAB's small negative overshoot is not news
            v = 0.0f;
        } else if (v > detail::kMaxRadiance) {
            ++replaced;
            v = detail::kMaxRadiance;
        }
    return replaced;
}
} // namespace

glm::vec2 direction_to_uv(glm::vec3 d) {
    const float y = std::clamp(d.y, -1.0f, 1.0f);
    return {0.5f + std::atan2(d.z, d.x) / (2.0f * kPi), std::acos(y) / kPi};
}

namespace {
// atan(x) on [−1, 1]: odd minimax polynomial, |error| < 1e-5 rad (the classic 11th-order fit,
// e.g. in N. Hughes' and in A. Fog's notes on fast math); extended to atan2 by octant folding.
float fast_atan2(float y, float x) {
    const float ax = std::abs(x), ay = std::abs(y);
    const float hi = std::max(ax, ay), lo = std::min(ax, ay);
    const float t = hi > 0.0f ? lo / hi : 0.0f, t2 = t * t;
    float a = t * (0.99997726f + t2 * (-0.33262347f + t2 * (0.19354346f + t2 * (-0.11643287f + t2 * (0.05265332f + t2 * -0.01172120f)))));
    if (ay > ax) a = 0.5f * kPi - a;
    if (x < 0.0f) a = kPi - a;
    return y < 0.0f ? -a : a;
}
// acos(x): Abramowitz & Stegun 4.4.46, sqrt(1 − x) · P7(x) on [0, 1], |error| ≤ 2e-8 rad;
// acos(−x) = π − acos(x).
float fast_acos(float x) {
    const float ax = std::min(std::abs(x), 1.0f);
    const float p = 1.5707963050f + ax * (-0.2145988016f + ax * (0.0889789874f + ax * (-0.0501743046f + ax * (0.0308918810f +
                    ax * (-0.0170881256f + ax * (0.0066700901f + ax * -0.0012624911f))))));
    const float r = std::sqrt(1.0f - ax) * p;
    return x < 0.0f ? kPi - r : r;
}

// Inlined into footprint() (an exported function is not, unless the library is built with
// -fno-semantic-interposition; this does not depend on it).
inline glm::vec2 uv_fast(glm::vec3 d) { return {0.5f + fast_atan2(d.z, d.x) / (2.0f * kPi), fast_acos(d.y) / kPi}; }
} // namespace

glm::vec2 direction_to_uv_fast(glm::vec3 d) { return uv_fast(d); }

glm::vec3 uv_to_direction(glm::vec2 uv) {
    const float phi = (uv.x - 0.5f) * 2.0f * kPi, theta = uv.y * kPi;
    const float st = std::sin(theta);
    return {st * std::cos(phi), std::cos(theta), st * std::sin(phi)};
}

double texel_solid_angle(int j, int width, int height) {
    const double t0 = std::numbers::pi * j / height, t1 = std::numbers::pi * (j + 1) / height;
    return 2.0 * std::numbers::pi / width * (std::cos(t0) - std::cos(t1));
}

glm::vec3 EnvLight::colour() const {
    const float y = intensity();
    return y > 0.0f ? irradiance / y : glm::vec3(1.0f);
}
float EnvLight::intensity() const { return luminance(irradiance.x, irradiance.y, irradiance.z); }

Environment::Environment(Image map, float rotate_deg, std::string name)
    // fmod first (exact): a finite but huge angle times π would overflow a float to inf, whose
    // cosine is NaN, and a NaN light direction reached Embree (fuzz_render_options).
    : map_(std::move(map)), rotate_rad_(radians(std::fmod(rotate_deg, 360.0f))), name_(std::move(name)) {
    if (map_.empty()) throw Error(name_ + ": empty environment map");
    if (!std::isfinite(rotate_deg)) throw Error("env rotation", "must be a finite number of degrees");
    if (map_.channels != 3) { // drop alpha: an environment is radiance only
        Image rgb(map_.width, map_.height, 3);
        for (std::size_t i = 0, n = std::size_t(map_.width) * map_.height; i < n; ++i)
            for (int c = 0; c < 3; ++c) rgb.pixels[i * 3 + c] = map_.pixels[i * map_.channels + c];
        map_ = std::move(rgb);
    }
    const long long replaced = sanitize(map_);
    const std::vector<float> y = detail::luminance_of(map_);
    detail::LightRegion region = detail::find_light(map_, y);
    stats_ = detail::measure(map_, y, region.mask);
    stats_.replaced_texels = replaced;
    sh_ = detail::project_sh(map_, region.mask);
    light_ = region.light;
    light_map_direction_ = light_.direction;
    light_.direction = rotate_y(light_map_direction_, rotate_rad_);
}

Environment Environment::rotated(float rotate_deg) const {
    if (!std::isfinite(rotate_deg)) throw Error("env rotation", "must be a finite number of degrees");
    Environment out = *this;
    out.rotate_rad_ = radians(std::fmod(rotate_deg, 360.0f)); // as the constructor
    out.light_.direction = rotate_y(light_map_direction_, out.rotate_rad_);
    return out;
}

// The SH coefficients stay in map space; rotating the query is simpler than rotating them.
glm::vec3 Environment::ambient_irradiance(glm::vec3 world_n) const {
    return sh_.irradiance(rotate_y(world_n, -rotate_rad_));
}

EnvFootprint Environment::footprint(glm::vec3 world_dir) const {
    const glm::vec2 uv = uv_fast(rotate_rad_ == 0.0f ? world_dir : rotate_y(world_dir, -rotate_rad_));
    const float x = uv.x * map_.width - 0.5f, y = uv.y * map_.height - 0.5f;
    const float fx = std::floor(x), fy = std::floor(y);
    const int w = map_.width, h = map_.height;
    // u is in [0, 1], so fx is in [-1, w - 1]: a wrap by one period, without integer division
    // (three divisions were a tenth of a lookup); anything else, as NaN's index, by the modulo.
    const int ix = int(fx);
    const int x0 = ix >= 0 && ix < w ? ix : ix == -1 ? w - 1 : ((ix % w) + w) % w;
    const int x1 = x0 + 1 == w ? 0 : x0 + 1;
    const int y0 = std::clamp(int(fy), 0, h - 1), y1 = std::clamp(int(fy) + 1, 0, h - 1);
    const auto offset = [&](int i, int j) { return (std::size_t(j) * std::size_t(w) + std::size_t(i)) * 3; };
    return {offset(x0, y0), offset(x1, y0), offset(x0, y1), offset(x1, y1), x - fx, y - fy};
}

Environment Environment::to_ldr() const {
    const float sky = stats_.sky_level > 0.0f ? stats_.sky_level : 1.0f;
    Image ldr = map_;
    for (float& v : ldr.pixels) {
        const float code = std::round(linear_to_srgb(std::clamp(v / sky, 0.0f, 1.0f)) * 255.0f);
        v = srgb_to_linear(code / 255.0f) * sky;
    }
    Environment out(std::move(ldr), degrees(rotate_rad_), name_ + " (8-bit)");
    out.stats_.replaced_texels = stats_.replaced_texels;
    return out;
}

Environment load_environment(const std::string& spec, EnvRange range, float rotate_deg, const ImageLimits& limits,
                             const ReadLimits& read) {
    Environment env = spec == "default" ? Environment(make_default_environment(), rotate_deg, "default")
                                        : Environment(load_image(spec, limits, read), rotate_deg, spec);
    if (range == EnvRange::Ldr) return env.to_ldr();
    return env; // moved, not copied (a conditional expression here copied the whole map)
}

} // namespace glance
