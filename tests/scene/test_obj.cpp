// glance's OBJ parser from memory: numbers parse completely or fail with "<file>:<line>: ...",
// index forms and ranges, line ends, BOM, o/g meshes, polygon triangulation.
#include "support.h"

#include <glance/core/error.h>
#include <glance/scene/scene.h>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <random>
#include <string>
#include <vector>

namespace {

glance::Scene parse(const std::string& text) { return glance::parse_obj(text, "mem.obj"); }
std::string error_of_text(const std::string& text) {
    return test::error_of([&] { parse(text); });
}

const char* const kTriangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";

/// Sum of the triangles' areas, and whether every one faces along `normal`.
double total_area(const glance::Scene& s, glm::dvec3 normal, bool& all_facing) {
    double area = 0.0;
    all_facing = true;
    for (const glance::Mesh& m : s.meshes)
        for (std::size_t t = 0; t < m.indices.size(); t += 3) {
            const glm::dvec3 a = m.positions[m.indices[t]], b = m.positions[m.indices[t + 1]], c = m.positions[m.indices[t + 2]];
            const glm::dvec3 n = glm::cross(b - a, c - a);
            area += 0.5 * glm::length(n);
            all_facing = all_facing && glm::dot(n, normal) > 0.0;
        }
    return area;
}

/// An OBJ polygon of the 2D points, placed in 3D by (origin, u, v): "v" lines and one "f".
std::string polygon_obj(const std::vector<glm::dvec2>& pts, glm::dvec3 origin, glm::dvec3 u, glm::dvec3 v) {
    std::string s, f = "f";
    char buf[128];
    for (std::size_t i = 0; i < pts.size(); ++i) {
        const glm::dvec3 p = origin + pts[i].x * u + pts[i].y * v;
        std::snprintf(buf, sizeof buf, "v %.9g %.9g %.9g\n", p.x, p.y, p.z);
        s += buf;
        f += ' ';
        f += std::to_string(i + 1);
    }
    return s + f + "\n";
}

double shoelace(const std::vector<glm::dvec2>& pts) {
    double a = 0.0;
    for (std::size_t i = 0; i < pts.size(); ++i) {
        const glm::dvec2 p = pts[i], q = pts[(i + 1) % pts.size()];
        a += p.x * q.y - q.x * p.y;
    }
    return 0.5 * a;
}

} // namespace

