// Internal to the view module: what `glance view` shows (its settings, map, model, camera) and
// what each action does to them: keys, drags, scrolls, drops, the panel's edits, the passes.
// No window and no OpenGL: the renderer's part of a change goes through Drawer.
#pragma once

#include "view/orbit.h"
#include "view/viewer.h"

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace glance::view {

/// The renderer's part of a change, taken before the view's own state changes: GlRenderer in
/// the window; tests give their own. Each takes all or nothing, and throws to refuse.
class Drawer {
  public:
    virtual void set_scene(const Scene& scene) = 0;
    virtual void set_environment(const Environment& env, bool upload) = 0;

  protected:
    ~Drawer() = default;
};

/// The keys of docs/VIEWER.md, by what they do.
enum class Key { Panel1, Panel2, Panel3, Panel4, Frame, Reset, Screenshot, TogglePanel, Close };
/// The key of a character, as `--keys` and the window's letters name them: '1'-'4', 'f', 'r',
/// 's', 'h', 'q'; none for any other.
std::optional<Key> key_named(char c);

enum class Button { Left, Right, Middle };

/// The view's last message (the panel shows it), and the errors a run counts toward its exit status.
struct Messages {
    std::string text;
    bool is_error = false;
    bool quiet = false;    ///< -q: only errors on stderr
    bool counting = false; ///< errors now count: a scripted step, or any time in a --frames run
    int errors = 0;
    /// Shows the message (made printable) and, unless quiet and not an error, prints it on stderr.
    void report(const std::string& message, bool error);
};

/// The panel's own fields for what RenderSettings holds in other forms.
struct PanelFields {
    int surface_mode = 0; ///< 0 IOR, 1 F0, 2 named material
    int material_index = 0;
    int background_mode = 0; ///< 0 environment, 1 colour, 2 transparent
};

/// Every change of what the view shows (the look, the camera, the map's range or rotation, a
/// dropped model or map) is made aside and committed whole, or refused and reported with
/// everything as it was: the state changes only after the Drawer took its part.
class ViewState {
  public:
    /// Takes job's scene and map (moved out of it), names, settings, output and read limits;
    /// commits nothing (call look_changed() once the drawer can take changes).
    ViewState(ViewJob& job, Drawer& drawer);

    // What the view shows.
    const Scene& scene() const { return scene_; }
    const Environment& map() const { return *current_; } ///< what the drawer was last given
    EnvRange map_range() const { return current_range_; }
    float map_rotation() const { return current_rotate_; }
    const std::string& model_name() const { return model_name_; }
    const std::string& env_name() const { return env_name_; }
    std::string title() const;
    /// The files the view was made from, which a screenshot must not replace: the model, every
    /// file it named, the map.
    std::vector<std::string> inputs() const;
    const Orbit& orbit() const { return orbit_; }
    /// The last change committed (none before the first).
    const ValidSettings* accepted() const { return accepted_ ? &accepted_->settings : nullptr; }

    // What the panel and the input edit (film size = the framebuffer); a change of them is
    // committed by look_changed() or environment_changed(), or set back, at once.
    RenderSettings& settings() { return settings_; }
    const RenderSettings& settings() const { return settings_; }
    EnvRange& range() { return range_; }
    float& rotate() { return rotate_; }
    WriteOptions& output() { return output_; }
    const WriteOptions& output() const { return output_; }
    PanelFields& fields() { return fields_; }
    bool show_panel = true;
    Messages messages;

    // Actions.
    /// The keys the state handles: 1-4, F, R, H (Screenshot and Close are the window's: no change).
    void press(Key key);
    /// A mouse button pressed or released; shift is the press's own modifier.
    void button(Button button, bool press, bool shift);
    /// The cursor moved to (x, y) in window coordinates of a window window_height tall; it turns
    /// or pans by the move from the last cursor event while a button holds.
    void cursor(double x, double y, int window_height);
    void scroll(double steps);
    void spin(float degrees);
    /// A file dropped on the window: a model or map taken whole (true), or refused and reported
    /// with the view as it was (false).
    bool drop(const std::string& path);
    /// The note's panel index (0-3) exactly as glance compare makes it: its blend and map range.
    void set_panel(int index);
    /// The camera render places by default, for the current model, field of view, size and up.
    void frame_model();
    /// Back to the starting camera.
    void reset_camera();
    /// A change of settings() committed (or undone).
    void look_changed();
    /// The map of range() and rotate() made aside and committed with next; false if refused.
    bool environment_changed(const RenderSettings& next, bool upload_map);

    // The passes, given how many passes the renderer's sum holds.
    /// The framebuffer's size: the film's from now on, unless that size was refused.
    void resize(int width, int height);
    /// Nothing to draw: converged, or blocked after a refused pass.
    bool still(int passes) const;
    bool pass_due(int passes) const;
    bool restarting() const { return restart_; }
    void pass_drawn();
    /// The renderer refused a pass; sum_held: it still holds the sum of its last pass.
    void pass_refused(bool restarting, bool sum_held);

  private:
    /// A new map for the drawer, with the range and rotation it was made with.
    struct MapChange {
        std::unique_ptr<Environment> env;
        bool upload = true;
        EnvRange range = EnvRange::Hdr;
        float rotate = 0.0f;
    };
    bool commit(const RenderSettings& next, const Scene* scene, MapChange map, const std::string& source = {});
    void revert();
    void sync_fields();
    void camera_changed();

    Drawer& drawer_;
    Scene scene_;
    std::string model_name_, env_name_;
    ReadLimits read_;

    // settings_ (film size = the framebuffer) and range_, rotate_ and orbit_ are what the panel
    // and the input edit. accepted_ is the last change committed, rendered_ that of the last
    // pass the renderer drew.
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
    /// What the drawer draws, and refers to: hdr_ or ldr_, turned by current_rotate_. On the
    /// heap, so that a new one is made aside and the old one stays where the drawer points
    /// until the drawer has taken the new one.
    std::unique_ptr<Environment> current_;
    EnvRange range_, current_range_;
    float rotate_ = 0.0f, current_rotate_ = 0.0f, initial_rotate_ = 0.0f;
    Camera initial_camera_;
    Orbit orbit_;
    bool orbit_used_ = false; ///< false: the camera is exactly the one given (as render places it)
    bool restart_ = true;     ///< the next pass is pass 0
    bool blocked_ = false;    ///< a pass was refused with nothing to go back to: none until the next change
    std::pair<int, int> refused_size_{0, 0}; ///< a window size whose pass was refused: not tried again
    PanelFields fields_;

    // Input: the cursor as the last cursor event placed it (never re-read: events that arrive
    // together, a whole quick drag within one frame, each count where they happened).
    double last_x_ = 0.0, last_y_ = 0.0;
    bool turning_ = false, panning_ = false;
    bool left_pans_ = false; ///< the left button was pressed with shift: a pan
};

} // namespace glance::view
