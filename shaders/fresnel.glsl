// glance/shaders/fresnel.glsl -- every Fresnel form of include/glance/fresnel/fresnel.h and the model
// registry's dispatch of include/glance/fresnel/fresnel_model.h, in GLSL 3.30 core (and GLSL ES 3.00).
// Concatenated after version_330.glsl (or version_300es.glsl) and constants.glsl (FRESNEL_MODEL_*). Same names,
// arguments, conventions and edge cases as the C++; tests/gl checks every form against it.
//
// Conventions (all functions):
//   cos_i  cosine of the angle of incidence, dot(N, V), with N on the side the light arrives from
//          when cos_i > 0. cos_i < 0 means arrival from the other side: eta is inverted, as in
//          pbrt-v4 FrDielectric. Inputs are clamped to [-1, 1].
//   eta    relative index n2/n1 (transmitted side over incident side). eta > 1: entering a
//          denser medium (air to glass, 1.5); eta < 1: leaving it, with total internal
//          reflection (TIR) past the critical angle asin(eta).
//   s      E perpendicular to the plane of incidence (TE): the note's "polarized parallel to
//          the surface". pbrt's r_perp.
//   p      E in the plane of incidence (TM). pbrt's r_parl. Zero at Brewster's angle atan(eta).
//
// The C++ chooses each edge case with select(mask, a, b) so that SIMD batches share the form;
// select() below is its scalar version, so each function reads as its C++ twin. Both operands
// of a select are evaluated and the discarded one may be inf or NaN (e.g. sqrt of a negative
// g^2 at TIR, which GLSL leaves undefined): only the chosen value is used.

/// a where m, else b: the scalar select of fresnel.h.
float select(bool m, float a, float b) { return m ? a : b; }

float clamp_cos(float c) { return select(c < -1.0, -1.0, select(c > 1.0, 1.0, c)); }

/// Reflectance for each linear polarization.
struct Polarized {
    float s; ///< E perpendicular to the plane of incidence (the note's "parallel to the surface")
    float p; ///< E in the plane of incidence; 0 at Brewster's angle
};

/// The incidence seen from the side the light arrives from: cos_i clamped to [-1, 1], and for
/// cos_i < 0 the media swapped, cos negated and eta inverted (as pbrt-v4 FrDielectric).
struct Incidence {
    float cos; ///< in [0, 1] (or -0)
    float eta; ///< transmitted side over incident side, as seen from there
};
Incidence incidence(float cos_i, float eta) {
    float c = clamp_cos(cos_i);
    bool from_inside = c < 0.0;
    return Incidence(select(from_inside, -c, c), select(from_inside, 1.0 / eta, eta));
}

/// cos theta_t of the refracted ray by Snell's law, sin theta_t = sin theta_i / eta, for cos_i >= 0.
/// Returns 0 at and past the critical angle (TIR: no refracted ray); is_tir() says which.
float refracted_cos(float cos_i, float eta) {
    float c = clamp_cos(cos_i);
    float sin2_t = (1.0 - c * c) / (eta * eta);
    return select(sin2_t >= 1.0, 0.0, sqrt(1.0 - sin2_t));
}

/// True where light arriving at cos_i >= 0 onto relative index eta is totally reflected.
bool is_tir(float cos_i, float eta) {
    float c = clamp_cos(cos_i);
    return (1.0 - c * c) >= eta * eta;
}

/// Exact dielectric reflectance per polarization (Born & Wolf, Principles of Optics, Sec. 1.5.2;
/// Hecht, Optics, Eqs. 4.42-4.43), with n1 = 1, n2 = eta:
///   r_s = (cos_i - eta cos_t) / (cos_i + eta cos_t),  r_p = (eta cos_i - cos_t) / (eta cos_i + cos_t)
/// and R = r^2. TIR gives {1, 1}; eta = 1 gives {0, 0}.
Polarized dielectric_sp(float cos_i, float eta) {
    Incidence in_ = incidence(cos_i, eta);
    float c = in_.cos, n = in_.eta;
    float ct = refracted_cos(c, n);
    float rs = (c - n * ct) / (c + n * ct);
    float rp = (n * c - ct) / (n * c + ct);
    bool matched = n == 1.0; // index-matched: no interface
    bool tir = is_tir(c, n);
    // The C++'s lambda reflectance(r), written out for s and p.
    return Polarized(select(matched, 0.0, select(tir, 1.0, rs * rs)), select(matched, 0.0, select(tir, 1.0, rp * rp)));
}

/// The same with the two indices given: n1 on the incident side, n2 on the transmitted side.
Polarized dielectric_sp(float cos_i, float n1, float n2) { return dielectric_sp(cos_i, n2 / n1); }

