// `glance view`: a GLFW window drawn by GlRenderer, an orbit camera, the note's panels on keys
// 1–4, a Dear ImGui panel of every look parameter, files dropped on the window, screenshots
// through the image writers (docs/VIEWER.md).
//
// Each frame: events; the panel (which may change the look); one sample pass of the view added
// to the renderer's sum (a change starts the sum again, so a still view converges to --spp
// samples and then costs only the presentation); the sum presented as a PNG would show it; the
// panel drawn over it. A still, converged view waits for events instead of spinning.
#include "view/viewer.h"

#include "glance/angles.h"
#include "glance/error.h"
#include "glance/surface.h"
#include "glance/fresnel.h"
#include "glance/gl.h"
#include "glance/materials.h"
#include "glance/note_panels.h"
#include "view/orbit.h"

#include <epoxy/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <fmt/core.h>
#include <imgui.h>

#include <dlfcn.h>
#include <link.h>
#include <sys/stat.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <numeric>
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

bool is_map_file(const std::string& ext) {
    return ext == ".hdr" || ext == ".exr" || ext == ".pfm" || ext == ".png" || ext == ".jpg" || ext == ".jpeg";
}
bool is_model_file(const std::string& ext) { return ext == ".obj" || ext == ".gltf" || ext == ".glb"; }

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

class Viewer {
  public:
    explicit Viewer(ViewJob job);
    ~Viewer();
    Viewer(const Viewer&) = delete;
    Viewer& operator=(const Viewer&) = delete;
    int run();

  private:
    // Input, from GLFW's callbacks (installed before ImGui's, which chains to them), and from
    // the scripted steps through the same handlers.
    static Viewer& of(GLFWwindow* w) { return *static_cast<Viewer*>(glfwGetWindowUserPointer(w)); }
    void on_key(int key, int mods);
    void on_cursor(double x, double y);
    void on_button(int button, int action, int mods);
    void on_scroll(double dy);
    void on_drop(int count, const char** paths);
    void drag(const ViewJob::Drag& d);

    std::string title() const { return "glance view - " + printable(job_.model_name) + " under " + printable(job_.env_name); }
    void size_framebuffer(int width, int height);
    void load_dropped(const std::string& path);
    void set_panel(int index);
    void frame_model();
    void camera_changed();
    void look_changed();
    bool environment_changed(const RenderSettings& next, bool upload_map);

    /// A new map for the renderer, with the range and rotation it was made with.
    struct MapChange {
        std::unique_ptr<Environment> env;
        bool upload = true;
        EnvRange range = EnvRange::Hdr;
        float rotate = 0.0f;
    };
    bool commit(const RenderSettings& next, const Scene* scene, MapChange map, const std::string& source = {});
    void revert();
    void pass_refused(bool restarting);
    void sync_panel();
    void screenshot(const std::string& path);
    void report(const std::string& message, bool error);
    void draw_panel();
    bool render_frame(int width, int height); ///< true if it rendered a sample pass

    ViewJob job_;
    GlfwLibrary glfw_;
    GLFWwindow* window_ = nullptr;
    std::unique_ptr<GlRenderer> renderer_;

    // What the view shows. settings_ (film size = the framebuffer) and range_, rotate_ and
    // orbit_ are what the panel and the input edit; a change is committed (commit) or set back
    // (revert) at once. accepted_ is the last change committed, rendered_ that of the last pass
    // the renderer drew.
    struct Shown {
        ValidSettings settings;
        Orbit orbit;
        bool orbit_used = false;
    };
    RenderSettings settings_;
    std::optional<Shown> accepted_, rendered_;
    WriteOptions output_;
    Environment hdr_;                 ///< as loaded (turned by the initial rotation)
    std::optional<Environment> ldr_;  ///< its 8-bit version, made when first needed
    /// What the renderer draws, and refers to: hdr_ or ldr_, turned by current_rotate_. On the
    /// heap, so that a new one is made aside and the old one stays where the renderer points
    /// until the renderer has taken the new one.
    std::unique_ptr<Environment> current_;
    EnvRange range_, current_range_;
    float rotate_ = 0.0f, current_rotate_ = 0.0f, initial_rotate_ = 0.0f;
    Camera initial_camera_;
    Orbit orbit_;
    bool orbit_used_ = false; ///< false: the camera is exactly the one given (as render places it)
    bool restart_ = true;     ///< the next pass is pass 0
    bool blocked_ = false;    ///< a pass was refused with nothing to go back to: none until the next change
    std::pair<int, int> refused_size_{0, 0}; ///< a window size whose pass was refused: not tried again

