#include "glance/scene/scene.h"

#include "glance/core/error.h"
#include "glance/io/file_access.h"
#include "glance/image/image.h"
#include "io/memory.h"
#include "scene/texture.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <bit>
#include <cmath>
#include <filesystem>
#include <new>
#include <optional>

namespace glance {

void Bounds::extend(glm::vec3 p) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
}
float Bounds::radius() const { return valid() ? 0.5f * glm::length(hi - lo) : 0.0f; }

Bounds Scene::bounds() const {
    Bounds b;
    for (const Mesh& m : meshes)
        for (const std::uint32_t i : m.indices) b.extend(m.positions[i]);
    for (const Sphere& s : spheres) {
        b.extend(s.center - glm::vec3(s.radius));
        b.extend(s.center + glm::vec3(s.radius));
    }
    return b;
}

std::size_t Scene::triangle_count() const {
    std::size_t n = 0;
    for (const Mesh& m : meshes) n += m.triangle_count();
    return n;
}

namespace {
bool finite(glm::vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

struct PositionKey {
    std::uint32_t x, y, z;
    bool operator==(const PositionKey&) const = default;
};
PositionKey key_of(glm::vec3 p) {
    p += glm::vec3(0.0f); // −0 and +0 weld together
    return {std::bit_cast<std::uint32_t>(p.x), std::bit_cast<std::uint32_t>(p.y), std::bit_cast<std::uint32_t>(p.z)};
}
std::uint64_t hash_of(const PositionKey& k) {
    std::uint64_t h = (std::uint64_t(k.x) << 32 | k.y) * 0x9E3779B97F4A7C15ull;
    h ^= (h >> 29) ^ (std::uint64_t(k.z) * 0xC2B2AE3D27D4EB4Full);
    return h ^ (h >> 32);
}

/// For each vertex, the first vertex at the same position (bit for bit, −0 = +0): an open-
/// addressing table of vertex numbers, at most half full, in one allocation (a node-based map
/// was a fifth of the dragon's load profile, in allocations and page faults).
std::vector<std::uint32_t> weld_by_position(const std::vector<glm::vec3>& positions) {
    const std::size_t nv = positions.size();
    std::vector<std::uint32_t> weld(nv);
    const std::size_t size = std::bit_ceil(std::max<std::size_t>(16, 2 * nv));
    std::vector<std::uint32_t> table(size, 0); // vertex + 1; 0 = empty
    std::vector<PositionKey> keys(nv);
    for (std::size_t i = 0; i < nv; ++i) {
        keys[i] = key_of(positions[i]);
        for (std::size_t s = hash_of(keys[i]) & (size - 1);; s = (s + 1) & (size - 1)) {
            if (table[s] == 0) {
                table[s] = std::uint32_t(i + 1);
                weld[i] = std::uint32_t(i);
                break;
            }
            if (keys[table[s] - 1] == keys[i]) {
                weld[i] = table[s] - 1;
                break;
            }
        }
    }
    return weld;
}
} // namespace

long long remove_degenerate_triangles(Mesh& mesh) {
    long long removed = 0;
    std::size_t out = 0;
    const std::size_t nv = mesh.positions.size();
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const std::uint32_t a = mesh.indices[t], b = mesh.indices[t + 1], c = mesh.indices[t + 2];
        bool ok = a < nv && b < nv && c < nv;
        if (ok) {
            const glm::vec3 pa = mesh.positions[a], pb = mesh.positions[b], pc = mesh.positions[c];
            // In double: the squared area of a valid triangle with edges past ~4e9 overflows a
            // float and one with edges below ~3e-12 underflows it (found by fuzz_render_options).
            const glm::dvec3 n = glm::cross(glm::dvec3(pb) - glm::dvec3(pa), glm::dvec3(pc) - glm::dvec3(pa));
            const double n2 = glm::dot(n, n);
            ok = finite(pa) && finite(pb) && finite(pc) && n2 > 0.0 && std::isfinite(n2);
        }
        if (!ok) {
            ++removed;
            continue;
        }
        mesh.indices[out++] = a;
        mesh.indices[out++] = b;
        mesh.indices[out++] = c;
    }
    mesh.indices.resize(out);
    return removed;
}

void compute_smooth_normals(Mesh& mesh, LoadReport& report) {
    report.degenerate_triangles += remove_degenerate_triangles(mesh);
    const std::size_t nv = mesh.positions.size();
    const std::vector<std::uint32_t> weld = weld_by_position(mesh.positions);
    std::vector<glm::vec3> acc(nv, glm::vec3(0.0f));
    for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
        const std::uint32_t a = mesh.indices[t], b = mesh.indices[t + 1], c = mesh.indices[t + 2];
        // The cross product's length is twice the area: area weighting comes for free.
        const glm::vec3 n = glm::cross(mesh.positions[b] - mesh.positions[a], mesh.positions[c] - mesh.positions[a]);
        acc[weld[a]] += n;
        acc[weld[b]] += n;
        acc[weld[c]] += n;
    }
    mesh.normals.resize(nv);
    for (std::size_t i = 0; i < nv; ++i) {
        const glm::dvec3 n = acc[weld[i]];
        const double len = glm::length(n); // in double, for the same reason as above
        mesh.normals[i] = len > 0.0 && std::isfinite(len) ? glm::vec3(n / len) : glm::vec3(0.0f, 1.0f, 0.0f);
    }
}