/// Exact unpolarized dielectric reflectance, (s + p) / 2.
float dielectric(float cos_i, float eta) {
    Polarized r = dielectric_sp(cos_i, eta);
    return 0.5 * (r.s + r.p);
}
float dielectric(float cos_i, float n1, float n2) { return dielectric(cos_i, n2 / n1); }

/// Cook & Torrance 1982, "A Reflectance Model for Computer Graphics", Eq. (closed Fresnel form):
///   F = 1/2 (g-c)^2/(g+c)^2 * (1 + (c(g+c)-1)^2 / (c(g-c)+1)^2),  g = sqrt(eta^2 + c^2 - 1).
/// Olano's note prints g = n^2 + c^2 - 1 without the square root: a typo. With the root the form is
/// algebraically the exact unpolarized reflectance. g^2 <= 0 is TIR: 1. eta = 1 gives 0.
/// Near the critical angle g^2 cancels, and a GLSL compiler may sum it in another order than the
/// C++ (no `precise` before GLSL 4.00; Mesa adds c^2 + (n^2 - 1)): there the two differ by up to
/// ~1e-2, each about as far from the exact value (docs/GLSL.md).
float cook_torrance(float cos_i, float eta) {
    Incidence in_ = incidence(cos_i, eta);
    float c = in_.cos, n = in_.eta;
    float g2 = n * n + c * c - 1.0;
    float g = sqrt(g2); // undefined where g^2 < 0, which is TIR: discarded below
    float a = (g - c) / (g + c);
    float b = (c * (g + c) - 1.0) / (c * (g - c) + 1.0);
    float f = 0.5 * a * a * (1.0 + b * b);
    return select(n == 1.0, 0.0, select(g2 <= 0.0, 1.0, f));
}

/// Reflectance at normal incidence: F0 = ((n1 - n2)/(n1 + n2))^2 = ((eta - 1)/(eta + 1))^2.
float f0_from_ior(float eta) {
    float r = (eta - 1.0) / (eta + 1.0);
    return r * r;
}
/// The inverse of f0_from_ior on the branch eta >= 1: eta = (1 + sqrt(F0))/(1 - sqrt(F0)). F0 < 1.
float ior_from_f0(float f0) {
    float r = sqrt(f0);
    return (1.0 + r) / (1.0 - r);
}

float pow5(float x) {
    float x2 = x * x;
    return x2 * x2 * x;
}

/// Schlick with edge control: F = F0 + (F90 - F0)(1 - c)^5, where F90 is the reflectance at
/// 90 deg (Filament F_Schlick(f0, f90, VoH); three.js). Olano's note prints F0 + F90(1 - c)^5,
/// which is the same only if its F90 means F90 - F0. c = |cos_i|.
float schlick(float f0, float f90, float cos_i) {
    float c = abs(clamp_cos(cos_i));
    return f0 + (f90 - f0) * pow5(1.0 - c);
}

/// Schlick 1994, "An Inexpensive BRDF Model for Physically-based Rendering", Eq. 24:
///   F = F0 + (1 - F0)(1 - c)^5, with c = |cos_i|: the form above with F90 = 1.
float schlick(float f0, float cos_i) { return schlick(f0, 1.0, cos_i); }

/// Schlick for a dielectric interface of relative index eta, F0 = f0_from_ior(eta), with edge
/// control F90 as schlick(f0, f90, c). Leaving a denser medium (eta < 1) the approximation is
/// made in the denser medium, so it uses the transmitted cosine and returns 1 (total
/// reflection, whatever F90) past the critical angle, as Mitsuba 3 calc_schlick does.
float schlick_dielectric(float cos_i, float eta, float f90) {
    Incidence in_ = incidence(cos_i, eta);
    bool leaving = in_.eta < 1.0;
    bool tir = is_tir(in_.cos, in_.eta);
    float c = select(leaving, refracted_cos(in_.cos, in_.eta), in_.cos);
    return select(leaving && tir, 1.0, schlick(f0_from_ior(in_.eta), f90, c));
}
/// The same with F90 = 1 (Schlick's own form).
float schlick_dielectric(float cos_i, float eta) { return schlick_dielectric(cos_i, eta, 1.0); }

