// The view's state of state.h and what each action does to it; every change is made aside and
// committed whole (commit) or set back (revert): docs/VIEWER.md, "Every change is all or nothing".
#include "view/state.h"

#include "glance/core/angles.h"
#include "glance/core/error.h"
#include "glance/fresnel/materials.h"
#include "glance/render/note_panels.h"
#include "glance/render/surface.h"

#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace glance::view {

namespace {

bool is_map_file(const std::string& ext) {
    return ext == ".hdr" || ext == ".exr" || ext == ".pfm" || ext == ".png" || ext == ".jpg" || ext == ".jpeg";
}
bool is_model_file(const std::string& ext) { return ext == ".obj" || ext == ".gltf" || ext == ".glb"; }

} // namespace

std::optional<Key> key_named(char c) {
    switch (c) {
    case '1': return Key::Panel1;
    case '2': return Key::Panel2;
    case '3': return Key::Panel3;
    case '4': return Key::Panel4;
    case 'f': return Key::Frame;
    case 'r': return Key::Reset;
    case 's': return Key::Screenshot;
    case 'h': return Key::TogglePanel;
    case 'q': return Key::Close;
    default: return std::nullopt;
    }
}

// An error of a scripted step (or of anything during a --frames run) makes the exit status 1,
// whatever the steps after it do. -q silences the rest, not errors.
void Messages::report(const std::string& message, bool error) {
    text = printable(message);
    is_error = error;
    if (error && counting) ++errors;
    if (!quiet || error) std::fprintf(stderr, "glance view: %s\n", text.c_str());
}

ViewState::ViewState(ViewJob& job, Drawer& drawer)
    : drawer_(drawer), scene_(std::move(job.scene)), model_name_(job.model_name), env_name_(job.env_name), read_(job.read),
      settings_(job.settings), output_(job.output), hdr_(std::move(job.env)),
      current_(std::make_unique<Environment>(job.range == EnvRange::Ldr ? hdr_.to_ldr() : hdr_)), range_(job.range),
      current_range_(job.range), rotate_(job.env_rotate), current_rotate_(job.env_rotate),
      initial_rotate_(job.env_rotate), initial_camera_(job.settings.camera), orbit_(orbit_of(job.settings.camera)) {
    if (range_ == EnvRange::Ldr) ldr_ = *current_;
    messages.quiet = job.quiet;
    sync_fields();
}

std::string ViewState::title() const { return "glance view - " + printable(model_name_) + " under " + printable(env_name_); }

std::vector<std::string> ViewState::inputs() const {
    std::vector<std::string> files = scene_.files;
    files.push_back(model_name_);
    files.push_back(env_name_);
    return files;
}

// ---- Input ------------------------------------------------------------------------------------

void ViewState::press(Key key) {
    switch (key) {
    case Key::Panel1: case Key::Panel2: case Key::Panel3: case Key::Panel4: set_panel(int(key) - int(Key::Panel1)); break;
    case Key::Frame: frame_model(); break;
    case Key::Reset: reset_camera(); break;
    case Key::TogglePanel: show_panel = !show_panel; break;
    case Key::Screenshot: case Key::Close: break; // the window's
    }
}

// The press starts where the last cursor event put the cursor, and shift is the event's own:
// re-reading the live cursor here would lose a drag whose press, moves and release arrive
// within one frame (the moves would count from where the cursor is now, after them).
void ViewState::button(Button b, bool press, bool shift) {
    if (b == Button::Left) {
        if (press) left_pans_ = shift; // the release ends what the press began
        (left_pans_ ? panning_ : turning_) = press;
    } else {
        panning_ = press;
    }
}

void ViewState::cursor(double x, double y, int window_height) {
    const double dx = x - last_x_, dy = y - last_y_;
    last_x_ = x;
    last_y_ = y;
    if (!turning_ && !panning_) return;
    if (turning_) turn(orbit_, dx, dy);
    if (panning_) pan(orbit_, dx, dy, window_height, std::tan(radians(0.5f * settings_.camera.fov_deg)));
    orbit_used_ = true;
    camera_changed();
}

void ViewState::scroll(double steps) {
    zoom(orbit_, steps, std::max(scene_.bounds().radius(), 1e-6f));
    orbit_used_ = true;
    camera_changed();
}

void ViewState::spin(float degrees) {
    turn(orbit_, -double(degrees), 0.0, 1.0);
    orbit_used_ = true;
    camera_changed();
}

// ---- Changes ----------------------------------------------------------------------------------

// The panel's fields for what RenderSettings holds in other forms, from settings_.
void ViewState::sync_fields() {
    const Material& m = settings_.look.material;
    fields_.surface_mode = int(m.surface.index()); // the panel's modes are SurfaceIndex's kinds, in order
    if (const ConductorIndex* c = m.conductor()) { // which named metal: the one whose index the material holds
        const auto all = optical_materials();
        for (std::size_t i = 0; i < all.size(); ++i)
            if (all[i].conductor && all[i].eta == c->eta) fields_.material_index = int(i);
    }
    fields_.background_mode = int(settings_.film.background.kind);
}

