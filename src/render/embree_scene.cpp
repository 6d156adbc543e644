#include "embree_scene.h"

#include "glance/core/error.h"

#include <tbb/task_arena.h>

#include <algorithm>
#include <string>

namespace glance {

SceneAccel::Impl::~Impl() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
}

SceneAccel::SceneAccel(const Scene& scene, int threads) : scene_(scene), impl_(std::make_unique<Impl>()) {
    if (threads < 0 || threads > 1024) throw Error("threads", "must be between 0 (all cores) and 1024");
    // Embree builds the BVH with TBB: in an arena of the requested size, as render() traces.
    tbb::task_arena arena(threads > 0 ? threads : tbb::task_arena::automatic);
    arena.execute([&] { render_detail::build_embree_scene(scene, *impl_); });
}
SceneAccel::~SceneAccel() = default;
SceneAccel::SceneAccel(SceneAccel&&) noexcept = default;

namespace render_detail {

namespace {

// Errors are read back by check() through rtcGetDeviceError; this only keeps Embree quiet.
void ignore_embree_error(void*, RTCError, const char*) {}

void check(RTCDevice device, const char* step) {
    const RTCError e = rtcGetDeviceError(device);
    if (e == RTC_ERROR_OUT_OF_MEMORY) throw Error(std::string("out of memory while ") + step);
    if (e != RTC_ERROR_NONE) throw Error(std::string("Embree failed while ") + step + " (code " + std::to_string(int(e)) + ")");
}

RTCIntersectContext coherent_context() {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    return ctx;
}

} // namespace

void build_embree_scene(const Scene& scene, SceneAccel::Impl& es) {
    es.device = rtcNewDevice(nullptr);
    if (!es.device) throw Error("cannot create the Embree device");
    rtcSetDeviceErrorFunction(es.device, ignore_embree_error, nullptr);
    es.scene = rtcNewScene(es.device);
    rtcSetSceneBuildQuality(es.scene, RTC_BUILD_QUALITY_MEDIUM);
    // Compact leaves index the shared vertex buffers instead of copying four triangles' vertices:
    // the dragon's BVH 40 MiB smaller, built no slower, traced as fast, the same pixels
    // (bench/README.md, "What each change bought").
    rtcSetSceneFlags(es.scene, RTC_SCENE_FLAG_COMPACT);
    unsigned id = 0;
    for (const Mesh& mesh : scene.meshes) {
        RTCGeometry g = rtcNewGeometry(es.device, RTC_GEOMETRY_TYPE_TRIANGLE);
        // The mesh's own arrays are Embree's buffers (the scene outlives the accel): no copy, and
        // no fresh memory to touch (15 MiB for the dragon). Embree reads the last vertex with a
        // 16-byte load, so the positions need room for one float more: the OBJ and glTF loaders
        // reserve one vertex spare; a mesh without room is copied into Embree's own buffer.
        const std::size_t nv = mesh.positions.size(), nt = mesh.triangle_count();
        if (mesh.positions.capacity() > nv) {
            rtcSetSharedGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, mesh.positions.data(), 0,
                                       sizeof(glm::vec3), nv);
        } else {
            auto* v = static_cast<float*>(
                rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, sizeof(glm::vec3), nv));
            if (v) std::copy_n(&mesh.positions[0].x, nv * 3, v);
        }
        rtcSetSharedGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, mesh.indices.data(), 0,
                                   3 * sizeof(std::uint32_t), nt);
        check(es.device, "allocating mesh buffers");
        rtcCommitGeometry(g);
        rtcAttachGeometryByID(es.scene, g, id++);
        rtcReleaseGeometry(g);
    }
    for (const Sphere& sphere : scene.spheres) {
        RTCGeometry g = rtcNewGeometry(es.device, RTC_GEOMETRY_TYPE_SPHERE_POINT);
        auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4,
                                                              4 * sizeof(float), 1));
        check(es.device, "allocating sphere buffers");
        v[0] = sphere.center.x;
        v[1] = sphere.center.y;
        v[2] = sphere.center.z;
        v[3] = sphere.radius;
        rtcCommitGeometry(g);
        rtcAttachGeometryByID(es.scene, g, id++);
        rtcReleaseGeometry(g);
    }
    rtcCommitScene(es.scene);
    check(es.device, "building the BVH");
}

void intersect(const SceneAccel::Impl& accel, RTCRayHit* rays, std::size_t n) {
    RTCIntersectContext ctx = coherent_context();
    rtcIntersect1M(accel.scene, &ctx, rays, unsigned(n), sizeof(RTCRayHit));
}

void occluded(const SceneAccel::Impl& accel, RTCRay* rays, std::size_t n) {
    if (n == 0) return;
    RTCIntersectContext ctx = coherent_context();
    rtcOccluded1M(accel.scene, &ctx, rays, unsigned(n), sizeof(RTCRay));
}

} // namespace render_detail
} // namespace glance
