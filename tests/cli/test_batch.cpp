// glance batch (docs/BATCH.md) end to end: the shipped example jobs, resume, a failed item among
// good ones, the same bytes whatever the thread count, and a run killed by SIGKILL then rerun.
#include "support.h"

#include "glance/batch/manifest.h"
#include "glance/image/image.h"
#include "glance/io/sha256.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <map>
#include <sstream>
#include <spawn.h>
#include <sys/wait.h>
#include <thread>

extern char** environ;

namespace {

namespace fs = std::filesystem;

const std::string kJobs = std::string(GLANCE_TEST_DIR) + "/../examples/jobs/";

// Every output file of a run (not the manifest) by its name, as bytes.
std::map<std::string, std::string> outputs_of(const fs::path& dir) {
    std::map<std::string, std::string> out;
    for (const auto& e : fs::recursive_directory_iterator(dir))
        if (e.is_regular_file() && e.path().filename() != "manifest.jsonl") out[fs::relative(e.path(), dir).string()] = test::read_bytes(e.path());
    return out;
}

// The statuses of the records of the manifest's lines from line `from` on (0: all).
std::map<std::string, int> statuses(const std::string& manifest, std::size_t from = 0) {
    std::map<std::string, int> count;
    std::istringstream lines(test::read_bytes(manifest));
    std::string line;
    for (std::size_t n = 0; std::getline(lines, line); ++n) {
        if (n < from) continue;
        // The record's "status":"WORD" (std::regex trips GCC 12's -Wmaybe-uninitialized under the
        // sanitizer build's -O1).
        const std::string key = "\"status\":\"";
        const std::size_t at = line.find(key);
        if (at == std::string::npos) continue;
        const std::size_t begin = at + key.size(), end = line.find('"', begin);
        if (end != std::string::npos) ++count[line.substr(begin, end - begin)];
    }
    return count;
}

std::size_t line_count(const std::string& path) {
    const std::string text = test::read_bytes(path);
    return std::size_t(std::count(text.begin(), text.end(), '\n'));
}

} // namespace

TEST(Batch, TheTurntableExampleWrites24FramesWithDepthAndNormalLayers) {
    test::ScratchDir dir;
    const test::RunResult r = test::run_glance("batch '" + kJobs + "turntable.toml' -q -o '" + dir.path.string() + "'");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.err.find("24 items: 24 rendered, 0 skipped (up to date), 0 failed"), std::string::npos) << r.err;
    const std::map<std::string, std::string> files = outputs_of(dir.path);
    ASSERT_EQ(files.size(), 48u);
    const glance::Image first = glance::load_image(dir / "teapot_default_default_0000.png");
    EXPECT_EQ(first.width, 256);
    EXPECT_EQ(first.height, 256);
    const std::vector<unsigned char> exr(files.at("teapot_default_default_0023.exr").begin(), files.at("teapot_default_default_0023.exr").end());
    const std::vector<std::string> channels = glance::exr_channel_names(exr, "frame 23");
    for (const char* c : {"depth.Z", "normal.X", "normal.Y", "normal.Z"})
        EXPECT_NE(std::find(channels.begin(), channels.end(), c), channels.end()) << c;
    EXPECT_NE(files.at("teapot_default_default_0000.png"), files.at("teapot_default_default_0006.png")) << "the table turns";
    // The manifest holds every output's SHA-256.
    const auto manifest = glance::read_manifest(dir / "manifest.jsonl");
    ASSERT_EQ(manifest.size(), 24u);
    const glance::ManifestRecord& r0 = manifest.at("teapot/default/default/turntable/0000");
    ASSERT_EQ(r0.outputs.size(), 2u);
    const std::string& png = files.at(r0.outputs[0].path);
    EXPECT_EQ(r0.outputs[0].sha256, glance::sha256_hex({reinterpret_cast<const unsigned char*>(png.data()), png.size()}));
}

