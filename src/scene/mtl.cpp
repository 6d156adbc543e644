// Wavefront material libraries (.mtl), as the Advanced Visualizer manual's "Material Library File"
// (Appendix B1) defines them, read as the OBJ parser reads OBJ: line by line, every number
// through std::from_chars, so a value parses completely, is finite and lies in its range, or the
// file is refused as "<file>:<line>: <problem>".
//
// Read: newmtl, Kd and Ks ("r [g b]"; g and b default to r), Ns, Ni, d ("[-halo] factor"), Tr
// (d = 1 − Tr; d wins when both are given, in either order) and map_Kd ("[-options] file").
// map_Kd's options are parsed with their arities, so that the file name is what follows them
// (the rest of the line, so a name may hold spaces): -clamp on|off is kept (clamp to edge); -o,
// -s, -t (1 to 3 numbers), -mm (2), -bm, -boost, -texres (1), -blendu, -blendv, -cc, -imfchan
// (1 word) are accepted and ignored. Everything else (Ka, Ke, Tf, illum, sharpness, the other
// map_ statements, bump, disp, decal, refl) is skipped unparsed, and the files it names are
// never opened.
#include "scene/mtl.h"

#include "glance/core/error.h"
#include "glance/fresnel/fresnel.h"
#include "scene/quote.h"

#include <charconv>
#include <initializer_list>
#include <cmath>
#include <string>
#include <system_error>

namespace glance::detail {

namespace {

bool is_blank(char c) { return c == ' ' || c == '\t'; }

std::string_view trim(std::string_view s) {
    while (!s.empty() && is_blank(s.front())) s.remove_prefix(1);
    while (!s.empty() && is_blank(s.back())) s.remove_suffix(1);
    return s;
}

/// One line of the file, read token by token.
class Line {
  public:
    Line(std::string_view text, const std::string& file, std::size_t number)
        : rest_(text), file_(file), number_(number) {}

    [[noreturn]] void fail(const std::string& problem) const {
        throw Error(file_ + ":" + std::to_string(number_) + ": " + problem);
    }

    /// The next blank-separated token, or empty at the end of the line (or at a '#' comment).
    std::string_view token() {
        rest_ = trim(rest_);
        if (rest_.empty() || rest_.front() == '#') return {};
        std::size_t n = 0;
        while (n < rest_.size() && !is_blank(rest_[n])) ++n;
        const std::string_view t = rest_.substr(0, n);
        rest_.remove_prefix(n);
        return t;
    }
    std::string_view peek() const {
        Line copy = *this;
        return copy.token();
    }
    /// The rest of the line without its surrounding blanks (a name, which may hold blanks).
    std::string_view rest() const { return trim(rest_); }
    bool done() const { return peek().empty(); }

    /// A complete, finite float; a leading '+' is allowed; an underflow is 0, as in obj_parser.cpp.
    float number(const char* statement) {
        const std::string_view t = token();
        if (t.empty()) fail(std::string(statement) + " needs a value here");
        last_ = t;
        return parse(t);
    }
    float parse(std::string_view t) const {
        const char* b = t.data();
        const char* e = t.data() + t.size();
        if (*b == '+' && b + 1 < e && b[1] != '-' && b[1] != '+') ++b;
        float f = 0.0f;
        const auto r = std::from_chars(b, e, f);
        if (r.ptr != e || (r.ec != std::errc() && r.ec != std::errc::result_out_of_range))
            fail(quote(t) + " is not a number");
        if (r.ec == std::errc::result_out_of_range) {
            double d = 0.0;
            const auto rd = std::from_chars(b, e, d);
            if (rd.ec != std::errc() || !(std::fabs(d) < 1.0)) fail(quote(t) + " is out of range for a float");
            f = float(d);
        }
        if (!std::isfinite(f)) fail(quote(t) + " is not a finite number");
        return f;
    }
    /// A number that must lie in [lo, hi] (range: how the message writes it).
    float number_in(const char* statement, double lo, double hi, const char* range) {
        const float v = number(statement);
        if (!(v >= lo && v <= hi)) fail(std::string(statement) + " " + quote(last_) + " is outside " + range);
        return v;
    }
    void end(const char* statement, const char* form) {
        if (!done()) fail(std::string(statement) + " has more values than " + form + ": " + quote(peek()));
    }