TEST(ObjNumbers, BadNumbersAndIndicesAreErrorsNamingFileAndLine) {
    struct Case {
        std::string text;
        int line;
        const char* says;
    };
    const std::string tri = kTriangle; // lines 1-3
    const Case cases[] = {
        {"v 0 0 0\nv nan 0 0\n", 2, "'nan' is not a finite number"},
        {"v 0 0 0\nv 0 inf 0\n", 2, "'inf' is not a finite number"},
        {"v 0 0 0\n\nv abc 0 0\n", 3, "'abc' is not a number"},
        {"v 1.0abc 0 0\n", 1, "'1.0abc' is not a number"},
        {"# big\nv 1e39 0 0\n", 2, "'1e39' is out of range for a float"},
        {"v 0 0 -1e400\n", 1, "'-1e400' is out of range"},
        {"v 1\n", 1, "v needs x y z, but has 1 value"},
        {"v\n", 1, "v needs x y z, but has 0 values"},
        {"vn 0 1\n", 1, "vn needs x y z, but has 2 values"},
        {"vn 0 1 x\n", 1, "'x' is not a number"},
        {"vt\n", 1, "vt needs u [v [w]]"},
        {"vt 0 0 0 0\n", 1, "vt has more than 3 values"},
        {"vt 0.5 1,5\n", 1, "'1,5' is not a number"},
        {"v 0 0 0 1 1 1 1 1\n", 1, "v has more than 7 values"},
        {"v 0 0 0\nv 1 0 0\nf 1 2\n", 3, "face with 2 corners (at least 3)"},
        {tri + "f\n", 4, "face with 0 corners"},
        {tri + "f 0 1 2\n", 4, "face refers to vertex 0, but OBJ indices start at 1"},
        {tri + "f 1 2 99999999999999999999\n", 4, "'99999999999999999999' is not a valid index"},
        {tri + "f 1 2 4294967299\n", 4, "face refers to vertex 4294967299, but the file has 3 vertices"},
        {tri + "f 1 2 4\n", 4, "face refers to vertex 4, but the file has 3 vertices"},
        {tri + "f 1 2 -5\n", 4, "face refers to vertex -5, but the file has 3 vertices before this line"},
        {tri + "f 1 2 -9223372036854775808\n", 4, "vertex -9223372036854775808"},
        {tri + "f 1 2 3a\n", 4, "'3a' is not a face corner"},
        {tri + "f 1 2 1.5\n", 4, "'1.5' is not a face corner"},
        {tri + "f 1 2 3/\n", 4, "'3/' is not a face corner"},
        {tri + "f 1 2 3//\n", 4, "'3//' is not a face corner"},
        {tri + "f 1 2 3/1/1/1\n", 4, "'3/1/1/1' is not a face corner"},
        {tri + "f 1 2 +-3\n", 4, "'+-3' is not a face corner"},
        {tri + "f 1/1 2/1 3/1\n", 4, "face refers to texture coordinate 1, but the file has 0 texture coordinates"},
        {tri + "vn 0 0 1\nf 1//1 2//1 3//2\n", 5, "face refers to normal 2, but the file has 1 normals"},
        {tri + "vt 0 0\nf 1/1/0 2/1 3/1\n", 5, "face refers to normal 0"},
    };
    for (const Case& c : cases) {
        const std::string e = error_of_text(c.text);
        const std::string where = "mem.obj:" + std::to_string(c.line) + ": ";
        EXPECT_EQ(e.rfind(where, 0), 0u) << c.text << " -> " << e;
        EXPECT_NE(e.find(c.says), std::string::npos) << c.text << " -> " << e;
        EXPECT_EQ(e.find('\n'), std::string::npos) << e;
    }
}

TEST(ObjNumbers, GoodNumberFormsAreRead) {
    const glance::Scene s = parse("v +1 -2.5e0 .5\nv 1E1 5. -0\nv 1e-50 0 1\nf 1 2 3\n");
    ASSERT_EQ(s.triangle_count(), 1u);
    const glance::Mesh& m = s.meshes[0];
    EXPECT_EQ(m.positions[0], glm::vec3(1.0f, -2.5f, 0.5f));
    EXPECT_EQ(m.positions[1], glm::vec3(10.0f, 5.0f, 0.0f));
    EXPECT_EQ(m.positions[2], glm::vec3(0.0f, 0.0f, 1.0f)) << "an underflow is 0";
}

TEST(ObjNumbers, LongTokensAreQuotedShortAndControlBytesEscaped) {
    const std::string e = error_of_text("v 0 0 " + std::string(5000, '7') + "x\n");
    EXPECT_EQ(e.rfind("mem.obj:1: '7777", 0), 0u) << e;
    EXPECT_LT(e.size(), 120u) << e;
    const std::string bin = error_of_text(std::string("v 0 0 1\x01\xff\n", 10));
    EXPECT_NE(bin.find("'1\\x01\\xff'"), std::string::npos) << bin;
}

TEST(ObjSyntax, ByteOrderMarkIsSkipped) {
    const glance::Scene s = parse("\xEF\xBB\xBFv 1 2 3\nv 4 2 3\nv 1 5 3\nf 1 2 3\n");
    ASSERT_EQ(s.triangle_count(), 1u);
    EXPECT_EQ(s.meshes[0].positions[0], glm::vec3(1, 2, 3)) << "the first vertex is kept";
    EXPECT_EQ(s.meshes[0].positions.size(), 3u);
}

