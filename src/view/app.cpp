// `glance view`'s window (viewer.h's run): GLFW's window and OpenGL 3.3 core context, its events
// turned into the actions of the view's state (state.h), the Dear ImGui panel (panel.h) and the
// command line's script (script.h) over them, screenshots, and the frame loop (docs/VIEWER.md).
//
// Each frame: events; the panel (which may change the look); one sample pass of the view added
// to the renderer's sum (a change starts the sum again, so a still view converges to --spp
// samples and then costs only the presentation); the sum presented as a PNG would show it; the
// panel drawn over it. A still, converged view waits for events instead of spinning.
#include "view/viewer.h"

#include "glance/core/error.h"
#include "glance/gl/gl.h"
#include "view/panel.h"
#include "view/script.h"
#include "view/state.h"

#include <epoxy/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <fmt/core.h>
#include <imgui.h>

#include <dlfcn.h>
#include <link.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

namespace glance::view {

namespace {

using Clock = std::chrono::steady_clock;

std::string glfw_error_text() {
    const char* text = nullptr;
    const int code = glfwGetError(&text);
    return code == GLFW_NO_ERROR ? std::string("no reason given") : std::string(text ? text : "unknown error");
}

// GLFW's key codes of letters and digits are their upper-case ASCII codes.
std::optional<Key> key_of(int code) {
    if (code == GLFW_KEY_F12) return Key::Screenshot;
    if (code == GLFW_KEY_ESCAPE) return Key::Close;
    if (code >= GLFW_KEY_A && code <= GLFW_KEY_Z) return key_named(char('a' + (code - GLFW_KEY_A)));
    if (code >= GLFW_KEY_0 && code <= GLFW_KEY_9) return key_named(char('0' + (code - GLFW_KEY_0)));
    return std::nullopt;
}

// Keeps every shared library loaded so far loaded until the process ends. glfwTerminate
// dlcloses the libraries GLFW opened (libGL, and through it Mesa's GLX driver; the X extension
// libraries); Mesa keeps state it never frees, and once its library is unloaded that state is
// unreachable: a leak LeakSanitizer reports against an unknown module.
void pin_loaded_libraries() {
    dl_iterate_phdr(
        [](dl_phdr_info* info, std::size_t, void*) -> int {
            if (info->dlpi_name && info->dlpi_name[0]) (void)dlopen(info->dlpi_name, RTLD_NOW | RTLD_NOLOAD);
            return 0;
        },
        nullptr);
}

// GLFW's library state: initialised for the window's lifetime.
struct GlfwLibrary {
    GlfwLibrary() {
        if (!glfwInit())
            throw Error("view: no window can be opened (" + glfw_error_text() +
                        "); glance view needs a display (DISPLAY or WAYLAND_DISPLAY): use glance render --backend gl headless");
    }
    ~GlfwLibrary() { glfwTerminate(); }
    GlfwLibrary(const GlfwLibrary&) = delete;
    GlfwLibrary& operator=(const GlfwLibrary&) = delete;
};

// The window over the view's state: the state's drawer is the GlRenderer, and the window's
// events (and the script's steps) reach the state through the handlers.
class Viewer final : Drawer, Handlers {
  public:
    explicit Viewer(ViewJob job);
    ~Viewer();
    Viewer(const Viewer&) = delete;
    Viewer& operator=(const Viewer&) = delete;
    int run();

  private:
    // Drawer: the renderer's part of a change.
    void set_scene(const Scene& scene) override { renderer_->set_scene(scene); }
    void set_environment(const Environment& env, bool upload) override { renderer_->set_environment(env, upload); }

    // Handlers, from GLFW's callbacks (installed before ImGui's, which chains to them), and
    // from the script's steps.
    static Viewer& of(GLFWwindow* w) { return *static_cast<Viewer*>(glfwGetWindowUserPointer(w)); }
    void drop(const std::string& path) override;
    void key(Key key) override;
    void cursor(double x, double y) override;
    void button(Button button, bool press, bool shift) override;
    void screenshot(const std::string& path) override;

    void size_framebuffer(int width, int height);
    bool render_frame(int width, int height); ///< true if it rendered a sample pass

    ViewJob job_; ///< the script's fields (the state took the scene and the map)
    GlfwLibrary glfw_;
    ViewState state_;
    GLFWwindow* window_ = nullptr;
    std::unique_ptr<GlRenderer> renderer_;
    std::vector<std::string> dropped_; ///< by the window, for the next frame

