// The background kinds' table (glance/render/render.h, kBackgroundKinds) and parse_background
// (glance/options/options.h), which reads it: each word parses to its kind, r,g,b to a colour, and the
// refusal lists the table's words.
#include "glance/core/error.h"
#include "glance/options/options.h"
#include "glance/render/render.h"

#include <gtest/gtest.h>

#include <string>

using namespace glance;

TEST(BackgroundKinds, EveryWordParsesToItsKind) {
    for (std::size_t i = 0; i < kBackgroundKinds.size(); ++i) {
        const BackgroundKindInfo& k = kBackgroundKinds[i];
        EXPECT_EQ(k.kind, Background::Kind(i)) << k.name << ": the table is in the enum's order";
        if (k.kind == Background::Kind::Colour) continue; // a form, not a word
        const Background b = parse_background(k.name);
        EXPECT_EQ(b.kind, k.kind) << k.name;
        EXPECT_EQ(b.colour, glm::vec3(0.0f)) << k.name;
    }
    const Background c = parse_background("0.5,0.25,1");
    EXPECT_EQ(c.kind, Background::Kind::Colour);
    EXPECT_EQ(c.colour, glm::vec3(0.5f, 0.25f, 1.0f));
}

TEST(BackgroundKinds, AnotherWordIsRefusedWithTheTablesWords) {
    for (const char* bad : {"sky", "", "Env", "r,g,b"}) {
        try {
            parse_background(bad);
            ADD_FAILURE() << bad;
        } catch (const Error& e) {
            EXPECT_EQ(e.field(), "background");
            if (std::string(bad) != "r,g,b") { // that one has commas: a colour that is not three numbers
                EXPECT_NE(std::string(e.what()).find("must be env, transparent or r,g,b"), std::string::npos) << e.what();
            }
        }
    }
}
