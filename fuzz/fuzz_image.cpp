// libFuzzer harness: every image decoder glance has (Radiance .hdr, OpenEXR, PFM, PNG, JPEG),
// chosen by the content's signature exactly as glance::load_image chooses.
// The image limits are lowered so a hostile header cannot make the harness allocate gigabytes.
#include <glance/core/error.h>
#include <glance/image/image.h>

#include <cstddef>
#include <cstdint>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::vector<unsigned char> bytes(data, data + size);
    glance::ImageLimits limits;
    limits.max_side = 4096;
    limits.max_pixels = 1 << 22;
    try {
        const glance::Image img = glance::decode_image(bytes, "fuzz", limits);
        if (img.pixels.size() != std::size_t(img.width) * img.height * img.channels) __builtin_trap();
    } catch (const glance::Error&) {
    }
    return 0;
}
