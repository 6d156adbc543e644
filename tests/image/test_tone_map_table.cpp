// The tone maps' table (glance/image/image.h, tone_maps()): each row's name parses to its operator, in
// the enum's order (the GLSL's TONE_MAP_X are int(id)), and a refusal lists the table's names.
#include "glance/core/error.h"
#include "glance/image/image.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

using namespace glance;

TEST(ToneMapTable, EveryNameParsesToItsOperator) {
    std::set<std::string_view> names;
    int i = 0;
    for (const ToneMapInfo& t : tone_maps()) {
        EXPECT_EQ(int(t.id), i++) << t.name;
        EXPECT_TRUE(names.insert(t.name).second) << "listed twice: " << t.name;
        EXPECT_FALSE(t.summary.empty()) << t.name;
        EXPECT_EQ(parse_tone_map(t.name), t.id);
    }
    EXPECT_EQ(tone_maps().size(), 3u);
    EXPECT_EQ(tone_map_names("|"), "none|reinhard|aces");
    EXPECT_EQ(parse_tone_map("reinhard"), ToneMap::Reinhard);
}

TEST(ToneMapTable, AnUnknownNameIsRefusedWithTheTablesNames) {
    for (const char* bad : {"", "ACES", "filmic", "none "}) {
        try {
            parse_tone_map(bad);
            ADD_FAILURE() << bad;
        } catch (const Error& e) {
            EXPECT_EQ(e.field(), "tone map");
            EXPECT_NE(std::string(e.what()).find("(valid: " + tone_map_names(", ") + ")"), std::string::npos) << e.what();
        }
    }
}
