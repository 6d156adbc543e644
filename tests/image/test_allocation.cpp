// Allocation follows evidence: a small file that declares a huge image is refused (or fails at
// its first missing data) before memory for the whole image is taken. Each case runs the glance
// program and reads its peak resident memory from wait4(2).
#include "support.h"

#include <gtest/gtest.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdint>
#include <cstring>

namespace {

struct Peak {
    int status = -1;
    long max_rss_mib = 0;
    std::string err;
};

// glance info FILE, with its stderr captured and its peak RSS measured.
Peak info_peak(const std::string& file) {
    test::ScratchDir dir;
    const std::string err_path = dir / "err";
    const pid_t pid = fork();
    if (pid == 0) {
        if (!freopen(err_path.c_str(), "w", stderr) || !freopen("/dev/null", "w", stdout)) _exit(99);
        execl(GLANCE_EXE, GLANCE_EXE, "info", file.c_str(), static_cast<char*>(nullptr));
        _exit(98);
    }
    Peak p;
    int raw = 0;
    struct rusage ru {};
    wait4(pid, &raw, 0, &ru);
    p.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
    p.max_rss_mib = ru.ru_maxrss / 1024;
    p.err = test::read_bytes(err_path);
    return p;
}

void put32(std::string& s, std::uint32_t v) { s.append(reinterpret_cast<const char*>(&v), 4); }

// An OpenEXR header (scanline, no compression, one line a chunk, float RGB) for a W x H image,
// followed by its offset table and no pixel data at all: ~8 bytes a row.
std::string exr_without_pixels(int w, int h) {
    std::string s("\x76\x2f\x31\x01", 4);
    put32(s, 2);
    const auto attr = [&](const std::string& name, const std::string& type, const std::string& value) {
        s += name + '\0' + type + '\0';
        put32(s, std::uint32_t(value.size()));
        s += value;
    };
    std::string chlist;
    for (const char* c : {"B", "G", "R"}) {
        chlist += std::string(c) + '\0';
        put32(chlist, 2); // FLOAT
        chlist += std::string(4, '\0'); // pLinear, reserved
        put32(chlist, 1);
        put32(chlist, 1);
    }
    chlist += '\0';
    std::string box;
    for (const int v : {0, 0, w - 1, h - 1}) put32(box, std::uint32_t(v));
    const float one = 1.0f, zero = 0.0f;
    attr("channels", "chlist", chlist);
    attr("compression", "compression", std::string(1, '\0'));
    attr("dataWindow", "box2i", box);
    attr("displayWindow", "box2i", box);
    attr("lineOrder", "lineOrder", std::string(1, '\0'));
    attr("pixelAspectRatio", "float", std::string(reinterpret_cast<const char*>(&one), 4));
    attr("screenWindowCenter", "v2f", std::string(reinterpret_cast<const char*>(&zero), 4) + std::string(reinterpret_cast<const char*>(&zero), 4));
    attr("screenWindowWidth", "float", std::string(reinterpret_cast<const char*>(&one), 4));
    s += '\0';
    const std::uint64_t past_the_end = s.size() + std::uint64_t(h) * 8 + 1000;
    for (int y = 0; y < h; ++y) s.append(reinterpret_cast<const char*>(&past_the_end), 8);
    return s;
}

std::uint32_t crc32(const std::string& data) {
    std::uint32_t c = 0xffffffffu;
    for (const unsigned char b : data) {
        c ^= b;
        for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
    }
    return ~c;
}

std::string be32(std::uint32_t v) {
    const char b[4] = {char(v >> 24), char(v >> 16), char(v >> 8), char(v)};
    return std::string(b, 4);
}

// A PNG whose IHDR declares W x H 8-bit RGB and whose only IDAT is a few bytes.
std::string png_with_tiny_idat(std::uint32_t w, std::uint32_t h) {
    const auto chunk = [](const std::string& type, const std::string& data) {
        return be32(std::uint32_t(data.size())) + type + data + be32(crc32(type + data));
    };
    std::string ihdr = be32(w) + be32(h) + std::string("\x08\x02\x00\x00\x00", 5);
    return std::string("\x89PNG\r\n\x1a\n", 8) + chunk("IHDR", ihdr) + chunk("IDAT", std::string("\x78\x9c\x63\x00\x00\x00\x01\x00\x01", 9)) +
           chunk("IEND", "");
}

} // namespace

TEST(AllocationFollowsEvidence, RadianceHeaderAloneIsRefusedBeforeAllocation) {
    // The review's 53-byte .hdr that allocated 3.15 GB.
    test::ScratchDir dir;
    test::write_bytes(dir / "tiny.hdr", "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 16384 +X 16384\n\x02\x02\x40");
    const Peak p = info_peak(dir / "tiny.hdr");
    EXPECT_EQ(p.status, 1);
    EXPECT_NE(p.err.find("truncated: 16384 scanlines of 16384 pixels need at least"), std::string::npos) << p.err;
    EXPECT_LT(p.max_rss_mib, 300) << "MiB at peak";
}

TEST(AllocationFollowsEvidence, ExrWithoutPixelDataFailsBeforeTakingTheWholeImage) {
    // 16384 x 16384 float RGB is 3 GiB; the file is its header and offset table (~128 KB).
    test::ScratchDir dir;
    test::write_bytes(dir / "empty.exr", exr_without_pixels(16384, 16384));
    const Peak p = info_peak(dir / "empty.exr");
    EXPECT_EQ(p.status, 1) << p.err;
    EXPECT_NE(p.err.find("empty.exr: cannot read EXR"), std::string::npos) << p.err;
    EXPECT_LT(p.max_rss_mib, 800) << "MiB at peak";
}

TEST(AllocationFollowsEvidence, PngThatCannotHoldItsPixelsIsRefused) {
    test::ScratchDir dir;
    test::write_bytes(dir / "huge.png", png_with_tiny_idat(16384, 16384));
    const Peak p = info_peak(dir / "huge.png");
    EXPECT_EQ(p.status, 1);
    EXPECT_NE(p.err.find("truncated PNG: 16384x16384 pixels need at least"), std::string::npos) << p.err;
    EXPECT_LT(p.max_rss_mib, 300) << "MiB at peak";
}

TEST(AllocationFollowsEvidence, ExrAttributesLargerThanTheFileAreRefusedBeforeOpenExrAllocates) {
    // fuzz_image (fuzz/findings/): OpenEXR reserved an unknown attribute's declared size, up to
    // 2 GiB for a 28-byte file, before finding the data missing.
    for (const auto& [file, declared] : {std::pair{"exr-attribute-2gib.exr", "2147483647"},
                                         std::pair{"exr-opaque-attribute-alloc.exr", "1634231040"}}) {
        const Peak p = info_peak(std::string(GLANCE_TEST_DIR) + "/image/regression/" + file);
        EXPECT_EQ(p.status, 1);
        EXPECT_NE(p.err.find(std::string("declares ") + declared + " bytes, more than the file holds"), std::string::npos) << p.err;
    }
}
