// glance/shaders/gl/render_mesh.frag -- the OpenGL backend's mesh fragments into the G-buffer
// (docs/GL.md): the interpolated normal (not normalised; w = 1 marks a surface), the world
// position with the mesh's material in w (Mesh::material + 1; 0 the render's own look), and the
// base colour a file material varies by: its factor times its texture times the vertex colour
// (src/render/integrator.cpp's Surfaces::at). render_shade.frag shades them with the camera's ray
// through the pixel (not the interpolated position: as the CPU). Concatenated after
// version_330.glsl.

in vec3 v_position;
in vec3 v_normal;
in vec2 v_uv;
in vec4 v_colour;

uniform float u_material;         ///< Mesh::material + 1
uniform vec4 u_base_factor;       ///< the material's colour factor and opacity
uniform int u_textured;           ///< 1: u_base_texture is the material's base colour texture
uniform sampler2D u_base_texture; ///< linear RGBA, its sampler's wrap and filter modes

layout(location = 0) out vec4 g_normal;
layout(location = 1) out vec4 g_position;
layout(location = 2) out vec4 g_base;

void main() {
    g_normal = vec4(v_normal, 1.0);
    g_position = vec4(v_position, u_material);
    vec4 base = u_base_factor * v_colour;
    if (u_textured == 1) base *= texture(u_base_texture, v_uv);
    g_base = base;
}
