// glance/shaders/gl/render_fullscreen.vert -- one triangle covering the viewport at the far plane
// (depth 1), for the OpenGL backend's sphere, shading, background, presentation and shadow-sphere passes.
// Concatenated after version_330.glsl; draw 3 vertices with no attributes (a bound VAO).

void main() {
    gl_Position = vec4(float((gl_VertexID & 1) << 2) - 1.0, float((gl_VertexID & 2) << 1) - 1.0, 1.0, 1.0);
}
