// Internal to the env module: the search for the light, and the statistics of a map.
#pragma once

#include "glance/env.h"

#include <cstdint>
#include <vector>

namespace glance::detail {

struct LightRegion {
    EnvLight light;                 ///< in map space (no rotation applied)
    std::vector<std::uint8_t> mask; ///< 1 for texels in the light's region
};

/// Rec. 709 luminance of every texel, row-major: computed once, read by both functions below.
std::vector<float> luminance_of(const Image& map);

LightRegion find_light(const Image& map, const std::vector<float>& y);

/// Min/max luminance, dynamic range, and the sky level outside mask.
EnvStats measure(const Image& map, const std::vector<float>& y, const std::vector<std::uint8_t>& mask);

/// Projects the map, without the masked texels, onto nine SH coefficients (map space).
IrradianceSH project_sh(const Image& map, const std::vector<std::uint8_t>& mask);

} // namespace glance::detail