    // The panel's own state for what RenderSettings holds in other forms.
    int surface_mode_ = 0; ///< 0 IOR, 1 F0, 2 named material
    int material_index_ = 0;
    int background_mode_ = 0; ///< 0 environment, 1 colour, 2 transparent
    bool show_panel_ = true;
    std::string message_;
    bool message_is_error_ = false;
    bool scripted_ = false; ///< running the command line's steps: their errors set the exit status
    int script_errors_ = 0;

    // Input state: the cursor as the last cursor event placed it (never re-read: events that
    // arrive together, a whole quick drag within one frame, each count where they happened).
    double last_x_ = 0.0, last_y_ = 0.0;
    bool turning_ = false, panning_ = false;
    bool left_pans_ = false; ///< the left button was pressed with shift: a pan
    std::vector<std::string> dropped_;

    // Frame times.
    double frame_ms_ = 0.0; ///< smoothed, for the panel
    std::vector<double> frame_times_;
    int screenshot_count_ = 0;
};

Viewer::Viewer(ViewJob job)
    : job_(std::move(job)), settings_(job_.settings), output_(job_.output), hdr_(std::move(job_.env)),
      current_(std::make_unique<Environment>(job_.range == EnvRange::Ldr ? hdr_.to_ldr() : hdr_)), range_(job_.range),
      current_range_(job_.range), rotate_(job_.env_rotate), current_rotate_(job_.env_rotate),
      initial_rotate_(job_.env_rotate), initial_camera_(job_.settings.camera), orbit_(orbit_of(job_.settings.camera)) {
    if (range_ == EnvRange::Ldr) ldr_ = *current_;
    sync_panel();

    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_FALSE);
    glfwWindowHint(GLFW_COCOA_RETINA_FRAMEBUFFER, GLFW_TRUE);
    window_ = glfwCreateWindow(settings_.film.width, settings_.film.height, title().c_str(), nullptr, nullptr);
    if (!window_)
        throw Error("view: no OpenGL 3.3 core window (" + glfw_error_text() + "); install libgl1-mesa-dri, or use glance render --backend gl");
    glfwMakeContextCurrent(window_);
    glfwSwapInterval(job_.frames > 0 ? 0 : 1); // scripts and benchmarks run unthrottled
    size_framebuffer(settings_.film.width, settings_.film.height);
    glfwGetCursorPos(window_, &last_x_, &last_y_); // once: from here on the cursor events say where it is

    glfwSetWindowUserPointer(window_, this);
    glfwSetKeyCallback(window_, [](GLFWwindow* w, int key, int, int action, int mods) {
        if (action == GLFW_PRESS && !ImGui::GetIO().WantCaptureKeyboard) of(w).on_key(key, mods);
    });
    glfwSetCursorPosCallback(window_, [](GLFWwindow* w, double x, double y) { of(w).on_cursor(x, y); });
    glfwSetMouseButtonCallback(
        window_, [](GLFWwindow* w, int button, int action, int mods) { of(w).on_button(button, action, mods); });
    glfwSetScrollCallback(window_, [](GLFWwindow* w, double, double dy) {
        if (!ImGui::GetIO().WantCaptureMouse) of(w).on_scroll(dy);
    });
    glfwSetDropCallback(window_, [](GLFWwindow* w, int count, const char** paths) { of(w).on_drop(count, paths); });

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

    renderer_ = std::make_unique<GlRenderer>(job_.scene, *current_);
    look_changed();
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

// An error of a scripted step (or of anything during a --frames run) makes the exit status 1,
// whatever the steps after it do. -q silences the rest, not errors.
void Viewer::report(const std::string& message, bool error) {
    message_ = printable(message);
    message_is_error_ = error;
    if (error && (scripted_ || job_.frames > 0)) ++script_errors_;
    if (!job_.quiet || error) std::fprintf(stderr, "glance view: %s\n", message_.c_str());
}

// ---- Input ------------------------------------------------------------------------------------

