// Internal to the cli module: the commands behind glance::cli::run.
#pragma once

#include "cli.h"
#include "glance/core/error.h"
#include "glance/fresnel/fresnel_model.h"
#include "glance/env/env.h"
#include "glance/image/image.h"
#include "glance/options/options.h"
#include "glance/render/render.h"
#include "glance/scene/scene.h"

#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include <cstdio>
#include <unistd.h>

#include <array>
#include <deque>
#include <optional>
#include <string>
#include <vector>

namespace glance::cli {

enum class Command { Render, Compare, View, Fresnel, Plot, Info, Batch };

/// A library error as the command's user reads it: "<flag>: <problem>" when its field has a flag.
std::string message_for(Command command, const Error& e);

/// The options of render, compare or view as CLI11 fills them: the text (or flag) of each row of
/// the options table (glance/options/options.h) that the command takes, parsed by parse_render_args.
struct RenderArgs {
    unsigned front = front::render;
    std::vector<const OptionInfo*> options;
    std::deque<std::string> text; ///< one per option (deque: CLI11 keeps references)
    std::deque<bool> flag;
    std::vector<const CLI::Option*> given;
    std::string command_line; ///< stored in the image (WriteOptions::comment)
};

/// Which command add_render_options serves.
enum class OptionSet { Render, Compare, View };
/// Adds the command's options of the table, with their help, forms and defaults.
void add_render_options(CLI::App& cmd, RenderArgs& args, OptionSet set);
/// The job the command line asks for: the table's defaults, each option given, then the checks
/// between options (complete_job). Before any file is read.
RenderJob parse_render_args(const RenderArgs& args);
/// The flag of an option key: "camera_pos" is --camera-pos.
std::string flag_of(std::string_view key);
/// The checks an output image passes before any file is read: its format from its name, no PFM
/// for a transparent background, the writing policy (check_writable), and not one of the inputs.
ImageFormat check_output_image(const std::string& path, const RenderJob& job);
/// After loading: the output is none of the files the model named (.mtl, textures, glTF buffers
/// and images), which are known only once it is read.
void check_not_a_model_file(const std::string& output, const Scene& scene);
void warn(bool quiet, const std::string& message);
void report_loading(const RenderJob& job, const Scene& scene, const Environment& env);

// A one-line progress bar, redrawn in place; only on a terminal.
class Progress {
  public:
    explicit Progress(bool enabled) : enabled_(enabled && isatty(fileno(stderr))) {}
    void operator()(int done, int total) {
        if (!enabled_) return;
        const int percent = total > 0 ? done * 100 / total : 100;
        if (percent == last_) return;
        last_ = percent;
        const int filled = percent * 30 / 100;
        fmt::print(stderr, "\rrendering [{}{}] {:3d}%", std::string(filled, '#'), std::string(30 - filled, '.'), percent);
        if (done == total) fmt::print(stderr, "\n");
        std::fflush(stderr);
    }

  private:
    bool enabled_;
    int last_ = -1;
};


int do_render(const RenderJob& job);

struct ViewArgs {
    std::optional<std::string> frames;
    std::optional<std::string> screenshot;
    std::string spin = "0";
    std::vector<std::string> drops;
    std::string keys;
    std::vector<std::string> drags; ///< X0,Y0,X1,Y1 each: a left drag within one frame
};
int do_view(const RenderJob& job, const ViewArgs& view);
int do_compare(const RenderJob& job, const std::string& panels, bool panels_only = false);
/// compare --panels' output-variable words, for its help: "fresnel-aov (F as an image), diff (...), ".
std::string aov_panels_help();
int do_info(const std::string& path, bool json);

struct FresnelArgs {
    std::string model = "exact";
    std::optional<std::string> ior, f0, f90, k, material, angles, steps;
    std::string format = "table";
    std::optional<std::string> output;
    bool schlick_error = false;
};
int do_fresnel(const FresnelArgs& args);
/// What `glance fresnel` evaluates, from its options (the library's rules: fresnel_surface).
FresnelRequest fresnel_request(const FresnelArgs& args);

struct PlotArgs {
    std::string output = "fresnel.svg";
    std::string iors = "1.33,1.5,2.42";
    std::string models = "exact,schlick";
    std::optional<std::string> materials;
};
int do_plot(const PlotArgs& args);

/// The Fresnel parameters' ranges of glance/fresnel/fresnel.h as help texts write them: "[0.001, 1000]".
std::string eta_range();
std::string f0_range();
std::string k_range();

/// glance batch's command line (docs/BATCH.md).
struct BatchArgs {
    std::string job;              ///< the job file; empty with keys
    std::optional<std::string> output_dir, only, threads;
    bool list = false, keys = false, quiet = false;
};
int do_batch(const BatchArgs& args);
/// The job file's keys, the options table's batch rows, as a Markdown table (docs/BATCH.md holds it).
std::string batch_keys_table();

std::string json_string(std::string_view s);
/// Every number glance writes into JSON: %.<digits>g (or %.<digits>f with fixed, for --timings,
/// which bench/render.sh reads as plain decimals), or null when v is NaN or infinite, which JSON
/// cannot hold.
std::string json_number(double v, int digits = 9, bool fixed = false);


} // namespace glance::cli
