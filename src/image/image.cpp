#include "glance/image/image.h"

#include "formats.h"
#include "glance/core/error.h"
#include "glance/io/file_access.h"
#include "io/memory.h"

#include <stb_image_write.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <new>
#include <cstring>
#include <filesystem>

namespace glance {

std::string image_size_problem(std::int64_t width, std::int64_t height, const ImageLimits& limits) {
    const auto size = std::to_string(width) + "x" + std::to_string(height);
    if (width <= 0 || height <= 0) return "invalid image size " + size;
    if (width > limits.max_side || height > limits.max_side)
        return "image size " + size + " exceeds the limit of " + std::to_string(limits.max_side) + " pixels per side";
    if (width * height > limits.max_pixels)
        return "image size " + size + " exceeds the limit of " + std::to_string(limits.max_pixels) + " pixels";
    // Within the limits, an image is still refused from its header when its float pixels alone
    // (RGBA, the largest form any decoder makes) would not fit this machine's memory.
    const double bytes = double(width) * double(height) * 4.0 * sizeof(float);
    if (io::exceeds_memory(bytes))
        return "image size " + size + " needs " + std::to_string(std::llround(bytes / (1 << 20))) +
               " MiB of pixels, more than this machine's memory allows";
    return {};
}

void check_image_size(std::string_view what, std::int64_t width, std::int64_t height, const ImageLimits& limits) {
    const std::string problem = image_size_problem(width, height, limits);
    if (!problem.empty()) throw Error(std::string(what) + ": " + problem);
}

Image::Image(int w, int h, int c) : width(w), height(h), channels(c), pixels(std::size_t(w) * h * c, 0.0f) {}

namespace {

bool starts_with(const std::vector<unsigned char>& b, std::string_view magic) {
    return b.size() >= magic.size() && std::memcmp(b.data(), magic.data(), magic.size()) == 0;
}

} // namespace

std::vector<unsigned char> detail::encode_png(const Image& image, const WriteOptions& options, bool display_values) {
    // sRGB encoding through a 2^16-entry table over [0, 1] after the tone map: the curve is
    // steepest at 0 (12.92 · 255 codes per unit), where a step of 2^-16 is 0.05 of a code.
    constexpr int kSteps = 1 << 16;
    const float scale = std::exp2(options.exposure);
    // Both loops in parallel (each value is its own): the same bytes on any number of threads.
    std::vector<unsigned char> to_code(kSteps + 1);
    tbb::parallel_for(tbb::blocked_range<int>(0, kSteps + 1), [&](const tbb::blocked_range<int>& r) {
        for (int i = r.begin(); i < r.end(); ++i)
            to_code[i] = static_cast<unsigned char>(std::lround(linear_to_srgb(float(i) / kSteps) * 255.0f));
    });
    // Straight into the rows encode_png_rows takes (a filter byte before each), no copy between.
    const std::size_t row = std::size_t(image.width) * image.channels;
    std::vector<unsigned char> rows(std::size_t(image.height) * (row + 1));
    tbb::parallel_for(tbb::blocked_range<int>(0, image.height), [&](const tbb::blocked_range<int>& r) {
        for (int y = r.begin(); y < r.end(); ++y) {
            const float* in = image.pixels.data() + std::size_t(y) * row;
            unsigned char* out = rows.data() + std::size_t(y) * (row + 1) + 1;
            for (std::size_t i = 0; i < row; ++i) {
                const bool alpha = image.channels == 4 && i % 4 == 3;
                float v = in[i];
                if (display_values && !alpha) v = srgb_to_linear(std::clamp(v, 0.0f, 1.0f));
                if (!alpha) v = tone_map(v * scale, options.tone_map);
                // Into [0, 1] before rounding, NaN to 0 (std::clamp passes NaN through, and
                // lround(NaN) is an index of 2^63): the table index is always in [0, kSteps].
                const float unit = v > 0.0f ? std::min(v, 1.0f) : 0.0f;
                out[i] = to_code[std::size_t(std::lround(unit * float(kSteps)))];
            }
        }
    });
    return detail::encode_png_rows(std::move(rows), image.width, image.height, image.channels, options.comment);
}

Image load_image(const std::string& path, const ImageLimits& limits, const ReadLimits& read) {
    return decode_image(read_user_file(path, read), path, limits);
}

bool is_image_data(const std::vector<unsigned char>& bytes) {
    return starts_with(bytes, "#?") || starts_with(bytes, "\x76\x2f\x31\x01") || starts_with(bytes, "PF") ||
           starts_with(bytes, "Pf") || starts_with(bytes, "\x89PNG") || starts_with(bytes, "\xff\xd8");
}

Image decode_image(const std::vector<unsigned char>& bytes, const std::string& path, const ImageLimits& limits) {
    if (bytes.empty()) throw Error(path + ": empty file");
    try {
        if (starts_with(bytes, "#?")) return detail::decode_radiance_hdr(path, bytes, limits);
        if (starts_with(bytes, "\x76\x2f\x31\x01")) return detail::decode_exr(path, bytes, limits);
        if (starts_with(bytes, "PF") || starts_with(bytes, "Pf")) return detail::decode_pfm(path, bytes, limits);
        if (starts_with(bytes, "\x89PNG")) return detail::decode_png(path, bytes, limits);
        if (starts_with(bytes, "\xff\xd8")) return detail::decode_jpeg(path, bytes, limits);
    } catch (const std::bad_alloc&) {
        // Within the limits, yet more than this process may have (a ulimit, a container): the
        // file is named, as for any other refusal.
        throw Error(path + ": not enough memory to decode this image");
    }
    throw Error(path + ": unknown image format (expected Radiance .hdr, OpenEXR, PFM, PNG or JPEG)");
}

ImageFormat format_from_path(const std::string& path) {
    const std::string ext = lower_extension(path);
    if (ext == ".png") return ImageFormat::Png;
    if (ext == ".exr") return ImageFormat::Exr;
    if (ext == ".hdr") return ImageFormat::Hdr;
    if (ext == ".pfm") return ImageFormat::Pfm;
    throw Error(path + ": unknown output type '" + ext + "' (valid: .png, .exr, .hdr, .pfm)");
}

void write_file(const std::string& path, const std::vector<unsigned char>& bytes) { detail::write_file_atomic(path, bytes); }

void write_text_atomic(const std::string& path, std::string_view text) {
    write_file(path, std::vector<unsigned char>(text.begin(), text.end()));
}

void check_writable(const std::string& path) {
    // Every check of the writer's policy, then a temporary file created and removed beside the
    // target: what access(2) cannot know (quotas, a read-only or root-squashed mount) shows here.
    detail::AtomicFile probe(path);
}

std::vector<unsigned char> encode_image(ImageFormat format, const Image& image, const WriteOptions& options) {
    if (!std::isfinite(options.exposure)) throw Error("exposure", "must be a finite number");
    const float scale = std::exp2(options.exposure);
    switch (format) {
    case ImageFormat::Png: return detail::encode_png(image, options);
    case ImageFormat::Exr: return detail::encode_exr(image, scale, options.comment);
    case ImageFormat::Hdr: return detail::encode_radiance_hdr(image, scale);
    case ImageFormat::Pfm: return detail::encode_pfm(image, scale);
    }
    return {};
}

void write_image(const std::string& path, const Image& image, const WriteOptions& options) {
    write_file(path, encode_image(format_from_path(path), image, options));
}

} // namespace glance
