// glance compare: the note's four panels, and optional extras, on one labelled sheet.
#include "commands.h"
#include "inputs.h"

#include "glance/render/aov.h"
#include "glance/plot/canvas.h"
#include "glance/core/error.h"
#include "glance/render/note_panels.h"

#include <fmt/core.h>
#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <optional>

namespace glance::cli {

namespace {

struct Panel {
    std::string label;
    FresnelChoice fresnel;
    bool ldr = false;
    Aov aov = Aov::Shaded;
    std::optional<float> polarizer = std::nullopt;
};

// The output variables (glance/render/aov.h) a panel can show, of Schlick's F, by the words --panels takes
// for them (the CLI's own, older than the table's names).
struct AovPanel {
    std::string_view word;
    Aov aov;
};
constexpr AovPanel kAovPanels[] = {{"fresnel-aov", Aov::Fresnel}, {"diff", Aov::SchlickError}};

// The sheet draws F clamped to [0, 1], and |Schlick − exact| times this in false colour.
constexpr float kErrorScale = 10.0f;

// How the sheet draws an output variable, for a label: "F as an image", "|Schlick - exact| x 10"; with
// the Fresnel model where the variable's own label does not name it: "F (Schlick) as an image".
std::string drawn(Aov aov, std::string_view model = {}) {
    const std::string_view label = aov_info(aov).label;
    const std::string of = !model.empty() && label.find(model) == std::string_view::npos ? fmt::format(" ({})", model) : "";
    const std::string how = aov == Aov::SchlickError ? fmt::format(" x {:g}", kErrorScale) : " as an image";
    return fmt::format("{}{}{}", label, of, how);
}

// Viridis (van der Walt & Smith, matplotlib 2015), five stops: a perceptually even false colour.
glm::vec3 false_colour(float t) {
    constexpr glm::vec3 stops[5] = {{0.267f, 0.005f, 0.329f}, {0.229f, 0.322f, 0.546f}, {0.128f, 0.567f, 0.551f},
                                    {0.369f, 0.789f, 0.383f}, {0.993f, 0.906f, 0.144f}};
    t = (t > 0.0f ? std::min(t, 1.0f) : 0.0f) * 4.0f; // NaN to 0 before the index conversion
    const int i = std::min(int(t), 3);
    return glm::mix(stops[i], stops[i + 1], t - float(i));
}

const AovPanel* aov_panel(std::string_view word) {
    for (const AovPanel& a : kAovPanels)
        if (a.word == word) return &a;
    return nullptr;
}

// The note's four panels (glance/render/note_panels.h), then the extras: any Fresnel model of the registry, an
// output variable of Schlick's F (kAovPanels) or a polarizer.
std::vector<Panel> panels_for(const std::string& extra, const Material& m, bool extra_only) {
    const FresnelChoice schlick{FresnelModel::Schlick};
    std::vector<Panel> p;
    if (!extra_only)
        for (const NotePanel& n : note_panels(m)) p.push_back({n.label, n.fresnel, n.range == EnvRange::Ldr});
    for (const std::string& name : split_model_list(extra)) {
        if (const AovPanel* a = aov_panel(name)) p.push_back({drawn(a->aov, model_info(schlick.model).label), schlick, false, a->aov});
        else if (name.starts_with("polarizer:")) {
            const float deg = parse_number(name.substr(10), "--panels " + name);
            p.push_back({fmt::format("polarizer {:g} deg, exact, HDR", deg), {FresnelModel::Exact}, false, Aov::Shaded, deg});
        } else {
            const FresnelChoice c = parse_fresnel_model(name);
            const std::string param = c.given ? " " + to_string(c).substr(model_info(c.model).name.size() + 1) : "";
            p.push_back({std::string(model_info(c.model).label) + param + ", HDR", c});
        }
    }
    return p;
}

} // namespace

std::string aov_panels_help() {
    std::string help;
    for (const AovPanel& a : kAovPanels) help += fmt::format("{} ({}), ", a.word, drawn(a.aov));
    return help;
}

int do_compare(const RenderJob& job, const std::string& extra, bool panels_only) {
    if (format_from_path(job.output) != ImageFormat::Png) throw Error(job.output + ": the comparison sheet is written as .png");
    const std::vector<Panel> panels = panels_for(extra, job.settings.look.material, panels_only);
    if (panels.empty()) throw Error("--panels-only: give the panels with --panels");
    std::vector<ValidSettings> settings;
    for (const Panel& p : panels) { // each panel's settings checked once, before any file is read
        RenderSettings s = job.settings;
        s.look.fresnel = p.fresnel;
        s.look.aov = p.aov;
        if (p.polarizer) s.look.polarizer_deg = p.polarizer;
        settings.emplace_back(std::move(s));
    }
    check_writable(job.output);
    check_not_an_input(job.output, {job.model, job.env});
    const Inputs in(job, EnvRange::Hdr, true);
    const Scene& scene = *in.scene;
    check_not_a_model_file(job.output, scene);
    const Environment& hdr = *in.env;
    const SceneAccel& accel = *in.accel;
    const Environment ldr = hdr.to_ldr();
    report_loading(job, scene, hdr);

    std::string camera_warning;
    for (ValidSettings& panel : settings) camera_warning = place_camera(panel, job, scene); // a file camera may set the panels' height
    if (!camera_warning.empty()) warn(job.quiet, job.model + ": " + camera_warning);
    const int pw = settings.front().get().film.width, ph = settings.front().get().film.height, label_h = std::max(20, ph / 16);
    const int n = int(panels.size()), cols = n <= 4 ? std::min(n, 2) : 3, rows = (n + cols - 1) / cols;
    const std::int64_t sheet_w = std::int64_t(cols) * pw, sheet_h = std::int64_t(rows) * (ph + label_h);
    if (const std::string problem = image_size_problem(sheet_w, sheet_h, job.settings.film.limits); !problem.empty())
        throw Error("--size (the whole sheet): " + problem);
    Image sheet(cols * pw, rows * (ph + label_h), 3);
    RasterCanvas canvas(sheet);
    Progress progress(!job.quiet);
    const float scale = std::exp2(job.write.exposure);
    for (int i = 0; i < n; ++i) {
        settings[i].set_progress([&progress, i, n](int done, int total) { progress(i * total + done, n * total); });
        const Image img = render(accel, panels[i].ldr ? ldr : hdr, settings[i]);
        const int ox = (i % cols) * pw, oy = (i / cols) * (ph + label_h);
        for (int y = 0; y < ph; ++y)
            for (int x = 0; x < pw; ++x) {
                const float* src = img.at(x, y);
                float* dst = sheet.at(ox + x, oy + y);
                glm::vec3 c;
                if (panels[i].aov == Aov::Fresnel) c = glm::clamp(glm::vec3(src[0], src[1], src[2]), 0.0f, 1.0f);
                else if (panels[i].aov == Aov::SchlickError) c = false_colour(kErrorScale * std::max({src[0], src[1], src[2]}));
                else
                    for (int k = 0; k < 3; ++k) c[k] = linear_to_srgb(tone_map(src[k] * scale, job.write.tone_map));
                dst[0] = c.x;
                dst[1] = c.y;
                dst[2] = c.z;
            }
        canvas.rect({float(ox), float(oy + ph)}, {float(pw), float(label_h)}, glm::vec3(0.08f));
        canvas.text({float(ox) + 8.0f, float(oy + ph) + 0.5f * float(label_h) + 0.3f * float(label_h)}, panels[i].label,
                    0.75f * float(label_h), glm::vec3(1.0f), TextAnchor::Start);
    }
    write_display_png(job.output, sheet);
    return 0;
}

} // namespace glance::cli
