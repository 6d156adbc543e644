// The OBJ statement parser (obj_parser.h's Parser): one pass over the text, every number through
// std::from_chars, so a number parses completely or the file is refused as "<file>:<line>:
// <problem>". Read: v, vn, vt, f (v, v/vt, v//vn, v/vt/vn; negative = relative), o and g (each
// starts a new shape), mtllib (material libraries, mtl.cpp, read through the file policy of
// glance/io/file_access.h) and usemtl (each run of faces with one o/g name and one material is a
// shape). Everything else (s, l, p, vw, curves, comments) is skipped unparsed.
#include "scene/obj_parser.h"

#include "glance/core/error.h"
#include "glance/io/file_access.h"
#include "scene/quote.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <optional>
#include <utility>

namespace glance::detail::obj {

namespace {

const char* const kSingular[] = {"vertex", "texture coordinate", "normal"};
const char* const kPlural[] = {"vertices", "texture coordinates", "normals"};

bool is_blank(char c) { return c == ' ' || c == '\t'; }
bool is_eol(char c) { return c == '\n' || c == '\r'; }

/// Calls on(word) for each blank-separated word of s, in order.
template <class OnWord> void each_word(std::string_view s, OnWord&& on) {
    for (std::size_t i = 0; i < s.size();) {
        while (i < s.size() && is_blank(s[i])) ++i;
        std::size_t j = i;
        while (j < s.size() && !is_blank(s[j])) ++j;
        if (j > i) on(s.substr(i, j - i));
        i = j;
    }
}

/// The names of a g statement (the rest of its line), joined by single spaces.
std::string joined_names(std::string_view rest) {
    std::string name;
    each_word(rest, [&name](std::string_view word) {
        if (!name.empty()) name.push_back(' ');
        name.append(word);
    });
    return name;
}

} // namespace

Parser::Parser(const std::string& name, const ReferencedFiles* files) : name_(name), files_(files) {
    shapes.push_back({"", 0, 0}); // faces before any o/g
}

void Parser::parse(std::string_view piece) {
    lines(piece, [this](Statement st) { statement(st); });
}

Census Parser::census(std::string_view piece) {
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

void Parser::finish() {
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

void Parser::fail_at(std::size_t line, const std::string& problem) const {
    throw Error(name_ + ":" + std::to_string(line) + ": " + problem);
}
void Parser::fail(const std::string& problem) const { fail_at(line_, problem); }

std::size_t Parser::count(Kind k) const {
    return base_[k] + (k == kVertex ? positions.size() : k == kTexcoord ? texcoords.size() : normals.size());
}

// ---- Lines and tokens ---------------------------------------------------------------------------

/// Every line of the piece: its statement classified at its first non-blank character and
/// handed to `on`, which reads it (or counts it); then on to the next line.
template <class OnStatement> void Parser::lines(std::string_view piece, OnStatement&& on) {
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
void Parser::skip_blanks() {
    while (p_ < end_ && is_blank(*p_)) ++p_;
}
bool Parser::delimiter(const char* q) const { return q == end_ || is_blank(*q) || is_eol(*q); }
/// After skip_blanks: nothing more to read on this line (its end, or a trailing comment).
bool Parser::statement_done() const { return p_ == end_ || is_eol(*p_) || *p_ == '#'; }
std::string_view Parser::token_at(const char* q) const {
    const char* e = q;
    while (!delimiter(e)) ++e;
    return {q, std::size_t(e - q)};
}
/// The statement at p_ is this keyword, followed by a blank or the end of the line.
bool Parser::keyword(std::string_view word) const {
    return std::size_t(end_ - p_) >= word.size() && std::string_view(p_, word.size()) == word &&
           (p_ + word.size() == end_ || is_blank(p_[word.size()]) || is_eol(p_[word.size()]));
}
/// The rest of the line after a keyword of n characters, without its surrounding blanks.
std::string_view Parser::rest_after(std::size_t n) {
    const char* b = p_ + n;
    const char* eol = b;
    while (eol < end_ && !is_eol(*eol)) ++eol;
    p_ = eol;
    while (b < eol && is_blank(*b)) ++b;
    const char* e = eol;
    while (e > b && is_blank(e[-1])) --e;
    return {b, std::size_t(e - b)};
}

// ---- The dispatch -------------------------------------------------------------------------------

/// The statement at p_; for v, vn, vt and f, p_ is moved past the keyword.
Parser::Statement Parser::classify() {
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
void Parser::statement(Statement st) {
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

// ---- v, vn, vt: numbers -------------------------------------------------------------------------

/// A complete, finite float; a leading '+' is allowed. Values below float's range become 0.
float Parser::number() {
    const char* b = p_;
    if (*b == '+' && b + 1 < end_ && b[1] != '-' && b[1] != '+') ++b;
    float f = 0.0f;
    const auto r = std::from_chars(b, end_, f);
    if (r.ec != std::errc() || !delimiter(r.ptr) || !std::isfinite(f)) [[unlikely]]
        f = unusual_number(b, r.ptr, r.ec);
    p_ = r.ptr;
    return f;
}
float Parser::unusual_number(const char* b, const char* stop, std::errc ec) const {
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
int Parser::numbers(float* out, int max_values, const char* statement, const char* form) {
    int k = 0;
    for (;;) {
        skip_blanks();
        if (statement_done()) return k;
        if (k == max_values) [[unlikely]]
            too_many_values(statement, max_values, form);
        out[k++] = number();
    }
}
void Parser::too_many_values(const char* statement, int max_values, const char* form) const {
    fail(std::string(statement) + " has more than " + std::to_string(max_values) + " values (" + form + "): " +
         quote(token_at(p_)));
}
void Parser::too_few_values(const char* statement, const char* form, int k) const {
    fail(std::string(statement) + " needs " + form + ", but has " + std::to_string(k) + (k == 1 ? " value" : " values"));
}

void Parser::vertex() {
    float c[7];
    const int k = numbers(c, 7, "v", "x y z [w] [r g b]");
    if (k < 3) [[unlikely]]
        too_few_values("v", "x y z", k);
    positions.emplace_back(c[0], c[1], c[2]); // w and colours are accepted and ignored
}
void Parser::normal() {
    float c[3];
    const int k = numbers(c, 3, "vn", "x y z");
    if (k < 3) [[unlikely]]
        too_few_values("vn", "x y z", k);
    normals.emplace_back(c[0], c[1], c[2]);
}
void Parser::texcoord() {
    float c[3] = {0.0f, 0.0f, 0.0f};
    if (numbers(c, 3, "vt", "u [v [w]]") == 0) [[unlikely]]
        too_few_values("vt", "u [v [w]]", 0);
    texcoords.emplace_back(c[0], c[1], c[2]);
}

// ---- f: corners and their indices ---------------------------------------------------------------

/// One index of a corner: a complete 64-bit integer, resolved to 0-based.
std::uint32_t Parser::index(const char* corner, Kind kind) {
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
void Parser::bad_corner(const char* corner, std::errc ec) const {
    if (ec == std::errc::result_out_of_range) fail(quote(token_at(corner)) + " is not a valid index");
    fail(quote(token_at(corner)) + " is not a face corner (v, v/vt, v//vn or v/vt/vn)");
}
/// Relative (negative), zero, or past the elements read so far (checked at the end).
std::uint32_t Parser::other_index(long long raw, std::size_t have, Kind kind) {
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

/// The corner at p_: v, v/vt, v//vn or v/vt/vn, then a blank or the line's end.
Corner Parser::corner() {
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
    return c;
}
void Parser::face() {
    Corner* out = face_;
    bool with_attributes = false;
    std::size_t n = 0; // corners past kMaxPolygon are read (and checked), not kept
    for (;;) {
        skip_blanks();
        if (statement_done()) break;
        const Corner c = corner();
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
void Parser::bad_face_size(std::size_t n) const {
    if (n < 3) fail("face with " + std::to_string(n) + (n == 1 ? " corner" : " corners") + " (at least 3)");
    fail("polygon with " + std::to_string(n) + " corners (at most " + std::to_string(kMaxPolygon) + ")");
}

// ---- o, g, usemtl, mtllib: statements whose effect reaches later lines --------------------------

/// o NAME, g NAME...: a new shape, named as tinyobjloader named its shapes (o: the rest of the
/// line; g: the names joined by single spaces).
void Parser::group(char keyword) {
    const char* eol = p_;
    while (eol < end_ && !is_eol(*eol)) ++eol;
    std::string_view rest(p_ + 2, std::size_t(eol - (p_ + 2)));
    rest = rest.substr(0, rest.find('\0'));
    std::string name = keyword == 'o' ? std::string(rest) : joined_names(rest);
    if (shapes.back().first_face == face_sizes.size()) {
        shapes.back().name = std::move(name); // no faces since the last o/g: that one makes no mesh
    } else {
        shapes.push_back({std::move(name), face_sizes.size(), corner_count, material_});
    }
    p_ = eol;
}

/// usemtl NAME (the rest of the line, as newmtl names it): the faces after it form new shapes
/// with that material, until the next usemtl.
void Parser::usemtl() {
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
void Parser::mtllib() {
    const std::string_view all = rest_after(6);
    mtllib_seen_ = true;
    each_word(all, [this](std::string_view ref) { read_library(ref); });
}
void Parser::read_library(std::string_view ref) {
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

} // namespace glance::detail::obj