namespace {
// What rendering will add: Embree's BVH, about 100 bytes a triangle at high build quality
// (Embree 3 documentation, "Memory"; glance's compact leaves over the mesh's own vertices and
// indices take less, so this is a bound), besides the mesh itself (24 bytes a vertex, 12 a
// triangle) and what its surfaces carry (uvs, colours, texels).
void check_memory_need(std::uint64_t triangles, std::uint64_t vertices, double surface_bytes, const std::string& name,
                       double available_bytes) {
    const double need = double(triangles) * 112.0 + double(vertices) * 36.0 + surface_bytes;
    if (io::exceeds_memory(need, available_bytes))
        throw Error(name + ": " + std::to_string(triangles) + " triangles" +
                    (surface_bytes > 0.0 ? std::string(" and their textures") : std::string()) + " need about " +
                    std::to_string(std::uint64_t(need / double(1 << 20))) + " MiB to render, more than this machine has");
}
} // namespace

void check_memory_for_counts(std::uint64_t triangles, std::uint64_t vertices, const std::string& name, double available_bytes) {
    check_memory_need(triangles, vertices, 0.0, name, available_bytes);
}

void check_memory_for(const Scene& scene, const std::string& name, double available_bytes) {
    std::size_t vertices = 0;
    for (const Mesh& m : scene.meshes) vertices += m.positions.size();
    check_memory_need(scene.triangle_count(), vertices, detail::surface_data_bytes(scene), name, available_bytes);
}

Scene parse_model(const std::vector<unsigned char>& bytes, const std::string& name) {
    if (bytes.empty()) throw Error(name + ": empty: no model was given (an OBJ, glTF or GLB)");
    if (bytes.size() >= 4 && std::equal(bytes.begin(), bytes.begin() + 4, "glTF")) return parse_gltf(bytes, name, true);
    std::size_t i = bytes.size() >= 3 && bytes[0] == 0xEF && bytes[1] == 0xBB && bytes[2] == 0xBF ? 3 : 0; // UTF-8 BOM
    while (i < bytes.size() && (bytes[i] == ' ' || bytes[i] == '\t' || bytes[i] == '\r' || bytes[i] == '\n')) ++i;
    if (i < bytes.size() && bytes[i] == '{') return parse_gltf(bytes, name, false);
    if (is_image_data(bytes)) throw Error(name + ": is an image, not a model (an OBJ, glTF or GLB)");
    Scene scene = parse_obj(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()), name);
    if (scene.triangle_count() == 0 && scene.meshes.empty())
        throw Error(name + ": not a model: no OBJ faces in it, and it is not glTF or GLB");
    return scene;
}

namespace {
Scene load_scene_unguarded(const std::string& spec, const ReadLimits& limits, const ImageLimits& textures);
} // namespace

Scene load_scene(const std::string& spec, const ReadLimits& limits, const ImageLimits& textures) {
    try {
        return load_scene_unguarded(spec, limits, textures);
    } catch (const std::bad_alloc&) {
        // Within the limits and the memory check, yet more than this process may have (a ulimit,
        // a container): named, as any other refusal.
        throw Error((spec == "-" ? std::string("standard input") : spec) + ": not enough memory to load this model");
    }
}

namespace {
Scene load_scene_unguarded(const std::string& spec, const ReadLimits& limits, const ImageLimits& textures) {
    Scene scene;
    if (is_builtin_model(spec)) {
        scene = make_builtin_model(spec);
    } else if (spec == "-") {
        scene = parse_model(read_user_file("-", limits), "standard input");
        scene.files = {"-"};
    } else {
        const std::string ext = lower_extension(spec);
        if (ext == ".obj") scene = load_obj(spec, limits, textures);
        else if (ext == ".gltf" || ext == ".glb") scene = load_gltf(spec, limits, textures);
        else {
            // A missing path or a folder says so before its type is judged, without reading it.
            const FileSystem& fs = posix_file_system();
            const std::optional<std::string> real = fs.real_path(spec);
            if (!real) throw Error(spec + ": cannot open (missing, or a link that leads nowhere)");
            if (const FileKind kind = fs.kind(*real); kind != FileKind::Regular && kind != FileKind::Fifo)
                throw Error(spec + ": is " + std::string(describe(kind)) + ", not a file");
            throw Error(spec + ": unknown model type '" + ext +
                        "' (valid: .obj, .gltf, .glb, or a built-in: " + builtin_model_names(", ") + ")");
        }
    }
    if (scene.triangle_count() == 0 && scene.spheres.empty())
        throw Error(spec + ": nothing to render (no valid triangles)");
    check_memory_for(scene, spec);
    return scene;
}
} // namespace

} // namespace glance
