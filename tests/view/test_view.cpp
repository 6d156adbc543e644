// `glance view` in a real window, under a private Xvfb server (Mesa's llvmpipe behind GLX):
// `--frames N --screenshot` against the headless `glance render --backend gl` of the same view
// (PSNR >= 40 dB, as the issue asks; they are in fact the same code and agree byte for byte),
// the note's panels on keys 1-4 against render with compare's blend and range, files dropped on
// the window (good ones load, bad ones leave a message and the view goes on), and the one-line
// errors; failed drops of every kind leave the screenshot byte for byte as it was and fail a
// scripted run, a FIFO dropped does not hang it, a screenshot is never written over a file the
// model named, and a quick drag turns the camera as its events say (the viewer run in this
// process, its drag injected through the input handlers). Without Xvfb a test skips, or fails
// where the environment variable CI is set.
#include "support.h"
#include "view/orbit.h"
#include "view/viewer.h"

#include <glance/env/env.h>
#include <glance/image/image.h>
#include <glance/fresnel/materials.h>
#include <glance/render/note_panels.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <limits>
#include <string>

#include <fcntl.h>
#include <sys/stat.h>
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
    /// Under timeout(1): a view that hangs (a FIFO read on the window's thread) fails with 124.
    static RunResult run_with_env(const std::string& env, const std::string& args) {
        ScratchDir d;
        const std::string cmd = "timeout -k 5 120 env " + env + "'" GLANCE_EXE "' " + args + " >'" + d / "out" +
                                "' 2>'" + d / "err" + "' </dev/null";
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
    // The reference, headless: under the sanitizers without LeakSanitizer's exit scan, which
    // here crashes in LSan itself ("Tracer caught signal 11", reading a dynamic-TLS block of a
    // Mesa module at 0x1440: GCC 12's runtime on glibc 2.36), and only when this process starts
    // it. The leaks of the GL backend stay checked in process (tests/gl) and by the view above.
    const char* asan = std::getenv("ASAN_OPTIONS");
    const RunResult r = View::run_with_env("ASAN_OPTIONS=" + std::string(asan ? asan : "") + ":detect_leaks=0 ",
                                           "render " + render_args + " --backend gl -o '" + ref + "' -q");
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

    // Bad drops: a message naming each file, the view as it was, and exit 1 (a scripted step
    // failed, though the screenshot after it was written).
    const std::string text = dir / "notes.txt", broken = dir / "broken.obj", shot = dir / "bad.pfm", ref = dir / "ref.pfm";
    test::write_bytes(text, "not a model");
    test::write_bytes(broken, "v 1 2\nf 1 2 9\n");
    const RunResult v = view("teapot --size 160x120 --spp 1 --drop '" + text + "' --drop '" + broken + "' --drop '" + dir / "missing.exr" +
                             "' --frames 4 --screenshot '" + shot + "'");
    ASSERT_EQ(v.status, 1) << v.err;
    EXPECT_NE(v.err.find(text + ": not a model"), std::string::npos) << v.err;
    EXPECT_NE(v.err.find(broken), std::string::npos) << v.err;
    EXPECT_NE(v.err.find("missing.exr"), std::string::npos) << v.err;
    ASSERT_EQ(run_glance("render teapot --size 160x120 --spp 1 --backend gl -o '" + ref + "' -q").status, 0);
    EXPECT_EQ(glance::load_image(shot).pixels, glance::load_image(ref).pixels);
}

// Files a drop must refuse whole, each of another failure kind (glance/gl/gl.h: the renderer's
// limits; the viewer's own: a file that is not a regular file).
struct BadFiles {
    std::string many_materials, wide_texture, wide_map, fifo;
};

