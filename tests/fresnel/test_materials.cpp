#include <glance/core/error.h>
#include <glance/fresnel/fresnel.h>
#include <glance/fresnel/materials.h>

#include <gtest/gtest.h>

#include <set>

TEST(Materials, EveryEntryHasASourceAndSaneNumbers) {
    std::set<std::string_view> names;
    for (const glance::OpticalMaterial& m : glance::optical_materials()) {
        EXPECT_TRUE(names.insert(m.name).second) << "duplicate " << m.name;
        EXPECT_FALSE(m.source.empty()) << m.name;
        if (m.conductor) {
            for (int c = 0; c < 3; ++c) {
                EXPECT_GT(m.eta[c], 0.0f) << m.name;
                EXPECT_GT(m.k[c], 1.0f) << m.name << ": a metal absorbs";
            }
        } else {
            EXPECT_GE(m.ior, 1.0f) << m.name;
            EXPECT_LT(m.ior, 3.0f) << m.name;
        }
    }
    EXPECT_GE(names.size(), 15u);
}

TEST(Materials, LookupIsCaseInsensitiveWithAliases) {
    EXPECT_FLOAT_EQ(glance::find_material("Water").ior, 1.333f);
    EXPECT_EQ(glance::find_material("aluminum").name, "aluminium");
    EXPECT_TRUE(glance::find_material("AU").conductor);
}

TEST(Materials, UnknownNameListsTheValidOnes) {
    try {
        glance::find_material("unobtainium");
        FAIL();
    } catch (const glance::Error& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("unobtainium"), std::string::npos);
        EXPECT_NE(m.find("gold"), std::string::npos);
        EXPECT_NE(m.find("diamond"), std::string::npos);
    }
}

TEST(Materials, GoldIsYellowAndAluminiumDipsBelowF0) {
    // Gold reflects red more than blue; aluminium's exact F near 82° falls below its F0 (pbrt-v4's measured tables).
    const auto& au = glance::find_material("gold");
    EXPECT_GT(glance::fresnel::conductor(1.0f, au.eta.x, au.k.x), glance::fresnel::conductor(1.0f, au.eta.z, au.k.z) + 0.4f);
    const auto& al = glance::find_material("aluminium");
    EXPECT_LT(glance::fresnel::conductor(1.0f / 7.0f, al.eta.y, al.k.y), glance::fresnel::conductor_f0(al.eta.y, al.k.y));
}
