#include "glance/render.h"

#include "glance/error.h"
#include "glance/fresnel.h"
#include "glance/materials.h"

#include <embree3/rtcore.h>
#include <fmt/core.h>
#include <glm/glm.hpp>
#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <numbers>
#include <unistd.h>

namespace glance {

struct SceneAccel::Impl {
    RTCDevice device = nullptr;
    RTCScene scene = nullptr;
    Impl() = default;
    Impl(const Impl&) = delete;
    Impl& operator=(const Impl&) = delete;
    ~Impl() {
        if (scene) rtcReleaseScene(scene);
        if (device) rtcReleaseDevice(device);
    }
};

namespace {
constexpr float kPi = std::numbers::pi_v<float>;
constexpr int kTile = 16;

float parse_unit_number(std::string_view text, std::string_view spec) {
    float v = 0.0f;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc() || end != text.data() + text.size() || !(v >= 0.0f && v <= 1.0f))
        throw Error("--blend: '" + std::string(spec) + "': the value must be a number in [0, 1]");
    return v;
}
} // namespace

Blend parse_blend(std::string_view spec) {
    const auto colon = spec.find(':');
    const std::string_view name = spec.substr(0, colon);
    const bool has_arg = colon != std::string_view::npos;
    const std::string_view arg = has_arg ? spec.substr(colon + 1) : std::string_view{};
    Blend b;
    if (name == "constant" && has_arg) {
        b.mode = BlendMode::Constant;
        b.constant = parse_unit_number(arg, spec);
    } else if (name == "exact" && !has_arg) {
        b.mode = BlendMode::Exact;
    } else if (name == "cook-torrance" && !has_arg) {
        b.mode = BlendMode::CookTorrance;
    } else if (name == "schlick" && !has_arg) {
        b.mode = BlendMode::Schlick;
    } else if (name == "schlick" && has_arg) {
        b.mode = BlendMode::SchlickF90;
        b.f90 = parse_unit_number(arg, spec);
    } else {
        throw Error("--blend: unknown blend '" + std::string(spec) +
                    "' (valid: constant:K, exact, cook-torrance, schlick, schlick:F90)");
    }
    return b;
}

void apply_named_material(Material& material, std::string_view name) {
    const OpticalMaterial& m = find_material(name);
    if (m.conductor) {
        material.conductor = ConductorIndex{m.eta, m.k};
    } else {
        material.ior = m.ior;
        material.conductor.reset();
    }
    material.f0.reset();
}

glm::vec3 blend_factor(const Blend& blend, const Material& m, float c) {
    namespace fr = glance::fresnel;
    if (m.conductor) {
        const ConductorIndex& ci = *m.conductor;
        glm::vec3 f;
        for (int i = 0; i < 3; ++i) {
            const float f0 = fr::conductor_f0(ci.eta[i], ci.k[i]);
            switch (blend.mode) {
            case BlendMode::Constant: f[i] = blend.constant; break;
            case BlendMode::Exact:
            case BlendMode::CookTorrance: f[i] = fr::conductor(c, ci.eta[i], ci.k[i]); break; // validate() refuses CT
            case BlendMode::Schlick: f[i] = fr::schlick(f0, c); break;
            case BlendMode::SchlickF90: f[i] = fr::schlick(f0, blend.f90, c); break;
            }
        }
        return f;
    }
    const float eta = m.f0 ? fr::ior_from_f0(*m.f0) : m.ior;
    const float f0 = m.f0 ? *m.f0 : fr::f0_from_ior(m.ior);
    switch (blend.mode) {
    case BlendMode::Constant: return glm::vec3(blend.constant);
    case BlendMode::Exact: return glm::vec3(fr::dielectric(c, eta));
    case BlendMode::CookTorrance: return glm::vec3(fr::cook_torrance(c, eta));
    case BlendMode::Schlick: return glm::vec3(m.f0 ? fr::schlick(f0, c) : fr::schlick_dielectric(c, eta));
    case BlendMode::SchlickF90: return glm::vec3(fr::schlick(f0, blend.f90, c));
    }
    return glm::vec3(0.0f);
}

