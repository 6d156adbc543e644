// glance/shaders/envmap.glsl -- the lat-long environment lookup of include/glance/env/env.h and
// src/env/envmap.cpp (Environment::radiance), the turn about +Y and the nine-SH ambient
// irradiance of include/glance/env/sh.h. Needs the version file and constants.glsl (SH_COEFFICIENTS)
// before it; concatenated after fresnel.glsl by convention (docs/GLSL.md).
//
// Convention (Blender, three.js and F3D agree): +Y is up; a direction d = (x, y, z) maps to
//   u = 0.5 + atan2(z, x) / (2 pi),   v = acos(y) / pi,
// with (u, v) = (0, 0) at the top-left corner of the image and texel (i, j) centred at
// ((i + 0.5)/W, (j + 0.5)/H). The centre of the panorama (u = 0.5) lies toward +X; a camera
// looking toward -Z sees the column u = 0.25. Lookups are bilinear, wrapping in u.
//
// The map: a sampler2D holding the lat-long image as glance's Image stores it, row j = 0 the
// top row uploaded first (no flip), linear radiance in RGB (GL_RGB32F, GL_RGBA32F or GL_RGB16F),
// level 0 only, with GL_TEXTURE_MIN_FILTER GL_NEAREST or GL_LINEAR (a texture whose filter wants
// mipmaps it lacks is incomplete and reads black). env_radiance filters by hand with texelFetch,
// so filters and wrap modes do not matter otherwise, there is no seam at u = 0/1 and no
// derivative-driven mip selection, and float textures need no OES_texture_float_linear (WebGL2).

const float kPi = 3.14159265358979; // glance::kPi, std::numbers::pi_v<float>

/// Rotation of d about +Y by the angle whose cosine and sine are given (right-handed):
/// x' = x cos a + z sin a, z' = -x sin a + z cos a (glance::rotate_y of sh.h).
vec3 rotate_y(vec3 d, float cos_a, float sin_a) {
    return vec3(cos_a * d.x + sin_a * d.z, d.y, -sin_a * d.x + cos_a * d.z);
}

// atan(x) on [-1, 1]: odd minimax polynomial, |error| < 1e-5 rad (the classic 11th-order fit,
// e.g. in N. Hughes' and in A. Fog's notes on fast math); extended to atan2 by octant folding.
// As src/env/envmap.cpp, which the CPU lookup uses: the same polynomial on both sides, where
// GLSL's own atan has no specified precision.
float fast_atan2(float y, float x) {
    float ax = abs(x), ay = abs(y);
    float hi = max(ax, ay), lo = min(ax, ay);
    float t = hi > 0.0 ? lo / hi : 0.0, t2 = t * t;
    float a = t * (0.99997726 + t2 * (-0.33262347 + t2 * (0.19354346 + t2 * (-0.11643287 + t2 * (0.05265332 + t2 * -0.01172120)))));
    if (ay > ax) a = 0.5 * kPi - a;
    if (x < 0.0) a = kPi - a;
    return y < 0.0 ? -a : a;
}
// acos(x): Abramowitz & Stegun 4.4.46, sqrt(1 - x) * P7(x) on [0, 1], |error| <= 2e-8 rad;
// acos(-x) = pi - acos(x).
float fast_acos(float x) {
    float ax = min(abs(x), 1.0);
    float p = 1.5707963050 + ax * (-0.2145988016 + ax * (0.0889789874 + ax * (-0.0501743046 + ax * (0.0308918810 +
              ax * (-0.0170881256 + ax * (0.0066700901 + ax * -0.0012624911))))));
    float r = sqrt(1.0 - ax) * p;
    return x < 0.0 ? kPi - r : r;
}

/// glance::direction_to_uv_fast: the convention above, within 4e-6 in u and v of the
/// built-in atan and acos (glance::direction_to_uv).
vec2 direction_to_uv_fast(vec3 d) { return vec2(0.5 + fast_atan2(d.z, d.x) / (2.0 * kPi), fast_acos(d.y) / kPi); }

/// Environment::radiance: the bilinear lookup of the map at world direction world_dir, turned
/// into map space by (map_cos, map_sin) = (cos(-a), sin(-a)) for a map rotated by a about +Y
/// (ShadingInputs' map_cos and map_sin). The C++ skips the turn when a = 0; (1, 0) leaves the
/// direction as it is.
vec3 env_radiance(sampler2D map, float map_cos, float map_sin, vec3 world_dir) {
    vec2 uv = direction_to_uv_fast(rotate_y(world_dir, map_cos, map_sin));
    ivec2 size = textureSize(map, 0);
    int w = size.x, h = size.y;
    float x = uv.x * float(w) - 0.5, y = uv.y * float(h) - 0.5;
    float fx = floor(x), fy = floor(y);
    float tx = x - fx, ty = y - fy;
    // The C++ wraps with ((i % w) + w) % w; GLSL leaves % of a negative undefined, and here
    // i >= -1 (u in [0, 1]), so adding w once wraps it.
    int ix = int(fx);
    int x0 = ix < 0 ? ix + w : ix % w, x1 = (x0 + 1) % w;
    int y0 = clamp(int(fy), 0, h - 1), y1 = clamp(int(fy) + 1, 0, h - 1);
    vec3 top = texelFetch(map, ivec2(x0, y0), 0).rgb * (1.0 - tx) + texelFetch(map, ivec2(x1, y0), 0).rgb * tx;
    vec3 bottom = texelFetch(map, ivec2(x0, y1), 0).rgb * (1.0 - tx) + texelFetch(map, ivec2(x1, y1), 0).rgb * tx;
    return top * (1.0 - ty) + bottom * ty;
}

/// Real spherical harmonics up to l = 2 (Ramamoorthi & Hanrahan 2001, "An Efficient
/// Representation for Irradiance Environment Maps", Eq. 3).
float[9] sh_basis(vec3 d) {
    float x = d.x, y = d.y, z = d.z;
    return float[9](0.282095,
                    0.488603 * y, 0.488603 * z, 0.488603 * x,
                    1.092548 * x * y, 1.092548 * y * z, 0.315392 * (3.0 * z * z - 1.0),
                    1.092548 * x * z, 0.546274 * (x * x - y * y));
}

/// Irradiance at normal n from nine coefficients of radiance L_lm (in the order of sh_basis):
/// the convolution with the clamped cosine, A0 = pi, A1 = 2 pi/3, A2 = pi/4 (ibid., Eqs. 7-8, 13).
/// coeffs: Environment::ambient_sh().coeffs, in map space (turn n with rotate_y first).
vec3 sh_irradiance(vec3 coeffs[SH_COEFFICIENTS], vec3 n) {
    const float band[9] = float[9](kPi, 2.0 * kPi / 3.0, 2.0 * kPi / 3.0, 2.0 * kPi / 3.0,
                                   kPi / 4.0, kPi / 4.0, kPi / 4.0, kPi / 4.0, kPi / 4.0);
    float y[9] = sh_basis(n);
    vec3 e = vec3(0.0);
    for (int i = 0; i < SH_COEFFICIENTS; ++i) e += band[i] * y[i] * coeffs[i];
    return max(e, vec3(0.0)); // nine bands can ring slightly negative
}
