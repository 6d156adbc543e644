// Wavefront OBJ, glance's own reader: the entry points of glance/scene/scene.h (load_obj, parse_obj)
// over its two passes. Pass 1 parses the text (obj_parser.cpp: every number through
// std::from_chars, refused as "<file>:<line>: <problem>"), on all cores when it is large
// (obj_pieces.cpp); pass 2 builds the meshes (obj_build.cpp), welding corners and cutting
// polygons into triangles (polygon.cpp).
//
// Materials (docs/MATERIALS.md): usemtl must name a material of the mtllib files, wherever mtllib
// stands in the file, or the file is refused at that usemtl's line; in a file without mtllib,
// usemtl names nothing and the meshes take the render's own look. A model without a folder (from
// memory or standard input) may not name an mtllib. Only the materials of drawn faces are kept,
// in the order of first use, and only their map_Kd textures are read (once per file).
#include "glance/io/file_access.h"
#include "glance/scene/scene.h"
#include "scene/obj.h"
#include "scene/obj_build.h"
#include "scene/obj_parser.h"
#include "scene/obj_pieces.h"

#include <filesystem>
#include <optional>
#include <string_view>
#include <vector>

namespace glance {

Scene load_obj(const std::string& path, const ReadLimits& limits, const ImageLimits& textures) {
    const ReferencedFiles files(&posix_file_system(), std::filesystem::path(path).parent_path().string(), path, limits);
    std::optional<detail::obj::Parser> parsed;
    {
        const std::vector<unsigned char> bytes = read_user_file(path, limits);
        const std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
        parsed.emplace(detail::obj::parse_text(text, path, &files, detail::obj::default_piece_bytes(text.size())));
    } // the text is freed before the meshes are built: the peak holds one of them, not both
    Scene scene = detail::obj::build_scene(*parsed, &files, path, textures);
    scene.files.insert(scene.files.begin(), path);
    return scene;
}

Scene parse_obj(std::string_view text, const std::string& path, const ReferencedFiles* files, const ImageLimits& textures) {
    return detail::parse_obj_in_pieces(text, path, files, textures, detail::obj::default_piece_bytes(text.size()));
}

namespace detail {
Scene parse_obj_in_pieces(std::string_view text, const std::string& path, const ReferencedFiles* files,
                          const ImageLimits& textures, std::size_t piece_bytes) {
    return obj::build_scene(obj::parse_text(text, path, files, piece_bytes), files, path, textures);
}
} // namespace detail

Scene parse_obj(std::string_view text, const std::string& path) { return parse_obj(text, path, nullptr); }

} // namespace glance
