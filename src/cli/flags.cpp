// The library names the fields of its structs ("ior", "size", "fresnel"); the user knows them as
// flags. This is the one table from one to the other, per command.
#include "commands.h"

#include "glance/fresnel.h"

#include <fmt/core.h>

#include <array>
#include <string_view>

namespace glance::cli {

namespace {

struct FieldFlag {
    std::string_view field, flag;
};

// render and compare: the fields of RenderSettings and of what loads the map and writes the image.
constexpr std::array kRenderFlags = {
    FieldFlag{"size", "--size"},
    FieldFlag{"spp", "--spp"},
    FieldFlag{"background", "--background"},
    FieldFlag{"camera position", "--camera-pos"},
    FieldFlag{"look-at", "--look-at"},
    FieldFlag{"up", "--up"},
    FieldFlag{"fov", "--fov"},
    FieldFlag{"diffuse", "--diffuse"},
    FieldFlag{"specular", "--specular"},
    FieldFlag{"shininess", "--shininess"},
    FieldFlag{"ior", "--ior"},
    FieldFlag{"f0", "--f0"},
    FieldFlag{"material", "--material"},
    FieldFlag{"conductor eta", "--material"},
    FieldFlag{"conductor k", "--material"},
    FieldFlag{"threads", "--threads"},
    FieldFlag{"exposure", "--exposure"},
    FieldFlag{"tone map", "--tonemap"},
    FieldFlag{"env rotation", "--env-rotate"},
    FieldFlag{"polarizer", "--polarizer"},
    FieldFlag{"aov", "--aov"},
};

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

std::string eta_range() { return fmt::format("[{:g}, {:g}]", fresnel::kMinEta, fresnel::kMaxEta); }
std::string f0_range() { return fmt::format("[0, {:.3f}]", fresnel::kMaxF0 - 0.0005); } // rounded down: 0.996
std::string k_range() { return fmt::format("[0, {:g}]", fresnel::kMaxK); }

std::string_view flag_for(Command command, std::string_view field) {
    switch (command) {
    case Command::Render:
    case Command::View:
        if (field == "fresnel") return "--blend";
        return lookup(kRenderFlags, field);
    case Command::Compare:
        if (field == "fresnel") return "--panels";
        return lookup(kRenderFlags, field);
    case Command::Fresnel: return lookup(kFresnelFlags, field);
    case Command::Plot: return lookup(kPlotFlags, field);
    case Command::Info: return {};
    }
    return {};
}

std::string message_for(Command command, const Error& e) {
    const std::string_view flag = flag_for(command, e.field());
    return flag.empty() ? e.what() : std::string(flag) + ": " + e.problem();
}

} // namespace glance::cli