void validate(const RenderSettings& s) {
    check_image_size("--size", s.width, s.height, s.limits);
    // The float image, the 8-bit copy and the encoder's buffer: about 24 bytes a pixel.
    const double need = double(s.width) * double(s.height) * 24.0;
    const double have = double(sysconf(_SC_PHYS_PAGES)) * double(sysconf(_SC_PAGESIZE));
    if (have > 0 && need > 0.75 * have)
        throw Error("--size: " + std::to_string(s.width) + "x" + std::to_string(s.height) +
                    " needs about " + std::to_string(int(need / (1 << 20))) + " MiB, more than this machine can give");
    if (s.spp < 1 || s.spp > 4096) throw Error("--spp: must be between 1 and 4096");
    s.camera.validate();
    const auto in_unit = [](glm::vec3 v) {
        return v.x >= 0.0f && v.x <= 1.0f && v.y >= 0.0f && v.y <= 1.0f && v.z >= 0.0f && v.z <= 1.0f;
    };
    if (!in_unit(s.material.diffuse)) throw Error("--diffuse: each component must be in [0, 1]");
    if (!in_unit(s.material.specular)) throw Error("--specular: each component must be in [0, 1]");
    if (!(s.material.shininess >= 0.0f && s.material.shininess <= 1e6f)) throw Error("--shininess: must be in [0, 1e6]");
    // The Fresnel parameters, in the one set of ranges of glance/fresnel.h.
    fresnel::check_eta(s.material.ior, "ior");
    if (s.material.f0) fresnel::check_f0(*s.material.f0, "f0");
    if (s.material.conductor)
        for (int i = 0; i < 3; ++i) {
            fresnel::check_eta(s.material.conductor->eta[i], "conductor eta");
            fresnel::check_k(s.material.conductor->k[i], "conductor k");
        }
    fresnel::check_f90(s.blend.f90, "blend f90");
    fresnel::check_f90(s.blend.constant, "blend constant");
    if (s.threads < 0 || s.threads > 1024) throw Error("--threads: must be between 0 (all cores) and 1024");
    if (s.material.conductor && s.blend.mode == BlendMode::CookTorrance)
        throw Error("--blend cook-torrance: the closed form is for dielectrics; use exact or schlick for a conductor");
}

glm::vec3 shade(const Environment& env, const RenderSettings& s, glm::vec3 n, glm::vec3 v, float light_visible) {
    const Material& m = s.material;
    const float c = std::clamp(glm::dot(n, v), 0.0f, 1.0f);
    const glm::vec3 r = 2.0f * c * n - v;
    const glm::vec3 f = blend_factor(s.blend, m, c);
    glm::vec3 phong(0.0f);
    if (m.diffuse != glm::vec3(0.0f) || m.specular != glm::vec3(0.0f)) {
        const EnvLight& light = env.light();
        const glm::vec3 l = light.direction;
        const glm::vec3 i_l = light.irradiance * (light_visible / kPi);
        const float nl = glm::dot(n, l);
        phong = m.diffuse * (env.ambient_irradiance(n) / kPi + i_l * std::max(nl, 0.0f));
        if (nl > 0.0f) {
            const glm::vec3 h = glm::normalize(l + v);
            phong += m.specular * i_l * std::pow(std::max(glm::dot(n, h), 0.0f), m.shininess);
        }
    }
    return (glm::vec3(1.0f) - f) * phong + f * env.radiance(r);
}

