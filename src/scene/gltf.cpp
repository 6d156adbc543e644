// glTF 2.0 (.gltf with external or embedded buffers, and binary .glb) through tinygltf.
// Every triangle primitive of every mesh reached from the default scene is loaded with its node
// transforms; a file without scenes loads each mesh once, untransformed. Textures are not
// decoded (glance shades with its own materials), so images are skipped.
#include "glance/error.h"
#include "glance/scene.h"

#include <tiny_gltf.h>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace glance {

namespace {

bool skip_image(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int, void*) {
    return true;
}

class Reader {
  public:
    Reader(const std::string& path, const tinygltf::Model& model) : path_(path), model_(model) {}

    // The bytes of element i of an accessor, after checking that every element lies inside
    // its buffer; elem_size is the size one element must have.
    struct View {
        const unsigned char* base = nullptr;
        std::size_t stride = 0;
        std::size_t count = 0;
    };
    View view(int accessor_index, int type, std::size_t elem_size, const char* what) const {
        if (accessor_index < 0 || accessor_index >= int(model_.accessors.size()))
            throw fail(std::string(what) + " accessor " + std::to_string(accessor_index) + " does not exist");
        const tinygltf::Accessor& a = model_.accessors[accessor_index];
        if (a.type != type) throw fail(std::string(what) + " accessor has the wrong type");
        if (a.sparse.isSparse) throw fail(std::string(what) + " uses a sparse accessor (not supported)");
        if (a.bufferView < 0 || a.bufferView >= int(model_.bufferViews.size()))
            throw fail(std::string(what) + " accessor has no valid bufferView");
        const tinygltf::BufferView& bv = model_.bufferViews[a.bufferView];
        if (bv.buffer < 0 || bv.buffer >= int(model_.buffers.size()))
            throw fail(std::string(what) + " bufferView refers to a missing buffer");
        const std::vector<unsigned char>& data = model_.buffers[bv.buffer].data;
        const std::size_t stride = bv.byteStride ? bv.byteStride : elem_size;
        if (bv.byteOffset > data.size() || bv.byteLength > data.size() - bv.byteOffset)
            throw fail(std::string(what) + " bufferView lies outside its buffer");
        if (a.count > 0) {
            const std::size_t last = a.byteOffset + (a.count - 1) * stride + elem_size;
            if (stride < elem_size || a.count > bv.byteLength || last > bv.byteLength)
                throw fail(std::string(what) + " accessor reads past the end of its bufferView");
        }
        return {data.data() + bv.byteOffset + a.byteOffset, stride, a.count};
    }

    std::vector<glm::vec3> vec3s(int accessor_index, const char* what) const {
        const View v = view(accessor_index, TINYGLTF_TYPE_VEC3, 12, what); // checks the index too
        if (model_.accessors[accessor_index].componentType != TINYGLTF_COMPONENT_TYPE_FLOAT)
            throw fail(std::string(what) + " must be float VEC3 (quantized attributes are not supported)");
        std::vector<glm::vec3> out(v.count);
        for (std::size_t i = 0; i < v.count; ++i) std::memcpy(&out[i], v.base + i * v.stride, 12);
        return out;
    }

    std::vector<std::uint32_t> indices(int accessor_index) const {
        if (accessor_index < 0 || accessor_index >= int(model_.accessors.size()))
            throw fail("indices accessor " + std::to_string(accessor_index) + " does not exist");
        const int ct = model_.accessors[accessor_index].componentType;
        const std::size_t size = ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE    ? 1
                                 : ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ? 2
                                 : ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT   ? 4
                                                                                : 0;
        if (size == 0) throw fail("indices must be unsigned byte, short or int");
        const View v = view(accessor_index, TINYGLTF_TYPE_SCALAR, size, "indices");
        std::vector<std::uint32_t> out(v.count);
        for (std::size_t i = 0; i < v.count; ++i) {
            const unsigned char* p = v.base + i * v.stride;
            if (size == 1) out[i] = p[0];
            else if (size == 2) { std::uint16_t s; std::memcpy(&s, p, 2); out[i] = s; }
            else std::memcpy(&out[i], p, 4);
        }
        return out;
    }

