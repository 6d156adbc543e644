// glance/shaders/gl/render_background.frag -- where no surface was drawn: the background of the
// CPU's shade_samples, coverage 0. Environment: env_radiance along the view ray; Colour: the
// colour; Transparent and the output variables: 0. Concatenated after the
// surface files (docs/GL.md: version_330.glsl ... gl/render.glsl).

// GLANCE_BACKGROUND, fixed at compile time (render.glsl): BACKGROUND_ENVIRONMENT, BACKGROUND_COLOUR
// or BACKGROUND_NONE (transparent, or an output variable).
#ifndef GLANCE_BACKGROUND
#define GLANCE_BACKGROUND BACKGROUND_ENVIRONMENT
#endif
uniform vec3 u_background_colour;

layout(location = 0) out vec4 frag_colour;

void main() {
    vec3 colour = vec3(0.0);
    if (GLANCE_BACKGROUND == BACKGROUND_ENVIRONMENT) colour = env_radiance(u_env, u_shading.map_cos, u_shading.map_sin, camera_ray());
    else if (GLANCE_BACKGROUND == BACKGROUND_COLOUR) colour = u_background_colour;
    if (GLANCE_POLARIZER == 1) colour *= UNPOLARIZED_PASS; // unpolarized light through the filter
    frag_colour = vec4(colour, 0.0);
}
