// Wavefront OBJ through tinyobjloader: every shape becomes a mesh; polygons are triangulated.
#include "glance/error.h"
#include "glance/scene.h"

#include <tiny_obj_loader.h>

#include <glm/glm.hpp>

#include <cmath>
#include <cstring>
#include <fstream>
#include <unordered_map>
#include <utility>

namespace glance {

namespace {
// glance reads positions, normals, faces and object/group names only. Every other statement
// (texture coordinates, skin weights "vw", lines, points, materials, smoothing groups, free-form
// curves) is dropped before tinyobjloader sees the text, so its parsers for features glance does
// not use are never reached by hostile input (fuzzing found undefined behaviour in its "vw"
// parser: a float converted to int out of range; tests/scene/regression/).
std::string used_statements(const std::string& text) {
    std::string out;
    out.reserve(text.size());
    std::size_t pos = 0;
    while (pos < text.size()) {
        std::size_t end = text.find_first_of("\r\n", pos); // tinyobjloader ends lines at \r too
        if (end == std::string::npos) end = text.size();
        std::size_t start = pos;
        while (start < end && (text[start] == ' ' || text[start] == '\t')) ++start;
        const auto is = [&](const char* kw) {
            const std::size_t n = std::strlen(kw);
            return end - start > n && text.compare(start, n, kw) == 0 && (text[start + n] == ' ' || text[start + n] == '\t');
        };
        if (is("v") || is("vn") || is("f") || is("o") || is("g")) out.append(text, start, end - start);
        out.push_back('\n'); // keep line numbers
        pos = end + 1;
    }
    return out;
}

} // namespace

Scene load_obj(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(path + ": cannot open");
    const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    return parse_obj(text, path);
}

Scene parse_obj(const std::string& text, const std::string& path) {
    tinyobj::ObjReaderConfig config;
    config.triangulate = true;
    config.vertex_color = false;
    tinyobj::ObjReader reader;
    if (!reader.ParseFromString(used_statements(text), "", config)) {
        const std::string why = first_line(reader.Error());
        throw Error(path + ": cannot parse OBJ" + (why.empty() ? "" : ": " + why));
    }
    const tinyobj::attrib_t& attrib = reader.GetAttrib();
    const long long nv = (long long)attrib.vertices.size() / 3, nn = (long long)attrib.normals.size() / 3;

    Scene scene;
    for (const tinyobj::shape_t& shape : reader.GetShapes()) {
        Mesh mesh;
        mesh.name = shape.name;
        bool has_normals = true;
        std::unordered_map<std::uint64_t, std::uint32_t> remap; // (vertex, normal) -> mesh vertex
        remap.reserve(shape.mesh.indices.size());
        std::size_t offset = 0;
        for (const unsigned char fv : shape.mesh.num_face_vertices) {
            if (fv != 3) { // triangulation failed for this face: skip it, counted
                offset += fv;
                ++scene.report.degenerate_triangles;
                continue;
            }
            for (int k = 0; k < 3; ++k) {
                const tinyobj::index_t idx = shape.mesh.indices[offset + k];
                if (idx.vertex_index < 0 || idx.vertex_index >= nv)
                    throw Error(path + ": face refers to vertex " + std::to_string(idx.vertex_index + 1) +
                                ", but the file has " + std::to_string(nv));
                const bool normal_ok = idx.normal_index >= 0 && idx.normal_index < nn;
                has_normals = has_normals && normal_ok;
                const std::uint64_t key = std::uint64_t(std::uint32_t(idx.vertex_index)) << 32 |
                                          std::uint32_t(normal_ok ? idx.normal_index : -1);
                auto [it, inserted] = remap.try_emplace(key, std::uint32_t(mesh.positions.size()));
                if (inserted) {
                    const float* v = &attrib.vertices[std::size_t(idx.vertex_index) * 3];
                    mesh.positions.emplace_back(v[0], v[1], v[2]);
                    if (normal_ok) {
                        const float* n = &attrib.normals[std::size_t(idx.normal_index) * 3];
                        mesh.normals.emplace_back(n[0], n[1], n[2]);
                    } else {
                        mesh.normals.emplace_back(0.0f);
                    }
                }
                mesh.indices.push_back(it->second);
            }
            offset += 3;
        }
        if (mesh.indices.empty()) continue;
        if (!has_normals) {
            compute_smooth_normals(mesh, scene.report);
        } else {
            scene.report.degenerate_triangles += remove_degenerate_triangles(mesh);
            for (glm::vec3& n : mesh.normals) {
                const float len = glm::length(n);
                if (len > 0.0f && std::isfinite(len)) {
                    n /= len;
                } else {
                    has_normals = false;
                }
            }
            if (!has_normals) { // some normal was unusable: recompute them all, counted
                scene.report.repaired_normals += (long long)mesh.normals.size();
                compute_smooth_normals(mesh, scene.report);
            }
        }
        if (!mesh.indices.empty()) scene.meshes.push_back(std::move(mesh));
    }
    return scene;
}

} // namespace glance
