// Internal to glance_gl: what GlRenderer::set_scene and set_environment upload, made aside
// and checked whole (allocation.h): the meshes, the file materials and their textures, the
// spheres, and the environment map's texture.
#pragma once

#include "glance/image/image.h"
#include "glance/scene/scene.h"
#include "gl/objects.h"

#include <memory>
#include <vector>

namespace glance::gl_detail {

/// What set_scene uploads, replaced whole: the meshes, and what their file materials need (the
/// materials, and the textures both as GL textures and, without their texels, for
/// resolve_surfaces).
struct SceneObjects {
    std::vector<std::unique_ptr<MeshBuffers>> meshes;
    Scene surfaces;
    std::vector<std::unique_ptr<Texture>> textures;
    std::vector<int> drawn_materials;       ///< Mesh::material + 1 of what is drawn, each once, ascending
    std::vector<char> material_has_colours; ///< by Mesh::material + 1: a mesh of it has vertex colours
    std::vector<Sphere> spheres;
    Bounds bounds;
};

/// The scene's GL objects. Everything is checked before any GL object is made, and the objects
/// are checked as they are made. Throws glance::Error for more than kMaxGlMaterials materials
/// drawn, a texture past max_texture texels, or an upload OpenGL refuses.
SceneObjects upload_scene(const Scene& scene, int max_texture);

/// The environment map as a texture on unit 0. Throws glance::Error for a map past max_texture
/// or one OpenGL cannot allocate.
std::unique_ptr<Texture> upload_map(const Image& map, int max_texture);

} // namespace glance::gl_detail
