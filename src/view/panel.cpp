// The panel of panel.h: the frame time, the samples, the last message, and a widget for every
// look parameter (docs/VIEWER.md, "The panel"). A widget edits the state's settings in place; the
// frame's edits are committed together at the end (a refused one is reported and undone).
#include "view/panel.h"

#include "glance/render/aov.h"
#include "glance/core/error.h"
#include "glance/fresnel/fresnel.h"
#include "glance/fresnel/materials.h"
#include "glance/render/note_panels.h"
#include "glance/options/options.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>

namespace glance::view {

namespace {
// A widget's range: the options table's (glance/options/options.h), as floats inside it, so that no value
// the panel offers is one the checks refuse. Widgets clamp what is typed into them too.
struct Range {
    float lo, hi;
};
Range range_of(std::string_view key) {
    const OptionInfo& o = *option(key, front::view);
    float lo = float(o.min), hi = float(o.max);
    if (double(lo) < o.min) lo = std::nextafter(lo, INFINITY); // the float nearest the bound, inside it
    if (double(hi) > o.max) hi = std::nextafter(hi, -INFINITY);
    return {lo, hi};
}
constexpr ImGuiSliderFlags kClamp = ImGuiSliderFlags_AlwaysClamp;

// A combo box of a table's rows (the AOVs, the tone maps, the background kinds), by their labels.
bool combo(const char* name, int& index, std::size_t count, std::string_view (*label)(std::size_t)) {
    bool changed = false;
    if (ImGui::BeginCombo(name, std::string(label(std::size_t(index))).c_str())) {
        for (std::size_t i = 0; i < count; ++i)
            if (ImGui::Selectable(std::string(label(i)).c_str(), int(i) == index)) index = int(i), changed = true;
        ImGui::EndCombo();
    }
    return changed;
}
} // namespace

bool draw_panel(ViewState& state, const PanelStatus& status) {
    if (!state.show_panel) return false;
    RenderSettings& settings = state.settings();
    WriteOptions& output = state.output();
    PanelFields& fields = state.fields();
    const Messages& message = state.messages;
    bool screenshot = false;
    ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowBgAlpha(0.85f);
    ImGui::Begin("glance", nullptr, ImGuiWindowFlags_AlwaysAutoResize);
    ImGui::PushItemWidth(ImGui::GetFontSize() * 11.0f);
    ImGui::Text("%.2f ms/frame (%.1f fps), %d/%d samples", status.frame_ms, status.frame_ms > 0.0 ? 1000.0 / status.frame_ms : 0.0,
                status.passes, settings.film.spp);
    ImGui::TextDisabled("%dx%d pixels", settings.film.width, settings.film.height);
    if (!message.text.empty()) { // wrapped, so that a long path does not widen the panel
        ImGui::PushTextWrapPos(ImGui::GetFontSize() * 24.0f);
        ImGui::TextColored(message.is_error ? ImVec4(1.0f, 0.45f, 0.4f, 1.0f) : ImVec4(0.6f, 0.9f, 0.6f, 1.0f), "%s",
                           message.text.c_str());
        ImGui::PopTextWrapPos();
    }

    bool look = false, env = false, map = false;
    Look& l = settings.look;
    Material& m = l.material;
    // The note's panels.
    const auto panels = note_panels(m);
    for (int i = 0; i < 4; ++i) {
        if (i > 0) ImGui::SameLine();
        if (ImGui::Button(panels[std::size_t(i)].label.substr(0, 3).c_str())) state.set_panel(i);
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s (key %d)", panels[std::size_t(i)].label.c_str(), i + 1);
    }

    if (ImGui::CollapsingHeader("Blend", ImGuiTreeNodeFlags_DefaultOpen)) {
        const ModelInfo& info = model_info(l.fresnel.model);
        if (ImGui::BeginCombo("Fresnel", std::string(info.label).c_str())) {
            for (const ModelInfo& mi : fresnel_models()) {
                if (!applies_to(mi.id, m.conductor() != nullptr)) continue;
                if (ImGui::Selectable(std::string(mi.label).c_str(), mi.id == l.fresnel.model)) {
                    l.fresnel = FresnelChoice{mi.id};
                    if (!mi.polarized) l.polarizer_deg.reset(); // the filter needs s and p
                    if (mi.parameter.required) l.fresnel = {mi.id, 1, {0.5, 0.5, 0.5}};
                    look = true;
                }
                if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", std::string(mi.summary).c_str());
            }
            ImGui::EndCombo();
        }
        const ModelInfo& now = model_info(l.fresnel.model);
        if (now.has_parameter()) {
            bool given = l.fresnel.given > 0;
            if (!now.parameter.required && ImGui::Checkbox(("set " + std::string(now.parameter.name)).c_str(), &given)) {
                l.fresnel.given = given ? 1 : 0;
                l.fresnel.values.fill(std::clamp(1.0, now.parameter.lo, now.parameter.hi));
                look = true;
            }
            if (l.fresnel.given > 0) {
                float v = float(l.fresnel.values[0]);
                const float lo = float(now.parameter.lo), hi = float(std::min(now.parameter.hi, 10.0));
                if (ImGui::SliderFloat(std::string(now.parameter.name).c_str(), &v, lo, hi)) {
                    l.fresnel.given = 1;
                    l.fresnel.values.fill(double(v));
                    look = true;
                }
            }
        }
        int aov = int(l.aov);
        if (combo("output", aov, kAovs.size(), [](std::size_t i) { return kAovs[i].label; })) {
            l.aov = Aov(aov);
            look = true;
        }
        // The note's polarizing filter (docs/FRESNEL.md): exact Fresnel's s and p parts.
        bool filter = l.polarizer_deg.has_value();
        if (ImGui::Checkbox("polarizing filter", &filter)) {
            if (filter) {
                l.polarizer_deg = 0.0f;
                if (!model_info(l.fresnel.model).polarized) l.fresnel = FresnelChoice{FresnelModel::Exact};
            } else {
                l.polarizer_deg.reset();
            }
            look = true;
        }
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("An ideal linear polarizer in front of the lens (switches to exact Fresnel)");
        if (l.polarizer_deg) {
            float deg = *l.polarizer_deg;
            // The filter's whole turn is 180 degrees: [-90, 90] of the table's range covers it.
            if (ImGui::SliderFloat("filter angle", &deg, -90.0f, 90.0f, "%.0f deg", kClamp)) {
                l.polarizer_deg = deg;
                look = true;
            }
        }
    }

    if (ImGui::CollapsingHeader("Surface")) {
        const char* modes[] = {"IOR", "F0", "named material"};
        // The modes are the surface's kinds, in SurfaceIndex's order; a dielectric keeps its
        // reflectance from one mode to the other (the same surface), a metal gives way to glass.
        if (ImGui::Combo("index from", &fields.surface_mode, modes, 3)) {
            const auto* index = std::get_if<DielectricIndex>(&m.surface);
            const auto* f0 = std::get_if<DielectricF0>(&m.surface);
            const float eta = index ? index->eta : f0 ? fresnel::ior_from_f0(f0->f0) : 1.5f;
            if (fields.surface_mode == 0) m.surface = DielectricIndex{eta};
            if (fields.surface_mode == 1) m.surface = DielectricF0{f0 ? f0->f0 : fresnel::f0_from_ior(eta)};
            if (fields.surface_mode == 2) apply_named_material(m, optical_materials()[std::size_t(fields.material_index)].name);
            look = true;
        }
        if (auto* index = std::get_if<DielectricIndex>(&m.surface); index && fields.surface_mode == 0) {
            const Range r = range_of("ior");
            look |= ImGui::DragFloat("IOR (eta)", &index->eta, 0.005f, r.lo, r.hi, "%.3f", ImGuiSliderFlags_Logarithmic | kClamp);
        }
        if (auto* f0 = std::get_if<DielectricF0>(&m.surface); f0 && fields.surface_mode == 1) {
            const Range r = range_of("f0");
            look |= ImGui::SliderFloat("F0", &f0->f0, r.lo, r.hi, "%.4f", kClamp);
        }
        if (fields.surface_mode == 2) {
            const auto all = optical_materials();
            if (ImGui::BeginCombo("material", std::string(all[std::size_t(fields.material_index)].name).c_str())) {
                for (std::size_t i = 0; i < all.size(); ++i)
                    if (ImGui::Selectable(std::string(all[i].name).c_str(), int(i) == fields.material_index)) {
                        fields.material_index = int(i);
                        apply_named_material(m, all[i].name);
                        if (!applies_to(l.fresnel.model, m.conductor() != nullptr)) l.fresnel = FresnelChoice{FresnelModel::Schlick};
                        look = true;
                    }
                ImGui::EndCombo();
            }
        }
        look |= ImGui::ColorEdit3("kd (diffuse)", &m.diffuse.x);
        look |= ImGui::ColorEdit3("ks (specular)", &m.specular.x);
        const Range shininess = range_of("shininess");
        look |= ImGui::SliderFloat("shininess", &m.shininess, shininess.lo, shininess.hi, "%.1f", ImGuiSliderFlags_Logarithmic | kClamp);
    }

    if (ImGui::CollapsingHeader("Environment and image")) {
        int range = int(state.range());
        if (ImGui::RadioButton("HDR map", &range, 0)) map = true;
        ImGui::SameLine();
        if (ImGui::RadioButton("8-bit map (image c)", &range, 1)) map = true;
        state.range() = EnvRange(range);
        env |= ImGui::SliderFloat("rotation", &state.rotate(), -180.0f, 180.0f, "%.1f deg"); // a whole turn (any angle is taken)
        const Range exposure = range_of("exposure");
        ImGui::SliderFloat("exposure", &output.exposure, exposure.lo, exposure.hi, "%.2f stops", kClamp);
        int tone = int(output.tone_map);
        if (combo("tone map", tone, tone_maps().size(), [](std::size_t i) { return tone_maps()[i].name; }))
            output.tone_map = ToneMap(tone);
        if (combo("background", fields.background_mode, kBackgroundKinds.size(), [](std::size_t i) { return kBackgroundKinds[i].label; })) {
            settings.film.background.kind = Background::Kind(fields.background_mode);
            look = true;
        }
        if (fields.background_mode == 1) look |= ImGui::ColorEdit3("colour", &settings.film.background.colour.x, ImGuiColorEditFlags_Float);
        look |= ImGui::Checkbox("shadows (shadow map)", &l.shadows);
        const Range spp = range_of("spp"), fov = range_of("fov");
        look |= ImGui::SliderInt("samples per pixel", &settings.film.spp, int(spp.lo), int(spp.hi), "%d", ImGuiSliderFlags_Logarithmic | kClamp);
        if (ImGui::SliderFloat("field of view", &settings.camera.fov_deg, fov.lo, fov.hi, "%.1f deg", ImGuiSliderFlags_Logarithmic | kClamp))
            look = true;
    }

    if (ImGui::CollapsingHeader("Camera and files")) {
        const Camera& c = settings.camera;
        ImGui::Text("--camera-pos %g,%g,%g", c.position.x, c.position.y, c.position.z);
        ImGui::Text("--look-at %g,%g,%g", c.look_at.x, c.look_at.y, c.look_at.z);
        ImGui::TextDisabled("%s", status.renderer.c_str());
        ImGui::TextDisabled("model: %s", printable(state.model_name()).c_str());
        ImGui::TextDisabled("map: %s", printable(state.env_name()).c_str());
        if (ImGui::Button("screenshot (S)")) screenshot = true;
        ImGui::TextDisabled("drag: orbit, right/shift-drag: pan, scroll: zoom, F frame, R reset,\n"
                            "1-4 the note's panels, S screenshot, H hide this, Esc quit; drop files here");
    }
    ImGui::PopItemWidth();
    ImGui::End();
    if (map || env) {
        (void)state.environment_changed(settings, map); // with the look's edits of this frame
    } else if (look) {
        state.look_changed();
    }
    return screenshot;
}

} // namespace glance::view
