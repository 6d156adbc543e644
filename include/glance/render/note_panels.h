// glance/render/note_panels.h — the four images of Olano's note "Graphics Trick: Fresnel Environment"
// (2010) as looks: what `glance compare` puts on its sheet and `glance view`'s keys 1–4 select.
#pragma once

#include "glance/env/env.h"
#include "glance/core/export.h"
#include "glance/fresnel/fresnel_model.h"
#include "glance/render/render.h"

#include <array>
#include <string>

namespace glance {

struct NotePanel {
    std::string label;     ///< "(a) constant 0.1", ...
    FresnelChoice fresnel; ///< the blend factor
    EnvRange range;        ///< the map: full range, or its 8-bit version (image c)
};

/// (a) constant 0.1 and (b) constant 0.5 blends with the HDR map; (c) Schlick with the 8-bit map,
/// where the sun clips and its reflection dies; (d) Schlick with the HDR map. The labels of (c)
/// and (d) name the material's IOR (dielectrics).
GLANCE_API std::array<NotePanel, 4> note_panels(const Material& material);

} // namespace glance
