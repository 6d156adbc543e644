// glance/shaders/gl/shadow_depth.frag -- the shadow map's mesh pass writes depth only. Concatenated
// after version_330.glsl (with render_mesh.vert and the light's matrix as u_view_projection).

void main() {}