// The sweep's gold under exact Fresnel is `glance render`'s image of the same options, pixel for pixel.
TEST(Batch, TheSweepExampleIsFourMaterialsTimesThreeFormsAsRenderWouldDrawThem) {
    test::ScratchDir dir;
    const test::RunResult r = test::run_glance("batch '" + kJobs + "sweep.toml' -q -o '" + dir.path.string() + "'");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(outputs_of(dir.path).size(), 12u);
    ASSERT_EQ(test::run_glance("render sphere --material gold --blend exact --size 160x160 --spp 4 -q -o '" + (dir / "render.png") + "'").status, 0);
    const glance::Image batch = glance::load_image(dir / "sphere_default_gold-exact_0000.png");
    const glance::Image render = glance::load_image(dir / "render.png");
    EXPECT_EQ(batch.pixels, render.pixels);
}

TEST(Batch, ListPrintsTheItemsAndOnlySelectsThemRenderingNothing) {
    test::ScratchDir dir;
    const test::RunResult r = test::run_glance("batch '" + kJobs + "sweep.toml' --list --only '*/gold-*' -o '" + dir.path.string() + "'");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 3);
    EXPECT_NE(r.out.find("sphere/default/gold-exact/camera/0000\t" + (dir / "sphere_default_gold-exact_0000.png")), std::string::npos) << r.out;
    EXPECT_EQ(dir.file_count(), 0u) << "--list renders nothing";
    const test::RunResult none = test::run_glance("batch '" + kJobs + "sweep.toml' --only 'nothing*' -o '" + dir.path.string() + "'");
    EXPECT_EQ(none.status, 1);
    EXPECT_NE(none.err.find("--only: 'nothing*' matches no item"), std::string::npos) << none.err;
}

TEST(Batch, AJobFileErrorIsOneLineNamingItsLine) {
    test::ScratchDir dir;
    test::write_bytes(dir / "job.toml", "size = [64, 64]\n\n[[looks]]\nname = \"a\"\nspp = \"many\"\n");
    const test::RunResult r = test::run_glance("batch job.toml", dir.path.string());
    EXPECT_EQ(r.status, 1);
    EXPECT_EQ(r.err, "glance: error: job.toml:5: spp: 'many' is not a whole number\n");
    EXPECT_FALSE(fs::exists(dir / "job")) << "nothing is made for a job that cannot run";
}

// A rerun renders only what is missing or not as recorded, with the same bytes.
TEST(Batch, ARerunRendersOnlyTheDeletedOrChangedOutputsWithTheSameBytes) {
    test::ScratchDir dir;
    const std::string run = "batch '" + kJobs + "sweep.toml' -q -o '" + dir.path.string() + "'";
    ASSERT_EQ(test::run_glance(run).status, 0);
    const std::map<std::string, std::string> before = outputs_of(dir.path);
    fs::remove(dir / "sphere_default_glass-schlick_0000.png");
    test::write_bytes(dir / "sphere_default_water-exact_0000.png", "not the image");
    const std::size_t lines = line_count(dir / "manifest.jsonl");
    const test::RunResult r = test::run_glance(run);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.err.find("12 items: 2 rendered, 10 skipped (up to date), 0 failed"), std::string::npos) << r.err;
    EXPECT_EQ((statuses(dir / "manifest.jsonl", lines)), (std::map<std::string, int>{{"ok", 2}, {"skipped", 10}}));
    EXPECT_EQ(outputs_of(dir.path), before);
    // A third run has nothing to do.
    EXPECT_NE(test::run_glance(run).err.find("0 rendered, 12 skipped"), std::string::npos);
}