    void add_mesh(int mesh_index, const glm::mat4& xf, Scene& scene) const {
        if (mesh_index < 0 || mesh_index >= int(model_.meshes.size()))
            throw fail("node refers to mesh " + std::to_string(mesh_index) + ", which does not exist");
        const tinygltf::Mesh& gm = model_.meshes[mesh_index];
        const glm::mat3 nxf = glm::transpose(glm::inverse(glm::mat3(xf)));
        for (const tinygltf::Primitive& prim : gm.primitives) {
            const int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
            if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
                mode != TINYGLTF_MODE_TRIANGLE_FAN)
                continue; // points and lines have no surface to shade
            const auto pos_it = prim.attributes.find("POSITION");
            if (pos_it == prim.attributes.end()) throw fail("primitive without POSITION");
            Mesh mesh;
            mesh.name = gm.name;
            mesh.positions = vec3s(pos_it->second, "POSITION");
            std::vector<std::uint32_t> idx;
            if (prim.indices >= 0) {
                idx = indices(prim.indices);
            } else {
                idx.resize(mesh.positions.size());
                for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = std::uint32_t(i);
            }
            for (const std::uint32_t i : idx)
                if (i >= mesh.positions.size())
                    throw fail("index " + std::to_string(i) + " is past the " +
                               std::to_string(mesh.positions.size()) + " vertices of its primitive");
            if (mode == TINYGLTF_MODE_TRIANGLES) {
                idx.resize(idx.size() / 3 * 3);
                mesh.indices = std::move(idx);
            } else {
                for (std::size_t k = 2; k < idx.size(); ++k) {
                    if (mode == TINYGLTF_MODE_TRIANGLE_FAN) mesh.indices.insert(mesh.indices.end(), {idx[0], idx[k - 1], idx[k]});
                    else if (k % 2 == 0) mesh.indices.insert(mesh.indices.end(), {idx[k - 2], idx[k - 1], idx[k]});
                    else mesh.indices.insert(mesh.indices.end(), {idx[k - 1], idx[k - 2], idx[k]});
                }
            }
            for (glm::vec3& p : mesh.positions) p = glm::vec3(xf * glm::vec4(p, 1.0f));
            const auto n_it = prim.attributes.find("NORMAL");
            bool normals_ok = false;
            if (n_it != prim.attributes.end()) {
                mesh.normals = vec3s(n_it->second, "NORMAL");
                normals_ok = mesh.normals.size() == mesh.positions.size();
                for (glm::vec3& n : mesh.normals) {
                    n = nxf * n;
                    const float len = glm::length(n);
                    if (len > 0.0f && std::isfinite(len)) n /= len;
                    else normals_ok = false;
                }
                if (!normals_ok) scene.report.repaired_normals += (long long)mesh.normals.size();
            }
            if (normals_ok) scene.report.degenerate_triangles += remove_degenerate_triangles(mesh);
            else compute_smooth_normals(mesh, scene.report);
            if (!mesh.indices.empty()) scene.meshes.push_back(std::move(mesh));
        }
    }

    void add_node(int node_index, const glm::mat4& parent, Scene& scene, int depth) const {
        if (node_index < 0 || node_index >= int(model_.nodes.size()))
            throw fail("node " + std::to_string(node_index) + " does not exist");
        if (depth > 64) throw fail("node hierarchy deeper than 64 (a cycle?)");
        const tinygltf::Node& node = model_.nodes[node_index];
        glm::mat4 local(1.0f);
        if (node.matrix.size() == 16) {
            for (int i = 0; i < 16; ++i) glm::value_ptr(local)[i] = float(node.matrix[i]); // column-major
        } else {
            glm::mat4 t(1.0f), r(1.0f), s(1.0f);
            if (node.translation.size() == 3)
                t[3] = glm::vec4(float(node.translation[0]), float(node.translation[1]), float(node.translation[2]), 1.0f);
            if (node.rotation.size() == 4)
                r = glm::mat4_cast(glm::quat(float(node.rotation[3]), float(node.rotation[0]),
                                             float(node.rotation[1]), float(node.rotation[2])));
            if (node.scale.size() == 3)
                s = glm::mat4(glm::vec4(float(node.scale[0]), 0, 0, 0), glm::vec4(0, float(node.scale[1]), 0, 0),
                              glm::vec4(0, 0, float(node.scale[2]), 0), glm::vec4(0, 0, 0, 1));
            local = t * r * s;
        }
        const glm::mat4 xf = parent * local;
        if (node.mesh >= 0) add_mesh(node.mesh, xf, scene);
        for (const int child : node.children) add_node(child, xf, scene, depth + 1);
    }

    Error fail(const std::string& why) const { return Error(path_ + ": invalid glTF: " + why); }

  private:
    const std::string& path_;
    const tinygltf::Model& model_;
};

// With no base folder a glTF may use embedded buffers only: no file is touched.
bool no_file_exists(const std::string&, void*) { return false; }
std::string keep_path(const std::string& p, void*) { return p; }
bool no_read(std::vector<unsigned char>*, std::string* err, const std::string& p, void*) {
    if (err) *err += "external file '" + p + "' not allowed here";
    return false;
}
bool no_write(std::string*, const std::string&, const std::vector<unsigned char>&, void*) { return false; }


} // namespace

Scene load_gltf(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(path + ": cannot open");
    const std::vector<unsigned char> bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    const std::filesystem::path p(path);
    std::string ext = p.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char ch) { return std::tolower(ch); });
    const std::string dir = std::filesystem::absolute(p).parent_path().string();
    return parse_gltf(bytes, path, ext == ".glb", dir);
}

Scene parse_gltf(const std::vector<unsigned char>& bytes, const std::string& path, bool binary, const std::string& base_dir) {
    if (bytes.size() > std::size_t(UINT32_MAX)) throw Error(path + ": file larger than 4 GiB, refused");
    tinygltf::Model model;
    tinygltf::TinyGLTF loader;
    loader.SetImageLoader(skip_image, nullptr);
    if (base_dir.empty()) loader.SetFsCallbacks({no_file_exists, keep_path, no_read, no_write, nullptr});
    std::string err, warn;
    const auto size = static_cast<unsigned int>(bytes.size());
    const bool ok = binary ? loader.LoadBinaryFromMemory(&model, &err, &warn, bytes.data(), size, base_dir)
                           : loader.LoadASCIIFromString(&model, &err, &warn, reinterpret_cast<const char*>(bytes.data()),
                                                        size, base_dir);
    if (!ok) throw Error(path + ": cannot parse glTF" + (err.empty() ? "" : ": " + first_line(err)));

    Scene scene;
    const Reader reader(path, model);
    if (!model.scenes.empty()) {
        const int s = model.defaultScene >= 0 && model.defaultScene < int(model.scenes.size()) ? model.defaultScene : 0;
        for (const int n : model.scenes[s].nodes) reader.add_node(n, glm::mat4(1.0f), scene, 0);
    } else {
        for (int m = 0; m < int(model.meshes.size()); ++m) reader.add_mesh(m, glm::mat4(1.0f), scene);
    }
    return scene;
}

} // namespace glance
