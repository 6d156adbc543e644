// Internal to the render module: a tile of the image and the per-task buffers its steps fill
// (integrator.cpp), and the film's steps that average them into the images (film.cpp).
#pragma once

#include "embree_scene.h"
#include "glance/env/env.h"
#include "glance/image/image.h"
#include "glance/render/render.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <span>
#include <vector>

namespace glance::render_detail {

inline constexpr int kTile = 16;

struct Tile {
    int x0, y0, x1, y1;
};

// What a sample adds to the layers (Film::layers), kept only when some are asked for.
struct SampleLayers {
    glm::vec3 fresnel{0.0f}, fresnel_s{0.0f}, fresnel_p{0.0f}, mirror{0.0f}, blinn_phong{0.0f};
    glm::vec2 uv{0.0f};
    float material = -1.0f; ///< Mesh::material + 1, −1 for a miss
};

// Per-task buffers, one entry per sample of a tile: nothing is allocated per pixel.
// Environment lookups are placed and prefetched this many samples ahead of their shading: a
// 16 × 16 tile at 1 spp, about 13 KB of buffers.
constexpr std::size_t kLookupBlock = 256;

struct TileBuffers {
    std::vector<int> perm;
    std::vector<RTCRayHit> primary;
    std::vector<glm::vec3> position, normal;
    std::vector<RTCRay> shadow;
    std::vector<std::size_t> shadow_of; ///< the sample each shadow ray belongs to
    std::vector<float> visibility;      ///< of the light, per sample: 1 lit, 0 shadowed
    std::vector<glm::vec3> colour;      ///< per sample
    std::vector<float> coverage;        ///< per sample: 1 where the ray hit the model
    std::vector<SampleLayers> layers;   ///< per sample, when the film has layers
    std::vector<glm::vec3> lookup_dir;  ///< per sample of a block: the direction its environment lookup takes
    std::vector<EnvFootprint> lookup;   ///< per sample of a block: the texels that lookup reads
    TileBuffers(int spp, bool with_layers) {
        const std::size_t n = std::size_t(kTile) * kTile * std::size_t(spp);
        perm.resize(std::size_t(spp));
        primary.resize(n), position.resize(n), normal.resize(n), shadow.resize(n), shadow_of.resize(n);
        visibility.resize(n), colour.resize(n), coverage.resize(n), lookup_dir.resize(kLookupBlock), lookup.resize(kLookupBlock);
        if (with_layers) layers.resize(n);
    }
};

inline bool is_hit(const RTCRayHit& rh) { return rh.hit.geomID != RTC_INVALID_GEOMETRY_ID; }

/// Step 6: the pixel's samples averaged into the image. With a transparent background the colour
/// is the mean over the samples that hit (kept straight, not premultiplied) and alpha the coverage.
void resolve(const Tile& t, int spp, bool transparent, const TileBuffers& b, Image& img);
/// Step 6 for the layers, by the rules of Film::layers.
void resolve_layers(const Tile& t, int spp, std::span<const Layer> layers, const TileBuffers& b, std::vector<Image>& out);

} // namespace glance::render_detail
