// glance/shaders/example.frag -- a minimal fragment shader that shades a mesh as glance's CPU
// renderer does (src/render/integrator.cpp: shading_normals, then shade_samples with shade() of
// include/glance/render/shading.h), without shadows (light visibility 1). Concatenated after
// version_330.glsl (or version_300es.glsl), constants.glsl, fresnel.glsl, envmap.glsl and
// shading.glsl.
// Writes linear radiance: render into a float target and apply exposure and a tone map as
// glance's image module does, or let GL_FRAMEBUFFER_SRGB encode it (values above 1 clip).

uniform ShadingInputs u_shading; ///< glance::resolve_shading(look, env), field by field
uniform sampler2D u_env;         ///< the lat-long map, Environment::image() (envmap.glsl)
uniform vec3 u_camera_position;  ///< world space

in vec3 v_position;
in vec3 v_normal;

layout(location = 0) out vec4 frag_colour;

void main() {
    vec3 v = normalize(u_camera_position - v_position);
    // The interpolated normal turned toward the viewer (shading_normals; a degenerate one
    // becomes v, as the CPU's -dir).
    float len = length(v_normal);
    vec3 n = len > 0.0 ? v_normal / len : v;
    if (dot(n, v) < 0.0) n = -n;
    vec3 env_at_r = env_radiance(u_env, u_shading.map_cos, u_shading.map_sin, mirror_direction(n, v));
    frag_colour = vec4(shade(u_shading, n, v, env_at_r, 1.0), 1.0);
}