// The next settings, validated as render validates them against the scene and map they will be
// drawn with (scene or map.env when given: a dropped model, a new map), then the drawer's part
// (set_scene or set_environment, which take all or nothing), then the state's. Returns whether
// the change was taken; a refused one is reported (naming source, the file dropped, if any) and
// the edited fields are set back.
bool ViewState::commit(const RenderSettings& next, const Scene* scene, MapChange map, const std::string& source) {
    try {
        ValidSettings valid(next);
        const Scene& drawn = scene ? *scene : scene_;
        const Environment& env = map.env ? *map.env : *current_;
        check_camera_placement(next.camera, drawn.bounds());
        // Refused here: e.g. a blend that does not apply to the material, the filter on a
        // metallic file material.
        const ShadingInputs inputs = resolve_shading(next.look, env);
        (void)resolve_surfaces(drawn, next.look, inputs);
        if (scene)
            drawer_.set_scene(*scene);
        else if (map.env)
            drawer_.set_environment(*map.env, map.upload);
        // Taken: the drawer now refers to map.env, and the old map may go.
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
        messages.report(source.empty() ? std::string(e.what()) : source + ": " + e.what(), true);
        revert();
        return false;
    }
}

// The edited fields back to the change last committed.
void ViewState::revert() {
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
    sync_fields();
}

// The note's panels exactly as glance compare makes them (glance/render/note_panels.h): the blend and
// the map's range; everything else stays.
void ViewState::set_panel(int index) {
    const NotePanel panel = note_panels(settings_.look.material)[std::size_t(index)];
    RenderSettings next = settings_;
    next.look.fresnel = panel.fresnel;
    if (!model_info(panel.fresnel.model).polarized) next.look.polarizer_deg.reset(); // the note's panels have no filter
    bool taken = false;
    if (panel.range != current_range_) {
        range_ = panel.range;
        taken = environment_changed(next, true);
    } else {
        taken = commit(next, nullptr, {});
    }
    if (taken) messages.report(panel.label, false);
}

void ViewState::frame_model() {
    const Camera framed = frame_bounds(scene_.bounds(), settings_.camera.fov_deg,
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

void ViewState::reset_camera() {
    orbit_ = orbit_of(initial_camera_);
    orbit_used_ = false;
    settings_.camera = initial_camera_;
    camera_changed();
}

void ViewState::camera_changed() {
    if (orbit_used_) settings_.camera = camera_of(orbit_, settings_.camera);
    look_changed();
}

// A change of settings_ (the panel, the camera, the window's size).
void ViewState::look_changed() { (void)commit(settings_, nullptr, {}); }

// The 8-bit version is made once and kept once taken.
bool ViewState::environment_changed(const RenderSettings& next, bool upload_map) {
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
        messages.report(e.what(), true);
        revert();
        return false;
    }
}

// Only a regular file, checked before it is opened, since reading a FIFO with no writer, or a
// device, would block the window's thread.
bool ViewState::drop(const std::string& path) {
    const std::string ext = lower_extension(path);
    const bool built_in = is_builtin_model(path);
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
            Scene scene = load_scene(path, read_, settings_.film.limits);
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
            if (!commit(next, &scene, {}, path)) return false; // revert() restores the orbit
            scene_ = std::move(scene);
            model_name_ = path;
        } else if (is_map_file(ext)) {
            Environment loaded = load_environment(path, EnvRange::Hdr, 0.0f, settings_.film.limits, read_);
            std::optional<Environment> ldr;
            if (current_range_ == EnvRange::Ldr) ldr = loaded.to_ldr();
            const Environment& base = ldr ? *ldr : loaded;
            MapChange map{std::make_unique<Environment>(current_rotate_ == 0.0f ? base : base.rotated(current_rotate_)),
                          true, current_range_, current_rotate_};
            if (!commit(settings_, nullptr, std::move(map), path)) return false;
            hdr_ = std::move(loaded);
            ldr_ = std::move(ldr);
            initial_rotate_ = 0.0f;
            env_name_ = path;
        } else {
            throw Error(path + ": not a model (.obj .gltf .glb) or an environment map (.hdr .exr .pfm .png .jpg)");
        }
        messages.report("loaded " + path, false);
        return true;
    } catch (const std::exception& e) {
        // Refused before the drawer or the state changed: the view goes on as it was.
        messages.report(e.what(), true);
        revert();
        return false;
    }
}

// ---- The passes -------------------------------------------------------------------------------

void ViewState::resize(int width, int height) {
    // At another size, the refused one may be tried again later.
    if (refused_size_ != std::pair(width, height)) refused_size_ = {0, 0};
    if ((settings_.film.width != width || settings_.film.height != height) &&
        refused_size_ != std::pair(width, height)) {
        settings_.film.width = width;
        settings_.film.height = height;
        look_changed();
    }
}

bool ViewState::still(int passes) const {
    return blocked_ || (!restart_ && accepted_ && passes >= accepted_->settings.get().film.spp);
}

bool ViewState::pass_due(int passes) const {
    return accepted_ && !blocked_ && (restart_ || passes < accepted_->settings.get().film.spp);
}

void ViewState::pass_drawn() {
    if (restart_) rendered_ = accepted_;
    restart_ = false;
}

// The renderer still holds the sum of the last pass it drew, so the view goes back to that
// pass's settings and goes on with them; with no sum to go back to (or a later pass of the same
// settings refused), no pass is tried until the next change.
void ViewState::pass_refused(bool restarting, bool sum_held) {
    const RenderSettings& refused = accepted_->settings.get();
    if (restarting && rendered_ && sum_held) {
        const RenderSettings& was = rendered_->settings.get();
        if (refused.film.width != was.film.width || refused.film.height != was.film.height)
            refused_size_ = {refused.film.width, refused.film.height};
        accepted_ = rendered_;
        settings_ = was;
        orbit_ = rendered_->orbit;
        orbit_used_ = rendered_->orbit_used;
        sync_fields();
        restart_ = false;
    } else {
        blocked_ = true;
    }
}

} // namespace glance::view