    // Frame times.
    double frame_ms_ = 0.0; ///< smoothed, for the panel
    std::vector<double> frame_times_;
    int screenshot_count_ = 0;
};

Viewer::Viewer(ViewJob job) : job_(std::move(job)), state_(job_, *this) {
    state_.messages.counting = job_.frames > 0; // a --frames run fails on any error

    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_FALSE);
    glfwWindowHint(GLFW_COCOA_RETINA_FRAMEBUFFER, GLFW_TRUE);
    const Film& film = state_.settings().film;
    window_ = glfwCreateWindow(film.width, film.height, state_.title().c_str(), nullptr, nullptr);
    if (!window_)
        throw Error("view: no OpenGL 3.3 core window (" + glfw_error_text() + "); install libgl1-mesa-dri, or use glance render --backend gl");
    glfwMakeContextCurrent(window_);
    glfwSwapInterval(job_.frames > 0 ? 0 : 1); // scripts and benchmarks run unthrottled
    size_framebuffer(film.width, film.height);
    double x = 0.0, y = 0.0;
    glfwGetCursorPos(window_, &x, &y); // once: from here on the cursor events say where it is
    cursor(x, y);

    glfwSetWindowUserPointer(window_, this);
    glfwSetKeyCallback(window_, [](GLFWwindow* w, int code, int, int action, int) {
        if (action != GLFW_PRESS || ImGui::GetIO().WantCaptureKeyboard) return;
        if (const std::optional<Key> k = key_of(code)) of(w).key(*k);
    });
    glfwSetCursorPosCallback(window_, [](GLFWwindow* w, double cx, double cy) { of(w).cursor(cx, cy); });
    glfwSetMouseButtonCallback(window_, [](GLFWwindow* w, int b, int action, int mods) {
        const bool press = action == GLFW_PRESS, shift = (mods & GLFW_MOD_SHIFT) != 0;
        if (b == GLFW_MOUSE_BUTTON_LEFT) of(w).button(Button::Left, press, shift);
        else if (b == GLFW_MOUSE_BUTTON_RIGHT) of(w).button(Button::Right, press, shift);
        else if (b == GLFW_MOUSE_BUTTON_MIDDLE) of(w).button(Button::Middle, press, shift);
    });
    glfwSetScrollCallback(window_, [](GLFWwindow* w, double, double dy) {
        if (!ImGui::GetIO().WantCaptureMouse) of(w).state_.scroll(dy);
    });
    glfwSetDropCallback(window_, [](GLFWwindow* w, int count, const char** paths) {
        for (int i = 0; i < count; ++i) of(w).dropped_.emplace_back(paths[i]);
    });

    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr; // no imgui.ini in the user's folder
    float xscale = 1.0f, yscale = 1.0f;
    glfwGetWindowContentScale(window_, &xscale, &yscale);
    if (xscale > 1.0f) { // X11 and Windows at a high DPI: window coordinates are pixels
        ImGui::GetStyle().ScaleAllSizes(xscale);
        io.FontGlobalScale = xscale;
    }
    ImGui_ImplGlfw_InitForOpenGL(window_, true);
    ImGui_ImplOpenGL3_Init("#version 330 core");
    pin_loaded_libraries(); // now that the window, its context and the driver exist

