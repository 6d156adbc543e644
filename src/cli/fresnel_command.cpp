// glance fresnel: reflectance against the angle of incidence, and Schlick's error per material.
#include "commands.h"

#include "glance/error.h"
#include "glance/fresnel.h"
#include "glance/materials.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <variant>

namespace glance::cli {

namespace fr = glance::fresnel;

namespace {

/// A result table, printed as aligned text, CSV (with a header) or JSON.
struct Table {
    std::vector<std::string> columns;
    std::vector<std::vector<std::variant<double, std::string>>> rows;
    std::vector<std::pair<std::string, std::string>> meta; ///< JSON only: key, JSON value

    std::string render(const std::string& format) const {
        const auto cell = [](const std::variant<double, std::string>& v, bool json) {
            if (const double* d = std::get_if<double>(&v)) return json ? json_number(*d) : fmt::format("{:.9g}", *d);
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
                    text.back().push_back(d ? fmt::format("{:.6f}", *d) : std::get<std::string>(r[i]));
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

void emit(const std::optional<std::string>& output, const std::string& text) {
    if (output) write_text_atomic(*output, text);
    else fmt::print("{}", text);
}

std::vector<double> parse_angles(const std::optional<std::string>& angles, const std::optional<std::string>& steps) {
    if (angles && steps) throw Error("--angles and --steps: give one or the other");
    std::vector<double> out;
    if (angles) {
        std::stringstream list(*angles);
        std::string item;
        while (std::getline(list, item, ',')) {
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

struct Surface {
    bool conductor = false;
    int channels = 1;
    double eta[3] = {1.5, 1.5, 1.5};
    double k[3] = {0, 0, 0};
    std::optional<double> f0; ///< given by --f0
};

// A table's float constant as the decimal it was written as (1.333f prints as 1.333, not 1.33299994).
double decimal(float v) { return std::stod(fmt::format("{}", v)); }

double deg_to_cos(double deg) {
    return deg >= 90.0 ? 0.0 : std::cos(deg * std::numbers::pi / 180.0);
}

std::string format_of(const std::string& f) {
    if (f != "table" && f != "csv" && f != "json") throw Error("--format: unknown format '" + f + "' (valid: table, csv, json)");
    return f;
}

int schlick_error_table(const FresnelArgs& a) {
    std::vector<const OpticalMaterial*> list;
    if (!a.material || *a.material == "all") {
        for (const OpticalMaterial& m : optical_materials())
            if (m.name != "vacuum") list.push_back(&m);
    } else {
        std::stringstream names(*a.material);
        std::string name;
        while (std::getline(names, name, ',')) list.push_back(&find_material(name));
    }
    Table t;
    t.columns = {"material", "n", "k", "F0", "max_abs_error", "at_deg", "max_rel_error", "at_deg_rel"};
    t.meta = {{"comparison", "\"Schlick(F0) - exact, unpolarized, light arriving from air\""}};
    for (const OpticalMaterial* m : list) {
        const int channels = m->conductor ? 3 : 1;
        for (int ch = 0; ch < channels; ++ch) {
            const double n = decimal(m->conductor ? m->eta[ch] : m->ior), k = decimal(m->conductor ? m->k[ch] : 0.0f);
            const double f0 = m->conductor ? fr::conductor_f0(n, k) : fr::f0_from_ior(n);
            double worst_abs = 0, at_abs = 0, worst_rel = 0, at_rel = 0;
            for (int i = 0; i <= 9000; ++i) { // 0.01° steps
                const double deg = i / 100.0, c = deg_to_cos(deg);
                const double exact = m->conductor ? fr::conductor(c, n, k) : fr::dielectric(c, n);
                const double err = fr::schlick(f0, c) - exact;
                if (std::abs(err) > std::abs(worst_abs)) worst_abs = err, at_abs = deg;
                if (exact > 0 && std::abs(err / exact) > std::abs(worst_rel)) worst_rel = err / exact, at_rel = deg;
            }
            static const char* band[3] = {" (650 nm)", " (550 nm)", " (450 nm)"};
            t.rows.push_back({std::string(m->name) + (m->conductor ? band[ch] : ""), n, k, f0, worst_abs, at_abs, worst_rel, at_rel});
        }
    }
    emit(a.output, t.render(format_of(a.format)));
    return 0;
}

} // namespace

int do_fresnel(const FresnelArgs& a) {
    if (a.schlick_error) return schlick_error_table(a);
    const std::string format = format_of(a.format);
    const std::string& model = a.model;
    if (model != "exact" && model != "cook-torrance" && model != "schlick" && model != "conductor")
        throw Error("--model: unknown model '" + model.substr(0, 40) + "' (valid: exact, cook-torrance, schlick, conductor)");
    if (int(a.ior.has_value()) + int(a.f0.has_value()) + int(a.material.has_value()) > 1)
        throw Error("--ior, --f0 and --material: give only one of them");
    if (a.f90 && model != "schlick") throw Error("--f90: only with --model schlick");
    if (a.k && model != "conductor") throw Error("--k: only with --model conductor");

    Surface s;
    if (a.ior) {
        const double eta = parse_real(*a.ior, "--ior");
        fr::check_eta(eta, "--ior");
        s.eta[0] = eta;
    }
    if (a.f0) {
        const double f0 = parse_real(*a.f0, "--f0");
        fr::check_f0(f0, "--f0");
        if (model == "conductor") throw Error("--f0: a conductor needs --ior and --k (or --material)");
        s.f0 = f0;
        s.eta[0] = fr::ior_from_f0(f0);
    }
    if (a.k) {
        s.k[0] = parse_real(*a.k, "--k");
        fr::check_k(s.k[0], "--k");
    }
    if (a.material) {
        const OpticalMaterial& m = find_material(*a.material);
        if (m.conductor) {
            if (model == "cook-torrance") throw Error("--model cook-torrance: the closed form is for dielectrics, not " + std::string(m.name));
            s.conductor = true;
            s.channels = 3;
            for (int i = 0; i < 3; ++i) s.eta[i] = decimal(m.eta[i]), s.k[i] = decimal(m.k[i]);
        } else {
            s.eta[0] = decimal(m.ior);
        }
    }
    if (model == "conductor") s.conductor = true;
    const double f90 = a.f90 ? parse_real(*a.f90, "--f90") : 1.0;
    fr::check_f90(f90, "--f90");
    const std::vector<double> angles = parse_angles(a.angles, a.steps);

    Table t;
    t.columns = {"angle_deg", "cos_theta"};
    const bool polarized = (model == "exact" || model == "conductor") && s.channels == 1;
    if (s.channels == 3) t.columns.insert(t.columns.end(), {"F_r", "F_g", "F_b"});
    t.columns.push_back("F");
    if (polarized) t.columns.insert(t.columns.end(), {"F_s", "F_p"});
    t.meta = {{"model", json_string(model)}};
    if (a.material) t.meta.push_back({"material", json_string(*a.material)});
    if (s.channels == 1) t.meta.push_back({"ior", json_number(s.eta[0])});

    for (const double deg : angles) {
        const double c = deg_to_cos(deg);
        std::vector<std::variant<double, std::string>> row = {deg, c};
        double f[3] = {0, 0, 0};
        fr::Polarized<double> sp{0, 0};
        for (int ch = 0; ch < s.channels; ++ch) {
            const double eta = s.eta[ch], k = s.k[ch];
            if (s.conductor) {
                if (model == "schlick") f[ch] = fr::schlick(fr::conductor_f0(eta, k), f90, c);
                else sp = fr::conductor_sp(c, eta, k), f[ch] = 0.5 * (sp.s + sp.p);
            } else if (model == "exact") {
                sp = fr::dielectric_sp(c, eta);
                f[ch] = 0.5 * (sp.s + sp.p);
            } else if (model == "cook-torrance") {
                f[ch] = fr::cook_torrance(c, eta);
            } else { // schlick: F0 + (F90 − F0)(1 − c)^5; below eta = 1 in the denser medium
                const double f0 = s.f0.value_or(fr::f0_from_ior(eta));
                f[ch] = a.f90 || s.f0 ? fr::schlick(f0, f90, c) : fr::schlick_dielectric(c, eta);
            }
        }
        if (s.channels == 3) {
            row.insert(row.end(), {f[0], f[1], f[2]});
            row.push_back(0.2126 * f[0] + 0.7152 * f[1] + 0.0722 * f[2]); // Rec. 709 luminance
        } else {
            row.push_back(f[0]);
        }
        if (polarized) row.insert(row.end(), {sp.s, sp.p});
        t.rows.push_back(std::move(row));
    }
    emit(a.output, t.render(format));
    return 0;
}

} // namespace glance::cli
