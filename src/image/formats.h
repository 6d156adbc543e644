// Internal to the image module: one reader and writer per file format.
#pragma once

#include "glance/image/image.h"

#include <span>
#include <string>
#include <string_view>
#include <sys/stat.h>
#include <sys/types.h>
#include <vector>

namespace glance::detail {


/// Writes bytes to path through a temporary file in the same folder, renamed on success, by the
/// policy described at the top of atomic_file.cpp.
void write_file_atomic(const std::string& path, const std::vector<unsigned char>& bytes);

/// Every fatal signal that can be caught (and is not ignored or handled already): remove the
/// registered temporary files, then end by the signal's default action.
void install_signal_handlers();

/// "a regular file", "a directory", "a character device", "a FIFO (named pipe)", ...
std::string_view describe_file_type(mode_t mode);

/// The sticky-folder rule of rename(2) and unlink(2): in a folder with S_ISVTX, only the file's
/// owner, the folder's owner or a process with CAP_FOWNER may replace the file.
bool sticky_forbids(mode_t dir_mode, uid_t dir_uid, uid_t file_uid, uid_t uid, bool cap_fowner);

/// ".<name>.tmp-XXXXXX" (six random characters), the name shortened (never inside a UTF-8
/// sequence) so that the whole fits name_max bytes.
std::string temp_name_for(const std::string& name, long name_max);

/// The file a write to path replaces or creates, after every check that can be made before it
/// is written (see atomic_file.cpp); throws glance::Error naming path and the reason.
struct WriteTarget {
    explicit WriteTarget(const std::string& path);
    ~WriteTarget();
    WriteTarget(const WriteTarget&) = delete;
    WriteTarget& operator=(const WriteTarget&) = delete;

    std::string given;  ///< the path as the caller gave it
    std::string shown;  ///< for messages: the path, and where it leads if it is a symlink
    std::string folder; ///< the folder of the file replaced or created (symlinks resolved)
    std::string name;   ///< its name in that folder
    int dirfd = -1;     ///< that folder, open
    bool folder_syncable = true; ///< false when the folder could only be opened with O_PATH
    long name_max = 255;
    bool exists = false;
    struct stat old {}; ///< the existing file, when exists
};

/// A temporary file beside the target, created by the policy; removed in the destructor unless
/// commit() renamed it into place.
class AtomicFile {
  public:
    explicit AtomicFile(const std::string& target);
    ~AtomicFile();
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;
    std::string temp_path() const;
    /// All bytes, through the descriptor (short writes and EINTR handled); throws on failure.
    void write(const unsigned char* data, std::size_t size);
    /// fsync, close, rename over the target, fsync the folder; throws glance::Error on failure.
    void commit();

  private:
    void discard(); ///< closes and removes the temporary file unless committed

    WriteTarget target_;
    std::string temp_;
    int fd_ = -1;
    int slot_ = -1;
    bool committed_ = false;
};

Image decode_radiance_hdr(const std::string& path, const std::vector<unsigned char>& bytes,
                          const ImageLimits& limits);
std::vector<unsigned char> encode_radiance_hdr(const Image& image, float scale);

Image decode_pfm(const std::string& path, const std::vector<unsigned char>& bytes, const ImageLimits& limits);
std::vector<unsigned char> encode_pfm(const Image& image, float scale);

/// 8-bit RGB(A) pixels to PNG bytes (png_writer.cpp; libdeflate's fastest level: renders are
/// large and short-lived).
std::vector<unsigned char> encode_png8(const std::vector<unsigned char>& pixels, int width, int height, int channels,
                                       const std::string& comment = {});
/// The same from rows that each start with one spare byte (height × (1 + width × channels)),
/// filtered in place and compressed into the file: no copy of the image beside it.
std::vector<unsigned char> encode_png_rows(std::vector<unsigned char> rows, int width, int height, int channels,
                                           const std::string& comment = {});
/// An image to PNG as write_image writes it (exposure, tone map, sRGB); display_values: the
/// values are already sRGB-encoded in [0, 1] (a canvas), decoded on the way rather than in a copy.
std::vector<unsigned char> encode_png(const Image& image, const WriteOptions& options, bool display_values = false);
/// A PNG's or JPEG's size and channels (3, or 4 with alpha) from its header alone, after the
/// image limits and the file's evidence for its size (decode_png's rules) are checked: what
/// a caller needs to budget the pixels before any pixel buffer exists.
struct LdrHeader {
    int width = 0, height = 0, channels = 0;
};
LdrHeader ldr_header(const std::string& path, const std::vector<unsigned char>& bytes, const ImageLimits& limits);
/// The 8-bit sRGB pixels of a PNG or JPEG as stored (RGB or RGBA, rows top first).
struct Ldr8 {
    int width = 0, height = 0, channels = 0;
    std::vector<unsigned char> pixels;
};
Ldr8 decode_ldr8(const std::string& path, const std::vector<unsigned char>& bytes, const ImageLimits& limits);
Image decode_png(const std::string& path, const std::vector<unsigned char>& bytes, const ImageLimits& limits);
Image decode_jpeg(const std::string& path, const std::vector<unsigned char>& bytes, const ImageLimits& limits);
Image decode_exr(const std::string& path, const std::vector<unsigned char>& bytes, const ImageLimits& limits);
/// Rec. 709 primaries and D65 white in the header (glance's linear RGB), colour premultiplied
/// by alpha as OpenEXR expects (glance's Image keeps it straight), the comment as "comments".
std::vector<unsigned char> encode_exr(const Image& image, float scale, const std::string& comment = {},
                                      std::span<const ImageLayer> layers = {});
/// The channel names an EXR's header lists (glance::exr_channel_names).
std::vector<std::string> exr_channel_names(const std::vector<unsigned char>& bytes, const std::string& path);
/// WriteOptions::comment as the writers store it: printable, at most 4096 bytes.
std::string stored_comment(const std::string& comment);

} // namespace glance::detail
