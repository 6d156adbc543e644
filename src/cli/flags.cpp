// The library names the fields of its structs ("ior", "size", "fresnel"); the user knows them as
// flags. render, compare and view spell the options table's rows (glance/options/options.h); fresnel and
// plot, the program's own commands, map their few fields here.
#include "commands.h"

#include "glance/fresnel/fresnel.h"

#include <fmt/core.h>

#include <array>
#include <string_view>

namespace glance::cli {

namespace {

struct FieldFlag {
    std::string_view field, flag;
};

// fresnel and plot, commands of the program alone: their fields and flags. (render, compare and
// view spell the options table's keys: glance/options/options.h.)
constexpr std::array kFresnelFlags = {
    FieldFlag{"fresnel", "--model"}, FieldFlag{"ior", "--ior"},           FieldFlag{"f0", "--f0"},
    FieldFlag{"f90", "--f90"},       FieldFlag{"conductor eta", "--ior"}, FieldFlag{"conductor k", "--k"},
    FieldFlag{"k", "--k"},           FieldFlag{"material", "--material"},
};

constexpr std::array kPlotFlags = {FieldFlag{"fresnel", "--models"}, FieldFlag{"ior", "--ior"}, FieldFlag{"material", "--material"}};

template <std::size_t N> std::string_view lookup(const std::array<FieldFlag, N>& table, std::string_view field) {
    for (const FieldFlag& f : table)
        if (f.field == field) return f.flag;
    return {};
}

} // namespace

std::string eta_range() { return range_text(fresnel::kMinEta, fresnel::kMaxEta); }
std::string f0_range() { return f0_range_text(); }
std::string k_range() { return range_text(0.0, fresnel::kMaxK); }

std::string message_for(Command command, const Error& e) {
    switch (command) {
    case Command::Render: return glance::message_for(e, front::render, [](std::string_view key) { return flag_of(key); });
    case Command::View: return glance::message_for(e, front::view, [](std::string_view key) { return flag_of(key); });
    case Command::Compare:
        if (e.field() == "fresnel") return "--panels: " + e.problem(); // compare's models are its panels
        return glance::message_for(e, front::compare, [](std::string_view key) { return flag_of(key); });
    case Command::Fresnel: return spell_error(e, [](std::string_view f) { return std::string(lookup(kFresnelFlags, f)); });
    case Command::Plot: return spell_error(e, [](std::string_view f) { return std::string(lookup(kPlotFlags, f)); });
    case Command::Info: return e.what();
    case Command::Batch: return e.what(); // the job file's errors name their lines and keys (glance/batch/job.h)
    }
    return e.what();
}

} // namespace glance::cli
