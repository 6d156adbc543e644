// libFuzzer harness: every image writer glance has (PNG, OpenEXR, Radiance .hdr, PFM) through
// glance::encode_image, and glance's own decoder on what they wrote.
//
// Then the multi-layer EXR writer (encode_exr_layers) on the same pixels as layers (below).
//
// Input: byte 0 picks the width (1..64), byte 1 the height (1..64), byte 2 the channels (bit 0:
// 3 or 4) and the tone map (bits 1..2 mod 3: none, reinhard, aces); bytes 3..6 are the exposure,
// a raw float (NaN, ±inf, denormals and huge values all occur: encode_image documents no range
// and refuses a non-finite exposure with glance::Error); the rest are the pixels, raw floats,
// repeated when the input is shorter than the image (zeros when there are none).
//
// Traps (crashes the fuzzer reports), besides the sanitizers: an exception other than
// glance::Error; any output that does not decode, or decodes to another size; a linear output
// (.exr, .hdr, .pfm) that decodes to NaN or infinity; a PFM or EXR colour that is not the input ×
// 2^exposure as the writers document it (NaN written as 0, ±inf and beyond as ±FLT_MAX).
#include <glance/core/error.h>
#include <glance/image/image.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <limits>
#include <string>
#include <vector>

namespace {

[[noreturn]] void fail(const char* what, int x = -1, int y = -1, int c = -1, float got = 0, float want = 0) {
    std::fprintf(stderr, "fuzz_encode: %s (x %d, y %d, c %d: got %a, expected %a)\n", what, x, y, c, double(got),
                 double(want));
    std::abort();
}

// What the linear writers promise for a value v × scale (src/image/exr.cpp, pfm.cpp).
float documented_linear(float v) {
    if (std::isnan(v)) return 0.0f;
    return std::clamp(v, -std::numeric_limits<float>::max(), std::numeric_limits<float>::max());
}

bool same_float(float a, float b) { return a == b && std::signbit(a) == std::signbit(b); }

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size < 7) return 0;
    const int width = data[0] % 64 + 1, height = data[1] % 64 + 1;
    const int channels = (data[2] & 1) ? 4 : 3;
    const glance::ToneMap tone_maps[3] = {glance::ToneMap::None, glance::ToneMap::Reinhard, glance::ToneMap::Aces};
    glance::WriteOptions options;
    options.tone_map = tone_maps[((data[2] >> 1) & 3) % 3];
    std::memcpy(&options.exposure, data + 3, 4);

    glance::Image image(width, height, channels);
    const std::uint8_t* px = data + 7;
    const std::size_t px_floats = (size - 7) / 4;
    if (px_floats > 0)
        for (std::size_t i = 0; i < image.pixels.size(); ++i) std::memcpy(&image.pixels[i], px + (i % px_floats) * 4, 4);

    const glance::ImageFormat formats[4] = {glance::ImageFormat::Png, glance::ImageFormat::Exr,
                                            glance::ImageFormat::Hdr, glance::ImageFormat::Pfm};
    for (const glance::ImageFormat format : formats) {
        std::vector<unsigned char> bytes;
        try {
            bytes = glance::encode_image(format, image, options);
        } catch (const glance::Error&) {
            // A refusal is fine, but only of an exposure the API says it refuses.
            if (std::isfinite(options.exposure)) fail("encode_image refused a finite exposure");
            continue;
        } catch (const std::exception& e) {
            std::fprintf(stderr, "fuzz_encode: encode threw a non-glance exception: %s\n", e.what());
            std::abort();
        }
        if (!std::isfinite(options.exposure)) fail("encode_image accepted a non-finite exposure");
        glance::Image back;
        try {
            back = glance::decode_image(bytes, "fuzz-output");
        } catch (const glance::Error& e) {
            std::fprintf(stderr, "fuzz_encode: the output does not decode: %s\n", e.what());
            std::abort();
        }
        if (back.width != width || back.height != height) fail("the output decodes to another size");
        if (back.pixels.size() != std::size_t(back.width) * back.height * back.channels)
            fail("decoded pixel count is not width x height x channels");
        for (const float v : back.pixels)
            if (!std::isfinite(v)) fail("the output decodes to NaN or infinity");
        if (format != glance::ImageFormat::Exr && format != glance::ImageFormat::Pfm) continue;
        // The float formats keep every finite value exactly (EXR: FLOAT channels, lossless ZIP);
        // EXR's colour is premultiplied by alpha, OpenEXR's convention (PFM has no alpha).
        const float scale = std::exp2(options.exposure);
        const bool premultiplied = format == glance::ImageFormat::Exr && image.channels == 4;
        for (int y = 0; y < height; ++y)
            for (int x = 0; x < width; ++x)
                for (int c = 0; c < 3; ++c) {
                    const float linear = image.at(x, y)[c] * scale;
                    const float want = documented_linear(premultiplied ? linear * image.at(x, y)[3] : linear);
                    const float got = back.at(x, y)[c];
                    if (!same_float(got, want)) fail("a linear value is not input x 2^exposure", x, y, c, got, want);
                }
    }

    // The multi-layer EXR (--aov): the same pixels as one to three layers of 1..4 channels (bits
    // 3..7 of byte 2), and once a name the writer must refuse. Traps: a refusal of a valid set,
    // an accepted invalid one, a beauty that does not decode as the single-layer EXR's, or a
    // channel list that is not R, G, B (A) and every "layer.letter".
    if (!std::isfinite(options.exposure)) return 0;
    const int n_layers = (data[2] >> 3) % 3 + 1;
    const bool bad_name = ((data[2] >> 5) & 7) == 7;
    std::vector<glance::Image> layer_images;
    std::vector<glance::ImageLayer> layers;
    const char* letters[4] = {"Z", "UV", "XYZ", "RGBA"};
    for (int k = 0; k < n_layers; ++k) {
        const int c = (data[2] >> (3 + k)) % 4 + 1;
        glance::Image& l = layer_images.emplace_back(width, height, c);
        for (std::size_t i = 0; i < l.pixels.size(); ++i) l.pixels[i] = image.pixels[i % image.pixels.size()];
    }
    for (int k = 0; k < n_layers; ++k)
        layers.push_back({(bad_name && k == n_layers - 1) ? "bad.name" : "layer" + std::to_string(k), letters[layer_images[k].channels - 1],
                          &layer_images[k], k == 0});
    std::vector<unsigned char> bytes;
    try {
        bytes = glance::encode_exr_layers(image, layers, options);
    } catch (const glance::Error&) {
        if (!bad_name) fail("encode_exr_layers refused valid layers");
        return 0;
    }
    if (bad_name) fail("encode_exr_layers accepted a layer name with a '.'");
    const glance::Image back = glance::decode_image(bytes, "fuzz-layers");
    const float scale = std::exp2(options.exposure);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            for (int c = 0; c < 3; ++c) {
                const float linear = image.at(x, y)[c] * scale;
                const float want = documented_linear(channels == 4 ? linear * image.at(x, y)[3] : linear);
                if (!same_float(back.at(x, y)[c], want)) fail("a layered EXR's beauty is not input x 2^exposure", x, y, c);
            }
    std::vector<std::string> names = glance::exr_channel_names(bytes, "fuzz-layers"), want = {"R", "G", "B"};
    if (channels == 4) want.push_back("A");
    for (const glance::ImageLayer& l : layers)
        for (const char ch : l.channels) want.push_back(l.name + "." + ch);
    std::sort(names.begin(), names.end());
    std::sort(want.begin(), want.end());
    if (names != want) fail("the layered EXR's channels are not the beauty's and the layers'");
    return 0;
}
