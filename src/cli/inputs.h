// Internal to the cli module: what render and compare load (the model, its BVH, the map) and the
// stopwatch of --timings.
#pragma once

#include "commands.h"

#include <chrono>
#include <optional>

namespace glance::cli {

// Wall-clock stage times for --timings.
class Stopwatch {
  public:
    double lap() {
        const auto now = std::chrono::steady_clock::now();
        const double s = std::chrono::duration<double>(now - last_).count();
        last_ = now;
        return s;
    }
    /// From the start to the last lap: the sum of the laps.
    double total() const { return std::chrono::duration<double>(last_ - start_).count(); }

  private:
    std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now(), last_ = start_;
};

/// The model (with its BVH for the CPU backend) and the map, loaded side by side in the run's
/// arena (--threads): they are independent, and each is mostly one thread's work (parsing the
/// model's text; decoding the map, searching its light, projecting its SH) while the BVH build,
/// which is parallel, overlaps the map's tail. Errors come out in the serial order, the model's
/// first, whichever failed first. Not movable: accel refers to scene.
struct Inputs {
    std::optional<Scene> scene;
    std::optional<SceneAccel> accel;
    std::optional<Environment> env;
    double model_s = 0, bvh_s = 0, env_s = 0; ///< each stage's own wall time

    Inputs(const RenderJob& job, EnvRange range, bool build_bvh);
    void release() {
        accel.reset();
        env.reset();
        scene.reset();
    }
    Inputs(const Inputs&) = delete;
    Inputs& operator=(const Inputs&) = delete;
};

} // namespace glance::cli