/// Exact reflectance of a conductor with complex relative index eta + i*k, per polarization.
/// Closed real form of the complex Fresnel equations (Born & Wolf Sec. 14.2; written out in
/// S. Lagarde, "Memo on Fresnel equations", 2013): with s^2 = 1 - c^2,
///   a^2 + b^2 = sqrt((eta^2 - k^2 - s^2)^2 + 4 eta^2 k^2),  a = sqrt((a^2 + b^2 + eta^2 - k^2 - s^2)/2)
///   Rs = (a^2+b^2 - 2ac + c^2) / (a^2+b^2 + 2ac + c^2)
///   Rp = Rs * (c^2(a^2+b^2) - 2a c s^2 + s^4) / (c^2(a^2+b^2) + 2a c s^2 + s^4)
/// With k = 0 this is dielectric_sp (including TIR for eta < 1). cos_i is taken as |cos_i|:
/// a conductor is opaque, so light always arrives from outside. The numerators are evaluated
/// as sums of squares, (a - c)^2 + b^2 and (ac - s^2)^2 + b^2c^2, so both stay in [0, 1].
Polarized conductor_sp(float cos_i, float eta, float k) {
    float c = abs(clamp_cos(cos_i));
    float c2 = c * c;
    float s2 = 1.0 - c2;
    float t0 = eta * eta - k * k - s2;
    float a2b2 = sqrt(t0 * t0 + 4.0 * eta * eta * k * k);
    float a2 = 0.5 * (a2b2 + t0);
    float b2h = 0.5 * (a2b2 - t0);
    float a = sqrt(select(a2 > 0.0, a2, 0.0));
    float b2 = select(b2h > 0.0, b2h, 0.0);
    float rs_den = (a + c) * (a + c) + b2;
    float rs = select(rs_den > 0.0, ((a - c) * (a - c) + b2) / rs_den, 1.0);
    float ac = a * c, b2c2 = b2 * c2;
    float rp_den = (ac + s2) * (ac + s2) + b2c2;
    float rp = select(rp_den > 0.0, rs * (((ac - s2) * (ac - s2) + b2c2) / rp_den), 1.0);
    return Polarized(rs, rp);
}

/// Exact unpolarized conductor reflectance (one call per RGB channel).
float conductor(float cos_i, float eta, float k) {
    Polarized r = conductor_sp(cos_i, eta, k);
    return 0.5 * (r.s + r.p);
}

/// Reflectance at normal incidence of a conductor: ((eta - 1)^2 + k^2) / ((eta + 1)^2 + k^2).
float conductor_f0(float eta, float k) {
    return ((eta - 1.0) * (eta - 1.0) + k * k) / ((eta + 1.0) * (eta + 1.0) + k * k);
}

// ---- F82-tint ------------------------------------------------------------------------------
// N. Hoffman, "Fresnel Equations Considered Harmful", Eurographics Workshop on Material
// Appearance Modeling 2019: Schlick with a dip near grazing, set by the reflectance at
// theta_bar = acos(1/7) ~ 81.79 deg ("82 deg"):
//   F(c) = Schlick(F0, c) - a * c (1 - c)^6,   a = Schlick(F0, c_bar) (1 - tint) / (c_bar (1 - c_bar)^6),
// with c_bar = cos theta_bar = 1/7, so F(c_bar) = tint * Schlick(F0, c_bar). The metal Fresnel of the Adobe
// Standard Material (Kutz, Hasan, Edmondson 2021) and of OpenPBR Surface.

/// c_bar = cos theta_bar of F82-tint: theta_bar = acos(1/7) ~ 81.79 deg.
const float kF82Cos = 1.0 / 7.0;

/// The dip's shape, c (1 - c)^6 with c = |cos_i|: 0 at 0 deg and 90 deg, largest at c = 1/7 (theta_bar).
float f82_dip(float cos_i) {
    float c = abs(clamp_cos(cos_i));
    return c * pow5(1.0 - c) * (1.0 - c);
}

/// Hoffman's a: the weight of the dip that brings F(c_bar) to tint * Schlick(F0, c_bar).
float f82_weight(float f0, float tint) {
    float cbar = kF82Cos;
    return schlick(f0, cbar) * (1.0 - tint) / f82_dip(cbar);
}

/// F82-tint reflectance, F = Schlick(F0, c) - a * c (1 - c)^6, clamped to [0, 1] (for small tints
/// the difference goes below 0 just past theta_bar). tint = 1 is Schlick; c = |cos_i| as schlick.
float f82_tint(float f0, float tint, float cos_i) {
    float f = schlick(f0, cos_i) - f82_weight(f0, tint) * f82_dip(cos_i);
    return select(f < 0.0, 0.0, select(f > 1.0, 1.0, f));
}

// ---- The model registry (include/glance/fresnel/fresnel_model.h) ------------------------------------
// The ids of glance::FresnelModel, FRESNEL_MODEL_CONSTANT ... FRESNEL_MODEL_F82_TINT, are
// int(glance::FresnelModel::X): constants.glsl, generated from the C++ at build time, defines them.

