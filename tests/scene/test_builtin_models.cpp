// The built-in models' table (glance/scene/scene.h, builtin_models()): every name loads, is no path,
// and is the one list the messages and help texts give; other names are not built in.
#include "glance/core/error.h"
#include "glance/scene/scene.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <set>
#include <string>

using namespace glance;

TEST(BuiltinModels, EveryNameLoadsAndIsNotAPath) {
    std::set<std::string_view> names;
    for (const std::string_view name : builtin_models()) {
        EXPECT_TRUE(names.insert(name).second) << "listed twice: " << name;
        EXPECT_TRUE(is_builtin_model(name)) << name;
        const Scene s = load_scene(std::string(name));
        EXPECT_TRUE(s.files.empty()) << name << ": a built-in reads no file";
        EXPECT_TRUE(s.triangle_count() > 0 || !s.spheres.empty()) << name;
        const Scene made = make_builtin_model(name);
        EXPECT_EQ(made.triangle_count(), s.triangle_count()) << name;
        EXPECT_EQ(made.spheres.size(), s.spheres.size()) << name;
    }
    EXPECT_EQ(builtin_model_names("|"), "sphere|torus|teapot");
    EXPECT_EQ(load_scene("sphere").spheres.size(), 1u); // the exact sphere, not a mesh
}

TEST(BuiltinModels, OtherNamesAreNotBuiltIn) {
    for (const char* name : {"", "Sphere", "teapot.obj", "default", "-", "cube"}) {
        EXPECT_FALSE(is_builtin_model(name)) << name;
        EXPECT_THROW(make_builtin_model(name), Error) << name;
    }
    // load_scene's refusal of an unknown type lists the table's names.
    const std::string cube = ::testing::TempDir() + "glance_builtin_models_cube.txt";
    { FILE* f = std::fopen(cube.c_str(), "w"); ASSERT_NE(f, nullptr); std::fputs("v 0 0 0\n", f); std::fclose(f); }
    try {
        load_scene(cube);
        ADD_FAILURE() << "a .txt loaded";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("or a built-in: " + builtin_model_names(", ") + ")"), std::string::npos) << e.what();
    }
    std::remove(cube.c_str());
}
