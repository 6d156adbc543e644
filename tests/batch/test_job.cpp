// A job file into a Job and its items (glance/batch/job.h): the errors and their lines, the
// product of the axes, each item's RenderJob, the cameras' views.
#include "support.h"

#include "glance/batch/job.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <set>

namespace {

std::string parse_error(const std::string& text) {
    return test::error_of([&] { glance::parse_job(text, "job.toml"); });
}

glance::Job parse(const std::string& text) { return glance::parse_job(text, "job.toml"); }

} // namespace

TEST(BatchJob, ErrorsNameTheFileTheLineAndTheKey) {
    EXPECT_EQ(parse_error("size = [64, 64]\n\nior = \"abc\"\n"), "job.toml:3: ior: 'abc' is not a number");
    EXPECT_EQ(parse_error("spp = 5000\n"), "job.toml:1: spp: 5000 must be between 1 and 4096");
    EXPECT_EQ(parse_error("spp = 2.5\n"), "job.toml:1: spp: 2.5 is not a whole number");
    EXPECT_EQ(parse_error("shadows = 1\n"), "job.toml:1: shadows: true or false");
    EXPECT_EQ(parse_error("\n[[looks]]\nname = \"a\"\niorr = 2\n"), "job.toml:4: 'iorr' is not a key of a job (docs/BATCH.md lists the keys)");
    EXPECT_EQ(parse_error("size = [64, 64\n").substr(0, 11), "job.toml:1:");
    EXPECT_EQ(parse_error("a = 1\nb = = 2\n").substr(0, 11), "job.toml:2:") << "a syntax error's line";
    EXPECT_EQ(parse_error("tonemap = \"filmic\"\n"), "job.toml:1: tonemap: 'filmic' is not one of none, reinhard, aces");
    EXPECT_EQ(parse_error("camera_pos = [1, 2]\n"), "job.toml:1: camera_pos: give three numbers x,y,z");
    EXPECT_EQ(parse_error("[vary]\nblend = [\"exact\", \"exactt\"]\n").substr(0, 18), "job.toml:2: blend:");
    EXPECT_EQ(parse_error("[[looks]]\nname = \"a\"\n\n[[looks]]\nname = \"a\"\n"),
              "job.toml:4: looks: the name 'a' is taken (line 1); give each a name");
    EXPECT_EQ(parse_error("output = \"{model}_{colour}.png\"\n"),
              "job.toml:1: output: '{colour}' is none of {model} {map} {look} {camera} {frame} {view}");
    EXPECT_EQ(parse_error("output = \"../{model}_{frame}.png\"\n"),
              "job.toml:1: output: '../teapot_0.png' must stay inside the output folder");
    EXPECT_EQ(parse_error("model = \"sphere\"\nmodels = [\"torus\"]\n"), "job.toml:1: model: give model or models, not both");
    EXPECT_EQ(parse_error("[[cameras]]\nturntable = 4\ncamera_pos = [0, 0, 5]\n"),
              "job.toml:1: cameras: a turntable or orbit places its own views: give distance and look_at, not camera_pos or camera");
    EXPECT_EQ(parse_error("[[cameras]]\norbit = 0\n"), "job.toml:2: cameras: orbit: give a number in [1, 100000]");
}

TEST(BatchJob, TwoItemsWritingOneFileIsAnError) {
    const std::string e = parse_error("output = \"{model}.png\"\n[[cameras]]\nturntable = 2\n");
    EXPECT_EQ(e, "job.toml:1: output: '{model}.png' names one file 'teapot.png' for teapot/default/default/turntable/0000 and "
                 "teapot/default/default/turntable/0001: add {camera}, {view} or {frame}");
}