namespace {


void embree_error(void*, RTCError code, const char* what) {
    // Reported as an exception by the caller through rtcGetDeviceError; nothing to do here but
    // keep Embree from printing.
    (void)code;
    (void)what;
}

void check(RTCDevice device, const char* step) {
    const RTCError e = rtcGetDeviceError(device);
    if (e == RTC_ERROR_OUT_OF_MEMORY) throw Error(std::string("out of memory while ") + step);
    if (e != RTC_ERROR_NONE) throw Error(std::string("Embree failed while ") + step + " (code " + std::to_string(int(e)) + ")");
}

void build(const Scene& scene, SceneAccel::Impl* es) {
    es->device = rtcNewDevice(nullptr);
    if (!es->device) throw Error("cannot create the Embree device");
    rtcSetDeviceErrorFunction(es->device, embree_error, nullptr);
    es->scene = rtcNewScene(es->device);
    rtcSetSceneBuildQuality(es->scene, RTC_BUILD_QUALITY_MEDIUM);
    unsigned id = 0;
    for (const Mesh& mesh : scene.meshes) {
        RTCGeometry g = rtcNewGeometry(es->device, RTC_GEOMETRY_TYPE_TRIANGLE);
        // Embree's own buffers are padded for its SIMD loads; shared std::vector storage is not.
        auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                              3 * sizeof(float), mesh.positions.size()));
        auto* t = static_cast<unsigned*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                                 3 * sizeof(unsigned), mesh.triangle_count()));
        check(es->device, "allocating mesh buffers");
        std::copy_n(&mesh.positions[0].x, mesh.positions.size() * 3, v);
        std::copy(mesh.indices.begin(), mesh.indices.end(), t);
        rtcCommitGeometry(g);
        rtcAttachGeometryByID(es->scene, g, id++);
        rtcReleaseGeometry(g);
    }
    for (const Sphere& sphere : scene.spheres) {
        RTCGeometry g = rtcNewGeometry(es->device, RTC_GEOMETRY_TYPE_SPHERE_POINT);
        auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4,
                                                              4 * sizeof(float), 1));
        check(es->device, "allocating sphere buffers");
        v[0] = sphere.center.x;
        v[1] = sphere.center.y;
        v[2] = sphere.center.z;
        v[3] = sphere.radius;
        rtcCommitGeometry(g);
        rtcAttachGeometryByID(es->scene, g, id++);
        rtcReleaseGeometry(g);
    }
    rtcCommitScene(es->scene);
    check(es->device, "building the BVH");
}

// PCG-style integer hash (M. O'Neill, PCG, 2014; the "pcg_hash" variant of Jarzynski & Olano,
// "Hash Functions for GPU Rendering", JCGT 2020): deterministic per pixel, independent of threads.
std::uint32_t pcg_hash(std::uint32_t v) {
    const std::uint32_t state = v * 747796405u + 2891336453u;
    const std::uint32_t word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
    return (word >> 22u) ^ word;
}
float to_unit(std::uint32_t x) { return float(x >> 8) * (1.0f / 16777216.0f); }

// Sample k of n in the unit square: the centre for n = 1, a jittered grid when n is a square,
// otherwise n-rooks (Latin hypercube: one sample in every row and every column of an n × n grid).
glm::vec2 stratified(int k, int n, std::uint32_t seed, const std::vector<int>& perm) {
    if (n == 1) return {0.5f, 0.5f};
    const float jx = to_unit(pcg_hash(seed ^ (std::uint32_t(k) * 2u + 1u)));
    const float jy = to_unit(pcg_hash(seed ^ (std::uint32_t(k) * 2u + 2u) * 0x9e3779b9u));
    const int root = int(std::lround(std::sqrt(float(n))));
    if (root * root == n) return {(float(k % root) + jx) / root, (float(k / root) + jy) / root};
    return {(float(k) + jx) / n, (float(perm[k]) + jy) / n};
}

glm::vec3 aov_value(const RenderSettings& s, float c) {
    if (s.aov == Aov::Fresnel) return blend_factor(s.blend, s.material, c);
    Blend schlick, exact;
    schlick.mode = BlendMode::Schlick;
    exact.mode = BlendMode::Exact;
    return glm::abs(blend_factor(schlick, s.material, c) - blend_factor(exact, s.material, c));
}