// A bad look and a missing model fail their items, with their messages; the others go on.
TEST(Batch, FailedItemsAreRecordedAndNamedWhileTheOthersRender) {
    test::ScratchDir dir;
    test::write_bytes(dir / "job.toml", R"(size = [48, 48]
models = ["sphere", "missing.obj"]
[[looks]]
name = "plain"
[[looks]]
name = "bad"
ior = 0
)");
    const test::RunResult r = test::run_glance("batch job.toml -q -o out", dir.path.string());
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("4 items: 1 rendered, 0 skipped (up to date), 3 failed: sphere/default/bad/camera/0000, "
                         "missing/default/plain/camera/0000, missing/default/bad/camera/0000"),
              std::string::npos)
        << r.err;
    EXPECT_TRUE(fs::exists(dir / "out/sphere_default_plain_0000.png"));
    const auto m = glance::read_manifest(dir / "out/manifest.jsonl");
    EXPECT_EQ(m.at("sphere/default/bad/camera/0000").error, "job.toml:7: ior: 0 is outside [0.001, 1000]");
    EXPECT_EQ(m.at("missing/default/plain/camera/0000").status, "failed");
    EXPECT_NE(m.at("missing/default/plain/camera/0000").error.find("missing.obj"), std::string::npos);
    EXPECT_TRUE(m.at("missing/default/plain/camera/0000").outputs.empty());
}

TEST(Batch, OutputsAreTheSameBytesWhateverTheThreadCount) {
    test::ScratchDir dir;
    const std::string job = "batch '" + kJobs + "turntable.toml' -q --only '*/000[0-5]' ";
    ASSERT_EQ(test::run_glance(job + "--threads 1 -o '" + (dir / "one") + "'").status, 0);
    ASSERT_EQ(test::run_glance(job + "--threads 3 -o '" + (dir / "three") + "'").status, 0);
    const std::map<std::string, std::string> one = outputs_of(dir / "one"), three = outputs_of(dir / "three");
    EXPECT_EQ(one.size(), 12u);
    EXPECT_EQ(one, three);
}

// SIGKILL in the middle of a job, then a rerun: the manifest's lines all whole, no temporary file
// left, and every output the bytes of an uninterrupted run.
TEST(Batch, ARunKilledMidJobThenRerunGivesTheBytesOfAnUninterruptedRun) {
    test::ScratchDir dir;
    const std::string whole = dir / "whole", killed = dir / "killed";
    ASSERT_EQ(test::run_glance("batch '" + kJobs + "turntable.toml' -q -o '" + whole + "'").status, 0);
    std::vector<std::string> args = {GLANCE_EXE, "batch", kJobs + "turntable.toml", "-q", "-o", killed};
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    pid_t pid = 0;
    ASSERT_EQ(posix_spawn(&pid, GLANCE_EXE, nullptr, nullptr, argv.data(), environ), 0);
    // Killed once a few items are recorded: mid-job, most likely mid-frame or mid-write.
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (line_count(killed + "/manifest.jsonl") < 5 && std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    kill(pid, SIGKILL);
    int status = 0;
    waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status)) << "killed before it finished";
    EXPECT_NO_THROW(glance::read_manifest(killed + "/manifest.jsonl"));
    const test::RunResult rerun = test::run_glance("batch '" + kJobs + "turntable.toml' -q -o '" + killed + "'");
    ASSERT_EQ(rerun.status, 0) << rerun.err;
    EXPECT_EQ(outputs_of(killed), outputs_of(whole)) << "no temporary file, every output as an uninterrupted run's";
    EXPECT_EQ(glance::read_manifest(killed + "/manifest.jsonl").size(), 24u);
}

// docs/BATCH.md lists every key of a job file: the table glance batch --keys prints.
TEST(Batch, TheDocsListEveryKeyAsBatchKeysPrintsThem) {
    const test::RunResult keys = test::run_glance("batch --keys");
    ASSERT_EQ(keys.status, 0);
    EXPECT_NE(keys.out.find("| `ior` | number | `1.5` |"), std::string::npos) << keys.out;
    const std::string doc = test::read_bytes(std::string(GLANCE_TEST_DIR) + "/../docs/BATCH.md");
    EXPECT_NE(doc.find(keys.out), std::string::npos) << "docs/BATCH.md's key table is not glance batch --keys's output:\n" << keys.out;
}

