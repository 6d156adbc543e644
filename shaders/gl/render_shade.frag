// glance/shaders/gl/render_shade.frag -- the OpenGL backend's shading of the G-buffer (docs/GL.md):
// where a surface was drawn (the pass's depth test keeps only those pixels), its normal and
// position, the camera's ray through the pixel at this pass's sample, and surface_colour of
// render.glsl. Concatenated after the
// surface files (docs/GL.md: version_330.glsl ... gl/render.glsl).

uniform sampler2D u_gbuffer_normal;   ///< xyz the normal (not normalised), w 1 where a surface is
uniform sampler2D u_gbuffer_position; ///< xyz the world position, w its material (Mesh::material + 1)
uniform sampler2D u_gbuffer_base;     ///< the base colour and opacity a file material varies by
uniform float u_material;             ///< the material this pass shades: other pixels are left

layout(location = 0) out vec4 frag_colour;

void main() {
    ivec2 at = ivec2(gl_FragCoord.xy);
    vec4 p = texelFetch(u_gbuffer_position, at, 0);
    if (p.w != u_material) discard;
    vec3 normal = texelFetch(u_gbuffer_normal, at, 0).xyz;
    float opacity;
    ShadingInputs inputs = surface_inputs(u_shading, texelFetch(u_gbuffer_base, at, 0), opacity);
    vec4 colour = surface_colour(inputs, normal, camera_ray(), p.xyz);
    frag_colour = vec4(colour.rgb * (u_transparent == 1 ? opacity : 1.0), colour.a * opacity);
}
