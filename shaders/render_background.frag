// glance/shaders/render_background.frag -- where no surface was drawn: the background of the
// CPU's shade_samples, coverage 0. Environment: env_radiance along the view ray; Colour: the
// colour; Transparent and the output variables: 0. Concatenated after version_330.glsl,
// fresnel.glsl, envmap.glsl, shading.glsl and render.glsl.

// GLANCE_BACKGROUND, fixed at compile time (render.glsl): 0 environment, 1 colour, 2 nothing
// (transparent, or an output variable).
#ifndef GLANCE_BACKGROUND
#define GLANCE_BACKGROUND 0
#endif
uniform vec3 u_background_colour;

layout(location = 0) out vec4 frag_colour;

void main() {
    vec3 colour = vec3(0.0);
    if (GLANCE_BACKGROUND == 0) colour = env_radiance(u_env, u_shading.map_cos, u_shading.map_sin, camera_ray());
    else if (GLANCE_BACKGROUND == 1) colour = u_background_colour;
    if (GLANCE_POLARIZER == 1) colour *= 0.5; // unpolarized light through the filter
    frag_colour = vec4(colour, 0.0);
}
