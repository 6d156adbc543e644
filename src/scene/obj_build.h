// Internal to the scene module: an OBJ's parsed statements (obj_parser.h) into a Scene, its
// meshes and the materials and textures they use (obj_build.cpp).
#pragma once

#include "glance/io/file_access.h"
#include "glance/scene/scene.h"
#include "scene/obj_parser.h"

#include <string>

namespace glance::detail::obj {

/// Pass 2: the parsed file into a scene: the materials its shapes use (their map_Kd textures
/// read through files, decoded within textures' limits), then one mesh per shape with faces.
/// files may be null for a model without a folder (it names no mtllib: the parser refused one).
Scene build_scene(const Parser& parsed, const ReferencedFiles* files, const std::string& name, const ImageLimits& textures);

} // namespace glance::detail::obj
