// The Fresnel parameter ranges of glance/fresnel/fresnel.h: over them every form returns a finite value
// in [0, 1] (float and double, cos_i from -1 to 1 including 0 and denormals), the stable
// conductor numerators keep today's values, and every entry point refuses what lies outside.
#include "glance/fresnel/fresnel.h"
#include "glance/fresnel/materials.h"
#include "glance/render/render.h"
#include "support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace fr = glance::fresnel;

namespace {

template <class T> std::vector<T> log_spaced(double lo, double hi, int n) {
    std::vector<T> v;
    for (int i = 0; i <= n; ++i) v.push_back(T(lo * std::pow(hi / lo, double(i) / n)));
    return v;
}

template <class T> std::vector<T> etas() {
    std::vector<T> v = log_spaced<T>(fr::kMinEta, fr::kMaxEta, 120);
    for (T e : {T(fr::kMinEta), T(fr::kMaxEta), T(1), std::nextafter(T(1), T(2)), std::nextafter(T(1), T(0)), T(1.5), T(0.6667)})
        v.push_back(e);
    return v;
}

template <class T> std::vector<T> ks() {
    std::vector<T> v = log_spaced<T>(1e-9, fr::kMaxK, 30);
    v.push_back(T(0));
    v.push_back(T(fr::kMaxK));
    return v;
}

// 0, the smallest denormal, 1e-30, ... 1, and the same negated (arrival from the other side).
template <class T> std::vector<T> cosines() {
    std::vector<T> v = log_spaced<T>(1e-37, 1.0, 80);
    for (T c : {T(0), std::numeric_limits<T>::denorm_min(), T(1e-30), T(1e-20), std::nextafter(T(1), T(0)), T(1)}) v.push_back(c);
    const std::size_t n = v.size();
    for (std::size_t i = 0; i < n; ++i) v.push_back(-v[i]);
    return v;
}

template <class T> bool unit(T v) { return std::isfinite(v) && v >= T(0) && v <= T(1); }

template <class T> void sweep_all_forms() {
    const std::vector<T> cs = cosines<T>(), es = etas<T>(), kk = ks<T>();
    long failures = 0;
    const auto expect_unit = [&](T v, const char* form, T c, T eta, T k) {
        if (unit(v)) return;
        if (++failures <= 20) ADD_FAILURE() << form << "(cos " << c << ", eta " << eta << ", k " << k << ") = " << v;
    };
    for (const T eta : es)
        for (const T c : cs) {
            const auto d = fr::dielectric_sp(c, eta);
            expect_unit(d.s, "dielectric_sp.s", c, eta, T(0));
            expect_unit(d.p, "dielectric_sp.p", c, eta, T(0));
            expect_unit(fr::dielectric(c, eta), "dielectric", c, eta, T(0));
            expect_unit(fr::cook_torrance(c, eta), "cook_torrance", c, eta, T(0));
            expect_unit(fr::schlick_dielectric(c, eta), "schlick_dielectric", c, eta, T(0));
            expect_unit(fr::schlick(fr::f0_from_ior(eta), c), "schlick", c, eta, T(0));
            for (const T f0 : {T(0), T(fr::kMaxF0)})
                for (const T f90 : {T(0), T(1)}) expect_unit(fr::schlick(f0, f90, c), "schlick(f0, f90)", c, f0, f90);
            for (const T f90 : {T(0), T(0.5), T(1)})
                expect_unit(fr::schlick_dielectric(c, eta, f90), "schlick_dielectric(f90)", c, eta, f90);
            for (const T f0 : {T(0), fr::f0_from_ior(eta), T(fr::kMaxF0)})
                for (const T tint : {T(0), T(0.5), T(1)})
                    expect_unit(fr::f82_tint(f0, tint, c), "f82_tint", c, f0, tint);
            for (const T k : kk) {
                const auto m = fr::conductor_sp(c, eta, k);
                expect_unit(m.s, "conductor_sp.s", c, eta, k);
                expect_unit(m.p, "conductor_sp.p", c, eta, k);
                expect_unit(fr::conductor(c, eta, k), "conductor", c, eta, k);
                expect_unit(fr::conductor_f0(eta, k), "conductor_f0", c, eta, k);
                expect_unit(fr::f82_tint(fr::conductor_f0(eta, k), T(0), c), "f82_tint(conductor_f0)", c, eta, k);
            }
        }
    EXPECT_EQ(failures, 0);
}

// conductor_sp as it was before its numerators became sums of squares.
fr::Polarized<double> conductor_sp_before(double cos_i, double eta, double k) {
    const double c = std::abs(fr::clamp_cos(cos_i)), c2 = c * c, s2 = 1.0 - c2;
    const double t0 = eta * eta - k * k - s2;
    const double a2b2 = std::sqrt(t0 * t0 + 4.0 * eta * eta * k * k);
    const double a2 = 0.5 * (a2b2 + t0), a = std::sqrt(a2 > 0.0 ? a2 : 0.0);
    const double t1 = a2b2 + c2, t2 = 2.0 * a * c;
    const double rs = t1 + t2 > 0.0 ? (t1 - t2) / (t1 + t2) : 1.0;
    const double t3 = c2 * a2b2 + s2 * s2, t4 = t2 * s2;
    const double rp = t3 + t4 > 0.0 ? rs * (t3 - t4) / (t3 + t4) : 1.0;
    return {rs, rp};
}

} // namespace

