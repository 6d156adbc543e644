// glance render: one image (and its layers) from the model and the map, on the CPU or with OpenGL.
#include "commands.h"
#include "inputs.h"

#include "glance/core/error.h"
#include "glance/gl/gl.h"

#include <fmt/core.h>

#include <cstdio>
#include <unistd.h>

namespace glance::cli {

namespace {
// -o -: the whole encoded image at once, after the render, so a failed render writes nothing.
void write_stdout(const std::vector<unsigned char>& bytes) {
    if (std::fwrite(bytes.data(), 1, bytes.size(), stdout) != bytes.size() || std::fflush(stdout) != 0)
        throw Error("-o -: writing standard output failed");
}
} // namespace

int do_render(const RenderJob& job) {
    Stopwatch clock;
    std::vector<std::pair<const char*, double>> stages;
    const bool gl = job.backend == Backend::Gl;
    const bool trace_only = job.settings.runtime.trace_only, layered = !job.settings.film.layers.empty();
    if (gl && trace_only) throw Error("--trace-only: the gl backend traces no rays; use --backend cpu");
    if (gl && layered) throw Error("--aov: the gl backend renders the beauty only; use --backend cpu");
    ValidSettings settings(job.settings); // every setting but the camera's placement, before any file is read
    const bool to_stdout = job.output == "-";
    if (to_stdout && !trace_only && isatty(STDOUT_FILENO))
        throw Error("-o -: standard output is a terminal; pipe or redirect it (the image is binary PNG)");
    if (to_stdout && layered)
        throw Error("-o -: standard output carries a PNG, which has no layers; write --aov to a .exr file");
    if (to_stdout && !trace_only) check_not_an_input("-", {job.model, job.env});
    const ImageFormat format = to_stdout      ? ImageFormat::Png
                               : trace_only   ? format_from_path(job.output)
                                              : check_output_image(job.output, job);
    stages.emplace_back("setup", clock.lap());
    Inputs in(job, job.range, !gl);
    const double loading = clock.lap(); // the three stages below overlap: their sum can exceed it, and the total counts this
    stages.emplace_back("load_model", in.model_s);
    stages.emplace_back("load_env", in.env_s);
    if (!gl) stages.emplace_back("bvh", in.bvh_s);
    const Scene& scene = *in.scene;
    const Environment& env = *in.env;
    report_loading(job, scene, env);
    if (!trace_only) check_not_a_model_file(job.output, scene); // the files it named are known only now
    if (const std::string w = place_camera(settings, job, scene); !w.empty()) warn(job.quiet, job.model + ": " + w);
    Progress progress(!job.quiet);
    settings.set_progress([&progress](int done, int total) { progress(done, total); });
    const std::vector<Layer>& layers = job.settings.film.layers;
    RenderedLayers out = gl ? RenderedLayers{render_gl(scene, env, settings), {}} : render_layers(*in.accel, env, settings);
    in.release(); // before encoding: the peak holds the image and its encoding, not the inputs too
    stages.emplace_back(trace_only ? "trace" : "render", clock.lap());
    if (!trace_only) {
        std::vector<ImageLayer> named;
        for (std::size_t i = 0; i < layers.size(); ++i) {
            const LayerInfo& l = layer_info(layers[i]);
            named.push_back({std::string(l.name), std::string(l.channels), &out.layers[i],
                             layers[i] == Layer::Mirror || layers[i] == Layer::BlinnPhong});
        }
        const std::vector<unsigned char> bytes =
            layers.empty() ? encode_image(format, out.beauty, job.write) : encode_exr_layers(out.beauty, named, job.write);
        stages.emplace_back("encode", clock.lap());
        if (to_stdout) write_stdout(bytes);
        else write_file(job.output, bytes);
        stages.emplace_back("write", clock.lap());
    }
    if (job.timings) {
        std::string line = "{";
        for (const auto& [name, s] : stages) line += fmt::format("\"{}\": {}, ", name, json_number(s, 6, true));
        line += fmt::format("\"loading\": {}, ", json_number(loading, 6, true));
        fmt::print(stderr, "timings: {}\"total\": {}, \"megapixels\": {}}}\n", line, json_number(clock.total(), 6, true),
                   json_number(double(job.settings.film.width) * job.settings.film.height / 1e6, 6, true));
    }
    return 0;
}

} // namespace glance::cli
