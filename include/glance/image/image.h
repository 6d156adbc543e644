// glance/image/image.h — a linear float RGB(A) image, its loaders and writers.
//
// Pixels are scene-referred linear radiance, row-major, row 0 at the top. 8-bit inputs (PNG,
// JPEG) are taken as sRGB and decoded to linear on load. Writers pick the format from the file
// extension: .png (exposure, tone map, sRGB, 8 bits) and the linear .exr, .hdr and .pfm (radiance
// × 2^exposure, no tone map). Every write goes to a temporary file in the target folder that is
// written through its descriptor, fsync'ed, and renamed over the target only once complete (the
// folder is then fsync'ed), so a failure never leaves a half-written image. The writer's policy:
// a symbolic link is followed and the file it points to replaced (the link stays a link); a
// dangling link is refused; an existing target must be a regular file (devices, FIFOs, sockets
// and folders are refused); the real user must be able to write it (access(2)) and to write and
// search its folder, and the sticky-folder rule is kept; the new file keeps the old one's
// permission bits (setuid/setgid dropped) and, as root, its owner and group; a new file gets
// 0666 & ~umask. Replacing a file with several hard links leaves the other names on the old data.
#pragma once

#include "glance/core/export.h"

#include "glance/io/file_access.h"

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace glance {

/// Refused before allocation: larger images are treated as hostile or absurd input.
struct ImageLimits {
    int max_side = 32768;
    std::int64_t max_pixels = std::int64_t(1) << 28;
};

/// Why w × h is not a sane image size under limits, or empty when it is.
GLANCE_API std::string image_size_problem(std::int64_t width, std::int64_t height, const ImageLimits& limits = {});
/// Throws glance::Error("<what>: <problem>") when w × h is not a sane image size (what: a file).
GLANCE_API void check_image_size(std::string_view what, std::int64_t width, std::int64_t height,
                      const ImageLimits& limits = {});

struct GLANCE_API Image {
    int width = 0;
    int height = 0;
    int channels = 3; ///< 3 (RGB) or 4 (RGBA, alpha not premultiplied)
    std::vector<float> pixels;

    Image() = default;
    Image(int w, int h, int c);

    float* at(int x, int y) { return pixels.data() + (std::size_t(y) * width + x) * channels; }
    const float* at(int x, int y) const { return pixels.data() + (std::size_t(y) * width + x) * channels; }
    bool empty() const { return pixels.empty(); }
};

/// Loads .hdr (Radiance RGBE), .exr, .png, .jpg/.jpeg and .pfm, detected by content, not name.
/// Throws glance::Error naming the file on anything it cannot read completely.
GLANCE_API Image load_image(const std::string& path, const ImageLimits& limits = {}, const ReadLimits& read = {});

/// The same from bytes already in memory; name is used in error messages.
GLANCE_API Image decode_image(const std::vector<unsigned char>& bytes, const std::string& name, const ImageLimits& limits = {});
/// True when the bytes start as one of the images decode_image reads (by content, not by name):
/// how standard input is told from a model.
GLANCE_API bool is_image_data(const std::vector<unsigned char>& bytes);

enum class ToneMap { None, Reinhard, Aces };
/// tone_map()'s inputs above 2^32 are taken as 2^32 (no operator's result changes; ACES's x² stays finite).
inline constexpr float kToneMapInputMax = 0x1p32f;

/// A tone map as users name it (--tonemap, the Python module, the GLSL's TONE_MAP_X) and what it does.
struct ToneMapInfo {
    ToneMap id;
    std::string_view name;    ///< "none", "reinhard", "aces"
    std::string_view summary; ///< one line for help texts
};
/// Every tone map, in the enum's order: the one list of their names.
GLANCE_API std::span<const ToneMapInfo> tone_maps();
/// The names joined by separator: "none|reinhard|aces" for separator "|".
GLANCE_API std::string tone_map_names(std::string_view separator);

/// Parses a name of tone_maps(); throws glance::Error (field "tone map") listing them otherwise.
GLANCE_API ToneMap parse_tone_map(std::string_view name);

/// Exposure, stops: 2^exposure stays a normal, finite, non-zero float, so exposure × radiance is
/// never NaN (it may round to infinity, which the tone map and the writers clamp).
inline constexpr float kMinExposure = -64.0f, kMaxExposure = 64.0f;

struct WriteOptions {
    float exposure = 0.0f;            ///< stops: every format is scaled by 2^exposure
    ToneMap tone_map = ToneMap::Aces; ///< PNG only; linear formats are never tone mapped
    /// What made the image (glance writes its command line): a PNG tEXt "Comment" chunk and the
    /// EXR "comments" attribute; empty writes neither. Made printable and cut at 4096 bytes.
    std::string comment = {};
};

enum class ImageFormat { Png, Exr, Hdr, Pfm };

/// The output format for a path, from its extension; throws glance::Error for any other.
GLANCE_API ImageFormat format_from_path(const std::string& path);

/// Writes atomically by the policy above. Throws glance::Error on any refusal or failure; the old
/// target is then untouched and no temporary file remains.
GLANCE_API void write_image(const std::string& path, const Image& image, const WriteOptions& options = {});

/// The two halves of write_image, for callers that time them: the file's bytes in memory, and
/// the atomic write of bytes to path.
GLANCE_API std::vector<unsigned char> encode_image(ImageFormat format, const Image& image, const WriteOptions& options = {});
GLANCE_API void write_file(const std::string& path, const std::vector<unsigned char>& bytes);

/// A named layer written beside the beauty in one EXR file: channels "<name>.<c>" for each
/// letter c of channels (OpenEXR's multi-layer naming, which Blender, OIIO and Nuke read).
struct ImageLayer {
    std::string name;
    std::string channels;          ///< one letter per channel of image: "RGB", "XYZ", "Z", ...
    const Image* image = nullptr;  ///< the beauty's size
    bool radiance = false;         ///< scaled by 2^exposure as the beauty is (light layers)
};

/// The beauty in R, G, B (A) and the layers, as 32-bit float channels of one EXR; throws
/// glance::Error for a layer of another size, a channel count that does not match its letters,
/// or a name that is empty, holds a '.' or a control character, or is used twice.
GLANCE_API std::vector<unsigned char> encode_exr_layers(const Image& beauty, std::span<const ImageLayer> layers,
                                                        const WriteOptions& options = {});

/// The channel names of an EXR file (every part), as its header lists them; throws
/// glance::Error naming the file if it is not a readable EXR.
GLANCE_API std::vector<std::string> exr_channel_names(const std::vector<unsigned char>& bytes, const std::string& name);

/// Writes a text file atomically by the same policy. Throws glance::Error on failure.
GLANCE_API void write_text_atomic(const std::string& path, std::string_view text);

/// Throws glance::Error("<path>: <reason>") for every refusal of the policy that can be known
/// before the data exists (what the target is, a dangling link, access, the sticky rule, the
/// name's length), then creates and removes a temporary file beside the target. Call it before
/// long work starts.
GLANCE_API void check_writable(const std::string& path);

/// Throws glance::Error if output exists and is the same file (device and inode, through any
/// symlink or hard link) as one of inputs; "-" is standard input among the inputs and standard
/// output as the output (refused when it is a regular file that is an input), and the built-in names
/// "default", "sphere", "torus" and "teapot" are not files.
GLANCE_API void check_not_an_input(const std::string& output, const std::vector<std::string>& inputs);

/// Installs handlers for every fatal signal that can be caught (SIGINT, SIGTERM, SIGHUP,
/// SIGQUIT, SIGPIPE, SIGALRM, SIGUSR1/2, SIGXCPU, SIGXFSZ, SIGABRT, ... and the real-time
/// signals) that are still at their default action: each removes the temporary files of the
/// writes in progress and ends the process by the same signal's default action (a shell sees
/// 128 + signal: 130, 143). Signals ignored or handled by someone else are left alone. For
/// programs; a library user who handles signals itself should not call it.
GLANCE_API void install_interrupt_cleanup();

// Colour helpers shared by the loaders, writers and tone maps.
GLANCE_API float srgb_to_linear(float v);
GLANCE_API float linear_to_srgb(float v);
GLANCE_API float tone_map(float v, ToneMap op);
inline float luminance(float r, float g, float b) { return 0.2126f * r + 0.7152f * g + 0.0722f * b; } // Rec. 709

} // namespace glance
