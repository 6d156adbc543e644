// glance::GlRenderer (glance/gl.h, docs/GL.md): the OpenGL backend's passes in a context the
// caller owns. The shading inputs, the map, the camera frame and the meshes come from the CPU's
// code and data (resolve_shading, Environment::image, Scene); the shaders are those of shaders/,
// built in.
#include "glance/gl.h"

#include "glance/angles.h"
#include "glance/error.h"
#include "glance/surface.h"
#include "gl/context.h"
#include "gl/objects.h"

#include <epoxy/gl.h>
#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

namespace glance {

namespace {

using namespace gl_detail;

constexpr int kShadowMapSize = 2048;
constexpr int kSpheresPerDraw = 64; // u_spheres[64] in render.glsl

// ---- The camera and the light ----------------------------------------------------------------

// render.cpp's camera_frame: u, v, w in double from the validated camera, then float.
struct Frame {
    glm::vec3 origin, u, v, w;
    float tan_half, aspect;
};

Frame camera_frame(const Camera& cam, const Film& film) {
    const glm::dvec3 wd = glm::normalize(glm::dvec3(cam.position) - glm::dvec3(cam.look_at));
    const glm::dvec3 ud = glm::normalize(glm::cross(glm::dvec3(cam.up), wd));
    return {cam.position, glm::vec3(ud), glm::vec3(glm::cross(wd, ud)), glm::vec3(wd),
            std::tan(radians(0.5f * cam.fov_deg)), float(film.width) / float(film.height)};
}

// World → clip of the pinhole, with its near and far planes around the scene's bounding
// sphere, shifted in x and y so that the pixel centres the rasteriser samples see the points at
// offset jitter in each pixel (the depth is unchanged by the shift).
glm::mat4 view_projection(const Frame& f, const Bounds& b, int width, int height, glm::vec2 jitter) {
    const glm::dvec3 o(f.origin), c(b.center());
    const double r = std::max(double(b.radius()), 1e-6 * std::max(1.0, glm::length(c)));
    const double d = glm::length(c - o);
    const double far = d + 1.01 * r + 1e-6 * d;
    const double near = std::max(d - 1.01 * r, far * 1e-5);
    glm::dmat4 view(1.0); // rows u, v, w; columns in glm are [col][row]
    const glm::dvec3 u(f.u), v(f.v), w(f.w);
    for (int i = 0; i < 3; ++i) {
        view[i][0] = u[i];
        view[i][1] = v[i];
        view[i][2] = w[i];
    }
    view[3][0] = -glm::dot(u, o);
    view[3][1] = -glm::dot(v, o);
    view[3][2] = -glm::dot(w, o);
    glm::dmat4 proj(0.0);
    proj[0][0] = 1.0 / (double(f.tan_half) * double(f.aspect));
    proj[1][1] = 1.0 / double(f.tan_half);
    proj[2][2] = -(far + near) / (far - near);
    proj[3][2] = -2.0 * far * near / (far - near);
    proj[2][3] = -1.0;
    // NDC shift: the sample at (px + jx, py + jy), image row 0 at the top, lands on the centre.
    glm::dmat4 shift(1.0);
    shift[3][0] = 2.0 * (0.5 - double(jitter.x)) / width;
    shift[3][1] = 2.0 * (double(jitter.y) - 0.5) / height;
    return glm::mat4(shift * proj * view);
}

// The orthographic box toward the light around the scene's bounding sphere.
struct LightBox {
    glm::mat4 matrix;            ///< world → the light's NDC
    glm::vec3 origin, u, v;      ///< the face toward the light: centre and half extents
    float texel, depth_scale;
};

LightBox light_box(glm::vec3 light, const Bounds& b) {
    const glm::dvec3 l = glm::normalize(glm::dvec3(light));
    const glm::dvec3 helper = std::abs(l.y) < 0.9 ? glm::dvec3(0, 1, 0) : glm::dvec3(1, 0, 0);
    const glm::dvec3 u = glm::normalize(glm::cross(helper, l)), v = glm::cross(l, u);
    const glm::dvec3 c(b.center());
    const double r = 1.01 * std::max(double(b.radius()), 1e-6);
    glm::dmat4 m(1.0); // x = u·(p − c)/r, y = v·(p − c)/r, z = −l·(p − c)/r
    for (int i = 0; i < 3; ++i) {
        m[i][0] = u[i] / r;
        m[i][1] = v[i] / r;
        m[i][2] = -l[i] / r;
    }
    m[3][0] = -glm::dot(u, c) / r;
    m[3][1] = -glm::dot(v, c) / r;
    m[3][2] = glm::dot(l, c) / r;
    return {glm::mat4(m), glm::vec3(c + r * l), glm::vec3(r * u), glm::vec3(r * v), float(2.0 * r / kShadowMapSize),
            float(0.5 / r)};
}

// One stratified pattern for every pixel: the centre for 1, a jittered grid (fixed jitter from a
// hash) for a square count, otherwise n-rooks with a fixed permutation.
std::vector<glm::vec2> sample_offsets(int n) {
    if (n == 1) return {{0.5f, 0.5f}};
    const auto hash = [](std::uint32_t x) {
        const std::uint32_t state = x * 747796405u + 2891336453u;
        const std::uint32_t word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
        return (word >> 22u) ^ word;
    };
    const auto unit = [](std::uint32_t x) { return float(x >> 8) * (1.0f / 16777216.0f); };
    std::vector<glm::vec2> s(static_cast<std::size_t>(n));
    const int root = int(std::lround(std::sqrt(float(n))));
    std::vector<int> perm(static_cast<std::size_t>(n));
    for (int k = 0; k < n; ++k) perm[std::size_t(k)] = k;
    for (int k = n - 1; k > 0; --k) std::swap(perm[std::size_t(k)], perm[hash(0x51ed27u + std::uint32_t(k)) % std::uint32_t(k + 1)]);
    for (int k = 0; k < n; ++k) {
        const float jx = unit(hash(std::uint32_t(k) * 2u + 1u)), jy = unit(hash((std::uint32_t(k) * 2u + 2u) * 0x9e3779b9u));
        s[std::size_t(k)] = root * root == n ? glm::vec2((float(k % root) + jx) / float(root), (float(k / root) + jy) / float(root))
                                             : glm::vec2((float(k) + jx) / float(n), (float(perm[std::size_t(k)]) + jy) / float(n));
    }
    return s;
}

constexpr std::size_t kMaxGlMaterials = 256;

const std::vector<std::string_view> kSurfaceFiles = {"fresnel.glsl", "envmap.glsl", "shading.glsl", "render.glsl"};
std::vector<std::string_view> surface(std::string_view main) {
    std::vector<std::string_view> files = kSurfaceFiles;
    files.push_back(main);
    return files;
}

void draw_spheres(const Program& p, const std::vector<Sphere>& spheres, GLuint empty_vao) {
    glBindVertexArray(empty_vao);
    for (std::size_t first = 0; first < spheres.size(); first += kSpheresPerDraw) {
        const std::size_t n = std::min<std::size_t>(kSpheresPerDraw, spheres.size() - first);
        std::vector<glm::vec4> data(n);
        for (std::size_t i = 0; i < n; ++i) data[i] = glm::vec4(spheres[first + i].center, spheres[first + i].radius);
        glUniform4fv(p.at("u_spheres[0]"), GLsizei(n), &data[0][0]);
        p.set("u_sphere_count", int(n));
        glDrawArrays(GL_TRIANGLES, 0, 3);
    }
}


// The filter's own choice (render.glsl), shared by the shading and the background programs.
std::string polarizer_define(const Look& look) {
    return "\n#define GLANCE_POLARIZER " + std::to_string(look.polarizer_deg && look.aov == Aov::Shaded ? 1 : 0) + "\n";
}

// The compile-time choices of a pass (docs/GL.md): the blend's model and surface kind
// (fresnel.glsl's specialised()), the output variable and shadows (render.glsl).
std::string surface_defines(const ShadingInputs& shading, const Look& look) {
    const FresnelParams& f = shading.fresnel;
    const int aov = look.aov == Aov::Fresnel ? 1 : look.aov == Aov::SchlickError ? 2 : 0;
    return "#define GLANCE_FRESNEL_MODEL " + std::to_string(int(f.model)) + "\n#define GLANCE_FRESNEL_CONDUCTOR " +
           std::to_string(f.surface.conductor ? 1 : 0) + "\n#define GLANCE_FRESNEL_F0_GIVEN " +
           std::to_string(f.surface.f0_given ? 1 : 0) + "\n#define GLANCE_AOV " + std::to_string(aov) +
           "\n#define GLANCE_SHADOWS " + std::to_string(look.shadows ? 1 : 0) + polarizer_define(look);
}

// ---- Allocations that succeed whole or leave what is in use -----------------------------------

constexpr std::uint64_t kMiB = std::uint64_t(1) << 20;

std::string mib(std::uint64_t bytes) { return std::to_string((bytes + kMiB - 1) / kMiB); }

std::string hex(GLenum code) {
    char text[16];
    std::snprintf(text, sizeof text, "0x%04x", unsigned(code));
    return text;
}

// GL errors recorded before a call are the caller's, not this renderer's: cleared, so that the
// checks after each allocation see only what the allocation caused.
void clear_errors() {
    for (int i = 0; i < 16 && glGetError() != GL_NO_ERROR; ++i) {
    }
}

// An allocation OpenGL refused. What was asked is checked against the limits first, so what is
// left to lack is memory (GL_OUT_OF_MEMORY); another error is named by its code.
void check_allocation(const std::string& what, std::uint64_t bytes) {
    if (const GLenum e = glGetError(); e != GL_NO_ERROR)
        throw Error("OpenGL: " + what + " (about " + mib(bytes) + " MiB) could not be allocated: " +
                    (e == GL_OUT_OF_MEMORY ? std::string("not enough memory") : "OpenGL error " + hex(e)));
}

// The film's targets: the G-buffer (normal and hit flag, position, base colour, depth) the
// surfaces are drawn into, and the sum the shading passes write (pass 0) or add to (later
// passes), which shares the G-buffer's depth for their depth tests.
struct Targets {
    Texture normal, position, base, depth, sum;
    Framebuffer gbuffer, sum_fbo;
    int width = 0, height = 0;
};

constexpr std::uint64_t kTargetBytesPerPixel = 3 * 16 + 4 + 16; // three RGBA32F, DEPTH32F, the RGBA32F sum

// Made aside, every definition checked, so that a size OpenGL cannot back leaves the targets in
// use (and the sum they hold) as they were. RGBA32F and DEPTH32F attachments of one size are
// renderable in every OpenGL 3.3, so a framebuffer that is still incomplete is one the driver
// could not back either.
std::unique_ptr<Targets> make_targets(int w, int h) {
    const std::string what = "the render targets for " + std::to_string(w) + "x" + std::to_string(h);
    const std::uint64_t bytes = std::uint64_t(w) * std::uint64_t(h) * kTargetBytesPerPixel;
    clear_errors();
    auto t = std::make_unique<Targets>();
    glActiveTexture(GL_TEXTURE2);
    const struct {
        GLuint id;
        GLenum internal, format;
    } layers[] = {{t->normal.id, GL_RGBA32F, GL_RGBA},
                  {t->position.id, GL_RGBA32F, GL_RGBA},
                  {t->base.id, GL_RGBA32F, GL_RGBA},
                  {t->depth.id, GL_DEPTH_COMPONENT32F, GL_DEPTH_COMPONENT},
                  {t->sum.id, GL_RGBA32F, GL_RGBA}};
    for (const auto& l : layers) {
        define_texture(l.id, w, h, l.internal, l.format, GL_FLOAT, nullptr);
        check_allocation(what, bytes); // at the first the driver refuses
    }
    const auto check_complete = [&](const char* name) {
        const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        check_allocation(what, bytes);
        if (status != GL_FRAMEBUFFER_COMPLETE)
            throw Error("OpenGL: " + what + " (about " + mib(bytes) +
                        " MiB) could not be allocated: not enough memory (the " + name +
                        " framebuffer is incomplete, " + hex(status) + ")");
    };
    glBindFramebuffer(GL_FRAMEBUFFER, t->gbuffer.id);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, t->normal.id, 0);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_TEXTURE_2D, t->position.id, 0);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT2, GL_TEXTURE_2D, t->base.id, 0);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, t->depth.id, 0);
    const GLenum all[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2};
    glDrawBuffers(3, all);
    check_complete("G-buffer");
    glBindFramebuffer(GL_FRAMEBUFFER, t->sum_fbo.id);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, t->sum.id, 0);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, t->depth.id, 0);
    glDrawBuffer(GL_COLOR_ATTACHMENT0);
    check_complete("RGBA32F sum");
    t->width = w;
    t->height = h;
    return t;
}

