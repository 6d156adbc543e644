// The one texel budget of a model's textures (src/scene/texture.h): decoded images and the copies
// a glTF makes of one image under another sampler both count, so naming one image from many
// textures cannot multiply the image limit.
#include "scene/texture.h"
#include "texture_support.h"

#include <glance/core/error.h>
#include <glance/scene/scene.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>
#include <sys/resource.h>
#include <sys/wait.h>

#include <zlib.h>
#include "support.h"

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

namespace {
// A grey PNG of one bit a pixel whose rows are all zero: 16384 x 16384 declared in ~33 KB.
std::string one_bit_png(int w, int h) {
    const auto be32 = [](std::uint32_t v) { return std::string{char(v >> 24), char(v >> 16), char(v >> 8), char(v)}; };
    const auto chunk = [&](const std::string& type, const std::string& data) {
        const std::string td = type + data;
        const auto crc = std::uint32_t(crc32(0, reinterpret_cast<const Bytef*>(td.data()), uInt(td.size())));
        return be32(std::uint32_t(data.size())) + td + be32(crc);
    };
    const std::string raw(std::size_t(h) * (1 + (std::size_t(w) + 7) / 8), '\0');
    uLongf size = compressBound(uLong(raw.size()));
    std::string z(size, '\0');
    compress2(reinterpret_cast<Bytef*>(z.data()), &size, reinterpret_cast<const Bytef*>(raw.data()), uLong(raw.size()), 9);
    z.resize(size);
    const std::string ihdr = be32(std::uint32_t(w)) + be32(std::uint32_t(h)) + std::string{1, 0, 0, 0, 0}; // 1 bit, grey
    return std::string("\x89PNG\r\n\x1a\n", 8) + chunk("IHDR", ihdr) + chunk("IDAT", z) + chunk("IEND", "");
}
} // namespace

// Issue 22: a texture's decode was paid before it was checked (a 32,697-byte 16384x16384 1-bit
// PNG as map_Kd peaked at 7.4 GB and was charged against the budget only once decoded). Now the
// header is read first: a texture past the budget is refused before any pixel is decoded, which
// shows here as the budget's message for an image whose pixel data is corrupt.
TEST(TextureBudget, TheBudgetIsChargedFromTheHeaderBeforeDecoding) {
    std::string corrupt = test::png_of(20, 20, 3, std::vector<unsigned char>(1200, 7));
    corrupt[corrupt.find("IDAT") + 10] ^= 0x55; // the header is intact, the deflate stream is not
    const std::vector<unsigned char> bytes(corrupt.begin(), corrupt.end());
    glance::ImageLimits limits;
    limits.max_pixels = 700;
    const std::string model = "m.obj";
    {
        glance::detail::TextureBudget budget(model, limits);
        EXPECT_NE(test::error_of([&] { budget.decode(bytes, "m.mtl: map_Kd 'a.png'", "a.png"); }).find("corrupt PNG"),
                  std::string::npos); // 400 texels fit: it is decoded, and found corrupt
        // 800 texels with the first: refused before a pixel of the second is decoded.
        const std::string e = test::error_of([&] { budget.decode(bytes, "m.mtl: map_Kd 'b.png'", "b.png"); });
        EXPECT_NE(e.find("its textures hold more than 700 texels"), std::string::npos) << e;
    }
}

// An allocation that fails while a texture decodes names the texture, instead of "out of memory"
// naming no file: a child process with 1 GiB of address space decodes the 16384x16384 PNG.
TEST(TextureBudget, ATextureTooLargeForThisProcessIsRefusedNamingIt) {
#if defined(__SANITIZE_ADDRESS__)
    GTEST_SKIP() << "AddressSanitizer's shadow memory needs more address space than the limit this test sets";
#endif
    const std::string png = one_bit_png(16384, 16384);
    EXPECT_LT(png.size(), 100000u); // the file is small: only its header declares the size
    const std::vector<unsigned char> bytes(png.begin(), png.end());
    const pid_t pid = fork();
    if (pid == 0) {
        struct rlimit limit {};
        limit.rlim_cur = limit.rlim_max = rlim_t(1) << 30;
        setrlimit(RLIMIT_AS, &limit);
        const std::string model = "m.obj";
        glance::detail::TextureBudget budget(model, {});
        const std::string e = test::error_of([&] { budget.decode(bytes, "m.mtl: map_Kd 'huge.png'", "huge.png"); });
        _exit(e.find("m.mtl: map_Kd 'huge.png'") != std::string::npos && e.find("16384x16384") != std::string::npos ? 0 : 1);
    }
    int status = 0;
    ASSERT_EQ(waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status);
    EXPECT_EQ(WEXITSTATUS(status), 0) << "the error did not name the texture and its size";
}
