// glance/fresnel/simd.h — a small SIMD batch type for the templates of glance/fresnel/fresnel.h.
//
// Float<N> holds N floats and computes on all of them at once; comparing two gives a Mask<N>,
// and select(mask, a, b) takes a's lane where the mask is set and b's elsewhere. This is the
// whole vocabulary the Fresnel forms use (they are written with select instead of branches, the
// pattern of Mitsuba 3's Dr.Jit), so each form instantiated with Float<N> runs the scalar
// formula on N inputs.
//
// Built on the GCC/Clang vector extensions (__attribute__((vector_size))): +, −, ×, ÷ and the
// comparisons are element-wise IEEE operations, sqrt is per lane and correctly rounded, and
// nothing is reassociated or approximated, so lane i of a form on Float<N> equals the scalar
// float form on lane i's inputs bit for bit (tests/fresnel/test_simd.cpp). That holds while the
// compiler does not fuse a·b + c into one FMA, which it may do in one and not the other: the
// x86-64 baseline has no FMA, and glance builds with -ffp-contract=off (CMakeLists.txt) so that
// a target that has one (-march=x86-64-v3, AArch64) keeps it too; a program of its own should too.
//
// kNativeLanes is the width of the target's registers: 4 on the x86-64 baseline (SSE2) and
// NEON, 8 with -mavx, 16 with -mavx512f. A wider batch is as exact but not faster: without
// AVX, GCC 12 compiles Float<8>'s comparisons lane by lane, with branches.
//
// Everything a template calls unqualified (select, sqrt, abs, min, max) is a free function here,
// found by argument-dependent lookup.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>

namespace glance::simd {

namespace detail {
// The vector types of N lanes. GCC does not apply a vector_size that depends on a template
// parameter, so each width is spelled out: 4 (SSE, NEON), 8 (AVX), 16 (AVX-512).
template <int N> struct Lanes;
template <> struct Lanes<4> {
    typedef float Float __attribute__((vector_size(16)));
    typedef std::int32_t Int __attribute__((vector_size(16)));
};
template <> struct Lanes<8> {
    typedef float Float __attribute__((vector_size(32)));
    typedef std::int32_t Int __attribute__((vector_size(32)));
};
template <> struct Lanes<16> {
    typedef float Float __attribute__((vector_size(64)));
    typedef std::int32_t Int __attribute__((vector_size(64)));
};
} // namespace detail

/// Lanes of one register of the target: Float<kNativeLanes> takes one instruction per operation.
inline constexpr int kNativeLanes =
#if defined(__AVX512F__)
    16;
#elif defined(__AVX__)
    8;
#else
    4;
#endif

/// The result of comparing two Float<N>: per lane all bits set (true) or none (false).
template <int N> struct Mask {
    using Vec = typename detail::Lanes<N>::Int;
    Vec v;

    bool operator[](int i) const { return v[i] != 0; }

    friend Mask operator&(Mask a, Mask b) { return {a.v & b.v}; }
    friend Mask operator|(Mask a, Mask b) { return {a.v | b.v}; }
    friend Mask operator!(Mask a) { return {~a.v}; }
};

/// N floats, N = 4, 8 or 16.
template <int N> struct Float {
    using Vec = typename detail::Lanes<N>::Float;
    static constexpr int size = N;
    Vec v;

    Float() = default;
    /// Every lane x (T(1), T(0.5) in the templates).
    explicit Float(float x) : v(x - Vec{}) {} // x − 0 is x, −0 and NaN included: one broadcast
    static Float of(const Vec& x) { // by reference: a 32-byte vector argument would change the ABI without AVX
        Float r;
        r.v = x;
        return r;
    }
    /// N consecutive floats from p (any alignment).
    static Float load(const float* p) {
        Float r;
        std::memcpy(&r.v, p, sizeof r.v);
        return r;
    }
    void store(float* p) const { std::memcpy(p, &v, sizeof v); }
    float operator[](int i) const { return v[i]; }

    friend Float operator+(Float a, Float b) { return of(a.v + b.v); }
    friend Float operator-(Float a, Float b) { return of(a.v - b.v); }
    friend Float operator*(Float a, Float b) { return of(a.v * b.v); }
    friend Float operator/(Float a, Float b) { return of(a.v / b.v); }
    friend Float operator-(Float a) { return of(-a.v); }

    friend Mask<N> operator<(Float a, Float b) { return {a.v < b.v}; }
    friend Mask<N> operator<=(Float a, Float b) { return {a.v <= b.v}; }
    friend Mask<N> operator>(Float a, Float b) { return {a.v > b.v}; }
    friend Mask<N> operator>=(Float a, Float b) { return {a.v >= b.v}; }
    friend Mask<N> operator==(Float a, Float b) { return {a.v == b.v}; }
    friend Mask<N> operator!=(Float a, Float b) { return {a.v != b.v}; }
};

/// a where m is set, b elsewhere.
template <int N> Float<N> select(Mask<N> m, Float<N> a, Float<N> b) { return Float<N>::of(m.v ? a.v : b.v); }

/// Lane by lane through an array, a loop the compilers turn into sqrtps and andps.
template <int N> Float<N> sqrt(Float<N> a) {
    float x[N];
    a.store(x);
    for (float& e : x) e = std::sqrt(e);
    return Float<N>::load(x);
}
template <int N> Float<N> abs(Float<N> a) {
    float x[N];
    a.store(x);
    for (float& e : x) e = std::abs(e);
    return Float<N>::load(x);
}
/// std::floor lane by lane, for |a| < 2^31 (a truncation, less one where it rounded up; NaN
/// gives −2^31, whose int32 is the scalar cast's on x86-64): SSE2 has no rounding instruction.
template <int N> Float<N> floor(Float<N> a) {
    using Int = typename detail::Lanes<N>::Int;
    const Float<N> t = Float<N>::of(__builtin_convertvector(__builtin_convertvector(a.v, Int), typename Float<N>::Vec));
    return select(a < t, t - Float<N>(1.0f), t);
}
/// Lane by lane int32 of a float by truncation (as the scalar cast on x86-64, NaN included).
template <int N> void to_int(Float<N> a, std::int32_t* out) {
    const auto i = __builtin_convertvector(a.v, typename detail::Lanes<N>::Int);
    std::memcpy(out, &i, sizeof i);
}
/// As std::min and std::max lane by lane: b < a ? b : a, and a < b ? b : a.
template <int N> Float<N> min(Float<N> a, Float<N> b) { return select(b < a, b, a); }
template <int N> Float<N> max(Float<N> a, Float<N> b) { return select(a < b, b, a); }

} // namespace glance::simd
