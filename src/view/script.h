// Internal to the view module: the command line's script of `glance view` (--drop, --keys and
// --drag after the first frame; --frames' screenshot; --timings' line), played through the
// handlers the window's own events reach.
#pragma once

#include "view/state.h"
#include "view/viewer.h"

#include <string>
#include <vector>

namespace glance::view {

/// The window's handlers, as its events call them.
class Handlers {
  public:
    virtual void drop(const std::string& path) = 0;
    virtual void key(Key key) = 0;
    virtual void cursor(double x, double y) = 0;
    virtual void button(Button button, bool press, bool shift) = 0;
    virtual void screenshot(const std::string& path) = 0;

  protected:
    ~Handlers() = default;
};

/// After the first frame: job's drops, then its keys, then its drags, each error counted in
/// messages (a failed step fails the run, whatever the later steps do).
void play_steps(const ViewJob& job, Handlers& handlers, Messages& messages);
/// After the last of job.frames: the screenshot to job.screenshot (if named), its error counted.
void finish_frames(const ViewJob& job, Handlers& handlers, Messages& messages);
/// A left drag pressed, moved and released within one frame, as a quick drag arrives.
void play_drag(const ViewJob::Drag& drag, Handlers& handlers);
/// --timings: one JSON line on stderr of the frame times (ms), the size and the renderer.
void print_timings(std::vector<double> times, int width, int height, const std::string& renderer);

} // namespace glance::view
