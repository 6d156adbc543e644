// A material's colour texture: the bytes of a PNG or JPEG through glance's hardened decoders
// (src/image/ldr.cpp: libpng's and libjpeg-turbo's own checks, allocation only after the file
// shows it can hold the pixels), then linear RGBA texels.
#include "scene/texture.h"

#include "glance/error.h"

#include <cstring>
#include <utility>

namespace glance::detail {

SurfaceTexture TextureBudget::decode(const std::vector<unsigned char>& bytes, const std::string& what, std::string name) {
    const bool png = bytes.size() >= 8 && std::memcmp(bytes.data(), "\x89PNG\r\n\x1a\n", 8) == 0;
    const bool jpeg = bytes.size() >= 3 && std::memcmp(bytes.data(), "\xff\xd8\xff", 3) == 0;
    if (!png && !jpeg) throw Error(what + ": not a PNG or JPEG image (the texture formats glance reads)");
    // decode_image sniffs the same signatures, so only the two 8-bit sRGB decoders can run here.
    const Image image = decode_image(bytes, what, limits_);
    add(std::int64_t(image.width) * image.height);
    SurfaceTexture t;
    t.name = std::move(name);
    t.width = image.width;
    t.height = image.height;
    t.texels.resize(std::size_t(image.width) * std::size_t(image.height));
    const int c = image.channels;
    for (std::size_t i = 0; i < t.texels.size(); ++i) {
        const float* p = image.pixels.data() + i * std::size_t(c);
        t.texels[i] = glm::vec4(p[0], p[1], p[2], c == 4 ? p[3] : 1.0f);
    }
    return t;
}

double surface_data_bytes(const Scene& scene) {
    double bytes = 0.0;
    for (const Mesh& m : scene.meshes)
        bytes += double(m.uvs.size()) * sizeof(glm::vec2) + double(m.colours.size()) * sizeof(glm::vec4);
    for (const SurfaceTexture& t : scene.textures) bytes += double(t.texels.size()) * sizeof(glm::vec4);
    return bytes;
}

void TextureBudget::add(std::int64_t texels) {
    texels_ += texels;
    if (texels_ > limits_.max_pixels)
        throw Error(model_ + ": its textures hold more than " + std::to_string(limits_.max_pixels) +
                    " texels in all, the limit of one image");
}

void TextureBudget::charge_copy(const SurfaceTexture& texture) { add(std::int64_t(texture.width) * texture.height); }

} // namespace glance::detail

namespace glance {

const char* wrap_name(SurfaceTexture::Wrap w) {
    switch (w) {
    case SurfaceTexture::Wrap::ClampToEdge: return "clamp";
    case SurfaceTexture::Wrap::MirroredRepeat: return "mirrored";
    case SurfaceTexture::Wrap::Repeat: break;
    }
    return "repeat";
}

} // namespace glance
