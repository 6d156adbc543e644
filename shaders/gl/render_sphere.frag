// glance/shaders/gl/render_sphere.frag -- the OpenGL backend's exact spheres into the G-buffer:
// over a triangle covering the film, the camera's ray through the pixel against u_spheres
// (render.glsl), the exact normal p - centre, the hit point, and the hit's depth through
// u_view_projection as the mesh stage's. Misses are discarded. Concatenated after the
// surface files (docs/GL.md: version_330.glsl ... gl/render.glsl).

layout(location = 0) out vec4 g_normal;
layout(location = 1) out vec4 g_position;
layout(location = 2) out vec4 g_base;

void main() {
    vec3 dir = camera_ray();
    int k;
    float t = nearest_sphere(u_camera_position, dir, k);
    if (t < 0.0) discard;
    vec3 p = u_camera_position + t * dir;
    vec4 clip = u_view_projection * vec4(p, 1.0);
    float depth = 0.5 * clip.z / clip.w + 0.5;
    if (!(depth >= 0.0 && depth <= 1.0)) discard;
    gl_FragDepth = depth;
    g_normal = vec4(p - u_spheres[k].xyz, 1.0);
    g_position = vec4(p, 0.0); // w: no file material, the render's own look
    g_base = vec4(1.0);
}