// ---- The camera against the scene, and the rays handed to Embree ---------------------------
// Embree asserts (SIGABRT) on a ray whose origin or direction has a component beyond 1.844e18
// (its FLT_LARGE) or whose tnear/tfar is NaN. glance's rays: origins within kMaxRayCoordinate,
// unit directions built in double from a validated camera, tnear 0, tfar +inf (which Embree
// accepts). Float resolution at the camera's distance must also stay well below the scene's
// size, so the camera position and look-at point must lie within kMaxCameraDistance scene radii
// of the scene's centre; the radius counts as at least kMinSceneRadius, so a tiny scene can still
// be seen from up to 100 units away.
constexpr double kMaxRayCoordinate = 1e18;
constexpr double kMaxCameraDistance = 1e5; // scene radii
constexpr double kMinSceneRadius = 1e-3;

bool traceable(glm::vec3 p) {
    return std::abs(p.x) <= float(kMaxRayCoordinate) && std::abs(p.y) <= float(kMaxRayCoordinate) &&
           std::abs(p.z) <= float(kMaxRayCoordinate); // false for NaN
}

// The bounding sphere in double (a float radius overflows for coordinates past 1e19).
double scene_radius(const Bounds& b) { return b.valid() ? 0.5 * glm::length(glm::dvec3(b.hi) - glm::dvec3(b.lo)) : 0.0; }

void check_camera_placement(const Camera& cam, const Bounds& bounds) {
    const glm::dvec3 centre = 0.5 * (glm::dvec3(bounds.lo) + glm::dvec3(bounds.hi));
    const double radius = std::max(scene_radius(bounds), kMinSceneRadius);
    const double limit = kMaxCameraDistance * radius;
    const auto check = [&](glm::vec3 p, const char* field) {
        const std::string where = fmt::format("{}: ({:g}, {:g}, {:g})", field, p.x, p.y, p.z);
        if (!traceable(p)) throw Error(fmt::format("{} has a coordinate beyond ±{:g}, outside the tracer's range", where, kMaxRayCoordinate));
        if (!bounds.valid()) return;
        const double d = glm::length(glm::dvec3(p) - centre);
        if (!(d <= limit))
            throw Error(fmt::format("{} is {:.3g} from the scene's centre, more than {:g} times the scene's radius ({:.3g})",
                                    where, d, kMaxCameraDistance, radius));
    };
    check(cam.position, "camera position");
    check(cam.look_at, "look-at");
}

void finish_tile(std::atomic<int>& done, int total, std::mutex& m, const RenderSettings& s) {
    const int finished = ++done;
    if (s.progress) {
        const std::lock_guard lock(m);
        s.progress(finished, total);
    }
}

} // namespace

SceneAccel::SceneAccel(const Scene& scene) : scene_(scene), impl_(std::make_unique<Impl>()) { build(scene, impl_.get()); }
SceneAccel::~SceneAccel() = default;
SceneAccel::SceneAccel(SceneAccel&&) noexcept = default;

Image render(const Scene& scene, const Environment& env, const RenderSettings& s) {
    validate(s);
    const SceneAccel accel(scene);
    return render(accel, env, s);
}

