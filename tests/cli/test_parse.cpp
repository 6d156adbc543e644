#include "cli/cli.h"
#include "cli/commands.h"
#include "support.h"
#include <glance/core/error.h>

#include <gtest/gtest.h>

using namespace glance;
using namespace glance::cli;

TEST(Parse, Vectors) {
    EXPECT_EQ(parse_vec3("1,-2.5,3e2", "--up"), glm::vec3(1.0f, -2.5f, 300.0f));
    for (const char* bad : {"", "1,2", "1,2,3,4", "a,b,c", "1,,3", "nan,0,0", "inf,0,0", "1,2,3 "})
        EXPECT_THROW(parse_vec3(bad, "--up"), Error) << bad;
}

TEST(Parse, Sizes) {
    EXPECT_EQ(parse_size("800x600", "--size"), std::make_pair(800, 600));
    for (const char* bad : {"", "800", "x600", "800x", "0x10", "-5x5", "10x10x10", "1e3x5", "99999999999x1"})
        EXPECT_THROW(parse_size(bad, "--size"), Error) << bad;
}

TEST(Parse, Numbers) {
    EXPECT_EQ(parse_number("+1.5", "--ior"), 1.5f);
    EXPECT_EQ(parse_int("7", "--spp", 1, 10), 7);
    for (const char* bad : {"", "abc", "1.5x", "nan", "inf", "-inf", "1e999"}) EXPECT_THROW(parse_number(bad, "--ior"), Error) << bad;
    EXPECT_THROW(parse_int("11", "--spp", 1, 10), Error);
    EXPECT_THROW(parse_int("2.5", "--spp", 1, 10), Error);
}

TEST(Parse, ListsKeepModelParameters) {
    EXPECT_EQ(split_list("a,,b"), (std::vector<std::string>{"a", "", "b"}));
    EXPECT_TRUE(split_list("").empty());
    EXPECT_EQ(split_model_list("exact,f82-tint:0.9,0.8,0.7,,diff"), (std::vector<std::string>{"exact", "f82-tint:0.9,0.8,0.7", "diff"}));
    EXPECT_EQ(split_model_list("schlick:0.5,exact"), (std::vector<std::string>{"schlick:0.5", "exact"}));
    EXPECT_EQ(split_model_list("f82-tint:0.9,-0.1,+0.5"), (std::vector<std::string>{"f82-tint:0.9,-0.1,+0.5"}));
}

TEST(Parse, BackgroundsAndRanges) {
    EXPECT_EQ(parse_background("env").kind, Background::Kind::Environment);
    EXPECT_EQ(parse_background("transparent").kind, Background::Kind::Transparent);
    EXPECT_EQ(parse_background("0.1,0.2,0.3").colour, glm::vec3(0.1f, 0.2f, 0.3f));
    for (const char* bad : {"", "sky", "1,2", "1,x,3"}) EXPECT_THROW(parse_background(bad), Error) << bad;
    EXPECT_EQ(parse_env_range("ldr"), EnvRange::Ldr);
    EXPECT_THROW(parse_env_range("8bit"), Error);
    EXPECT_THROW(parse_tone_map("filmic"), Error);
}

TEST(Parse, ErrorsAreOneLineAndNameTheOption) {
    try {
        parse_vec3("1,2", "--camera-pos");
        FAIL();
    } catch (const Error& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("--camera-pos"), std::string::npos);
        EXPECT_EQ(m.find('\n'), std::string::npos);
    }
}

// The flags of render, compare and view are the options table's rows (glance/options/options.h): each
// row of a command is in its --help with its value's form and its default, and nothing else is.
TEST(CliOptions, EveryCommandsHelpIsItsRowsOfTheTable) {
    struct Command {
        const char* name;
        unsigned front;
    };
    for (const Command c : {Command{"render", front::render}, Command{"compare", front::compare}, Command{"view", front::view}}) {
        const test::RunResult help = test::run_glance(std::string(c.name) + " --help");
        ASSERT_EQ(help.status, 0) << help.err;
        int rows = 0;
        for (const OptionInfo& o : render_options()) {
            const bool takes = (o.fronts & c.front) != 0;
            const std::string name = o.positional ? std::string(o.key) : flag_of(o.key);
            const std::string shown = name + (o.type == OptionType::Flag ? "" : " " + std::string(o.form)) +
                                      (o.default_text.empty() ? "" : "=" + std::string(o.default_text));
            if (takes) {
                ++rows;
                EXPECT_NE(help.out.find(shown), std::string::npos) << c.name << ": " << shown << "\n" << help.out;
            } else if (!o.positional && !option(o.key, c.front)) {
                EXPECT_EQ(help.out.find(name + " "), std::string::npos) << c.name << " lists " << name;
            }
        }
        EXPECT_GT(rows, 25) << c.name;
    }
}
