// glance/fresnel/materials.h — named optical materials, one table with the source of every number
// (src/fresnel/materials.cpp).
#pragma once

#include "glance/core/export.h"

#include <glm/vec3.hpp>

#include <span>
#include <string>
#include <string_view>

namespace glance {

struct OpticalMaterial {
    std::string_view name;
    bool conductor = false;
    float ior = 1.0f;        ///< dielectrics: index at about 589 nm (sodium D line)
    glm::vec3 eta{1.0f};     ///< conductors: real part of the index at 650, 550, 450 nm (R, G, B)
    glm::vec3 k{0.0f};       ///< conductors: extinction coefficient at 650, 550, 450 nm
    std::string_view source; ///< where the numbers come from
};

/// Every named material, dielectrics first.
GLANCE_API std::span<const OpticalMaterial> optical_materials();

/// Looks a material up by name (case-insensitive; aliases such as "aluminum" accepted).
/// Throws glance::Error with field "material" ("unknown material 'x' (valid: ...)"), listing every name.
GLANCE_API const OpticalMaterial& find_material(std::string_view name);

/// "air, water, ..." for messages and --help.
GLANCE_API std::string material_names();

} // namespace glance
