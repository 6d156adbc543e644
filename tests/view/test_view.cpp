// `glance view` in a real window, under a private Xvfb server (Mesa's llvmpipe behind GLX):
// `--frames N --screenshot` against the headless `glance render --backend gl` of the same view
// (PSNR >= 40 dB, as the issue asks; they are in fact the same code and agree byte for byte),
// the note's panels on keys 1-4 against render with compare's blend and range, files dropped on
// the window (good ones load, bad ones leave a message and the view goes on), and the one-line
// errors. Without Xvfb a test skips, or fails where the environment variable CI is set.
#include "support.h"

#include <glance/image.h>
#include <glance/materials.h>
#include <glance/note_panels.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <limits>
#include <string>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

namespace {

using test::run_glance;
using test::RunResult;
using test::ScratchDir;

// One Xvfb for the whole suite, on a display number it picks itself (-displayfd): no race with
// other servers, or with the other test processes of a parallel ctest.
class Xvfb {
  public:
    Xvfb() {
        int fds[2];
        if (pipe(fds) != 0) return;
        pid_ = fork();
        if (pid_ == 0) {
            dup2(fds[1], 3);
            const int null = open("/dev/null", O_RDWR);
            dup2(null, 1);
            dup2(null, 2);
            execlp("Xvfb", "Xvfb", "-displayfd", "3", "-screen", "0", "1280x1024x24", "-nolisten", "tcp", static_cast<char*>(nullptr));
            _exit(127);
        }
        close(fds[1]);
        std::string number;
        char ch = 0;
        while (read(fds[0], &ch, 1) == 1 && ch != '\n') number += ch;
        close(fds[0]);
        if (!number.empty()) display_ = ":" + number;
    }
    ~Xvfb() {
        if (pid_ > 0) {
            kill(pid_, SIGTERM);
            waitpid(pid_, nullptr, 0);
        }
    }
    const std::string& display() const { return display_; }

  private:
    pid_t pid_ = -1;
    std::string display_;
};

const Xvfb& server() {
    static const Xvfb x;
    return x;
}

class View : public ::testing::Test {
  public:
    /// The glance program with environment changes for env(1) ("DISPLAY=:3 ", "-u DISPLAY ").
    static RunResult run_with_env(const std::string& env, const std::string& args) {
        ScratchDir d;
        const std::string cmd = "env " + env + "'" GLANCE_EXE "' " + args + " >'" + d / "out" + "' 2>'" + d / "err" + "' </dev/null";
        const int raw = std::system(cmd.c_str());
        RunResult r;
        r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
        r.out = test::read_bytes(d / "out");
        r.err = test::read_bytes(d / "err");
        return r;
    }
    /// glance view on the suite's display.
    RunResult view(const std::string& args) { return run_with_env("DISPLAY=" + server().display() + " ", "view " + args); }
    std::string path(const std::string& name) const { return dir / name; }

  protected:
    void SetUp() override {
        if (!server().display().empty()) return;
        if (std::getenv("CI")) FAIL() << "Xvfb could not be started (install xvfb); CI is set, so this fails";
        GTEST_SKIP() << "Xvfb could not be started (install xvfb)";
    }
    ScratchDir dir;
};

// 10 log10(peak² / MSE) over RGB, peak the reference's largest value.
double psnr(const glance::Image& ref, const glance::Image& img) {
    EXPECT_EQ(ref.width, img.width);
    EXPECT_EQ(ref.height, img.height);
    if (ref.width != img.width || ref.height != img.height) return 0.0;
    double peak = 0, se = 0;
    for (int y = 0; y < ref.height; ++y)
        for (int x = 0; x < ref.width; ++x)
            for (int c = 0; c < 3; ++c) {
                const double a = ref.at(x, y)[c], b = img.at(x, y)[c];
                peak = std::max(peak, a);
                se += (a - b) * (a - b);
            }
    const double mse = se / (3.0 * ref.width * ref.height);
    return mse == 0 ? std::numeric_limits<double>::infinity() : 10.0 * std::log10(peak * peak / mse);
}

// The screenshot of `view ARGS` against `render --backend gl RENDER_ARGS`, both PFM.
void expect_same_view(View& t, const std::string& view_args, const std::string& render_args, const std::string& name) {
    const std::string shot = t.path("view-" + name + ".pfm"), ref = t.path("render-" + name + ".pfm");
    const RunResult v = t.view(view_args + " --frames 12 --screenshot '" + shot + "' -q");
    ASSERT_EQ(v.status, 0) << v.err;
    const RunResult r = run_glance("render " + render_args + " --backend gl -o '" + ref + "' -q");
    ASSERT_EQ(r.status, 0) << r.err;
    const double db = psnr(glance::load_image(ref), glance::load_image(shot));
    ::testing::Test::RecordProperty("psnr_db_" + name, std::isinf(db) ? "inf" : std::to_string(db));
    EXPECT_GE(db, 40.0) << name;
}

} // namespace