TEST(ObjSyntax, LinesEndAtNewlineCarriageReturnOrBoth) {
    EXPECT_EQ(parse("v 0 0 0\rv 1 0 0\rv 0 1 0\rf 1 2 3\r").triangle_count(), 1u);
    EXPECT_EQ(parse("v 0 0 0\r\nv 1 0 0\r\n\r\nv 0 1 0\r\nf 1 2 3").triangle_count(), 1u) << "no final line end";
    EXPECT_EQ(error_of_text("v 0 0 0\rv 1 0 0\r\rv x 0 0\r").rfind("mem.obj:4: ", 0), 0u) << "\\r alone ends a line";
    EXPECT_EQ(error_of_text("v 0 0 0\r\nv 1 0 0\r\n\nv x 0 0\r\n").rfind("mem.obj:4: ", 0), 0u) << "\\r\\n is one line end";
    EXPECT_EQ(error_of_text("v 0 0 0\n\rv x 0 0").rfind("mem.obj:3: ", 0), 0u) << "\\n\\r is two";
}

TEST(ObjSyntax, LeadingBlanksTabsAndTrailingComments) {
    const glance::Scene s = parse(" \tv\t0 0 0   # a comment\n\t\tv 1\t0 0\nv 0 1 0\t#\n  f\t1  2\t3  # done\n");
    EXPECT_EQ(s.triangle_count(), 1u);
}

TEST(ObjSyntax, NegativeIndicesAreRelativeToTheVerticesSoFar) {
    const glance::Scene s = parse("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\nv 0 0 1\nf -1 -4 -3\n");
    ASSERT_EQ(s.triangle_count(), 2u);
    const glance::Mesh& m = s.meshes[0];
    EXPECT_EQ(m.positions[m.indices[3]], glm::vec3(0, 0, 1)) << "-1 on line 6 is the fourth vertex";
    EXPECT_EQ(m.positions[m.indices[4]], glm::vec3(0, 0, 0));
    // Normals and texture coordinates count separately.
    const glance::Scene n = parse(std::string(kTriangle) + "vt 0 0\nvn 0 0.6 0.8\nvn 0 0 1\nf 1/-1/-2 2/-1/-2 3//-2\n");
    ASSERT_EQ(n.triangle_count(), 1u);
    EXPECT_NEAR(n.meshes[0].normals[0].y, 0.6f, 1e-6);
}

TEST(ObjSyntax, CornerFormsVVtVvnAndVVtVn) {
    const std::string head = std::string(kTriangle) + "vt 0 0\nvt 1\nvt 0 1 0\nvn 0 0 2\n";
    for (const char* f : {"f 1 2 3\n", "f 1/1 2/2 3/3\n", "f 1//1 2//1 3//1\n", "f 1/1/1 2/2/1 3/3/1\n", "f 1/1/1 2//1 3\n"}) {
        const glance::Scene s = parse(head + f);
        ASSERT_EQ(s.triangle_count(), 1u) << f;
        for (const glm::vec3 n : s.meshes[0].normals) EXPECT_NEAR(n.z, 1.0f, 1e-6) << f;
    }
    // With a file normal on every corner that normal is used, else all are computed.
    const glance::Scene given = parse(std::string(kTriangle) + "vn 0 0.6 0.8\nf 1//1 2//1 3//1\n");
    EXPECT_NEAR(given.meshes[0].normals[0].y, 0.6f, 1e-6);
    const glance::Scene mixed = parse(std::string(kTriangle) + "vn 0 0.6 0.8\nf 1//1 2//1 3\n");
    EXPECT_NEAR(mixed.meshes[0].normals[0].z, 1.0f, 1e-6);
}

TEST(ObjSyntax, PositionsAndNormalsWeldIntoMeshVertices) {
    // Vertex 1 is used with two normals: two mesh vertices; vertex 2 with one: one.
    const glance::Scene s = parse("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvn 0 0 1\nvn 0 0.6 0.8\n"
                                  "f 1//1 2//1 3//1\nf 2//1 4//1 3//1\nf 1//2 2//1 3//1\n");
    ASSERT_EQ(s.meshes.size(), 1u);
    EXPECT_EQ(s.meshes[0].positions.size(), 5u);
    EXPECT_EQ(s.triangle_count(), 3u);
}

