// glTF 2.0 (.gltf with external or embedded buffers, and binary .glb) through tinygltf.
// Every triangle primitive of every mesh reached from the default scene is loaded with its node
// transforms; a file without scenes loads each mesh once, untransformed (and has no cameras).
// Each primitive keeps its material index (every material is copied, indices kept), TEXCOORD_n
// (n: its base colour texture's texCoord) and COLOR_0; perspective cameras are placed by their
// nodes. Only the base colour textures of the materials a loaded primitive uses are decoded, each
// image once, by glance's own decoders (texture.cpp); other images are never opened.
//
// Hostile files (docs/RELIABILITY.md): before tinygltf sees the file, glance reads its JSON
// itself and checks every offset, length, stride, count and index it will use (whole numbers in
// [0, 2^53]), refuses required extensions it does not implement, and computes how many nodes
// and triangles the node graph expands to, refusing it past the limits before anything is
// expanded. tinygltf reaches files only through callbacks that apply glance's file-access
// policy (glance/io/file_access.h) with each buffer's declared byteLength, and decodes no image;
// glance reads image files through the same policy.
#include "glance/core/angles.h"
#include "glance/core/error.h"
#include "glance/io/file_access.h"
#include "glance/scene/scene.h"
#include "glance/fresnel/fresnel.h"
#include "io/checked.h"
#include "scene/texture.h"

#include <nlohmann/json.hpp>
#include <tiny_gltf.h>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <cstdio>
#include <filesystem>
#include <initializer_list>
#include <map>
#include <numbers>

namespace glance {

namespace {

using json = nlohmann::json;

// tinygltf's image callback decodes nothing: glance decodes only the images a used material
// names, itself (texture.cpp). It keeps the bytes tinygltf decoded from a data: URI (an image
// with neither a bufferView nor a file URI), which tinygltf would otherwise drop; a bufferView's
// bytes are taken from the buffer later, after glance checked the view's range.
using EmbeddedImages = std::map<int, std::vector<unsigned char>>;
bool keep_data_uri_image(tinygltf::Image* image, const int index, std::string*, std::string*, int, int,
                         const unsigned char* bytes, int size, void* user) {
    if (image->bufferView < 0 && image->uri.empty() && bytes && size > 0)
        (*static_cast<EmbeddedImages*>(user))[index].assign(bytes, bytes + size);
    return true;
}

// Required extensions glance implements (each changes what the file means, so a file that
// requires another one is refused rather than drawn wrong).
constexpr const char* kSupportedRequiredExtensions[] = {"KHR_materials_ior"};

// Percent-decoding exactly as tinygltf 2.7 applies it to URIs before opening them (its
// dlib::urldecode, '+' as a space included), so that glance's callbacks recognise the names.
std::string tinygltf_urldecode(const std::string& s) {
    const auto hex = [](unsigned char c) -> unsigned char {
        if (c >= '0' && c <= '9') return c - '0';
        if (c >= 'a' && c <= 'f') return c - 'a' + 10;
        if (c >= 'A' && c <= 'F') return c - 'A' + 10;
        return 0;
    };
    std::string out;
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (s[i] == '+') {
            out += ' ';
        } else if (s[i] == '%' && s.size() > i + 2) {
            out += char(hex(static_cast<unsigned char>(s[i + 1])) << 4 | hex(static_cast<unsigned char>(s[i + 2])));
            i += 2;
        } else {
            out += s[i];
        }
    }
    return out;
}

bool is_data_uri(const std::string& uri) { return uri.rfind("data:", 0) == 0; }

// What the JSON itself says, checked before tinygltf parses it.
struct Declared {
    std::map<std::string, std::uint64_t> external_buffers; ///< decoded URI -> byteLength
};

class JsonCheck {
  public:
    explicit JsonCheck(const std::string& name) : name_(name) {}

    Error fail(const std::string& why) const { return Error(name_ + ": invalid glTF: " + why); }

    // A whole number in [0, max]: tinygltf reads a negative or huge value as 0 without a word.
    std::uint64_t whole_value(const json& v, const std::string& where, const std::string& key, std::uint64_t max) const {
        std::optional<std::uint64_t> u;
        if (v.is_number_unsigned()) u = v.get<std::uint64_t>() <= max ? std::optional(v.get<std::uint64_t>()) : std::nullopt;
        else if (v.is_number()) u = checked::whole(v.get<double>(), max);
        if (!u) throw fail(where + ": " + key + " " + v.dump().substr(0, 40) + " is not a whole number in [0, " + std::to_string(max) + "]");
        return *u;
    }
    // The same for a field where it is present (absent fields take tinygltf's defaults).
    std::optional<std::uint64_t> whole(const json& o, const char* key, const std::string& where,
                                       std::uint64_t max = std::uint64_t(1) << 53) const {
        const auto it = o.find(key);
        if (it == o.end()) return std::nullopt;
        return whole_value(*it, where, key, max);
    }
    void whole_array(const json& o, const char* key, const std::string& where, std::uint64_t max) const {
        const auto it = o.find(key);
        if (it == o.end()) return;
        if (!it->is_array()) throw fail(where + ": " + key + " is not an array");
        for (const json& v : *it) whole_value(v, where, key, max);
    }

