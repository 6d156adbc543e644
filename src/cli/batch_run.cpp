// glance batch's render loop (batch_run.h). The working set: one model and its BVH at a time
// (items come by model), every map of the job once loaded (by path, at full range, unturned),
// and the one variant of it an item needs (8-bit, turned) while items ask for that variant.
#include "batch_run.h"

#include "inputs.h"

#include "glance/core/error.h"
#include "glance/gl/gl.h"
#include "glance/io/sha256.h"

#include <fmt/core.h>

#include <malloc.h>

#include <map>
#include <memory>

namespace glance::cli {

namespace {

// A failure in one of the shared inputs (a model, a map) is every item's that uses it.
template <class T>
struct Loaded {
    std::unique_ptr<T> value;
    std::string error;
};

// The maps of the job, each loaded once; the variant (range, turn) the current items use.
class MapCache {
  public:
    /// The map of render's env, range and rotation; throws the load's error, for every item of it.
    const Environment& get(const RenderJob& render, double& load_s) {
        Loaded<Environment>& base = maps_[render.env];
        if (!base.value && base.error.empty()) {
            Stopwatch clock;
            try {
                base.value = std::make_unique<Environment>(
                    load_environment(render.env, EnvRange::Hdr, 0.0f, render.settings.film.limits, render.read));
            } catch (const Error& e) {
                base.error = e.what();
            }
            load_s = clock.lap();
        }
        if (!base.error.empty()) throw Error(base.error);
        if (render.range == EnvRange::Hdr && render.env_rotate == 0.0f) return *base.value;
        const Key key{render.env, render.range, render.env_rotate};
        if (!variant_ || !(variant_key_ == key)) {
            variant_.reset(); // one variant at a time
            if (render.range == EnvRange::Hdr) variant_ = std::make_unique<Environment>(base.value->rotated(render.env_rotate));
            else if (render.env_rotate == 0.0f) variant_ = std::make_unique<Environment>(base.value->to_ldr());
            else variant_ = std::make_unique<Environment>(base.value->to_ldr().rotated(render.env_rotate));
            variant_key_ = key;
        }
        return *variant_;
    }

  private:
    struct Key {
        std::string env;
        EnvRange range = EnvRange::Hdr;
        float rotate = 0.0f;
        bool operator==(const Key&) const = default;
    };
    std::map<std::string, Loaded<Environment>> maps_;
    std::unique_ptr<Environment> variant_;
    Key variant_key_;
};

// One model and its BVH, the model of the items now rendering.
struct ModelSlot {
    std::string path;
    Loaded<Scene> scene;
    std::unique_ptr<SceneAccel> accel;
    std::string accel_error;

