#include "glance/core/angles.h"
#include "glance/env/env.h"

#include "glance/core/error.h"
#include "glance/fresnel/fresnel.h"
#include "glance/fresnel/simd.h"
#include "light_search.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <new>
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
// Written once for a float and for a batch of them (simd::Float: select for the branches), lane
// for lane the same bits.
using fresnel::select;

// atan(x) on [−1, 1]: odd minimax polynomial, |error| < 1e-5 rad (the classic 11th-order fit,
// e.g. in N. Hughes' and in A. Fog's notes on fast math); extended to atan2 by octant folding.
template <class T> T fast_atan2(T y, T x) {
    using std::abs, std::max, std::min;
    const T ax = abs(x), ay = abs(y);
    const T hi = max(ax, ay), lo = min(ax, ay);
    const T t = select(hi > T(0.0f), lo / hi, T(0.0f)), t2 = t * t;
    T a = t * (T(0.99997726f) + t2 * (T(-0.33262347f) + t2 * (T(0.19354346f) + t2 * (T(-0.11643287f) +
              t2 * (T(0.05265332f) + t2 * T(-0.01172120f))))));
    a = select(ay > ax, T(0.5f * kPi) - a, a);
    a = select(x < T(0.0f), T(kPi) - a, a);
    return select(y < T(0.0f), -a, a);
}
// acos(x): Abramowitz & Stegun 4.4.46, sqrt(1 − x) · P7(x) on [0, 1], |error| ≤ 2e-8 rad;
// acos(−x) = π − acos(x).
template <class T> T fast_acos(T x) {
    using std::abs, std::min, std::sqrt;
    const T ax = min(abs(x), T(1.0f));
    const T p = T(1.5707963050f) + ax * (T(-0.2145988016f) + ax * (T(0.0889789874f) + ax * (T(-0.0501743046f) +
                ax * (T(0.0308918810f) + ax * (T(-0.0170881256f) + ax * (T(0.0066700901f) + ax * T(-0.0012624911f)))))));
    const T r = sqrt(T(1.0f) - ax) * p;
    return select(x < T(0.0f), T(kPi) - r, r);
}
// The lat-long (u, v) of a direction (env.h's convention) with the polynomials above.
template <class T> void uv_fast(T x, T y, T z, T& u, T& v) {
    u = T(0.5f) + fast_atan2(z, x) / T(2.0f * kPi);
    v = fast_acos(y) / T(kPi);
}
// Texel coordinates (u W − ½, v H − ½) of a direction, the lookup's first half.
template <class T> void texel_coordinates(T x, T y, T z, int w, int h, T& tx, T& ty) {
    T u, v;
    uv_fast(x, y, z, u, v);
    tx = u * T(float(w)) - T(0.5f);
    ty = v * T(float(h)) - T(0.5f);
}

// The lookup's second half: the four texels about (x, y) = (fx + tx, fy + ty) and the weights.
EnvFootprint place(float x, float y, float fx, float fy, int ix, int iy, int w, int h) {
    // u is in [0, 1], so ix is in [-1, w - 1]: a wrap by one period, without integer division
    // (three divisions were a tenth of a lookup); anything else, as NaN's index, by the modulo.
    const int x0 = ix >= 0 && ix < w ? ix : ix == -1 ? w - 1 : ((ix % w) + w) % w;
    const int x1 = x0 + 1 == w ? 0 : x0 + 1;
    const int y0 = std::clamp(iy, 0, h - 1), y1 = std::clamp(iy + 1, 0, h - 1);
    const auto offset = [&](int i, int j) { return (std::size_t(j) * std::size_t(w) + std::size_t(i)) * 3; };
    return {offset(x0, y0), offset(x1, y0), offset(x0, y1), offset(x1, y1), x - fx, y - fy};
}
} // namespace

