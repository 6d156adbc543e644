// glance/shaders/gl/shadow_sphere.frag -- the exact spheres into the shadow map: per texel, the
// light's parallel ray (toward -light direction, from the plane u_light_origin + x u + y v)
// against u_spheres (render.glsl), its depth along the light. Concatenated after the
// surface files (docs/GL.md: version_330.glsl ... gl/render.glsl).

uniform vec3 u_light_origin;    ///< the box's centre on its face toward the light
uniform vec3 u_light_u, u_light_v; ///< the box's half extents across the light, world units
uniform vec2 u_map_size;

void main() {
    vec2 ndc = 2.0 * gl_FragCoord.xy / u_map_size - 1.0;
    vec3 o = u_light_origin + ndc.x * u_light_u + ndc.y * u_light_v;
    int k;
    float t = nearest_sphere(o, -u_shading.light_direction, k);
    if (t < 0.0) discard;
    vec4 s = u_light_matrix * vec4(o - t * u_shading.light_direction, 1.0);
    float depth = 0.5 * s.z / s.w + 0.5;
    if (!(depth >= 0.0 && depth <= 1.0)) discard;
    gl_FragDepth = depth;
}
