// Internal to the image module: one reader and writer per file format.
#pragma once

#include "glance/image.h"

#include <string>
#include <vector>

namespace glance::detail {

/// The whole file, or glance::Error("<path>: cannot open ...").
std::vector<unsigned char> read_file(const std::string& path);

/// Writes bytes to path through a temporary file in the same folder, renamed on success.
void write_file_atomic(const std::string& path, const std::vector<unsigned char>& bytes);

/// SIGINT/SIGTERM: remove the registered temporary file, exit 128 + signal.
void install_signal_handlers();

/// A temporary file beside target; removed in the destructor unless commit() renamed it.
class AtomicFile {
  public:
    explicit AtomicFile(const std::string& target);
    ~AtomicFile();
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;
    const std::string& temp_path() const { return temp_; }
    void commit(); ///< rename over the target; throws glance::Error on failure
  private:
    std::string target_;
    std::string temp_;
    bool committed_ = false;
};

Image decode_radiance_hdr(const std::string& path, const std::vector<unsigned char>& bytes,
                          const ImageLimits& limits);
std::vector<unsigned char> encode_radiance_hdr(const Image& image, float scale);

Image decode_pfm(const std::string& path, const std::vector<unsigned char>& bytes, const ImageLimits& limits);
std::vector<unsigned char> encode_pfm(const Image& image, float scale);

/// 8-bit RGB(A) rows to PNG bytes (libpng, fast zlib level: renders are large and short-lived).
std::vector<unsigned char> encode_png8(const std::vector<unsigned char>& pixels, int width, int height, int channels);
Image decode_png(const std::string& path, const std::vector<unsigned char>& bytes, const ImageLimits& limits);
Image decode_jpeg(const std::string& path, const std::vector<unsigned char>& bytes, const ImageLimits& limits);
Image decode_exr(const std::string& path, const std::vector<unsigned char>& bytes, const ImageLimits& limits);
std::vector<unsigned char> encode_exr(const Image& image, float scale);

} // namespace glance::detail