void Viewer::on_key(int key, int mods) {
    (void)mods;
    switch (key) {
    case GLFW_KEY_1: case GLFW_KEY_2: case GLFW_KEY_3: case GLFW_KEY_4: set_panel(key - GLFW_KEY_1); break;
    case GLFW_KEY_F: frame_model(); break;
    case GLFW_KEY_R:
        orbit_ = orbit_of(initial_camera_);
        orbit_used_ = false;
        settings_.camera = initial_camera_;
        camera_changed();
        break;
    case GLFW_KEY_S: case GLFW_KEY_F12: screenshot(""); break;
    case GLFW_KEY_H: show_panel_ = !show_panel_; break;
    case GLFW_KEY_ESCAPE: case GLFW_KEY_Q: glfwSetWindowShouldClose(window_, GLFW_TRUE); break;
    default: break;
    }
}

// The press starts where the last cursor event put the cursor, and shift is the event's own:
// re-reading the live cursor here would lose a drag whose press, moves and release arrive
// within one frame (the moves would count from where the cursor is now, after them).
void Viewer::on_button(int button, int action, int mods) {
    const bool press = action == GLFW_PRESS;
    if (press && ImGui::GetIO().WantCaptureMouse) return;
    if (button == GLFW_MOUSE_BUTTON_LEFT) {
        if (press) left_pans_ = (mods & GLFW_MOD_SHIFT) != 0; // the release ends what the press began
        (left_pans_ ? panning_ : turning_) = press;
    } else if (button == GLFW_MOUSE_BUTTON_RIGHT || button == GLFW_MOUSE_BUTTON_MIDDLE) {
        panning_ = press;
    }
}

void Viewer::on_cursor(double x, double y) {
    const double dx = x - last_x_, dy = y - last_y_;
    last_x_ = x;
    last_y_ = y;
    if (!turning_ && !panning_) return;
    if (turning_) turn(orbit_, dx, dy);
    if (panning_) {
        int ww = 0, wh = 0;
        glfwGetWindowSize(window_, &ww, &wh);
        pan(orbit_, dx, dy, wh, std::tan(radians(0.5f * settings_.camera.fov_deg)));
    }
    orbit_used_ = true;
    camera_changed();
}

void Viewer::on_scroll(double dy) {
    zoom(orbit_, dy, std::max(job_.scene.bounds().radius(), 1e-6f));
    orbit_used_ = true;
    camera_changed();
}

void Viewer::on_drop(int count, const char** paths) {
    for (int i = 0; i < count; ++i) dropped_.emplace_back(paths[i]);
}

// A scripted left drag: the press, the move and the release through the handlers the window's
// events reach, all within one frame, as a quick drag arrives.
void Viewer::drag(const ViewJob::Drag& d) {
    on_cursor(d.x0, d.y0);
    on_button(GLFW_MOUSE_BUTTON_LEFT, GLFW_PRESS, 0);
    on_cursor(d.x1, d.y1);
    on_button(GLFW_MOUSE_BUTTON_LEFT, GLFW_RELEASE, 0);
}

// ---- Changes ----------------------------------------------------------------------------------
//
// Every change of what the view shows (the look, the camera, the map's range or rotation, a
// dropped model or map) is made aside and committed whole, or refused and reported with
// everything as it was: the viewer's own state changes only after the renderer took its part.

// The panel's fields for what RenderSettings holds in other forms, from settings_.
void Viewer::sync_panel() {
    const Material& m = settings_.look.material;
    surface_mode_ = m.conductor ? 2 : m.f0 ? 1 : 0;
    if (surface_mode_ == 2) { // which named metal: the one whose index the material holds
        const auto all = optical_materials();
        for (std::size_t i = 0; i < all.size(); ++i)
            if (all[i].conductor && all[i].eta == m.conductor->eta) material_index_ = int(i);
    }
    background_mode_ = int(settings_.film.background.kind);
}

