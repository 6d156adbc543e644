// glance/shaders/tonemap.glsl -- the display encoding of a PNG (src/image/tonemap.cpp): a tone
// map per channel, then the sRGB transfer function. Concatenated after the version file and
// constants.glsl (TONE_MAP_*: int(glance::ToneMap::X)).

// Every operator reaches 1.0 long before 2^32, so clamping the input there changes no result and
// keeps ACES's x^2 far inside float's range (glance/image/image.h's kToneMapInputMax, constants.glsl).
const float kToneMapInputMax = TONE_MAP_INPUT_MAX;

/// glance::tone_map: negatives and NaN to 0; none clamps at 1; Reinhard et al. 2002, Eq. 3;
/// K. Narkowicz 2015, "ACES Filmic Tone Mapping Curve", with input scale 0.6.
float tone_map(float v, int op) { // op: TONE_MAP_*
    if (!(v > 0.0)) return 0.0;
    v = min(v, kToneMapInputMax);
    if (op == TONE_MAP_NONE) return min(v, 1.0);
    if (op == TONE_MAP_REINHARD) return v / (1.0 + v);
    float x = 0.6 * v; // TONE_MAP_ACES
    return clamp(x * (2.51 * x + 0.03) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0);
}

/// glance::linear_to_srgb (IEC 61966-2-1), clamped to [0, 1], NaN to 0.
float linear_to_srgb(float v) {
    v = v > 0.0 ? min(v, 1.0) : 0.0;
    return v <= 0.0031308 ? 12.92 * v : 1.055 * pow(v, 1.0 / 2.4) - 0.055;
}

/// Linear radiance (already scaled by 2^exposure) to display sRGB in [0, 1], as a PNG holds it.
vec3 display_encode(vec3 c, int op) {
    return vec3(linear_to_srgb(tone_map(c.r, op)), linear_to_srgb(tone_map(c.g, op)), linear_to_srgb(tone_map(c.b, op)));
}
