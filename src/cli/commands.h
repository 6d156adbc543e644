// Internal to the cli module: the commands behind glance::cli::run.
#pragma once

#include "cli.h"
#include "glance/error.h"
#include "glance/fresnel_model.h"
#include "glance/env.h"
#include "glance/image.h"
#include "glance/render.h"
#include "glance/scene.h"

#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include <cstdio>
#include <unistd.h>

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace glance::cli {

enum class Command { Render, Compare, View, Fresnel, Plot, Info };

/// The flag that sets a library field in a command ("ior" is --ior; "fresnel" is --blend in
/// render, --model in fresnel), or empty.
std::string_view flag_for(Command command, std::string_view field);
/// A library error as the command's user reads it: "<flag>: <problem>" when its field has a flag.
std::string message_for(Command command, const Error& e);

struct RenderArgs {
    std::string model = "teapot";
    std::string env = "default";
    std::string env_range = "hdr";
    std::string env_rotate = "0";
    std::string output = "glance.png";
    std::string size = "800x800";
    std::string spp = "4";
    std::string fov = "40";
    std::optional<std::string> camera_pos, look_at;
    std::string up = "0,1,0";
    std::string blend = "schlick";
    std::optional<std::string> ior, f0;
    std::optional<std::string> diffuse, specular, shininess;
    std::optional<std::string> material;
    bool shadows = false;
    std::string background = "env";
    std::string exposure = "0";
    std::optional<std::string> tonemap;
    std::string threads = "0";
    std::string max_side = "32768", max_pixels = "268435456";
    std::string max_file_mib = "1024";
    bool quiet = false;
    bool timings = false;   ///< print per-stage wall times on stderr
    bool trace_only = false; ///< trace the rays only (the floor), write nothing
    std::string command_line; ///< stored in the image (WriteOptions::comment)
    std::string backend = "cpu"; ///< render only: cpu (Embree) or gl (OpenGL, glance/gl.h)
    std::optional<std::string> camera;   ///< NAME|INDEX|auto: which of the model file's cameras
    bool size_given = false, fov_given = false, up_given = false; ///< typed, not the defaults
    std::optional<std::string> polarizer; ///< DEG: the polarizing filter (Look::polarizer_deg)
    std::optional<std::string> aov;       ///< render only: layers beside the beauty, comma-separated
};


/// Everything a render needs that comes from the options, parsed and checked before any file
/// is read.
struct RenderJob {
    RenderSettings settings; ///< parsed, not yet checked: the command makes ValidSettings of it
    WriteOptions output;
    EnvRange range = EnvRange::Hdr;
    float env_rotate = 0.0f;
    std::optional<glm::vec3> camera_pos, look_at;
    std::optional<std::string> camera; ///< --camera as given
    bool size_given = false, fov_given = false, up_given = false;
    ReadLimits read; ///< for the model and the map, and every file they name
};

/// Which command add_render_options serves: compare sets its own blend and range and writes a
/// sheet; view has a window instead of an output file, and no threads or backend to choose.
enum class OptionSet { Render, Compare, View };
/// Adds the options shared by render, compare and view.
void add_render_options(CLI::App& cmd, RenderArgs& args, OptionSet set);
RenderJob parse_render_args(const RenderArgs& args);
/// The names --aov accepts, comma-separated, for help texts and messages.
std::string layer_names();
/// The checks an output image passes before any file is read: its format from its name, no PFM
/// for a transparent background, the writing policy (check_writable), and not one of the inputs.
ImageFormat check_output_image(const std::string& path, const RenderArgs& args, const RenderJob& job);
/// After loading: the output is none of the files the model named (.mtl, textures, glTF buffers
/// and images), which are known only once it is read.
void check_not_a_model_file(const std::string& output, const Scene& scene);
/// The camera: the model file's (its first, or --camera NAME|INDEX; its aspect ratio sets the
/// height unless --size was given) when no camera flag was given, otherwise the default framing
/// the scene, then the user's placement (checked). A default file camera that cannot see the model
/// or make an image is skipped: the returned warning says why (empty when none).
std::string place_camera(ValidSettings& settings, const RenderJob& job, const Scene& scene);
void warn(bool quiet, const std::string& message);
void report_loading(const RenderArgs& args, const Scene& scene, const Environment& env);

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


int do_render(const RenderArgs& args);

struct ViewArgs {
    std::optional<std::string> frames;
    std::optional<std::string> screenshot;
    std::string spin = "0";
    std::vector<std::string> drops;
    std::string keys;
    std::vector<std::string> drags; ///< X0,Y0,X1,Y1 each: a left drag within one frame
};
int do_view(const RenderArgs& args, const ViewArgs& view);
int do_compare(const RenderArgs& args, const std::string& panels, bool panels_only = false);
int do_info(const std::string& path, bool json);

struct FresnelArgs {
    std::string model = "exact";
    std::optional<std::string> ior, f0, f90, k, material, angles, steps;
    std::string format = "table";
    std::optional<std::string> output;
    bool schlick_error = false;
};
int do_fresnel(const FresnelArgs& args);
/// What `glance fresnel` evaluates, from its options: the model (with --f90 folded in), the
/// surface per channel (a named material, an index, a conductor's eta and k, or an F0) and the
/// model's parameter per channel, all checked by the registry's rules. The Python module's
/// glance.fresnel.reflectance reads the same.
struct FresnelSurface {
    FresnelChoice choice;
    int channels = 1; ///< 3 for a named conductor (R, G, B)
    std::array<ChannelInterface<double>, 3> channel{};
    std::array<double, 3> param{};
};
FresnelSurface fresnel_surface(const FresnelArgs& args);

struct PlotArgs {
    std::string output = "fresnel.svg";
    std::string iors = "1.33,1.5,2.42";
    std::string models = "exact,schlick";
    std::optional<std::string> materials;
};
int do_plot(const PlotArgs& args);

/// The Fresnel parameters' ranges of glance/fresnel.h as help texts write them: "[0.001, 1000]".
std::string eta_range();
std::string f0_range();
std::string k_range();

std::string json_string(std::string_view s);
/// Every number glance writes into JSON: %.<digits>g (or %.<digits>f with fixed, for --timings,
/// which bench/render.sh reads as plain decimals), or null when v is NaN or infinite, which JSON
/// cannot hold.
std::string json_number(double v, int digits = 9, bool fixed = false);

/// --exposure, stops: 2^exposure stays a normal, finite, non-zero float, so exposure × radiance
/// is never NaN (it may round to infinity, which the tone map and the writers clamp).
inline constexpr float kMinExposure = -64.0f, kMaxExposure = 64.0f;

} // namespace glance::cli