    void release() {
        accel.reset(); // first: it refers to the scene
        scene.value.reset();
        malloc_trim(0); // the next model takes its place instead of adding to it
    }
};

// What one item writes: the image, and the layers' EXR when it has layers (that file alone when
// the pattern names an EXR).
std::vector<ManifestOutput> write_outputs(const JobItem& item, const RenderJob& render, const RenderedLayers& out, const BatchRun& run,
                                          std::vector<std::pair<std::string, double>>& timings) {
    Stopwatch clock;
    const std::vector<Layer>& layers = render.settings.film.layers;
    std::vector<std::pair<std::string, std::vector<unsigned char>>> files;
    if (item.layers_output != item.output) files.emplace_back(item.output, encode_image(format_from_path(item.output), out.beauty, render.write));
    if (!layers.empty()) {
        std::vector<ImageLayer> named;
        for (std::size_t i = 0; i < layers.size(); ++i) {
            const LayerInfo& l = layer_info(layers[i]);
            named.push_back({std::string(l.name), std::string(l.channels), &out.layers[i], layers[i] == Layer::Mirror || layers[i] == Layer::BlinnPhong});
        }
        files.emplace_back(item.layers_output, encode_exr_layers(out.beauty, named, render.write));
    }
    timings.emplace_back("encode", clock.lap());
    std::vector<ManifestOutput> outputs;
    for (const auto& [relative, bytes] : files) {
        const std::filesystem::path path = run.dir / relative;
        std::error_code ec;
        std::filesystem::create_directories(path.parent_path(), ec);
        if (ec) throw Error(path.parent_path().string() + ": cannot create the folder: " + ec.message());
        check_not_an_input(path.string(), {render.model, render.env});
        write_file(path.string(), bytes);
        outputs.push_back({relative, sha256_hex(bytes)});
    }
    timings.emplace_back("write", clock.lap());
    return outputs;
}

} // namespace

void report_item(BatchRun& run, const std::string& id, const std::string& status, double seconds, const std::string& error) {
    ++run.done;
    if (run.quiet) return;
    fmt::print(stderr, "[{}/{}] {} {}{}\n", run.done, run.total, printable(id), status,
               error.empty() ? fmt::format(" ({:.2f} s)", seconds) : ": " + printable(error));
}

void render_items(const Job& job, std::span<const PendingItem> items, BatchRun& run, ManifestWriter& manifest) {
    MapCache maps;
    ModelSlot model;
    for (const PendingItem& pending : items) {
        const JobItem& item = *pending.item;
        Stopwatch clock;
        ManifestRecord record;
        record.id = item.id, record.status = "ok", record.parameters = pending.parameters;
        try {
            RenderJob render = item_job(job, item);
            if (run.threads) render.settings.runtime.threads = *run.threads;
            const bool gl = render.backend == Backend::Gl;
            if (gl && !render.settings.film.layers.empty())
                throw job_error(job, item, Error("aov", "the gl backend renders the beauty only; use backend cpu"));
            ValidSettings settings = item_settings(job, item, render);
            record.timings.emplace_back("setup", clock.lap());
            // The model: loaded when the items reach it, released when they leave it.
            if (model.path != render.model) {
                model.release();
                model = ModelSlot{render.model, {}, {}, {}};
                try {
                    model.scene.value = std::make_unique<Scene>(load_scene(render.model, render.read, render.settings.film.limits));
                } catch (const Error& e) {
                    model.scene.error = e.what();
                }
                record.timings.emplace_back("load_model", clock.lap());
            }
            if (!model.scene.error.empty()) throw Error(model.scene.error);
            if (!gl && !model.accel && model.accel_error.empty()) {
                try {
                    model.accel = std::make_unique<SceneAccel>(*model.scene.value, render.settings.runtime.threads);
                } catch (const Error& e) {
                    model.accel_error = e.what();
                }
                record.timings.emplace_back("bvh", clock.lap());
            }
            if (!gl && !model.accel_error.empty()) throw Error(model.accel_error);
            double load_env_s = -1;
            const Environment& env = maps.get(render, load_env_s);
            if (load_env_s >= 0) record.timings.emplace_back("load_env", load_env_s);
            clock.lap();
            const Scene& scene = *model.scene.value;
            for (const std::string* path : {&item.output, &item.layers_output})
                if (!path->empty()) check_not_a_model_file((run.dir / *path).string(), scene);
            if (const std::string w = place_item_camera(settings, render, job, item, scene); !w.empty())
                warn(run.quiet, render.model + ": " + w);
            const RenderedLayers out = gl ? RenderedLayers{render_gl(scene, env, settings), {}} : render_layers(*model.accel, env, settings);
            record.timings.emplace_back("render", clock.lap());
            record.outputs = write_outputs(item, render, out, run, record.timings);
            clock.lap();
        } catch (const Error& e) {
            record.status = "failed", record.error = first_line(e.what());
        } catch (const std::bad_alloc&) {
            record.status = "failed", record.error = "out of memory";
        }
        double total = 0;
        for (const auto& [stage, seconds] : record.timings) total += seconds;
        record.timings.emplace_back("total", total);
        manifest.append(record); // after the files: a record names only files that are whole
        if (record.status == "ok") ++run.ok;
        else run.failed.push_back(item.id);
        report_item(run, item.id, record.status, total, record.error);
    }
    model.release();
}

} // namespace glance::cli
