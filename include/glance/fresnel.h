// glance/fresnel.h — every Fresnel form glance uses, in one header.
//
// Conventions (all functions):
//   cos_i  cosine of the angle of incidence, N·V, with N on the side the light arrives from
//          when cos_i > 0. cos_i < 0 means arrival from the other side: eta is inverted, as in
//          pbrt-v4 FrDielectric. Inputs are clamped to [-1, 1].
//   eta    relative index n2/n1 (transmitted side over incident side). eta > 1: entering a
//          denser medium (air to glass, 1.5); eta < 1: leaving it, with total internal
//          reflection (TIR) past the critical angle asin(eta).
//   s      E perpendicular to the plane of incidence (TE). This is what Olano's note calls
//          "polarized parallel to the surface". pbrt's r_perp.
//   p      E in the plane of incidence (TM). pbrt's r_parl. Zero at Brewster's angle atan(eta).
//
// All functions are templates on the value type T (float, double; a SIMD batch type later).
// They use only arithmetic, comparisons and sqrt/abs found by argument-dependent lookup; the
// branches are on edge cases (TIR, eta = 1) that a batch version turns into masks.
#pragma once

#include "glance/error.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <string>
#include <string_view>

namespace glance::fresnel {

template <class T> constexpr T clamp_cos(T c) { return c < T(-1) ? T(-1) : (c > T(1) ? T(1) : c); }

/// Reflectance for each linear polarization.
template <class T> struct Polarized {
    T s; ///< E perpendicular to the plane of incidence (the note's "parallel to the surface")
    T p; ///< E in the plane of incidence; 0 at Brewster's angle
};

/// cos θt of the refracted ray by Snell's law, sin θt = sin θi / eta, for cos_i ≥ 0.
/// Returns 0 at and past the critical angle (TIR: no refracted ray); is_tir() says which.
template <class T> inline T refracted_cos(T cos_i, T eta) {
    using std::sqrt;
    const T c = clamp_cos(cos_i);
    const T sin2_t = (T(1) - c * c) / (eta * eta);
    return sin2_t >= T(1) ? T(0) : sqrt(T(1) - sin2_t);
}

/// True where light arriving at cos_i ≥ 0 onto relative index eta is totally reflected.
template <class T> constexpr bool is_tir(T cos_i, T eta) {
    const T c = clamp_cos(cos_i);
    return (T(1) - c * c) >= eta * eta;
}

/// Exact dielectric reflectance per polarization (Born & Wolf, Principles of Optics, §1.5.2;
/// Hecht, Optics, Eqs. 4.42–4.43), with n1 = 1, n2 = eta:
///   r_s = (cos_i − eta cos_t) / (cos_i + eta cos_t),  r_p = (eta cos_i − cos_t) / (eta cos_i + cos_t)
/// and R = r². TIR gives {1, 1}; eta = 1 gives {0, 0}.
template <class T> inline Polarized<T> dielectric_sp(T cos_i, T eta) {
    T c = clamp_cos(cos_i);
    if (c < T(0)) { // arriving from the transmitted side: swap the media
        eta = T(1) / eta;
        c = -c;
    }
    if (eta == T(1)) return {T(0), T(0)}; // index-matched: no interface
    if (is_tir(c, eta)) return {T(1), T(1)};
    const T ct = refracted_cos(c, eta);
    const T rs = (c - eta * ct) / (c + eta * ct);
    const T rp = (eta * c - ct) / (eta * c + ct);
    return {rs * rs, rp * rp};
}

/// The same with the two indices given: n1 on the incident side, n2 on the transmitted side.
template <class T> inline Polarized<T> dielectric_sp(T cos_i, T n1, T n2) { return dielectric_sp(cos_i, n2 / n1); }

/// Exact unpolarized dielectric reflectance, (s + p) / 2.
template <class T> inline T dielectric(T cos_i, T eta) {
    const Polarized<T> r = dielectric_sp(cos_i, eta);
    return T(0.5) * (r.s + r.p);
}
template <class T> inline T dielectric(T cos_i, T n1, T n2) { return dielectric(cos_i, n2 / n1); }

/// Cook & Torrance 1982, "A Reflectance Model for Computer Graphics", Eq. (closed Fresnel form):
///   F = ½ (g−c)²/(g+c)² · (1 + (c(g+c)−1)² / (c(g−c)+1)²),  g = sqrt(eta² + c² − 1).
/// Olano's note prints g = n² + c² − 1 without the square root: a typo. With the root the form is
/// algebraically the exact unpolarized reflectance (tests/fresnel checks this to 1e-12).
/// g² ≤ 0 is TIR: 1. eta = 1 gives 0 (the form is 0/0 at c = 0 there).
template <class T> inline T cook_torrance(T cos_i, T eta) {
    using std::sqrt;
    T c = clamp_cos(cos_i);
    if (c < T(0)) {
        eta = T(1) / eta;
        c = -c;
    }
    if (eta == T(1)) return T(0);
    const T g2 = eta * eta + c * c - T(1);
    if (g2 <= T(0)) return T(1);
    const T g = sqrt(g2);
    const T a = (g - c) / (g + c);
    const T b = (c * (g + c) - T(1)) / (c * (g - c) + T(1));
    return T(0.5) * a * a * (T(1) + b * b);
}

/// Reflectance at normal incidence: F0 = ((n1 − n2)/(n1 + n2))² = ((eta − 1)/(eta + 1))².
template <class T> constexpr T f0_from_ior(T eta) {
    const T r = (eta - T(1)) / (eta + T(1));
    return r * r;
}
/// The inverse of f0_from_ior on the branch eta ≥ 1: eta = (1 + √F0)/(1 − √F0). F0 < 1.
template <class T> inline T ior_from_f0(T f0) {
    using std::sqrt;
    const T r = sqrt(f0);
    return (T(1) + r) / (T(1) - r);
}

template <class T> constexpr T pow5(T x) {
    const T x2 = x * x;
    return x2 * x2 * x;
}

/// |cos_i| clamped to [0, 1]: the two Schlick forms of F0 alone are symmetric in the side the
/// light arrives from (F0 is the same from both sides), and 1 − c must stay in [0, 1].
template <class T> constexpr T abs_cos(T cos_i) {
    const T c = clamp_cos(cos_i);
    return c < T(0) ? -c : c;
}

/// Schlick 1994, "An Inexpensive BRDF Model for Physically-based Rendering", Eq. 24:
///   F = F0 + (1 − F0)(1 − c)^5, with c = |cos_i|.
template <class T> constexpr T schlick(T f0, T cos_i) {
    const T c = abs_cos(cos_i);
    return f0 + (T(1) - f0) * pow5(T(1) - c);
}

/// Schlick with edge control: F = F0 + (F90 − F0)(1 − c)^5, where F90 is the reflectance at
/// 90° (Filament F_Schlick(f0, f90, VoH); three.js). Olano's note prints F0 + F90(1 − c)^5,
/// which is the same only if its F90 means F90 − F0. c = |cos_i|.
template <class T> constexpr T schlick(T f0, T f90, T cos_i) {
    const T c = abs_cos(cos_i);
    return f0 + (f90 - f0) * pow5(T(1) - c);
}

/// Schlick for a dielectric interface of relative index eta. Leaving a denser medium (eta < 1)
/// the approximation is made in the denser medium, so it uses the transmitted cosine and
/// returns 1 past the critical angle (as Mitsuba 3 calc_schlick does).
template <class T> inline T schlick_dielectric(T cos_i, T eta) {
    T c = clamp_cos(cos_i);
    if (c < T(0)) {
        eta = T(1) / eta;
        c = -c;
    }
    const T f0 = f0_from_ior(eta);
    if (eta >= T(1)) return schlick(f0, c);
    if (is_tir(c, eta)) return T(1);
    return schlick(f0, refracted_cos(c, eta));
}

/// Exact reflectance of a conductor with complex relative index eta + i·k, per polarization.
/// Closed real form of the complex Fresnel equations (Born & Wolf §14.2; written out in
/// S. Lagarde, "Memo on Fresnel equations", 2013): with s² = 1 − c²,
///   a² + b² = sqrt((eta² − k² − s²)² + 4 eta² k²),  a = sqrt((a² + b² + eta² − k² − s²)/2)
///   Rs = (a²+b² − 2ac + c²) / (a²+b² + 2ac + c²)
///   Rp = Rs · (c²(a²+b²) − 2a c s² + s⁴) / (c²(a²+b²) + 2a c s² + s⁴)
/// With k = 0 this is dielectric_sp (including TIR for eta < 1). cos_i is taken as |cos_i|:
/// a conductor is opaque, so light always arrives from outside.
/// The numerators are evaluated as sums of squares, (a − c)² + b² and (ac − s²)² + b²c², equal
/// to the forms above but never negative (the differences cancelled to −1e-16 near eta = 1,
/// k = 0) and never above their denominators, so both reflectances stay in [0, 1].
template <class T> inline Polarized<T> conductor_sp(T cos_i, T eta, T k) {
    using std::abs;
    using std::sqrt;
    const T c = abs(clamp_cos(cos_i));
    const T c2 = c * c;
    const T s2 = T(1) - c2;
    const T t0 = eta * eta - k * k - s2;
    const T a2b2 = sqrt(t0 * t0 + T(4) * eta * eta * k * k);
    const T a2 = T(0.5) * (a2b2 + t0);
    const T b2h = T(0.5) * (a2b2 - t0);
    const T a = sqrt(a2 > T(0) ? a2 : T(0));
    const T b2 = b2h > T(0) ? b2h : T(0);
    const T rs_den = (a + c) * (a + c) + b2;
    const T rs = rs_den > T(0) ? ((a - c) * (a - c) + b2) / rs_den : T(1);
    const T ac = a * c, b2c2 = b2 * c2;
    const T rp_den = (ac + s2) * (ac + s2) + b2c2;
    const T rp = rp_den > T(0) ? rs * (((ac - s2) * (ac - s2) + b2c2) / rp_den) : T(1);
    return {rs, rp};
}

/// Exact unpolarized conductor reflectance (one call per RGB channel).
template <class T> inline T conductor(T cos_i, T eta, T k) {
    const Polarized<T> r = conductor_sp(cos_i, eta, k);
    return T(0.5) * (r.s + r.p);
}

/// Reflectance at normal incidence of a conductor: ((eta − 1)² + k²) / ((eta + 1)² + k²).
template <class T> constexpr T conductor_f0(T eta, T k) {
    return ((eta - T(1)) * (eta - T(1)) + k * k) / ((eta + T(1)) * (eta + T(1)) + k * k);
}

// ---- Parameter ranges ----------------------------------------------------------------------
// One range per parameter, defined here and applied by every entry point: the library's
// validate() (glance/render.h), glance render, glance fresnel and glance plot, and the table of
// named materials (checked when it is compiled). Over these ranges every form in this header
// returns a finite value in [0, 1] for every cos_i in [-1, 1], float or double, down to cos_i = 0
// and denormal cosines (tests/fresnel/test_fresnel_range.cpp sweeps the edges). The index range
// is symmetric under eta → 1/eta, which arrival from the other side applies; real materials lie
// far inside it (dielectrics 1 to 4, metals' n 0.05 to 5 and k up to 10 in the visible).

inline constexpr double kMinEta = 1e-3; ///< relative index eta (the real part for a conductor)
inline constexpr double kMaxEta = 1e3;
inline constexpr double kMaxK = 1e3; ///< extinction coefficient k in [0, kMaxK]
/// F0 in [0, kMaxF0]: the reflectance at normal incidence of the largest index (0.996008), so
/// the exact forms' index from F0 (ior_from_f0) is always in range. F90 is in [0, 1].
inline constexpr double kMaxF0 = f0_from_ior(kMaxEta);

namespace detail {
inline std::string range_number(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.7g", v);
    return buf;
}
inline void check_range(double v, double lo, double hi, std::string_view field, const char* range) {
    if (!(v >= lo && v <= hi)) throw glance::Error(std::string(field) + ": " + range_number(v) + " is outside " + range);
}
} // namespace detail

/// Throws glance::Error("<field>: <value> is outside [0.001, 1000]") unless eta is in range
/// (NaN included). field names the parameter as the caller's user knows it ("ior", "--ior").
inline void check_eta(double eta, std::string_view field = "ior") {
    detail::check_range(eta, kMinEta, kMaxEta, field, "[0.001, 1000]");
}
inline void check_k(double k, std::string_view field = "k") { detail::check_range(k, 0.0, kMaxK, field, "[0, 1000]"); }
inline void check_f0(double f0, std::string_view field = "f0") {
    detail::check_range(f0, 0.0, kMaxF0, field, "[0, 0.996008] (F0 of the largest index, 1000)");
}
inline void check_f90(double f90, std::string_view field = "f90") { detail::check_range(f90, 0.0, 1.0, field, "[0, 1]"); }

// ---- Batch forms -------------------------------------------------------------------------
// The same physics over arrays, written without branches (TIR and clamping are selects) so the
// compiler vectorises the loops (GCC 12 -O3 reports "loop vectorized using 16 byte vectors" for
// all four with -fno-math-errno -fno-trapping-math, which glance builds with; bench/bench_fresnel.cpp
// times them). Cosines are
// taken as light arriving from the outside (cos_i clamped to [0, 1]); eta is one index for all.

/// out[i] = dielectric(cos_i[i], eta), exact unpolarized, TIR included.
template <class T> inline void dielectric_batch(const T* __restrict cos_i, T eta, T* __restrict out, std::size_t n) {
    using std::max;
    using std::min;
    using std::sqrt;
    if (eta == T(1)) { // index-matched: no interface, as dielectric()
        for (std::size_t i = 0; i < n; ++i) out[i] = T(0);
        return;
    }
    const T inv_eta2 = T(1) / (eta * eta);
    const T tiny = T(1e-30); // keeps 0/0 out of the TIR lanes, which are overwritten below
    for (std::size_t i = 0; i < n; ++i) {
        const T c = min(max(cos_i[i], T(0)), T(1));
        const T sin2_t = (T(1) - c * c) * inv_eta2;
        const T ct = sqrt(max(T(1) - sin2_t, T(0)));
        // r_s = a/b and r_p = d/e over one division: (a²e² + d²b²) / (2 b²e²).
        const T a = c - eta * ct, b = c + eta * ct, d = eta * c - ct, e = eta * c + ct;
        const T b2 = b * b, e2 = e * e;
        const T f = (a * a * e2 + d * d * b2) / max(T(2) * b2 * e2, tiny);
        const T tir = T(sin2_t >= T(1)); // 1 past the critical angle
        out[i] = f + tir * (T(1) - f);
    }
}

/// out[i] = cook_torrance(cos_i[i], eta); g² ≤ 0 (TIR) gives 1.
template <class T> inline void cook_torrance_batch(const T* __restrict cos_i, T eta, T* __restrict out, std::size_t n) {
    using std::max;
    using std::min;
    using std::sqrt;
    if (eta == T(1)) {
        for (std::size_t i = 0; i < n; ++i) out[i] = T(0);
        return;
    }
    const T tiny = T(1e-30);
    for (std::size_t i = 0; i < n; ++i) {
        const T c = min(max(cos_i[i], T(0)), T(1));
        const T g2 = eta * eta + c * c - T(1);
        const T g = sqrt(max(g2, T(0)));
        const T a = (g - c) / max(g + c, tiny);
        const T b = (c * (g + c) - T(1)) / (c * (g - c) + T(1));
        const T f = T(0.5) * a * a * (T(1) + b * b);
        const T tir = T(g2 <= T(0));
        out[i] = f + tir * (T(1) - f);
    }
}

/// out[i] = conductor(cos_i[i], eta, k), one channel.
template <class T> inline void conductor_batch(const T* __restrict cos_i, T eta, T k, T* __restrict out, std::size_t n) {
    using std::max;
    using std::min;
    using std::sqrt;
    const T tiny = T(1e-30);
    for (std::size_t i = 0; i < n; ++i) {
        const T c = min(max(cos_i[i], T(0)), T(1));
        const T c2 = c * c, s2 = T(1) - c2;
        const T t0 = eta * eta - k * k - s2;
        const T a2b2 = sqrt(t0 * t0 + T(4) * eta * eta * k * k);
        const T a = sqrt(max(T(0.5) * (a2b2 + t0), T(0)));
        const T b2 = max(T(0.5) * (a2b2 - t0), T(0));
        // As conductor_sp: numerators as sums of squares, so each ratio is in [0, 1].
        const T rs = ((a - c) * (a - c) + b2) / max((a + c) * (a + c) + b2, tiny);
        const T ac = a * c, b2c2 = b2 * c2;
        const T rp = rs * (((ac - s2) * (ac - s2) + b2c2) / max((ac + s2) * (ac + s2) + b2c2, tiny));
        out[i] = T(0.5) * (rs + rp);
    }
}

/// out[i] = schlick(f0, cos_i[i]).
template <class T> inline void schlick_batch(const T* __restrict cos_i, T f0, T* __restrict out, std::size_t n) {
    using std::max;
    using std::min;
    for (std::size_t i = 0; i < n; ++i) out[i] = schlick(f0, min(max(cos_i[i], T(0)), T(1)));
}

} // namespace glance::fresnel