// 2 models × 3 maps (one map turned twice) × 4 looks (2 looks × 2 blends) × 4 views (a fixed
// camera and a turntable of 3): 96 items, models outermost, each id and output its own.
TEST(BatchJob, ItemsAreTheProductOfTheAxesModelsOutermost) {
    const glance::Job job = parse(R"(
size = [32, 32]
models = ["sphere", { path = "torus", name = "ring" }]
maps = ["default", { path = "default", name = "sky", rotations = [90, 180] }]
[[looks]]
name = "gold"
material = "gold"
[[looks]]
name = "glass"
ior = 1.5
[vary]
blend = ["schlick", "exact"]
[[cameras]]
name = "front"
camera_pos = [0, 0, 5]
[[cameras]]
turntable = 3
)");
    ASSERT_EQ(job.models.size(), 2u);
    EXPECT_EQ(job.models[1].name, "ring");
    ASSERT_EQ(job.maps.size(), 3u);
    EXPECT_EQ(job.maps[1].name, "sky-r90");
    EXPECT_EQ(job.maps[2].name, "sky-r180");
    ASSERT_EQ(job.looks.size(), 4u);
    EXPECT_EQ(job.looks[0].name, "gold-schlick");
    EXPECT_EQ(job.looks[3].name, "glass-exact");
    const std::vector<glance::JobItem> items = glance::job_items(job);
    ASSERT_EQ(items.size(), 96u);
    std::set<std::string> ids, outputs;
    for (const glance::JobItem& i : items) ids.insert(i.id), outputs.insert(i.output);
    EXPECT_EQ(ids.size(), 96u);
    EXPECT_EQ(outputs.size(), 96u);
    for (std::size_t i = 1; i < items.size(); ++i) EXPECT_LE(items[i - 1].model, items[i].model) << "by model";
    for (std::size_t i = 1; i < 48; ++i) EXPECT_LE(items[i - 1].map, items[i].map) << "then by map";
    EXPECT_EQ(items[0].id, "sphere/default/gold-schlick/front/0000");
    EXPECT_EQ(items[0].output, "sphere_default_gold-schlick_0000.png");
    EXPECT_EQ(items[3].id, "sphere/default/gold-schlick/turntable/0002");
    EXPECT_EQ(items[3].frame, 3) << "frames count along the whole cameras axis";
    EXPECT_FALSE(items[0].placed.has_value());
    ASSERT_TRUE(items[2].placed.has_value());
    EXPECT_FLOAT_EQ(items[2].placed->azimuth_deg, 120.0f);
}

// Each item's RenderJob: the levels apply in order, a look's material replacing the job's ior;
// the library's range errors name the line of the setting that answers for them.
TEST(BatchJob, ItemJobsApplyTheLevelsInOrderAndErrorsNameTheirLine) {
    const glance::Job job = parse(R"(
size = [48, 32]
ior = 1.33
[[looks]]
name = "gold"
material = "gold"
[[looks]]
name = "water"
[[looks]]
name = "bad"
ior = 0
)");
    const std::vector<glance::JobItem> items = glance::job_items(job);
    ASSERT_EQ(items.size(), 3u);
    const glance::RenderJob gold = glance::item_job(job, items[0]);
    EXPECT_NE(gold.settings.look.material.conductor(), nullptr);
    EXPECT_EQ(gold.settings.film.width, 48);
    const glance::RenderJob water = glance::item_job(job, items[1]);
    ASSERT_TRUE(std::holds_alternative<glance::DielectricIndex>(water.settings.look.material.surface));
    EXPECT_FLOAT_EQ(std::get<glance::DielectricIndex>(water.settings.look.material.surface).eta, 1.33f);
    const glance::RenderJob bad = glance::item_job(job, items[2]);
    EXPECT_EQ(test::error_of([&] { glance::item_settings(job, items[2], bad); }), "job.toml:11: ior: 0 is outside [0.001, 1000]");
    EXPECT_NE(glance::item_parameters(job, items[0]), glance::item_parameters(job, items[1]));
}

TEST(BatchJob, ThreadsAreNotAParameterOfTheOutput) {
    const auto parameters = [](const std::string& text) {
        const glance::Job job = parse(text);
        return glance::item_parameters(job, glance::job_items(job)[0]);
    };
    EXPECT_EQ(parameters("spp = 2\nthreads = 1\n"), parameters("spp = 2\nthreads = 3\n"));
    EXPECT_NE(parameters("spp = 2\n"), parameters("spp = 3\n"));
}

