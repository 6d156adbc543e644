// glance/shaders/render_mesh.frag -- the OpenGL backend's mesh fragments into the G-buffer
// (docs/GL.md): the interpolated normal (not normalised; w = 1 marks a surface) and the world
// position, which render_shade.frag shades with the camera's ray through the pixel (not the
// interpolated position: as the CPU). Concatenated after version_330.glsl.

in vec3 v_position;
in vec3 v_normal;

layout(location = 0) out vec4 g_normal;
layout(location = 1) out vec4 g_position;

void main() {
    g_normal = vec4(v_normal, 1.0);
    g_position = vec4(v_position, 1.0);
}
