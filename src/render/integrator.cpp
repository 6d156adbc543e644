// render(): the settings checked once, the plan resolved once (glance/render/plan.h), then per 16 × 16
// tile the named steps camera_rays → trace → shading_normals → shadow_visibility →
// shade_samples → resolve (film.cpp).
#include "glance/render/plan.h"
#include "glance/render/render.h"
#include "glance/render/surface.h"

#include "embree_scene.h"
#include "glance/core/error.h"
#include "tile.h"

#include <glm/glm.hpp>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <mutex>

namespace glance {

namespace {

using namespace render_detail;

// Ray origins past the tracer's range are never traced (shadow rays from such hits are skipped).
bool traceable(glm::vec3 p) {
    const float limit = float(kMaxSceneCoordinate);
    return std::abs(p.x) <= limit && std::abs(p.y) <= limit && std::abs(p.z) <= limit; // false for NaN
}

// The bounding sphere's radius in double (a float radius overflows for coordinates past 1e19).
double scene_radius(const Bounds& b) { return b.valid() ? 0.5 * glm::length(glm::dvec3(b.hi) - glm::dvec3(b.lo)) : 0.0; }


RTCRay make_ray(glm::vec3 o, glm::vec3 d) {
    RTCRay r;
    r.org_x = o.x, r.org_y = o.y, r.org_z = o.z;
    r.dir_x = d.x, r.dir_y = d.y, r.dir_z = d.z;
    r.tnear = 0.0f;
    r.tfar = std::numeric_limits<float>::infinity();
    r.mask = ~0u;
    r.time = 0.0f;
    r.flags = 0;
    r.id = 0;
    return r;
}

glm::vec3 direction_of(const RTCRayHit& rh) { return {rh.ray.dir_x, rh.ray.dir_y, rh.ray.dir_z}; }

// A vertex attribute at a hit on a mesh's triangle, from Embree's barycentrics (u, v).
template <class T> T interpolate(const std::vector<T>& attribute, const Mesh& m, const RTCHit& hit) {
    const std::uint32_t* tri = &m.indices[std::size_t(hit.primID) * 3];
    return (1.0f - hit.u - hit.v) * attribute[tri[0]] + hit.u * attribute[tri[1]] + hit.v * attribute[tri[2]];
}
// The texture coordinates at a hit: (0, 0) on a mesh without them (or a library-built one with fewer).
glm::vec2 uv_at(const Mesh& m, const RTCHit& hit) {
    return m.uvs.size() != m.positions.size() ? glm::vec2(0.0f) : interpolate(m.uvs, m, hit);
}

// Step 1: the primary rays of a tile, spp per pixel in pixel order; returns how many.
std::size_t camera_rays(const PinholeCamera& cam, const Tile& t, int spp, TileBuffers& b) {
    std::size_t n = 0;
    for (int py = t.y0; py < t.y1; ++py)
        for (int px = t.x0; px < t.x1; ++px) {
            const std::uint32_t seed = pixel_seed(px, py);
            shuffle_rows(seed, b.perm);
            for (int k = 0; k < spp; ++k, ++n) {
                const glm::vec2 j = stratified(k, spp, seed, b.perm);
                const float sx = (2.0f * (float(px) + j.x) / float(cam.width) - 1.0f) * cam.tan_half * cam.aspect;
                const float sy = (1.0f - 2.0f * (float(py) + j.y) / float(cam.height)) * cam.tan_half;
                RTCRayHit& rh = b.primary[n];
                rh.ray = make_ray(cam.origin, glm::normalize(sx * cam.u + sy * cam.v - cam.w));
                rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
                rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
            }
        }
    return n;
}

// Step 3: hit points and unit normals turned toward the viewer (interpolated for meshes, exact
// for spheres); with layers, also each hit's texture coordinates and material.
void shading_normals(const Scene& scene, glm::vec3 origin, std::size_t n, TileBuffers& b) {
    const bool layers = !b.layers.empty();
    for (std::size_t i = 0; i < n; ++i) {
        const RTCRayHit& rh = b.primary[i];
        if (!is_hit(rh)) continue;
        const glm::vec3 dir = direction_of(rh);
        const glm::vec3 p = origin + rh.ray.tfar * dir;
        glm::vec3 nrm;
        if (rh.hit.geomID < scene.meshes.size()) {
            const Mesh& m = scene.meshes[rh.hit.geomID];
            nrm = interpolate(m.normals, m, rh.hit);
            if (layers) {
                b.layers[i].uv = uv_at(m, rh.hit);
                b.layers[i].material = float(m.material + 1);
            }
        } else {
            nrm = p - scene.spheres[rh.hit.geomID - scene.meshes.size()].center;
            if (layers) b.layers[i].uv = glm::vec2(0.0f), b.layers[i].material = 0.0f;
        }
        const float len = glm::length(nrm);
        nrm = len > 0.0f ? nrm / len : -dir;
        if (glm::dot(nrm, dir) > 0.0f) nrm = -nrm;
        b.position[i] = p;
        b.normal[i] = nrm;
    }
}

// Step 4: the light's visibility per sample. With shadows, a ray toward the light from each hit
// that faces it, offset along the normal by eps; all of a tile's shadow rays are traced as one
// stream. Every other sample counts as lit.
void shadow_visibility(const SceneAccel::Impl& accel, bool shadows, glm::vec3 light_dir, float eps, std::size_t n,
                       TileBuffers& b) {
    std::fill_n(b.visibility.begin(), n, 1.0f);
    if (!shadows) return;
    std::size_t n_shadow = 0;
    for (std::size_t i = 0; i < n; ++i) {
        if (!is_hit(b.primary[i]) || !(glm::dot(b.normal[i], light_dir) > 0.0f)) continue; // NaN-safe
        const glm::vec3 o = b.position[i] + eps * b.normal[i];
        if (!traceable(o)) continue; // a hit on geometry past the tracer's range: left lit
        b.shadow[n_shadow] = make_ray(o, light_dir);
        b.shadow_of[n_shadow++] = i;
    }
    occluded(accel, b.shadow.data(), n_shadow);
    for (std::size_t k = 0; k < n_shadow; ++k)
        if (b.shadow[k].tfar < 0.0f) b.visibility[b.shadow_of[k]] = 0.0f;
}

glm::vec3 schlick_error(const AovForms& a, float c) { return glm::abs(reflectance(a.schlick, c) - reflectance(a.exact, c)); }

// The shading inputs of a hit: the look's, or its mesh's file material (surface.h), made again
// at the hit from the texture and the vertex colours where they vary; opacity its coverage.
struct Surfaces {
    const Scene& scene;
    const ShadingInputs& look;
    const std::vector<ResolvedSurface>& file;