  private:
    std::string_view rest_;
    std::string_view last_;
    const std::string& file_;
    std::size_t number_;
};

/// Kd or Ks: "r [g b]", each in [0, 1].
glm::vec3 colour(Line& line, const char* statement) {
    const std::string_view first = line.peek();
    if (first == "spectral" || first == "xyz")
        line.fail(std::string(statement) + " " + std::string(first) + " is not supported (only r g b)");
    glm::vec3 c;
    for (int i = 0; i < 3; ++i) {
        if (i > 0 && line.done()) {
            if (i == 2) line.fail(std::string(statement) + " needs r, or r g b, but has 2 values");
            c.y = c.z = c.x; // "Kd r": g and b default to r (B1, "Kd r g b")
            break;
        }
        c[i] = line.number_in(statement, 0.0, 1.0, "[0, 1]");
    }
    line.end(statement, "r g b");
    return c;
}

/// The options of map_Kd before its file name (B1, "map_Kd -options args filename").
void texture_options(Line& line, MtlMaterial& m) {
    for (std::string_view opt = line.peek(); !opt.empty() && opt.front() == '-'; opt = line.peek()) {
        line.token();
        const auto word = [&](std::initializer_list<std::string_view> allowed, const char* choices) {
            const std::string_view w = line.token();
            for (const std::string_view a : allowed)
                if (w == a) return w;
            line.fail("map_Kd " + std::string(opt) + " needs " + choices + ", not " + quote(w));
        };
        if (opt == "-clamp") {
            m.map_kd_clamp = word({"on", "off"}, "on or off") == "on";
        } else if (opt == "-blendu" || opt == "-blendv" || opt == "-cc") {
            word({"on", "off"}, "on or off");
        } else if (opt == "-imfchan") {
            word({"r", "g", "b", "m", "l", "z"}, "r, g, b, m, l or z");
        } else if (opt == "-bm" || opt == "-boost" || opt == "-texres") {
            line.number("map_Kd option");
        } else if (opt == "-mm") {
            line.number("map_Kd -mm");
            line.number("map_Kd -mm");
        } else if (opt == "-o" || opt == "-s" || opt == "-t") {
            line.number("map_Kd option"); // u, then v and w where they parse as numbers
            for (int k = 0; k < 2; ++k) {
                const std::string_view t = line.peek();
                float dummy = 0.0f;
                const char* b = t.data() + (!t.empty() && t.front() == '+' ? 1 : 0);
                const auto r = std::from_chars(b, t.data() + t.size(), dummy);
                if (t.empty() || r.ptr != t.data() + t.size() || r.ec != std::errc()) break;
                line.number("map_Kd option");
            }
        } else {
            line.fail("map_Kd option " + quote(opt) + " is not one of -blendu -blendv -bm -boost -cc -clamp -imfchan "
                                                      "-mm -o -s -t -texres");
        }
    }
}

} // namespace

void MtlLibrary::parse(std::string_view text, const std::string& name) {
    if (text.size() >= 3 && text.compare(0, 3, "\xEF\xBB\xBF") == 0) text.remove_prefix(3); // UTF-8 BOM
    MtlMaterial scratch;                                                                      // before any newmtl, or a repeated name
    MtlMaterial* m = &scratch;
    bool has_d = false;
    std::size_t number = 1;
    for (std::size_t pos = 0; pos < text.size(); ++number) {
        std::size_t eol = pos;
        while (eol < text.size() && text[eol] != '\n' && text[eol] != '\r') ++eol;
        Line line(text.substr(pos, eol - pos), name, number);
        pos = eol + (eol + 1 < text.size() && text[eol] == '\r' && text[eol + 1] == '\n' ? 2 : 1);

        const std::string_view keyword = line.token();
        if (keyword == "newmtl") {
            const std::string_view n = line.rest();
            if (n.empty()) line.fail("newmtl without a name");
            has_d = false;
            const std::string key(n);
            if (by_name_.count(key)) {
                scratch = MtlMaterial{};
                m = &scratch;
                continue;
            }
            if (materials_.size() == kMaxMaterials)
                line.fail("more than " + std::to_string(kMaxMaterials) + " materials in the model's libraries");
            by_name_.emplace(key, materials_.size());
            MtlMaterial& fresh = materials_.emplace_back();
            fresh.material.name = key;
            fresh.file = name;
            m = &fresh;
        } else if (keyword == "Kd") {
            m->material.base_colour = colour(line, "Kd");
        } else if (keyword == "Ks") {
            m->material.specular = colour(line, "Ks");
        } else if (keyword == "Ns") {
            m->material.shininess = line.number_in("Ns", 0.0, 1e6, "[0, 1e6]");
            line.end("Ns", "one exponent");
        } else if (keyword == "Ni") {
            m->material.ior = line.number_in("Ni", fresnel::kMinEta, fresnel::kMaxEta, "[0.001, 1000]");
            line.end("Ni", "one index of refraction");
        } else if (keyword == "d") {
            if (line.peek() == "-halo") line.token(); // a halo's dissolve: glance takes the factor as it is
            m->material.opacity = line.number_in("d", 0.0, 1.0, "[0, 1]");
            has_d = true;
            line.end("d", "[-halo] factor");
        } else if (keyword == "Tr") {
            const float tr = line.number_in("Tr", 0.0, 1.0, "[0, 1]");
            if (!has_d) m->material.opacity = 1.0f - tr;
            line.end("Tr", "one factor");
        } else if (keyword == "map_Kd") {
            m->map_kd_clamp = false;
            texture_options(line, *m);
            const std::string_view file = line.rest();
            if (file.empty()) line.fail("map_Kd without a file name");
            m->map_kd = std::string(file);
            m->map_kd_line = number;
        }
        // anything else: not used by glance, skipped without parsing
    }
}

const MtlMaterial* MtlLibrary::find(const std::string& name) const {
    const auto it = by_name_.find(name);
    return it == by_name_.end() ? nullptr : &materials_[it->second];
}

} // namespace glance::detail