// The next settings, validated as render validates them against the scene and map they will be
// drawn with (scene or map.env when given: a dropped model, a new map), then the renderer's part
// (set_scene or set_environment, which take all or nothing), then the viewer's. Returns whether
// the change was taken; a refused one is reported (naming source, the file dropped, if any) and
// the edited fields are set back.
bool Viewer::commit(const RenderSettings& next, const Scene* scene, MapChange map, const std::string& source) {
    try {
        ValidSettings valid(next);
        const Scene& drawn = scene ? *scene : job_.scene;
        const Environment& env = map.env ? *map.env : *current_;
        check_camera_placement(next.camera, drawn.bounds());
        // Refused here: e.g. a blend that does not apply to the material, the filter on a
        // metallic file material.
        const ShadingInputs inputs = resolve_shading(next.look, env);
        (void)resolve_surfaces(drawn, next.look, inputs);
        if (scene)
            renderer_->set_scene(*scene);
        else if (map.env)
            renderer_->set_environment(*map.env, map.upload);
        // Taken: the renderer now refers to map.env, and the old map may go.
        if (map.env) {
            current_ = std::move(map.env);
            current_range_ = range_ = map.range;
            current_rotate_ = rotate_ = map.rotate;
        }
        settings_ = next;
        accepted_.emplace(Shown{std::move(valid), orbit_, orbit_used_});
        restart_ = true;
        blocked_ = false;
        return true;
    } catch (const std::exception& e) {
        report(source.empty() ? std::string(e.what()) : source + ": " + e.what(), true);
        revert();
        return false;
    }
}

// The edited fields back to the change last committed.
void Viewer::revert() {
    if (accepted_) {
        const Film& film = accepted_->settings.get().film;
        // A refused size is the window's: remembered, so that it is not tried again every frame.
        if (settings_.film.width != film.width || settings_.film.height != film.height)
            refused_size_ = {settings_.film.width, settings_.film.height};
        settings_ = accepted_->settings.get();
        orbit_ = accepted_->orbit;
        orbit_used_ = accepted_->orbit_used;
    }
    range_ = current_range_;
    rotate_ = current_rotate_;
    sync_panel();
}

// The renderer refused a pass (targets it cannot allocate, a program that does not compile): it
// still holds the sum of the last pass it drew, so the view goes back to that pass's settings
// and goes on with them; with no sum to go back to (or a later pass of the same settings
// refused), no pass is tried until the next change.
void Viewer::pass_refused(bool restarting) {
    const RenderSettings& refused = accepted_->settings.get();
    if (restarting && rendered_ && renderer_->passes() > 0) {
        const RenderSettings& was = rendered_->settings.get();
        if (refused.film.width != was.film.width || refused.film.height != was.film.height)
            refused_size_ = {refused.film.width, refused.film.height};
        accepted_ = rendered_;
        settings_ = was;
        orbit_ = rendered_->orbit;
        orbit_used_ = rendered_->orbit_used;
        sync_panel();
        restart_ = false;
    } else {
        blocked_ = true;
    }
}

// The note's panels exactly as glance compare makes them (glance/note_panels.h): the blend and
// the map's range; everything else stays.
void Viewer::set_panel(int index) {
    const NotePanel panel = note_panels(settings_.look.material)[std::size_t(index)];
    RenderSettings next = settings_;
    next.look.fresnel = panel.fresnel;
    if (!has_sp_split(panel.fresnel.model)) next.look.polarizer_deg.reset(); // the note's panels have no filter
    bool taken = false;
    if (panel.range != current_range_) {
        range_ = panel.range;
        taken = environment_changed(next, true);
    } else {
        taken = commit(next, nullptr, {});
    }
    if (taken) report(panel.label, false);
}

void Viewer::frame_model() {
    const Camera framed = frame_bounds(job_.scene.bounds(), settings_.camera.fov_deg,
                                       float(settings_.film.width) / float(std::max(settings_.film.height, 1)),
                                       settings_.camera.up);
    Camera c = settings_.camera;
    c.position = framed.position;
    c.look_at = framed.look_at;
    orbit_ = orbit_of(c);
    orbit_used_ = false;
    settings_.camera = c;
    camera_changed();
}

void Viewer::camera_changed() {
    if (orbit_used_) settings_.camera = camera_of(orbit_, settings_.camera);
    look_changed();
}

// A change of settings_ (the panel, the camera, the window's size).
void Viewer::look_changed() { (void)commit(settings_, nullptr, {}); }

