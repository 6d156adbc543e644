// A large OBJ is read in pieces on all cores (obj_pieces.cpp, parse_text): every piece size must give
// exactly what one pass over the file gives — the same meshes bit for bit, or the same error at
// the same line — whatever the line ends, index forms and statements, and wherever they fall.
#include "support.h"

#include <glance/core/error.h>
#include <glance/scene/scene.h>

#include "scene/obj.h"

#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <string>
#include <vector>

namespace {

constexpr std::size_t kOnePass = std::size_t(1) << 40; // one piece: the single pass

glance::Scene in_pieces(const std::string& text, std::size_t piece_bytes) {
    return glance::detail::parse_obj_in_pieces(text, "p.obj", nullptr, {}, piece_bytes);
}

template <class T> bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

void expect_same_scene(const glance::Scene& a, const glance::Scene& b, std::size_t piece_bytes) {
    ASSERT_EQ(a.meshes.size(), b.meshes.size()) << "pieces of " << piece_bytes;
    for (std::size_t m = 0; m < a.meshes.size(); ++m) {
        const glance::Mesh &x = a.meshes[m], &y = b.meshes[m];
        EXPECT_EQ(x.name, y.name) << "mesh " << m << ", pieces of " << piece_bytes;
        EXPECT_EQ(x.material, y.material);
        EXPECT_TRUE(same_bits(x.positions, y.positions)) << "mesh " << m << ", pieces of " << piece_bytes;
        EXPECT_TRUE(same_bits(x.normals, y.normals)) << "mesh " << m << ", pieces of " << piece_bytes;
        EXPECT_TRUE(same_bits(x.uvs, y.uvs)) << "mesh " << m << ", pieces of " << piece_bytes;
        EXPECT_EQ(x.indices, y.indices) << "mesh " << m << ", pieces of " << piece_bytes;
    }
    EXPECT_EQ(a.report.degenerate_triangles, b.report.degenerate_triangles);
    EXPECT_EQ(a.report.repaired_normals, b.report.repaired_normals);
}

std::string outcome(const std::string& text, std::size_t piece_bytes) {
    return test::error_of([&] { in_pieces(text, piece_bytes); });
}

const std::size_t kPieces[] = {1, 5, 64, 333, 4096};

/// A model of every index form, polygons of 3 to 6 corners, relative and forward indices,
/// comments, blank lines, skipped statements and blanks: vertices interleaved with faces, as
/// exporters write them, so that pieces begin with either.
std::string mixed_model(const char* eol, bool with_groups) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    std::string s = std::string("# mixed") + eol;
    if (with_groups) s += std::string("o first") + eol;
    int v = 0, vt = 0, vn = 0;
    for (int block = 0; block < 120; ++block) {
        for (int i = 0; i < 8; ++i, ++v) s += "v " + std::to_string(u(rng)) + " " + std::to_string(u(rng)) + " " + std::to_string(u(rng)) + eol;
        for (int i = 0; i < 8; ++i, ++vt) s += "vt " + std::to_string(u(rng) * 0.5f + 0.5f) + " 0.25" + eol;
        for (int i = 0; i < 4; ++i, ++vn) s += "vn 0 " + std::to_string(u(rng)) + " 1" + eol;
        s += std::string("s 1") + eol + "  " + eol + "# a comment" + eol;
        if (with_groups && block == 40) s += std::string("g second part") + eol + "usemtl shiny" + eol;
        for (int f = 0; f < 6; ++f) {
            const int n = 3 + f % 4;
            std::string line = "f";
            for (int k = 0; k < n; ++k) {
                const int a = 1 + int(rng() % unsigned(v)), t = 1 + int(rng() % unsigned(vt)), m = 1 + int(rng() % unsigned(vn));
                const auto put = [&line](const char* sep, int i) {
                    line += sep;
                    line += std::to_string(i);
                };
                put(" ", (f + block) % 5 == 4 ? a - v - 1 : a); // the last form: relative indices
                switch ((f + block) % 5) {
                case 1: put("/", t); break;
                case 2: put("//", m); break;
                case 3: put("/", t), put("/", m); break;
                case 4: put("/", t - vt - 1); break;
                default: break;
                }
            }
            s += line + "\t# face" + eol;
        }
        if (block == 60) s += std::string("f 1 2 ") + std::to_string(v + 5) + eol; // forward: its vertex comes later
    }
    return s;
}

} // namespace

