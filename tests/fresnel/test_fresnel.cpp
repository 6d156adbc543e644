// Physics checks of glance/fresnel.h against closed forms, identities and published values.
#include <glance/fresnel.h>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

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
    EXPECT_NEAR(r.s, 0.147929, 1e-6); // = (5/13)², ANCHORS C.1; the note's "parallel to the surface"
    const auto rn = fr::dielectric_sp(std::cos(theta_b), 1.0, 1.5); // n1, n2 overload
    EXPECT_DOUBLE_EQ(rn.s, r.s);
    EXPECT_DOUBLE_EQ(rn.p, r.p);
}

TEST(Fresnel, PolarizedValuesMatchReferenceTable) {
    // ANCHORS C.1, n = 1.5 from outside: θ, Rs, Rp.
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
    // Mitsuba's inside value at 10° (ANCHORS C.1): R = 0.040083.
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
    EXPECT_NEAR(worst, 0.0357, 0.0005); // ANCHORS C.1: +0.0357 at 85.0°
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
    // ANCHORS C.2 (pbrt-v4 metal tables): metal, n, k, F0, F(82°).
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

TEST(Fresnel, BatchFormsEqualTheScalarOnes) {
    std::vector<float> c(1001), exact(1001), schlick(1001);
    for (int i = 0; i <= 1000; ++i) c[i] = float(i) / 1000.0f;
    for (float eta : {1.5f, 1.333f, 1.0f / 1.5f, 1.0f}) {
        fr::dielectric_batch(c.data(), eta, exact.data(), c.size());
        for (int i = 0; i <= 1000; ++i) EXPECT_NEAR(exact[i], fr::dielectric(c[i], eta), 1e-5f) << eta << " " << c[i]; // float rounding, steep near TIR
    }
    for (float eta : {1.5f, 1.0f / 1.5f, 1.0f}) {
        fr::cook_torrance_batch(c.data(), eta, exact.data(), c.size());
        for (int i = 1; i <= 1000; ++i) EXPECT_NEAR(exact[i], fr::cook_torrance(c[i], eta), 1e-5f) << eta << " " << c[i];
    }
    fr::conductor_batch(c.data(), 0.35f, 2.714f, exact.data(), c.size());
    for (int i = 0; i <= 1000; ++i) EXPECT_NEAR(exact[i], fr::conductor(c[i], 0.35f, 2.714f), 1e-5f) << c[i];
    fr::schlick_batch(c.data(), 0.04f, schlick.data(), c.size());
    for (int i = 0; i <= 1000; ++i) EXPECT_FLOAT_EQ(schlick[i], fr::schlick(0.04f, c[i]));
}
