// The options table (glance/options/options.h): its defaults are the library's, its ranges are the ones
// the library's checks accept, every field the checks name has an option that answers for it,
// and the table's own checks refuse what they say they refuse.
#include <glance/core/error.h>
#include <glance/fresnel/fresnel.h>
#include <glance/options/options.h>
#include <glance/render/render.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <string>

using namespace glance;

namespace {

constexpr unsigned kFronts[] = {front::render, front::compare, front::view, front::python, front::batch};

// A job of the front with one option set, completed and validated as a render would be (on a
// 1x1 film, which every image limit allows); throws the first Error any step raises.
RenderJob checked_job(unsigned fr, std::string_view key, const OptionValue& value, std::string_view blend = {}) {
    RenderJob job = default_job(fr);
    set_option(job, *option("size", fr), std::vector<double>{1, 1});
    if (!blend.empty()) set_option(job, *option("blend", fr), std::string(blend));
    set_option(job, *option(key, fr), value);
    complete_job(job);
    (void)ValidSettings(job.settings);
    return job;
}

// The value one float step beyond v, away from the range (the smallest step the check can see).
double beyond(double v, bool above) {
    const float f = float(v);
    float out = std::nextafter(f, above ? INFINITY : -INFINITY);
    if (above ? double(out) <= v : double(out) >= v) out = std::nextafter(out, above ? INFINITY : -INFINITY);
    return double(out);
}
// The float nearest v inside the range.
double at(double v, bool max) {
    float f = float(v);
    if (max && double(f) > v) f = std::nextafter(f, -INFINITY);
    if (!max && double(f) < v) f = std::nextafter(f, INFINITY);
    return double(f);
}

} // namespace

TEST(OptionsTable, EachKeyOncePerFrontEnd) {
    for (const unsigned fr : kFronts) {
        std::set<std::string_view> keys;
        for (const OptionInfo& o : render_options()) {
            if (!(o.fronts & fr)) continue;
            EXPECT_TRUE(keys.insert(o.key).second) << o.key << " twice in front " << fr;
        }
        EXPECT_GT(keys.size(), 15u) << fr;
    }
    // What each front end takes: the program's commands their own outputs, Python none.
    EXPECT_NE(option("output", front::render), nullptr);
    EXPECT_EQ(option("output", front::python), nullptr);
    EXPECT_EQ(option("blend", front::compare), nullptr); // compare's models are its panels
    EXPECT_EQ(option("quiet", front::python), nullptr);
    EXPECT_NE(option("backend", front::python), nullptr);
}

TEST(OptionsTable, DefaultsAreTheLibrarysOwn) {
    const RenderJob job = default_job(front::render);
    const RenderSettings s = job.settings, library{};
    EXPECT_EQ(s.film.width, library.film.width);
    EXPECT_EQ(s.film.height, library.film.height);
    EXPECT_EQ(s.film.spp, library.film.spp);
    EXPECT_EQ(s.film.background.kind, library.film.background.kind);
    EXPECT_EQ(s.film.limits.max_side, library.film.limits.max_side);
    EXPECT_EQ(s.film.limits.max_pixels, library.film.limits.max_pixels);
    EXPECT_EQ(s.camera.fov_deg, library.camera.fov_deg);
    EXPECT_EQ(s.camera.up, library.camera.up);
    EXPECT_EQ(s.look.material.diffuse, library.look.material.diffuse);
    EXPECT_EQ(s.look.material.specular, library.look.material.specular);
    EXPECT_EQ(s.look.material.shininess, library.look.material.shininess);
    EXPECT_EQ(s.look.material.surface, library.look.material.surface);
    EXPECT_EQ(s.look.fresnel, library.look.fresnel);
    EXPECT_EQ(s.runtime.threads, library.runtime.threads);
    EXPECT_EQ(job.write.exposure, WriteOptions{}.exposure);
    EXPECT_EQ(job.write.tone_map, WriteOptions{}.tone_map);
    EXPECT_EQ(job.read.max_file_bytes, ReadLimits{}.max_file_bytes);
    EXPECT_TRUE(job.given.empty()) << "defaults are not the user's choices";
    // compare's own defaults.
    const RenderJob compare = default_job(front::compare);
    EXPECT_EQ(compare.settings.film.width, 400);
    EXPECT_EQ(compare.output, "compare.png");
}

