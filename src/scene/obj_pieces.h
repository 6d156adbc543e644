// Internal to the scene module: an OBJ's text parsed on all cores, in pieces cut at line ends,
// to the same result as one pass (obj_pieces.cpp; docs/ARCHITECTURE.md, "OBJ, in pieces").
#pragma once

#include "glance/io/file_access.h"
#include "scene/obj_parser.h"

#include <cstddef>
#include <string>
#include <string_view>

namespace glance::detail::obj {

/// Pass 1 over the whole text (a UTF-8 byte order mark skipped), in pieces of about piece_bytes
/// when the text is longer, then finished (Parser::finish). Throws glance::Error as one pass
/// would: the first error in file order.
Parser parse_text(std::string_view text, const std::string& name, const ReferencedFiles* files,
                  std::size_t piece_bytes);

/// The pieces' size for parse_text: a quarter of the text per core, at least 256 KiB (a smaller
/// file is read in one pass; its census would cost more than the cores save).
std::size_t default_piece_bytes(std::size_t text_bytes);

} // namespace glance::detail::obj
