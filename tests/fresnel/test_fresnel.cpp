// Physics checks of glance/fresnel/fresnel.h against closed forms, identities and published values.
#include <glance/fresnel/fresnel.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>

namespace fr = glance::fresnel;

namespace {
constexpr double kPi = std::numbers::pi;
double deg(double d) { return d * kPi / 180.0; }

// An independent textbook form (Hecht, Optics, Eqs. 4.42–4.43 rewritten with Snell's law):
//   Rs = sin²(θi − θt) / sin²(θi + θt),  Rp = tan²(θi − θt) / tan²(θi + θt).
// Defined for 0 < θi < 90° away from TIR and for eta ≠ 1.
struct Angles { double s, p; };
Angles fresnel_from_angles(double theta_i, double eta) {
    const double theta_t = std::asin(std::sin(theta_i) / eta);
    const double s = std::sin(theta_i - theta_t) / std::sin(theta_i + theta_t);
    const double p = std::tan(theta_i - theta_t) / std::tan(theta_i + theta_t);
    return {s * s, p * p};
}
} // namespace

TEST(Fresnel, NormalIncidenceEqualsF0) {
    for (double eta : {1.01, 1.333, 1.5, 2.42, 3.0}) {
        const double f0 = fr::f0_from_ior(eta);
        EXPECT_NEAR(fr::dielectric(1.0, eta), f0, 1e-15) << eta;
        EXPECT_NEAR(fr::cook_torrance(1.0, eta), f0, 1e-15) << eta;
        EXPECT_NEAR(fr::schlick(f0, 1.0), f0, 1e-15) << eta;          // Schlick is exact at c = 1
        EXPECT_NEAR(fr::schlick_dielectric(1.0, eta), f0, 1e-15) << eta;
        const auto sp = fr::dielectric_sp(1.0, eta);
        EXPECT_NEAR(sp.s, sp.p, 1e-15) << "no plane of incidence at normal incidence";
    }
    EXPECT_NEAR(fr::f0_from_ior(1.5), 0.04, 1e-15);
}

TEST(Fresnel, GrazingIncidenceIsOne) {
    for (double eta : {1.01, 1.333, 1.5, 2.42}) {
        EXPECT_NEAR(fr::dielectric(0.0, eta), 1.0, 1e-12) << eta;
        EXPECT_NEAR(fr::cook_torrance(0.0, eta), 1.0, 1e-12) << eta;
        EXPECT_NEAR(fr::schlick(fr::f0_from_ior(eta), 0.0), 1.0, 1e-12) << eta;
        EXPECT_NEAR(fr::conductor(0.0, eta, 0.0), 1.0, 1e-12) << eta;
    }
}

TEST(Fresnel, BrewsterAngleZeroesP) {
    const double theta_b = std::atan(1.5); // 56.31°
    EXPECT_NEAR(theta_b * 180.0 / kPi, 56.3099, 1e-4);
    const auto r = fr::dielectric_sp(std::cos(theta_b), 1.5);
    EXPECT_NEAR(r.p, 0.0, 1e-15);
    EXPECT_NEAR(r.s, 0.147929, 1e-6); // = (5/13)², as Mitsuba 3's test_fresnel gives; the note's "parallel to the surface"
    const auto rn = fr::dielectric_sp(std::cos(theta_b), 1.0, 1.5); // n1, n2 overload
    EXPECT_DOUBLE_EQ(rn.s, r.s);
    EXPECT_DOUBLE_EQ(rn.p, r.p);
}

TEST(Fresnel, PolarizedValuesMatchReferenceTable) {
    // n = 1.5 from outside: θ, Rs, Rp (Hecht, Optics, Eqs. 4.42–4.43, evaluated independently in
    // double precision; Rs at Brewster's angle as Mitsuba 3's test_fresnel).
    const double table[][3] = {{30, 0.057796, 0.025249}, {45, 0.092013, 0.008466}, {60, 0.176571, 0.001802},
                               {75, 0.399356, 0.106765}, {80, 0.538595, 0.236814}, {85, 0.732345, 0.493254},
                               {89, 0.939472, 0.868898}};
    for (const auto& row : table) {
        const auto r = fr::dielectric_sp(std::cos(deg(row[0])), 1.5);
        EXPECT_NEAR(r.s, row[1], 1e-6) << row[0];
        EXPECT_NEAR(r.p, row[2], 1e-6) << row[0];
    }
}

