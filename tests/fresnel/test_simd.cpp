// The Fresnel templates on the SIMD batch type glance::simd::Float<N>: lane i equals the scalar
// float form on lane i's inputs bit for bit, for every form, with lanes that mix TIR and not,
// eta = 1 and not, and arrival from either side in one batch.
#include <glance/fresnel/fresnel.h>
#include <glance/fresnel/simd.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

namespace fr = glance::fresnel;
namespace simd = glance::simd;

namespace {

struct Inputs {
    std::vector<float> cos, eta, k, f0, f90;
};

// Every cosine of the sweep against every eta, with k, f0 and F90 varied alongside, shuffled so
// that neighbouring lanes differ.
Inputs inputs() {
    std::vector<float> cosines;
    for (int i = -200; i <= 200; ++i) cosines.push_back(float(i) / 200.0f);
    for (const float c : {0.0f, -0.0f, std::numeric_limits<float>::denorm_min(), 1e-30f, std::nextafter(1.0f, 0.0f),
                          std::nextafter(-1.0f, 0.0f), 1.0f / 7.0f, 1.5f, -2.0f})
        cosines.push_back(c);
    const std::vector<float> etas = {1.0f,
                                     std::nextafter(1.0f, 2.0f),
                                     std::nextafter(1.0f, 0.0f),
                                     0.6667f,
                                     1.0f / 1.5f,
                                     1.5f,
                                     2.4f,
                                     0.001f,
                                     1000.0f,
                                     0.2f,
                                     5.0f};
    const std::vector<float> ks = {0.0f, 0.5f, 2.714f, 1000.0f}, f0s = {0.0f, 0.04f, 0.94f, float(fr::kMaxF0)},
                             f90s = {0.0f, 0.5f, 1.0f};
    Inputs in;
    std::size_t j = 0;
    for (const float c : cosines)
        for (const float eta : etas) {
            in.cos.push_back(c);
            in.eta.push_back(eta);
            in.k.push_back(ks[j % ks.size()]);
            in.f0.push_back(f0s[(j / 2) % f0s.size()]);
            in.f90.push_back(f90s[(j / 3) % f90s.size()]);
            ++j;
        }
    std::vector<std::size_t> order(j);
    for (std::size_t i = 0; i < j; ++i) order[i] = i;
    std::shuffle(order.begin(), order.end(), std::mt19937(7));
    Inputs shuffled;
    for (const std::size_t i : order) {
        shuffled.cos.push_back(in.cos[i]);
        shuffled.eta.push_back(in.eta[i]);
        shuffled.k.push_back(in.k[i]);
        shuffled.f0.push_back(in.f0[i]);
        shuffled.f90.push_back(in.f90[i]);
    }
    return shuffled;
}

// Runs one form, a generic lambda of (cos, eta, k, f0, f90), on Float<N> over all inputs and on
// float lane by lane, and counts the lanes whose bits differ.
template <int N, class Form> void expect_lanes_equal_scalar(const char* name, Form form) {
    using F = simd::Float<N>;
    const Inputs in = inputs();
    long differ = 0;
    for (std::size_t i = 0; i + N <= in.cos.size(); i += N) {
        const F batch =
            form(F::load(&in.cos[i]), F::load(&in.eta[i]), F::load(&in.k[i]), F::load(&in.f0[i]), F::load(&in.f90[i]));
        for (int l = 0; l < N; ++l) {
            const std::size_t j = i + l;
            const float scalar = form(in.cos[j], in.eta[j], in.k[j], in.f0[j], in.f90[j]);
            if (std::bit_cast<std::uint32_t>(batch[l]) == std::bit_cast<std::uint32_t>(scalar)) continue;
            if (++differ <= 5)
                ADD_FAILURE() << name << " on Float<" << N << ">(cos " << in.cos[j] << ", eta " << in.eta[j] << ", k "
                              << in.k[j] << ", f0 " << in.f0[j] << ", f90 " << in.f90[j] << "): " << batch[l]
                              << " vs scalar " << scalar;
        }
    }
    EXPECT_EQ(differ, 0) << name << " on Float<" << N << ">";
}

template <int N> void every_form_equals_the_scalar_one() {
    // The masks as values: is_tir through select.
    expect_lanes_equal_scalar<N>("is_tir", [](auto c, auto eta, auto, auto, auto) {
        using T = decltype(c);
        using fr::select; // the scalar one; Float<N>'s is found by ADL
        return select(fr::is_tir(c, eta), T(1), T(0));
    });
    expect_lanes_equal_scalar<N>("clamp_cos", [](auto c, auto, auto, auto, auto) { return fr::clamp_cos(c); });
    expect_lanes_equal_scalar<N>("pow5", [](auto c, auto, auto, auto, auto) { return fr::pow5(c); });
    expect_lanes_equal_scalar<N>("refracted_cos",
                                 [](auto c, auto eta, auto, auto, auto) { return fr::refracted_cos(c, eta); });
    expect_lanes_equal_scalar<N>("dielectric_sp.s",
                                 [](auto c, auto eta, auto, auto, auto) { return fr::dielectric_sp(c, eta).s; });
    expect_lanes_equal_scalar<N>("dielectric_sp.p",
                                 [](auto c, auto eta, auto, auto, auto) { return fr::dielectric_sp(c, eta).p; });
    expect_lanes_equal_scalar<N>("dielectric_sp(n1, n2).s", [](auto c, auto eta, auto, auto, auto) {
        return fr::dielectric_sp(c, eta, eta * eta).s;
    });
    expect_lanes_equal_scalar<N>("dielectric",
                                 [](auto c, auto eta, auto, auto, auto) { return fr::dielectric(c, eta); });
    expect_lanes_equal_scalar<N>("dielectric(n1, n2)",
                                 [](auto c, auto eta, auto, auto, auto) { return fr::dielectric(c, eta, eta * eta); });
    expect_lanes_equal_scalar<N>("cook_torrance",
                                 [](auto c, auto eta, auto, auto, auto) { return fr::cook_torrance(c, eta); });
    expect_lanes_equal_scalar<N>("f0_from_ior", [](auto, auto eta, auto, auto, auto) { return fr::f0_from_ior(eta); });
    expect_lanes_equal_scalar<N>("ior_from_f0", [](auto, auto, auto, auto f0, auto) { return fr::ior_from_f0(f0); });
    expect_lanes_equal_scalar<N>("schlick", [](auto c, auto, auto, auto f0, auto) { return fr::schlick(f0, c); });
    expect_lanes_equal_scalar<N>("schlick(f0, f90)",
                                 [](auto c, auto, auto, auto f0, auto f90) { return fr::schlick(f0, f90, c); });
    expect_lanes_equal_scalar<N>("schlick_dielectric",
                                 [](auto c, auto eta, auto, auto, auto) { return fr::schlick_dielectric(c, eta); });
    expect_lanes_equal_scalar<N>("schlick_dielectric(f90)", [](auto c, auto eta, auto, auto, auto f90) {
        return fr::schlick_dielectric(c, eta, f90);
    });
    expect_lanes_equal_scalar<N>("conductor_sp.s",
                                 [](auto c, auto eta, auto k, auto, auto) { return fr::conductor_sp(c, eta, k).s; });
    expect_lanes_equal_scalar<N>("conductor_sp.p",
                                 [](auto c, auto eta, auto k, auto, auto) { return fr::conductor_sp(c, eta, k).p; });
    expect_lanes_equal_scalar<N>("conductor",
                                 [](auto c, auto eta, auto k, auto, auto) { return fr::conductor(c, eta, k); });
    expect_lanes_equal_scalar<N>("conductor_f0",
                                 [](auto, auto eta, auto k, auto, auto) { return fr::conductor_f0(eta, k); });
    // f90 stands in for the tint.
    expect_lanes_equal_scalar<N>("f82_tint",
                                 [](auto c, auto, auto, auto f0, auto tint) { return fr::f82_tint(f0, tint, c); });
}

} // namespace

