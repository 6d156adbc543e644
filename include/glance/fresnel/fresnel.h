// glance/fresnel/fresnel.h — every Fresnel form glance uses, in one header.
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
// One definition per form: every function is a template on the value type T, float, double or a
// SIMD batch such as glance::simd::Float<N> (glance/fresnel/simd.h), which evaluates the same formula on
// N inputs at once. No form branches on a value. Comparisons have type `auto` (bool for a scalar,
// a mask for a batch), and each edge case (arrival from the other side, TIR, eta = 1, a zero
// denominator) is computed everywhere and chosen with select(mask, a, b), as Mitsuba 3 writes
// its Fresnel functions (dr::select). select, sqrt and abs are found by argument-dependent
// lookup; the scalar select is below (code outside this namespace that calls select on scalars
// writes `using glance::fresnel::select;`, or it finds POSIX select). Both operands of a select
// are evaluated, so the one discarded may be inf or NaN (glance builds with -fno-math-errno
// -fno-trapping-math, so that raises nothing). Each select picks between the expressions a
// branch would have, so a scalar result is the value of the branching form bit for bit.
#pragma once

#include "glance/core/error.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <numbers>
#include <string>
#include <string_view>

namespace glance::fresnel {

/// a where m, else b: the scalar select. A batch type's own select(mask, a, b) is found by ADL.
template <class T> constexpr T select(bool m, T a, T b) { return m ? a : b; }

template <class T> constexpr T clamp_cos(T c) { return select(c < T(-1), T(-1), select(c > T(1), T(1), c)); }

/// Reflectance for each linear polarization.
template <class T> struct Polarized {
    T s; ///< E perpendicular to the plane of incidence (the note's "parallel to the surface")
    T p; ///< E in the plane of incidence; 0 at Brewster's angle
};

/// The incidence seen from the side the light arrives from: cos_i clamped to [-1, 1], and for
/// cos_i < 0 the media swapped, cos negated and eta inverted (as pbrt-v4 FrDielectric).
template <class T> struct Incidence {
    T cos; ///< in [0, 1] (or −0)
    T eta; ///< transmitted side over incident side, as seen from there
};
template <class T> inline Incidence<T> incidence(T cos_i, T eta) {
    const T c = clamp_cos(cos_i);
    const auto from_inside = c < T(0);
    return {select(from_inside, -c, c), select(from_inside, T(1) / eta, eta)};
}

/// cos θt of the refracted ray by Snell's law, sin θt = sin θi / eta, for cos_i ≥ 0.
/// Returns 0 at and past the critical angle (TIR: no refracted ray); is_tir() says which.
template <class T> inline T refracted_cos(T cos_i, T eta) {
    using std::sqrt;
    const T c = clamp_cos(cos_i);
    const T sin2_t = (T(1) - c * c) / (eta * eta);
    return select(sin2_t >= T(1), T(0), sqrt(T(1) - sin2_t));
}

/// True where light arriving at cos_i ≥ 0 onto relative index eta is totally reflected
/// (bool for a scalar, a mask for a batch).
template <class T> constexpr auto is_tir(T cos_i, T eta) {
    const T c = clamp_cos(cos_i);
    return (T(1) - c * c) >= eta * eta;
}

/// Exact dielectric reflectance per polarization (Born & Wolf, Principles of Optics, §1.5.2;
/// Hecht, Optics, Eqs. 4.42–4.43), with n1 = 1, n2 = eta:
///   r_s = (cos_i − eta cos_t) / (cos_i + eta cos_t),  r_p = (eta cos_i − cos_t) / (eta cos_i + cos_t)
/// and R = r². TIR gives {1, 1}; eta = 1 gives {0, 0}.
template <class T> inline Polarized<T> dielectric_sp(T cos_i, T eta) {
    const Incidence<T> in = incidence(cos_i, eta);
    const T c = in.cos, n = in.eta;
    const T ct = refracted_cos(c, n);
    const T rs = (c - n * ct) / (c + n * ct);
    const T rp = (n * c - ct) / (n * c + ct);
    const auto matched = n == T(1); // index-matched: no interface
    const auto tir = is_tir(c, n);
    const auto reflectance = [&](T r) { return select(matched, T(0), select(tir, T(1), r * r)); };
    return {reflectance(rs), reflectance(rp)};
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
    const Incidence<T> in = incidence(cos_i, eta);
    const T c = in.cos, n = in.eta;
    const T g2 = n * n + c * c - T(1);
    const T g = sqrt(g2); // NaN where g² < 0, which is TIR: discarded below
    const T a = (g - c) / (g + c);
    const T b = (c * (g + c) - T(1)) / (c * (g - c) + T(1));
    const T f = T(0.5) * a * a * (T(1) + b * b);
    return select(n == T(1), T(0), select(g2 <= T(0), T(1), f));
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

/// Schlick with edge control: F = F0 + (F90 − F0)(1 − c)^5, where F90 is the reflectance at
/// 90° (Filament F_Schlick(f0, f90, VoH); three.js). Olano's note prints F0 + F90(1 − c)^5,
/// which is the same only if its F90 means F90 − F0. c = |cos_i|.
template <class T> constexpr T schlick(T f0, T f90, T cos_i) {
    using std::abs;
    const T c = abs(clamp_cos(cos_i));
    return f0 + (f90 - f0) * pow5(T(1) - c);
}

/// Schlick 1994, "An Inexpensive BRDF Model for Physically-based Rendering", Eq. 24:
///   F = F0 + (1 − F0)(1 − c)^5, with c = |cos_i|: the form above with F90 = 1.
template <class T> constexpr T schlick(T f0, T cos_i) { return schlick(f0, T(1), cos_i); }

/// Schlick for a dielectric interface of relative index eta, F0 = f0_from_ior(eta), with edge
/// control F90 as schlick(f0, f90, c). Leaving a denser medium (eta < 1) the approximation is
/// made in the denser medium, so it uses the transmitted cosine and returns 1 (total
/// reflection, whatever F90) past the critical angle, as Mitsuba 3 calc_schlick does.
template <class T> inline T schlick_dielectric(T cos_i, T eta, T f90) {
    const Incidence<T> in = incidence(cos_i, eta);
    const auto leaving = in.eta < T(1);
    const auto tir = is_tir(in.cos, in.eta);
    const T c = select(leaving, refracted_cos(in.cos, in.eta), in.cos);
    return select(leaving & tir, T(1), schlick(f0_from_ior(in.eta), f90, c));
}
/// The same with F90 = 1 (Schlick's own form).
template <class T> inline T schlick_dielectric(T cos_i, T eta) { return schlick_dielectric(cos_i, eta, T(1)); }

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
    const T a = sqrt(select(a2 > T(0), a2, T(0)));
    const T b2 = select(b2h > T(0), b2h, T(0));
    const T rs_den = (a + c) * (a + c) + b2;
    const T rs = select(rs_den > T(0), ((a - c) * (a - c) + b2) / rs_den, T(1));
    const T ac = a * c, b2c2 = b2 * c2;
    const T rp_den = (ac + s2) * (ac + s2) + b2c2;
    const T rp = select(rp_den > T(0), rs * (((ac - s2) * (ac - s2) + b2c2) / rp_den), T(1));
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

// ---- F82-tint ------------------------------------------------------------------------------
// N. Hoffman, "Fresnel Equations Considered Harmful", Eurographics Workshop on Material
// Appearance Modeling 2019: Schlick with a dip near grazing, set by the reflectance at
// θ̄ = acos(1/7) ≈ 81.79° ("82°"), near where real metals fall furthest below Schlick:
//   F(c) = Schlick(F0, c) − a · c (1 − c)^6,   a = Schlick(F0, c̄) (1 − tint) / (c̄ (1 − c̄)^6),
// with c̄ = cos θ̄ = 1/7, so F(c̄) = tint · Schlick(F0, c̄). The metal Fresnel of the Adobe
// Standard Material (Kutz, Hasan, Edmondson 2021, "Novel aspects of the Adobe Standard
// Material") and of OpenPBR Surface, whose specular_color is the tint, and of Blender Cycles
// 4's Principled BSDF.

/// c̄ = cos θ̄ of F82-tint: θ̄ = acos(1/7) ≈ 81.79°.
inline constexpr double kF82Cos = 1.0 / 7.0;

/// The dip's shape, c (1 − c)^6 with c = |cos_i|: 0 at 0° and 90°, largest at c = 1/7 (θ̄).
template <class T> constexpr T f82_dip(T cos_i) {
    using std::abs;
    const T c = abs(clamp_cos(cos_i));
    return c * pow5(T(1) - c) * (T(1) - c);
}

/// Hoffman's a: the weight of the dip that brings F(c̄) to tint · Schlick(F0, c̄).
template <class T> constexpr T f82_weight(T f0, T tint) {
    const T cbar = T(kF82Cos);
    return schlick(f0, cbar) * (T(1) - tint) / f82_dip(cbar);
}

/// F82-tint reflectance, F = Schlick(F0, c) − a · c (1 − c)^6, clamped to [0, 1] (for small tints
/// the difference goes below 0 just past θ̄). tint = 1 is Schlick; c = |cos_i| as schlick.
template <class T> constexpr T f82_tint(T f0, T tint, T cos_i) {
    const T f = schlick(f0, cos_i) - f82_weight(f0, tint) * f82_dip(cos_i);
    return select(f < T(0), T(0), select(f > T(1), T(1), f));
}

/// The F82 tint fitted to a conductor, and how close the fit comes.
struct F82Fit {
    double tint;          ///< in [0, 1]
    double max_abs_error; ///< max |f82_tint(conductor_f0(eta, k), tint, cos θ) − conductor(cos θ, eta, k)|
    double at_deg;        ///< θ of that error, degrees
};

/// The tint that makes F82-tint with F0 = conductor_f0(eta, k) fit the exact conductor(cos θ,
/// eta, k) best in least squares over the angle of incidence: it minimises
///   Σ_θ (f82_tint(F0, tint, cos θ) − conductor(cos θ, eta, k))²,  θ = 0°, 0.01°, …, 90°
/// (uniform in angle, not in cos θ). F is affine in the tint, F = S − (1 − tint) h with
/// S = Schlick(F0, c) and h = a(tint = 0) · c (1 − c)^6, so the minimiser is closed form,
///   1 − tint = Σ h (S − E) / Σ h²,  E = conductor,
/// then clamped to [0, 1]. (The fit ignores f82_tint's clamp of F to [0, 1]; the error reported
/// is that of f82_tint itself, clamp included.) eta and k in the ranges below.
inline F82Fit f82_fit(double eta, double k) {
    constexpr int kSteps = 9000; // 0.01°
    const double f0 = conductor_f0(eta, k), a0 = f82_weight(f0, 0.0);
    const auto cos_at = [](int i) { return std::cos(double(i) / kSteps * (std::numbers::pi / 2)); };
    double num = 0.0, den = 0.0;
    for (int i = 0; i <= kSteps; ++i) {
        const double c = cos_at(i), h = a0 * f82_dip(c);
        num += h * (schlick(f0, c) - conductor(c, eta, k));
        den += h * h;
    }
    const double u = num / den, tint = u < 0.0 ? 1.0 : (u > 1.0 ? 0.0 : 1.0 - u);
    F82Fit fit{tint, 0.0, 0.0};
    for (int i = 0; i <= kSteps; ++i) {
        const double c = cos_at(i), err = std::abs(f82_tint(f0, tint, c) - conductor(c, eta, k));
        if (err > fit.max_abs_error) fit.max_abs_error = err, fit.at_deg = double(i) / kSteps * 90.0;
    }
    return fit;
}
/// f82_fit(eta, k).tint.
inline double f82_tint_fit(double eta, double k) { return f82_fit(eta, k).tint; }

// ---- Parameter ranges ----------------------------------------------------------------------
// One range per parameter, defined here and applied by every entry point: the library's
// validate() (glance/render/render.h), glance render, glance fresnel and glance plot, and the table of
// named materials (checked when it is compiled). Over these ranges every form in this header
// returns a finite value in [0, 1] for every cos_i in [-1, 1], float or double, down to cos_i = 0
// and denormal cosines (tests/fresnel/test_fresnel_range.cpp sweeps the edges). The index range
// is symmetric under eta → 1/eta, which arrival from the other side applies; real materials lie
// far inside it (dielectrics 1 to 4, metals' n 0.05 to 5 and k up to 10 in the visible).

inline constexpr double kMinEta = 1e-3; ///< relative index eta (the real part for a conductor)
inline constexpr double kMaxEta = 1e3;
inline constexpr double kMaxK = 1e3; ///< extinction coefficient k in [0, kMaxK]
/// F0 in [0, kMaxF0]: the reflectance at normal incidence of the largest index (0.996008), so
/// the exact forms' index from F0 (ior_from_f0) is always in range.
inline constexpr double kMaxF0 = f0_from_ior(kMaxEta);
inline constexpr double kMaxF90 = 1.0;  ///< Schlick's F90 in [0, kMaxF90]
inline constexpr double kMaxTint = 1.0; ///< F82-tint's tint in [0, kMaxTint]

namespace detail {
inline std::string range_number(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.7g", v);
    return buf;
}
inline void check_range(double v, double lo, double hi, std::string_view field, const char* range) {
    if (!(v >= lo && v <= hi)) throw glance::Error(std::string(field), range_number(v) + " is outside " + range);
}
} // namespace detail

/// Throws glance::Error("<field>: <value> is outside [0.001, 1000]") unless eta is in range
/// (NaN included). field names the parameter as the caller's structs do ("ior", "f0").
inline void check_eta(double eta, std::string_view field = "ior") {
    detail::check_range(eta, kMinEta, kMaxEta, field, "[0.001, 1000]");
}
inline void check_k(double k, std::string_view field = "k") { detail::check_range(k, 0.0, kMaxK, field, "[0, 1000]"); }
inline void check_f0(double f0, std::string_view field = "f0") {
    detail::check_range(f0, 0.0, kMaxF0, field, "[0, 0.996008] (F0 of the largest index, 1000)");
}
inline void check_f90(double f90, std::string_view field = "f90") { detail::check_range(f90, 0.0, kMaxF90, field, "[0, 1]"); }
/// F82-tint's tint, in [0, 1].
inline void check_tint(double tint, std::string_view field = "tint") {
    detail::check_range(tint, 0.0, kMaxTint, field, "[0, 1]");
}

} // namespace glance::fresnel
