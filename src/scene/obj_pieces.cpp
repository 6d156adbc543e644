// An OBJ's text parsed in pieces on all cores (docs/ARCHITECTURE.md, "OBJ, in pieces"): the text
// cut at line ends, a census of each piece, each later piece parsed from the census of the text
// before it, and the pieces' results merged onto the first's, to the same result as one pass.
#include "scene/obj_pieces.h"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <exception>
#include <utility>
#include <vector>

namespace glance::detail::obj {

void Parser::continue_after(const Census& before, const Census& piece) {
    for (int k = 0; k < 3; ++k) base_[k] = before.counts[k];
    line_ = 1 + before.lines;
    later_piece_ = true;
    reserve(piece);
}

void Parser::reserve(const Census& c) {
    positions.reserve(c.counts[kVertex]);
    normals.reserve(c.counts[kNormal]);
    texcoords.reserve(c.counts[kTexcoord]);
    face_sizes.reserve(c.faces);
}

bool Parser::matches(const Census& c) const {
    return !diverged_ && positions.size() == c.counts[kVertex] && normals.size() == c.counts[kNormal] &&
           texcoords.size() == c.counts[kTexcoord] && face_sizes.size() == c.faces;
}

void Parser::append(Parser&& later) {
    positions.insert(positions.end(), later.positions.begin(), later.positions.end());
    normals.insert(normals.end(), later.normals.begin(), later.normals.end());
    texcoords.insert(texcoords.end(), later.texcoords.begin(), later.texcoords.end());
    corners.append(std::move(later.corners));
    corner_count += later.corner_count;
    face_sizes.insert(face_sizes.end(), later.face_sizes.begin(), later.face_sizes.end());
    forward_.insert(forward_.end(), later.forward_.begin(), later.forward_.end());
    line_ = later.line_;
}

namespace {

/// The text cut after a '\n' at or past every piece_bytes: each piece starts at a line's start,
/// whatever the file's line ends (a '\n' ends "\r\n" too).
std::vector<std::string_view> split_at_lines(std::string_view text, std::size_t piece_bytes) {
    std::vector<std::string_view> pieces;
    std::size_t begin = 0;
    while (begin < text.size()) {
        std::size_t end = text.size();
        if (text.size() - begin > piece_bytes) {
            const std::size_t nl = text.find('\n', begin + piece_bytes - 1);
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

} // namespace

/// A census of each piece (parse()'s own dispatch, counting) gives every piece the vertices,
/// texture coordinates, normals and lines before it, so each parses alone exactly as one pass
/// over the file would: the same indices, the same errors at the same lines, the first in file
/// order reported. Statements that carry state to later lines (o, g, usemtl, mtllib) are read in
/// order: everything up to the piece holding the last of them is one piece for the first parser.
/// Should a piece read other than its census said, the file is parsed again in one pass.
Parser parse_text(std::string_view text, const std::string& name, const ReferencedFiles* files,
                  std::size_t piece_bytes) {
    if (text.size() >= 3 && text.compare(0, 3, "\xEF\xBB\xBF") == 0) text.remove_prefix(3); // UTF-8 BOM
    const auto one_pass = [&] {
        Parser obj(name, files);
        obj.parse(text);
        obj.finish();
        return obj;
    };
    const std::vector<std::string_view> pieces = split_at_lines(text, std::max<std::size_t>(piece_bytes, 1));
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

std::size_t default_piece_bytes(std::size_t text_bytes) {
    const std::size_t cores = std::size_t(std::max(1, tbb::this_task_arena::max_concurrency()));
    return std::max<std::size_t>(std::size_t(256) << 10, text_bytes / (4 * cores) + 1);
}

} // namespace glance::detail::obj
