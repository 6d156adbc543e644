// glance/options/options.h — every option of a render, written once (docs/OPTIONS.md).
//
// One table row per option: its key, type, unit, range, default, help and the front ends that
// take it. From it are made the glance program's flags (--camera-pos), the Python module's
// keyword arguments (camera_pos=) with their docstring and stubs, the viewer panel's ranges and a
// batch job file's keys. A front end turns what its user typed into an OptionValue (text through
// parse_option_text; Python's numbers and tuples as they are), set_option() checks its type and
// writes it into a RenderJob, and complete_job() checks what depends on several options. The
// library then validates the settings it receives (render.h's ValidSettings); the table states
// the ranges the library checks, from the same constants (a test holds the two together).
//
// The table names options by key; Error::field() names library fields. option_for_field() maps one
// to the other so that each front end can say an error its own way ("--ior: ..." or "ior: ...").
#pragma once

#include "glance/env/env.h"
#include "glance/core/export.h"
#include "glance/io/file_access.h"
#include "glance/image/image.h"
#include "glance/render/render.h"
#include "glance/scene/scene.h"

#include <glm/vec3.hpp>

#include <algorithm>
#include <functional>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

namespace glance {

/// The front ends an option belongs to, as bits of OptionInfo::fronts.
namespace front {
inline constexpr unsigned render = 1u, compare = 2u, view = 4u, python = 8u, batch = 16u;
inline constexpr unsigned program = render | compare | view; ///< every command of the glance program
} // namespace front

enum class OptionType {
    Flag,   ///< on when given (a bool in Python and in a job file)
    Int,    ///< a whole number in [min, max], checked here
    Number, ///< a finite number; [min, max] is the library's range, checked where it validates
    Vec3,   ///< three finite numbers x,y,z, each in [min, max] (the library's range)
    Size,   ///< WIDTHxHEIGHT, two whole numbers ≥ 1 (the size limits are the film's)
    Text,   ///< a word or a path; choices, when listed, are the words allowed
    List,   ///< comma-separated words
};

/// A value as a front end has it, before the table checks it: a flag, a number, numbers (a vector
/// or a size), text, or a list of words.
using OptionValue = std::variant<bool, double, std::vector<double>, std::string, std::vector<std::string>>;

enum class Backend { Cpu, Gl };

/// Everything a render needs that comes from the options: what to load, the settings, how to
/// write the result. A front end starts from default_job() and set_option()s what its user gave.
struct RenderJob {
    std::string model = "teapot"; ///< a path, a built-in name, or "-" (standard input)
    std::string env = "default";  ///< a path, "default", or "-"
    std::string output;           ///< the image or sheet to write (render, compare)
    RenderSettings settings;      ///< not yet validated: a front end makes ValidSettings of them
    WriteOptions write;           ///< exposure, tone map and the comment the image records
    EnvRange range = EnvRange::Hdr;
    float env_rotate = 0.0f;                  ///< degrees about +Y
    std::optional<glm::vec3> camera_pos, look_at; ///< as given (place_camera puts the camera)
    std::optional<std::string> camera;        ///< which of the model file's cameras, as given
    ReadLimits read;                          ///< for the model, the map and every file they name
    Backend backend = Backend::Cpu;
    bool quiet = false, timings = false;
    /// The keys set_option() was given (defaults are not), in order: what the user chose.
    std::vector<std::string_view> given;
    bool was_given(std::string_view key) const { return std::find(given.begin(), given.end(), key) != given.end(); }
};

/// One option. Options of the same key may appear once per front end (compare's --size has its
/// own default and help); option() finds the row of a front.
struct OptionInfo {
    std::string_view key;  ///< the Python keyword and job-file key; the program's flag is --key with - for _
    OptionType type = OptionType::Text;
    std::string_view form; ///< the value's form in help texts: "X,Y,Z", "DEG", "WxH"
    std::string_view unit; ///< "degrees", "stops", "MiB", or empty
    double min = -std::numeric_limits<double>::infinity();
    double max = std::numeric_limits<double>::infinity();
    std::string_view default_text; ///< as a user writes it; empty: unset unless given
    std::string help;              ///< one paragraph; other options appear as {key} (spell_help)
    unsigned fronts = 0;
    std::vector<std::string_view> fields;  ///< the library fields (Error::field) it answers for
    std::vector<std::string_view> choices; ///< Text: the words allowed, when fixed
    void (*set)(RenderJob&, const OptionValue&) = nullptr; ///< after the checks of set_option
    bool positional = false;  ///< the program takes it without a flag (the model)
    char short_flag = 0;      ///< the program's one-letter flag, or 0
};

/// Every option, render's first, in the order help texts list them.
GLANCE_API std::span<const OptionInfo> render_options();
/// The row of key for a front end, or nullptr.
GLANCE_API const OptionInfo* option(std::string_view key, unsigned front);
/// The option that answers for a library field ("camera position" → camera_pos) in a front end,
/// or nullptr.
GLANCE_API const OptionInfo* option_for_field(std::string_view field, unsigned front);

/// The text a user typed for an option, as its type: throws Error(key, "'x' is not a number")
/// and the like. Flags take "true" or "false"; a List splits at commas.
GLANCE_API OptionValue parse_option_text(const OptionInfo& option, std::string_view text);
/// Checks value against the option's type (and an Int's range) and writes it into job; a text
/// value for a numeric option is parsed as parse_option_text does. Throws Error(key, problem).
GLANCE_API void set_option(RenderJob& job, const OptionInfo& option, const OptionValue& value);
/// The job of a front end before its user says anything: every row's default.
GLANCE_API RenderJob default_job(unsigned front);
/// The checks between options, after the last set_option: one of ior, f0 and material; the look
/// flags given replace the file's; the camera stand-in until the model is loaded.
GLANCE_API void complete_job(RenderJob& job);

/// A range as help texts write it ("[0.001, 1000]"), and F0's, rounded down so that the value
/// written lies inside it ("[0, 0.996]").
GLANCE_API std::string range_text(double lo, double hi);
GLANCE_API std::string f0_range_text();

/// An option's help with each {key} as the front end spells it (spell("ior") → "--ior").
GLANCE_API std::string spell_help(std::string_view help, std::string (*spell)(std::string_view key));
/// A library error as a front end's user reads it: "<option>: <problem>", each field of
/// Error::field() ("ior", or "ior, f0 and material") spelled as the option that answers for it
/// in that front end; what() itself when it names no field, a field no option answers for as
/// the library names it.
GLANCE_API std::string message_for(const Error& e, unsigned front, std::string (*spell)(std::string_view key));
/// The same for any front end's words: word(field) for each field, empty to keep the field's name.
GLANCE_API std::string spell_error(const Error& e, const std::function<std::string(std::string_view field)>& word);

/// The camera: the model file's (its first, or job.camera by NAME|INDEX; its aspect ratio sets
/// the height unless the size was given) when no camera option was given, otherwise glance's
/// framing of the scene, then the user's placement (checked). A default file camera that cannot
/// see the model or make an image is skipped: the returned warning says why (empty when none).
GLANCE_API std::string place_camera(ValidSettings& settings, const RenderJob& job, const Scene& scene);

// ---- text as values: the grammar of every front end that reads text (the program, job files) ----

/// A finite number (double for tables, float for rendering); field names the option in errors.
GLANCE_API double parse_real(std::string_view text, std::string_view field);
GLANCE_API float parse_float(std::string_view text, std::string_view field);
/// A whole number in [lo, hi].
GLANCE_API int parse_int(std::string_view text, std::string_view field, int lo, int hi);
/// "x,y,z" with three finite numbers.
GLANCE_API glm::vec3 parse_vec3(std::string_view text, std::string_view field);
/// "WxH" with positive whole numbers (the size limit is the film's to check).
GLANCE_API std::pair<int, int> parse_size(std::string_view text, std::string_view field);
/// The items of a comma-separated list, empty items kept ("a,,b" has three).
GLANCE_API std::vector<std::string> split_list(std::string_view text);
/// "env", "transparent" or "r,g,b" (the colour's range is the film's to check).
GLANCE_API Background parse_background(std::string_view text, std::string_view field = "background");
/// "hdr" or "ldr".
GLANCE_API EnvRange parse_env_range(std::string_view text, std::string_view field = "env_range");

/// glance fresnel's surface, and the Python module's glance.fresnel.reflectance: a model of the
/// registry on a named material, an index (a conductor with k), or an F0.
struct FresnelRequest {
    std::string model = "exact";
    std::optional<double> ior, f0, f90, k;
    std::optional<std::string> material;
};
/// What it evaluates: the model (f90 folded in), the surface per channel and the model's
/// parameter per channel, checked by the registry's rules. Errors name the fields ior, f0, f90,
/// k, material and fresnel.
struct FresnelSurface {
    FresnelChoice choice;
    int channels = 1; ///< 3 for a named conductor (R, G, B)
    std::array<ChannelInterface<double>, 3> channel{};
    std::array<double, 3> param{};
};
GLANCE_API FresnelSurface fresnel_surface(const FresnelRequest& request);

} // namespace glance