TEST(ObjPieces, EveryPieceSizeGivesTheOnePassMeshesBitForBit) {
    for (const char* eol : {"\n", "\r\n", "\r"})
        for (const bool groups : {false, true}) {
            const std::string text = mixed_model(eol, groups);
            const glance::Scene whole = in_pieces(text, kOnePass);
            ASSERT_FALSE(whole.meshes.empty());
            for (const std::size_t piece : kPieces) expect_same_scene(whole, in_pieces(text, piece), piece);
        }
}

TEST(ObjPieces, AByteOrderMarkAndAMissingLastLineEndReadAsInOnePass) {
    const std::string text = "\xEF\xBB\xBF" + mixed_model("\n", false) + "f 1 2 3";
    const glance::Scene whole = in_pieces(text, kOnePass);
    for (const std::size_t piece : kPieces) expect_same_scene(whole, in_pieces(text, piece), piece);
}

TEST(ObjPieces, AnErrorInAnyPieceIsTheOnePassErrorAtTheSameLine) {
    const std::string good = mixed_model("\n", false);
    // Each fault at about a quarter, half and the end of the file; the first in the file wins.
    const std::vector<std::string> faults = {"v 1 nan 0\n", "v 1 2\n", "f 1 2\n", "f 0 1 2\n", "f 1 2 -999999\n",
                                             "vt\n", "f 1/x 2 3\n"};
    for (const std::string& fault : faults)
        for (const double at : {0.25, 0.5, 1.0}) {
            std::string text = good;
            std::size_t cut = text.find('\n', std::size_t(double(text.size() - 1) * at));
            cut = cut == std::string::npos ? text.size() : cut + 1;
            text.insert(cut, fault);
            text += "v 1 inf 0\n"; // a later fault must not be the one reported
            const std::string expected = outcome(text, kOnePass);
            ASSERT_NE(expected, "") << fault;
            for (const std::size_t piece : kPieces) EXPECT_EQ(outcome(text, piece), expected) << fault << " at " << at << ", pieces of " << piece;
        }
}

TEST(ObjPieces, AnIndexPastTheFileIsTheOnePassErrorAtItsLine) {
    std::string text = mixed_model("\n", false);
    const std::size_t middle = text.find('\n', text.size() / 3) + 1;
    text.insert(middle, "f 1 2 999999\n");
    text += "f 1 2 888888\n";
    const std::string expected = outcome(text, kOnePass);
    EXPECT_NE(expected.find("face refers to vertex 999999"), std::string::npos) << expected;
    for (const std::size_t piece : kPieces) EXPECT_EQ(outcome(text, piece), expected) << "pieces of " << piece;
}

TEST(ObjPieces, StatementsThatCarryStateLateInTheFileReadAsInOnePass) {
    // o, g and usemtl near the end: everything up to them is read in order.
    std::string text = mixed_model("\n", false);
    text += "o late\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\ng later still\nf -3 -1 -2\n";
    const glance::Scene whole = in_pieces(text, kOnePass);
    ASSERT_GE(whole.meshes.size(), 3u);
    EXPECT_EQ(whole.meshes.back().name, "later still");
    for (const std::size_t piece : kPieces) expect_same_scene(whole, in_pieces(text, piece), piece);
    // mtllib in a model from memory is an error at its line, wherever it stands.
    text.insert(text.size() / 2 + text.substr(text.size() / 2).find('\n') + 1, "mtllib a.mtl\n");
    const std::string expected = outcome(text, kOnePass);
    EXPECT_NE(expected.find("mtllib"), std::string::npos) << expected;
    for (const std::size_t piece : kPieces) EXPECT_EQ(outcome(text, piece), expected) << "pieces of " << piece;
}
