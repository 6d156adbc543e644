// The script of script.h: the steps of --drop, --keys, --drag and --frames, each through the
// handler a window event of its kind reaches (docs/VIEWER.md, "For scripts, tests and benchmarks").
#include "view/script.h"

#include "glance/core/error.h"

#include <algorithm>
#include <cstdio>
#include <numeric>

namespace glance::view {

namespace {

// Errors count while a step runs; outside the steps they count only in a --frames run.
class Counting {
  public:
    explicit Counting(Messages& m) : messages_(m), was_(m.counting) { m.counting = true; }
    ~Counting() { messages_.counting = was_; }
    Counting(const Counting&) = delete;
    Counting& operator=(const Counting&) = delete;

  private:
    Messages& messages_;
    bool was_;
};

} // namespace

void play_steps(const ViewJob& job, Handlers& handlers, Messages& messages) {
    const Counting counting(messages);
    for (const std::string& path : job.drops) handlers.drop(path);
    for (const char c : job.keys)
        if (const std::optional<Key> key = key_named(c)) handlers.key(*key);
    for (const ViewJob::Drag& d : job.drags) play_drag(d, handlers);
}

void finish_frames(const ViewJob& job, Handlers& handlers, Messages& messages) {
    const Counting counting(messages);
    if (!job.screenshot.empty()) handlers.screenshot(job.screenshot);
}

void play_drag(const ViewJob::Drag& d, Handlers& handlers) {
    handlers.cursor(d.x0, d.y0);
    handlers.button(Button::Left, true, false);
    handlers.cursor(d.x1, d.y1);
    handlers.button(Button::Left, false, false);
}

void print_timings(std::vector<double> t, int width, int height, const std::string& renderer) {
    if (t.empty()) return;
    std::sort(t.begin(), t.end());
    const double mean = std::accumulate(t.begin(), t.end(), 0.0) / double(t.size());
    std::fprintf(stderr,
                 "view: {\"frames\": %zu, \"width\": %d, \"height\": %d, \"mean_ms\": %.3f, \"median_ms\": %.3f, "
                 "\"fps\": %.2f, \"renderer\": \"%s\"}\n",
                 t.size(), width, height, mean, t[t.size() / 2], 1000.0 / mean, printable(renderer).c_str());
}

} // namespace glance::view
