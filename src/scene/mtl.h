// Internal to the scene module: Wavefront material libraries (.mtl), the files an OBJ names
// with mtllib (mtl.cpp; the OBJ side reads them in obj_parser.cpp and uses them in obj_build.cpp).
#pragma once

#include "glance/scene/scene.h"

#include <cstddef>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace glance::detail {

/// One newmtl block as the file states it. Its map_Kd is only a reference here: obj_build.cpp
/// reads and decodes it, through the file policy, only if a face uses the material.
struct MtlMaterial {
    SurfaceMaterial material; ///< name, Kd, Ks, Ns, Ni, d (or 1 − Tr); base_colour_texture −1
    std::string file;         ///< the .mtl's name, for messages
    std::string map_kd;       ///< map_Kd's file name as written, or empty
    std::size_t map_kd_line = 0;
    bool map_kd_clamp = false; ///< map_Kd -clamp on
};

/// The materials of every .mtl an OBJ names, by name. A name defined twice keeps its first
/// definition (as tinyobjloader does); the later block is still checked.
class MtlLibrary {
  public:
    static constexpr std::size_t kMaxMaterials = 65536; ///< in all the libraries of one model

    /// Parses one .mtl and adds its materials. Throws glance::Error("<name>:<line>: <problem>")
    /// for a number that does not parse completely, is not finite or is out of its range.
    void parse(std::string_view text, const std::string& name);
    /// The material of that name, or null.
    const MtlMaterial* find(const std::string& name) const;

  private:
    std::vector<MtlMaterial> materials_;
    std::unordered_map<std::string, std::size_t> by_name_;
};

} // namespace glance::detail