// Two models under one map at two turns, in two looks (one of them the 8-bit map) and three
// orbit views: each model is loaded and its BVH built once, the map loaded once.
TEST(Batch, EachModelAndMapIsLoadedOnceForAllTheirItems) {
    test::ScratchDir dir;
    test::write_bytes(dir / "job.toml", R"(size = [48, 48]
spp = 1
models = ["sphere", "torus"]
maps = [{ path = "default", name = "sky", rotations = [0, 90] }]
[[looks]]
name = "plain"
[[looks]]
name = "ldr"
env_range = "ldr"
[[cameras]]
orbit = 3
hemisphere = true
)");
    const test::RunResult r = test::run_glance("batch job.toml -q -o out", dir.path.string());
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.err.find("24 items: 24 rendered"), std::string::npos) << r.err;
    const std::string manifest = test::read_bytes(dir / "out/manifest.jsonl");
    const auto count = [&](const std::string& word) {
        std::size_t n = 0;
        for (std::size_t at = manifest.find(word); at != std::string::npos; at = manifest.find(word, at + 1)) ++n;
        return n;
    };
    EXPECT_EQ(count("\"load_model\""), 2u);
    EXPECT_EQ(count("\"bvh\""), 2u);
    EXPECT_EQ(count("\"load_env\""), 1u);
    EXPECT_NE(test::read_bytes(dir / "out/torus_sky-r0_plain_0000.png"), test::read_bytes(dir / "out/torus_sky-r90_plain_0000.png"));
    EXPECT_NE(test::read_bytes(dir / "out/torus_sky-r0_plain_0001.png"), test::read_bytes(dir / "out/torus_sky-r0_plain_0002.png"))
        << "the orbit's views differ";
}

// A map turned by the job, made from the map loaded once, is the map glance render turns.
TEST(Batch, AMapTurnedByTheJobRendersAsRenderTurnsIt) {
    test::ScratchDir dir;
    test::write_bytes(dir / "job.toml", R"(size = [64, 48]
spp = 1
models = ["torus"]
maps = [{ path = "default", name = "sky", rotations = [90] }]
[[looks]]
name = "hdr"
[[looks]]
name = "ldr"
env_range = "ldr"
)");
    ASSERT_EQ(test::run_glance("batch job.toml -q -o out", dir.path.string()).status, 0);
    for (const std::string range : {"hdr", "ldr"}) {
        ASSERT_EQ(test::run_glance("render torus --env-rotate 90 --env-range " + range + " --size 64x48 --spp 1 -q -o " + range + ".png",
                                   dir.path.string())
                      .status,
                  0);
        EXPECT_EQ(glance::load_image(dir / ("out/torus_sky-r90_" + range + "_0000.png")).pixels, glance::load_image(dir / (range + ".png")).pixels)
            << range;
    }
}

// An edited job renders again the items whose parameters changed, and only those.
TEST(Batch, ARerunOfAnEditedJobRendersTheItemsItChanged) {
    test::ScratchDir dir;
    const std::string job = "size = [32, 32]\nmodels = [\"sphere\"]\n[[looks]]\nname = \"a\"\nior = 1.3\n[[looks]]\nname = \"b\"\nior = ";
    test::write_bytes(dir / "job.toml", job + "1.5\n");
    ASSERT_EQ(test::run_glance("batch job.toml -q -o out", dir.path.string()).status, 0);
    const std::string before = test::read_bytes(dir / "out/sphere_default_b_0000.png");
    test::write_bytes(dir / "job.toml", job + "2.4\n");
    const test::RunResult r = test::run_glance("batch job.toml -q -o out --threads 2", dir.path.string());
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.err.find("2 items: 1 rendered, 1 skipped"), std::string::npos) << r.err << " (--threads changes no parameter)";
    EXPECT_NE(test::read_bytes(dir / "out/sphere_default_b_0000.png"), before);
}