TEST(Simd, EveryFormOnFloat4EqualsTheScalarFormLaneByLane) { every_form_equals_the_scalar_one<4>(); }
TEST(Simd, EveryFormOnFloat8EqualsTheScalarFormLaneByLane) { every_form_equals_the_scalar_one<8>(); }
TEST(Simd, EveryFormOnFloat16EqualsTheScalarFormLaneByLane) { every_form_equals_the_scalar_one<16>(); }

TEST(Simd, BatchOperationsAreTheScalarOnes) {
    using F = simd::Float<4>;
    const float a[4] = {-0.0f, 1.5f, -2.0f, 4.0f}, b[4] = {0.0f, 2.0f, -2.0f, 1.0f};
    const F x = F::load(a), y = F::load(b);
    const auto lt = x < y, eq = x == y;
    float out[4];
    select(lt | eq, x, y).store(out);
    for (int i = 0; i < 4; ++i) {
        EXPECT_EQ(lt[i], a[i] < b[i]);
        EXPECT_EQ((!lt)[i], !(a[i] < b[i]));
        EXPECT_EQ((lt & eq)[i], a[i] < b[i] && a[i] == b[i]);
        EXPECT_EQ(std::bit_cast<std::uint32_t>(out[i]),
                  std::bit_cast<std::uint32_t>(a[i] < b[i] || a[i] == b[i] ? a[i] : b[i]));
        EXPECT_EQ(std::bit_cast<std::uint32_t>(min(x, y)[i]), std::bit_cast<std::uint32_t>(std::min(a[i], b[i])));
        EXPECT_EQ(std::bit_cast<std::uint32_t>(max(x, y)[i]), std::bit_cast<std::uint32_t>(std::max(a[i], b[i])));
        EXPECT_EQ(abs(x)[i], std::abs(a[i]));
        EXPECT_EQ(sqrt(y)[i] == sqrt(y)[i], b[i] >= 0.0f); // NaN for the negative lane
        EXPECT_EQ(std::bit_cast<std::uint32_t>((x / (y + F(1.0f)) - x * y + -x)[i]),
                  std::bit_cast<std::uint32_t>(a[i] / (b[i] + 1.0f) - a[i] * b[i] + -a[i]))
            << i;
    }
    EXPECT_EQ(std::bit_cast<std::uint32_t>(F(-0.0f)[2]), std::bit_cast<std::uint32_t>(-0.0f));
}
