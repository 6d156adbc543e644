// glance view: the options of render, checked and loaded as render does, then the window of
// src/view (docs/VIEWER.md).
#include "commands.h"

#include "view/viewer.h"

#include <cmath>
#include <cstring>

namespace glance::cli {

int do_view(const RenderJob& job, const ViewArgs& v) {
    ValidSettings settings(job.settings); // every setting but the camera's placement, before any file is read
    int frames = 0;
    if (v.frames) frames = parse_int(*v.frames, "--frames", 1, 1000000);
    const float spin = parse_number(v.spin, "--spin");
    if (!(std::abs(spin) <= 360.0f)) throw Error("--spin: must be in [-360, 360] degrees per frame");
    if (v.screenshot) {
        (void)check_output_image(*v.screenshot, job);
    } else if (frames > 0) {
        throw Error("--frames: give --screenshot FILE too, for the image it writes");
    }
    for (const char key : v.keys)
        if (!std::strchr("1234frsh", key)) throw Error(fmt::format("--keys: '{}' is not one of 1 2 3 4 f r s h", printable(std::string(1, key))));
    std::vector<view::ViewJob::Drag> drags;
    for (const std::string& text : v.drags) {
        const std::vector<std::string> parts = split_list(text);
        if (parts.size() != 4) throw Error(fmt::format("--drag: '{}' must be X0,Y0,X1,Y1 in window pixels", printable(cut(text))));
        double p[4];
        for (int i = 0; i < 4; ++i) p[i] = parse_number(parts[std::size_t(i)], "--drag");
        drags.push_back({p[0], p[1], p[2], p[3]});
    }
    Scene scene = load_scene(job.model, job.read, job.settings.film.limits);
    Environment env = load_environment(job.env, EnvRange::Hdr, job.env_rotate, job.settings.film.limits, job.read);
    report_loading(job, scene, env);
    if (v.screenshot) check_not_a_model_file(*v.screenshot, scene); // the files it named are known only now
    // As render places it: --frames N --screenshot is render's view.
    if (const std::string w = place_camera(settings, job, scene); !w.empty()) warn(job.quiet, job.model + ": " + w);
    view::ViewJob view{.scene = std::move(scene),
                       .model_name = job.model,
                       .env = std::move(env),
                       .env_name = job.env,
                       .range = job.range,
                       .env_rotate = job.env_rotate,
                       .settings = settings.get(),
                       .output = job.write,
                       .read = job.read,
                       .frames = frames,
                       .screenshot = v.screenshot.value_or(""),
                       .spin = spin,
                       .drops = v.drops,
                       .keys = v.keys,
                       .drags = std::move(drags),
                       .timings = job.timings,
                       .quiet = job.quiet};
    return view::run(std::move(view));
}

} // namespace glance::cli