TEST(Fresnel, ExactAgreesWithIndependentAngleForm) {
    for (double eta : {0.6, 0.75, 1.2, 1.5, 2.42})
        for (double t = 1.0; t < 89.5; t += 2.0) {
            const double ti = deg(t);
            if (std::sin(ti) / eta >= 1.0) continue; // TIR: the angle form is undefined
            const Angles ref = fresnel_from_angles(ti, eta);
            const auto r = fr::dielectric_sp(std::cos(ti), eta);
            EXPECT_NEAR(r.s, ref.s, 1e-12) << eta << " " << t;
            EXPECT_NEAR(r.p, ref.p, 1e-12) << eta << " " << t;
        }
}

TEST(Fresnel, CookTorranceEqualsExactUnpolarized) {
    double worst = 0.0;
    for (double eta = 1.01; eta <= 3.0 + 1e-9; eta += 0.01)
        for (int i = 0; i <= 1000; ++i) {
            const double c = i / 1000.0;
            worst = std::max(worst, std::abs(fr::cook_torrance(c, eta) - fr::dielectric(c, eta)));
        }
    EXPECT_LT(worst, 1e-12);
    // From the denser side too, TIR included.
    for (double eta : {1 / 1.5, 1 / 1.333})
        for (int i = 0; i <= 1000; ++i) EXPECT_NEAR(fr::cook_torrance(i / 1000.0, eta), fr::dielectric(i / 1000.0, eta), 1e-12);
}

TEST(Fresnel, ReflectanceStaysInUnitInterval) {
    for (double eta : {0.3, 0.5, 1 / 1.5, 0.99, 1.0, 1.01, 1.5, 2.42, 4.0})
        for (int i = -1000; i <= 1000; ++i) {
            const double c = i / 1000.0;
            for (double f : {fr::dielectric(c, eta), fr::cook_torrance(c, eta), fr::schlick_dielectric(c, eta),
                             fr::dielectric_sp(c, eta).s, fr::dielectric_sp(c, eta).p}) {
                EXPECT_GE(f, 0.0) << eta << " " << c;
                EXPECT_LE(f, 1.0) << eta << " " << c;
            }
        }
    for (double k : {0.0, 0.5, 2.7, 7.8})
        for (double eta : {0.14, 0.35, 1.5, 2.0})
            for (int i = 0; i <= 200; ++i) {
                const auto r = fr::conductor_sp(i / 200.0, eta, k);
                EXPECT_GE(r.s, 0.0);
                EXPECT_LE(r.s, 1.0 + 1e-12);
                EXPECT_GE(r.p, 0.0);
                EXPECT_LE(r.p, 1.0 + 1e-12);
            }
}

TEST(Fresnel, TotalInternalReflectionFromCriticalAngle) {
    const double eta = 1.0 / 1.5; // glass to air
    const double critical = std::asin(eta); // asin(1/n) = 41.81°
    EXPECT_NEAR(critical * 180.0 / kPi, 41.81, 0.01);
    for (double t = critical + 1e-9; t < kPi / 2; t += 0.01) {
        EXPECT_EQ(fr::dielectric(std::cos(t), eta), 1.0) << t;
        EXPECT_EQ(fr::cook_torrance(std::cos(t), eta), 1.0) << t;
        EXPECT_EQ(fr::schlick_dielectric(std::cos(t), eta), 1.0) << t;
        EXPECT_TRUE(fr::is_tir(std::cos(t), eta));
        EXPECT_NEAR(fr::conductor(std::cos(t), eta, 0.0), 1.0, 1e-12) << t;
    }
    const double below = std::cos(critical - 0.01);
    EXPECT_LT(fr::dielectric(below, eta), 1.0);
    EXPECT_FALSE(fr::is_tir(below, eta));
    // Mitsuba 3's test_fresnel value from inside at 10°: R = ½(0.190468² + 0.209494²) = 0.040083.
    EXPECT_NEAR(fr::dielectric(std::cos(deg(10)), eta), 0.040083, 1e-6);
}