// The shadow map (2048² DEPTH32F) and its framebuffer: made aside when shadows are first drawn.
struct ShadowTarget {
    Texture map;
    Framebuffer fbo;
};

std::unique_ptr<ShadowTarget> make_shadow_target() {
    const std::string what = "the shadow map";
    const std::uint64_t bytes = std::uint64_t(kShadowMapSize) * kShadowMapSize * 4;
    clear_errors();
    auto t = std::make_unique<ShadowTarget>();
    glActiveTexture(GL_TEXTURE1);
    define_texture(t->map.id, kShadowMapSize, kShadowMapSize, GL_DEPTH_COMPONENT32F, GL_DEPTH_COMPONENT, GL_FLOAT,
                   nullptr);
    check_allocation(what, bytes);
    glBindFramebuffer(GL_FRAMEBUFFER, t->fbo.id);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, t->map.id, 0);
    glDrawBuffer(GL_NONE);
    glReadBuffer(GL_NONE);
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    check_allocation(what, bytes);
    if (status != GL_FRAMEBUFFER_COMPLETE)
        throw Error("OpenGL: " + what + " (about " + mib(bytes) +
                    " MiB) could not be allocated: not enough memory (its framebuffer is incomplete, " + hex(status) +
                    ")");
    return t;
}

// What set_scene uploads, replaced whole: the meshes, and what their file materials need (the
// materials, and the textures both as GL textures and, without their texels, for
// resolve_surfaces).
struct SceneObjects {
    std::vector<std::unique_ptr<MeshBuffers>> meshes;
    Scene surfaces;
    std::vector<std::unique_ptr<Texture>> textures;
    std::vector<int> drawn_materials;       ///< Mesh::material + 1 of what is drawn, each once, ascending
    std::vector<char> material_has_colours; ///< by Mesh::material + 1: a mesh of it has vertex colours
    std::vector<Sphere> spheres;
    Bounds bounds;
};

