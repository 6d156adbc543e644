// The light for the Blinn-Phong layer, found at the brightest point of the map.
//
// Rule (also in docs/ARCHITECTURE.md):
//  1. Luminance Y = Rec. 709 weights of each texel; ω_j its exact solid angle.
//  2. Blur: Yb = Σ w ω Y / Σ w ω over the 5 × 5 neighbourhood with binomial weights
//     w = [1 4 6 4 1] ⊗ [1 4 6 4 1] (σ ≈ 1 texel; wrapping in u, clamped in v). Weighting by ω
//     makes the blur an average over solid angle, so texels squeezed near the poles do not count
//     extra. One hot texel is diluted about 7× (256/36), a light three texels wide keeps about
//     two thirds of its level, so a lone texel must be ~5× brighter than the sun to win.
//  3. The peak is the texel of largest Yb.
//  4. The light's region: texels 8-connected to the peak whose own Y ≥ 5% of Yb(peak), within
//     10° of the peak (a light, not a bright half of the sky).
//  5. Direction = normalize(Σ_region ω Y d); irradiance E = Σ_region ω RGB (at normal incidence,
//     the whole region treated as one distant light); solid angle = Σ_region ω.
#include "glance/core/angles.h"
#include "light_search.h"
#include "rows.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>

namespace glance::detail {

namespace {
constexpr float kRegionThreshold = 0.05f; // of the blurred peak
constexpr float kRegionRadiusDeg = 10.0f;
constexpr double kBinomial[5] = {1, 4, 6, 4, 1};

} // namespace

std::vector<float> luminance_of(const Image& map) {
    std::vector<float> y(std::size_t(map.width) * map.height);
    for_each_row(map.height, [&](int j) {
        for (int i = 0; i < map.width; ++i) {
            const float* p = map.at(i, j);
            y[std::size_t(j) * map.width + i] = luminance(p[0], p[1], p[2]);
        }
    });
    return y;
}

LightRegion find_light(const Image& map, const std::vector<float>& y) {
    const int w = map.width, h = map.height;
    std::vector<double> omega(h);
    for (int j = 0; j < h; ++j) omega[j] = texel_solid_angle(j, w, h);

    // Steps 2 and 3: blurred maximum. The kernel is separable: a horizontal pass per row (ω is
    // constant along a row), then the vertical pass weighted by each row's ω. The horizontal sums
    // are kept in float (half the memory of a large map) and are at most 16 × kMaxRadiance, far
    // inside float's range; the vertical pass and every sum below are in double.
    std::vector<float> hx(y.size());
    for_each_row(h, [&](int j) {
        const float* row = &y[std::size_t(j) * w];
        const auto blur = [&](int i, auto column) {
            double acc = 0.0;
            for (int di = -2; di <= 2; ++di) acc += kBinomial[di + 2] * row[column(i + di)];
            hx[std::size_t(j) * w + i] = float(acc);
        };
        const auto wrapped = [w](int i) { return (i % w + w) % w; };
        const auto inside = [](int i) { return i; };
        // The first and last two texels reach across the seam; the interior needs no modulo.
        const int edge = std::min(2, w);
        for (int i = 0; i < edge; ++i) blur(i, wrapped);
        for (int i = 2; i < w - 2; ++i) blur(i, inside);
        for (int i = std::max(edge, w - 2); i < w; ++i) blur(i, wrapped);
    });
    // The vertical pass, each row's first maximum; then the first row holding the largest.
    std::vector<double> row_best(h, -1.0);
    std::vector<int> row_px(h, 0);
    for_each_row(h, [&](int j) {
        double den = 0.0;
        int rows[5];
        double weight[5];
        for (int dj = -2; dj <= 2; ++dj) {
            rows[dj + 2] = std::clamp(j + dj, 0, h - 1);
            weight[dj + 2] = kBinomial[dj + 2] * omega[rows[dj + 2]];
            den += 16.0 * weight[dj + 2];
        }
        for (int i = 0; i < w; ++i) {
            double num = 0.0;
            for (int k = 0; k < 5; ++k) num += weight[k] * hx[std::size_t(rows[k]) * w + i];
            const double yb = num / den;
            if (yb > row_best[j]) {
                row_best[j] = yb;
                row_px[j] = i;
            }
        }
    });
    double best = -1.0;
    int px = 0, py = 0;
    for (int j = 0; j < h; ++j)
        if (row_best[j] > best) {
            best = row_best[j];
            px = row_px[j];
            py = j;
        }

    // Step 4: flood fill from the peak.
    LightRegion out;
    out.mask.assign(std::size_t(w) * h, 0);
    const float threshold = kRegionThreshold * float(best);
    const glm::vec3 peak_dir = uv_to_direction({(px + 0.5f) / w, (py + 0.5f) / h});
    const float min_cos = std::cos(radians(kRegionRadiusDeg));
    std::vector<std::pair<int, int>> stack{{px, py}};
    out.mask[std::size_t(py) * w + px] = 1;
    glm::dvec3 weighted_dir(0.0), e(0.0);
    double solid_angle = 0.0;
    while (!stack.empty()) {
        const auto [i, j] = stack.back();
        stack.pop_back();
        const glm::vec3 d = uv_to_direction({(i + 0.5f) / w, (j + 0.5f) / h});
        const float* p = map.at(i, j);
        weighted_dir += omega[j] * double(y[std::size_t(j) * w + i]) * glm::dvec3(d);
        e += omega[j] * glm::dvec3(p[0], p[1], p[2]);
        solid_angle += omega[j];
        for (int dj = -1; dj <= 1; ++dj)
            for (int di = -1; di <= 1; ++di) {
                const int jj = j + dj, ii = (i + di + w) % w;
                if (jj < 0 || jj >= h) continue;
                const std::size_t k = std::size_t(jj) * w + ii;
                if (out.mask[k] || y[k] < threshold || !(y[k] > 0.0f)) continue;
                const glm::vec3 dn = uv_to_direction({(ii + 0.5f) / w, (jj + 0.5f) / h});
                if (glm::dot(dn, peak_dir) < min_cos) continue;
                out.mask[k] = 1;
                stack.emplace_back(ii, jj);
            }
    }
    const double len = glm::length(weighted_dir);
    out.light.direction = len > 0.0 ? glm::vec3(weighted_dir / len) : peak_dir;
    out.light.irradiance = glm::vec3(e);
    out.light.solid_angle = float(solid_angle);
    return out;
}

EnvStats measure(const Image& map, const std::vector<float>& y, const std::vector<std::uint8_t>& mask) {
    const int w = map.width, h = map.height;
    EnvStats s;
    s.min_luminance = *std::min_element(y.begin(), y.end());
    s.max_luminance = *std::max_element(y.begin(), y.end());
    float min_positive = s.max_luminance;
    for (const float v : y)
        if (v > 0.0f) min_positive = std::min(min_positive, v);
    s.dynamic_range_stops = s.max_luminance > 0.0f ? std::log2(s.max_luminance / min_positive) : 0.0f;

    // Sky level: the 95th percentile by solid angle of Y outside the light's region, read from a
    // histogram of log2 Y with 8192 bins over the map's range (bins ≤ 0.4% wide for 40 stops).
    constexpr int kBins = 8192;
    const double lo = std::log2(double(min_positive)), hi = std::log2(double(std::max(s.max_luminance, min_positive)));
    const double span = std::max(hi - lo, 1e-6);
    // Each texel's bin in parallel (kInLight, kZero or 0..kBins-1), then the sums in texel order.
    constexpr std::int16_t kInLight = -1, kZero = -2;
    std::vector<std::int16_t> bins(y.size());
    for_each_row(h, [&](int j) {
        for (int i = 0; i < w; ++i) {
            const std::size_t k = std::size_t(j) * w + i;
            if (mask[k])
                bins[k] = kInLight;
            else if (!(y[k] > 0.0f))
                bins[k] = kZero;
            else // clamped in double before the conversion to int (a value past int's range is UB)
                bins[k] =
                    std::int16_t(std::clamp((std::log2(double(y[k])) - lo) / span * kBins, 0.0, double(kBins - 1)));
        }
    });
    std::vector<double> hist(kBins, 0.0);
    double zero = 0.0, total = 0.0;
    for (int j = 0; j < h; ++j) {
        const double om = texel_solid_angle(j, w, h);
        for (int i = 0; i < w; ++i) {
            const std::int16_t bin = bins[std::size_t(j) * w + i];
            if (bin == kInLight) continue;
            total += om;
            if (bin == kZero)
                zero += om;
            else
                hist[bin] += om;
        }
    }
    s.sky_level = s.max_luminance;
    double acc = zero;
    if (acc >= 0.95 * total)
        s.sky_level = 0.0f;
    else
        for (int b = 0; b < kBins; ++b) {
            acc += hist[b];
            if (acc >= 0.95 * total) {
                s.sky_level = float(std::exp2(lo + (b + 1) * span / kBins)); // the bin's upper edge
                break;
            }
        }
    return s;
}

} // namespace glance::detail