// The map of range_ and rotate_ made aside (the 8-bit version made once and kept once taken),
// committed with next.
bool Viewer::environment_changed(const RenderSettings& next, bool upload_map) {
    try {
        std::optional<Environment> made_ldr;
        if (range_ == EnvRange::Ldr && !ldr_) made_ldr = hdr_.to_ldr();
        const Environment& base = range_ == EnvRange::Ldr ? (made_ldr ? *made_ldr : *ldr_) : hdr_;
        MapChange map{std::make_unique<Environment>(rotate_ == initial_rotate_ ? base : base.rotated(rotate_)),
                      upload_map, range_, rotate_};
        if (!commit(next, nullptr, std::move(map))) return false;
        if (made_ldr) ldr_ = std::move(made_ldr);
        return true;
    } catch (const std::exception& e) {
        report(e.what(), true);
        revert();
        return false;
    }
}

// A file dropped on the window (or given to --drop): only a regular file, checked before it is
// opened, since reading a FIFO with no writer, or a device, would block the window's thread.
void Viewer::load_dropped(const std::string& path) {
    const std::string ext = lower_extension(path);
    const bool built_in = path == "sphere" || path == "torus" || path == "teapot";
    try {
        struct stat st {};
        if (!built_in && ::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
            const FileKind kind = S_ISDIR(st.st_mode)    ? FileKind::Directory
                                  : S_ISFIFO(st.st_mode) ? FileKind::Fifo
                                  : S_ISCHR(st.st_mode)  ? FileKind::CharDevice
                                  : S_ISBLK(st.st_mode)  ? FileKind::BlockDevice
                                  : S_ISSOCK(st.st_mode) ? FileKind::Socket
                                                         : FileKind::Other;
            throw Error(path + ": is " + std::string(describe(kind)) +
                        "; only a regular file can be dropped on the window (reading anything else could block it)");
        }
        if (built_in || is_model_file(ext)) {
            Scene scene = load_scene(path, job_.read, settings_.film.limits);
            if (scene.bounds().radius() <= 0.0f && scene.spheres.empty()) throw Error(path + ": the model has no triangles");
            // Framed afresh: the camera render places by default for it.
            RenderSettings next = settings_;
            const Camera framed = frame_bounds(scene.bounds(), next.camera.fov_deg,
                                               float(next.film.width) / float(std::max(next.film.height, 1)),
                                               next.camera.up);
            next.camera.position = framed.position;
            next.camera.look_at = framed.look_at;
            orbit_ = orbit_of(next.camera);
            orbit_used_ = false;
            if (!commit(next, &scene, {}, path)) return; // revert() restores the orbit
            job_.scene = std::move(scene);
            job_.model_name = path;
        } else if (is_map_file(ext)) {
            Environment loaded = load_environment(path, EnvRange::Hdr, 0.0f, settings_.film.limits, job_.read);
            std::optional<Environment> ldr;
            if (current_range_ == EnvRange::Ldr) ldr = loaded.to_ldr();
            const Environment& base = ldr ? *ldr : loaded;
            MapChange map{std::make_unique<Environment>(current_rotate_ == 0.0f ? base : base.rotated(current_rotate_)),
                          true, current_range_, current_rotate_};
            if (!commit(settings_, nullptr, std::move(map), path)) return;
            hdr_ = std::move(loaded);
            ldr_ = std::move(ldr);
            initial_rotate_ = 0.0f;
            job_.env_name = path;
        } else {
            throw Error(path + ": not a model (.obj .gltf .glb) or an environment map (.hdr .exr .pfm .png .jpg)");
        }
        glfwSetWindowTitle(window_, title().c_str());
        report("loaded " + path, false);
    } catch (const std::exception& e) {
        // Refused before the renderer or the viewer changed: the view goes on as it was.
        report(e.what(), true);
        revert();
    }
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
        std::vector<std::string> inputs = job_.scene.files;
        inputs.push_back(job_.model_name);
        inputs.push_back(job_.env_name);
        check_not_an_input(path, inputs);
        if (renderer_->passes() == 0) throw Error(path + ": nothing rendered yet");
        write_image(path, renderer_->resolve(), output_);
        report(fmt::format("wrote {} ({}x{}, {} samples)", path, settings_.film.width, settings_.film.height, renderer_->passes()),
               false);
    } catch (const std::exception& e) {
        report(e.what(), true);
    }
}

// ---- The panel --------------------------------------------------------------------------------