    renderer_ = std::make_unique<GlRenderer>(state_.scene(), state_.map());
    state_.look_changed();
}

Viewer::~Viewer() {
    renderer_.reset(); // while its context is current
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    glfwDestroyWindow(window_);
}

// --size is the framebuffer's size in pixels: where the window system scales windows (HiDPI),
// the window is resized so that its framebuffer has that size.
void Viewer::size_framebuffer(int width, int height) {
    int fw = 0, fh = 0;
    glfwGetFramebufferSize(window_, &fw, &fh);
    if ((fw == width && fh == height) || fw <= 0 || fh <= 0) return;
    int ww = 0, wh = 0;
    glfwGetWindowSize(window_, &ww, &wh);
    glfwSetWindowSize(window_, std::max(1, int(std::lround(double(width) * ww / fw))),
                      std::max(1, int(std::lround(double(height) * wh / fh))));
}

// ---- Input ------------------------------------------------------------------------------------

void Viewer::key(Key k) {
    switch (k) {
    case Key::Screenshot: screenshot(""); break;
    case Key::Close: glfwSetWindowShouldClose(window_, GLFW_TRUE); break;
    default: state_.press(k); break;
    }
}

void Viewer::button(Button b, bool press, bool shift) {
    if (press && ImGui::GetIO().WantCaptureMouse) return;
    state_.button(b, press, shift);
}

void Viewer::cursor(double x, double y) {
    int ww = 0, wh = 0;
    glfwGetWindowSize(window_, &ww, &wh);
    state_.cursor(x, y, wh);
}

void Viewer::drop(const std::string& path) {
    if (state_.drop(path)) glfwSetWindowTitle(window_, state_.title().c_str());
}

// The sum read back and written by the image writers, never over a file the view was made from:
// the model, every file it named (its .mtl, textures, glTF buffers and images) and the map.
void Viewer::screenshot(const std::string& given) {
    std::string path = given.empty() ? job_.screenshot : given;
    if (path.empty()) { // glance-view-1.png, -2, ... : never overwrites
        do path = fmt::format("glance-view-{}.png", ++screenshot_count_);
        while (std::filesystem::exists(path));
    }
    try {
        check_not_an_input(path, state_.inputs());
        if (renderer_->passes() == 0) throw Error(path + ": nothing rendered yet");
        write_image(path, renderer_->resolve(), state_.output());
        const Film& film = state_.settings().film;
        state_.messages.report(fmt::format("wrote {} ({}x{}, {} samples)", path, film.width, film.height, renderer_->passes()),
                               false);
    } catch (const std::exception& e) {
        state_.messages.report(e.what(), true);
    }
}

// ---- The loop ---------------------------------------------------------------------------------

bool Viewer::render_frame(int width, int height) {
    state_.resize(width, height);
    const bool pass = state_.pass_due(renderer_->passes());
    if (pass) {
        const bool restarting = state_.restarting();
        try {
            renderer_->render_pass(*state_.accepted(), restarting ? 0 : renderer_->passes());
            state_.pass_drawn();
        } catch (const Error& e) {
            state_.messages.report(e.what(), true);
            state_.pass_refused(restarting, renderer_->passes() > 0);
        }
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, width, height);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    renderer_->present(state_.output(), 0, 0, width, height);
    return pass;
}

int Viewer::run() {
    int frame = 0;
    while (!glfwWindowShouldClose(window_)) {
        const bool still = state_.still(renderer_->passes());
        if (job_.frames == 0 && still && job_.spin == 0.0f && dropped_.empty()) glfwWaitEventsTimeout(0.5);
        else glfwPollEvents();
        for (const std::string& path : std::exchange(dropped_, {})) drop(path);
        int width = 0, height = 0;
        glfwGetFramebufferSize(window_, &width, &height);
        if (width <= 0 || height <= 0) continue; // minimised
        if (job_.spin != 0.0f) state_.spin(job_.spin);
        const Clock::time_point start = Clock::now(); // after any wait for events
        ImGui_ImplOpenGL3_NewFrame();
        ImGui_ImplGlfw_NewFrame();
        ImGui::NewFrame();
        if (draw_panel(state_, {frame_ms_, renderer_->passes(), renderer_->renderer_name()})) screenshot("");
        ImGui::Render();
        const bool rendered = render_frame(width, height);
        ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
        glfwSwapBuffers(window_);

        // Frame times: from the end of the wait for events to the end of the swap, of the
        // frames that rendered a sample pass (a converged view only presents).
        const double ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
        if (rendered) {
            frame_ms_ = frame_times_.empty() ? ms : 0.9 * frame_ms_ + 0.1 * ms;
            if (frame > 0) frame_times_.push_back(ms); // the first includes start-up
        }
        if (frame == 0) play_steps(job_, *this, state_.messages); // the command line's, after the first frame
        ++frame;
        if (job_.frames > 0 && frame >= job_.frames) {
            glFinish();
            finish_frames(job_, *this, state_.messages);
            break;
        }
    }
    if (job_.timings)
        print_timings(frame_times_, state_.settings().film.width, state_.settings().film.height, renderer_->renderer_name());
    // A step of the script that failed fails the run, whatever the steps after it did.
    return state_.messages.errors > 0 ? 1 : 0;
}

} // namespace

int run(ViewJob job) {
    Viewer viewer(std::move(job));
    return viewer.run();
}

} // namespace glance::view
