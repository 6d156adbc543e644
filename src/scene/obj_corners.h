// Internal to the scene module: an OBJ's face corners as the parser stores them (obj_parser.cpp)
// and the mesh builder reads them back (obj_build.cpp), in blocks that never move.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

namespace glance::detail::obj {

inline constexpr std::uint32_t kNone = 0xFFFFFFFFu; // no vt / vn on this corner
inline constexpr std::size_t kMaxPolygon = 256;     // ear clipping is O(n^2): larger polygons are refused

/// One corner of a face: its position, texture coordinate and normal, 0-based.
struct Corner {
    std::uint32_t v, vt, vn; // vt, vn may be kNone
};

/// Corners in blocks (no reallocation, no copying as the file grows). A face never straddles two
/// blocks; each block keeps how many corners it holds, which the reader follows. A block of faces
/// without texture coordinates or normals (a scan's "f 1 2 3") keeps only the position index, a
/// third of the memory; the first face with either starts a block of whole corners. Blocks
/// double from 64 Ki corners to 4 MiB each: a small model touches little memory, and a big one
/// gets blocks large enough for huge pages (app/huge_pages.cpp). The blocks of a later piece's
/// store are moved, not copied, onto the end of an earlier one's (append).
inline constexpr std::size_t kFirstBlock = std::size_t(1) << 16;
inline std::size_t block_size(std::size_t block, std::size_t corner_bytes) {
    const std::size_t largest = (std::size_t(4) << 20) / corner_bytes;
    return block >= 6 ? largest : std::min(kFirstBlock << block, largest);
}
class CornerStore {
  public:
    /// The face's n corners (n <= kMaxPolygon); with_attributes: some corner has a vt or a vn.
    void add_face(const Corner* c, std::size_t n, bool with_attributes) {
        const bool fits = !blocks_.empty() && blocks_.back().size - blocks_.back().used >= n &&
                          (blocks_.back().whole || !with_attributes);
        if (!fits) {
            const bool whole = with_attributes;
            const std::size_t size = block_size(blocks_.size(), whole ? sizeof(Corner) : sizeof(std::uint32_t));
            Block b{whole ? std::unique_ptr<Corner[]>(new Corner[size]) : nullptr,
                    whole ? nullptr : std::unique_ptr<std::uint32_t[]>(new std::uint32_t[size]), size, 0, whole};
            blocks_.push_back(std::move(b));
        }
        Block& b = blocks_.back();
        if (b.whole) std::copy_n(c, n, b.corners.get() + b.used);
        else
            for (std::size_t k = 0; k < n; ++k) b.positions[b.used + k] = c[k].v;
        b.used += n;
    }
    void append(CornerStore&& later) {
        for (Block& b : later.blocks_) blocks_.push_back(std::move(b));
        later.blocks_.clear();
    }

  private:
    friend class CornerReader;
    struct Block {
        std::unique_ptr<Corner[]> corners;          // whole corners, or
        std::unique_ptr<std::uint32_t[]> positions; // position indices only (vt, vn: none)
        std::size_t size, used;
        bool whole;
    };
    std::vector<Block> blocks_;
};
class CornerReader {
  public:
    explicit CornerReader(const CornerStore& store) : store_(store) {}
    /// The next face's n corners (valid until the next call).
    const Corner* next_face(std::size_t n) {
        while (block_ == std::size_t(-1) || used_ + n > store_.blocks_[block_].used) {
            ++block_;
            used_ = 0;
        }
        const CornerStore::Block& b = store_.blocks_[block_];
        const std::size_t at = used_;
        used_ += n;
        if (b.whole) return b.corners.get() + at;
        for (std::size_t k = 0; k < n; ++k) face_[k] = {b.positions[at + k], kNone, kNone};
        return face_;
    }

  private:
    const CornerStore& store_;
    std::size_t block_ = std::size_t(-1), used_ = 0;
    Corner face_[kMaxPolygon];
};

} // namespace glance::detail::obj
