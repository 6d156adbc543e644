// An OBJ's parsed statements into meshes (pass 2): each shape's corners welded into vertices per
// (v, vt, vn), its polygons cut into triangles (polygon.h: quads along the shorter valid
// diagonal, larger ones, up to 256 corners, by ear clipping), its normals checked or computed;
// and the materials the drawn shapes use, with their map_Kd textures (docs/MATERIALS.md).
#include "scene/obj_build.h"

#include "glance/core/error.h"
#include "scene/polygon.h"
#include "scene/texture.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <unordered_map>
#include <utility>
#include <vector>

namespace glance::detail::obj {

namespace {

/// Where shape s's faces and corners end: at the next shape's start, or the file's end.
struct ShapeEnd {
    std::size_t face, corner;
};
ShapeEnd shape_end(const Parser& parsed, std::size_t s) {
    if (s + 1 == parsed.shapes.size()) return {parsed.face_sizes.size(), parsed.corner_count};
    return {parsed.shapes[s + 1].first_face, parsed.shapes[s + 1].first_corner};
}

/// The materials the meshes use, in the order of first use, into scene.materials; their map_Kd
/// textures read through the file policy (rooted at the model's folder, as the .mtl files are)
/// and decoded once per file. Returns each usemtl name's material index (−1: none).
std::vector<int> add_materials(const Parser& parsed, const ReferencedFiles* files, const std::string& name,
                               const ImageLimits& limits, Scene& scene) {
    std::vector<int> index(parsed.used_materials.size(), -1);
    if (!parsed.has_library() || !files) return index; // no library: usemtl names nothing glance draws
    std::vector<char> drawn(parsed.used_materials.size(), 0);
    for (std::size_t s = 0; s < parsed.shapes.size(); ++s)
        if (parsed.shapes[s].material >= 0 && parsed.shapes[s].first_face < shape_end(parsed, s).face)
            drawn[std::size_t(parsed.shapes[s].material)] = 1;
    TextureBudget budget(name, limits);
    std::unordered_map<std::string, int> textures; // canonical path, and "clamp" -> index in scene.textures
    for (std::size_t k = 0; k < parsed.used_materials.size(); ++k) {
        if (!drawn[k]) continue;
        const MtlMaterial& m = *parsed.library.find(parsed.used_materials[k].name); // checked by Parser::finish
        SurfaceMaterial material = m.material;
        if (!m.map_kd.empty()) {
            const std::string here = m.file + ":" + std::to_string(m.map_kd_line);
            const ReferencedFiles refs = files->with_referrer(here);
            const std::string key = refs.resolve(m.map_kd, "map_Kd") + (m.map_kd_clamp ? "\nclamp" : "");
            const auto [it, fresh] = textures.emplace(key, int(scene.textures.size()));
            if (fresh) {
                const std::vector<unsigned char> bytes = refs.read(m.map_kd, std::nullopt, "map_Kd");
                SurfaceTexture t = budget.decode(bytes, here + ": map_Kd '" + printable(m.map_kd.substr(0, 200)) + "'", m.map_kd);
                if (m.map_kd_clamp) t.wrap_s = t.wrap_t = SurfaceTexture::Wrap::ClampToEdge;
                scene.textures.push_back(std::move(t));
            }
            material.base_colour_texture = it->second;
        }
        index[k] = int(scene.materials.size());
        scene.materials.push_back(std::move(material));
    }
    return index;
}

/// The mesh's normals as the file gave them, made unit length; when some corner had none
/// (has_normals false) or one cannot be (zero or not finite), smooth normals computed instead,
/// the latter counted as repaired. Degenerate triangles are removed either way, and counted.
void finish_normals(Mesh& mesh, bool has_normals, LoadReport& report) {
    if (!has_normals) {
        compute_smooth_normals(mesh, report);
        return;
    }
    report.degenerate_triangles += remove_degenerate_triangles(mesh);
    for (glm::vec3& n : mesh.normals) {
        const float len = glm::length(n);
        if (len > 0.0f && std::isfinite(len)) {
            n /= len;
        } else {
            has_normals = false;
        }
    }
    if (!has_normals) { // some normal was unusable: recompute them all, counted
        report.repaired_normals += (long long)mesh.normals.size();
        compute_smooth_normals(mesh, report);
    }
}

/// The parsed faces into meshes, one per shape with faces (welded per (v, vt, vn), polygons
/// triangulated, normals checked or computed), each with its material.
void build_meshes(const Parser& parsed, const std::vector<int>& material_index, Scene& scene) {
    VertexWelder welder(parsed.positions.size());
    const bool file_has_uvs = !parsed.texcoords.empty();
    EarClipper clipper;
    std::vector<glm::vec3> polygon; // a larger polygon's corners, for the clipper
    std::vector<std::uint16_t> tris;
    CornerReader corners(parsed.corners);
    for (std::size_t s = 0; s < parsed.shapes.size(); ++s) {
        const Shape& shape = parsed.shapes[s];
        const ShapeEnd end = shape_end(parsed, s);
        if (shape.first_face == end.face) continue;
        Mesh mesh;
        mesh.name = shape.name;
        mesh.material = shape.material >= 0 ? material_index[std::size_t(shape.material)] : -1;
        mesh.indices.reserve(3 * (end.corner - shape.first_corner - 2 * (end.face - shape.first_face)));
        // a guess, and one spare: the tracer shares the array with Embree (render/embree_scene.cpp)
        mesh.positions.reserve(std::min(parsed.positions.size(), end.corner - shape.first_corner) + 1);
        mesh.normals.reserve(mesh.positions.capacity());
        welder.next_mesh();
        bool has_normals = true, has_uvs = false;
        const auto add = [&](const Corner& c) {
            const bool normal_ok = c.vn != kNone;
            has_normals = has_normals && normal_ok;
            const std::uint32_t fresh = std::uint32_t(mesh.positions.size());
            const std::uint32_t id = welder.find_or_add(c.v, c.vt, c.vn, fresh);
            if (id == fresh) {
                mesh.positions.push_back(parsed.positions[c.v]);
                mesh.normals.push_back(normal_ok ? parsed.normals[c.vn] : glm::vec3(0.0f));
                // OBJ's v runs up from the image's bottom row, glTF's (and SurfaceTexture's) down from its top
                if (file_has_uvs) {
                    const glm::vec3 t = c.vt != kNone ? parsed.texcoords[c.vt] : glm::vec3(0.0f, 1.0f, 0.0f);
                    mesh.uvs.emplace_back(t.x, 1.0f - t.y);
                    has_uvs = has_uvs || c.vt != kNone;
                }
            }
            mesh.indices.push_back(id);
        };
        for (std::size_t f = shape.first_face; f < end.face; ++f) {
            const int n = parsed.face_sizes[f];
            const Corner* c = corners.next_face(std::size_t(n));
            if (n == 3) {
                add(c[0]);
                add(c[1]);
                add(c[2]);
                continue;
            }
            if (n == 4) {
                const glm::vec3* p = parsed.positions.data();
                for (const int k : quad_triangles(p[c[0].v], p[c[1].v], p[c[2].v], p[c[3].v])) add(c[k]);
                continue;
            }
            polygon.resize(std::size_t(n));
            for (int k = 0; k < n; ++k) polygon[std::size_t(k)] = parsed.positions[c[k].v];
            if (clipper.triangulate(polygon.data(), n, tris)) {
                for (const std::uint16_t k : tris) add(c[k]);
            } else { // degenerate polygon: skipped, its n - 2 triangles counted
                scene.report.degenerate_triangles += n - 2;
            }
        }
        if (mesh.indices.empty()) continue;
        if (!has_uvs) mesh.uvs = {}; // a mesh without any vt has no uvs; within one that has, a corner without is (0, 0)
        finish_normals(mesh, has_normals, scene.report);
        if (!mesh.indices.empty()) scene.meshes.push_back(std::move(mesh));
    }
}

} // namespace

Scene build_scene(const Parser& parsed, const ReferencedFiles* files, const std::string& name, const ImageLimits& textures) {
    Scene scene;
    const std::vector<int> materials = add_materials(parsed, files, name, textures, scene);
    build_meshes(parsed, materials, scene);
    if (files) scene.files = files->files_read();
    return scene;
}

} // namespace glance::detail::obj
