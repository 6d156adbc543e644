#include "glance/core/error.h"
#include "glance/image/image.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace glance {

// IEC 61966-2-1 (sRGB) transfer functions.
float srgb_to_linear(float v) {
    return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);
}
float linear_to_srgb(float v) {
    v = v > 0.0f ? std::min(v, 1.0f) : 0.0f; // NaN to 0, as std::clamp would not
    return v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
}

// Every operator reaches 1.0f long before kToneMapInputMax = 2^32 (glance/image/image.h; none at 1,
// ACES at about 12, Reinhard at about 2^25), so clamping the input there changes no result, keeps
// ACES's x² far inside float's range and gives +inf its limit, 1, instead of inf/inf = NaN. The
// result is in [0, 1] for every input.

float tone_map(float v, ToneMap op) {
    if (!(v > 0.0f)) return 0.0f; // negatives and NaN
    v = std::min(v, kToneMapInputMax);
    switch (op) {
    case ToneMap::None: return std::min(v, 1.0f);
    case ToneMap::Reinhard: return v / (1.0f + v); // Reinhard et al. 2002, Eq. 3, per channel
    case ToneMap::Aces: {
        // K. Narkowicz 2015, "ACES Filmic Tone Mapping Curve": a rational fit of the ACES RRT+ODT
        // (sRGB, 1000 nits), applied per channel; 0.6 maps scene 0.18 near display 0.18 as in
        // the ACES reference rather than the fit's brighter original exposure.
        const float x = 0.6f * v;
        return std::clamp(x * (2.51f * x + 0.03f) / (x * (2.43f * x + 0.59f) + 0.14f), 0.0f, 1.0f);
    }
    }
    return 0.0f;
}

namespace {
// The tone maps by name (tone_map() above is each one's formula), in the enum's order.
constexpr std::array<ToneMapInfo, 3> kToneMaps = {{
    {ToneMap::None, "none", "clamped to [0, 1]"},
    {ToneMap::Reinhard, "reinhard", "x / (1 + x) per channel (Reinhard et al. 2002, Eq. 3)"},
    {ToneMap::Aces, "aces", "Narkowicz's 2015 fit of the ACES filmic curve, per channel"},
}};
constexpr bool in_enum_order() {
    for (std::size_t i = 0; i < kToneMaps.size(); ++i)
        if (kToneMaps[i].id != ToneMap(i)) return false;
    return true;
}
static_assert(in_enum_order(), "kToneMaps: one row per ToneMap, in the enum's order");
} // namespace

std::span<const ToneMapInfo> tone_maps() { return kToneMaps; }

std::string tone_map_names(std::string_view separator) {
    std::string out;
    for (const ToneMapInfo& t : kToneMaps) out += (out.empty() ? "" : std::string(separator)) + std::string(t.name);
    return out;
}

ToneMap parse_tone_map(std::string_view name) {
    for (const ToneMapInfo& t : kToneMaps)
        if (t.name == name) return t.id;
    throw Error("tone map", "unknown tone map '" + std::string(name.substr(0, 64)) + "' (valid: " + tone_map_names(", ") + ")");
}

} // namespace glance
