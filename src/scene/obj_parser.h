// Internal to the scene module: the OBJ statement parser (obj_parser.cpp), which reads the text
// into positions, normals, texture coordinates, face corners and shapes, in one pass or piece by
// piece (obj_pieces.cpp); the mesh builder (obj_build.cpp) reads its result.
#pragma once

#include "glance/io/file_access.h"
#include "scene/mtl.h"
#include "scene/obj_corners.h"

#include <glm/glm.hpp>

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <system_error>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace glance::detail::obj {

enum Kind { kVertex, kTexcoord, kNormal };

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
    Parser(const std::string& name, const ReferencedFiles* files);

    /// Reads the statements of the piece, which follows the text read so far.
    void parse(std::string_view piece);
    /// The same dispatch as parse(), counting instead of reading.
    Census census(std::string_view piece);
    /// The checks that need the whole file: indices past the end, sizes, usemtl names.
    void finish();

    // Reading in pieces (obj_pieces.cpp).
    /// This parser reads a later piece of the file, with `before` the census of all the text
    /// before it and `piece` its own: indices resolve and lines are numbered as in one pass over
    /// the whole file. The piece must hold no stateful statement (one would be skipped and the
    /// piece marked diverged).
    void continue_after(const Census& before, const Census& piece);
    /// Room for what a census counted (more is read all the same, by growing).
    void reserve(const Census& c);
    /// Whether this parser read what the census counted: statements of each kind, and faces.
    bool matches(const Census& c) const;
    /// The parse of the piece after this parser's, moved onto its end. Its faces extend this
    /// parser's last shape (it had no o, g or usemtl).
    void append(Parser&& later);

    /// The materials of the mtllib files, and those usemtl named (indices of Shape::material).
    MtlLibrary library;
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

    // The steps of reading: the lines and their tokens, the dispatch by statement, then one reader
    // per statement kind. obj_parser.cpp defines them and is the only file that calls them; all
    // but the cold ones are inline, so that the compiler may fold them into the line loop.
    enum class Statement { kVertex, kNormal, kTexcoord, kFace, kGroup, kUsemtl, kMtllib, kOther };
    [[noreturn, gnu::cold, gnu::noinline]] void fail_at(std::size_t line, const std::string& problem) const;
    [[noreturn, gnu::cold, gnu::noinline]] void fail(const std::string& problem) const;
    inline std::size_t count(Kind k) const;

    template <class OnStatement> void lines(std::string_view piece, OnStatement&& on);
    inline void skip_blanks();
    inline bool delimiter(const char* q) const;
    inline bool statement_done() const;
    inline std::string_view token_at(const char* q) const;
    inline bool keyword(std::string_view word) const;
    inline std::string_view rest_after(std::size_t n);

    inline Statement classify();
    inline void statement(Statement st);

    inline float number();
    [[gnu::cold, gnu::noinline]] float unusual_number(const char* b, const char* stop, std::errc ec) const;
    inline int numbers(float* out, int max_values, const char* statement, const char* form);
    [[noreturn, gnu::cold, gnu::noinline]] void too_many_values(const char* statement, int max_values, const char* form) const;
    [[noreturn, gnu::cold, gnu::noinline]] void too_few_values(const char* statement, const char* form, int k) const;
    inline void vertex();
    inline void normal();
    inline void texcoord();

    inline std::uint32_t index(const char* corner, Kind kind);
    [[noreturn, gnu::cold, gnu::noinline]] void bad_corner(const char* corner, std::errc ec) const;
    [[gnu::noinline]] std::uint32_t other_index(long long raw, std::size_t have, Kind kind);
    inline Corner corner();
    inline void face();
    [[noreturn, gnu::cold, gnu::noinline]] void bad_face_size(std::size_t n) const;

    inline void group(char keyword);
    inline void usemtl();
    inline void mtllib();
    void read_library(std::string_view ref);
};

} // namespace glance::detail::obj