    template <class Fn> void each(const json& root, const char* key, Fn&& fn) const {
        const auto it = root.find(key);
        if (it == root.end()) return;
        if (!it->is_array()) throw fail(std::string(key) + " is not an array");
        for (std::size_t i = 0; i < it->size(); ++i) {
            if (!(*it)[i].is_object()) throw fail(std::string(key) + "[" + std::to_string(i) + "] is not an object");
            fn((*it)[i], std::string(key) + "[" + std::to_string(i) + "]");
        }
    }

    Declared run(const json& root) const {
        if (!root.is_object()) throw fail("the top level is not an object");
        Declared d;
        if (const auto it = root.find("extensionsRequired"); it != root.end() && it->is_array())
            for (const json& e : *it) {
                const std::string ext = e.is_string() ? e.get<std::string>() : e.dump();
                if (std::find(std::begin(kSupportedRequiredExtensions), std::end(kSupportedRequiredExtensions), ext) ==
                    std::end(kSupportedRequiredExtensions))
                    throw Error(name_ + ": requires the glTF extension " + ext.substr(0, 80) +
                                ", which glance does not implement");
            }
        constexpr std::uint64_t kIndex = (std::uint64_t(1) << 31) - 1;
        whole(root, "scene", "scene", kIndex);
        each(root, "buffers", [&](const json& b, const std::string& where) {
            const auto length = whole(b, "byteLength", where);
            const auto uri = b.find("uri");
            if (uri != b.end() && uri->is_string() && !is_data_uri(uri->get<std::string>())) {
                if (!length) throw fail(where + ": an external buffer without byteLength");
                d.external_buffers[tinygltf_urldecode(uri->get<std::string>())] = *length;
            }
        });
        each(root, "bufferViews", [&](const json& v, const std::string& where) {
            whole(v, "buffer", where, kIndex);
            whole(v, "byteOffset", where);
            whole(v, "byteLength", where);
            whole(v, "byteStride", where, 252);
        });
        each(root, "accessors", [&](const json& a, const std::string& where) {
            whole(a, "bufferView", where, kIndex);
            whole(a, "byteOffset", where);
            whole(a, "count", where);
        });
        each(root, "meshes", [&](const json& m, const std::string& where) {
            each(m, "primitives", [&](const json& p, const std::string& pw) {
                whole(p, "indices", where + "." + pw, kIndex);
                whole(p, "material", where + "." + pw, kIndex);
                whole(p, "mode", where + "." + pw, 6);
                if (const auto at = p.find("attributes"); at != p.end() && at->is_object())
                    for (const auto& [key, value] : at->items()) whole_value(value, where + "." + pw + ".attributes", key, kIndex);
            });
        });
        each(root, "materials", [&](const json& m, const std::string& where) {
            // tinygltf reads a factor of the wrong type or length as its default, without a word.
            const auto numbers = [&](const json& o, const char* key, std::size_t n) {
                const auto it = o.find(key);
                if (it == o.end()) return;
                const bool ok = n == 1 ? it->is_number()
                                       : it->is_array() && it->size() == n &&
                                             std::all_of(it->begin(), it->end(), [](const json& v) { return v.is_number(); });
                if (!ok) throw fail(where + ": " + key + (n == 1 ? " is not a number" : " is not an array of " + std::to_string(n) + " numbers"));
            };
            numbers(m, "alphaCutoff", 1);
            // An extension is a JSON object (glTF 2.0 §3.12); tinygltf drops one that is not, so
            // `"KHR_materials_ior": 5` would be read as no ior at all.
            if (const auto ext = m.find("extensions"); ext != m.end()) {
                if (!ext->is_object()) throw fail(where + ": extensions is not an object");
                for (const auto& [key, value] : ext->items())
                    if (!value.is_object()) throw fail(where + ": " + cut(key) + " is not an object");
            }
            const auto pbr = m.find("pbrMetallicRoughness");
            if (pbr != m.end() && !pbr->is_object()) throw fail(where + ": pbrMetallicRoughness is not an object");
            if (pbr == m.end()) return;
            numbers(*pbr, "baseColorFactor", 4);
            numbers(*pbr, "metallicFactor", 1);
            numbers(*pbr, "roughnessFactor", 1);
            const auto tex = pbr->find("baseColorTexture");
            if (tex == pbr->end() || !tex->is_object()) return;
            whole(*tex, "index", where + ".baseColorTexture", kIndex);
            whole(*tex, "texCoord", where + ".baseColorTexture", kIndex);
        });
        each(root, "textures", [&](const json& t, const std::string& where) {
            whole(t, "source", where, kIndex);
            whole(t, "sampler", where, kIndex);
        });
        each(root, "images", [&](const json& i, const std::string& where) { whole(i, "bufferView", where, kIndex); });
        each(root, "samplers", [&](const json& t, const std::string& where) {
            for (const char* key : {"magFilter", "minFilter", "wrapS", "wrapT"}) whole(t, key, where, 65535);
        });
        each(root, "nodes", [&](const json& n, const std::string& where) {
            whole(n, "mesh", where, kIndex);
            whole(n, "camera", where, kIndex);
            whole_array(n, "children", where, kIndex);
        });
        each(root, "scenes", [&](const json& s, const std::string& where) { whole_array(s, "nodes", where, kIndex); });
        return d;
    }

