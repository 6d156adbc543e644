// SHA-256 (glance/io/sha256.h) against the vectors of FIPS 180-4's examples (NIST CSRC,
// "Cryptographic Standards and Guidelines: Examples with Intermediate Values", SHA256.pdf and
// SHA2_Additional.pdf).
#include "support.h"

#include "glance/io/sha256.h"

#include <gtest/gtest.h>

namespace {
std::string hex_of(std::string_view text) {
    return glance::sha256_hex({reinterpret_cast<const unsigned char*>(text.data()), text.size()});
}
} // namespace

TEST(Sha256, FipsOneBlockMessage) {
    EXPECT_EQ(hex_of("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}

TEST(Sha256, FipsTwoBlockMessage) {
    EXPECT_EQ(hex_of("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
              "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
}

TEST(Sha256, EmptyMessage) { EXPECT_EQ(hex_of(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855"); }

TEST(Sha256, OneMillionAs) {
    EXPECT_EQ(hex_of(std::string(1000000, 'a')), "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

// 55, 56 and 64 bytes: the padding's edge cases (the length fits the last block, or does not);
// the digests as Python's hashlib gives them.
TEST(Sha256, PaddingEdges) {
    EXPECT_EQ(hex_of(std::string(55, 'a')), "9f4390f8d30c2dd92ec9f095b65e2b9ae9b0a925a5258e241c9f1e910f734318");
    EXPECT_EQ(hex_of(std::string(56, 'a')), "b35439a4ac6f0948b6d6f9e3c6af0f5f590ce20f1bde7090ef7970686ec6738a");
    EXPECT_EQ(hex_of(std::string(64, 'a')), "ffe054fe7ae0cb6dc65c3af9b61d5209f439851db43d0ba5997337df154668eb");
}

// Fed in pieces of every size, the digest is the one-shot digest.
TEST(Sha256, PiecesGiveTheSameDigest) {
    std::string text;
    for (int i = 0; i < 1000; ++i) text += char('a' + i % 26);
    const std::string whole = hex_of(text);
    for (std::size_t piece : {1u, 3u, 63u, 64u, 65u, 200u}) {
        glance::Sha256 s;
        for (std::size_t at = 0; at < text.size(); at += piece) s.update(std::string_view(text).substr(at, piece));
        const auto d = s.digest();
        std::string h;
        for (unsigned char b : d) h += "0123456789abcdef"[b >> 4], h += "0123456789abcdef"[b & 15];
        EXPECT_EQ(h, whole) << "pieces of " << piece;
    }
}

TEST(Sha256, FileDigestIsTheBytesDigest) {
    test::ScratchDir dir;
    test::write_bytes(dir / "f", "abc");
    EXPECT_EQ(glance::sha256_file(dir / "f"), hex_of("abc"));
    EXPECT_NE(test::error_of([&] { glance::sha256_file(dir / "missing"); }).find("missing"), std::string::npos);
}