TEST(Fresnel, NegativeCosineSwapsTheMedia) {
    for (double c : {0.1, 0.5, 0.9})
        for (double eta : {1.333, 1.5}) {
            EXPECT_DOUBLE_EQ(fr::dielectric(-c, eta), fr::dielectric(c, 1.0 / eta));
            EXPECT_DOUBLE_EQ(fr::cook_torrance(-c, eta), fr::cook_torrance(c, 1.0 / eta));
            EXPECT_DOUBLE_EQ(fr::schlick_dielectric(-c, eta), fr::schlick_dielectric(c, 1.0 / eta));
        }
}

TEST(Fresnel, IndexMatchedInterfaceReflectsNothing) {
    for (double c : {0.0, 0.3, 1.0}) {
        EXPECT_EQ(fr::dielectric(c, 1.0), 0.0);
        EXPECT_EQ(fr::cook_torrance(c, 1.0), 0.0);
    }
}

TEST(Fresnel, SnellsLawForRefractedCosine) {
    for (double eta : {1.333, 1.5, 0.8})
        for (double t = 0.0; t < 89.0; t += 5.0) {
            const double ci = std::cos(deg(t));
            if (fr::is_tir(ci, eta)) {
                EXPECT_EQ(fr::refracted_cos(ci, eta), 0.0);
                continue;
            }
            const double ct = fr::refracted_cos(ci, eta);
            EXPECT_NEAR(std::sin(deg(t)), eta * std::sqrt(1.0 - ct * ct), 1e-12); // n1 sin θi = n2 sin θt
        }
}

TEST(Fresnel, F0AndIorAreInverse) {
    for (double eta : {1.0, 1.2, 1.5, 2.42, 4.0}) EXPECT_NEAR(fr::ior_from_f0(fr::f0_from_ior(eta)), eta, 1e-12);
    static_assert(fr::f0_from_ior(1.5f) > 0.0399f && fr::f0_from_ior(1.5f) < 0.0401f, "constexpr for float");
    static_assert(fr::schlick(0.04, 1.0) == 0.04);
}

TEST(Fresnel, SchlickEdgeControlUsesReflectanceAt90) {
    // glance's F90 is the reflectance at 90°: F = F0 + (F90 − F0)(1 − c)^5.
    EXPECT_DOUBLE_EQ(fr::schlick(0.04, 0.5, 0.0), 0.5);
    EXPECT_DOUBLE_EQ(fr::schlick(0.04, 0.5, 1.0), 0.04);
    EXPECT_DOUBLE_EQ(fr::schlick(0.04, 1.0, 0.3), fr::schlick(0.04, 0.3));
    // The note's printed F0 + F90(1 − c)^5 would exceed F90 at grazing incidence:
    EXPECT_GT(0.04 + 0.5 * 1.0, fr::schlick(0.04, 0.5, 0.0));
}

TEST(Fresnel, SchlickLargestErrorForGlassIsNear85Degrees) {
    double worst = -1.0, at = 0.0;
    for (int i = 0; i <= 90000; ++i) {
        const double t = deg(i / 1000.0);
        const double err = fr::schlick(0.04, std::cos(t)) - fr::dielectric(std::cos(t), 1.5);
        if (err > worst) {
            worst = err;
            at = i / 1000.0;
        }
    }
    EXPECT_NEAR(worst, 0.0357, 0.0005); // the exact closed forms: +0.0357 at 85.0°
    EXPECT_NEAR(at, 85.0, 0.5);
}

TEST(Fresnel, ConductorWithoutAbsorptionIsTheDielectric) {
    for (double eta = 1.01; eta <= 3.0; eta += 0.07)
        for (int i = 1; i <= 100; ++i) {
            const double c = i / 100.0;
            const auto a = fr::conductor_sp(c, eta, 0.0);
            const auto b = fr::dielectric_sp(c, eta);
            EXPECT_NEAR(a.s, b.s, 1e-12);
            EXPECT_NEAR(a.p, b.p, 1e-12);
        }
}

