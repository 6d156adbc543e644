// libFuzzer harness: a material's texture (src/scene/texture.h), the PNG and JPEG headers it is
// charged from before any pixel buffer exists (issue 22). The first byte says how much of the
// model's texel budget earlier textures already took; the rest is the file. Traps on:
//  * a texture past its budget that was decoded instead of refused from its header (its message
//    must be the budget's, whatever the pixel data holds);
//  * a texture whose size, texel count or values (linear, in [0, 1]) are wrong;
//  * texels that differ from the same file decoded as an image (decode_image, the map's path):
//    the 8-bit path straight to texels and the float path must agree bit for bit.
#include "image/formats.h"
#include "scene/texture.h"

#include <glance/core/error.h>
#include <glance/image/image.h>

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size < 1) return 0;
    const std::vector<unsigned char> bytes(data + 1, data + size);
    glance::ImageLimits limits;
    limits.max_side = 4096;
    limits.max_pixels = 1 << 20;
    const std::int64_t used = std::int64_t(data[0]) << 12; // 0 .. 2^20 - 4096 texels already taken
    const std::string model = "fuzz.obj";
    glance::detail::TextureBudget budget(model, limits);
    if (used > 0) {
        glance::SurfaceTexture earlier;
        earlier.width = int(used);
        earlier.height = 1;
        budget.charge_copy(earlier);
    }
    std::int64_t declared = -1; // the header's texels, when it can be read
    glance::Image as_image;
    try {
        as_image = glance::decode_image(bytes, "fuzz", limits);
        declared = std::int64_t(as_image.width) * as_image.height;
    } catch (const glance::Error&) {
    }
    try {
        const glance::SurfaceTexture t = budget.decode(bytes, "fuzz.mtl: map_Kd 't.png'", "t.png");
        const std::int64_t n = std::int64_t(t.width) * t.height;
        if (t.width < 1 || t.height < 1 || t.width > limits.max_side || t.height > limits.max_side) __builtin_trap();
        if (n + used > limits.max_pixels) __builtin_trap(); // past the budget, yet decoded
        if (t.texels.size() != std::size_t(n)) __builtin_trap();
        if (declared != n || as_image.pixels.empty()) __builtin_trap(); // the image path refused what the texture took
        const int c = as_image.channels;
        for (std::size_t i = 0; i < t.texels.size(); ++i)
            for (int k = 0; k < 4; ++k) {
                const float v = t.texels[i][k];
                if (!(v >= 0.0f && v <= 1.0f)) __builtin_trap();
                const float want = k < c ? as_image.pixels[i * std::size_t(c) + std::size_t(k)] : 1.0f;
                if (v != want) __builtin_trap();
            }
    } catch (const glance::Error& e) {
        // A texture whose header can be read and declares more than the budget has left is
        // refused by the budget, before its pixels are looked at (corrupt or not).
        const bool signature = (bytes.size() >= 8 && std::memcmp(bytes.data(), "\x89PNG\r\n\x1a\n", 8) == 0) ||
                               (bytes.size() >= 3 && std::memcmp(bytes.data(), "\xff\xd8\xff", 3) == 0);
        std::optional<glance::detail::LdrHeader> header;
        if (signature) {
            try {
                header = glance::detail::ldr_header("fuzz", bytes, limits);
            } catch (const glance::Error&) {
            }
        }
        const bool over = header && std::int64_t(header->width) * header->height + used > limits.max_pixels;
        if (over && std::string(e.what()).find("texels in all") == std::string::npos) __builtin_trap();
        // A file the image path decodes and that fits the budget is not refused as a texture.
        if (signature && declared >= 0 && !over) __builtin_trap();
    }
    return 0;
}
