// glance/shaders/gl/render_mesh.vert -- the OpenGL backend's mesh stage (docs/GL.md): world-space
// positions and per-vertex normals as Scene holds them, to u_view_projection's clip space (the
// camera, or the light for the shadow map), with the texture coordinates and vertex colours the
// G-buffer's base colour needs. Concatenated after version_330.glsl.

uniform mat4 u_view_projection; ///< world -> clip

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_uv;     ///< (0, 0) where the mesh has none
layout(location = 3) in vec4 a_colour; ///< white where the mesh has none

out vec3 v_position; ///< world space
out vec3 v_normal;   ///< world space, interpolated, not normalized
out vec2 v_uv;
out vec4 v_colour;

void main() {
    v_position = a_position;
    v_normal = a_normal;
    v_uv = a_uv;
    v_colour = a_colour;
    gl_Position = u_view_projection * vec4(a_position, 1.0);
}
