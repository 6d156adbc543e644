// glance/shaders/gl/render.glsl -- what the stages of the OpenGL backend (src/gl/passes.cpp,
// docs/GL.md) share: the CPU's pinhole camera per pixel, the nearest of a list of exact spheres,
// the shadow map lookup and the surface colour of src/render/integrator.cpp (shading_normals, then
// shade_samples with shade() of shading.glsl, or an output variable). Concatenated after
// version_330.glsl, constants.glsl, fresnel.glsl, envmap.glsl, shading.glsl and gl/constants.glsl
// (AOV_*, BACKGROUND_*, SPHERES_PER_DRAW), before render_mesh.frag,
// render_sphere.frag, render_background.frag or shadow_sphere.frag.

uniform ShadingInputs u_shading;   ///< glance::resolve_shading(look, env), field by field
uniform FresnelParams u_schlick;   ///< Aov::SchlickError: the material's Schlick ...
uniform FresnelParams u_exact;     ///< ... and exact reflectance
uniform sampler2D u_env;           ///< the lat-long map, Environment::image() (envmap.glsl)

// What every surface stage reads for one sample pass, uploaded once per pass: one std140 block,
// member for member src/gl/uniform_blocks.h's FrameBlock (whose static_asserts fix the offsets),
// tied to its binding point after linking. The plan's pinhole camera (glance/render/plan.h's
// PinholeCamera: origin, the frame u, v, w, tan(fov/2), width/height), the film size, this pass's
// sample offset in the pixel and the projection jittered by it; the shadow map's light box; the
// polarizer's angle (cos, sin) for GLANCE_POLARIZER.
layout(std140) uniform GlanceFrame {
    mat4 u_view_projection;         ///< world -> clip, jittered by u_jitter (depth unaffected)
    mat4 u_light_matrix;            ///< world -> the light's NDC (orthographic)
    vec3 u_camera_position;
    float u_tan_half;
    vec3 u_camera_u;
    float u_aspect;
    vec3 u_camera_v;
    float u_shadow_texel;           ///< one shadow-map texel's width in world units
    vec3 u_camera_w;
    float u_shadow_depth_scale;     ///< light NDC depth [0, 1] per world unit along the light
    vec2 u_film;
    vec2 u_jitter;
    vec2 u_polarizer;
};

// Choices the backend fixes at compile time, one program per combination (docs/GL.md), so
// that a driver running both sides of a branch under a mask (llvmpipe) pays only for what is
// drawn. GLANCE_AOV: AOV_SHADED, AOV_FRESNEL (F) or AOV_SCHLICK_ERROR (|Schlick - exact|).
// GLANCE_SHADOWS: 1 looks visibility up in the shadow map, 0 lights every point.
#ifndef GLANCE_AOV
#define GLANCE_AOV AOV_SHADED
#endif
#ifndef GLANCE_SHADOWS
#define GLANCE_SHADOWS 0
#endif
// GLANCE_POLARIZER: 1 shades through the polarizing filter at u_polarizer (cos, sin of its angle).
#ifndef GLANCE_POLARIZER
#define GLANCE_POLARIZER 0
#endif

// The shadow map: an orthographic depth map toward the light (docs/GL.md), its box in GlanceFrame.
uniform sampler2D u_shadow_map;    ///< depth in [0, 1], texelFetch only

// Up to SPHERES_PER_DRAW spheres per draw: centre and radius.
uniform vec4 u_spheres[SPHERES_PER_DRAW];
uniform int u_sphere_count;

/// The primary ray's direction through this fragment's pixel at this pass's sample: the CPU's
/// camera_rays (image row 0 is the top; GL's window row 0 the bottom).
vec3 camera_ray() {
    float px = floor(gl_FragCoord.x), py = u_film.y - 1.0 - floor(gl_FragCoord.y);
    float sx = (2.0 * (px + u_jitter.x) / u_film.x - 1.0) * u_tan_half * u_aspect;
    float sy = (1.0 - 2.0 * (py + u_jitter.y) / u_film.y) * u_tan_half;
    return normalize(sx * u_camera_u + sy * u_camera_v - u_camera_w);
}

/// The nearest hit t > 0 of the ray o + t d (d unit) on the spheres of u_spheres, or -1; the
/// hit sphere's index in k. The roots in the cancellation-free form (q = -b - sign(b) sqrt(disc),
/// t = c/q and q), the discriminant from the ray's closest approach.
float nearest_sphere(vec3 o, vec3 d, out int k) {
    float best = -1.0;
    k = -1;
    for (int i = 0; i < u_sphere_count; ++i) {
        vec3 f = o - u_spheres[i].xyz;
        float r = u_spheres[i].w;
        float b = dot(f, d);
        vec3 closest = f - b * d;
        float disc = r * r - dot(closest, closest);
        if (disc < 0.0) continue;
        float c = dot(f, f) - r * r;
        float q = -b - (b >= 0.0 ? 1.0 : -1.0) * sqrt(disc);
        float t0 = q != 0.0 ? c / q : 0.0, t1 = q;
        float lo = min(t0, t1), hi = max(t0, t1);
        float t = lo > 0.0 ? lo : hi;
        if (t > 0.0 && (best < 0.0 || t < best)) {
            best = t;
            k = i;
        }
    }
    return best;
}