void Viewer::draw_panel() {
    if (!show_panel_) return;
    ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowBgAlpha(0.85f);
    ImGui::Begin("glance", nullptr, ImGuiWindowFlags_AlwaysAutoResize);
    ImGui::PushItemWidth(ImGui::GetFontSize() * 11.0f);
    ImGui::Text("%.2f ms/frame (%.1f fps), %d/%d samples", frame_ms_, frame_ms_ > 0.0 ? 1000.0 / frame_ms_ : 0.0,
                renderer_->passes(), settings_.film.spp);
    ImGui::TextDisabled("%dx%d pixels", settings_.film.width, settings_.film.height);
    if (!message_.empty()) { // wrapped, so that a long path does not widen the panel
        ImGui::PushTextWrapPos(ImGui::GetFontSize() * 24.0f);
        ImGui::TextColored(message_is_error_ ? ImVec4(1.0f, 0.45f, 0.4f, 1.0f) : ImVec4(0.6f, 0.9f, 0.6f, 1.0f), "%s",
                           message_.c_str());
        ImGui::PopTextWrapPos();
    }

    bool look = false, env = false, map = false;
    Look& l = settings_.look;
    Material& m = l.material;
    // The note's panels.
    const auto panels = note_panels(m);
    for (int i = 0; i < 4; ++i) {
        if (i > 0) ImGui::SameLine();
        if (ImGui::Button(panels[std::size_t(i)].label.substr(0, 3).c_str())) set_panel(i);
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s (key %d)", panels[std::size_t(i)].label.c_str(), i + 1);
    }

    if (ImGui::CollapsingHeader("Blend", ImGuiTreeNodeFlags_DefaultOpen)) {
        const ModelInfo& info = model_info(l.fresnel.model);
        if (ImGui::BeginCombo("Fresnel", std::string(info.label).c_str())) {
            for (const ModelInfo& mi : fresnel_models()) {
                if (!applies_to(mi.id, m.conductor.has_value())) continue;
                if (ImGui::Selectable(std::string(mi.label).c_str(), mi.id == l.fresnel.model)) {
                    l.fresnel = FresnelChoice{mi.id};
                    if (!has_sp_split(mi.id)) l.polarizer_deg.reset(); // the filter needs s and p
                    if (mi.parameter.required) l.fresnel = {mi.id, 1, {0.5, 0.5, 0.5}};
                    look = true;
                }
                if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", std::string(mi.summary).c_str());
            }
            ImGui::EndCombo();
        }
        const ModelInfo& now = model_info(l.fresnel.model);
        if (now.has_parameter()) {
            bool given = l.fresnel.given > 0;
            if (!now.parameter.required && ImGui::Checkbox(("set " + std::string(now.parameter.name)).c_str(), &given)) {
                l.fresnel.given = given ? 1 : 0;
                l.fresnel.values.fill(std::clamp(1.0, now.parameter.lo, now.parameter.hi));
                look = true;
            }
            if (l.fresnel.given > 0) {
                float v = float(l.fresnel.values[0]);
                const float lo = float(now.parameter.lo), hi = float(std::min(now.parameter.hi, 10.0));
                if (ImGui::SliderFloat(std::string(now.parameter.name).c_str(), &v, lo, hi)) {
                    l.fresnel.given = 1;
                    l.fresnel.values.fill(double(v));
                    look = true;
                }
            }
        }
        const char* outputs[] = {"shaded", "F", "|Schlick - exact|"};
        int aov = int(l.aov);
        if (ImGui::Combo("output", &aov, outputs, 3)) {
            l.aov = Aov(aov);
            look = true;
        }
        // The note's polarizing filter (docs/FRESNEL.md): exact Fresnel's s and p parts.
        bool filter = l.polarizer_deg.has_value();
        if (ImGui::Checkbox("polarizing filter", &filter)) {
            if (filter) {
                l.polarizer_deg = 0.0f;
                if (!has_sp_split(l.fresnel.model)) l.fresnel = FresnelChoice{FresnelModel::Exact};
            } else {
                l.polarizer_deg.reset();
            }
            look = true;
        }
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("An ideal linear polarizer in front of the lens (switches to exact Fresnel)");
        if (l.polarizer_deg) {
            float deg = *l.polarizer_deg;
            if (ImGui::SliderFloat("filter angle", &deg, -90.0f, 90.0f, "%.0f deg")) {
                l.polarizer_deg = deg;
                look = true;
            }
        }
    }

    if (ImGui::CollapsingHeader("Surface")) {
        const char* modes[] = {"IOR", "F0", "named material"};
        if (ImGui::Combo("index from", &surface_mode_, modes, 3)) {
            if (surface_mode_ == 0) { m.f0.reset(); m.conductor.reset(); }
            if (surface_mode_ == 1) { m.f0 = fresnel::f0_from_ior(m.ior); m.conductor.reset(); }
            if (surface_mode_ == 2) apply_named_material(m, optical_materials()[std::size_t(material_index_)].name);
            look = true;
        }
        if (surface_mode_ == 0) look |= ImGui::DragFloat("IOR (eta)", &m.ior, 0.005f, 0.01f, 100.0f, "%.3f", ImGuiSliderFlags_Logarithmic);
        if (surface_mode_ == 1) {
            float f0 = m.f0.value_or(0.04f);
            if (ImGui::SliderFloat("F0", &f0, 0.0f, 1.0f)) {
                m.f0 = f0;
                look = true;
            }
        }
        if (surface_mode_ == 2) {
            const auto all = optical_materials();
            if (ImGui::BeginCombo("material", std::string(all[std::size_t(material_index_)].name).c_str())) {
                for (std::size_t i = 0; i < all.size(); ++i)
                    if (ImGui::Selectable(std::string(all[i].name).c_str(), int(i) == material_index_)) {
                        material_index_ = int(i);
                        apply_named_material(m, all[i].name);
                        if (!applies_to(l.fresnel.model, m.conductor.has_value())) l.fresnel = FresnelChoice{FresnelModel::Schlick};
                        look = true;
                    }
                ImGui::EndCombo();
            }
        }
        look |= ImGui::ColorEdit3("kd (diffuse)", &m.diffuse.x);
        look |= ImGui::ColorEdit3("ks (specular)", &m.specular.x);
        look |= ImGui::SliderFloat("shininess", &m.shininess, 1.0f, 10000.0f, "%.1f", ImGuiSliderFlags_Logarithmic);
    }

    if (ImGui::CollapsingHeader("Environment and image")) {
        int range = int(range_);
        if (ImGui::RadioButton("HDR map", &range, 0)) map = true;
        ImGui::SameLine();
        if (ImGui::RadioButton("8-bit map (image c)", &range, 1)) map = true;
        range_ = EnvRange(range);
        env |= ImGui::SliderFloat("rotation", &rotate_, -180.0f, 180.0f, "%.1f deg");
        ImGui::SliderFloat("exposure", &output_.exposure, -10.0f, 10.0f, "%.2f stops");
        const char* tones[] = {"none", "Reinhard", "ACES"};
        int tone = int(output_.tone_map);
        if (ImGui::Combo("tone map", &tone, tones, 3)) output_.tone_map = ToneMap(tone);
        const char* backgrounds[] = {"environment", "colour", "transparent"};
        if (ImGui::Combo("background", &background_mode_, backgrounds, 3)) {
            settings_.film.background.kind = Background::Kind(background_mode_);
            look = true;
        }
        if (background_mode_ == 1) look |= ImGui::ColorEdit3("colour", &settings_.film.background.colour.x, ImGuiColorEditFlags_Float);
        look |= ImGui::Checkbox("shadows (shadow map)", &l.shadows);
        look |= ImGui::SliderInt("samples per pixel", &settings_.film.spp, 1, 64);
        if (ImGui::SliderFloat("field of view", &settings_.camera.fov_deg, 5.0f, 120.0f, "%.1f deg")) look = true;
    }

    if (ImGui::CollapsingHeader("Camera and files")) {
        const Camera& c = settings_.camera;
        ImGui::Text("--camera-pos %g,%g,%g", c.position.x, c.position.y, c.position.z);
        ImGui::Text("--look-at %g,%g,%g", c.look_at.x, c.look_at.y, c.look_at.z);
        ImGui::TextDisabled("%s", renderer_->renderer_name().c_str());
        ImGui::TextDisabled("model: %s", printable(job_.model_name).c_str());
        ImGui::TextDisabled("map: %s", printable(job_.env_name).c_str());
        if (ImGui::Button("screenshot (S)")) screenshot("");
        ImGui::TextDisabled("drag: orbit, right/shift-drag: pan, scroll: zoom, F frame, R reset,\n"
                            "1-4 the note's panels, S screenshot, H hide this, Esc quit; drop files here");
    }
    ImGui::PopItemWidth();
    ImGui::End();
    if (map || env) {
        (void)environment_changed(settings_, map); // with the look's edits of this frame
    } else if (look) {
        look_changed();
    }
}

