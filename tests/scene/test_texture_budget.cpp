// The one texel budget of a model's textures (src/scene/texture.h): decoded images and the copies
// a glTF makes of one image under another sampler both count, so naming one image from many
// textures cannot multiply the image limit.
#include "scene/texture.h"
#include "texture_support.h"

#include <glance/error.h>
#include <glance/scene.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

TEST(TextureBudget, CopiesOfOneImageCountAgainstTheSameBudget) {
    const std::string png = test::png_of(2, 2, 3, std::vector<unsigned char>(12, 128));
    const std::vector<unsigned char> bytes(png.begin(), png.end());
    glance::ImageLimits limits;
    limits.max_pixels = 10; // two decodes and a copy of a 4-texel image: 12
    const std::string model = "m.gltf";
    glance::detail::TextureBudget budget(model, limits);
    const glance::SurfaceTexture t = budget.decode(bytes, "m.gltf: image 0", "a.png");
    EXPECT_EQ(t.width * t.height, 4);
    EXPECT_NO_THROW(budget.charge_copy(t)); // 8
    try {
        budget.charge_copy(t); // 12
        ADD_FAILURE() << "a third copy fitted a budget of 10 texels";
    } catch (const glance::Error& e) {
        EXPECT_NE(std::string(e.what()).find("m.gltf: its textures hold more than 10 texels"), std::string::npos) << e.what();
    }
}

TEST(TextureBudget, TheImageLimitsGivenToLoadSceneBoundTheTextures) {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("glance-budget-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const auto write = [&](const std::string& name, const std::string& bytes) {
        std::ofstream(dir / name, std::ios::binary) << bytes;
    };
    write("t.png", test::png_of(4, 4, 3, std::vector<unsigned char>(48, 200)));
    write("m.mtl", "newmtl a\nKd 1 1 1\nmap_Kd t.png\n");
    write("m.obj", "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nusemtl a\nf 1/1 2/2 3/3\n");
    const std::string model = (dir / "m.obj").string();
    EXPECT_EQ(glance::load_scene(model).textures.size(), 1u); // the defaults: 32768 a side, 2^28 texels
    glance::ImageLimits small;
    small.max_side = 2; // --max-side 2, as the CLI passes it
    try {
        glance::load_scene(model, {}, small);
        ADD_FAILURE() << "a 4x4 texture passed --max-side 2";
    } catch (const glance::Error& e) {
        EXPECT_NE(std::string(e.what()).find("map_Kd"), std::string::npos) << e.what();
    }
    std::filesystem::remove_all(dir);
}