bool uploadable(const SurfaceTexture& t) {
    return t.width > 0 && t.height > 0 && t.texels.size() == std::size_t(t.width) * std::size_t(t.height);
}

} // namespace

struct GlRenderer::Impl {
    // The programs. The G-buffer's (meshes, spheres) and the presentation need no compile-time
    // choice; the shading and the background have one program per combination of them
    // (surface_defines), compiled when first drawn; the shadow map's on demand.
    Program mesh{{"render_mesh.vert"}, {"render_mesh.frag"}};
    Program sphere{{"render_fullscreen.vert"}, surface("render_sphere.frag")};
    std::map<std::string, std::unique_ptr<Program>> shades_by_defines, backgrounds_by_defines;
    Program present{{"render_fullscreen.vert"}, {"tonemap.glsl", "present.frag"}};
    std::unique_ptr<Program> shadow_mesh, shadow_sphere;
    VertexArray empty_vao;

    // Each change below is made aside and swapped in only when every part of it succeeded
    // (docs/GL.md, "Failures"): the scene, the map's texture, the targets, the shadow map.
    SceneObjects scene;
    const Environment* env = nullptr;
    std::unique_ptr<Texture> env_texture;
    int max_texture = 0, max_film = 0;

    // The shadow map, valid for one light direction and scene; until shadows are first drawn, a
    // 1 × 1 depth texture stands in for it on its unit (the shaders without shadows never read it).
    Texture shadow_placeholder;
    std::unique_ptr<ShadowTarget> shadow;
    bool shadow_valid = false;
    glm::vec3 shadow_light{0.0f};