// Every row that states a range states the library's: its ends are accepted and one float step
// past them is refused, by an error that names a field the same row answers for.
TEST(OptionsTable, EveryStatedRangeIsTheOneTheChecksAccept) {
    int ranges = 0;
    for (const OptionInfo& o : render_options()) {
        if (!(o.fronts & front::render)) continue;
        if (o.type != OptionType::Number && o.type != OptionType::Vec3 && o.type != OptionType::Int) continue;
        if (!std::isfinite(o.min) && !std::isfinite(o.max)) continue;
        ++ranges;
        const std::string_view blend = o.key == "polarizer" ? "exact" : "";
        const auto value = [&](double v) -> OptionValue {
            if (o.type == OptionType::Vec3) return std::vector<double>{v, v, v};
            return v;
        };
        for (const bool max : {false, true}) {
            const double end = max ? o.max : o.min;
            if (!std::isfinite(end)) continue;
            const double inside = o.type == OptionType::Int ? end : at(end, max);
            EXPECT_NO_THROW(checked_job(front::render, o.key, value(inside), blend)) << o.key << " = " << inside;
            const double outside = o.type == OptionType::Int ? end + (max ? 1 : -1) : beyond(end, max);
            try {
                checked_job(front::render, o.key, value(outside), blend);
                ADD_FAILURE() << o.key << " = " << outside << " was accepted";
            } catch (const Error& e) {
                const OptionInfo* answers = option_for_field(e.field(), front::render);
                ASSERT_NE(answers, nullptr) << o.key << ": " << e.what();
                EXPECT_EQ(answers->key, o.key) << e.what();
            }
        }
    }
    EXPECT_GE(ranges, 12); // spp fov ior f0 diffuse specular shininess polarizer exposure threads max_*
}

// Every field the checks of a render name is answered for by an option, in every front end
// that takes the setting: an error reads as the user's own option.
TEST(OptionsTable, EveryFieldTheChecksNameHasAnOption) {
    for (const char* field : {"size", "spp", "background", "camera position", "look-at", "up", "fov", "diffuse", "specular",
                              "shininess", "ior", "f0", "material", "conductor eta", "conductor k", "threads", "exposure",
                              "tone map", "env rotation", "polarizer", "aov", "fresnel", "camera", "backend"}) {
        EXPECT_NE(option_for_field(field, front::render), nullptr) << field;
    }
    for (const char* field : {"size", "spp", "camera position", "look-at", "fresnel", "ior", "material", "polarizer"})
        EXPECT_NE(option_for_field(field, front::python), nullptr) << field;
}

TEST(OptionsTable, TheTableRefusesWhatItsTypesRefuse) {
    RenderJob job = default_job(front::python);
    const auto refused = [&](std::string_view key, const OptionValue& v, std::string_view says) {
        try {
            set_option(job, *option(key, front::python), v);
            ADD_FAILURE() << key << " accepted";
        } catch (const Error& e) {
            EXPECT_EQ(e.field(), key);
            EXPECT_NE(std::string(e.problem()).find(says), std::string::npos) << e.what();
        }
    };
    refused("spp", 0.0, "must be between 1 and 4096");
    refused("spp", 2.5, "not a whole number");
    refused("spp", std::numeric_limits<double>::quiet_NaN(), "finite");
    refused("size", std::vector<double>{8}, "two whole numbers");
    refused("size", std::vector<double>{0, 8}, "must be between 1");
    refused("camera_pos", std::vector<double>{1, 2}, "three numbers");
    refused("ior", 1e39, "out of range");
    refused("ior", std::string("abc"), "'abc' is not a number");
    refused("backend", std::string("vulkan"), "not one of cpu, gl");
    refused("shadows", 1.0, "true or false");
    refused("blend", 1.0, "a word");
    EXPECT_TRUE(job.given.empty()) << "a refused value is not recorded as given";
    // Text for a typed option is read as the program reads it.
    set_option(job, *option("size", front::python), std::string("64x48"));
    EXPECT_EQ(job.settings.film.width, 64);
    EXPECT_EQ(job.settings.film.height, 48);
    EXPECT_TRUE(job.was_given("size"));
}

TEST(OptionsTable, OneOfIorF0AndMaterialAndTheirOverrides) {
    RenderJob job = default_job(front::render);
    set_option(job, *option("f0", front::render), 0.04);
    set_option(job, *option("material", front::render), std::string("gold"));
    try {
        complete_job(job);
        ADD_FAILURE();
    } catch (const Error& e) {
        EXPECT_EQ(e.field(), "ior, f0 and material");
        EXPECT_EQ(message_for(e, front::render, [](std::string_view k) { return "--" + std::string(k); }),
                  "--ior, --f0 and --material: give only one of them");
        EXPECT_EQ(message_for(e, front::python, [](std::string_view k) { return std::string(k); }),
                  "ior, f0 and material: give only one of them");
    }
    RenderJob look = default_job(front::render);
    set_option(look, *option("specular", front::render), std::vector<double>{0.1, 0.2, 0.3});
    complete_job(look);
    EXPECT_TRUE(look.settings.look.overrides.specular);
    EXPECT_FALSE(look.settings.look.overrides.diffuse);
    EXPECT_FALSE(look.settings.look.overrides.surface);
}

TEST(OptionsTable, HelpSpellsOtherOptionsAsEachFrontEndDoes) {
    const OptionInfo& f0 = *option("f0", front::render);
    const std::string cli = spell_help(f0.help, [](std::string_view k) { return "--" + std::string(k); });
    const std::string py = spell_help(f0.help, [](std::string_view k) { return std::string(k) + "="; });
    EXPECT_NE(cli.find("instead of --ior"), std::string::npos) << cli;
    EXPECT_NE(py.find("instead of ior="), std::string::npos) << py;
    for (const OptionInfo& o : render_options()) {
        EXPECT_FALSE(o.help.empty()) << o.key;
    }
}