// m.obj drawing 257 materials (one face each); a model whose texture is one texel wider than
// llvmpipe's GL_MAX_TEXTURE_SIZE (16384); a map as wide; a FIFO with no writer.
BadFiles make_bad_files(const View& t) {
    BadFiles f{t.path("many.obj"), t.path("wide.obj"), t.path("wide.pfm"), t.path("fifo.hdr")};
    std::string obj = "mtllib many.mtl\n", mtl;
    for (int i = 0; i < 257; ++i) {
        const float x = float(i % 16), y = float(i / 16);
        obj += "v " + std::to_string(x) + " " + std::to_string(y) + " 0\nv " + std::to_string(x + 0.9f) + " " +
               std::to_string(y) + " 0\nv " + std::to_string(x) + " " + std::to_string(y + 0.9f) + " 0\n";
        obj += "usemtl m" + std::to_string(i) + "\nf " + std::to_string(3 * i + 1) + " " + std::to_string(3 * i + 2) +
               " " + std::to_string(3 * i + 3) + "\n";
        mtl += "newmtl m" + std::to_string(i) + "\nKd " + std::to_string(float(i % 7) / 7.0f) + " 0.5 0.5\n";
    }
    test::write_bytes(f.many_materials, obj);
    test::write_bytes(t.path("many.mtl"), mtl);
    glance::Image wide(16385, 1, 3);
    for (std::size_t i = 0; i < wide.pixels.size(); ++i) wide.pixels[i] = float(i % 5) / 5.0f;
    glance::write_image(t.path("wide.png"), wide);
    test::write_bytes(t.path("wide.mtl"), "newmtl w\nmap_Kd wide.png\n");
    test::write_bytes(f.wide_texture,
                      "mtllib wide.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nusemtl w\nf 1/1 2/2 3/3\n");
    glance::Image map(16385, 2, 3);
    for (std::size_t i = 0; i < map.pixels.size(); ++i) map.pixels[i] = 0.3f + float(i % 11) / 11.0f;
    glance::write_image(f.wide_map, map);
    EXPECT_EQ(mkfifo(f.fifo.c_str(), 0600), 0);
    return f;
}

// Each bad file dropped, then --frames and --screenshot: the file named, exit 1, and the
// screenshot byte for byte the one without the drop (the scene, the map and the picture as they
// were). The FIFO is refused without being opened: the run does not hang (timeout: 124).
TEST_F(View, EachFailedDropLeavesTheScreenshotAsItWas) {
    const BadFiles bad = make_bad_files(*this);
    const std::string args = "teapot --size 96x72 --spp 2 --shadows -q --frames 4";
    const std::string ref = path("ref.pfm");
    const RunResult r = view(args + " --screenshot '" + ref + "'");
    ASSERT_EQ(r.status, 0) << r.err;
    const glance::Image before = glance::load_image(ref);
    int n = 0;
    for (const std::string& file : {bad.many_materials, bad.wide_texture, bad.wide_map, bad.fifo}) {
        SCOPED_TRACE(file);
        const std::string shot = path("shot" + std::to_string(n++) + ".pfm");
        const RunResult v = view(args + " --drop '" + file + "' --screenshot '" + shot + "'");
        EXPECT_EQ(v.status, 1) << v.err;
        EXPECT_NE(v.err.find(file), std::string::npos) << v.err;
        ASSERT_TRUE(std::filesystem::exists(shot)) << v.err;
        EXPECT_EQ(glance::load_image(shot).pixels, before.pixels) << v.err;
    }
    // What each refusal says.
    const auto err_of = [&](const std::string& file) {
        return view("teapot --size 32x24 --spp 1 --drop '" + file + "' --frames 2 --screenshot '" + path("x.pfm") + "'")
            .err;
    };
    EXPECT_NE(err_of(bad.many_materials).find("257 materials"), std::string::npos);
    EXPECT_NE(err_of(bad.wide_texture).find("wide.png"), std::string::npos);
    EXPECT_NE(err_of(bad.wide_map).find("16385x2"), std::string::npos);
    EXPECT_NE(err_of(bad.fifo).find("fifo.hdr: is a FIFO; only a regular file can be dropped"), std::string::npos);
}