TEST(FresnelRange, EveryFormIsFiniteAndInTheUnitIntervalInFloat) { sweep_all_forms<float>(); }
TEST(FresnelRange, EveryFormIsFiniteAndInTheUnitIntervalInDouble) { sweep_all_forms<double>(); }

TEST(FresnelRange, StableConductorKeepsTheValuesOfTheFormerFormula) {
    // To 1e-12 relative; plus 1e-14 absolute where the former difference of sums cancelled
    // (eta near 1, k near 0, F near 0: there it could even go negative).
    double worst = 0.0;
    for (const double eta : etas<double>())
        for (const double k : ks<double>())
            for (int i = 0; i <= 100; ++i) {
                const double c = i / 100.0;
                const auto before = conductor_sp_before(c, eta, k), now = fr::conductor_sp(c, eta, k);
                for (const auto& [b, n] : {std::pair{before.s, now.s}, std::pair{before.p, now.p}}) {
                    const double tol = 1e-12 * std::abs(b) + 1e-14;
                    if (std::abs(n - b) > tol) ADD_FAILURE() << "eta " << eta << " k " << k << " cos " << c << ": " << b << " -> " << n;
                    worst = std::max(worst, std::abs(n - b));
                }
            }
    EXPECT_LT(worst, 1e-14);
    // k = 0 is still the dielectric, TIR included.
    for (const double eta : {0.6667, 1.5, 1000.0})
        for (int i = 0; i <= 20; ++i) {
            const double c = i / 20.0;
            EXPECT_NEAR(fr::conductor(c, eta, 0.0), fr::dielectric(c, eta), 1e-12) << eta << " " << c;
        }
}

TEST(FresnelRange, SchlickTakesTheCosineOnEitherSide) {
    for (const double c : {0.0, 0.3, 1.0}) {
        EXPECT_EQ(fr::schlick(0.04, -c), fr::schlick(0.04, c));
        EXPECT_EQ(fr::schlick(0.04, 0.7, -c), fr::schlick(0.04, 0.7, c));
    }
    EXPECT_DOUBLE_EQ(fr::schlick(0.04, 0.3), 0.04 + 0.96 * std::pow(0.7, 5)); // unchanged for c >= 0
}

TEST(FresnelRange, IndexFromTheLargestF0IsInRange) {
    EXPECT_NEAR(fr::kMaxF0, 0.996008, 1e-6);
    EXPECT_NEAR(fr::ior_from_f0(fr::kMaxF0), fr::kMaxEta, 1e-6);
    const float eta = fr::ior_from_f0(float(fr::kMaxF0));
    EXPECT_TRUE(std::isfinite(eta));
    EXPECT_NEAR(eta, 1000.0f, 0.5f);
}

TEST(FresnelRange, ChecksAcceptTheEdgesAndNameTheFieldOutside) {
    EXPECT_NO_THROW(fr::check_eta(fr::kMinEta));
    EXPECT_NO_THROW(fr::check_eta(fr::kMaxEta));
    EXPECT_NO_THROW(fr::check_k(0.0));
    EXPECT_NO_THROW(fr::check_k(fr::kMaxK));
    EXPECT_NO_THROW(fr::check_f0(0.0));
    EXPECT_NO_THROW(fr::check_f0(fr::kMaxF0));
    EXPECT_NO_THROW(fr::check_f90(1.0));
    const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
    for (const double bad : {0.0, -1.0, 9.99e-4, 1000.001, 1e155, inf, nan}) {
        const std::string m = test::error_of([&] { fr::check_eta(bad); });
        EXPECT_EQ(m.rfind("ior: ", 0), 0u) << bad << ": " << m;
        EXPECT_NE(m.find("[0.001, 1000]"), std::string::npos) << m;
    }
    for (const double bad : {-1e-9, 1000.5, 1e308, nan}) EXPECT_EQ(test::error_of([&] { fr::check_k(bad); }).rfind("k: ", 0), 0u) << bad;
    for (const double bad : {-0.1, 0.997, 1.0, nan}) EXPECT_EQ(test::error_of([&] { fr::check_f0(bad); }).rfind("f0: ", 0), 0u) << bad;
    for (const double bad : {-0.1, 1.5, nan}) EXPECT_EQ(test::error_of([&] { fr::check_f90(bad); }).rfind("f90: ", 0), 0u) << bad;
    EXPECT_EQ(test::error_of([] { fr::check_eta(2e3, "--ior"); }).rfind("--ior: 2000 is outside", 0), 0u);
}

TEST(FresnelRange, NamedMaterialsLieInside) {
    for (const glance::OpticalMaterial& m : glance::optical_materials()) {
        if (!m.conductor) {
            EXPECT_NO_THROW(fr::check_eta(m.ior)) << m.name;
            continue;
        }
        for (int i = 0; i < 3; ++i) {
            EXPECT_NO_THROW(fr::check_eta(m.eta[i])) << m.name;
            EXPECT_NO_THROW(fr::check_k(m.k[i])) << m.name;
        }
    }
}
