// glance/env/env.h — the equirectangular (lat-long) environment map and the light found in it.
//
// Convention (Blender, three.js and F3D agree): +Y is up; a direction d = (x, y, z) maps to
//   u = 0.5 + atan2(z, x) / (2π),   v = acos(y) / π,
// with (u, v) = (0, 0) at the top-left corner of the image and texel (i, j) centred at
// ((i + 0.5)/W, (j + 0.5)/H). The centre of the panorama (u = 0.5) lies toward +X; a camera
// looking toward −Z sees the column u = 0.25. Lookups are bilinear, wrapping in u.
#pragma once

#include "glance/core/export.h"
#include "glance/io/file_access.h"
#include "glance/image/image.h"
#include "glance/env/sh.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace glance {

GLANCE_API glm::vec2 direction_to_uv(glm::vec3 d);
/// The same with polynomial atan2 and acos (lookups use it): within 4e-6 of direction_to_uv in
/// u and v, a hundredth of a texel of a 2048-wide map (tests/env).
GLANCE_API glm::vec2 direction_to_uv_fast(glm::vec3 d);
GLANCE_API glm::vec3 uv_to_direction(glm::vec2 uv);

/// Exact solid angle of one texel in row j of a W × H lat-long map:
/// (2π / W) · (cos θ_top − cos θ_bottom).
GLANCE_API double texel_solid_angle(int j, int width, int height);

/// The light glance places at the brightest point of the map (see docs/ARCHITECTURE.md, "Light").
struct GLANCE_API EnvLight {
    glm::vec3 direction{0.0f, 1.0f, 0.0f}; ///< unit vector toward the light, world space
    glm::vec3 irradiance{0.0f};            ///< RGB irradiance at normal incidence from its region
    float solid_angle = 0.0f;              ///< of the region, steradians
    /// Chromaticity: irradiance / its luminance (all ones for a black map).
    glm::vec3 colour() const;
    float intensity() const; ///< luminance of irradiance
};

struct EnvStats {
    float min_luminance = 0.0f, max_luminance = 0.0f;
    float dynamic_range_stops = 0.0f; ///< log2(max / smallest positive luminance)
    float sky_level = 0.0f;           ///< 95th percentile (by solid angle) of luminance outside the light
    long long replaced_texels = 0;    ///< NaN, Inf or negative values set to 0, and values above 2^104 lowered to it, on load
};

enum class EnvRange { Hdr, Ldr };

/// Where one bilinear lookup reads: the offsets of its four texels in the map's floats and the
/// weights between them. Environment::radiance(d) is fetch(footprint(d)); a caller with many
/// directions (a tile's mirror rays) takes every footprint first and prefetches it, so the
/// texel fetches, which miss the cache, overlap instead of waiting one after another.
struct EnvFootprint {
    std::size_t t00 = 0, t10 = 0, t01 = 0, t11 = 0; ///< (x0, y0), (x1, y0), (x0, y1), (x1, y1)
    float tx = 0.0f, ty = 0.0f;
};

class GLANCE_API Environment {
  public:
    /// Takes a lat-long map; rotate_deg turns the environment about +Y (right-handed).
    explicit Environment(Image map, float rotate_deg = 0.0f, std::string name = "environment");

    glm::vec3 radiance(glm::vec3 world_dir) const { return fetch(footprint(world_dir)); } ///< bilinear lookup
    /// The two halves of radiance(d): where the lookup reads, then the blend of what it reads.
    EnvFootprint footprint(glm::vec3 world_dir) const;
    /// footprint() of each direction into out (as many), SIMD lanes at a time, each prefetched.
    void footprints(std::span<const glm::vec3> world_dirs, EnvFootprint* out) const;
    glm::vec3 fetch(const EnvFootprint& f) const {
        const float* p = map_.pixels.data();
        const auto texel = [p](std::size_t t) { return glm::vec3(p[t], p[t + 1], p[t + 2]); };
        const glm::vec3 top = texel(f.t00) * (1.0f - f.tx) + texel(f.t10) * f.tx;
        const glm::vec3 bottom = texel(f.t01) * (1.0f - f.tx) + texel(f.t11) * f.tx;
        return top * (1.0f - f.ty) + bottom * f.ty;
    }
    /// Asks the cache for a footprint's texels ahead of fetch(f) (a hint; no effect on results).
    void prefetch(const EnvFootprint& f) const {
#if defined(__GNUC__)
        const float* p = map_.pixels.data();
        __builtin_prefetch(p + f.t00), __builtin_prefetch(p + f.t10 + 2);
        __builtin_prefetch(p + f.t01), __builtin_prefetch(p + f.t11 + 2);
#else
        (void)f;
#endif
    }
    const EnvLight& light() const { return light_; }
    const EnvStats& stats() const { return stats_; }
    /// Irradiance from everything but the light's region (so the light is not counted twice).
    glm::vec3 ambient_irradiance(glm::vec3 world_n) const;
    const Image& image() const { return map_; }
    /// The ambient SH in map space, and the turn about +Y from map to world (radians): a
    /// world normal n is looked up as ambient_sh().irradiance(rotate_y(n, cos(−a), sin(−a))).
    const IrradianceSH& ambient_sh() const { return sh_; }
    float rotation() const { return rotate_rad_; }
    const std::string& name() const { return name_; } ///< what it was loaded from ("default", a path)
    /// 8-bit version (the note's image c): scale so sky_level maps to 1, clamp to [0, 1], quantize
    /// to 8-bit sRGB, decode and scale back, so only the range above the sky is lost.
    Environment to_ldr() const;
    /// The same map turned by rotate_deg about +Y instead (as constructing it so would give,
    /// without searching the map for its light again): for a rotation slider.
    Environment rotated(float rotate_deg) const;

  private:
    /// Checks the turn and sets rotate_rad_ and the cosine and sine derived from it.
    void set_rotation(float rotate_deg);
    glm::vec3 to_map(glm::vec3 world_dir) const; ///< a world direction turned into map space

    Image map_;
    float rotate_rad_ = 0.0f;
    float to_map_cos_ = 1.0f, to_map_sin_ = 0.0f; ///< cos(−rotate_rad_), sin(−rotate_rad_): world → map
    std::string name_;
    EnvLight light_;
    glm::vec3 light_map_direction_{0.0f, 1.0f, 0.0f}; ///< light_.direction before the turn
    EnvStats stats_;
    IrradianceSH sh_; ///< map space
};

/// The built-in environment (no file): blue sky gradient, ground, and a sun of radius 0.5° about
/// 10^5 times brighter than the sky at the horizon.
GLANCE_API Image make_default_environment(int width = 1024);

/// "default" or a path to .hdr/.exr/.pfm/.png/.jpg. Throws glance::Error naming the file.
GLANCE_API Environment load_environment(const std::string& spec, EnvRange range = EnvRange::Hdr, float rotate_deg = 0.0f,
                             const ImageLimits& limits = {}, const ReadLimits& read = {});

} // namespace glance
