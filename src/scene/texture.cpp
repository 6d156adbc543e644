// A material's colour texture: the bytes of a PNG or JPEG through glance's hardened decoders
// (src/image/ldr.cpp: libpng's and libjpeg-turbo's own checks, allocation only after the file
// shows it can hold the pixels), then linear RGBA texels.
#include "scene/texture.h"

#include "glance/core/error.h"
#include "image/formats.h"
#include "io/memory.h"

#include <fmt/core.h>

#include <array>
#include <cstring>
#include <new>
#include <utility>

namespace glance::detail {

SurfaceTexture TextureBudget::decode(const std::vector<unsigned char>& bytes, const std::string& what, std::string name) {
    const bool png = bytes.size() >= 8 && std::memcmp(bytes.data(), "\x89PNG\r\n\x1a\n", 8) == 0;
    const bool jpeg = bytes.size() >= 3 && std::memcmp(bytes.data(), "\xff\xd8\xff", 3) == 0;
    if (!png && !jpeg) throw Error(what + ": not a PNG or JPEG image (the texture formats glance reads)");
    // Everything is charged from the header, before any pixel buffer exists: the image limits,
    // the model's texel budget, and the memory the texture takes decoded (linear RGBA floats,
    // and its 8-bit pixels while they are converted) beside the textures already decoded. A
    // 32 KB PNG can declare 16384 x 16384 pixels of one bit.
    const LdrHeader header = ldr_header(what, bytes, limits_);
    const std::int64_t texels = std::int64_t(header.width) * header.height;
    add(texels);
    const double need = double(texels_) * sizeof(glm::vec4) + double(texels) * header.channels;
    if (io::exceeds_memory(need))
        throw Error(fmt::format("{}: {}x{} texels take {:.0f} MiB decoded (with the model's other textures), more than "
                                "this machine's memory allows",
                                what, header.width, header.height, need / (1 << 20)));
    std::array<float, 256> lut{};
    for (int i = 0; i < 256; ++i) lut[std::size_t(i)] = srgb_to_linear(float(i) / 255.0f);
    SurfaceTexture t;
    try {
        const Ldr8 image = decode_ldr8(what, bytes, limits_);
        t.width = image.width;
        t.height = image.height;
        t.texels.resize(std::size_t(image.width) * std::size_t(image.height));
        const std::size_t c = std::size_t(image.channels);
        for (std::size_t i = 0; i < t.texels.size(); ++i) {
            const unsigned char* p = image.pixels.data() + i * c;
            t.texels[i] = glm::vec4(lut[p[0]], lut[p[1]], lut[p[2]], c == 4 ? float(p[3]) / 255.0f : 1.0f);
        }
    } catch (const std::bad_alloc&) {
        throw Error(fmt::format("{}: not enough memory to decode its {}x{} texels", what, header.width, header.height));
    }
    t.name = std::move(name);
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
