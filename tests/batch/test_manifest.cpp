// The manifest (glance/batch/manifest.h): records read back as written, the last one of an id
// its state, a torn last line (a run killed while writing it) dropped and cut, never a corrupt one.
#include "support.h"

#include "glance/batch/manifest.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace {
glance::ManifestRecord record(const std::string& id, const std::string& status) {
    glance::ManifestRecord r;
    r.id = id, r.status = status, r.parameters = R"({"model":"teapot","settings":{"spp":4.0}})";
    r.outputs = {{"a.png", std::string(64, 'a')}, {"a.exr", std::string(64, 'b')}};
    r.timings = {{"render", 0.5}, {"total", 0.75}};
    if (status == "failed") r.error = "job.toml:3: ior: 0 is outside [0.001, 1000]";
    return r;
}
} // namespace

TEST(BatchManifest, RecordsReadBackAndTheLastOfAnIdIsItsState) {
    test::ScratchDir dir;
    {
        glance::ManifestWriter w(dir / "m.jsonl");
        w.append(record("x", "failed"));
        w.append(record("y", "ok"));
        w.append(record("x", "ok"));
    }
    const auto m = glance::read_manifest(dir / "m.jsonl");
    ASSERT_EQ(m.size(), 2u);
    EXPECT_EQ(m.at("x").status, "ok");
    EXPECT_EQ(m.at("x").error, "");
    ASSERT_EQ(m.at("y").outputs.size(), 2u);
    EXPECT_EQ(m.at("y").outputs[1].path, "a.exr");
    EXPECT_EQ(m.at("y").parameters, R"({"model":"teapot","settings":{"spp":4.0}})");
    const std::string text = test::read_bytes(dir / "m.jsonl");
    EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 3) << "one line per record";
    EXPECT_TRUE(glance::read_manifest(dir / "none.jsonl").empty());
}

TEST(BatchManifest, ATornLastLineIsIgnoredThenCutBeforeTheNextRecord) {
    test::ScratchDir dir;
    const std::string whole = glance::manifest_line(record("x", "ok")) + "\n";
    const std::string torn = glance::manifest_line(record("y", "ok")).substr(0, 40);
    test::write_bytes(dir / "m.jsonl", whole + torn);
    EXPECT_EQ(glance::read_manifest(dir / "m.jsonl").size(), 1u);
    {
        glance::ManifestWriter w(dir / "m.jsonl");
        w.append(record("z", "failed"));
    }
    EXPECT_EQ(test::read_bytes(dir / "m.jsonl"), whole + glance::manifest_line(record("z", "failed")) + "\n");
    const auto m = glance::read_manifest(dir / "m.jsonl");
    EXPECT_EQ(m.size(), 2u);
    EXPECT_EQ(m.at("z").error, "job.toml:3: ior: 0 is outside [0.001, 1000]");
}

TEST(BatchManifest, ACorruptLineIsAnErrorNamingIt) {
    test::ScratchDir dir;
    test::write_bytes(dir / "m.jsonl", glance::manifest_line(record("x", "ok")) + "\n{not json\n");
    const std::string e = test::error_of([&] { glance::read_manifest(dir / "m.jsonl"); });
    EXPECT_EQ(e.substr(0, e.find(" (")), dir / "m.jsonl" + ":2: not a manifest record");
}
