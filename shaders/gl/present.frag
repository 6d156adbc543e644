// glance/shaders/gl/present.frag -- glance::GlRenderer::present (docs/GL.md): the sum of the sample
// passes resolved as render_gl() resolves it (the mean, or with a transparent background the
// mean over covering samples), then a PNG's encoding (tonemap.glsl), drawn over the viewport.
// A transparent background is shown over a grey checkerboard. Concatenated after
// version_330.glsl, constants.glsl and tonemap.glsl.

uniform sampler2D u_sum;        ///< RGBA32F: RGB the sum of colour, A the sum of coverage (GL rows)
uniform vec2 u_film;            ///< its size
uniform vec4 u_viewport;        ///< x, y, width, height of the viewport it fills
uniform float u_passes;         ///< how many passes the sum holds (>= 1)
uniform int u_transparent;      ///< 1: colour / coverage, alpha = coverage / passes
uniform float u_scale;          ///< 2^exposure
uniform int u_tone_map;         ///< TONE_MAP_*: int(glance::ToneMap)

layout(location = 0) out vec4 frag_colour;

void main() {
    vec2 at = (gl_FragCoord.xy - u_viewport.xy) * u_film / u_viewport.zw;
    ivec2 texel = clamp(ivec2(at), ivec2(0), ivec2(u_film) - 1);
    vec4 sum = texelFetch(u_sum, texel, 0);
    float coverage = sum.a;
    vec3 colour = sum.rgb / (u_transparent == 1 && coverage > 0.0 ? coverage : u_passes);
    vec3 display = display_encode(colour * u_scale, u_tone_map);
    if (u_transparent == 1) {
        ivec2 cell = ivec2(gl_FragCoord.xy) / 16;
        vec3 checker = vec3(((cell.x + cell.y) & 1) == 0 ? 0.32 : 0.22);
        display = mix(checker, display, coverage / u_passes);
    }
    frag_colour = vec4(display, 1.0);
}
