// render(): the settings checked once, the shading inputs resolved once, then per 16 × 16 tile the
// named steps camera_rays → trace → shading_normals → shadow_visibility → shade_samples → resolve.
#include "glance/angles.h"
#include "glance/render.h"
#include "glance/surface.h"

#include "embree_scene.h"
#include "glance/error.h"
#include "glance/fresnel.h"
#include "glance/materials.h"
#include "io/memory.h"
#include "sampling.h"

#include <fmt/core.h>
#include <glm/glm.hpp>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <mutex>
#include <numbers>

namespace glance {

namespace fr = glance::fresnel;

// ---- Materials and settings ------------------------------------------------------------------

Interface interface_of(const Material& m) {
    if (m.conductor) return conductor_interface(m.conductor->eta, m.conductor->k);
    if (m.f0) return dielectric_interface_from_f0(*m.f0);
    return dielectric_interface(m.ior);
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

namespace {

bool in_unit_cube(glm::vec3 v) {
    return v.x >= 0.0f && v.x <= 1.0f && v.y >= 0.0f && v.y <= 1.0f && v.z >= 0.0f && v.z <= 1.0f; // false for NaN
}

void validate_film(const Film& f) {
    if (const std::string problem = image_size_problem(f.width, f.height, f.limits); !problem.empty()) throw Error("size", problem);
    // The float image, the 8-bit copy and the encoder's buffer: about 24 bytes a pixel.
    const double need = double(f.width) * double(f.height) * 24.0;
    if (io::exceeds_memory(need))
        throw Error("size", fmt::format("{}x{} needs about {} MiB, more than this machine can give", f.width, f.height,
                                        int(need / (1 << 20))));
    if (f.spp < 1 || f.spp > kMaxSpp) throw Error("spp", fmt::format("must be between 1 and {}", kMaxSpp));
    const glm::vec3 bg = f.background.colour;
    if (f.background.kind == Background::Kind::Colour && !(in_unit_cube(bg / kMaxBackground)))
        throw Error("background", "each component must be in [0, 1e6]");
}

void validate_look(const Look& look) {
    const Material& m = look.material;
    if (!in_unit_cube(m.diffuse)) throw Error("diffuse", "each component must be in [0, 1]");
    if (!in_unit_cube(m.specular)) throw Error("specular", "each component must be in [0, 1]");
    if (!(m.shininess >= 0.0f && m.shininess <= kMaxShininess)) throw Error("shininess", "must be in [0, 1e6]");
    // The index that describes the surface: an ior that f0 or a conductor replaces is not used,
    // so it is not checked either (a value the user never gave could not be refused sensibly).
    if (m.f0) fr::check_f0(*m.f0, "f0");
    else if (!m.conductor) fr::check_eta(m.ior, "ior");
    const FresnelParams blend = resolve_fresnel(look.fresnel, interface_of(m)); // the indices' ranges, the model's parameter and surface
    if (look.polarizer_deg) {
        if (!std::isfinite(*look.polarizer_deg) || std::abs(*look.polarizer_deg) > kMaxPolarizerDeg)
            throw Error("polarizer", "must be an angle in degrees in [-360, 360]");
        if (!has_sp_split(blend.model))
            throw Error("polarizer", fmt::format("needs a Fresnel form with an s/p split: '{}' has none; use exact (or a "
                                                 "conductor, such as the named material gold)",
                                                 model_info(blend.model).name));
    }
}

} // namespace

void validate(const RenderSettings& s) {
    validate_film(s.film);
    s.camera.validate();
    validate_look(s.look);
    for (std::size_t i = 0; i < s.film.layers.size(); ++i)
        for (std::size_t j = 0; j < i; ++j)
            if (s.film.layers[i] == s.film.layers[j])
                throw Error("aov", fmt::format("'{}' is listed twice", layer_info(s.film.layers[i]).name));
    if (!s.film.layers.empty() && s.look.aov != Aov::Shaded) throw Error("aov", "layers are rendered beside the shaded image only");
    if (s.runtime.threads < 0 || s.runtime.threads > kMaxThreads)
        throw Error("threads", fmt::format("must be between 0 (all cores) and {}", kMaxThreads));
}

ValidSettings::ValidSettings(RenderSettings settings) : settings_(std::move(settings)) { validate(settings_); }

void ValidSettings::set_film_size(int width, int height) {
    Film film = settings_.film;
    film.width = width, film.height = height;
    validate_film(film);
    settings_.film = film;
}

void ValidSettings::set_camera(const Camera& camera) {
    camera.validate();
    settings_.camera = camera;
}

ShadingInputs resolve_shading(const Look& look, const Environment& env) {
    ShadingInputs in;
    in.kd = look.material.diffuse;
    in.ks = look.material.specular;
    in.shininess = look.material.shininess;
    in.fresnel = resolve_fresnel(look.fresnel, interface_of(look.material));
    in.light_direction = env.light().direction;
    in.light_irradiance = env.light().irradiance;
    in.ambient_sh = env.ambient_sh().coeffs;
    in.map_cos = std::cos(-env.rotation());
    in.map_sin = std::sin(-env.rotation());
    return in;
}

namespace {

constexpr std::array<LayerInfo, 12> kLayers = {{
    {Layer::Fresnel, "fresnel", "RGB", "F per channel"},
    {Layer::FresnelS, "fresnel_s", "RGB", "R_s per channel"},
    {Layer::FresnelP, "fresnel_p", "RGB", "R_p per channel"},
    {Layer::Mirror, "mirror", "RGB", "the mirror layer F*Env(R) alone"},
    {Layer::BlinnPhong, "blinn_phong", "RGB", "the Blinn-Phong layer (1-F)*BlinnPhong alone"},
    {Layer::Normal, "normal", "XYZ", "world-space normal toward the viewer"},
    {Layer::Position, "position", "XYZ", "world-space hit point"},
    {Layer::Depth, "depth", "Z", "distance from the camera"},
    {Layer::LightVisibility, "light_visibility", "Y", "the light's visibility (1 lit, 0 shadowed)"},
    {Layer::Uv, "uv", "UV", "texture coordinates"},
    {Layer::MaterialId, "material_id", "X", "the file's material index + 1 (0: none), -1 for the background"},
    {Layer::Alpha, "alpha", "A", "coverage"},
}};

} // namespace

std::span<const LayerInfo> layer_table() { return kLayers; }

const LayerInfo& layer_info(Layer layer) { return kLayers[std::size_t(layer)]; }

Layer parse_layer(std::string_view name) {
    std::string names;
    for (const LayerInfo& l : kLayers) {
        if (l.name == name) return l.layer;
        names += names.empty() ? "" : ", ";
        names += l.name;
    }
    throw Error("aov", fmt::format("unknown layer '{}' (one of: {})", printable(cut(name)), names));
}

namespace {

using namespace render_detail;
constexpr int kTile = 16;

// Ray origins past the tracer's range are never traced (shadow rays from such hits are skipped).
bool traceable(glm::vec3 p) {
    const float limit = float(kMaxSceneCoordinate);
    return std::abs(p.x) <= limit && std::abs(p.y) <= limit && std::abs(p.z) <= limit; // false for NaN
}

// The bounding sphere's radius in double (a float radius overflows for coordinates past 1e19).
double scene_radius(const Bounds& b) { return b.valid() ? 0.5 * glm::length(glm::dvec3(b.hi) - glm::dvec3(b.lo)) : 0.0; }

// The pinhole camera's frame, in double from a validated camera (a non-zero view and an up
// vector not along it; no finite float input overflows or underflows a squared length there).
struct CameraFrame {
    glm::vec3 origin, u, v, w;
    float tan_half, aspect;
    int width, height;
};

CameraFrame camera_frame(const Camera& cam, const Film& film) {
    const glm::dvec3 wd = glm::normalize(glm::dvec3(cam.position) - glm::dvec3(cam.look_at));
    const glm::dvec3 ud = glm::normalize(glm::cross(glm::dvec3(cam.up), wd));
    return {cam.position, glm::vec3(ud), glm::vec3(glm::cross(wd, ud)), glm::vec3(wd),
            std::tan(radians(0.5f * cam.fov_deg)), float(film.width) / float(film.height), film.width, film.height};
}

struct Tile {
    int x0, y0, x1, y1;
};

// What a sample adds to the layers (Film::layers), kept only when some are asked for.
struct SampleLayers {
    glm::vec3 fresnel{0.0f}, fresnel_s{0.0f}, fresnel_p{0.0f}, mirror{0.0f}, blinn_phong{0.0f};
    glm::vec2 uv{0.0f};
    float material = -1.0f; ///< Mesh::material + 1, −1 for a miss
};

// Per-task buffers, one entry per sample of a tile: nothing is allocated per pixel.
// Environment lookups are placed and prefetched this many samples ahead of their shading: a
// 16 × 16 tile at 1 spp, about 13 KB of buffers.
constexpr std::size_t kLookupBlock = 256;

struct TileBuffers {
    std::vector<int> perm;
    std::vector<RTCRayHit> primary;
    std::vector<glm::vec3> position, normal;
    std::vector<RTCRay> shadow;
    std::vector<std::size_t> shadow_of; ///< the sample each shadow ray belongs to
    std::vector<float> visibility;      ///< of the light, per sample: 1 lit, 0 shadowed
    std::vector<glm::vec3> colour;      ///< per sample
    std::vector<float> coverage;        ///< per sample: 1 where the ray hit the model
    std::vector<SampleLayers> layers;   ///< per sample, when the film has layers
    std::vector<glm::vec3> lookup_dir;  ///< per sample of a block: the direction its environment lookup takes
    std::vector<EnvFootprint> lookup;   ///< per sample of a block: the texels that lookup reads
    TileBuffers(int spp, bool with_layers) {
        const std::size_t n = std::size_t(kTile) * kTile * std::size_t(spp);
        perm.resize(std::size_t(spp));
        primary.resize(n), position.resize(n), normal.resize(n), shadow.resize(n), shadow_of.resize(n);
        visibility.resize(n), colour.resize(n), coverage.resize(n), lookup_dir.resize(kLookupBlock), lookup.resize(kLookupBlock);
        if (with_layers) layers.resize(n);
    }
};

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
bool is_hit(const RTCRayHit& rh) { return rh.hit.geomID != RTC_INVALID_GEOMETRY_ID; }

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
std::size_t camera_rays(const CameraFrame& cam, const Tile& t, int spp, TileBuffers& b) {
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

// What an output variable other than the shaded colour needs: Aov::Fresnel shows the surface's
// own F (its shading inputs'); Aov::SchlickError |Schlick − exact| for the look's material.
struct AovInputs {
    Aov aov;
    FresnelParams schlick, exact;
};

AovInputs resolve_aov(const Look& look) {
    const Interface surface = interface_of(look.material);
    return {look.aov, resolve_fresnel({FresnelModel::Schlick}, surface), resolve_fresnel({FresnelModel::Exact}, surface)};
}

glm::vec3 schlick_error(const AovInputs& a, float c) { return glm::abs(reflectance(a.schlick, c) - reflectance(a.exact, c)); }

// The polarizing filter of Look::polarizer_deg, with the camera basis its axis is made from.
struct Filter {
    bool on = false;
    float cos_t = 1.0f, sin_t = 0.0f;
    glm::vec3 right{1.0f, 0.0f, 0.0f}, up{0.0f, 1.0f, 0.0f};
};

Filter filter_of(const Look& look, const CameraFrame& cam) {
    if (!look.polarizer_deg) return {};
    const double t = double(*look.polarizer_deg) * std::numbers::pi / 180.0;
    return {true, float(std::cos(t)), float(std::sin(t)), cam.u, cam.v};
}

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
// output variable or a transparent background; half of it through the filter).
void shade_samples(const Surfaces& surfaces, const AovInputs& aov, const Filter& filter, const Environment& env,
                   const Background& bg, std::size_t n, TileBuffers& b) {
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
            if (filter.on) b.colour[i] *= 0.5f;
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
                                               polarizer_axis(filter.right, filter.up, view, filter.cos_t, filter.sin_t))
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

// Step 6: the pixel's samples averaged into the image. With a transparent background the colour
// is the mean over the samples that hit (kept straight, not premultiplied) and alpha the coverage.
void resolve(const Tile& t, int spp, bool transparent, const TileBuffers& b, Image& img) {
    std::size_t i = 0;
    for (int py = t.y0; py < t.y1; ++py)
        for (int px = t.x0; px < t.x1; ++px) {
            glm::vec3 sum(0.0f);
            float coverage = 0.0f;
            for (int k = 0; k < spp; ++k, ++i) {
                sum += b.colour[i];
                coverage += b.coverage[i];
            }
            float* out = img.at(px, py);
            const float inv = 1.0f / (transparent && coverage > 0.0f ? coverage : float(spp));
            out[0] = sum.x * inv;
            out[1] = sum.y * inv;
            out[2] = sum.z * inv;
            if (transparent) out[3] = coverage / float(spp);
        }
}

// Step 6 for the layers, by the rules of Film::layers.
void resolve_layers(const Tile& t, int spp, std::span<const Layer> layers, const TileBuffers& b, std::vector<Image>& out) {
    std::size_t first = 0;
    for (int py = t.y0; py < t.y1; ++py)
        for (int px = t.x0; px < t.x1; ++px, first += std::size_t(spp)) {
            SampleLayers sum;
            glm::vec3 normal(0.0f), position(0.0f);
            float visibility = 0.0f, hits = 0.0f, coverage = 0.0f, depth = std::numeric_limits<float>::infinity();
            for (std::size_t i = first; i < first + std::size_t(spp); ++i) {
                const SampleLayers& s = b.layers[i];
                sum.mirror += s.mirror;
                sum.blinn_phong += s.blinn_phong;
                coverage += b.coverage[i];
                if (!is_hit(b.primary[i])) continue;
                hits += 1.0f;
                sum.fresnel += s.fresnel;
                sum.fresnel_s += s.fresnel_s;
                sum.fresnel_p += s.fresnel_p;
                sum.uv += s.uv;
                normal += b.normal[i];
                position += b.position[i];
                visibility += b.visibility[i];
                if (b.primary[i].ray.tfar < depth) { // the nearest hit's depth and material
                    depth = b.primary[i].ray.tfar;
                    sum.material = s.material;
                }
            }
            const float all = 1.0f / float(spp), hit = hits > 0.0f ? 1.0f / hits : 0.0f;
            for (std::size_t k = 0; k < layers.size(); ++k) {
                float* o = out[k].at(px, py);
                const auto put = [o](glm::vec3 v) { o[0] = v.x, o[1] = v.y, o[2] = v.z; };
                switch (layers[k]) {
                case Layer::Fresnel: put(sum.fresnel * hit); break;
                case Layer::FresnelS: put(sum.fresnel_s * hit); break;
                case Layer::FresnelP: put(sum.fresnel_p * hit); break;
                case Layer::Mirror: put(sum.mirror * all); break;
                case Layer::BlinnPhong: put(sum.blinn_phong * all); break;
                case Layer::Normal: put(normal * hit); break;
                case Layer::Position: put(position * hit); break;
                case Layer::Depth: o[0] = depth; break;
                case Layer::LightVisibility: o[0] = visibility * hit; break;
                case Layer::Uv: o[0] = sum.uv.x * hit, o[1] = sum.uv.y * hit; break;
                case Layer::MaterialId: o[0] = sum.material; break;
                case Layer::Alpha: o[0] = coverage * all; break;
                }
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
    check_camera_placement(s.camera, scene.bounds());
    const CameraFrame cam = camera_frame(s.camera, film);
    const ShadingInputs shading = resolve_shading(s.look, env);
    const AovInputs aov = resolve_aov(s.look);
    const Filter filter = filter_of(s.look, cam);
    const std::vector<ResolvedSurface> file_surfaces = resolve_surfaces(scene, s.look, shading);
    const Surfaces surfaces{scene, shading, file_surfaces};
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
            shadow_visibility(accel.impl(), s.look.shadows, shading.light_direction, eps, n, b);
            if (!s.runtime.trace_only) {
                shade_samples(surfaces, aov, filter, env, film.background, n, b);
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