  private:
    const std::string& name_;
};

// The JSON text of a .gltf, or of a .glb's first chunk (glTF 2.0 §4.4: a 12-byte header, then
// chunks of length, type and data; the first chunk is JSON).
std::string_view json_text(const std::vector<unsigned char>& bytes, bool binary, const std::string& name) {
    const char* base = reinterpret_cast<const char*>(bytes.data());
    if (!binary) return {base, bytes.size()};
    const auto u32 = [&](std::size_t at) {
        std::uint32_t v;
        std::memcpy(&v, bytes.data() + at, 4);
        return v;
    };
    if (bytes.size() < 20 || std::memcmp(base, "glTF", 4) != 0) throw Error(name + ": invalid GLB: no glTF header");
    if (u32(4) != 2) throw Error(name + ": invalid GLB: version " + std::to_string(u32(4)) + " (glance reads version 2)");
    if (u32(16) != 0x4E4F534Au) throw Error(name + ": invalid GLB: the first chunk is not JSON");
    const auto end = checked::add(20, u32(12));
    if (!end || *end > bytes.size() || u32(8) > bytes.size())
        throw Error(name + ": invalid GLB: a chunk or the declared length is past the end of the file");
    // The chunk after the JSON (BIN): its header and its data within the declared length.
    // tinygltf compares the data's length with the file without the 8 bytes of the chunk's
    // header, and then copies up to 8 bytes past the end (found by fuzz_gltf).
    const std::uint64_t total = u32(8);
    if (*end < total) {
        if (*end + 8 > total) throw Error(name + ": invalid GLB: a chunk header is cut off at the end of the file");
        if (*end + 8 + std::uint64_t(u32(std::size_t(*end))) > total)
            throw Error(name + ": invalid GLB: the chunk after the JSON claims " + std::to_string(u32(std::size_t(*end))) +
                        " bytes, past the end of the file");
    }
    return {base + 20, u32(12)};
}

// tinygltf's file callbacks. With an empty base folder, tinygltf passes them each URI exactly
// as decoded, and asks FileExists first: only declared external buffers "exist", so image
// files are never opened; each read goes through the policy with the declared byteLength.
struct Fetch {
    const ReferencedFiles* refs = nullptr; ///< null: no folder (from memory, or standard input)
    std::string model;                      ///< the model's name, for messages
    const Declared* declared = nullptr;
    std::optional<Error> error;
};

bool fetch_exists(const std::string& uri, void* user) {
    const auto* f = static_cast<const Fetch*>(user);
    return f->declared->external_buffers.count(uri) > 0;
}
std::string fetch_expand(const std::string& uri, void*) { return uri; }
bool fetch_read(std::vector<unsigned char>* out, std::string* err, const std::string& uri, void* user) {
    auto* f = static_cast<Fetch*>(user);
    try {
        if (!f->refs)
            throw Error(f->model + ": buffer '" + printable(uri.substr(0, 200)) +
                        "' is a file, and a model read from memory or standard input has no folder to read it from; embed it");
        // Moved straight into tinygltf's buffer: no second copy of the bytes is kept.
        *out = f->refs->read(uri, f->declared->external_buffers.at(uri), "buffer");
        return true;
    } catch (const Error& e) {
        if (!f->error) f->error = e;
        if (err) *err += "refused";
        return false;
    }
}
bool fetch_write(std::string*, const std::string&, const std::vector<unsigned char>&, void*) { return false; }

// How far the node graph expands, computed on the graph before anything is expanded:
// node visits and triangles (each mesh instance counts its triangles again), saturating.
struct Expansion {
    std::uint64_t visits = 0, triangles = 0, vertices = 0;
};

std::uint64_t saturating_add(std::uint64_t a, std::uint64_t b) { return checked::add(a, b).value_or(UINT64_MAX); }

class Reader {
  public:
    static constexpr int kMaxDepth = 64;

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
        if (!checked::span_fits(bv.byteOffset, 1, 0, bv.byteLength, data.size()))
            throw fail(std::string(what) + " bufferView lies outside its buffer");
        if (stride < elem_size) throw fail(std::string(what) + " bufferView's byteStride is smaller than one element");
        if (!checked::span_fits(a.byteOffset, a.count, stride, elem_size, bv.byteLength))
            throw fail(std::string(what) + " accessor reads past the end of its bufferView");
        return {data.data() + bv.byteOffset + a.byteOffset, stride, a.count};
    }