/// What the light meets, per RGB channel (650, 550, 450 nm). A dielectric uses channel 0 only.
/// glance::Interface, filled from it as is (dielectric_interface, conductor_interface, ...).
struct Interface {
    bool conductor;
    bool f0_given; ///< a dielectric given by F0 alone: Schlick takes F0 as given
    vec3 eta;      ///< relative index n_inside / n_outside (real part, conductors)
    vec3 k;        ///< extinction coefficient (conductors)
    vec3 f0;       ///< reflectance at normal incidence, from eta and k
};

/// A choice resolved against a surface (glance::FresnelParams, from resolve_fresnel).
struct FresnelParams {
    int model; ///< FRESNEL_MODEL_*
    Interface surface;
    vec3 param; ///< K, F90 or the F82 tint per channel (unused by the others)
};

/// One channel of a surface (glance::ChannelInterface<float>).
struct ChannelInterface {
    bool conductor;
    bool f0_given;
    float eta, k, f0;
};

/// F of one channel for c = N V (the model's dispatch, written once). Models that do not apply
/// to the surface are refused by resolve_fresnel on the host.
float reflectance(int model, float param, ChannelInterface s, float c) {
    switch (model) {
    case FRESNEL_MODEL_CONSTANT: return param;
    case FRESNEL_MODEL_EXACT:
    case FRESNEL_MODEL_CONDUCTOR: return s.conductor ? conductor(c, s.eta, s.k) : dielectric(c, s.eta);
    case FRESNEL_MODEL_COOK_TORRANCE: return cook_torrance(c, s.eta);
    case FRESNEL_MODEL_SCHLICK:
        // A conductor's or a given F0 is used as it is; a dielectric's index also decides the
        // side (below eta = 1 the transmitted cosine, and TIR).
        return s.conductor || s.f0_given ? schlick(s.f0, param, c) : schlick_dielectric(c, s.eta, param);
    case FRESNEL_MODEL_F82_TINT: return f82_tint(s.f0, param, c);
    }
    return 0.0;
}

/// s and p parts for the polarized models (FRESNEL_MODEL_POLARIZED_MASK, the registry's
/// ModelInfo::polarized: exact, conductor); {F, F} for the others.
Polarized reflectance_sp(int model, float param, ChannelInterface s, float c) {
    if (((FRESNEL_MODEL_POLARIZED_MASK >> model) & 1) != 0)
        return s.conductor ? conductor_sp(c, s.eta, s.k) : dielectric_sp(c, s.eta);
    float f = reflectance(model, param, s, c);
    return Polarized(f, f);
}

ChannelInterface channel(Interface s, int i) { return ChannelInterface(s.conductor, s.f0_given, s.eta[i], s.k[i], s.f0[i]); }

/// p with what a program fixed at compile time put in place of its fields: defining
/// GLANCE_FRESNEL_MODEL (a FRESNEL_MODEL_* value), GLANCE_FRESNEL_CONDUCTOR and
/// GLANCE_FRESNEL_F0_GIVEN (0 or 1) before these files promises that every FresnelParams passed
/// here has those values, and lets the compiler drop every other form. Drivers that run both
/// sides of a branch under a mask (Mesa's llvmpipe does, per SIMD batch) then pay for one form
/// only, not for all six. Without the defines, p as it is.
FresnelParams specialised(FresnelParams p) {
#ifdef GLANCE_FRESNEL_MODEL
    p.model = GLANCE_FRESNEL_MODEL;
    p.surface.conductor = GLANCE_FRESNEL_CONDUCTOR != 0;
    p.surface.f0_given = GLANCE_FRESNEL_F0_GIVEN != 0;
#endif
    return p;
}

/// F per channel for c = N V; a dielectric's three channels are one value.
vec3 reflectance(FresnelParams p, float c) {
    if (p.model == FRESNEL_MODEL_CONSTANT) return p.param;
    if (!p.surface.conductor) return vec3(reflectance(p.model, p.param.x, channel(p.surface, 0), c));
    vec3 f;
    for (int i = 0; i < 3; ++i) f[i] = reflectance(p.model, p.param[i], channel(p.surface, i), c);
    return f;
}

/// R_s and R_p per channel for c = N V (fresnel_model.h's reflectance_sp of FresnelParams).
void reflectance_sp(FresnelParams p, float c, out vec3 rs, out vec3 rp) {
    for (int i = 0; i < 3; ++i) {
        Polarized ch = reflectance_sp(p.model, p.param[i], channel(p.surface, i), c);
        rs[i] = ch.s;
        rp[i] = ch.p;
    }
}