TEST(ObjSyntax, ExtraVertexValuesAreAcceptedAndIgnored) {
    const glance::Scene s = parse("v 0 0 0 1\nv 1 0 0 0.5 0.2 0.3\nv 0 1 0 1 0.1 0.2 0.3\nf 1 2 3\n");
    ASSERT_EQ(s.triangle_count(), 1u);
    EXPECT_EQ(s.meshes[0].positions[1], glm::vec3(1, 0, 0));
}

TEST(ObjSyntax, StatementsGlanceDoesNotUseAreSkippedUnparsed) {
    // usemtl in a file without mtllib names no material (the render's own look); mtllib itself is
    // read now (test_obj_materials.cpp).
    const glance::Scene s = parse("usemtl x\ns off\ns 1\nl 1 2 abc\np 1 nan\nvp 1e99 x\nvw 0 99999999999999999999\n"
                                  "cstype bspline\ndeg 3\ncurv 0 1 1 2\nparm u 0 1\nend\nvx 1\nfo 1 2\nmtllibx 1\nusemtlx\n" +
                                  std::string(kTriangle) + "f 1 2 3\n");
    ASSERT_EQ(s.triangle_count(), 1u);
    EXPECT_EQ(s.meshes[0].material, -1);
    EXPECT_TRUE(s.materials.empty());
}

TEST(ObjSyntax, ObjectsAndGroupsStartMeshesNamedAsBefore) {
    const std::string tri = "f 1 2 3\n";
    const glance::Scene s = parse(std::string(kTriangle) + tri + "o first one \n" + tri + "g  b\tc \n" + tri +
                                  "o skipped\ng\n" + "o \n" + tri + "o x\ng y\n" + tri + "o z\n");
    ASSERT_EQ(s.meshes.size(), 5u);
    EXPECT_EQ(s.meshes[0].name, "") << "faces before any o/g";
    EXPECT_EQ(s.meshes[1].name, "first one ") << "o: the rest of the line";
    EXPECT_EQ(s.meshes[2].name, "b c") << "g: the names joined by one space";
    EXPECT_EQ(s.meshes[3].name, "") << "'g' with no blank after it is no group; 'o ' names nothing";
    EXPECT_EQ(s.meshes[4].name, "y") << "o/g without faces make no mesh";
}

TEST(ObjSyntax, ForwardReferencesAreCheckedAgainstTheWholeFile) {
    // tinyobjloader read faces before their vertices; glance still does, and checks them at the end.
    EXPECT_EQ(parse("f 1 2 3\n" + std::string(kTriangle)).triangle_count(), 1u);
    const std::string e = error_of_text("v 0 0 0\nf 1 2 4\nv 1 0 0\nv 0 1 0\n");
    EXPECT_EQ(e, "mem.obj:2: face refers to vertex 4, but the file has 3 vertices");
}

TEST(ObjSyntax, EmptyAndCommentOnlyFilesHaveNoMeshes) {
    EXPECT_TRUE(parse("").meshes.empty());
    EXPECT_TRUE(parse("\xEF\xBB\xBF").meshes.empty());
    EXPECT_TRUE(parse("# nothing\n\n   \n").meshes.empty());
    EXPECT_TRUE(parse(kTriangle).meshes.empty());
}

TEST(ObjPolygons, HugePolygonIsRefusedQuickly) {
    std::string text = std::string(kTriangle) + "f";
    for (int i = 0; i < 100000; ++i) text += i % 2 ? " 1" : " 2";
    const auto t0 = std::chrono::steady_clock::now();
    const std::string e = error_of_text(text + "\n");
    EXPECT_EQ(e, "mem.obj:4: polygon with 100000 corners (at most 256)");
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 2.0);
}

