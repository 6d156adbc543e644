// OpenEXR reading and writing through the OpenEXR 3 library (handles every compression,
// DWAA/DWAB included, which the shared maps use).
#include "formats.h"

#include "glance/core/error.h"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStandardAttributes.h>

#include <Iex.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <exception>
#include <limits>
#include <string>

namespace glance::detail {

namespace {
// OpenEXR reads through this from the bytes already in memory; reading past the end throws, so a
// header that claims more data than the file holds is refused without reading beyond it.
class MemoryStream : public Imf::IStream {
  public:
    MemoryStream(const std::vector<unsigned char>& bytes, const std::string& name)
        : Imf::IStream(name.c_str()), bytes_(bytes) {}
    bool read(char c[], int n) override {
        if (n < 0 || std::uint64_t(n) > bytes_.size() - pos_) throw Iex::InputExc("truncated file (read past the end)");
        std::memcpy(c, bytes_.data() + pos_, std::size_t(n));
        pos_ += std::uint64_t(n);
        return pos_ < bytes_.size();
    }
    std::uint64_t tellg() override { return pos_; }
    void seekg(std::uint64_t pos) override {
        if (pos > bytes_.size()) throw Iex::InputExc("seek past the end of the file");
        pos_ = pos;
    }

  private:
    const std::vector<unsigned char>& bytes_;
    std::uint64_t pos_ = 0;
};

// OpenEXR writes through this into memory, so EXR output goes through the same atomic write as
// every other format.
class MemoryOStream : public Imf::OStream {
  public:
    explicit MemoryOStream(std::vector<unsigned char>& out) : Imf::OStream("memory"), out_(out) {}
    void write(const char c[], int n) override {
        if (pos_ + std::uint64_t(n) > out_.size()) out_.resize(pos_ + std::uint64_t(n));
        std::memcpy(out_.data() + pos_, c, std::size_t(n));
        pos_ += std::uint64_t(n);
    }
    std::uint64_t tellp() override { return pos_; }
    void seekp(std::uint64_t pos) override { pos_ = pos; }

