// Internal to the scene module: the OBJ parse in pieces of a chosen size (obj.cpp), for the tests
// and the fuzz harness (they link glance_internal to reach it).
#pragma once

#include "glance/scene/scene.h"

#include <cstddef>
#include <string>
#include <string_view>

namespace glance::detail {

/// parse_obj with the text read in pieces of about piece_bytes on all cores (the loaders choose
/// the size by the text's, obj_pieces.h's default_piece_bytes; tests and the fuzz harness choose
/// small pieces, to hold them to the result of one pass).
Scene parse_obj_in_pieces(std::string_view text, const std::string& name, const ReferencedFiles* files,
                          const ImageLimits& textures, std::size_t piece_bytes);

} // namespace glance::detail
