// glance/core/version.h: the headers' version macros, the library's version at run time, and the
// versions of Embree, oneTBB and OpenEXR as those libraries report themselves.
#include <glance/core/version.h>

#include <embree3/rtcore_config.h>
#include <gtest/gtest.h>

#include <cctype>
#include <string>

TEST(Version, TheLibraryIsTheHeadersVersion) {
    EXPECT_EQ(glance::version(), GLANCE_VERSION_STRING);
    EXPECT_EQ(std::string(glance::version()), std::to_string(GLANCE_VERSION_MAJOR) + "." + std::to_string(GLANCE_VERSION_MINOR) +
                                                  "." + std::to_string(GLANCE_VERSION_PATCH));
}

namespace {
// "3.13.5", "2021.8" (oneTBB's form), "3.1.5-dev": numbers joined by dots, then anything.
// (Not std::regex: GCC 12 warns inside it under -O2 with sanitizers, and warnings are errors.)
bool dotted(const std::string& s) {
    std::size_t i = 0, numbers = 0;
    while (true) {
        const std::size_t start = i;
        while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i;
        if (i == start) return false;
        ++numbers;
        if (i < s.size() && s[i] == '.' && i + 1 < s.size() && std::isdigit(static_cast<unsigned char>(s[i + 1]))) {
            ++i;
            continue;
        }
        return numbers >= 2;
    }
}
} // namespace

TEST(Version, DependenciesReportThemselves) {
    const glance::LibraryVersions v = glance::library_versions();
    EXPECT_TRUE(dotted(v.embree)) << v.embree;
    EXPECT_TRUE(dotted(v.tbb)) << v.tbb;
    EXPECT_TRUE(dotted(v.openexr)) << v.openexr;
    EXPECT_FALSE(dotted("3")) << "a single number is not a version";
    EXPECT_FALSE(dotted("v3.1"));
    // The running Embree is the one of the headers' major version (the ABI glance was built for).
    EXPECT_EQ(v.embree.substr(0, v.embree.find('.')), std::to_string(RTC_VERSION_MAJOR));
}