glm::vec2 direction_to_uv_fast(glm::vec3 d) {
    glm::vec2 uv;
    uv_fast(d.x, d.y, d.z, uv.x, uv.y);
    return uv;
}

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

void Environment::set_rotation(float rotate_deg) {
    if (!std::isfinite(rotate_deg)) throw Error("env rotation", "must be a finite number of degrees");
    // fmod first (exact): a finite but huge angle times π would overflow a float to inf, whose
    // cosine is NaN, and a NaN light direction reached Embree (fuzz_render_options).
    rotate_rad_ = radians(std::fmod(rotate_deg, 360.0f));
    to_map_cos_ = std::cos(-rotate_rad_), to_map_sin_ = std::sin(-rotate_rad_);
}

glm::vec3 Environment::to_map(glm::vec3 world_dir) const {
    return rotate_rad_ == 0.0f ? world_dir : glance::rotate_y(world_dir, to_map_cos_, to_map_sin_);
}

Environment::Environment(Image map, float rotate_deg, std::string name) : map_(std::move(map)), name_(std::move(name)) {
    if (map_.empty()) throw Error(name_ + ": empty environment map");
    set_rotation(rotate_deg);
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
    Environment out = *this;
    out.set_rotation(rotate_deg); // as the constructor
    out.light_.direction = rotate_y(light_map_direction_, out.rotate_rad_);
    return out;
}

// The SH coefficients stay in map space; rotating the query is simpler than rotating them.
glm::vec3 Environment::ambient_irradiance(glm::vec3 world_n) const {
    return sh_.irradiance(glance::rotate_y(world_n, to_map_cos_, to_map_sin_));
}

EnvFootprint Environment::footprint(glm::vec3 world_dir) const {
    const glm::vec3 d = to_map(world_dir);
    float x, y;
    texel_coordinates(d.x, d.y, d.z, map_.width, map_.height, x, y);
    const float fx = std::floor(x), fy = std::floor(y);
    return place(x, y, fx, fy, int(fx), int(fy), map_.width, map_.height);
}

void Environment::footprints(std::span<const glm::vec3> world_dirs, EnvFootprint* out) const {
    using F = simd::Float<simd::kNativeLanes>;
    constexpr int N = F::size;
    const std::size_t n = world_dirs.size(), whole = n - n % N;
    const int w = map_.width, h = map_.height;
    for (std::size_t i = 0; i < whole; i += N) {
        float dx[N], dy[N], dz[N];
        for (int k = 0; k < N; ++k) {
            const glm::vec3 d = to_map(world_dirs[i + k]);
            dx[k] = d.x, dy[k] = d.y, dz[k] = d.z;
        }
        F x, y;
        texel_coordinates(F::load(dx), F::load(dy), F::load(dz), w, h, x, y);
        const F fx = floor(x), fy = floor(y);
        float xs[N], ys[N], fxs[N], fys[N];
        std::int32_t ix[N], iy[N];
        x.store(xs), y.store(ys), fx.store(fxs), fy.store(fys);
        to_int(fx, ix), to_int(fy, iy);
        for (int k = 0; k < N; ++k) {
            out[i + k] = place(xs[k], ys[k], fxs[k], fys[k], ix[k], iy[k], w, h);
            prefetch(out[i + k]);
        }
    }
    for (std::size_t i = whole; i < n; ++i) {
        out[i] = footprint(world_dirs[i]);
        prefetch(out[i]);
    }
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
    try {
        Environment env = spec == "default" ? Environment(make_default_environment(), rotate_deg, "default")
                                            : Environment(load_image(spec, limits, read), rotate_deg, spec);
        if (range == EnvRange::Ldr) return env.to_ldr();
        return env; // moved, not copied (a conditional expression here copied the whole map)
    } catch (const std::bad_alloc&) {
        // Within the limits, yet more than this process may have (a ulimit, a container): named.
        throw Error(spec + ": not enough memory for this map and its analysis");
    }
}

} // namespace glance
