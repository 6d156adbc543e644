// glance/version.h: the headers' version macros, the library's version at run time, and the
// versions of Embree, oneTBB and OpenEXR as those libraries report themselves.
#include <glance/version.h>

#include <embree3/rtcore_config.h>
#include <gtest/gtest.h>

#include <regex>
#include <string>

TEST(Version, TheLibraryIsTheHeadersVersion) {
    EXPECT_EQ(glance::version(), GLANCE_VERSION_STRING);
    EXPECT_EQ(std::string(glance::version()), std::to_string(GLANCE_VERSION_MAJOR) + "." + std::to_string(GLANCE_VERSION_MINOR) +
                                                  "." + std::to_string(GLANCE_VERSION_PATCH));
}

TEST(Version, DependenciesReportThemselves) {
    const glance::LibraryVersions v = glance::library_versions();
    const std::regex dotted(R"(\d+\.\d+(\.\d+)?.*)"); // oneTBB says "2021.8"
    EXPECT_TRUE(std::regex_match(v.embree, dotted)) << v.embree;
    EXPECT_TRUE(std::regex_match(v.tbb, dotted)) << v.tbb;
    EXPECT_TRUE(std::regex_match(v.openexr, dotted)) << v.openexr;
    // The running Embree is the one of the headers' major version (the ABI glance was built for).
    EXPECT_EQ(v.embree.substr(0, v.embree.find('.')), std::to_string(RTC_VERSION_MAJOR));
}