Image render(const SceneAccel& accel, const Environment& env, const RenderSettings& s) {
    validate(s);
    std::unique_ptr<tbb::global_control> threads;
    if (s.threads > 0) threads = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, s.threads);
    const Scene& scene = accel.scene();
    const SceneAccel::Impl* es = &accel.impl();

    const bool transparent = s.background.kind == Background::Kind::Transparent;
    Image img(s.width, s.height, transparent ? 4 : 3);
    const Camera& cam = s.camera;
    check_camera_placement(cam, scene.bounds());
    // The camera's frame in double: validate() guarantees a non-zero view and an up vector not
    // along it, and no finite float input overflows or underflows a squared length there.
    const glm::dvec3 wd = glm::normalize(glm::dvec3(cam.position) - glm::dvec3(cam.look_at));
    const glm::dvec3 ud = glm::normalize(glm::cross(glm::dvec3(cam.up), wd));
    const glm::vec3 w(wd), u(ud), v(glm::cross(wd, ud));
    const float tan_half = std::tan(0.5f * cam.fov_deg * kPi / 180.0f);
    const float aspect = float(s.width) / float(s.height);
    const float eps = float(1e-4 * std::clamp(scene_radius(scene.bounds()), 1e-3, kMaxRayCoordinate * 1e-6));
    const glm::vec3 light_dir = env.light().direction;

    // Per tile: all primary rays as one coherent stream (rtcIntersect1M), then the shadow rays
    // of the hits that face the light (rtcOccluded1M), then shading. Buffers live per task, so
    // nothing is allocated per pixel. With trace_only the same rays are traced and nothing else
    // is done: the floor that bench/ compares the render against.
    const int tiles_x = (s.width + kTile - 1) / kTile, tiles_y = (s.height + kTile - 1) / kTile;
    const int total = tiles_x * tiles_y;
    const std::size_t max_rays = std::size_t(kTile) * kTile * std::size_t(s.spp);
    std::atomic<int> done{0};
    std::atomic<bool> cancelled{false};
    std::mutex progress_mutex;
    tbb::parallel_for(tbb::blocked_range<int>(0, total, 1), [&](const tbb::blocked_range<int>& range) {
        std::vector<int> perm(std::size_t(s.spp));
        std::vector<RTCRayHit> primary(max_rays);
        std::vector<RTCRay> shadow(max_rays);
        std::vector<int> shadow_of(max_rays);
        std::vector<glm::vec3> normal(max_rays);
        RTCIntersectContext ctx;
        rtcInitIntersectContext(&ctx);
        ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
        for (int tile = range.begin(); tile != range.end(); ++tile) {
            if (s.cancel && s.cancel->load(std::memory_order_relaxed)) {
                cancelled = true;
                return;
            }
            const int x0 = (tile % tiles_x) * kTile, y0 = (tile / tiles_x) * kTile;
            const int x1 = std::min(x0 + kTile, s.width), y1 = std::min(y0 + kTile, s.height);
            std::size_t n = 0;
            for (int py = y0; py < y1; ++py)
                for (int px = x0; px < x1; ++px) {
                    const std::uint32_t seed = pcg_hash(std::uint32_t(py) * 65599u + std::uint32_t(px));
                    for (int k = 0; k < s.spp; ++k) perm[k] = k;
                    for (int k = s.spp - 1; k > 0; --k) std::swap(perm[k], perm[pcg_hash(seed + std::uint32_t(k)) % std::uint32_t(k + 1)]);
                    for (int k = 0; k < s.spp; ++k, ++n) {
                        const glm::vec2 j = stratified(k, s.spp, seed, perm);
                        const float sx = (2.0f * (float(px) + j.x) / float(s.width) - 1.0f) * tan_half * aspect;
                        const float sy = (1.0f - 2.0f * (float(py) + j.y) / float(s.height)) * tan_half;
                        const glm::vec3 dir = glm::normalize(sx * u + sy * v - w);
                        RTCRayHit& rh = primary[n];
                        rh.ray.org_x = cam.position.x, rh.ray.org_y = cam.position.y, rh.ray.org_z = cam.position.z;
                        rh.ray.dir_x = dir.x, rh.ray.dir_y = dir.y, rh.ray.dir_z = dir.z;
                        rh.ray.tnear = 0.0f;
                        rh.ray.tfar = std::numeric_limits<float>::infinity();
                        rh.ray.mask = ~0u;
                        rh.ray.time = 0.0f;
                        rh.ray.flags = 0;
                        rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
                        rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
                    }
                }
            rtcIntersect1M(es->scene, &ctx, primary.data(), unsigned(n), sizeof(RTCRayHit));

            // Normals at the hits, turned toward the viewer; shadow rays for those facing the light.
            std::size_t n_shadow = 0;
            for (std::size_t i = 0; i < n; ++i) {
                const RTCRayHit& rh = primary[i];
                if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) continue;
                const glm::vec3 dir(rh.ray.dir_x, rh.ray.dir_y, rh.ray.dir_z);
                const glm::vec3 p = cam.position + rh.ray.tfar * dir;
                glm::vec3 nrm;
                if (rh.hit.geomID < scene.meshes.size()) {
                    const Mesh& m = scene.meshes[rh.hit.geomID];
                    const std::uint32_t* tri = &m.indices[std::size_t(rh.hit.primID) * 3];
                    nrm = (1.0f - rh.hit.u - rh.hit.v) * m.normals[tri[0]] + rh.hit.u * m.normals[tri[1]] + rh.hit.v * m.normals[tri[2]];
                } else {
                    nrm = p - scene.spheres[rh.hit.geomID - scene.meshes.size()].center; // exact: the analytic normal
                }
                const float len = glm::length(nrm);
                nrm = len > 0.0f ? nrm / len : -dir;
                if (glm::dot(nrm, dir) > 0.0f) nrm = -nrm;
                normal[i] = nrm;
                if (!s.shadows || !(glm::dot(nrm, light_dir) > 0.0f)) continue; // NaN-safe
                const glm::vec3 o = p + eps * nrm;
                if (!traceable(o)) continue; // a hit on geometry past the tracer's range: left lit
                RTCRay& r = shadow[n_shadow];
                r.org_x = o.x, r.org_y = o.y, r.org_z = o.z;
                r.dir_x = light_dir.x, r.dir_y = light_dir.y, r.dir_z = light_dir.z;
                r.tnear = 0.0f;
                r.tfar = std::numeric_limits<float>::infinity();
                r.mask = ~0u;
                r.time = 0.0f;
                r.flags = 0;
                shadow_of[n_shadow++] = int(i);
            }
            if (n_shadow > 0) rtcOccluded1M(es->scene, &ctx, shadow.data(), unsigned(n_shadow), sizeof(RTCRay));
            if (s.trace_only) {
                finish_tile(done, total, progress_mutex, s);
                continue;
            }

            // Shading: visibility of the light per hit, then the pixel's samples averaged.
            for (std::size_t k = 0; k < n_shadow; ++k) shadow_of[k] = shadow[k].tfar < 0.0f ? -1 - shadow_of[k] : shadow_of[k];
            std::size_t next_shadow = 0, i = 0;
            for (int py = y0; py < y1; ++py)
                for (int px = x0; px < x1; ++px) {
                    glm::vec3 sum(0.0f);
                    float coverage = 0.0f;
                    for (int k = 0; k < s.spp; ++k, ++i) {
                        const RTCRayHit& rh = primary[i];
                        const glm::vec3 dir(rh.ray.dir_x, rh.ray.dir_y, rh.ray.dir_z);
                        if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) {
                            if (s.aov != Aov::Shaded) continue;
                            if (s.background.kind == Background::Kind::Environment) sum += env.radiance(dir);
                            else if (s.background.kind == Background::Kind::Colour) sum += s.background.colour;
                            continue;
                        }
                        float visible = 1.0f;
                        if (next_shadow < n_shadow) {
                            const int tag = shadow_of[next_shadow];
                            const bool occluded = tag < 0;
                            if (std::size_t(occluded ? -1 - tag : tag) == i) {
                                visible = occluded ? 0.0f : 1.0f;
                                ++next_shadow;
                            }
                        }
                        const glm::vec3 view = -dir;
                        coverage += 1.0f;
                        if (s.aov != Aov::Shaded) sum += aov_value(s, std::clamp(glm::dot(normal[i], view), 0.0f, 1.0f));
                        else sum += shade(env, s, normal[i], view, visible);
                    }
                    float* out = img.at(px, py);
                    // With a transparent background colour is kept straight (not premultiplied).
                    const float inv = 1.0f / (transparent && coverage > 0.0f ? coverage : float(s.spp));
                    out[0] = sum.x * inv;
                    out[1] = sum.y * inv;
                    out[2] = sum.z * inv;
                    if (transparent) out[3] = coverage / float(s.spp);
                }
            finish_tile(done, total, progress_mutex, s);
        }
    });
    if (cancelled || (s.cancel && s.cancel->load())) throw Error("render cancelled");
    return img;
}

} // namespace glance