TEST(ObjPolygons, ConvexPolygonBecomesNMinus2TrianglesOfItsArea) {
    const int n = 200;
    std::vector<glm::dvec2> circle;
    for (int i = 0; i < n; ++i) {
        const double a = 2.0 * std::numbers::pi * i / n;
        circle.emplace_back(3.0 * std::cos(a), 3.0 * std::sin(a));
    }
    // In a tilted plane, so that the triangulation has to find the plane (Newell's normal).
    const glm::dvec3 u = glm::normalize(glm::dvec3(1, 1, 0)), v = glm::normalize(glm::dvec3(-1, 1, 2));
    const glance::Scene s = parse(polygon_obj(circle, {5, -2, 1}, u, v));
    EXPECT_EQ(s.triangle_count(), std::size_t(n - 2));
    EXPECT_EQ(s.report.degenerate_triangles, 0);
    bool facing = false;
    EXPECT_NEAR(total_area(s, glm::cross(u, v), facing), shoelace(circle), 1e-4 * shoelace(circle));
    EXPECT_TRUE(facing);
}

TEST(ObjPolygons, AtMost256Corners) {
    for (const int n : {256, 257}) {
        std::vector<glm::dvec2> circle;
        for (int i = 0; i < n; ++i)
            circle.emplace_back(std::cos(2.0 * std::numbers::pi * i / n), std::sin(2.0 * std::numbers::pi * i / n));
        const std::string text = polygon_obj(circle, {0, 0, 0}, {1, 0, 0}, {0, 1, 0});
        if (n == 256) {
            EXPECT_EQ(parse(text).triangle_count(), 254u);
        } else {
            EXPECT_EQ(error_of_text(text), "mem.obj:258: polygon with 257 corners (at most 256)");
        }
    }
}

TEST(ObjPolygons, ConcavePolygonsBecomeNMinus2TrianglesOfTheirArea) {
    std::vector<glm::dvec2> star, ell = {{0, 0}, {4, 0}, {4, 1}, {1, 1}, {1, 3}, {0, 3}};
    for (int i = 0; i < 20; ++i) {
        const double a = 2.0 * std::numbers::pi * i / 20, r = i % 2 ? 1.0 : 2.5;
        star.emplace_back(r * std::cos(a), r * std::sin(a));
    }
    // A comb: many reflex corners, ears only at the teeth.
    std::vector<glm::dvec2> comb = {{0, 0}, {10, 0}};
    for (int t = 4; t >= 0; --t) { // teeth over x in [2t + 0.5, 2t + 1.5], from the right
        comb.emplace_back(2 * t + 1.5, 1);
        comb.emplace_back(2 * t + 1.5, 3);
        comb.emplace_back(2 * t + 0.5, 3);
        comb.emplace_back(2 * t + 0.5, 1);
    }
    // A star-shaped polygon of 256 random radii: many reflex corners, at the corner limit.
    std::vector<glm::dvec2> random_star;
    std::mt19937 rng(7);
    for (int i = 0; i < 256; ++i) {
        const double a = 2.0 * std::numbers::pi * i / 256, r = 0.2 + 3.0 * double(rng() % 1000) / 1000.0;
        random_star.emplace_back(r * std::cos(a), r * std::sin(a));
    }
    const glm::dvec3 u = glm::normalize(glm::dvec3(0, 1, 1)), v = glm::normalize(glm::dvec3(1, 0, 0));
    for (const auto* pts : {&star, &ell, &comb, &random_star}) {
        for (const bool flip : {false, true}) {
            std::vector<glm::dvec2> p = *pts;
            if (flip) std::reverse(p.begin(), p.end()); // clockwise: the triangles face the other way
            const glance::Scene s = parse(polygon_obj(p, {0, 0, 0}, u, v));
            EXPECT_EQ(s.triangle_count(), p.size() - 2) << p.size() << " corners";
            bool facing = false;
            const double want = std::abs(shoelace(p));
            EXPECT_NEAR(total_area(s, (flip ? -1.0 : 1.0) * glm::cross(u, v), facing), want, 1e-6 * want) << p.size();
            EXPECT_TRUE(facing) << p.size();
        }
    }
}

