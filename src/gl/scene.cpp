// The uploads of scene.h.
#include "gl/scene.h"

#include "glance/core/error.h"
#include "glance/render/surface.h"
#include "gl/allocation.h"
#include "gl/limits.h"

#include <algorithm>
#include <cstdint>
#include <string>

namespace glance::gl_detail {

namespace {

bool uploadable(const SurfaceTexture& t) {
    return t.width > 0 && t.height > 0 && t.texels.size() == std::size_t(t.width) * std::size_t(t.height);
}

} // namespace

SceneObjects upload_scene(const Scene& scene, int max_texture) {
    SceneObjects next;
    const auto file_material = [&scene](const Mesh& m) {
        return m.material >= 0 && std::size_t(m.material) < scene.materials.size();
    };
    const auto drawn = [&next](int id) {
        if (std::find(next.drawn_materials.begin(), next.drawn_materials.end(), id) == next.drawn_materials.end())
            next.drawn_materials.push_back(id);
    };
    std::uint64_t bytes = 0;
    for (const Mesh& m : scene.meshes)
        if (!m.indices.empty()) {
            drawn(file_material(m) ? m.material + 1 : 0);
            bytes += m.positions.size() * sizeof(glm::vec3) + m.normals.size() * sizeof(glm::vec3) +
                     m.uvs.size() * sizeof(glm::vec2) + m.colours.size() * sizeof(glm::vec4) +
                     m.indices.size() * sizeof(std::uint32_t);
        }
    if (!scene.spheres.empty()) drawn(0);
    std::sort(next.drawn_materials.begin(), next.drawn_materials.end());
    // One shading pass per material drawn: a bound, so a file of 65536 materials is refused at
    // once instead of taking hours per frame.
    if (next.drawn_materials.size() > kMaxGlMaterials)
        throw Error("backend", "the model draws " + std::to_string(next.drawn_materials.size()) + " materials, more than the " +
                                   std::to_string(kMaxGlMaterials) +
                                   " the OpenGL backend shades (one pass each); the cpu backend has no such limit");
    for (const SurfaceTexture& t : scene.textures) {
        if (!uploadable(t)) continue;
        if (t.width > max_texture || t.height > max_texture)
            throw Error("OpenGL: texture '" + printable(t.name) + "' (" + std::to_string(t.width) + "x" +
                        std::to_string(t.height) + ") is larger than this OpenGL's " + std::to_string(max_texture) +
                        " texels");
        bytes += t.texels.size() * sizeof(glm::vec4);
    }

    const std::string what = "the model's meshes and textures";
    clear_errors();
    for (const Mesh& m : scene.meshes)
        if (!m.indices.empty()) {
            next.meshes.push_back(std::make_unique<MeshBuffers>(m));
            check_allocation(what, bytes);
        }
    next.material_has_colours.assign(scene.materials.size() + 1, 0);
    for (const Mesh& m : scene.meshes)
        if (file_material(m) && m.colours.size() == m.positions.size())
            next.material_has_colours[std::size_t(m.material) + 1] = 1;
    // The file's materials and textures: texels to GL (linear RGBA, the sampler's modes, no
    // mipmaps, as the CPU samples), the rest kept for resolve_surfaces.
    next.surfaces.materials = scene.materials;
    glActiveTexture(GL_TEXTURE4);
    for (const SurfaceTexture& t : scene.textures) {
        SurfaceTexture meta = t;
        meta.texels.clear();
        next.surfaces.textures.push_back(meta);
        auto& gl_texture = next.textures.emplace_back(std::make_unique<Texture>());
        if (!uploadable(t)) continue;
        define_texture(gl_texture->id, t.width, t.height, GL_RGBA32F, GL_RGBA, GL_FLOAT, t.texels.data());
        const auto wrap = [](SurfaceTexture::Wrap w) {
            return GLint(w == SurfaceTexture::Wrap::ClampToEdge ? GL_CLAMP_TO_EDGE : w == SurfaceTexture::Wrap::MirroredRepeat ? GL_MIRRORED_REPEAT : GL_REPEAT);
        };
        const GLint filter = t.nearest ? GL_NEAREST : GL_LINEAR;
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrap(t.wrap_s));
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrap(t.wrap_t));
        check_allocation(what, bytes);
    }
    glActiveTexture(GL_TEXTURE0);
    next.spheres = scene.spheres;
    next.bounds = scene.bounds();
    return next;
}

std::unique_ptr<Texture> upload_map(const Image& map, int max_texture) {
    if (map.width > max_texture || map.height > max_texture)
        throw Error("OpenGL: the environment map is " + std::to_string(map.width) + "x" + std::to_string(map.height) +
                    ", past this OpenGL's texture limit of " + std::to_string(max_texture));
    clear_errors();
    auto texture = std::make_unique<Texture>();
    glActiveTexture(GL_TEXTURE0);
    define_texture(texture->id, map.width, map.height, map.channels == 4 ? GL_RGBA32F : GL_RGB32F,
                   map.channels == 4 ? GL_RGBA : GL_RGB, GL_FLOAT, map.pixels.data());
    check_allocation("the environment map's texture (" + std::to_string(map.width) + "x" +
                         std::to_string(map.height) + ")",
                     map.pixels.size() * sizeof(float));
    return texture;
}

} // namespace glance::gl_detail