    // The targets (none before the first pass) and what their sum holds.
    std::unique_ptr<Targets> targets;
    int passes = 0;
    bool transparent = false;

    // A compiled variant; one that fails to compile leaves the cache as it was.
    const Program& variant(std::map<std::string, std::unique_ptr<Program>>& cache, std::string_view vertex,
                           std::string_view fragment, const std::string& defines) {
        if (const auto it = cache.find(defines); it != cache.end()) return *it->second;
        auto p = std::make_unique<Program>(std::vector<std::string_view>{vertex}, surface(fragment), defines);
        return *cache.emplace(defines, std::move(p)).first->second;
    }

    Impl() {
        GLint max_renderbuffer = 0, max_viewport[2] = {0, 0};
        glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_texture);
        glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_renderbuffer);
        glGetIntegerv(GL_MAX_VIEWPORT_DIMS, max_viewport);
        max_film = std::min({max_texture, max_renderbuffer, max_viewport[0], max_viewport[1]});
        glActiveTexture(GL_TEXTURE1);
        define_texture(shadow_placeholder.id, 1, 1, GL_DEPTH_COMPONENT32F, GL_DEPTH_COMPONENT, GL_FLOAT, nullptr);
    }

    // Draws into the shadow target, which exists (render_pass made it before anything was drawn).
    void render_shadow_map(const LightBox& light, const ShadingInputs& shading) {
        glBindFramebuffer(GL_FRAMEBUFFER, shadow->fbo.id);
        glViewport(0, 0, kShadowMapSize, kShadowMapSize);
        glDisable(GL_BLEND);
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_LESS);
        glDepthMask(GL_TRUE);
        glClearDepth(1.0);
        glClear(GL_DEPTH_BUFFER_BIT);
        shadow_mesh->use();
        shadow_mesh->set("u_view_projection", light.matrix);
        for (const auto& m : scene.meshes) m->draw();
        shadow_sphere->use();
        shadow_sphere->set("u_shading", shading);
        shadow_sphere->set("u_light_matrix", light.matrix);
        shadow_sphere->set("u_light_origin", light.origin);
        shadow_sphere->set("u_light_u", light.u);
        shadow_sphere->set("u_light_v", light.v);
        shadow_sphere->set("u_map_size", glm::vec2(float(kShadowMapSize)));
        draw_spheres(*shadow_sphere, scene.spheres, empty_vao.id);
        shadow_valid = true;
        shadow_light = shading.light_direction;
    }
};

