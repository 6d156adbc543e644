// glance/core/angles.h — π in float and the degree conversions, one definition for every module.
#pragma once

#include <numbers>

namespace glance {

inline constexpr float kPi = std::numbers::pi_v<float>;

/// deg · π / 180 (in that order, so a result is the same wherever it is computed).
constexpr float radians(float deg) { return deg * kPi / 180.0f; }
/// rad · 180 / π.
constexpr float degrees(float rad) { return rad * 180.0f / kPi; }
/// The same in double, for angles resolved in double (the polarizer's, tables'), in that order too.
constexpr double radians(double deg) { return deg * std::numbers::pi / 180.0; }
constexpr double degrees(double rad) { return rad * 180.0 / std::numbers::pi; }

} // namespace glance
