// Wavefront OBJ, glance's own parser: one pass over the text, every number through std::from_chars,
// so a number parses completely or the file is refused as "<file>:<line>: <problem>". Read: v, vn,
// vt, f (v, v/vt, v//vn, v/vt/vn; negative = relative), o and g (each starts a new mesh), mtllib
// (material libraries, mtl.cpp, read through the file policy of glance/file_access.h) and usemtl
// (each run of faces with one o/g name and one material becomes a mesh). Everything else (s, l,
// p, vw, curves, comments) is skipped unparsed. Polygons: quads split along the shorter valid
// diagonal, larger ones (up to 256 corners) by ear clipping in the plane of Newell's normal; both,
// and the welding of corners into vertices, are polygon.h's.
//
// Materials (docs/MATERIALS.md): usemtl must name a material of the mtllib files, wherever mtllib
// stands in the file, or the file is refused at that usemtl's line; in a file without mtllib,
// usemtl names nothing and the meshes take the render's own look. A model without a folder (from
// memory or standard input) may not name an mtllib. Only the materials of drawn faces are kept,
// in the order of first use, and only their map_Kd textures are read (once per file).
#include "glance/error.h"
#include "glance/file_access.h"
#include "glance/scene.h"
#include "scene/mtl.h"
#include "scene/obj.h"
#include "scene/polygon.h"
#include "scene/quote.h"
#include "scene/texture.h"

#include <glm/glm.hpp>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <filesystem>
#include <unordered_map>
#include <unordered_set>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <memory>
#include <optional>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

