// Internal to the scene module: a material's colour texture from the bytes of its file, shared
// by the OBJ (map_Kd) and glTF (baseColorTexture) loaders (texture.cpp).
#pragma once

#include "glance/image/image.h"
#include "glance/scene/scene.h"

#include <cstdint>
#include <string>
#include <vector>

namespace glance::detail {

/// All the textures of one model together may hold at most as many texels as one image may
/// (ImageLimits::max_pixels, 2^28): a file cannot multiply the image limit by naming many.
class TextureBudget {
  public:
    explicit TextureBudget(const std::string& model, const ImageLimits& limits = {}) : model_(model), limits_(limits) {}
    /// Decodes a PNG or JPEG (the two formats glTF 2.0 §3.8.1 allows, and the two 8-bit formats of
    /// glance/image/image.h) by the hardened readers, 8-bit sRGB to linear by the exact EOTF and alpha
    /// linear; what names it in messages ("m.gltf: image 0 'a.png'"). Throws glance::Error.
    SurfaceTexture decode(const std::vector<unsigned char>& bytes, const std::string& what, std::string name);
    /// Counts a copy of a decoded texture (one image under another sampler) against the same
    /// budget: copies hold texels too. Throws glance::Error past the limit.
    void charge_copy(const SurfaceTexture& texture);

  private:
    void add(std::int64_t texels);
    const std::string& model_;
    ImageLimits limits_;
    std::int64_t texels_ = 0;
};

/// Bytes a scene's textures, uvs and colours hold (for the memory check).
double surface_data_bytes(const Scene& scene);

} // namespace glance::detail