  private:
    std::vector<unsigned char>& out_;
    std::uint64_t pos_ = 0;
};

// OpenEXR allocates from its header before it reads any pixel: an attribute's declared size
// (OpaqueAttribute, for a type it does not know: 2 GiB for a 28-byte file), the chunk offset
// table (one 8-byte entry per chunk of the data window) and a line buffer per chunk (every
// channel of the file). Both were found by fuzz_image; the inputs are in tests/image/regression/.
// So the headers are walked first: every attribute must fit in the bytes that remain, the data
// window must pass the image limits, the offset table must fit in the file, and one chunk must
// stay under kMaxChunkBytes. Layout ("The OpenEXR File Layout", Header): after the magic number
// and the version word, attributes of name\0 type\0 int32 size and value; an empty name ends a
// header; a multi-part file (version bit 12) has several, ended by an empty header.
constexpr std::uint64_t kMaxChunkBytes = std::uint64_t(1) << 29;

// Scanlines per chunk for each compression (OpenEXR's Compression enum, in order).
int lines_per_chunk(unsigned compression) {
    constexpr int lines[] = {1, 1, 1, 16, 32, 16, 32, 32, 32, 256}; // NONE RLE ZIPS ZIP PIZ PXR24 B44 B44A DWAA DWAB
    return compression < std::size(lines) ? lines[compression] : 1;
}

void check_header(const std::vector<unsigned char>& b, const std::string& path, const ImageLimits& limits) {
    const auto corrupt = [&](const std::string& why) { return Error(path + ": cannot read EXR: corrupt header: " + why); };
    if (b.size() < 8) throw corrupt("truncated");
    std::uint32_t version = 0;
    std::memcpy(&version, b.data() + 4, 4);
    const bool multipart = (version & 0x1000u) != 0;
    const std::size_t max_name = (version & 0x400u) ? 255 : 31;
    std::size_t pos = 8;
    const auto text = [&]() {
        const std::size_t limit = std::min(b.size(), pos + max_name + 1);
        const auto* begin = b.data() + pos;
        const auto* nul = static_cast<const unsigned char*>(std::memchr(begin, 0, limit - pos));
        if (!nul) throw corrupt("a name that does not end within " + std::to_string(max_name) + " bytes");
        const std::string out(reinterpret_cast<const char*>(begin), std::size_t(nul - begin));
        pos += out.size() + 1;
        return out;
    };
    const auto i32 = [&](std::size_t at) {
        std::int32_t v = 0;
        std::memcpy(&v, b.data() + at, 4);
        return v;
    };
    for (;;) {
        bool any = false;
        std::int64_t w = 0, h = 0, tile_w = 0, tile_h = 0, bytes_per_pixel = 0;
        unsigned compression = 0;
        for (std::string name = text(); !name.empty(); name = text()) {
            any = true;
            const std::string type = text();
            if (b.size() - pos < 4) throw corrupt("truncated in attribute '" + name + "'");
            const std::int32_t size = i32(pos);
            pos += 4;
            if (size < 0 || std::uint64_t(size) > b.size() - pos)
                throw corrupt("attribute '" + name + "' declares " + std::to_string(size) + " bytes, more than the file holds");
            if (name == "dataWindow" && type == "box2i" && size == 16) {
                w = std::int64_t(i32(pos + 8)) - i32(pos) + 1;
                h = std::int64_t(i32(pos + 12)) - i32(pos + 4) + 1;
            } else if (name == "compression" && size == 1) {
                compression = b[pos];
            } else if (name == "tiles" && type == "tiledesc" && size == 9) {
                tile_w = std::uint32_t(i32(pos));
                tile_h = std::uint32_t(i32(pos + 4));
            } else if (name == "channels" && type == "chlist") {
                // name\0, int32 pixel type (0 uint, 1 half, 2 float), 12 more bytes; "" ends.
                for (std::size_t c = pos, end = pos + std::size_t(size); c < end && b[c] != 0;) {
                    const auto* nul = static_cast<const unsigned char*>(std::memchr(b.data() + c, 0, end - c));
                    if (!nul || std::size_t(nul - b.data()) + 17 > end) break;
                    const std::size_t at = std::size_t(nul - b.data()) + 1;
                    bytes_per_pixel += i32(at) == 1 ? 2 : 4;
                    c = at + 16;
                }
            }
            pos += std::size_t(size);
        }
        if (any && w > 0 && h > 0) {
            check_image_size(path, w, h, limits);
            const bool tiled = tile_w > 0 && tile_h > 0;
            const std::int64_t chunks = tiled ? ((w + tile_w - 1) / tile_w) * ((h + tile_h - 1) / tile_h)
                                              : (h + lines_per_chunk(compression) - 1) / lines_per_chunk(compression);
            if (std::uint64_t(chunks) * 8 > b.size())
                throw corrupt("its " + std::to_string(chunks) + " chunks need an offset table larger than the file");
            const std::uint64_t chunk = std::uint64_t(bytes_per_pixel) *
                                        (tiled ? std::uint64_t(std::min(tile_w, w)) * std::uint64_t(std::min(tile_h, h))
                                               : std::uint64_t(w) * std::uint64_t(std::min<std::int64_t>(lines_per_chunk(compression), h)));
            if (chunk > kMaxChunkBytes)
                throw corrupt("one chunk of " + std::to_string(chunk) + " bytes (at most " + std::to_string(kMaxChunkBytes) + ")");
        }
        if (!multipart || !any) return;
    }
}

} // namespace

Image decode_exr(const std::string& path, const std::vector<unsigned char>& bytes, const ImageLimits& limits) {
    check_header(bytes, path, limits);
    try {
        MemoryStream stream(bytes, path);
        Imf::InputFile file(stream);
        const Imath::Box2i dw = file.header().dataWindow();
        const long long w = (long long)dw.max.x - dw.min.x + 1, h = (long long)dw.max.y - dw.min.y + 1;
        check_image_size(path, w, h, limits);
        // R, G and B as they are (a missing one of two reads as 0); one of them alone, or Y alone,
        // is grey and fills all three.
        const Imf::ChannelList& channels = file.header().channels();
        const char* names[3] = {"R", "G", "B"};
        int colour_channels = 0;
        const char* single = channels.findChannel("Y") ? "Y" : nullptr;
        for (const char* n : names)
            if (channels.findChannel(n)) ++colour_channels, single = n;
        if (colour_channels == 0 && !single) {
            std::string present;
            for (auto it = channels.begin(); it != channels.end() && present.size() < 200; ++it)
                present += (present.empty() ? "" : ", ") + std::string(it.name());
            throw Error(path + ": EXR has no R, G, B or Y channel (it has: " + (present.empty() ? "none" : present) + ")");
        }
        const bool grey = colour_channels <= 1;
        // Allocation follows evidence: compressed chunks (PIZ, DWA) can expand without a useful
        // bound, so the image grows strip by strip as chunks decode; a file truncated after its
        // header fails at its first missing chunk having allocated only what came before.
        Image img;
        img.width = int(w);
        img.height = int(h);
        img.channels = 3;
        const std::size_t xs = sizeof(float) * 3, ys = xs * std::size_t(w);
        constexpr int kStrip = 64;
        for (int y0 = 0; y0 < int(h); y0 += kStrip) {
            const int y1 = std::min(int(h), y0 + kStrip); // rows [y0, y1) of the image
            img.pixels.resize(std::size_t(y1) * std::size_t(w) * 3);
            // Slice::Make takes the data window: the pixel (dw.min.x, dw.min.y) is at the base.
            // (A FrameBuffer holds one slice per channel name: grey is read once, then copied.)
            Imf::FrameBuffer fb;
            for (int c = 0; c < (grey ? 1 : 3); ++c)
                fb.insert(grey ? single : names[c], Imf::Slice::Make(Imf::FLOAT, img.pixels.data() + c, dw, xs, ys));
            file.setFrameBuffer(fb);
            file.readPixels(dw.min.y + y0, dw.min.y + y1 - 1);
            if (grey)
                for (std::size_t p = std::size_t(y0) * std::size_t(w); p < std::size_t(y1) * std::size_t(w); ++p)
                    img.pixels[p * 3 + 1] = img.pixels[p * 3 + 2] = img.pixels[p * 3];
        }
        return img;
    } catch (const Error&) {
        throw;
    } catch (const std::exception& e) {
        throw Error(path + ": cannot read EXR: " + first_line(e.what()));
    }
}

// The linear writers never write NaN or infinity (readers, compositors and glance's own loader
// would take them as damage): NaN, which has no value to keep, is written as 0; ±inf (an
// exposure that overflowed) and anything past the format's range as its largest finite value of
// the same sign, here ±FLT_MAX, so an over-bright pixel stays the brightest instead of black.
namespace {
float finite_for_exr(float v) {
    if (std::isnan(v)) return 0.0f;
    return std::clamp(v, -std::numeric_limits<float>::max(), std::numeric_limits<float>::max());
}
} // namespace

std::string stored_comment(const std::string& comment) { return printable(comment).substr(0, 4096); }

namespace {

// A layer's name and letters as encode_exr_layers promises to check them.
void check_layer(const Image& beauty, const ImageLayer& l, std::span<const ImageLayer> all, std::size_t index) {
    const auto fail = [&](const std::string& why) { return Error("cannot encode EXR: layer '" + printable(l.name) + "' " + why); };
    if (l.name.empty() || l.name.find('.') != std::string::npos || printable(l.name) != l.name)
        throw fail("must have a name without '.' or control characters");
    for (std::size_t j = 0; j < index; ++j)
        if (all[j].name == l.name) throw fail("is given twice");
    if (!l.image || l.image->width != beauty.width || l.image->height != beauty.height) throw fail("is not the beauty's size");
    if (l.channels.empty() || int(l.channels.size()) != l.image->channels) throw fail("has channel letters that do not match its image");
}

} // namespace

std::vector<unsigned char> encode_exr(const Image& image, float scale, const std::string& comment,
                                      std::span<const ImageLayer> layers) {
    std::vector<float> data(image.pixels.size());
    const int n = image.channels;
    for (std::size_t i = 0; i < data.size(); ++i) {
        const bool alpha = n == 4 && i % 4 == 3;
        // OpenEXR's colour is premultiplied ("Interpreting OpenEXR Deep Pixels" and the
        // TechnicalIntroduction: "pixels are premultiplied by alpha"); glance's is straight.
        const float coverage = n == 4 ? image.pixels[i - i % 4 + 3] : 1.0f;
        data[i] = finite_for_exr(alpha ? image.pixels[i] : image.pixels[i] * scale * coverage);
    }
    // Each layer's values as written: radiance scaled as the beauty (layers are already
    // coverage-weighted where that applies: render.h's Film::layers), nothing non-finite.
    std::vector<std::vector<float>> layer_data;
    for (std::size_t k = 0; k < layers.size(); ++k) {
        check_layer(image, layers[k], layers, k);
        std::vector<float>& d = layer_data.emplace_back(layers[k].image->pixels);
        const float s = layers[k].radiance ? scale : 1.0f;
        for (float& v : d) v = finite_for_exr(v * s);
    }
    std::vector<unsigned char> bytes;
    try {
        Imf::Header header(image.width, image.height);
        Imf::addChromaticities(header, Imf::Chromaticities()); // Rec. ITU-R BT.709 primaries, D65 white
        if (const std::string text = stored_comment(comment); !text.empty()) Imf::addComments(header, text);
        const char* names[4] = {"R", "G", "B", "A"};
        Imf::FrameBuffer fb;
        const auto add = [&](const std::string& name, float* first, int stride_channels) {
            header.channels().insert(name, Imf::Channel(Imf::FLOAT));
            const std::size_t xs = sizeof(float) * std::size_t(stride_channels), ys = xs * std::size_t(image.width);
            fb.insert(name, Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(first), xs, ys));
        };
        for (int c = 0; c < image.channels; ++c) add(names[c], data.data() + c, image.channels);
        for (std::size_t k = 0; k < layers.size(); ++k)
            for (std::size_t c = 0; c < layers[k].channels.size(); ++c)
                add(layers[k].name + "." + layers[k].channels[c], layer_data[k].data() + c, layers[k].image->channels);
        MemoryOStream stream(bytes);
        Imf::OutputFile out(stream, header);
        out.setFrameBuffer(fb);
        out.writePixels(image.height);
    } catch (const std::exception& e) {
        throw Error(std::string("cannot encode EXR: ") + first_line(e.what()));
    }
    return bytes;
}

std::vector<std::string> exr_channel_names(const std::vector<unsigned char>& bytes, const std::string& path) {
    check_header(bytes, path, ImageLimits{});
    try {
        MemoryStream stream(bytes, path);
        Imf::InputFile file(stream);
        std::vector<std::string> names;
        for (auto it = file.header().channels().begin(); it != file.header().channels().end(); ++it) names.emplace_back(it.name());
        return names;
    } catch (const std::exception& e) {
        throw Error(path + ": cannot read EXR: " + first_line(e.what()));
    }
}

} // namespace glance::detail

namespace glance {

std::vector<unsigned char> encode_exr_layers(const Image& beauty, std::span<const ImageLayer> layers, const WriteOptions& options) {
    if (!std::isfinite(options.exposure)) throw Error("exposure", "must be a finite number");
    return detail::encode_exr(beauty, std::exp2(options.exposure), options.comment, layers);
}

std::vector<std::string> exr_channel_names(const std::vector<unsigned char>& bytes, const std::string& name) {
    return detail::exr_channel_names(bytes, name);
}

} // namespace glance