GlRenderer::GlRenderer(const Scene& scene, const Environment& env) : impl_(std::make_unique<Impl>()) {
    set_scene(scene);
    set_environment(env);
}

GlRenderer::~GlRenderer() = default;

void GlRenderer::set_scene(const Scene& scene) {
    Impl& r = *impl_;
    // Everything is checked before any GL object is made, the objects are made aside and
    // checked, and only then swapped in: a refused scene leaves the scene drawn and the sum as
    // they were.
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
        throw Error("OpenGL: the model draws " + std::to_string(next.drawn_materials.size()) +
                    " materials, more than the " + std::to_string(kMaxGlMaterials) +
                    " the OpenGL backend shades (one pass each); use --backend cpu");
    for (const SurfaceTexture& t : scene.textures) {
        if (!uploadable(t)) continue;
        if (t.width > r.max_texture || t.height > r.max_texture)
            throw Error("OpenGL: texture '" + printable(t.name) + "' (" + std::to_string(t.width) + "x" +
                        std::to_string(t.height) + ") is larger than this OpenGL's " + std::to_string(r.max_texture) +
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

    r.scene = std::move(next); // the commit: nothing below can fail
    r.shadow_valid = false;
    r.passes = 0;
}

void GlRenderer::set_environment(const Environment& env, bool upload_map) {
    Impl& r = *impl_;
    if (upload_map || !r.env_texture) {
        // The new map's texture is made aside: a refused map leaves the one drawn as it was.
        const Image& map = env.image();
        if (map.width > r.max_texture || map.height > r.max_texture)
            throw Error("OpenGL: the environment map is " + std::to_string(map.width) + "x" + std::to_string(map.height) +
                        ", past this OpenGL's texture limit of " + std::to_string(r.max_texture));
        clear_errors();
        auto texture = std::make_unique<Texture>();
        glActiveTexture(GL_TEXTURE0);
        define_texture(texture->id, map.width, map.height, map.channels == 4 ? GL_RGBA32F : GL_RGB32F,
                       map.channels == 4 ? GL_RGBA : GL_RGB, GL_FLOAT, map.pixels.data());
        check_allocation("the environment map's texture (" + std::to_string(map.width) + "x" +
                             std::to_string(map.height) + ")",
                         map.pixels.size() * sizeof(float));
        r.env_texture = std::move(texture);
    }
    r.env = &env;
    r.passes = 0;
}

void GlRenderer::render_pass(const ValidSettings& valid, int k) {
    Impl& r = *impl_;
    const RenderSettings& s = valid.get();
    const Film& film = s.film;
    // Everything that can fail comes first: the checks, the shading inputs, the programs, the
    // targets and the shadow map (made aside). Until the commit below, the renderer, its sum and
    // what present() shows are as they were.
    if (k < 0 || k >= film.spp) throw Error("spp", "pass " + std::to_string(k) + " is not one of the film's samples");
    if (k != 0 && k != r.passes) throw Error("spp", "passes are added in order, from pass 0");
    const bool resize = !r.targets || r.targets->width != film.width || r.targets->height != film.height;
    if (resize && k != 0) throw Error("spp", "a new film size starts at pass 0");
    if (film.width > r.max_film || film.height > r.max_film)
        throw Error("size", "wider or taller than this OpenGL's " + std::to_string(r.max_film) + " pixels");
    check_camera_placement(s.camera, r.scene.bounds);
    const ShadingInputs shading = resolve_shading(s.look, *r.env);
    const Interface surface_interface = interface_of(s.look.material);
    const FresnelParams schlick = resolve_fresnel({FresnelModel::Schlick}, surface_interface);
    const FresnelParams exact = resolve_fresnel({FresnelModel::Exact}, surface_interface);
    const std::vector<ResolvedSurface> surfaces = resolve_surfaces(r.scene.surfaces, s.look, shading);
    const Frame cam = camera_frame(s.camera, film);
    const bool transparent = film.background.kind == Background::Kind::Transparent;
    const LightBox light = light_box(shading.light_direction, r.scene.bounds);

    const int background = s.look.aov != Aov::Shaded || transparent           ? 2
                           : film.background.kind == Background::Kind::Colour ? 1
                                                                              : 0;
    const Program& background_program =
        r.variant(r.backgrounds_by_defines, "render_fullscreen.vert", "render_background.frag",
                  "#define GLANCE_BACKGROUND " + std::to_string(background) + polarizer_define(s.look));
    // One full-screen pass per material drawn (0: the look's), each shading only its own pixels,
    // with its resolved inputs and its own compile-time Fresnel form.
    std::vector<const Program*> shade_programs;
    for (const int id : r.scene.drawn_materials) {
        const ShadingInputs& inputs = id > 0 ? surfaces[std::size_t(id - 1)].shading : shading;
        shade_programs.push_back(&r.variant(r.shades_by_defines, "render_fullscreen.vert", "render_shade.frag",
                                            surface_defines(inputs, s.look)));
    }
    const bool draw_shadow_map =
        s.look.shadows && k == 0 && !(r.shadow_valid && r.shadow_light == shading.light_direction);
    std::unique_ptr<Program> shadow_mesh, shadow_sphere;
    std::unique_ptr<ShadowTarget> shadow;
    if (s.look.shadows && !r.shadow_mesh) {
        shadow_mesh = std::make_unique<Program>(std::vector<std::string_view>{"render_mesh.vert"},
                                                std::vector<std::string_view>{"shadow_depth.frag"});
        shadow_sphere = std::make_unique<Program>(std::vector<std::string_view>{"render_fullscreen.vert"},
                                                  surface("shadow_sphere.frag"));
    }
    if (s.look.shadows && !r.shadow) shadow = make_shadow_target();
    std::unique_ptr<Targets> targets = resize ? make_targets(film.width, film.height) : nullptr;

    // The commit: from here on nothing depends on the input. A GL error while drawing (only a
    // driver's failure: every allocation was checked above) leaves the sum empty.
    if (shadow_mesh) {
        r.shadow_mesh = std::move(shadow_mesh);
        r.shadow_sphere = std::move(shadow_sphere);
    }
    if (shadow) r.shadow = std::move(shadow);
    if (targets) {
        r.targets = std::move(targets);
        r.passes = 0;
    }
    r.transparent = transparent;
    clear_errors();
    if (draw_shadow_map) r.render_shadow_map(light, shading);
    const Targets& t = *r.targets;

    glActiveTexture(GL_TEXTURE3);
    glBindTexture(GL_TEXTURE_2D, t.position.id);
    glActiveTexture(GL_TEXTURE2);
    glBindTexture(GL_TEXTURE_2D, t.normal.id);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, r.shadow ? r.shadow->map.id : r.shadow_placeholder.id);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, r.env_texture->id);
    glViewport(0, 0, film.width, film.height);

    const glm::vec2 jitter = sample_offsets(film.spp)[std::size_t(k)];
    const glm::mat4 vp = view_projection(cam, r.scene.bounds, film.width, film.height, jitter);
    const auto set_common = [&](const Program& p) {
        p.use();
        p.set("u_shading", shading);
        p.set("u_schlick", schlick);
        p.set("u_exact", exact);
        p.set("u_env", 0);
        p.set("u_camera_position", cam.origin);
        p.set("u_camera_u", cam.u);
        p.set("u_camera_v", cam.v);
        p.set("u_camera_w", cam.w);
        p.set("u_tan_half", cam.tan_half);
        p.set("u_aspect", cam.aspect);
        p.set("u_film", glm::vec2(float(film.width), float(film.height)));
        p.set("u_jitter", jitter);
        p.set("u_view_projection", vp);
        p.set("u_shadow_map", 1);
        p.set("u_light_matrix", light.matrix);
        p.set("u_shadow_texel", light.texel);
        p.set("u_shadow_depth_scale", light.depth_scale);
        const double a = double(s.look.polarizer_deg.value_or(0.0f)) * std::numbers::pi / 180.0;
        p.set("u_polarizer", glm::vec2(float(std::cos(a)), float(std::sin(a))));
    };

    // 1. The G-buffer: surfaces nearest first by depth, each writing its normal (and the hit
    //    flag) and position. Only the flag and the depth need clearing.
    glBindFramebuffer(GL_FRAMEBUFFER, t.gbuffer.id);
    glDisable(GL_BLEND);
    glEnable(GL_DEPTH_TEST);
    glDepthMask(GL_TRUE);
    glDepthFunc(GL_LESS);
    const GLfloat none[4] = {0.0f, 0.0f, 0.0f, 0.0f};
    glClearBufferfv(GL_COLOR, 0, none);
    glClearDepth(1.0);
    glClear(GL_DEPTH_BUFFER_BIT);
    const SceneObjects& sc = r.scene;
    if (!sc.meshes.empty()) {
        r.mesh.use();
        r.mesh.set("u_view_projection", vp);
        r.mesh.set("u_base_texture", 4);
        for (const auto& m : sc.meshes) {
            const int material =
                m->material() >= 0 && std::size_t(m->material()) < sc.surfaces.materials.size() ? m->material() : -1;
            const SurfaceMaterial* file = material >= 0 ? &sc.surfaces.materials[std::size_t(material)] : nullptr;
            const int texture = file ? file->base_colour_texture : -1;
            const bool textured = texture >= 0 && std::size_t(texture) < sc.textures.size();
            r.mesh.set("u_material", float(material + 1));
            r.mesh.set("u_base_factor", file ? glm::vec4(file->base_colour, file->opacity) : glm::vec4(1.0f));
            r.mesh.set("u_textured", textured ? 1 : 0);
            if (textured) {
                glActiveTexture(GL_TEXTURE4);
                glBindTexture(GL_TEXTURE_2D, sc.textures[std::size_t(texture)]->id);
                glActiveTexture(GL_TEXTURE0);
            }
            m->draw();
        }
    }
    if (!sc.spheres.empty()) {
        set_common(r.sphere);
        draw_spheres(r.sphere, sc.spheres, r.empty_vao.id);
    }
    // 2. Shading, written into the sum (pass 0) or added to it: the surfaces where the depth is
    //    nearer than the far plane, then the background where it is not. The depth test leaves
    //    out whole blocks of pixels before any shading, which a branch in one pass would not:
    //    llvmpipe runs both sides of a branch.
    glBindFramebuffer(GL_FRAMEBUFFER, t.sum_fbo.id);
    glDepthMask(GL_FALSE);
    if (k > 0) {
        glEnable(GL_BLEND);
        glBlendEquation(GL_FUNC_ADD);
        glBlendFunc(GL_ONE, GL_ONE);
    }
    glBindVertexArray(r.empty_vao.id);
    glActiveTexture(GL_TEXTURE5);
    glBindTexture(GL_TEXTURE_2D, t.base.id);
    glActiveTexture(GL_TEXTURE0);
    glDepthFunc(GL_GREATER);
    for (std::size_t i = 0; i < sc.drawn_materials.size(); ++i) {
        const int id = sc.drawn_materials[i];
        const ResolvedSurface* file = id > 0 ? &surfaces[std::size_t(id - 1)] : nullptr;
        const Program& pass = *shade_programs[i];
        set_common(pass);
        pass.set("u_shading", file ? file->shading : shading);
        pass.set("u_gbuffer_normal", 2);
        pass.set("u_gbuffer_position", 3);
        pass.set("u_gbuffer_base", 5);
        pass.set("u_material", float(id));
        pass.set("u_transparent", transparent ? 1 : 0);
        const bool colours = sc.material_has_colours[std::size_t(id)] != 0;
        pass.set("u_surface_varies", file && file->varies(colours) ? 1 : 0);
        pass.set("u_surface_gltf", file && file->gltf ? 1 : 0);
        pass.set("u_keep_kd", file && file->keep_kd ? 1 : 0);
        pass.set("u_keep_ks", file && file->keep_ks ? 1 : 0);
        pass.set("u_keep_fresnel", file && file->keep_fresnel ? 1 : 0);
        pass.set("u_metallic", file ? file->metallic : 0.0f);
        pass.set("u_f0_dielectric", file ? file->f0_dielectric : glm::vec3(0.04f));
        pass.set("u_alpha_cutoff", file && file->alpha_cutoff ? *file->alpha_cutoff : -1.0f);
        pass.set("u_alpha_from_colour", file && file->alpha_from_colour ? 1 : 0);
        pass.set("u_opacity", file ? file->base_factor.w : 1.0f);
        glDrawArrays(GL_TRIANGLES, 0, 3);
    }
    set_common(background_program);
    background_program.set("u_background_colour", film.background.colour);
    glDepthFunc(GL_LEQUAL);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glDisable(GL_BLEND);
    glDepthMask(GL_TRUE);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    if (const GLenum e = glGetError(); e != GL_NO_ERROR) {
        r.passes = 0;
        r.shadow_valid = false;
        throw Error("OpenGL: error " + hex(e) + (e == GL_OUT_OF_MEMORY ? " (not enough memory)" : "") +
                    " during the render; the sum is discarded");
    }
    r.passes = k + 1;
}