// A scripted run whose step failed exits 1 even when every later step succeeds: a bad drop,
// then a good one and the screenshot (which is the good drop's view).
TEST_F(View, AFailedScriptedStepFailsTheRun) {
    const std::string broken = path("broken.obj"), shot = path("s.pfm"), ref = path("ref.pfm");
    test::write_bytes(broken, "v 1 2\nf 1 2 9\n");
    const RunResult v = view("teapot --size 64x48 --spp 1 -q --drop '" + broken +
                             "' --drop sphere --frames 3 --screenshot '" + shot + "'");
    EXPECT_EQ(v.status, 1) << v.err;
    ASSERT_EQ(view("sphere --size 64x48 --spp 1 -q --frames 3 --screenshot '" + ref + "'").status, 0);
    EXPECT_EQ(glance::load_image(shot).pixels, glance::load_image(ref).pixels);
    // Without a failed step, the same script exits 0.
    EXPECT_EQ(view("teapot --size 64x48 --spp 1 -q --drop sphere --frames 3 --screenshot '" + shot + "'").status, 0);
}

// A screenshot is refused over any file the view was made from: after a drop, a texture the
// dropped model named, and the dropped map; the file is left as it was.
TEST_F(View, ScreenshotsAreNeverWrittenOverAnInput) {
    glance::Image tex(4, 4, 3);
    for (std::size_t i = 0; i < tex.pixels.size(); ++i) tex.pixels[i] = float(i % 3) / 2.0f;
    const std::string png = path("tex.png"), map = path("map.pfm");
    glance::write_image(png, tex);
    glance::write_image(map, tex);
    test::write_bytes(path("m.mtl"), "newmtl t\nmap_Kd tex.png\n");
    test::write_bytes(path("m.obj"),
                      "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nusemtl t\nf 1/1 2/2 3/3\n");
    const std::string png_bytes = test::read_bytes(png), map_bytes = test::read_bytes(map);
    const RunResult dropped =
        view("teapot --size 32x24 --spp 1 --drop '" + path("m.obj") + "' --frames 2 --screenshot '" + png + "'");
    EXPECT_EQ(dropped.status, 1) << dropped.err;
    EXPECT_NE(dropped.err.find("tex.png"), std::string::npos) << dropped.err;
    EXPECT_TRUE(test::read_bytes(png) == png_bytes) << "tex.png was replaced";
    const RunResult key = view("teapot --size 32x24 --spp 1 --drop '" + path("m.obj") +
                               "' --keys s --frames 2 --screenshot '" + png + "'");
    EXPECT_EQ(key.status, 1) << key.err;
    EXPECT_TRUE(test::read_bytes(png) == png_bytes) << "tex.png was replaced";
    const RunResult given = view("'" + path("m.obj") + "' --size 32x24 --spp 1 --frames 2 --screenshot '" + png + "'");
    EXPECT_EQ(given.status, 1) << given.err;
    EXPECT_TRUE(test::read_bytes(png) == png_bytes) << "tex.png was replaced";
    const RunResult env =
        view("teapot --size 32x24 --spp 1 --drop '" + map + "' --frames 2 --screenshot '" + map + "'");
    EXPECT_EQ(env.status, 1) << env.err;
    EXPECT_TRUE(test::read_bytes(map) == map_bytes) << "map.pfm was replaced";
}

// The viewer in this process on the suite's display, so that a drag can be injected.
class ViewInProcess : public View {
  protected:
    void SetUp() override {
        View::SetUp();
        if (!IsSkipped() && !HasFatalFailure()) setenv("DISPLAY", server().display().c_str(), 1);
    }
    // The camera the viewer starts with for the teapot at 96x72: render's framing.
    static glance::Camera framed_teapot() {
        glance::Camera start;
        const glance::Camera framed = glance::frame_bounds(glance::load_scene("teapot").bounds(), start.fov_deg, 96.0f / 72.0f);
        start.position = framed.position;
        start.look_at = framed.look_at;
        return start;
    }
    // The teapot at 96x72, 1 spp, from camera, for 3 frames, then the screenshot.
    int run(const glance::Camera& camera, std::vector<glance::view::ViewJob::Drag> drags, const std::string& shot) {
        glance::RenderSettings s;
        s.film.width = 96;
        s.film.height = 72;
        s.film.spp = 1;
        s.camera = camera;
        glance::view::ViewJob job{.scene = glance::load_scene("teapot"),
                                  .model_name = "teapot",
                                  .env = glance::load_environment("default"),
                                  .env_name = "default",
                                  .range = glance::EnvRange::Hdr,
                                  .env_rotate = 0.0f,
                                  .settings = s,
                                  .output = glance::WriteOptions(),
                                  .read = glance::ReadLimits(),
                                  .frames = 3,
                                  .screenshot = shot,
                                  .spin = 0.0f,
                                  .drops = {},
                                  .keys = {},
                                  .drags = std::move(drags),
                                  .timings = false,
                                  .quiet = true};
        return glance::view::run(std::move(job));
    }
};