/// The light's visibility at p with unit normal n (toward the viewer): 1 where n faces away
/// from the light (as the CPU, which casts no ray there) or the map does not cover p; else the
/// fraction of a 3 x 3 neighbourhood of texels that p, offset along n by a texel, is not
/// behind, with a slope-scaled bias.
float light_visibility(vec3 p, vec3 n) {
    if (GLANCE_SHADOWS == 0) return 1.0;
    float nl = dot(n, u_shading.light_direction);
    if (!(nl > 0.0)) return 1.0;
    vec3 q = p + n * u_shadow_texel;
    vec4 s = u_light_matrix * vec4(q, 1.0);
    vec3 ndc = s.xyz / s.w;
    if (any(greaterThan(abs(ndc.xy), vec2(1.0)))) return 1.0;
    float depth = 0.5 * ndc.z + 0.5;
    float tan_theta = min(sqrt(max(1.0 - nl * nl, 0.0)) / nl, 8.0);
    float bias = u_shadow_texel * (1.0 + 1.5 * tan_theta) * u_shadow_depth_scale;
    ivec2 size = textureSize(u_shadow_map, 0);
    vec2 texel = (0.5 * ndc.xy + 0.5) * vec2(size);
    ivec2 centre = clamp(ivec2(texel), ivec2(0), size - 1);
    float lit = 0.0;
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
            ivec2 at = clamp(centre + ivec2(dx, dy), ivec2(0), size - 1);
            lit += depth - bias <= texelFetch(u_shadow_map, at, 0).r ? 1.0 : 0.0;
        }
    return lit / 9.0;
}

// The file material of the pass (src/render/surface.h ResolvedSurface): what shade_inputs_at
// reads, and whether its base colour varies per pixel (a texture or vertex colours).
uniform int u_surface_varies, u_surface_gltf, u_keep_kd, u_keep_ks, u_keep_fresnel;
uniform float u_metallic;
uniform vec3 u_f0_dielectric;
uniform float u_alpha_cutoff;   ///< < 0: none (alphaMode BLEND or OPAQUE)
uniform int u_alpha_from_colour; ///< 1: the base colour's alpha is the opacity (glTF BLEND, MASK)
uniform float u_opacity;        ///< the material's opacity factor (d; baseColorFactor's alpha)
uniform int u_transparent;      ///< 1: colour premultiplied by opacity, as the CPU's shade_samples

/// A glTF metal's Fresnel, Schlick's form on a per-channel F0 (surface.cpp's schlick_on).
FresnelParams schlick_on(FresnelParams p, vec3 f0) {
    p.model = FRESNEL_MODEL_SCHLICK;
    p.surface.conductor = true;
    p.surface.f0 = clamp(f0, vec3(0.0), vec3(1.0));
    p.param = vec3(1.0);
    return p;
}

/// The shading inputs of this pixel's surface from the G-buffer's base colour: src/render/
/// surface.cpp's shade_inputs_at, line for line, where the material varies; else as uploaded.
ShadingInputs surface_inputs(ShadingInputs inputs, vec4 base, out float opacity) {
    opacity = u_alpha_from_colour == 1 && u_surface_varies == 1 ? base.a : u_opacity;
    if (u_alpha_cutoff >= 0.0) opacity = opacity >= u_alpha_cutoff ? 1.0 : 0.0;
    if (u_surface_varies == 0) return inputs;
    vec3 colour = clamp(base.rgb, vec3(0.0), vec3(1.0));
    if (u_keep_kd == 0) inputs.kd = u_surface_gltf == 1 ? colour * (1.0 - u_metallic) : colour;
    if (u_surface_gltf == 0) return inputs;
    vec3 f0 = mix(u_f0_dielectric, colour, u_metallic);
    if (u_keep_fresnel == 0 && u_metallic > 0.0) inputs.fresnel = schlick_on(inputs.fresnel, f0);
    if (u_keep_ks == 0) inputs.ks = min(f0 * ((inputs.shininess + 8.0) / 8.0), vec3(1.0));
    return inputs;
}

/// A sample that hit at p: normal the unnormalised normal there (interpolated, or p minus the
/// sphere's centre), dir the primary ray. RGB the colour or the output variable, A coverage 1.
vec4 surface_colour(ShadingInputs inputs, vec3 normal, vec3 dir, vec3 p) {
    float len = length(normal);
    vec3 n = len > 0.0 ? normal / len : -dir;
    if (dot(n, dir) > 0.0) n = -n;
    vec3 v = -dir;
    float c = view_cosine(n, v);
    if (GLANCE_AOV == AOV_FRESNEL) return vec4(reflectance(specialised(inputs.fresnel), c), 1.0);
    if (GLANCE_AOV == AOV_SCHLICK_ERROR) return vec4(abs(reflectance(u_schlick, c) - reflectance(u_exact, c)), 1.0);
    vec3 env_at_r = env_radiance(u_env, u_shading.map_cos, u_shading.map_sin, mirror_direction(n, v));
    if (GLANCE_POLARIZER == 1)
        return vec4(shade_polarized(inputs, n, v, env_at_r, light_visibility(p, n),
                                    polarizer_axis(u_camera_u, u_camera_v, v, u_polarizer.x, u_polarizer.y)), 1.0);
    return vec4(shade(inputs, n, v, env_at_r, light_visibility(p, n)), 1.0);
}
