// Internal to the env module: the search for the light, and the statistics of a map.
#pragma once

#include "glance/env/env.h"

#include <cstdint>
#include <vector>

namespace glance::detail {

/// The largest radiance a map keeps: larger finite texels are lowered to it on load (and counted
/// in replaced_texels). 2^104 ≈ 2.03e31 leaves float a factor of 2^24 above it, more than any sum
/// glance forms of one texel needs: the light search's blur (16), a region's irradiance (4π), the
/// SH projection and its irradiance (about 440), shading and 4096 samples a pixel. So every sum
/// below, the light and the ambient SH stay finite; a map may still be brighter than any real one.
inline constexpr float kMaxRadiance = 0x1p104f;

struct LightRegion {
    EnvLight light;                 ///< in map space (no rotation applied)
    std::vector<std::uint8_t> mask; ///< 1 for texels in the light's region
};

/// Rec. 709 luminance of every texel, row-major: computed once, read by both functions below.
std::vector<float> luminance_of(const Image& map);

/// The map's texels must be finite and in [0, kMaxRadiance] (Environment's constructor sees to it).
LightRegion find_light(const Image& map, const std::vector<float>& y);

/// Min/max luminance, dynamic range, and the sky level outside mask.
EnvStats measure(const Image& map, const std::vector<float>& y, const std::vector<std::uint8_t>& mask);

/// Projects the map, without the masked texels, onto nine SH coefficients (map space).
IrradianceSH project_sh(const Image& map, const std::vector<std::uint8_t>& mask);

} // namespace glance::detail
