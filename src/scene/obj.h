// Internal to the scene module (tests and the fuzz harness link glance_internal to reach it).
#pragma once

#include "glance/scene.h"

#include <cstddef>
#include <string>
#include <string_view>

namespace glance::detail {

/// parse_obj with the text read in pieces of about piece_bytes on all cores (the loaders choose
/// the size by the text's, obj.cpp; tests and the fuzz harness choose small pieces, to hold them
/// to the result of one pass).
Scene parse_obj_in_pieces(std::string_view text, const std::string& name, const ReferencedFiles* files,
                          const ImageLimits& textures, std::size_t piece_bytes);

} // namespace glance::detail