TEST(Fresnel, ConductorMatchesMetalReferenceValues) {
    // pbrt-v4 src/pbrt/util/spectrum.cpp metal tables (Au, Ag, Cu, Al) at 650/550/450 nm: n, k,
    // F0 and the exact F at cos θ = 1/7 (the F82 angle), evaluated independently.
    struct Row { double n, k, f0, f82; };
    for (const Row& r : {Row{0.168, 3.138, 0.940, 0.955}, Row{0.350, 2.714, 0.848, 0.904}, Row{1.508, 1.879, 0.386, 0.646},
                         Row{0.959, 6.687, 0.921, 0.868}, Row{0.958, 2.577, 0.634, 0.769}}) {
        EXPECT_NEAR(fr::conductor(1.0, r.n, r.k), r.f0, 1e-3);
        EXPECT_NEAR(fr::conductor_f0(r.n, r.k), r.f0, 1e-3);
        EXPECT_NEAR(fr::conductor(1.0 / 7.0, r.n, r.k), r.f82, 1e-3);
    }
}

TEST(Fresnel, FloatInstantiationTracksDouble) {
    for (int i = 0; i <= 100; ++i) {
        const float c = float(i) / 100.0f;
        EXPECT_NEAR(fr::dielectric(c, 1.5f), fr::dielectric(double(c), 1.5), 1e-6);
        EXPECT_NEAR(fr::cook_torrance(c, 1.5f), fr::dielectric(double(c), 1.5), 1e-5);
        EXPECT_NEAR(fr::conductor(c, 0.35f, 2.714f), fr::conductor(double(c), 0.35, 2.714), 1e-5);
    }
}

TEST(Fresnel, SchlickDielectricWithF90OneIsTheTwoArgumentForm) {
    // Bit for bit, every angle from either side (0° to 180° in 0.01° steps), float and double.
    long compared = 0;
    for (const double eta : {0.6667, 1.0, 1.5, 2.4})
        for (int i = 0; i <= 18000; ++i) {
            const double c = std::cos(deg(i / 100.0));
            const double d2 = fr::schlick_dielectric(c, eta), d3 = fr::schlick_dielectric(c, eta, 1.0);
            const float f2 = fr::schlick_dielectric(float(c), float(eta)),
                        f3 = fr::schlick_dielectric(float(c), float(eta), 1.0f);
            EXPECT_EQ(std::bit_cast<std::uint64_t>(d2), std::bit_cast<std::uint64_t>(d3)) << eta << " " << c;
            EXPECT_EQ(std::bit_cast<std::uint32_t>(f2), std::bit_cast<std::uint32_t>(f3)) << eta << " " << c;
            ++compared;
        }
    EXPECT_EQ(compared, 4 * 18001);
}

TEST(Fresnel, SchlickDielectricF90IsTheGrazingValueAndTirStaysOne) {
    const double f0 = fr::f0_from_ior(1.5);
    EXPECT_DOUBLE_EQ(fr::schlick_dielectric(0.0, 1.5, 0.5), 0.5); // from outside: F90 at 90°
    EXPECT_DOUBLE_EQ(fr::schlick_dielectric(1.0, 1.5, 0.5), f0);  // F0 at normal incidence
    EXPECT_DOUBLE_EQ(fr::schlick_dielectric(-1.0, 1.5, 0.5), f0); // and from inside
    const double critical = std::asin(1.0 / 1.5);
    for (double t = critical + 1e-9; t < kPi / 2; t += 0.01)
        EXPECT_EQ(fr::schlick_dielectric(std::cos(t), 1.0 / 1.5, 0.5), 1.0) << t;
    // Just inside the critical angle the transmitted cosine is near 0: F tends to F90 there.
    EXPECT_NEAR(fr::schlick_dielectric(std::cos(critical - 1e-9), 1.0 / 1.5, 0.5), 0.5, 1e-3);
}

TEST(Fresnel, F82TintAtItsAngleIsTintTimesSchlick) {
    const double cbar = fr::kF82Cos;
    EXPECT_NEAR(std::acos(cbar) * 180.0 / kPi, 81.787, 1e-3);
    for (const double f0 : {0.02, 0.04, 0.386, 0.634, 0.94, 0.99})
        for (const double tint : {0.0, 0.25, 0.5, 0.9, 1.0}) {
            EXPECT_NEAR(fr::f82_tint(f0, tint, cbar), tint * fr::schlick(f0, cbar), 1e-15) << f0 << " " << tint;
            const float ff = fr::f82_tint(float(f0), float(tint), float(cbar));
            EXPECT_NEAR(ff, float(tint) * fr::schlick(float(f0), float(cbar)), 1e-6f) << f0 << " " << tint;
        }
}