int GlRenderer::passes() const { return impl_->passes; }

Image GlRenderer::resolve() const {
    const Impl& r = *impl_;
    if (r.passes == 0) throw Error("OpenGL: nothing rendered yet");
    const int width = r.targets->width, height = r.targets->height;
    std::vector<float> sum(std::size_t(width) * std::size_t(height) * 4);
    glBindFramebuffer(GL_FRAMEBUFFER, r.targets->sum_fbo.id);
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_FLOAT, sum.data());
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    check_no_error("reading the render back");

    // The CPU's resolve: the mean, or with a transparent background the mean over the samples
    // that hit and alpha = coverage. GL's row 0 is the bottom: flipped.
    Image img(width, height, r.transparent ? 4 : 3);
    const float n = float(r.passes);
    for (int py = 0; py < height; ++py)
        for (int px = 0; px < width; ++px) {
            const float* in = &sum[(std::size_t(height - 1 - py) * std::size_t(width) + std::size_t(px)) * 4];
            float* out = img.at(px, py);
            const float coverage = in[3];
            const float inv = 1.0f / (r.transparent && coverage > 0.0f ? coverage : n);
            out[0] = in[0] * inv;
            out[1] = in[1] * inv;
            out[2] = in[2] * inv;
            if (r.transparent) out[3] = coverage / n;
        }
    return img;
}

void GlRenderer::present(const WriteOptions& options, int x, int y, int w, int h) const {
    const Impl& r = *impl_;
    if (r.passes == 0 || w <= 0 || h <= 0) return;
    glViewport(x, y, w, h);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glDisable(GL_SCISSOR_TEST);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, r.targets->sum.id);
    r.present.use();
    r.present.set("u_sum", 0);
    r.present.set("u_film", glm::vec2(float(r.targets->width), float(r.targets->height)));
    r.present.set("u_viewport", glm::vec4(float(x), float(y), float(w), float(h)));
    r.present.set("u_passes", float(r.passes));
    r.present.set("u_transparent", r.transparent ? 1 : 0);
    r.present.set("u_scale", std::exp2(options.exposure));
    r.present.set("u_tone_map", int(options.tone_map));
    glBindVertexArray(r.empty_vao.id);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
}

std::string GlRenderer::renderer_name() const { return gl_detail::renderer_name(); }

} // namespace glance
