// glance/shaders/shading.glsl -- the one shading definition of glance, include/glance/render/shading.h,
// line for line: Olano's Fresnel environment blend at a surface point. Concatenated after
// constants.glsl, fresnel.glsl (reflectance) and envmap.glsl (sh_irradiance, rotate_y, kPi).
//
// With n the unit normal turned toward the viewer, v the unit vector toward the viewer,
// c = clamp(dot(n, v), 0, 1), r = 2c n - v the mirror direction and l toward the environment's light:
//   colour = (1 - F) * BlinnPhong(n, v, l) + F * Env(r)
//   BlinnPhong = kd * (E_ambient(n)/pi + I_L max(dot(n, l), 0)) + ks * I_L max(dot(n, h), 0)^s
//                (the ks term only for dot(n, l) > 0)
// with h = normalize(l + v), I_L = E_light * visibility / pi (the light's irradiance as the
// radiance a white Lambertian surface facing it reflects), E_ambient the irradiance of the map
// without the light's region from nine spherical harmonics, and F = reflectance(fresnel, c).

/// Everything shade() reads, resolved once per render (glance::resolve_shading, glance/render/render.h);
/// upload each field of glance::ShadingInputs as it is (docs/GLSL.md).
struct ShadingInputs {
    vec3 kd, ks;             ///< Blinn-Phong diffuse and specular colours
    float shininess;         ///< Blinn-Phong exponent s
    FresnelParams fresnel;   ///< the blend factor's model, surface and parameter per channel
    vec3 light_direction;    ///< unit, toward the light
    vec3 light_irradiance;   ///< E_light, RGB, at normal incidence
    vec3 ambient_sh[SH_COEFFICIENTS]; ///< radiance SH without the light, map space
    float map_cos, map_sin;  ///< world -> map turn about +Y: cos(-a), sin(-a)
};

/// The clamped cosine c = clamp(dot(n, v), 0, 1) that F and the mirror direction use.
float view_cosine(vec3 n, vec3 v) { return clamp(dot(n, v), 0.0, 1.0); }

/// The mirror direction r = 2c n - v, along which Env(r) is looked up.
vec3 mirror_direction(vec3 n, vec3 v) { return 2.0 * view_cosine(n, v) * n - v; }

/// Blinn-Phong lit by the environment's light and its ambient SH (Blinn 1977, "Models of Light
/// Reflection for Computer Synthesized Pictures"; the note's diffuse + specular layer).
/// (`in` is a GLSL keyword: the C++'s `in` is `inputs` here.)
vec3 blinn_phong(ShadingInputs inputs, vec3 n, vec3 v, float light_visibility) {
    if (inputs.kd == vec3(0.0) && inputs.ks == vec3(0.0)) return vec3(0.0);
    vec3 l = inputs.light_direction;
    vec3 i_l = inputs.light_irradiance * (light_visibility / kPi);
    float nl = dot(n, l);
    vec3 ambient = sh_irradiance(inputs.ambient_sh, rotate_y(n, inputs.map_cos, inputs.map_sin));
    vec3 colour = inputs.kd * (ambient / kPi + i_l * max(nl, 0.0));
    if (nl > 0.0) {
        vec3 h = normalize(l + v);
        // pow(x, 0) is 1 for every x here; GLSL leaves pow(0, 0) undefined, so s = 0 is explicit.
        float lobe = inputs.shininess == 0.0 ? 1.0 : pow(max(dot(n, h), 0.0), inputs.shininess);
        colour += inputs.ks * i_l * lobe;
    }
    return colour;
}

/// The note's two layers at a surface point, each with its weight: shade() is their sum
/// (shading.h's ShadedLayers).
struct ShadedLayers {
    vec3 blinn_phong; ///< (1 - F) * BlinnPhong
    vec3 mirror;      ///< F * Env(r)
};

/// The layers at a surface point: n unit normal toward the viewer, v unit vector toward the
/// viewer, env_radiance_at_r = Env(mirror_direction(n, v)) (env_radiance of envmap.glsl),
/// light_visibility in [0, 1]. F is reflectance(specialised(inputs.fresnel), c): the C++'s
/// reflectance(in.fresnel, c) where no GLANCE_FRESNEL_* define fixes the form (fresnel.glsl).
ShadedLayers shade_layers(ShadingInputs inputs, vec3 n, vec3 v, vec3 env_radiance_at_r, float light_visibility) {
    vec3 f = reflectance(specialised(inputs.fresnel), view_cosine(n, v));
    return ShadedLayers((vec3(1.0) - f) * blinn_phong(inputs, n, v, light_visibility), f * env_radiance_at_r);
}

/// The colour at a surface point (arguments as shade_layers).
vec3 shade(ShadingInputs inputs, vec3 n, vec3 v, vec3 env_radiance_at_r, float light_visibility) {
    ShadedLayers l = shade_layers(inputs, n, v, env_radiance_at_r, light_visibility);
    return l.blinn_phong + l.mirror;
}

/// The transmission axis, for one camera ray, of an ideal linear polarizer in front of the lens
/// turned by an angle theta (cos_t, sin_t) from the image's horizontal axis, counter-clockwise as
/// the viewer sees the image (shading.h's polarizer_axis): cos theta r' + sin theta u', r' the
/// camera's right projected onto the plane perpendicular to v, u' perpendicular to r' on up's side.
vec3 polarizer_axis(vec3 right, vec3 up, vec3 v, float cos_t, float sin_t) {
    vec3 r = normalize(right - dot(right, v) * v);
    vec3 u = cross(v, r);
    if (dot(u, up) < 0.0) u = -u;
    return cos_t * r + sin_t * u;
}

/// shade_layers() seen through the polarizer whose axis polarizer_axis() gave for this ray
/// (shading.h's shade_layers_polarized): the Blinn-Phong layer passes at UNPOLARIZED_PASS (1/2,
/// shading.h's kUnpolarizedPass in constants.glsl), the mirror layer as
/// UNPOLARIZED_PASS (R_s cos^2 alpha + R_p sin^2 alpha) Env(r), cos alpha = axis . normalize(n x v).
ShadedLayers shade_layers_polarized(ShadingInputs inputs, vec3 n, vec3 v, vec3 env_radiance_at_r, float light_visibility,
                                    vec3 axis) {
    vec3 rs, rp;
    reflectance_sp(specialised(inputs.fresnel), view_cosine(n, v), rs, rp);
    vec3 s = cross(n, v);
    float len = length(s);
    float cos_a = len > 0.0 ? dot(axis, s) / len : 1.0;
    float cos2 = min(cos_a * cos_a, 1.0), sin2 = 1.0 - cos2;
    vec3 f = 0.5 * (rs + rp);
    return ShadedLayers(UNPOLARIZED_PASS * (vec3(1.0) - f) * blinn_phong(inputs, n, v, light_visibility),
                        UNPOLARIZED_PASS * (rs * cos2 + rp * sin2) * env_radiance_at_r);
}

/// The colour seen through the polarizer (arguments as shade_layers_polarized).
vec3 shade_polarized(ShadingInputs inputs, vec3 n, vec3 v, vec3 env_radiance_at_r, float light_visibility, vec3 axis) {
    ShadedLayers l = shade_layers_polarized(inputs, n, v, env_radiance_at_r, light_visibility, axis);
    return l.blinn_phong + l.mirror;
}
