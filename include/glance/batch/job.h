// glance/batch/job.h — a batch job: axes whose cartesian product makes the items (docs/BATCH.md).
//
// A job is read from a TOML file (read_job) whose keys are the options table's rows for the
// batch front end (glance/options/options.h), with the same types and messages, plus the axes:
// models, maps (each with its rotations), looks (named sets of options, times the product of
// the vary table), and cameras (explicit ones, turntables, orbit spheres). Every item is one
// model × map × look × camera view; item_job() makes its RenderJob from the settings of the job,
// then of its model, map, look and camera, in that order, so a later one overrides.
//
// Errors are one line "<file>:<line>: <key>: <problem>", the key as the job file writes it.
#pragma once

#include "glance/core/export.h"
#include "glance/options/options.h"
#include "glance/render/render.h"
#include "glance/scene/scene.h"

#include <optional>
#include <string>
#include <vector>

namespace glance {

/// One option as the job file gives it, with the line it is on (0: made by glance).
struct JobSetting {
    const OptionInfo* option = nullptr;
    OptionValue value;
    int line = 0;
};

/// One value of an axis: its name (in output names and ids) and the options it sets.
struct AxisValue {
    std::string name;
    std::vector<JobSetting> settings;
    int line = 0;
};

/// How a camera entry places its views.
enum class CameraPath {
    Fixed,     ///< one view: the options it sets (camera, camera_pos, look_at, up, fov), or the framing
    Turntable, ///< views around the up axis at one elevation, evenly spaced in azimuth
    Orbit,     ///< views spread evenly over a sphere or its upper half (a Fibonacci lattice)
};

/// One entry of the cameras axis. Turntables and orbits look at the model's centre (or look_at)
/// from distance, by default the framing's (the model's bounding sphere fills the view at fov).
struct JobCamera {
    std::string name;
    CameraPath path = CameraPath::Fixed;
    int views = 1;
    float elevation_deg = 20.0f; ///< Turntable: above the horizon
    float azimuth_deg = 0.0f;    ///< Turntable: of the first view, counter-clockwise about up from the framing's side
    bool hemisphere = false;     ///< Orbit: the upper half only
    std::optional<float> distance;
    std::vector<JobSetting> settings;
    int line = 0;
};

/// Where one view of a turntable or orbit stands, seen from the point it looks at.
struct JobView {
    float azimuth_deg = 0.0f, elevation_deg = 0.0f;
};

/// The default output name pattern.
inline constexpr std::string_view kDefaultOutputPattern = "{model}_{map}_{look}_{frame:04}.png";

struct Job {
    std::string file;                 ///< as named to read_job, for messages
    std::vector<JobSetting> settings; ///< the job's own options, before every axis's
    std::vector<AxisValue> models, maps, looks;
    std::vector<JobCamera> cameras;
    std::string output = std::string(kDefaultOutputPattern); ///< the output name pattern
    int output_line = 0;
};

/// One model × map × look × camera view.
struct JobItem {
    std::string id; ///< model/map/look/camera/view, unique in the job
    std::size_t model = 0, map = 0, look = 0, camera = 0;
    int view = 0;  ///< within its camera entry
    int frame = 0; ///< along the whole cameras axis: unique per model, map and look
    std::optional<JobView> placed; ///< a turntable's or orbit's view; none for a fixed camera
    std::string output;            ///< the image's path, relative to the output folder
    std::string layers_output;     ///< the EXR of the layers when the item writes any (may be output itself)
};

/// Reads and checks a job file: TOML syntax, the keys, each value's type (set_option's checks on
/// the table's defaults), names unique per axis, the output pattern and its names. Throws
/// glance::Error "<file>:<line>: <problem>".
GLANCE_API Job read_job(const std::string& path);
/// The same from text; name stands for the file in messages.
GLANCE_API Job parse_job(std::string_view text, const std::string& name);

/// Every item, models outermost, then maps, looks and camera views: the order a run takes, each
/// model loaded once and each map used while its model is.
GLANCE_API std::vector<JobItem> job_items(const Job& job);

/// The item's RenderJob: the batch defaults, then the settings of the job, its model, map, look
/// and camera, then complete_job. Throws glance::Error "<file>:<line>: <key>: <problem>", the line
/// of the setting that answers for the field (that of the item's last setting of the key).
GLANCE_API RenderJob item_job(const Job& job, const JobItem& item);
/// ValidSettings of an item's RenderJob, with the same errors.
GLANCE_API ValidSettings item_settings(const Job& job, const JobItem& item, const RenderJob& render);
/// An error of the library about an item's settings as the job file's user reads it.
GLANCE_API Error job_error(const Job& job, const JobItem& item, const Error& e);

/// The parameters that decide an item's output, as JSON (an object, keys in a fixed order): two
/// items with the same text render the same bytes. For the manifest.
GLANCE_API std::string item_parameters(const Job& job, const JobItem& item);

/// Places an item's camera once its model is loaded: place_camera's, then for a turntable or
/// orbit view the position at the camera's distance (or the framing's) from the point looked at.
/// Returns place_camera's warning.
GLANCE_API std::string place_item_camera(ValidSettings& settings, const RenderJob& render, const Job& job, const JobItem& item,
                                         const Scene& scene);

/// The direction from the point looked at toward the camera: azimuth counter-clockwise about up
/// from forward (perpendicular to up), elevation above the plane perpendicular to up.
GLANCE_API glm::vec3 view_direction(glm::vec3 up, glm::vec3 forward, float azimuth_deg, float elevation_deg);
/// The views of a camera entry: a turntable's evenly spaced azimuths, an orbit's Fibonacci lattice
/// (elevations kept within 89° of the horizon, so that no view looks along up); one view of
/// azimuth 0 and elevation 0 for a fixed camera (unused).
GLANCE_API std::vector<JobView> camera_views(const JobCamera& camera);

} // namespace glance
