// glance fresnel: reflectance against the angle of incidence, and Schlick's error per material.
#include "commands.h"

#include "glance/core/angles.h"
#include "glance/core/error.h"
#include "glance/fresnel/fresnel.h"
#include "glance/fresnel/fresnel_model.h"
#include "glance/fresnel/materials.h"

#include <fmt/core.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <variant>

namespace glance::cli {

namespace fr = glance::fresnel;
using fresnel_channel = ChannelInterface<double>;

namespace {

/// A result table, printed as aligned text, CSV (with a header) or JSON. A NaN cell is a value
/// that does not apply: "-" in text and CSV, null in JSON.
struct Table {
    std::vector<std::string> columns;
    std::vector<std::vector<std::variant<double, std::string>>> rows;
    std::vector<std::pair<std::string, std::string>> meta; ///< JSON only: key, JSON value

    std::string render(const std::string& format) const {
        const auto cell = [](const std::variant<double, std::string>& v, bool json) {
            if (const double* d = std::get_if<double>(&v))
                return json ? json_number(*d) : std::isnan(*d) ? std::string("-") : fmt::format("{:.9g}", *d);
            return json ? json_string(std::get<std::string>(v)) : std::get<std::string>(v);
        };
        std::string out;
        if (format == "csv") {
            for (std::size_t i = 0; i < columns.size(); ++i) out += (i ? "," : "") + columns[i];
            out += "\n";
            for (const auto& r : rows) {
                for (std::size_t i = 0; i < r.size(); ++i) out += (i ? "," : "") + cell(r[i], false);
                out += "\n";
            }
        } else if (format == "json") {
            out = "{\n";
            for (const auto& [k, v] : meta) out += fmt::format("  \"{}\": {},\n", k, v);
            out += "  \"rows\": [\n";
            for (std::size_t j = 0; j < rows.size(); ++j) {
                out += "    {";
                for (std::size_t i = 0; i < columns.size(); ++i)
                    out += fmt::format("{}\"{}\": {}", i ? ", " : "", columns[i], cell(rows[j][i], true));
                out += j + 1 < rows.size() ? "},\n" : "}\n";
            }
            out += "  ]\n}\n";
        } else { // table
            std::vector<std::size_t> width(columns.size());
            for (std::size_t i = 0; i < columns.size(); ++i) width[i] = columns[i].size();
            std::vector<std::vector<std::string>> text;
            for (const auto& r : rows) {
                text.emplace_back();
                for (std::size_t i = 0; i < r.size(); ++i) {
                    const auto* d = std::get_if<double>(&r[i]);
                    text.back().push_back(d ? (std::isnan(*d) ? std::string("-") : fmt::format("{:.6f}", *d)) : std::get<std::string>(r[i]));
                    width[i] = std::max(width[i], text.back().back().size());
                }
            }
            for (std::size_t i = 0; i < columns.size(); ++i) out += fmt::format("{:>{}}  ", columns[i], width[i]);
            out += "\n";
            for (const auto& r : text) {
                for (std::size_t i = 0; i < r.size(); ++i) out += fmt::format("{:>{}}  ", r[i], width[i]);
                out += "\n";
            }
        }
        return out;
    }
};

// To the file named by -o, or to standard output without -o or with "-o -".
void emit(const std::optional<std::string>& output, const std::string& text) {
    if (output && *output != "-") write_text_atomic(*output, text);
    else fmt::print("{}", text);
}

std::vector<double> parse_angles(const std::optional<std::string>& angles, const std::optional<std::string>& steps) {
    if (angles && steps) throw Error("--angles and --steps: give one or the other");
    std::vector<double> out;
    if (angles) {
        for (const std::string& item : split_list(*angles)) {
            if (item.empty()) continue;
            const double a = parse_real(item, "--angles");
            if (a < 0.0 || a > 90.0) throw Error("--angles: '" + item + "' is outside [0, 90] degrees");
            out.push_back(a);
        }
        if (out.empty() || angles->back() == ',') throw Error("--angles: expected a list of degrees such as 0,30,60");
        return out;
    }
    const int n = steps ? parse_int(*steps, "--steps", 1, 100000) : 18;
    for (int i = 0; i <= n; ++i) out.push_back(90.0 * i / n);
    return out;
}

// A table's float constant as the decimal it was written as (1.333f prints as 1.333, not 1.33299994).
double decimal(float v) { return std::stod(fmt::format("{}", v)); }

double deg_to_cos(double deg) {
    return deg >= 90.0 ? 0.0 : std::cos(radians(deg));
}

std::string format_of(const std::string& f) {
    if (f != "table" && f != "csv" && f != "json") throw Error("--format: unknown format '" + f + "' (valid: table, csv, json)");
    return f;
}

// Schlick's worst error against exact per named material (each metal per channel), and for
// metals the F82 tint fitted to the exact curve (fresnel::f82_tint_fit) with its worst error.
int schlick_error_table(const FresnelArgs& a) {
    std::vector<const OpticalMaterial*> list;
    if (!a.material || *a.material == "all") {
        for (const OpticalMaterial& m : optical_materials())
            if (m.name != "vacuum") list.push_back(&m);
    } else {
        for (const std::string& name : split_list(*a.material)) list.push_back(&find_material(name));
    }
    Table t;
    t.columns = {"material", "n", "k", "F0", "max_abs_error", "at_deg", "max_rel_error", "at_deg_rel", "f82_tint", "f82_max_abs_error",
                 "f82_at_deg"};
    t.meta = {{"comparison", "\"Schlick(F0) - exact and F82-tint(F0, fitted tint) - exact, unpolarized, light arriving from air\""}};
    for (const OpticalMaterial* m : list) {
        const int channels = m->conductor ? 3 : 1;
        for (int ch = 0; ch < channels; ++ch) {
            const double n = decimal(m->conductor ? m->eta[ch] : m->ior), k = decimal(m->conductor ? m->k[ch] : 0.0f);
            const double f0 = m->conductor ? fr::conductor_f0(n, k) : fr::f0_from_ior(n);
            const double tint = m->conductor ? fr::f82_tint_fit(n, k) : 0.0;
            double worst_abs = 0, at_abs = 0, worst_rel = 0, at_rel = 0, worst_f82 = 0, at_f82 = 0;
            for (int i = 0; i <= 9000; ++i) { // 0.01° steps
                const double deg = i / 100.0, c = deg_to_cos(deg);
                const double exact = m->conductor ? fr::conductor(c, n, k) : fr::dielectric(c, n);
                const double err = fr::schlick(f0, c) - exact;
                if (std::abs(err) > std::abs(worst_abs)) worst_abs = err, at_abs = deg;
                if (exact > 0 && std::abs(err / exact) > std::abs(worst_rel)) worst_rel = err / exact, at_rel = deg;
                if (!m->conductor) continue;
                const double f82 = fr::f82_tint(f0, tint, c) - exact;
                if (std::abs(f82) > std::abs(worst_f82)) worst_f82 = f82, at_f82 = deg;
            }
            static const char* band[3] = {" (650 nm)", " (550 nm)", " (450 nm)"};
            std::vector<std::variant<double, std::string>> row = {std::string(m->name) + (m->conductor ? band[ch] : ""),
                                                                  n, k, f0, worst_abs, at_abs, worst_rel, at_rel};
            if (m->conductor) row.insert(row.end(), {tint, worst_f82, at_f82});
            else row.insert(row.end(), 3, std::numeric_limits<double>::quiet_NaN()); // F82-tint is for metals
            t.rows.push_back(std::move(row));
        }
    }
    emit(a.output, t.render(format_of(a.format)));
    return 0;
}

} // namespace

FresnelRequest fresnel_request(const FresnelArgs& a) {
    FresnelRequest r;
    r.model = a.model;
    if (a.ior) r.ior = parse_real(*a.ior, "--ior");
    if (a.f0) r.f0 = parse_real(*a.f0, "--f0");
    if (a.f90) r.f90 = parse_real(*a.f90, "--f90");
    if (a.k) r.k = parse_real(*a.k, "--k");
    r.material = a.material;
    return r;
}

int do_fresnel(const FresnelArgs& a) {
    if (a.schlick_error) return schlick_error_table(a);
    const std::string format = format_of(a.format);
    const FresnelSurface s = fresnel_surface(fresnel_request(a));
    const FresnelChoice& choice = s.choice;
    const ModelInfo& model = model_info(choice.model);
    const std::array<double, 3>& param = s.param;
    const std::vector<double> angles = parse_angles(a.angles, a.steps);

    Table t;
    t.columns = {"angle_deg", "cos_theta"};
    const bool polarized = model.polarized && s.channels == 1;
    if (s.channels == 3) t.columns.insert(t.columns.end(), {"F_r", "F_g", "F_b"});
    t.columns.push_back("F");
    if (polarized) t.columns.insert(t.columns.end(), {"F_s", "F_p"});
    t.meta = {{"model", json_string(to_string(choice))}};
    if (a.material) t.meta.push_back({"material", json_string(*a.material)});
    if (s.channels == 1) t.meta.push_back({"ior", json_number(s.channel[0].eta)});

    for (const double deg : angles) {
        const double c = deg_to_cos(deg);
        std::vector<std::variant<double, std::string>> row = {deg, c};
        double f[3] = {0, 0, 0};
        for (int ch = 0; ch < s.channels; ++ch) f[ch] = reflectance(choice.model, param[ch], s.channel[ch], c);
        if (s.channels == 3) {
            row.insert(row.end(), {f[0], f[1], f[2]});
            row.push_back(0.2126 * f[0] + 0.7152 * f[1] + 0.0722 * f[2]); // Rec. 709 luminance
        } else {
            row.push_back(f[0]);
        }
        if (polarized) {
            const fr::Polarized<double> sp = reflectance_sp(choice.model, param[0], s.channel[0], c);
            row.insert(row.end(), {sp.s, sp.p});
        }
        t.rows.push_back(std::move(row));
    }
    emit(a.output, t.render(format));
    return 0;
}

} // namespace glance::cli
