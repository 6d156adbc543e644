// glance plot: F against the angle of incidence for several indices and models, with the
// Brewster and critical angles marked, s and p dashed, and Schlick − exact in a second panel.
// One drawing, rendered as SVG (text kept as text) or rasterised to PNG.
#include "commands.h"

#include "glance/plot/canvas.h"
#include "glance/core/error.h"
#include "glance/fresnel/fresnel.h"
#include "glance/fresnel/fresnel_model.h"
#include "glance/fresnel/materials.h"

#include <fmt/core.h>
#include <glm/glm.hpp>

#include <cmath>
#include <functional>
#include <memory>
#include <numbers>

namespace glance::cli {

namespace fr = glance::fresnel;

namespace {

constexpr float kW = 960, kH = 700;
constexpr float kLeft = 70, kRight = 700, kTop1 = 50, kBottom1 = 430, kTop2 = 480, kBottom2 = 640;
const glm::vec3 kInk(0.1f), kGrid(0.86f);

glm::vec3 palette(int i) {
    static const glm::vec3 colours[] = {{0.12f, 0.47f, 0.71f}, {0.84f, 0.15f, 0.16f}, {0.17f, 0.63f, 0.17f},
                                        {0.58f, 0.40f, 0.74f}, {1.0f, 0.50f, 0.05f},  {0.55f, 0.34f, 0.29f}};
    return colours[i % 6];
}

// One interface to plot: a real index, or one channel of a conductor. Its curves come from the
// model registry (glance/fresnel/fresnel_model.h), in double precision.
struct Curve {
    std::string name;
    glm::vec3 colour;
    ChannelInterface<double> surface;
    Curve(std::string n, glm::vec3 c, double eta, double k, bool conductor)
        : name(std::move(n)), colour(c), surface{conductor, false, eta, k, conductor ? fr::conductor_f0(eta, k) : fr::f0_from_ior(eta)} {}
    double eta() const { return surface.eta; }
    bool conductor() const { return surface.conductor; }
};

// A model on a curve at its default parameter (computed once: the F82 tint is a fit).
struct Form {
    FresnelModel model;
    double param;
    Form(FresnelModel m, const Curve& c) : model(m), param(parameter(FresnelChoice{m}, c.surface, 0)) {}
};

double f(const Curve& c, const Form& form, double cos) { return reflectance(form.model, form.param, c.surface, cos); }
double exact(const Curve& c, double cos) { return f(c, Form(FresnelModel::Exact, c), cos); }
double schlick(const Curve& c, double cos) { return f(c, Form(FresnelModel::Schlick, c), cos); } // F90 = its default, 1

struct Frame {
    float x0, x1, y0, y1; // pixels
    double lo, hi;        // value range on y
    glm::vec2 at(double deg, double v) const {
        return {x0 + float(deg / 90.0) * (x1 - x0), y1 - float((v - lo) / (hi - lo)) * (y1 - y0)};
    }
};

void axes(Canvas& cv, const Frame& f, double step, const std::string& ylabel, bool xlabels) {
    for (int d = 0; d <= 90; d += 15) {
        cv.line(f.at(d, f.lo), f.at(d, f.hi), kGrid, 1.0f);
        if (xlabels) cv.text(f.at(d, f.lo) + glm::vec2(0, 18), fmt::format("{}°", d), 13, kInk, TextAnchor::Middle);
    }
    for (double v = f.lo; v <= f.hi + 1e-9; v += step) {
        cv.line(f.at(0, v), f.at(90, v), kGrid, 1.0f);
        cv.text(f.at(0, v) + glm::vec2(-6, 4), fmt::format("{:.2g}", std::abs(v) < 1e-12 ? 0.0 : v), 12, kInk, TextAnchor::End);
    }
    const glm::vec2 box[5] = {f.at(0, f.lo), f.at(90, f.lo), f.at(90, f.hi), f.at(0, f.hi), f.at(0, f.lo)};
    cv.polyline(box, kInk, 1.0f, false);
    cv.text({f.x0, f.y0 - 8}, ylabel, 14, kInk);
}

void draw(Canvas& cv, const std::vector<Curve>& curves, const std::vector<FresnelModel>& models) {
    cv.rect({0, 0}, {kW, kH}, glm::vec3(1.0f));
    cv.text({kLeft, 28}, "Fresnel reflectance against the angle of incidence", 18, kInk);
    const Frame top{kLeft, kRight, kTop1, kBottom1, 0.0, 1.0};

    // Second panel's range: symmetric about zero, to the largest Schlick error shown.
    double worst = 0.01;
    for (const Curve& c : curves)
        for (int i = 0; i <= 900; ++i) {
            const double cs = std::cos(i / 10.0 * std::numbers::pi / 180.0);
            worst = std::max(worst, std::abs(schlick(c, cs) - exact(c, cs)));
        }
    const double lim = std::ceil(worst * 50.0) / 50.0;
    const Frame bottom{kLeft, kRight, kTop2, kBottom2, -lim, lim};
    axes(cv, top, 0.2, "F", false);
    axes(cv, bottom, lim / 2, "Schlick − exact", true);
    cv.text({0.5f * (kLeft + kRight), kBottom2 + 40}, "angle of incidence θ (degrees)", 14, kInk, TextAnchor::Middle);

    const auto sampled = [&](const Frame& f, const std::function<double(double)>& fn) {
        std::vector<glm::vec2> pts;
        for (int i = 0; i <= 180; ++i) { // every half degree
            const double deg = i / 2.0;
            pts.push_back(f.at(deg, fn(i == 180 ? 0.0 : std::cos(deg * std::numbers::pi / 180.0))));
        }
        return pts;
    };
    float legend_y = kTop1 + 10;
    const auto legend = [&](const std::string& text, glm::vec3 colour, float width, bool dashed) {
        cv.line({kRight + 20, legend_y - 4}, {kRight + 50, legend_y - 4}, colour, width, dashed);
        cv.text({kRight + 58, legend_y}, text, 13, kInk);
        legend_y += 20;
    };
    for (std::size_t index = 0; index < curves.size(); ++index) {
        const Curve& c = curves[index];
        const glm::vec3 light = glm::mix(c.colour, glm::vec3(1.0f), 0.45f);
        // Each model at its default parameter, drawn as its registry row's plot role says.
        for (const FresnelModel m : models) {
            const ModelInfo& info = model_info(m);
            if (!applies_to(m, c.conductor())) continue;
            const Form form(m, c);
            switch (info.plot) {
            case PlotRole::Reference:
                cv.polyline(sampled(top, [&](double x) { return reflectance_sp(m, form.param, c.surface, x).s; }), c.colour, 1.0f, true);
                cv.polyline(sampled(top, [&](double x) { return reflectance_sp(m, form.param, c.surface, x).p; }), c.colour, 1.0f, true);
                cv.polyline(sampled(top, [&](double x) { return f(c, form, x); }), c.colour, 2.2f, false);
                legend(c.name + " " + std::string(info.name), c.colour, 2.2f, false);
                legend(c.name + " s and p", c.colour, 1.0f, true);
                break;
            case PlotRole::Coincident:
                cv.polyline(sampled(top, [&](double x) { return f(c, form, x); }), kInk, 0.8f, false);
                legend(c.name + " " + std::string(info.label), kInk, 0.8f, false);
                break;
            case PlotRole::Approximation:
                cv.polyline(sampled(top, [&](double x) { return f(c, form, x); }), light, 2.2f, false);
                legend(c.name + " " + std::string(info.label), light, 2.2f, false);
                break;
            case PlotRole::None: break; // refused by do_plot
            }
        }
        cv.polyline(sampled(bottom, [&](double x) { return schlick(c, x) - exact(c, x); }), c.colour, 1.6f, false);
        if (!c.conductor()) { // Brewster's angle: p vanishes; critical angle: TIR from there on
            const double brewster = std::atan(c.eta()) * 180.0 / std::numbers::pi;
            cv.line(top.at(brewster, 0.0), top.at(brewster, exact(c, std::cos(std::atan(c.eta())))), c.colour, 1.0f, true);
            cv.text(top.at(brewster, 0.03 + 0.045 * double(index)) + glm::vec2(3, 0), fmt::format("θB {:.1f}°", brewster), 11,
                    c.colour);
            if (c.eta() < 1.0) {
                const double critical = std::asin(c.eta()) * 180.0 / std::numbers::pi;
                cv.line(top.at(critical, 0.0), top.at(critical, 1.0), c.colour, 1.4f, false);
                cv.text(top.at(critical, 0.5) + glm::vec2(4, 0), fmt::format("θc {:.1f}°", critical), 11, c.colour);
            }
        }
    }
}

} // namespace

int do_plot(const PlotArgs& a) {
    const std::string ext = lower_extension(a.output);
    if (ext != ".svg" && ext != ".png") throw Error(a.output + ": plots are written as .svg or .png");
    // The models to draw, each at its default parameter (a plot compares forms, not settings).
    std::vector<FresnelModel> models;
    for (const std::string& name : split_model_list(a.models)) {
        const FresnelChoice c = parse_fresnel_model(name);
        if (c.given) throw Error("--models: '" + name.substr(0, 40) + "': the plot draws each model at its default parameter");
        if (model_info(c.model).plot == PlotRole::None)
            throw Error("--models: '" + name.substr(0, 40) + "' is not plotted (constant has no curve; exact covers conductors)");
        if (std::find(models.begin(), models.end(), c.model) == models.end()) models.push_back(c.model);
    }
    if (models.empty()) throw Error("--models: give at least one model (" + model_syntax_list(", ") + ")");
    std::vector<Curve> curves;
    if (!a.iors.empty())
        for (const std::string& s : split_list(a.iors)) {
            const double eta = parse_number(s, "--ior");
            fr::check_eta(eta, "--ior");
            curves.push_back({fmt::format("n = {:g}", eta), palette(int(curves.size())), eta, 0.0, false});
        }
    if (a.materials)
        for (const std::string& name : split_list(*a.materials)) {
            const OpticalMaterial& m = find_material(name);
            if (!m.conductor) {
                curves.push_back({std::string(m.name), palette(int(curves.size())), m.ior, 0.0, false});
                continue;
            }
            static const char* band[3] = {"650 nm", "550 nm", "450 nm"};
            static const glm::vec3 tint[3] = {{0.80f, 0.10f, 0.10f}, {0.10f, 0.60f, 0.15f}, {0.15f, 0.25f, 0.85f}};
            for (int ch = 0; ch < 3; ++ch)
                curves.push_back({fmt::format("{} {}", m.name, band[ch]), tint[ch], m.eta[ch], m.k[ch], true});
        }
    if (curves.empty()) throw Error("--ior, --material: nothing to plot");
    if (curves.size() > 12) throw Error("--ior, --material: at most 12 curves in one plot");
    check_writable(a.output);
    if (ext == ".svg") {
        SvgCanvas svg{int(kW), int(kH)};
        draw(svg, curves, models);
        write_text_atomic(a.output, svg.finish());
    } else {
        Image img(int(kW), int(kH), 3);
        RasterCanvas raster(img);
        draw(raster, curves, models);
        write_display_png(a.output, img);
    }
    return 0;
}

} // namespace glance::cli
