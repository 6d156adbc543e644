// The note's four panels (glance/render/note_panels.h).
#include "glance/render/note_panels.h"

#include "glance/fresnel/fresnel.h"

#include <fmt/core.h>

namespace glance {

std::array<NotePanel, 4> note_panels(const Material& m) {
    const auto* f0 = std::get_if<DielectricF0>(&m.surface);
    const auto* index = std::get_if<DielectricIndex>(&m.surface);
    const std::string schlick = m.conductor() ? "Schlick"
                                : f0         ? fmt::format("Schlick, IOR {:g}", fresnel::ior_from_f0(f0->f0))
                                             : fmt::format("Schlick, IOR {:g}", index->eta);
    return {{
        {"(a) constant 0.1", parse_fresnel_model("constant:0.1"), EnvRange::Hdr},
        {"(b) constant 0.5", parse_fresnel_model("constant:0.5"), EnvRange::Hdr},
        {"(c) " + schlick + ", 8-bit map", {FresnelModel::Schlick}, EnvRange::Ldr},
        {"(d) " + schlick + ", HDR map", {FresnelModel::Schlick}, EnvRange::Hdr},
    }};
}

} // namespace glance