TEST(BatchViews, ViewDirectionTurnsAboutUpRightHanded) {
    const glm::vec3 up(0, 1, 0), forward(0, 0, 1);
    const glm::vec3 a = glance::view_direction(up, forward, 0, 0), b = glance::view_direction(up, forward, 90, 0);
    const glm::vec3 c = glance::view_direction(up, forward, 0, 90);
    EXPECT_NEAR(a.z, 1, 1e-6);
    EXPECT_NEAR(b.x, 1, 1e-6) << "+Z turned +90 degrees about +Y is +X";
    EXPECT_NEAR(c.y, 1, 1e-6);
    const glm::vec3 d = glance::view_direction(up, forward, 30, 20);
    EXPECT_NEAR(glm::length(d), 1, 1e-6);
    EXPECT_NEAR(std::asin(d.y) * 180 / 3.14159265358979, 20, 1e-4);
}

TEST(BatchViews, TurntableViewsAreEvenlySpacedInAzimuth) {
    glance::JobCamera c;
    c.path = glance::CameraPath::Turntable, c.views = 24, c.elevation_deg = 20, c.azimuth_deg = 10;
    const std::vector<glance::JobView> v = glance::camera_views(c);
    ASSERT_EQ(v.size(), 24u);
    for (int i = 0; i < 24; ++i) {
        EXPECT_NEAR(v[std::size_t(i)].azimuth_deg, std::fmod(10 + 15.0 * i, 360.0), 1e-4);
        EXPECT_FLOAT_EQ(v[std::size_t(i)].elevation_deg, 20);
    }
}

// The Fibonacci lattice covers the sphere evenly: its directions' mean is near the centre, and
// each octant holds about an eighth; a hemisphere stays above the horizon.
TEST(BatchViews, OrbitViewsSpreadEvenlyOverTheSphereOrHemisphere) {
    glance::JobCamera c;
    c.path = glance::CameraPath::Orbit, c.views = 400;
    const std::vector<glance::JobView> sphere = glance::camera_views(c);
    ASSERT_EQ(sphere.size(), 400u);
    glm::dvec3 mean(0);
    int octant[8] = {};
    for (const glance::JobView& v : sphere) {
        const glm::vec3 d = glance::view_direction({0, 1, 0}, {0, 0, 1}, v.azimuth_deg, v.elevation_deg);
        mean += glm::dvec3(d) / 400.0;
        ++octant[(d.x > 0) + 2 * (d.y > 0) + 4 * (d.z > 0)];
    }
    EXPECT_LT(glm::length(mean), 0.01);
    for (const int n : octant) EXPECT_NEAR(n, 50, 6);
    c.hemisphere = true;
    for (const glance::JobView& v : glance::camera_views(c)) {
        EXPECT_GT(v.elevation_deg, 0.0f);
        EXPECT_LE(v.elevation_deg, 89.0f);
    }
}

// An item with layers writes an EXR beside its image, or the one EXR its pattern names.
TEST(BatchJob, LayersGoToAnExrBesideTheImageOrToThePatternsExr) {
    const auto first = [](const std::string& text) { return glance::job_items(parse(text))[0]; };
    const glance::JobItem plain = first("output = \"{model}/{look}_{frame:03}.png\"\n");
    EXPECT_EQ(plain.output, "teapot/default_000.png");
    EXPECT_EQ(plain.layers_output, "");
    const glance::JobItem beside = first("aov = [\"depth\"]\noutput = \"{model}/{look}_{frame:03}.png\"\n");
    EXPECT_EQ(beside.layers_output, "teapot/default_000.exr");
    const glance::JobItem one = first("aov = \"depth,normal\"\noutput = \"{model}_{view}.exr\"\n");
    EXPECT_EQ(one.output, "teapot_0.exr");
    EXPECT_EQ(one.layers_output, one.output);
    const glance::JobItem looks = first("output = \"{model}_{frame}.png\"\n[[looks]]\nname = \"a\"\naov = [\"alpha\"]\n");
    EXPECT_EQ(looks.layers_output, "teapot_0.exr") << "a look's layers";
}