    std::vector<glm::vec3> vec3s(int accessor_index, const char* what) const {
        const View v = view(accessor_index, TINYGLTF_TYPE_VEC3, 12, what); // checks the index too
        if (model_.accessors[accessor_index].componentType != TINYGLTF_COMPONENT_TYPE_FLOAT)
            throw fail(std::string(what) + " must be float VEC3 (quantized attributes are not supported)");
        std::vector<glm::vec3> out;
        out.reserve(v.count + 1); // one spare: the tracer shares positions with Embree (render/embree_scene.cpp)
        out.resize(v.count);
        for (std::size_t i = 0; i < v.count; ++i) std::memcpy(&out[i], v.base + i * v.stride, 12);
        return out;
    }

    // A vertex attribute of 2 to 4 components, each a float or a normalized unsigned byte or
    // short (glTF 2.0 §3.7.2.1, TEXCOORD_n and COLOR_n), as finite floats, one per vertex.
    std::vector<glm::vec4> unit_attribute(int accessor_index, std::initializer_list<int> types, std::size_t vertices,
                                          const std::string& what) const {
        if (accessor_index < 0 || accessor_index >= int(model_.accessors.size()))
            throw fail(what + " accessor " + std::to_string(accessor_index) + " does not exist");
        const tinygltf::Accessor& a = model_.accessors[accessor_index];
        if (std::find(types.begin(), types.end(), a.type) == types.end()) throw fail(what + " accessor has the wrong type");
        const std::size_t n = a.type == TINYGLTF_TYPE_VEC2 ? 2 : a.type == TINYGLTF_TYPE_VEC3 ? 3 : 4;
        const int ct = a.componentType;
        const std::size_t size = ct == TINYGLTF_COMPONENT_TYPE_FLOAT            ? 4
                                 : ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE  ? 1
                                 : ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ? 2
                                                                                : 0;
        if (size == 0 || (size < 4 && !a.normalized))
            throw fail(what + " must be float, or normalized unsigned byte or unsigned short");
        const View v = view(accessor_index, a.type, n * size, what.c_str());
        if (v.count != vertices)
            throw fail(what + " has " + std::to_string(v.count) + " elements for " + std::to_string(vertices) + " vertices");
        std::vector<glm::vec4> out(v.count, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
        for (std::size_t i = 0; i < v.count; ++i) {
            const unsigned char* p = v.base + i * v.stride;
            for (std::size_t k = 0; k < n; ++k) {
                float f;
                if (size == 4) {
                    std::memcpy(&f, p + 4 * k, 4);
                } else if (size == 1) {
                    f = float(p[k]) / 255.0f; // §3.11, "normalized": c / 255
                } else {
                    std::uint16_t u;
                    std::memcpy(&u, p + 2 * k, 2);
                    f = float(u) / 65535.0f;
                }
                if (!std::isfinite(f)) throw fail(what + " has a value that is not finite");
                out[i][int(k)] = f;
            }
        }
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
            if (prim.material >= int(model_.materials.size()))
                throw fail("primitive refers to material " + std::to_string(prim.material) + ", which does not exist");
            mesh.material = prim.material;
            // The uv set the base colour texture reads (TextureInfo.texCoord, §5.22), else set 0.
            const int set = prim.material >= 0 && model_.materials[prim.material].pbrMetallicRoughness.baseColorTexture.index >= 0
                                ? model_.materials[prim.material].pbrMetallicRoughness.baseColorTexture.texCoord
                                : 0;
            const std::string uv_name = "TEXCOORD_" + std::to_string(set);
            if (const auto uv = prim.attributes.find(uv_name); uv != prim.attributes.end()) {
                const std::vector<glm::vec4> t = unit_attribute(uv->second, {TINYGLTF_TYPE_VEC2}, mesh.positions.size(), uv_name);
                mesh.uvs.reserve(t.size());
                for (const glm::vec4& c : t) mesh.uvs.emplace_back(c.x, c.y);
            }
            if (const auto c = prim.attributes.find("COLOR_0"); c != prim.attributes.end()) {
                mesh.colours = unit_attribute(c->second, {TINYGLTF_TYPE_VEC3, TINYGLTF_TYPE_VEC4}, mesh.positions.size(), "COLOR_0");
                for (const glm::vec4& k : mesh.colours)
                    if (!(glm::all(glm::greaterThanEqual(k, glm::vec4(0.0f))) && glm::all(glm::lessThanEqual(k, glm::vec4(1.0f)))))
                        throw fail("COLOR_0 has a value outside [0, 1]");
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

    // What mesh m adds each time a node instances it.
    Expansion mesh_cost(int m) const {
        Expansion e;
        if (m < 0 || m >= int(model_.meshes.size())) return e;
        const auto count = [&](int accessor) -> std::uint64_t {
            return accessor >= 0 && accessor < int(model_.accessors.size()) ? model_.accessors[accessor].count : 0;
        };
        for (const tinygltf::Primitive& prim : model_.meshes[m].primitives) {
            const auto pos = prim.attributes.find("POSITION");
            const std::uint64_t verts = pos == prim.attributes.end() ? 0 : count(pos->second);
            const std::uint64_t n = prim.indices >= 0 ? count(prim.indices) : verts;
            const int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
            const std::uint64_t tris = mode == TINYGLTF_MODE_TRIANGLES ? n / 3
                                       : (mode == TINYGLTF_MODE_TRIANGLE_STRIP || mode == TINYGLTF_MODE_TRIANGLE_FAN) && n > 2 ? n - 2
                                                                                                                              : 0;
            e.triangles = saturating_add(e.triangles, tris);
            e.vertices = saturating_add(e.vertices, verts);
        }
        return e;
    }

    // The expansion of the subtree at a node, memoised so that a graph whose nodes each list
    // the next one twice (2^depth instances from a few bytes) costs one pass over its nodes.
    Expansion expansion(int node_index, int depth, std::vector<std::optional<Expansion>>& memo) const {
        if (node_index < 0 || node_index >= int(model_.nodes.size()))
            throw fail("node " + std::to_string(node_index) + " does not exist");
        if (depth > kMaxDepth) throw fail("node hierarchy deeper than " + std::to_string(kMaxDepth) + " (a cycle?)");
        if (memo[node_index]) return *memo[node_index];
        const tinygltf::Node& node = model_.nodes[node_index];
        Expansion e = mesh_cost(node.mesh);
        e.visits = 1;
        for (const int child : node.children) {
            const Expansion c = expansion(child, depth + 1, memo);
            e.visits = saturating_add(e.visits, c.visits);
            e.triangles = saturating_add(e.triangles, c.triangles);
            e.vertices = saturating_add(e.vertices, c.vertices);
        }
        memo[node_index] = e;
        return e;
    }

    // Refuses a graph that would expand past the node-visit limit or the memory of the machine.
    void check_expansion(const std::vector<int>& roots, std::uint64_t max_visits) const {
        std::vector<std::optional<Expansion>> memo(model_.nodes.size());
        Expansion total;
        for (const int n : roots) {
            const Expansion e = expansion(n, 0, memo);
            total.visits = saturating_add(total.visits, e.visits);
            total.triangles = saturating_add(total.triangles, e.triangles);
            total.vertices = saturating_add(total.vertices, e.vertices);
        }
        if (total.visits > max_visits)
            throw fail("the node graph expands to " + (total.visits == UINT64_MAX ? std::string("more than 2^64") : std::to_string(total.visits)) +
                       " node instances (at most " + std::to_string(max_visits) + ")");
        check_memory_for_counts(total.triangles, total.vertices, path_);
    }

    void add_node(int node_index, const glm::mat4& parent, Scene& scene, int depth) const {
        if (node_index < 0 || node_index >= int(model_.nodes.size()))
            throw fail("node " + std::to_string(node_index) + " does not exist");
        if (depth > kMaxDepth) throw fail("node hierarchy deeper than " + std::to_string(kMaxDepth) + " (a cycle?)");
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
        if (node.camera >= 0) add_camera(node.camera, xf, node.name, scene);
        for (const int child : node.children) add_node(child, xf, scene, depth + 1);
    }

    // A camera where a node places it (glTF 2.0 §3.10.1: it looks along the node's −Z, with +Y
    // up). Orthographic cameras, and those Camera::validate refuses (a yfov outside [0.01°, 179°],
    // a scale that collapses the node's axes), are skipped and counted: a render frames the model
    // itself without them.
    void add_camera(int index, const glm::mat4& xf, const std::string& node_name, Scene& scene) const {
        if (index >= int(model_.cameras.size()))
            throw fail("node refers to camera " + std::to_string(index) + ", which does not exist");
        const tinygltf::Camera& c = model_.cameras[index];
        const tinygltf::PerspectiveCamera& p = c.perspective;
        if (c.type != "perspective" || scene.cameras.size() >= kMaxCameras || !(p.aspectRatio >= 0.0) ||
            !std::isfinite(p.aspectRatio)) {
            ++scene.report.skipped_cameras;
            return;
        }
        const glm::dmat4 m(xf);
        const glm::dvec3 position(m[3]);
        const glm::dvec3 forward = glm::normalize(glm::dvec3(m * glm::dvec4(0.0, 0.0, -1.0, 0.0)));
        SceneCamera sc;
        sc.name = !c.name.empty() ? c.name : !node_name.empty() ? node_name : "camera " + std::to_string(index);
        sc.camera.position = glm::vec3(position);
        // One unit ahead, or as far ahead as the camera is from the origin, so that the two
        // points stay distinct in float wherever the camera is.
        sc.camera.look_at = glm::vec3(position + forward * std::max(1.0, glm::length(position)));
        sc.camera.up = glm::vec3(glm::dvec3(m * glm::dvec4(0.0, 1.0, 0.0, 0.0)));
        sc.camera.fov_deg = float(degrees(p.yfov));
        if (p.aspectRatio > 0.0) sc.aspect = float(p.aspectRatio);
        try {
            sc.camera.validate();
            if (sc.aspect && !(std::isfinite(*sc.aspect) && *sc.aspect > 0.0f)) throw Error("aspect", "out of range");
        } catch (const Error&) {
            ++scene.report.skipped_cameras;
            return;
        }
        scene.cameras.push_back(std::move(sc));
    }

    // Material i as the file states it (glTF 2.0 §3.9.2 metallic-roughness, §5.19 alphaMode and
    // alphaCutoff; KHR_materials_ior). Factors outside their ranges are errors.
    SurfaceMaterial material(int i) const {
        const tinygltf::Material& g = model_.materials[std::size_t(i)];
        const std::string where = "materials[" + std::to_string(i) + "]";
        const auto value = [](double v) {
            char buf[32];
            std::snprintf(buf, sizeof buf, "%g", v);
            return std::string(buf);
        };
        const auto unit = [&](double v, const char* key) {
            if (!(v >= 0.0 && v <= 1.0)) throw fail(where + ": " + key + " " + value(v) + " is outside [0, 1]");
            return float(v);
        };
        const tinygltf::PbrMetallicRoughness& pbr = g.pbrMetallicRoughness;
        SurfaceMaterial m;
        m.name = g.name;
        m.gltf = true;
        if (pbr.baseColorFactor.size() != 4) throw fail(where + ": baseColorFactor does not have 4 values");
        m.base_colour = {unit(pbr.baseColorFactor[0], "baseColorFactor"), unit(pbr.baseColorFactor[1], "baseColorFactor"),
                         unit(pbr.baseColorFactor[2], "baseColorFactor")};
        const float alpha = unit(pbr.baseColorFactor[3], "baseColorFactor");
        if (g.alphaMode == "BLEND" || g.alphaMode == "MASK") {
            m.opacity = alpha;
            m.alpha_from_colour = true; // §3.9.4: the texture's and COLOR_0's alpha too; OPAQUE ignores alpha
        } else if (!g.alphaMode.empty() && g.alphaMode != "OPAQUE") {
            throw fail(where + ": alphaMode '" + printable(g.alphaMode.substr(0, 40)) + "' is not OPAQUE, MASK or BLEND");
        }
        if (g.alphaMode == "MASK") {
            if (!(g.alphaCutoff >= 0.0) || !std::isfinite(g.alphaCutoff))
                throw fail(where + ": alphaCutoff " + value(g.alphaCutoff) + " is not a finite number >= 0");
            m.alpha_cutoff = float(g.alphaCutoff);
        }
        m.metallic = unit(pbr.metallicFactor, "metallicFactor");
        m.roughness = unit(pbr.roughnessFactor, "roughnessFactor");
        m.ior = 1.5f; // glTF 2.0 §3.9.2's dielectric (F0 = 0.04)
        if (const auto ext = g.extensions.find("KHR_materials_ior"); ext != g.extensions.end() && ext->second.Has("ior")) {
            const tinygltf::Value& v = ext->second.Get("ior");
            // The extension's schema: 0 (its F0 = 1 case), or at least 1
            const double ior = v.IsNumber() ? v.GetNumberAsDouble() : -1.0;
            if (!(ior == 0.0 || (ior >= 1.0 && ior <= fresnel::kMaxEta)))
                throw fail(where + ": KHR_materials_ior's ior " + (v.IsNumber() ? value(ior) : std::string("(not a number)")) +
                           " is not 0 or in [1, 1000]");
            m.ior = float(ior);
        }
        return m;
    }

    // The base colour textures of the materials the meshes use, each glTF texture made once and
    // each image decoded once (a second texture of the same image copies its texels).
    void add_textures(Scene& scene, const EmbeddedImages& embedded, const ReferencedFiles* files, const ImageLimits& limits) const {
        std::vector<char> used(scene.materials.size(), 0);
        for (const Mesh& mesh : scene.meshes)
            if (mesh.material >= 0) used[std::size_t(mesh.material)] = 1;
        std::map<int, int> by_texture, by_image; // glTF texture or image -> index in scene.textures
        detail::TextureBudget budget(path_, limits);
        for (std::size_t i = 0; i < used.size(); ++i) {
            const int t = model_.materials[i].pbrMetallicRoughness.baseColorTexture.index;
            if (!used[i] || t < 0) continue;
            if (t >= int(model_.textures.size()))
                throw fail("materials[" + std::to_string(i) + "]: baseColorTexture refers to texture " + std::to_string(t) +
                           ", which does not exist");
            const auto [it, fresh] = by_texture.emplace(t, int(scene.textures.size()));
            if (fresh) scene.textures.push_back(texture(t, scene, by_image, budget, embedded, files));
            scene.materials[i].base_colour_texture = it->second;
        }
    }

    Error fail(const std::string& why) const { return Error(path_ + ": invalid glTF: " + why); }

  private:
    static constexpr std::size_t kMaxCameras = 4096; // more are skipped and counted

    // glTF texture t: its image (decoded, or copied from an earlier texture of the same image)
    // with its sampler's wrap modes and magnification filter (§5.26; the default sampler repeats).
    SurfaceTexture texture(int t, const Scene& scene, std::map<int, int>& by_image, detail::TextureBudget& budget,
                           const EmbeddedImages& embedded, const ReferencedFiles* files) const {
        const tinygltf::Texture& gt = model_.textures[std::size_t(t)];
        const std::string where = "textures[" + std::to_string(t) + "]";
        const int source = gt.source;
        if (source < 0 || source >= int(model_.images.size()))
            throw fail(where + ": source " + std::to_string(source) +
                       " is not an image of the file (glance reads PNG and JPEG sources, not those of extensions)");
        SurfaceTexture out;
        if (const auto it = by_image.find(source); it != by_image.end()) {
            out = scene.textures[std::size_t(it->second)];
            budget.charge_copy(out); // the copy holds texels too: one budget for all of them
        } else {
            by_image.emplace(source, int(scene.textures.size()));
            std::string name = "image " + std::to_string(source), what = path_ + ": image " + std::to_string(source);
            const std::vector<unsigned char> bytes = image_bytes(source, embedded, files, name, what);
            out = budget.decode(bytes, what, name);
        }
        if (gt.sampler >= 0) {
            if (gt.sampler >= int(model_.samplers.size()))
                throw fail(where + ": sampler " + std::to_string(gt.sampler) + " does not exist");
            const tinygltf::Sampler& s = model_.samplers[std::size_t(gt.sampler)];
            const std::string sw = "samplers[" + std::to_string(gt.sampler) + "]";
            out.wrap_s = wrap(s.wrapS, sw + ": wrapS");
            out.wrap_t = wrap(s.wrapT, sw + ": wrapT");
            if (s.magFilter != -1 && s.magFilter != 9728 && s.magFilter != 9729)
                throw fail(sw + ": magFilter " + std::to_string(s.magFilter) + " is not 9728 (NEAREST) or 9729 (LINEAR)");
            out.nearest = s.magFilter == 9728;
        } else {
            out.wrap_s = out.wrap_t = SurfaceTexture::Wrap::Repeat;
            out.nearest = false;
        }
        return out;
    }

    SurfaceTexture::Wrap wrap(int mode, const std::string& where) const {
        switch (mode) {
        case 33071: return SurfaceTexture::Wrap::ClampToEdge;
        case 33648: return SurfaceTexture::Wrap::MirroredRepeat;
        case 10497: return SurfaceTexture::Wrap::Repeat;
        default:
            throw fail(where + " " + std::to_string(mode) + " is not 33071 (CLAMP_TO_EDGE), 33648 (MIRRORED_REPEAT) or 10497 (REPEAT)");
        }
    }

    // The bytes of image i: a range of a buffer (checked), a file beside the model (through the
    // policy; the input limit is its only size limit, as glTF declares no image sizes), or the
    // bytes of its data: URI. name: the texture's name; what: the image in messages.
    std::vector<unsigned char> image_bytes(int i, const EmbeddedImages& embedded, const ReferencedFiles* files,
                                           std::string& name, std::string& what) const {
        const tinygltf::Image& im = model_.images[std::size_t(i)];
        const std::string where = "images[" + std::to_string(i) + "]";
        if (im.bufferView >= 0) {
            if (im.bufferView >= int(model_.bufferViews.size()))
                throw fail(where + ": bufferView " + std::to_string(im.bufferView) + " does not exist");
            const tinygltf::BufferView& bv = model_.bufferViews[std::size_t(im.bufferView)];
            if (bv.buffer < 0 || bv.buffer >= int(model_.buffers.size())) throw fail(where + ": its bufferView refers to a missing buffer");
            const std::vector<unsigned char>& data = model_.buffers[std::size_t(bv.buffer)].data;
            if (!checked::span_fits(bv.byteOffset, 1, 0, bv.byteLength, data.size()))
                throw fail(where + ": its bufferView lies outside its buffer");
            const auto first = data.begin() + std::ptrdiff_t(bv.byteOffset);
            return {first, first + std::ptrdiff_t(bv.byteLength)};
        }
        if (!im.uri.empty()) {
            if (is_data_uri(im.uri)) // tinygltf decodes the data: URIs of PNG, JPEG, BMP and GIF only
                throw fail(where + ": a data: URI of a media type other than image/png or image/jpeg");
            name = im.uri;
            what += " '" + printable(im.uri.substr(0, 200)) + "'";
            if (!files)
                throw Error(path_ + ": image '" + printable(im.uri.substr(0, 200)) +
                            "' is a file, and a model read from memory or standard input has no folder to read it from; embed it");
            return files->read(tinygltf_urldecode(im.uri), std::nullopt, "image " + std::to_string(i));
        }
        const auto it = embedded.find(i);
        if (it == embedded.end()) throw fail(where + " has no data");
        return it->second;
    }

    const std::string& path_;
    const tinygltf::Model& model_;
};

} // namespace

Scene load_gltf(const std::string& path, const ReadLimits& limits, const ImageLimits& textures) {
    const std::vector<unsigned char> bytes = read_user_file(path, limits);
    const std::filesystem::path p(path);
    const ReferencedFiles refs(&posix_file_system(), p.parent_path().string(), path, limits);
    GltfLimits gltf;
    gltf.textures = textures;
    Scene scene = parse_gltf(bytes, path, lower_extension(path) == ".glb", &refs, gltf);
    scene.files.insert(scene.files.begin(), path);
    return scene;
}

Scene parse_gltf(const std::vector<unsigned char>& bytes, const std::string& path, bool binary, const ReferencedFiles* files,
                 const GltfLimits& limits) {
    if (bytes.size() > std::size_t(UINT32_MAX)) throw Error(path + ": file larger than 4 GiB, refused");
    const std::string_view text = json_text(bytes, binary, path);
    const json root = json::parse(text.begin(), text.end(), nullptr, /*allow_exceptions=*/false);
    if (root.is_discarded()) throw Error(path + ": cannot parse glTF: invalid JSON");
    const Declared declared = JsonCheck(path).run(root);

    tinygltf::Model model;
    tinygltf::TinyGLTF loader;
    EmbeddedImages embedded;
    loader.SetImageLoader(keep_data_uri_image, &embedded);
    Fetch fetch;
    fetch.refs = files;
    fetch.model = path;
    fetch.declared = &declared;
    loader.SetFsCallbacks({fetch_exists, fetch_expand, fetch_read, fetch_write, &fetch});
    std::string err, warn;
    const auto size = static_cast<unsigned int>(bytes.size());
    const bool ok = binary ? loader.LoadBinaryFromMemory(&model, &err, &warn, bytes.data(), size, "")
                           : loader.LoadASCIIFromString(&model, &err, &warn, reinterpret_cast<const char*>(bytes.data()), size, "");
    if (fetch.error) throw *fetch.error;
    if (!ok) throw Error(path + ": cannot parse glTF" + (err.empty() ? "" : ": " + first_line(err)));

    Scene scene;
    const Reader reader(path, model);
    for (int i = 0; i < int(model.materials.size()); ++i) scene.materials.push_back(reader.material(i)); // indices kept
    std::vector<int> roots;
    if (!model.scenes.empty()) {
        const int s = model.defaultScene >= 0 && model.defaultScene < int(model.scenes.size()) ? model.defaultScene : 0;
        roots = model.scenes[s].nodes;
        reader.check_expansion(roots, limits.max_node_instances);
        for (const int n : roots) reader.add_node(n, glm::mat4(1.0f), scene, 0);
    } else {
        Expansion total;
        for (int m = 0; m < int(model.meshes.size()); ++m) {
            const Expansion e = reader.mesh_cost(m);
            total.triangles = saturating_add(total.triangles, e.triangles);
            total.vertices = saturating_add(total.vertices, e.vertices);
        }
        check_memory_for_counts(total.triangles, total.vertices, path);
        for (int m = 0; m < int(model.meshes.size()); ++m) reader.add_mesh(m, glm::mat4(1.0f), scene);
    }
    reader.add_textures(scene, embedded, files, limits.textures);
    if (files) scene.files = files->files_read();
    return scene;
}

} // namespace glance
