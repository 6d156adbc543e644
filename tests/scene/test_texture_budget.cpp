// The one texel budget of a model's textures (src/scene/texture.h): decoded images and the copies
// a glTF makes of one image under another sampler both count, so naming one image from many
// textures cannot multiply the image limit.
#include "scene/texture.h"
#include "texture_support.h"

#include <glance/error.h>

#include <gtest/gtest.h>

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