TEST(Fresnel, F82TintWithTintOneIsSchlick) {
    for (const double f0 : {0.0, 0.04, 0.5, 0.94})
        for (int i = -1000; i <= 1000; ++i) {
            const double c = i / 1000.0;
            EXPECT_EQ(fr::f82_tint(f0, 1.0, c), fr::schlick(f0, c)) << f0 << " " << c;
            EXPECT_EQ(fr::f82_tint(float(f0), 1.0f, float(c)), fr::schlick(float(f0), float(c))) << f0 << " " << c;
        }
    EXPECT_DOUBLE_EQ(fr::f82_tint(0.9, 0.5, 1.0), 0.9); // the dip is 0 at normal incidence
    EXPECT_DOUBLE_EQ(fr::f82_tint(0.9, 0.5, 0.0), 1.0); // and at grazing incidence
    EXPECT_NO_THROW(fr::check_tint(0.0));
    EXPECT_NO_THROW(fr::check_tint(1.0));
    EXPECT_THROW(fr::check_tint(1.01), glance::Error);
    EXPECT_THROW(fr::check_tint(std::nan("")), glance::Error);
}

namespace {
// Metals (n, k) at 650, 550, 450 nm.
struct Metal {
    const char* name;
    double n[3], k[3];
};
constexpr Metal kMetals[] = {
    {"gold", {0.168, 0.350, 1.508}, {3.138, 2.714, 1.879}},
    {"silver", {0.139, 0.125, 0.152}, {4.129, 3.340, 2.470}},
    {"copper", {0.217, 0.958, 1.166}, {3.638, 2.577, 2.394}},
    {"aluminium", {1.475, 0.959, 0.618}, {7.794, 6.687, 5.469}},
};
double cos_at(int i) { return std::cos(deg(i / 100.0)); } // 0° .. 90° in 0.01° steps

double schlick_max_error(double n, double k) {
    double worst = 0.0;
    for (int i = 0; i <= 9000; ++i)
        worst =
            std::max(worst, std::abs(fr::schlick(fr::conductor_f0(n, k), cos_at(i)) - fr::conductor(cos_at(i), n, k)));
    return worst;
}
double f82_squared_error(double n, double k, double tint) {
    double sum = 0.0;
    for (int i = 0; i <= 9000; ++i) {
        const double e = fr::f82_tint(fr::conductor_f0(n, k), tint, cos_at(i)) - fr::conductor(cos_at(i), n, k);
        sum += e * e;
    }
    return sum;
}
} // namespace

TEST(Fresnel, F82FitIsCloserToMetalsThanSchlick) {
    for (const Metal& m : kMetals)
        for (int ch = 0; ch < 3; ++ch) {
            const fr::F82Fit fit = fr::f82_fit(m.n[ch], m.k[ch]);
            EXPECT_EQ(fr::f82_tint_fit(m.n[ch], m.k[ch]), fit.tint);
            EXPECT_GE(fit.tint, 0.0);
            EXPECT_LE(fit.tint, 1.0);
            EXPECT_LT(fit.max_abs_error, schlick_max_error(m.n[ch], m.k[ch]))
                << m.name << " channel " << ch << " tint " << fit.tint;
            EXPECT_GE(fit.at_deg, 0.0);
            EXPECT_LE(fit.at_deg, 90.0);
        }
}

TEST(Fresnel, F82FitMinimisesTheSquaredError) {
    for (const Metal& m : kMetals)
        for (int ch = 0; ch < 3; ++ch) {
            const double n = m.n[ch], k = m.k[ch], tint = fr::f82_tint_fit(n, k);
            const double at_fit = f82_squared_error(n, k, tint);
            for (const double other : {tint - 0.01, tint + 0.01}) {
                if (other < 0.0 || other > 1.0) continue; // the fit is clamped to [0, 1]
                EXPECT_LT(at_fit, f82_squared_error(n, k, other)) << m.name << " channel " << ch << " tint " << tint;
            }
        }
}
