// The output variables (glance::Aov, render.h's Look::aov) as a table: each one's name and its
// label, so that the CLI's compare sheet and help, the viewer's panel and the GLSL constants
// (AOV_X, src/gl/glsl_constants.cpp) read one list instead of spelling it each.
#pragma once

#include "glance/render/render.h"

#include <array>
#include <cstddef>
#include <string_view>

namespace glance {

struct AovInfo {
    Aov aov;
    std::string_view name;  ///< a word: "schlick-error" (AOV_SCHLICK_ERROR in the GLSL)
    std::string_view label; ///< what the image shows, for panels and sheets: "|Schlick - exact|"
};

/// Every output variable, in the enum's order.
inline constexpr std::array<AovInfo, 3> kAovs = {{
    {Aov::Shaded, "shaded", "shaded"},
    {Aov::Fresnel, "fresnel", "F"},
    {Aov::SchlickError, "schlick-error", "|Schlick - exact|"},
}};

namespace aov_detail {
// Whether a's row is the table's row number int(a). The switch has no default: a new enumerator
// fails the build (-Wswitch under -Werror) until it is named here and has a row.
constexpr bool has_row(Aov a) {
    switch (a) {
    case Aov::Shaded:
    case Aov::Fresnel:
    case Aov::SchlickError: return std::size_t(a) < kAovs.size() && kAovs[std::size_t(a)].aov == a;
    }
    return false;
}
constexpr bool every_row_in_order() {
    for (std::size_t i = 0; i < kAovs.size(); ++i)
        if (!has_row(Aov(i))) return false;
    return true;
}
} // namespace aov_detail
static_assert(aov_detail::every_row_in_order(), "kAovs lists every Aov, in the enum's order");

/// The row of an output variable.
constexpr const AovInfo& aov_info(Aov aov) { return kAovs[std::size_t(aov)]; }

} // namespace glance