TEST(ObjPolygons, ConcaveQuadIsSplitAlongItsInsideDiagonal) {
    // A dart: the shorter diagonal (R-L) runs outside it, so it is split along T-N instead.
    const glance::Scene s = parse("v 0.5 0 0\nv 0 3 0\nv -0.5 0 0\nv 0 1 0\nf 1 2 3 4\n");
    ASSERT_EQ(s.triangle_count(), 2u);
    bool facing = false;
    EXPECT_NEAR(total_area(s, {0, 0, 1}, facing), 1.0, 1e-6);
    EXPECT_TRUE(facing);
}

TEST(ObjPolygons, DegeneratePolygonsAreSkippedAndCounted) {
    // Collinear corners: no plane. Counted as the n - 2 triangles the polygon would have made.
    const glance::Scene s = parse("v 0 0 0\nv 1 0 0\nv 2 0 0\nv 3 0 0\nv 4 0 0\nv 0 1 0\nf 1 2 3 4 5\nf 1 2 6\n");
    EXPECT_EQ(s.triangle_count(), 1u);
    EXPECT_EQ(s.report.degenerate_triangles, 3);
    // A pentagon with a repeated corner still has its area.
    const glance::Scene r = parse("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 2 3 4\n");
    bool facing = false;
    EXPECT_NEAR(total_area(r, {0, 0, 1}, facing), 1.0, 1e-6);
}

TEST(ObjRegression, RegressionInputsAreErrorsOrScenesNeverCrashes) {
    int files = 0;
    for (const auto& e : std::filesystem::directory_iterator(std::string(GLANCE_TEST_DIR) + "/scene/regression")) {
        ++files;
        const std::string name = e.path().filename().string();
        try {
            const glance::Scene s = glance::parse_obj(test::read_bytes(e.path().string()), name);
            for (const glance::Mesh& m : s.meshes) {
                ASSERT_EQ(m.normals.size(), m.positions.size());
                for (const std::uint32_t i : m.indices) ASSERT_LT(i, m.positions.size());
            }
        } catch (const glance::Error& err) {
            EXPECT_EQ(std::string(err.what()).rfind(name + ":", 0), 0u) << err.what();
        }
    }
    EXPECT_GT(files, 0);
}

TEST(ObjRegression, MutatedFilesAreErrorsOrScenesNeverCrashes) {
    // A small deterministic fuzz over a file with every statement form (fuzz/ does this at length).
    const std::string seed = "\xEF\xBB\xBFv 0 0 0\nv 1 0 0 1\nv 1 1 0\nv 0 1 0\nv 0.5 2 0\nvt 0 0\nvt 1 0 0\nvn 0 0 1\n"
                             "o a\nf 1 2 3\nf 1/1 2/2 3/1 4/2\ng b c\nf -5//1 -4//1 -3//1 -2//1 -1//1\r\nf 1/1/1 3/2/1 4/1/1\r"
                             "s 1\nusemtl m\nl 1 2\n# end\n";
    std::string alphabet = "0123456789-+./ \t\n\r#eEfvtngo";
    alphabet += '\0';
    alphabet += '\xff';
    std::mt19937 rng(12345);
    int scenes = 0, errors = 0;
    for (int round = 0; round < 3000; ++round) {
        std::string t = seed;
        const int edits = 1 + int(rng() % 4);
        for (int k = 0; k < edits; ++k) {
            const std::size_t at = rng() % t.size();
            const char c = alphabet[rng() % alphabet.size()];
            switch (rng() % 3) {
            case 0: t[at] = c; break;
            case 1: t.insert(t.begin() + std::ptrdiff_t(at), c); break;
            default: t.erase(at, 1 + rng() % 3); break;
            }
            if (t.empty()) t = "v";
        }
        try {
            const glance::Scene s = parse(t);
            for (const glance::Mesh& m : s.meshes) {
                ASSERT_EQ(m.normals.size(), m.positions.size());
                for (const std::uint32_t i : m.indices) ASSERT_LT(i, m.positions.size());
            }
            ++scenes;
        } catch (const glance::Error& e) {
            ASSERT_EQ(std::string(e.what()).rfind("mem.obj:", 0), 0u) << e.what();
            ASSERT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
            ++errors;
        }
    }
    EXPECT_GT(scenes, 0);
    EXPECT_GT(errors, 0);
}