TEST_F(View, FramesScreenshotIsTheHeadlessRender) {
    const std::string common = "--size 320x240 --spp 4";
    expect_same_view(*this, "teapot " + common, "teapot " + common, "teapot");
    expect_same_view(*this, "sphere --blend exact --shadows " + common, "sphere --blend exact --shadows " + common, "sphere");
    const std::string look = "--material gold --background 0.2,0.3,0.4 --exposure 1 --env-rotate 30 --fov 30 --camera-pos 1,2,4";
    expect_same_view(*this, "torus " + look + " --size 257x131 --spp 1", "torus " + look + " --size 257x131 --spp 1", "torus");
}

TEST_F(View, PngScreenshotIsRendersPng) {
    // PNG: the same exposure, tone map and sRGB encoding as render's writer, byte for byte.
    const std::string shot = dir / "view.png", ref = dir / "render.png";
    const std::string args = "teapot --size 200x160 --spp 2 --tonemap reinhard --exposure -1";
    ASSERT_EQ(view(args + " --frames 5 --screenshot '" + shot + "' -q").status, 0);
    ASSERT_EQ(run_glance("render " + args + " --backend gl -o '" + ref + "' -q").status, 0);
    const glance::Image a = glance::load_image(shot), b = glance::load_image(ref);
    EXPECT_EQ(a.pixels, b.pixels);
}

TEST_F(View, KeysOneToFourAreTheNotesPanels) {
    const auto panels = glance::note_panels(glance::Material{});
    for (int i = 0; i < 4; ++i) {
        const glance::NotePanel& p = panels[std::size_t(i)];
        const std::string range = p.range == glance::EnvRange::Ldr ? "ldr" : "hdr";
        expect_same_view(*this, "teapot --size 160x120 --spp 1 --keys " + std::to_string(i + 1),
                         "teapot --size 160x120 --spp 1 --blend " + glance::to_string(p.fresnel) + " --env-range " + range,
                         "panel" + std::to_string(i + 1));
    }
}

TEST_F(View, DroppedFilesLoadAndBadOnesLeaveTheViewAsItWas) {
    // A map and a model dropped: the view is that model, framed afresh, under that map.
    glance::Image map(64, 32, 3);
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 64; ++x)
            for (int c = 0; c < 3; ++c) map.at(x, y)[c] = 0.2f + 0.6f * float((x / 8 + y / 8 + c) % 2) + (x == 20 && y == 8 ? 500.0f : 0.0f);
    const std::string hdr = dir / "checker.hdr";
    glance::write_image(hdr, map);
    expect_same_view(*this, "teapot --size 160x120 --spp 1 --drop '" + hdr + "' --drop sphere",
                     "sphere --env '" + hdr + "' --size 160x120 --spp 1", "dropped");

    // Bad drops: a message naming each file, exit 0, and the view as it was.
    const std::string text = dir / "notes.txt", broken = dir / "broken.obj", shot = dir / "bad.pfm", ref = dir / "ref.pfm";
    test::write_bytes(text, "not a model");
    test::write_bytes(broken, "v 1 2\nf 1 2 9\n");
    const RunResult v = view("teapot --size 160x120 --spp 1 --drop '" + text + "' --drop '" + broken + "' --drop '" + dir / "missing.exr" +
                             "' --frames 4 --screenshot '" + shot + "'");
    ASSERT_EQ(v.status, 0) << v.err;
    EXPECT_NE(v.err.find(text + ": not a model"), std::string::npos) << v.err;
    EXPECT_NE(v.err.find(broken), std::string::npos) << v.err;
    EXPECT_NE(v.err.find("missing.exr"), std::string::npos) << v.err;
    ASSERT_EQ(run_glance("render teapot --size 160x120 --spp 1 --backend gl -o '" + ref + "' -q").status, 0);
    EXPECT_EQ(glance::load_image(shot).pixels, glance::load_image(ref).pixels);
}

TEST_F(View, SharedDataBunnyUnderCity) {
    const std::string bunny = test::shared_data("mesh/bunny.obj"), city = test::shared_data("env/city.hdr");
    if (!std::filesystem::exists(bunny) || !std::filesystem::exists(city)) GTEST_SKIP() << "no ../shared/data";
    const std::string args = "'" + bunny + "' --env '" + city + "' --size 320x240 --spp 2";
    expect_same_view(*this, args, args, "bunny_city");
}

TEST(ViewErrors, NoDisplayIsOneLineAndExitOne) {
    const RunResult r = View::run_with_env("-u DISPLAY -u WAYLAND_DISPLAY ", "view teapot --size 64x64");
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("glance: error: view: no window can be opened"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

TEST(ViewErrors, OptionsAreCheckedBeforeAWindowOpens) {
    const auto err_of = [](const std::string& args) {
        const RunResult r = View::run_with_env("-u DISPLAY -u WAYLAND_DISPLAY ", "view " + args);
        EXPECT_EQ(r.status, 1) << args;
        return r.err;
    };
    EXPECT_NE(err_of("--frames 3").find("--frames: give --screenshot FILE too"), std::string::npos);
    EXPECT_NE(err_of("--keys 9").find("--keys: '9' is not one of"), std::string::npos);
    EXPECT_NE(err_of("--spin 1000").find("--spin"), std::string::npos);
    EXPECT_NE(err_of("--frames 2 --screenshot x.txt").find("x.txt"), std::string::npos);
    EXPECT_NE(err_of("--ior 0").find("--ior"), std::string::npos);
    EXPECT_NE(err_of("nosuch.obj").find("nosuch.obj"), std::string::npos);
}
