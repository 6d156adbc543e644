// The model and the map, loaded side by side (inputs.h).
#include "inputs.h"

#include <malloc.h>

#include <exception>

#include <tbb/task_arena.h>
#include <tbb/task_group.h>

namespace glance::cli {

Inputs::Inputs(const RenderJob& job, EnvRange range, bool build_bvh) {
    const int threads = job.settings.runtime.threads; // checked by ValidSettings before
    std::exception_ptr model_error, env_error;
    tbb::task_arena arena(threads > 0 ? threads : tbb::task_arena::automatic);
    arena.execute([&] {
        tbb::task_group group;
        group.run([&] {
            try {
                Stopwatch clock;
                env.emplace(load_environment(job.env, range, job.env_rotate, job.settings.film.limits, job.read));
                env_s = clock.lap();
            } catch (...) {
                env_error = std::current_exception();
            }
        });
        try {
            Stopwatch clock;
            scene.emplace(load_scene(job.model, job.read, job.settings.film.limits)); // textures: --max-side/--max-pixels
            model_s = clock.lap();
            if (build_bvh) {
                accel.emplace(*scene, threads);
                bvh_s = clock.lap();
            }
        } catch (...) {
            model_error = std::current_exception();
        }
        group.wait();
    });
    if (model_error) std::rethrow_exception(model_error);
    if (env_error) std::rethrow_exception(env_error);
    // The loaders' scratch (the model's text, the parser's arrays, the map's file) is freed
    // but partly kept by malloc in the middle of its heap; handed back, the render's image
    // takes its place instead of adding to it (the bunny's peak: 43 MiB without, 39 with).
    malloc_trim(0);
}

} // namespace glance::cli