// ---- The loop ---------------------------------------------------------------------------------

bool Viewer::render_frame(int width, int height) {
    // At another size, the refused one may be tried again later.
    if (refused_size_ != std::pair(width, height)) refused_size_ = {0, 0};
    if ((settings_.film.width != width || settings_.film.height != height) &&
        refused_size_ != std::pair(width, height)) {
        settings_.film.width = width;
        settings_.film.height = height;
        look_changed();
    }
    const bool pass = accepted_ && !blocked_ && (restart_ || renderer_->passes() < accepted_->settings.get().film.spp);
    if (pass) {
        const bool restarting = restart_;
        try {
            renderer_->render_pass(accepted_->settings, restarting ? 0 : renderer_->passes());
            if (restarting) rendered_ = accepted_;
            restart_ = false;
        } catch (const Error& e) {
            report(e.what(), true);
            pass_refused(restarting);
        }
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, width, height);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    renderer_->present(output_, 0, 0, width, height);
    return pass;
}

int Viewer::run() {
    int frame = 0;
    while (!glfwWindowShouldClose(window_)) {
        const bool still =
            blocked_ || (!restart_ && accepted_ && renderer_->passes() >= accepted_->settings.get().film.spp);
        if (job_.frames == 0 && still && job_.spin == 0.0f && dropped_.empty()) glfwWaitEventsTimeout(0.5);
        else glfwPollEvents();
        for (const std::string& path : std::exchange(dropped_, {})) load_dropped(path);
        int width = 0, height = 0;
        glfwGetFramebufferSize(window_, &width, &height);
        if (width <= 0 || height <= 0) continue; // minimised
        if (job_.spin != 0.0f) {
            turn(orbit_, -double(job_.spin), 0.0, 1.0);
            orbit_used_ = true;
            camera_changed();
        }
        const Clock::time_point start = Clock::now(); // after any wait for events
        ImGui_ImplOpenGL3_NewFrame();
        ImGui_ImplGlfw_NewFrame();
        ImGui::NewFrame();
        draw_panel();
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
        if (frame == 0) { // the command line's steps, after the first frame: the drops, the keys, the drags
            scripted_ = true;
            for (const std::string& path : job_.drops) load_dropped(path);
            for (const char key : job_.keys) {
                const int code = key >= '1' && key <= '4' ? GLFW_KEY_1 + (key - '1')
                                 : key >= 'a' && key <= 'z' ? GLFW_KEY_A + (key - 'a')
                                                            : GLFW_KEY_UNKNOWN;
                if (code != GLFW_KEY_UNKNOWN) on_key(code, 0);
            }
            for (const ViewJob::Drag& d : job_.drags) drag(d);
            scripted_ = false;
        }
        ++frame;
        if (job_.frames > 0 && frame >= job_.frames) {
            glFinish();
            scripted_ = true;
            if (!job_.screenshot.empty()) screenshot(job_.screenshot);
            scripted_ = false;
            break;
        }
    }
    if (job_.timings && !frame_times_.empty()) {
        std::vector<double> t = frame_times_;
        std::sort(t.begin(), t.end());
        const double mean = std::accumulate(t.begin(), t.end(), 0.0) / double(t.size());
        std::fprintf(stderr,
                     "view: {\"frames\": %zu, \"width\": %d, \"height\": %d, \"mean_ms\": %.3f, \"median_ms\": %.3f, "
                     "\"fps\": %.2f, \"renderer\": \"%s\"}\n",
                     t.size(), settings_.film.width, settings_.film.height, mean, t[t.size() / 2], 1000.0 / mean,
                     printable(renderer_->renderer_name()).c_str());
    }
    // A step of the script that failed fails the run, whatever the steps after it did.
    return script_errors_ > 0 ? 1 : 0;
}

} // namespace

int run(ViewJob job) {
    Viewer viewer(std::move(job));
    return viewer.run();
}

} // namespace glance::view