// A drag whose press, move and release all land within one frame turns the camera by the
// events' own positions: the picture is that of the camera the orbit's arithmetic gives for
// that turn, rendered without a drag, byte for byte; and it is not the undragged picture. (The
// old button handler re-read the live cursor, so a drag within one frame turned by the wrong
// amount, or not at all.)
TEST_F(ViewInProcess, AQuickDragTurnsByTheEventsPositions) {
    const glance::Camera start = framed_teapot();
    const glance::view::ViewJob::Drag d{30, 40, 70, 28}; // 40 px right, 12 px up
    glance::view::Orbit o = glance::view::orbit_of(start);
    glance::view::turn(o, d.x1 - d.x0, d.y1 - d.y0);
    const glance::Camera turned = glance::view::camera_of(o, start);

    const std::string dragged = path("dragged.pfm"), direct = path("direct.pfm"), still = path("still.pfm");
    ASSERT_EQ(run(start, {d}, dragged), 0);
    ASSERT_EQ(run(turned, {}, direct), 0);
    ASSERT_EQ(run(start, {}, still), 0);
    const glance::Image a = glance::load_image(dragged), b = glance::load_image(direct), c = glance::load_image(still);
    EXPECT_EQ(a.pixels, b.pixels) << "the quick drag did not turn by its events' positions";
    EXPECT_NE(a.pixels, c.pixels) << "the quick drag did nothing";
    // Two quick drags, each half the way: the same turn (to float rounding of the angles).
    const std::string halves = path("halves.pfm");
    ASSERT_EQ(run(start, {{30, 40, 50, 34}, {50, 34, 70, 28}}, halves), 0);
    EXPECT_GE(psnr(b, glance::load_image(halves)), 40.0);
}

// The command line's --drag is the same drag, through the same handlers: the screenshot equals
// the in-process one byte for byte; a malformed value is refused before the window opens.
TEST_F(ViewInProcess, TheDragFlagIsTheSameDrag) {
    const glance::Camera start = framed_teapot();
    const std::string in_process = path("in-process.pfm"), flag = path("flag.pfm");
    ASSERT_EQ(run(start, {{30, 40, 70, 28}}, in_process), 0);
    const RunResult r = view("teapot --size 96x72 --spp 1 --drag 30,40,70,28 --frames 3 --screenshot '" + flag + "' -q");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(glance::load_image(flag).pixels, glance::load_image(in_process).pixels);
    const RunResult bad = view("teapot --size 96x72 --drag 1,2,3 --frames 3 --screenshot '" + path("bad.pfm") + "' -q");
    EXPECT_EQ(bad.status, 1);
    EXPECT_NE(bad.err.find("--drag: '1,2,3' must be X0,Y0,X1,Y1"), std::string::npos) << bad.err;
}

// The review of issue 22: with --up along Z, F (frame) and a dropped model framed the camera on
// +Z, along the up vector, and were refused. They frame where the up vector allows, as render does.
TEST_F(View, AnyUpFramesAndTakesDrops) {
    for (const std::string up : {"0,0,1", "0,0,-1", "1,0,0", "0,-1,0"}) {
        const std::string shot = path("up.png");
        const RunResult r = view("teapot --up " + up + " --size 64x48 --spp 1 --drop sphere --keys f --frames 3 --screenshot '" +
                                 shot + "'");
        EXPECT_EQ(r.status, 0) << up << ": " << r.err;
        EXPECT_EQ(r.err.find("error"), std::string::npos) << up << ": " << r.err;
    }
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