namespace glance {

namespace {

using detail::quote;

constexpr std::uint32_t kNone = 0xFFFFFFFFu; // no vt / vn on this corner
constexpr std::size_t kMaxPolygon = 256;     // ear clipping is O(n^2): larger polygons are refused

bool is_blank(char c) { return c == ' ' || c == '\t'; }
bool is_eol(char c) { return c == '\n' || c == '\r'; }

struct Corner {
    std::uint32_t v, vt, vn; // 0-based; vt, vn may be kNone
};

enum Kind { kVertex, kTexcoord, kNormal };
const char* const kSingular[] = {"vertex", "texture coordinate", "normal"};
const char* const kPlural[] = {"vertices", "texture coordinates", "normals"};

/// A positive index past the elements read so far: checked against the file's totals at the end
/// (OBJ readers accept them, as tinyobjloader did). Only those above every earlier one are kept:
/// the first index past the total is one of them, and repeats cost no memory.
struct ForwardRef {
    std::size_t line;
    Kind kind;
    long long index;
};

/// A run of faces with one o/g name and one usemtl material: one mesh.
struct Shape {
    std::string name;
    std::size_t first_face, first_corner; // first_corner counts corners, for reserving
    int material = -1;                    // index into Parser::used_materials, or −1
};

/// A material name that usemtl gave, in the order of first use.
struct UsedMaterial {
    std::string name;
    std::size_t line; // of its first use
};

/// Corners in blocks (no reallocation, no copying as the file grows). A face never straddles two
/// blocks; each block keeps how many corners it holds, which the reader follows. A block of faces
/// without texture coordinates or normals (a scan's "f 1 2 3") keeps only the position index, a
/// third of the memory; the first face with either starts a block of whole corners. Blocks
/// double from 64 Ki corners to 4 MiB each: a small model touches little memory, and a big one
/// gets blocks large enough for huge pages (app/huge_pages.cpp). The blocks of a later piece's
/// store are moved, not copied, onto the end of an earlier one's (append).
constexpr std::size_t kFirstBlock = std::size_t(1) << 16;
std::size_t block_size(std::size_t block, std::size_t corner_bytes) {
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

/// What a piece of the text holds, counted without parsing it (Parser::census): as many
/// statements of each kind as parse() would read there, and its lines.
struct Census {
    std::size_t counts[3] = {0, 0, 0}; // v, vt, vn (by Kind)
    std::size_t faces = 0, lines = 0;
    bool stateful = false; // o, g, usemtl or mtllib: statements whose effect reaches later lines

    /// The census of this text followed by the other's (the counts and lines add up).
    Census& operator+=(const Census& next) {
        for (int k = 0; k < 3; ++k) counts[k] += next.counts[k];
        faces += next.faces;
        lines += next.lines;
        stateful = stateful || next.stateful;
        return *this;
    }
};

/// Pass 1: the text into positions, normals, texture coordinates and faces (corners resolved to
/// 0-based indices), grouped by o/g. The text comes in pieces, each starting at a line's start,
/// in order (parse), or a later piece goes to a parser of its own that starts where the census
/// of the text before it says (continue_after), and is appended to the earlier one's.
class Parser {
  public:
    Parser(const std::string& name, const ReferencedFiles* files) : name_(name), files_(files) {
        shapes.push_back({"", 0, 0}); // faces before any o/g
    }

    void parse(std::string_view piece) {
        lines(piece, [this](Statement st) { statement(st); });
    }
    /// The same dispatch as parse(), counting instead of reading.
    Census census(std::string_view piece) {
        Census c;
        const std::size_t first_line = line_;
        lines(piece, [&c](Statement st) {
            switch (st) {
            case Statement::kVertex: ++c.counts[kVertex]; break;
            case Statement::kNormal: ++c.counts[kNormal]; break;
            case Statement::kTexcoord: ++c.counts[kTexcoord]; break;
            case Statement::kFace: ++c.faces; break;
            case Statement::kGroup:
            case Statement::kUsemtl:
            case Statement::kMtllib: c.stateful = true; break;
            case Statement::kOther: break;
            }
        });
        c.lines = line_ - first_line;
        line_ = first_line;
        return c;
    }
    /// This parser reads a later piece of the file, with `before` the census of all the text
    /// before it and `piece` its own: indices resolve and lines are numbered as in one pass over
    /// the whole file. The piece must hold no stateful statement (one would be skipped and the
    /// piece marked diverged).
    void continue_after(const Census& before, const Census& piece) {
        for (int k = 0; k < 3; ++k) base_[k] = before.counts[k];
        line_ = 1 + before.lines;
        later_piece_ = true;
        reserve(piece);
    }
    /// Room for what a census counted (more is read all the same, by growing).
    void reserve(const Census& c) {
        positions.reserve(c.counts[kVertex]);
        normals.reserve(c.counts[kNormal]);
        texcoords.reserve(c.counts[kTexcoord]);
        face_sizes.reserve(c.faces);
    }
    /// Whether this parser read what the census counted: statements of each kind, and faces.
    bool matches(const Census& c) const {
        return !diverged_ && positions.size() == c.counts[kVertex] && normals.size() == c.counts[kNormal] &&
               texcoords.size() == c.counts[kTexcoord] && face_sizes.size() == c.faces;
    }
    /// The parse of the piece after this parser's, moved onto its end. Its faces extend this
    /// parser's last shape (it had no o, g or usemtl).
    void append(Parser&& later) {
        positions.insert(positions.end(), later.positions.begin(), later.positions.end());
        normals.insert(normals.end(), later.normals.begin(), later.normals.end());
        texcoords.insert(texcoords.end(), later.texcoords.begin(), later.texcoords.end());
        corners.append(std::move(later.corners));
        corner_count += later.corner_count;
        face_sizes.insert(face_sizes.end(), later.face_sizes.begin(), later.face_sizes.end());
        forward_.insert(forward_.end(), later.forward_.begin(), later.forward_.end());
        line_ = later.line_;
    }

    /// The checks that need the whole file: indices past the end, sizes, usemtl names.
    void finish() {
        for (const ForwardRef& f : forward_) {
            const std::size_t have = count(f.kind);
            if (static_cast<unsigned long long>(f.index) > have)
                fail_at(f.line, std::string("face refers to ") + kSingular[f.kind] + " " + std::to_string(f.index) +
                                    ", but the file has " + std::to_string(have) + " " + kPlural[f.kind]);
        }
        if (positions.size() >= kNone || normals.size() >= kNone || texcoords.size() >= kNone)
            fail_at(line_, "more than 2^32 - 2 vertices, normals or texture coordinates");
        // usemtl names a material of the mtllib files, wherever in the file mtllib stands; a file
        // that names no library at all ("usemtl default" from exporters without materials) gets
        // the render's own look.
        if (mtllib_seen_)
            for (const UsedMaterial& u : used_materials)
                if (!library.find(u.name))
                    fail_at(u.line, "usemtl " + quote(u.name) + ": no such material in the mtllib files");
    }

    /// The materials of the mtllib files, and those usemtl named (indices of Shape::material).
    detail::MtlLibrary library;
    std::vector<UsedMaterial> used_materials;
    bool has_library() const { return mtllib_seen_; }

    std::vector<glm::vec3> positions, normals, texcoords; // texcoords: (u, v, w), v and w default 0
    CornerStore corners;
    std::size_t corner_count = 0;
    std::vector<std::uint16_t> face_sizes; // corners of each face, 3 to kMaxPolygon
    std::vector<Shape> shapes;

  private:
    const char* p_ = nullptr;
    const char* end_ = nullptr;
    const std::string& name_;
    const ReferencedFiles* files_;
    std::size_t line_ = 1;
    std::size_t base_[3] = {0, 0, 0}; // v, vt, vn before this parser's piece (continue_after)
    bool later_piece_ = false, diverged_ = false;
    Corner face_[kMaxPolygon]; // the face being read, before it goes to the corner store
    std::vector<ForwardRef> forward_;
    long long forward_max_[3] = {0, 0, 0};
    bool mtllib_seen_ = false;
    std::unordered_set<std::string> mtllib_names_, mtllib_files_; // as written; canonical paths
    std::unordered_map<std::string, int> material_slots_;         // name -> index in used_materials
    int material_ = -1;                                           // the current usemtl

    [[noreturn, gnu::cold, gnu::noinline]] void fail_at(std::size_t line, const std::string& problem) const {
        throw Error(name_ + ":" + std::to_string(line) + ": " + problem);
    }
    [[noreturn, gnu::cold, gnu::noinline]] void fail(const std::string& problem) const { fail_at(line_, problem); }

    std::size_t count(Kind k) const {
        return base_[k] + (k == kVertex ? positions.size() : k == kTexcoord ? texcoords.size() : normals.size());
    }

    /// Every line of the piece: its statement classified at its first non-blank character and
    /// handed to `on`, which reads it (or counts it); then on to the next line.
    template <class OnStatement> void lines(std::string_view piece, OnStatement&& on) {
        p_ = piece.data();
        end_ = piece.data() + piece.size();
        while (p_ < end_) {
            skip_blanks();
            if (p_ < end_ && !is_eol(*p_)) on(classify());
            while (p_ < end_ && !is_eol(*p_)) ++p_; // a comment after the values, or a skipped statement
            if (p_ < end_) {
                if (*p_ == '\r' && p_ + 1 < end_ && p_[1] == '\n') ++p_;
                ++p_;
                ++line_;
            }
        }
    }
    void skip_blanks() {
        while (p_ < end_ && is_blank(*p_)) ++p_;
    }
    bool delimiter(const char* q) const { return q == end_ || is_blank(*q) || is_eol(*q); }
    /// After skip_blanks: nothing more to read on this line (its end, or a trailing comment).
    bool statement_done() const { return p_ == end_ || is_eol(*p_) || *p_ == '#'; }
    std::string_view token_at(const char* q) const {
        const char* e = q;
        while (!delimiter(e)) ++e;
        return {q, std::size_t(e - q)};
    }

    enum class Statement { kVertex, kNormal, kTexcoord, kFace, kGroup, kUsemtl, kMtllib, kOther };
    /// The statement at p_; for v, vn, vt and f, p_ is moved past the keyword.
    Statement classify() {
        const char c1 = p_ + 1 < end_ ? p_[1] : '\n';
        switch (*p_) {
        case 'v':
            if (delimiter(p_ + 1)) {
                ++p_;
                return Statement::kVertex;
            }
            if ((c1 == 'n' || c1 == 't') && delimiter(p_ + 2)) {
                p_ += 2;
                return c1 == 'n' ? Statement::kNormal : Statement::kTexcoord;
            }
            return Statement::kOther;
        case 'f':
            if (!delimiter(p_ + 1)) return Statement::kOther;
            ++p_;
            return Statement::kFace;
        case 'o':
        case 'g': return is_blank(c1) ? Statement::kGroup : Statement::kOther;
        case 'm': return keyword("mtllib") ? Statement::kMtllib : Statement::kOther;
        case 'u': return keyword("usemtl") ? Statement::kUsemtl : Statement::kOther;
        default: return Statement::kOther; // not used by glance: skipped without parsing
        }
    }
    void statement(Statement st) {
        switch (st) {
        case Statement::kVertex: vertex(); return;
        case Statement::kNormal: normal(); return;
        case Statement::kTexcoord: texcoord(); return;
        case Statement::kFace: face(); return;
        case Statement::kOther: return;
        case Statement::kGroup:
        case Statement::kUsemtl:
        case Statement::kMtllib: break;
        }
        if (later_piece_) { // the census saw none here: this piece cannot be read apart from the rest
            diverged_ = true;
            return;
        }
        if (st == Statement::kGroup) group(*p_);
        else if (st == Statement::kUsemtl) usemtl();
        else mtllib();
    }

    /// A complete, finite float; a leading '+' is allowed. Values below float's range become 0.
    float number() {
        const char* b = p_;
        if (*b == '+' && b + 1 < end_ && b[1] != '-' && b[1] != '+') ++b;
        float f = 0.0f;
        const auto r = std::from_chars(b, end_, f);
        if (r.ec != std::errc() || !delimiter(r.ptr) || !std::isfinite(f)) [[unlikely]]
            f = unusual_number(b, r.ptr, r.ec);
        p_ = r.ptr;
        return f;
    }
    [[gnu::cold, gnu::noinline]] float unusual_number(const char* b, const char* stop, std::errc ec) const {
        if (!delimiter(stop) || (ec != std::errc() && ec != std::errc::result_out_of_range))
            fail(quote(token_at(p_)) + " is not a number");
        if (ec == std::errc()) fail(quote(token_at(p_)) + " is not a finite number");
        // Over- or underflow. An underflow (1e-50) is 0 to a float, as to any OBJ reader.
        double d = 0.0;
        const auto rd = std::from_chars(b, end_, d);
        bool tiny = rd.ec == std::errc() && std::fabs(d) < 1.0;
        if (rd.ec == std::errc::result_out_of_range) { // beyond double too: the exponent's sign says which
            const std::string_view t = token_at(b);
            const std::size_t e = t.find_first_of("eE");
            tiny = e != std::string_view::npos && e + 1 < t.size() && t[e + 1] == '-';
        }
        if (!tiny) fail(quote(token_at(p_)) + " is out of range for a float");
        return float(d);
    }

    /// Up to max_values numbers to the end of the statement; returns how many.
    int numbers(float* out, int max_values, const char* statement, const char* form) {
        int k = 0;
        for (;;) {
            skip_blanks();
            if (statement_done()) return k;
            if (k == max_values) [[unlikely]]
                too_many_values(statement, max_values, form);
            out[k++] = number();
        }
    }

    [[noreturn, gnu::cold, gnu::noinline]] void too_many_values(const char* statement, int max_values, const char* form) const {
        fail(std::string(statement) + " has more than " + std::to_string(max_values) + " values (" + form + "): " +
             quote(token_at(p_)));
    }
    [[noreturn, gnu::cold, gnu::noinline]] void too_few_values(const char* statement, const char* form, int k) const {
        fail(std::string(statement) + " needs " + form + ", but has " + std::to_string(k) + (k == 1 ? " value" : " values"));
    }

    void vertex() {
        float c[7];
        const int k = numbers(c, 7, "v", "x y z [w] [r g b]");
        if (k < 3) [[unlikely]]
            too_few_values("v", "x y z", k);
        positions.emplace_back(c[0], c[1], c[2]); // w and colours are accepted and ignored
    }
    void normal() {
        float c[3];
        const int k = numbers(c, 3, "vn", "x y z");
        if (k < 3) [[unlikely]]
            too_few_values("vn", "x y z", k);
        normals.emplace_back(c[0], c[1], c[2]);
    }
    void texcoord() {
        float c[3] = {0.0f, 0.0f, 0.0f};
        if (numbers(c, 3, "vt", "u [v [w]]") == 0) [[unlikely]]
            too_few_values("vt", "u [v [w]]", 0);
        texcoords.emplace_back(c[0], c[1], c[2]);
    }

    /// One index of a corner: a complete 64-bit integer, resolved to 0-based.
    std::uint32_t index(const char* corner, Kind kind) {
        const char* b = p_;
        if (b < end_ && *b == '+' && b + 1 < end_ && b[1] != '-' && b[1] != '+') ++b;
        long long raw = 0;
        const auto r = std::from_chars(b, end_, raw);
        if (r.ec != std::errc() || !(delimiter(r.ptr) || *r.ptr == '/')) [[unlikely]]
            bad_corner(corner, r.ec);
        p_ = r.ptr;
        const std::size_t have = count(kind);
        if (raw > 0 && static_cast<unsigned long long>(raw) <= have) [[likely]]
            return std::uint32_t(raw - 1);
        return other_index(raw, have, kind);
    }
    [[noreturn, gnu::cold, gnu::noinline]] void bad_corner(const char* corner, std::errc ec) const {
        if (ec == std::errc::result_out_of_range) fail(quote(token_at(corner)) + " is not a valid index");
        fail(quote(token_at(corner)) + " is not a face corner (v, v/vt, v//vn or v/vt/vn)");
    }
    /// Relative (negative), zero, or past the elements read so far (checked at the end).
    [[gnu::noinline]] std::uint32_t other_index(long long raw, std::size_t have, Kind kind) {
        if (raw > 0) {
            if (raw > forward_max_[kind]) {
                forward_max_[kind] = raw;
                forward_.push_back({line_, kind, raw});
            }
            return std::uint32_t(std::min<long long>(raw - 1, kNone - 1));
        }
        if (raw == 0) fail(std::string("face refers to ") + kSingular[kind] + " 0, but OBJ indices start at 1");
        if (raw >= -static_cast<long long>(have)) return std::uint32_t(static_cast<long long>(have) + raw);
        fail(std::string("face refers to ") + kSingular[kind] + " " + std::to_string(raw) + ", but the file has " +
             std::to_string(have) + " " + kPlural[kind] + " before this line");
    }

    void face() {
        Corner* out = face_;
        bool with_attributes = false;
        std::size_t n = 0; // corners past kMaxPolygon are read (and checked), not kept
        for (;;) {
            skip_blanks();
            if (statement_done()) break;
            const char* start = p_;
            Corner c{index(start, kVertex), kNone, kNone};
            if (p_ < end_ && *p_ == '/') {
                ++p_;
                if (p_ < end_ && *p_ == '/') {
                    ++p_;
                    c.vn = index(start, kNormal);
                } else {
                    c.vt = index(start, kTexcoord);
                    if (p_ < end_ && *p_ == '/') {
                        ++p_;
                        c.vn = index(start, kNormal);
                    }
                }
            }
            if (!delimiter(p_)) [[unlikely]]
                bad_corner(start, std::errc::invalid_argument);
            with_attributes = with_attributes || c.vt != kNone || c.vn != kNone;
            if (n < kMaxPolygon) out[n] = c;
            ++n;
        }
        if (n < 3 || n > kMaxPolygon) [[unlikely]]
            bad_face_size(n);
        corners.add_face(out, n, with_attributes);
        corner_count += n;
        face_sizes.push_back(std::uint16_t(n));
    }

    [[noreturn, gnu::cold, gnu::noinline]] void bad_face_size(std::size_t n) const {
        if (n < 3) fail("face with " + std::to_string(n) + (n == 1 ? " corner" : " corners") + " (at least 3)");
        fail("polygon with " + std::to_string(n) + " corners (at most " + std::to_string(kMaxPolygon) + ")");
    }

    /// o NAME, g NAME...: a new mesh, named as tinyobjloader named its shapes (o: the rest of the
    /// line; g: the names joined by single spaces).
    void group(char keyword) {
        const char* eol = p_;
        while (eol < end_ && !is_eol(*eol)) ++eol;
        std::string_view rest(p_ + 2, std::size_t(eol - (p_ + 2)));
        rest = rest.substr(0, rest.find('\0'));
        std::string name;
        if (keyword == 'o') {
            name = rest;
        } else {
            std::size_t i = 0;
            while (i < rest.size()) {
                while (i < rest.size() && is_blank(rest[i])) ++i;
                std::size_t j = i;
                while (j < rest.size() && !is_blank(rest[j])) ++j;
                if (j > i) {
                    if (!name.empty()) name.push_back(' ');
                    name.append(rest.substr(i, j - i));
                }
                i = j;
            }
        }
        if (shapes.back().first_face == face_sizes.size()) {
            shapes.back().name = std::move(name); // no faces since the last o/g: that one makes no mesh
        } else {
            shapes.push_back({std::move(name), face_sizes.size(), corner_count, material_});
        }
        p_ = eol;
    }

    /// The statement at p_ is this keyword, followed by a blank or the end of the line.
    bool keyword(std::string_view word) const {
        return std::size_t(end_ - p_) >= word.size() && std::string_view(p_, word.size()) == word &&
               (p_ + word.size() == end_ || is_blank(p_[word.size()]) || is_eol(p_[word.size()]));
    }
    /// The rest of the line after a keyword of n characters, without its surrounding blanks.
    std::string_view rest_after(std::size_t n) {
        const char* b = p_ + n;
        const char* eol = b;
        while (eol < end_ && !is_eol(*eol)) ++eol;
        p_ = eol;
        while (b < eol && is_blank(*b)) ++b;
        const char* e = eol;
        while (e > b && is_blank(e[-1])) --e;
        return {b, std::size_t(e - b)};
    }

    /// usemtl NAME (the rest of the line, as newmtl names it): the faces after it form new meshes
    /// with that material, until the next usemtl.
    void usemtl() {
        const std::string_view n = rest_after(6);
        if (n.empty()) fail("usemtl without a material name");
        const auto [it, fresh] = material_slots_.emplace(std::string(n), int(used_materials.size()));
        if (fresh) used_materials.push_back({it->first, line_});
        material_ = it->second;
        if (shapes.back().first_face == face_sizes.size()) {
            shapes.back().material = material_; // no faces since the last o/g/usemtl
        } else {
            shapes.push_back({shapes.back().name, face_sizes.size(), corner_count, material_});
        }
    }

    /// mtllib FILE... (names separated by blanks, as the OBJ specification has it): each file is
    /// read once, through the file policy, and its materials added to the library.
    void mtllib() {
        const std::string_view all = rest_after(6);
        mtllib_seen_ = true;
        for (std::size_t i = 0; i < all.size();) {
            while (i < all.size() && is_blank(all[i])) ++i;
            std::size_t j = i;
            while (j < all.size() && !is_blank(all[j])) ++j;
            if (j > i) read_library(all.substr(i, j - i));
            i = j;
        }
    }
    void read_library(std::string_view ref) {
        if (!mtllib_names_.emplace(ref).second) return; // this reference was read already
        const std::string here = name_ + ":" + std::to_string(line_);
        if (!files_)
            throw Error(here + ": mtllib '" + printable(ref.substr(0, 200)) +
                        "' names a file, and a model read from memory or standard input has no folder to read it from");
        const ReferencedFiles refs = files_->with_referrer(here);
        if (!mtllib_files_.insert(refs.resolve(ref, "mtllib")).second) return; // the same file by another name
        const std::vector<unsigned char> text = refs.read(ref, std::nullopt, "mtllib");
        // Named in its own messages by its path beside the model's ("dir/a.mtl:7: ...").
        const std::string rel = check_relative_reference(ref, here, "mtllib");
        const std::string shown = (std::filesystem::path(name_).parent_path() / rel).string();
        library.parse(std::string_view(reinterpret_cast<const char*>(text.data()), text.size()), printable(shown));
    }
};

/// The text cut after a '\n' at or past every chunk_bytes: each piece starts at a line's start,
/// whatever the file's line ends (a '\n' ends "\r\n" too).
std::vector<std::string_view> split_at_lines(std::string_view text, std::size_t chunk_bytes) {
    std::vector<std::string_view> pieces;
    std::size_t begin = 0;
    while (begin < text.size()) {
        std::size_t end = text.size();
        if (text.size() - begin > chunk_bytes) {
            const std::size_t nl = text.find('\n', begin + chunk_bytes - 1);
            if (nl != std::string_view::npos) end = nl + 1;
        }
        pieces.push_back(text.substr(begin, end - begin));
        begin = end;
    }
    return pieces;
}

/// Rethrows the first error in the order of the pieces (the one a single pass would have met).
void rethrow_first(const std::vector<std::exception_ptr>& errors) {
    for (const std::exception_ptr& e : errors)
        if (e) std::rethrow_exception(e);
}

/// Pass 1 over the whole text, on all cores when it is large (docs/ARCHITECTURE.md, "OBJ, in
/// pieces").
/// A census of each piece (parse()'s own dispatch, counting) gives every piece the vertices,
/// texture coordinates, normals and lines before it, so each parses alone exactly as one pass
/// over the file would: the same indices, the same errors at the same lines, the first in file
/// order reported. Statements that carry state to later lines (o, g, usemtl, mtllib) are read in
/// order: everything up to the piece holding the last of them is one piece for the first parser.
/// Should a piece read other than its census said, the file is parsed again in one pass.
Parser parse_text(std::string_view text, const std::string& name, const ReferencedFiles* files,
                  std::size_t chunk_bytes) {
    if (text.size() >= 3 && text.compare(0, 3, "\xEF\xBB\xBF") == 0) text.remove_prefix(3); // UTF-8 BOM
    const auto one_pass = [&] {
        Parser obj(name, files);
        obj.parse(text);
        obj.finish();
        return obj;
    };
    const std::vector<std::string_view> pieces = split_at_lines(text, std::max<std::size_t>(chunk_bytes, 1));
    if (pieces.size() < 2) return one_pass();

    std::vector<Census> census(pieces.size());
    tbb::parallel_for(std::size_t(0), pieces.size(),
                      [&](std::size_t i) { census[i] = Parser(name, nullptr).census(pieces[i]); });
    std::size_t first = pieces.size() - 1; // the last piece with a stateful statement, or 0
    while (first > 0 && !census[first].stateful) --first;
    if (first + 1 == pieces.size()) return one_pass();

    // Pieces 0..first as one, then each later piece from the census of everything before it.
    Parser obj(name, files);
    const std::string_view head(text.data(), std::size_t(pieces[first].data() + pieces[first].size() - text.data()));
    Census before;
    for (std::size_t i = 0; i <= first; ++i) before += census[i];
    const Census head_census = before;
    std::vector<Parser> later;
    later.reserve(pieces.size() - first - 1);
    for (std::size_t i = first + 1; i < pieces.size(); ++i) {
        later.emplace_back(name, nullptr).continue_after(before, census[i]);
        before += census[i];
    }
    obj.reserve(before); // the whole file's: the later pieces are appended without growing
    std::vector<std::exception_ptr> errors(later.size() + 1);
    tbb::parallel_for(std::size_t(0), errors.size(), [&](std::size_t i) {
        try {
            if (i == 0) obj.parse(head);
            else later[i - 1].parse(pieces[first + i]);
        } catch (...) {
            errors[i] = std::current_exception();
        }
    });
    rethrow_first(errors);
    bool as_counted = obj.matches(head_census);
    for (std::size_t i = 0; i < later.size(); ++i) as_counted = as_counted && later[i].matches(census[first + 1 + i]);
    if (!as_counted) return one_pass();
    for (Parser& p : later) obj.append(std::move(p));
    obj.finish();
    return obj;
}

/// The pieces' size for parse_text: a quarter of the text per core, at least 256 KiB (a smaller
/// file is read in one pass; its census would cost more than the cores save).
std::size_t default_chunk_bytes(std::size_t text_bytes) {
    const std::size_t cores = std::size_t(std::max(1, tbb::this_task_arena::max_concurrency()));
    return std::max<std::size_t>(std::size_t(256) << 10, text_bytes / (4 * cores) + 1);
}

} // namespace

namespace {
/// The materials the meshes use, in the order of first use, into scene.materials; their map_Kd
/// textures read through the file policy (rooted at the model's folder, as the .mtl files are)
/// and decoded once per file. Returns each usemtl name's material index (−1: none).
std::vector<int> add_materials(const Parser& obj, const ReferencedFiles* files, const std::string& name, const ImageLimits& limits,
                               Scene& scene) {
    std::vector<int> index(obj.used_materials.size(), -1);
    if (!obj.has_library() || !files) return index; // no library: usemtl names nothing glance draws
    std::vector<char> drawn(obj.used_materials.size(), 0);
    for (std::size_t s = 0; s < obj.shapes.size(); ++s) {
        const std::size_t face_end = s + 1 == obj.shapes.size() ? obj.face_sizes.size() : obj.shapes[s + 1].first_face;
        if (obj.shapes[s].material >= 0 && obj.shapes[s].first_face < face_end) drawn[std::size_t(obj.shapes[s].material)] = 1;
    }
    detail::TextureBudget budget(name, limits);
    std::unordered_map<std::string, int> textures; // canonical path, and "clamp" -> index in scene.textures
    for (std::size_t k = 0; k < obj.used_materials.size(); ++k) {
        if (!drawn[k]) continue;
        const detail::MtlMaterial& m = *obj.library.find(obj.used_materials[k].name); // checked by Parser::run
        SurfaceMaterial material = m.material;
        if (!m.map_kd.empty()) {
            const std::string here = m.file + ":" + std::to_string(m.map_kd_line);
            const ReferencedFiles refs = files->with_referrer(here);
            const std::string key = refs.resolve(m.map_kd, "map_Kd") + (m.map_kd_clamp ? "\nclamp" : "");
            const auto [it, fresh] = textures.emplace(key, int(scene.textures.size()));
            if (fresh) {
                const std::vector<unsigned char> bytes = refs.read(m.map_kd, std::nullopt, "map_Kd");
                SurfaceTexture t = budget.decode(bytes, here + ": map_Kd '" + printable(m.map_kd.substr(0, 200)) + "'", m.map_kd);
                if (m.map_kd_clamp) t.wrap_s = t.wrap_t = SurfaceTexture::Wrap::ClampToEdge;
                scene.textures.push_back(std::move(t));
            }
            material.base_colour_texture = it->second;
        }
        index[k] = int(scene.materials.size());
        scene.materials.push_back(std::move(material));
    }
    return index;
}

/// Pass 2: the parsed faces into meshes (welded per (v, vt, vn), polygons triangulated, normals
/// checked or computed), each with its material.
void build_meshes(const Parser& obj, const std::vector<int>& material_index, Scene& scene) {
    detail::VertexWelder welder(obj.positions.size());
    const bool file_has_uvs = !obj.texcoords.empty();
    detail::EarClipper clipper;
    std::vector<glm::vec3> polygon; // a larger polygon's corners, for the clipper
    std::vector<std::uint16_t> tris;
    CornerReader corners(obj.corners);
    for (std::size_t s = 0; s < obj.shapes.size(); ++s) {
        const Shape& shape = obj.shapes[s];
        const bool last = s + 1 == obj.shapes.size();
        const std::size_t face_end = last ? obj.face_sizes.size() : obj.shapes[s + 1].first_face;
        const std::size_t corner_end = last ? obj.corner_count : obj.shapes[s + 1].first_corner;
        if (shape.first_face == face_end) continue;
        Mesh mesh;
        mesh.name = shape.name;
        mesh.material = shape.material >= 0 ? material_index[std::size_t(shape.material)] : -1;
        mesh.indices.reserve(3 * (corner_end - shape.first_corner - 2 * (face_end - shape.first_face)));
        // a guess, and one spare: the tracer shares the array with Embree (render/embree_scene.cpp)
        mesh.positions.reserve(std::min(obj.positions.size(), corner_end - shape.first_corner) + 1);
        mesh.normals.reserve(mesh.positions.capacity());
        welder.next_mesh();
        bool has_normals = true, has_uvs = false;
        const auto add = [&](const Corner& c) {
            const bool normal_ok = c.vn != kNone;
            has_normals = has_normals && normal_ok;
            const std::uint32_t fresh = std::uint32_t(mesh.positions.size());
            const std::uint32_t id = welder.find_or_add(c.v, c.vt, c.vn, fresh);
            if (id == fresh) {
                mesh.positions.push_back(obj.positions[c.v]);
                mesh.normals.push_back(normal_ok ? obj.normals[c.vn] : glm::vec3(0.0f));
                // OBJ's v runs up from the image's bottom row, glTF's (and SurfaceTexture's) down from its top
                if (file_has_uvs) {
                    const glm::vec3 t = c.vt != kNone ? obj.texcoords[c.vt] : glm::vec3(0.0f, 1.0f, 0.0f);
                    mesh.uvs.emplace_back(t.x, 1.0f - t.y);
                    has_uvs = has_uvs || c.vt != kNone;
                }
            }
            mesh.indices.push_back(id);
        };
        for (std::size_t f = shape.first_face; f < face_end; ++f) {
            const int n = obj.face_sizes[f];
            const Corner* c = corners.next_face(std::size_t(n));
            if (n == 3) {
                add(c[0]);
                add(c[1]);
                add(c[2]);
                continue;
            }
            if (n == 4) {
                const glm::vec3* p = obj.positions.data();
                for (const int k : detail::quad_triangles(p[c[0].v], p[c[1].v], p[c[2].v], p[c[3].v])) add(c[k]);
                continue;
            }
            polygon.resize(std::size_t(n));
            for (int k = 0; k < n; ++k) polygon[std::size_t(k)] = obj.positions[c[k].v];
            if (clipper.triangulate(polygon.data(), n, tris)) {
                for (const std::uint16_t k : tris) add(c[k]);
            } else { // degenerate polygon: skipped, its n - 2 triangles counted
                scene.report.degenerate_triangles += n - 2;
            }
        }
        if (mesh.indices.empty()) continue;
        if (!has_uvs) mesh.uvs = {}; // a mesh without any vt has no uvs; within one that has, a corner without is (0, 0)
        if (!has_normals) {
            compute_smooth_normals(mesh, scene.report);
        } else {
            scene.report.degenerate_triangles += remove_degenerate_triangles(mesh);
            for (glm::vec3& n : mesh.normals) {
                const float len = glm::length(n);
                if (len > 0.0f && std::isfinite(len)) {
                    n /= len;
                } else {
                    has_normals = false;
                }
            }
            if (!has_normals) { // some normal was unusable: recompute them all, counted
                scene.report.repaired_normals += (long long)mesh.normals.size();
                compute_smooth_normals(mesh, scene.report);
            }
        }
        if (!mesh.indices.empty()) scene.meshes.push_back(std::move(mesh));
    }
}
/// Pass 1's result into a scene: the materials its meshes use, then the meshes.
Scene scene_of(const Parser& obj, const ReferencedFiles* files, const std::string& name, const ImageLimits& textures) {
    Scene scene;
    const std::vector<int> materials = add_materials(obj, files, name, textures, scene);
    build_meshes(obj, materials, scene);
    if (files) scene.files = files->files_read();
    return scene;
}
} // namespace

Scene load_obj(const std::string& path, const ReadLimits& limits, const ImageLimits& textures) {
    const ReferencedFiles files(&posix_file_system(), std::filesystem::path(path).parent_path().string(), path, limits);
    std::optional<Parser> obj;
    {
        const std::vector<unsigned char> bytes = read_user_file(path, limits);
        const std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
        obj.emplace(parse_text(text, path, &files, default_chunk_bytes(text.size())));
    } // the text is freed before the meshes are built: the peak holds one of them, not both
    Scene scene = scene_of(*obj, &files, path, textures);
    scene.files.insert(scene.files.begin(), path);
    return scene;
}

Scene parse_obj(std::string_view text, const std::string& path, const ReferencedFiles* files, const ImageLimits& textures) {
    return detail::parse_obj_in_pieces(text, path, files, textures, default_chunk_bytes(text.size()));
}

namespace detail {
Scene parse_obj_in_pieces(std::string_view text, const std::string& path, const ReferencedFiles* files,
                          const ImageLimits& textures, std::size_t piece_bytes) {
    return scene_of(parse_text(text, path, files, piece_bytes), files, path, textures);
}
} // namespace detail

Scene parse_obj(std::string_view text, const std::string& path) { return parse_obj(text, path, nullptr); }

} // namespace glance