    const ShadingInputs& at(const RTCRayHit& rh, ShadingInputs& scratch, float& opacity) const {
        opacity = 1.0f;
        if (rh.hit.geomID >= scene.meshes.size()) return look; // a sphere
        const Mesh& m = scene.meshes[rh.hit.geomID];
        if (m.material < 0 || std::size_t(m.material) >= file.size()) return look;
        const ResolvedSurface& s = file[std::size_t(m.material)];
        const bool colours = m.colours.size() == m.positions.size(); // a library-built mesh may hold fewer
        if (!s.varies(colours)) {
            opacity = s.coverage(s.base_factor.w);
            return s.shading;
        }
        glm::vec4 base = s.base_factor;
        if (s.texture) base *= sample(*s.texture, uv_at(m, rh.hit));
        if (colours) base *= interpolate(m.colours, m, rh.hit);
        scratch = s.shading;
        shade_inputs_at(s, base, scratch, opacity);
        return scratch;
    }
};

// Step 5: each sample's colour and coverage. Rays that miss see the background (nothing for an
// output variable or a transparent background; the plan's share of it through the filter).
void shade_samples(const Surfaces& surfaces, const RenderPlan& plan, const Environment& env, const Background& bg, std::size_t n,
                   TileBuffers& b) {
    const AovForms& aov = plan.aov;
    const Polarizer& filter = plan.polarizer;
    const bool layers = !b.layers.empty(), transparent = bg.kind == Background::Kind::Transparent;
    if (surfaces.file.empty() && !filter.on && !layers && aov.aov == Aov::Shaded) {
        // The common case on its own, as tight as it was before materials, the filter and the
        // layers: one look, every hit opaque (bench/README.md, "nothing slower"). Every sample's
        // lookup is placed and prefetched first, so the tile's texel fetches (scattered over the
        // map by the model's curvature, and missing the cache) overlap; then each is shaded.
        // In blocks of kLookupBlock samples, so the two buffers stay small whatever the spp.
        const bool env_bg = bg.kind == Background::Kind::Environment;
        for (std::size_t begin = 0; begin < n; begin += kLookupBlock) {
            const std::size_t count = std::min(kLookupBlock, n - begin);
            for (std::size_t k = 0; k < count; ++k) {
                const RTCRayHit& rh = b.primary[begin + k];
                const glm::vec3 dir = direction_of(rh);
                b.lookup_dir[k] = is_hit(rh) ? mirror_direction(b.normal[begin + k], -dir) : dir; // unused for a plain background
            }
            env.footprints(std::span(b.lookup_dir.data(), count), b.lookup.data());
            for (std::size_t k = 0; k < count; ++k) {
                const std::size_t i = begin + k;
                const RTCRayHit& rh = b.primary[i];
                if (!is_hit(rh)) {
                    b.coverage[i] = 0.0f;
                    b.colour[i] = env_bg ? env.fetch(b.lookup[k]) : bg.kind == Background::Kind::Colour ? bg.colour : glm::vec3(0.0f);
                    continue;
                }
                const glm::vec3 nrm = b.normal[i], view = -direction_of(rh);
                b.coverage[i] = 1.0f;
                b.colour[i] = shade(surfaces.look, nrm, view, env.fetch(b.lookup[k]), b.visibility[i]);
            }
        }
        return;
    }
    ShadingInputs scratch;
    for (std::size_t i = 0; i < n; ++i) {
        const RTCRayHit& rh = b.primary[i];
        const glm::vec3 dir = direction_of(rh);
        if (!is_hit(rh)) {
            b.coverage[i] = 0.0f;
            b.colour[i] = glm::vec3(0.0f);
            if (layers) b.layers[i] = SampleLayers{};
            if (aov.aov != Aov::Shaded) continue;
            if (bg.kind == Background::Kind::Environment) b.colour[i] = env.radiance(dir);
            else if (bg.kind == Background::Kind::Colour) b.colour[i] = bg.colour;
            if (filter.on) b.colour[i] *= plan.background_pass;
            continue;
        }
        const glm::vec3 nrm = b.normal[i], view = -dir;
        float opacity = 1.0f;
        const ShadingInputs& in = surfaces.file.empty() ? surfaces.look : surfaces.at(rh, scratch, opacity);
        b.coverage[i] = opacity;
        if (aov.aov != Aov::Shaded) {
            const float c = view_cosine(nrm, view);
            b.colour[i] = aov.aov == Aov::Fresnel ? reflectance(in.fresnel, c) : schlick_error(aov, c);
            if (transparent) b.colour[i] *= opacity;
            continue;
        }
        const glm::vec3 env_at_r = env.radiance(mirror_direction(nrm, view));
        if (!filter.on && !layers) {
            b.colour[i] = shade(in, nrm, view, env_at_r, b.visibility[i]);
            if (transparent) b.colour[i] *= opacity;
            continue;
        }
        const ShadedLayers l =
            filter.on ? shade_layers_polarized(in, nrm, view, env_at_r, b.visibility[i],
                                               polarizer_axis(plan.camera.u, plan.camera.v, view, filter.cos_t, filter.sin_t))
                      : shade_layers(in, nrm, view, env_at_r, b.visibility[i]);
        b.colour[i] = l.blinn_phong + l.mirror;
        if (transparent) b.colour[i] *= opacity; // premultiplied until resolve() divides by the coverage
        if (layers) {
            const float c = view_cosine(nrm, view);
            const fresnel::Polarized<glm::vec3> sp = reflectance_sp(in.fresnel, c);
            SampleLayers& o = b.layers[i];
            o.fresnel = reflectance(in.fresnel, c);
            o.fresnel_s = sp.s;
            o.fresnel_p = sp.p;
            o.mirror = transparent ? l.mirror * opacity : l.mirror;
            o.blinn_phong = transparent ? l.blinn_phong * opacity : l.blinn_phong;
        }
    }
}
} // namespace

Image render(const Scene& scene, const Environment& env, const RenderSettings& settings) {
    const ValidSettings valid(settings);
    const SceneAccel accel(scene, settings.runtime.threads);
    return render(accel, env, valid);
}

Image render(const SceneAccel& accel, const Environment& env, const RenderSettings& settings) {
    return render(accel, env, ValidSettings(settings));
}

Image render(const SceneAccel& accel, const Environment& env, const ValidSettings& valid) {
    return std::move(render_layers(accel, env, valid).beauty);
}

RenderedLayers render_layers(const SceneAccel& accel, const Environment& env, const ValidSettings& valid) {
    const RenderSettings& s = valid.get();
    const Film& film = s.film;
    const Scene& scene = accel.scene();
    const RenderPlan plan = plan_render(valid, env, scene, scene.bounds());
    const PinholeCamera& cam = plan.camera;
    const Surfaces surfaces{scene, plan.look, plan.surfaces};
    const float eps = float(1e-4 * std::clamp(scene_radius(scene.bounds()), 1e-3, kMaxSceneCoordinate * 1e-6));
    const bool transparent = film.background.kind == Background::Kind::Transparent;
    RenderedLayers out{Image(film.width, film.height, transparent ? 4 : 3), {}};
    for (const Layer l : film.layers) out.layers.emplace_back(film.width, film.height, int(layer_info(l).channels.size()));
    const bool with_layers = !film.layers.empty();

    // With trace_only the same primary and shadow rays are traced and nothing else is done: the
    // floor that bench/ compares the render against.
    const int tiles_x = (film.width + kTile - 1) / kTile, tiles_y = (film.height + kTile - 1) / kTile;
    const int total = tiles_x * tiles_y;
    int done = 0; // tiles finished, under progress_mutex
    std::atomic<bool> cancelled{false};
    std::mutex progress_mutex;
    const auto render_tiles = [&](const tbb::blocked_range<int>& range) {
        TileBuffers b(film.spp, with_layers);
        for (int tile = range.begin(); tile != range.end(); ++tile) {
            if (s.runtime.cancel && s.runtime.cancel->load(std::memory_order_relaxed)) {
                cancelled = true;
                return;
            }
            const int x0 = (tile % tiles_x) * kTile, y0 = (tile / tiles_x) * kTile;
            const Tile t{x0, y0, std::min(x0 + kTile, film.width), std::min(y0 + kTile, film.height)};
            const std::size_t n = camera_rays(cam, t, film.spp, b);
            intersect(accel.impl(), b.primary.data(), n);
            shading_normals(scene, cam.origin, n, b);
            shadow_visibility(accel.impl(), s.look.shadows, plan.look.light_direction, eps, n, b);
            if (!s.runtime.trace_only) {
                shade_samples(surfaces, plan, env, film.background, n, b);
                resolve(t, film.spp, transparent, b, out.beauty);
                if (with_layers) resolve_layers(t, film.spp, film.layers, b, out.layers);
            }
            // Counted and reported under one lock, so the reports never step backwards.
            const std::lock_guard lock(progress_mutex);
            ++done;
            if (s.runtime.progress) s.runtime.progress(done, total);
        }
    };
    // A task arena of the requested size: the thread count of this render only, not the process's.
    tbb::task_arena arena(s.runtime.threads > 0 ? s.runtime.threads : tbb::task_arena::automatic);
    arena.execute([&] { tbb::parallel_for(tbb::blocked_range<int>(0, total, 1), render_tiles); });
    if (cancelled || (s.runtime.cancel && s.runtime.cancel->load())) throw Error("render cancelled");
    return out;
}

} // namespace glance
