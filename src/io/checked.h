// Internal to the io module: checked arithmetic for numbers that come from a file: every offset, stride and count that a
// format declares goes through these before it indexes memory (docs/RELIABILITY.md). Each
// returns nullopt or false where the exact result does not fit, instead of wrapping.
#pragma once

#include <cmath>
#include <cstdint>
#include <optional>

namespace glance::checked {

inline std::optional<std::uint64_t> add(std::uint64_t a, std::uint64_t b) {
    std::uint64_t r = 0;
    if (__builtin_add_overflow(a, b, &r)) return std::nullopt;
    return r;
}

inline std::optional<std::uint64_t> mul(std::uint64_t a, std::uint64_t b) {
    std::uint64_t r = 0;
    if (__builtin_mul_overflow(a, b, &r)) return std::nullopt;
    return r;
}

/// The end of `count` elements of `elem` bytes, `stride` apart, starting at `offset`:
/// offset + (count − 1)·stride + elem, or offset when count is 0; nullopt on overflow.
inline std::optional<std::uint64_t> span_end(std::uint64_t offset, std::uint64_t count, std::uint64_t stride,
                                             std::uint64_t elem) {
    if (count == 0) return offset;
    const auto steps = mul(count - 1, stride);
    if (!steps) return std::nullopt;
    const auto start_of_last = add(offset, *steps);
    if (!start_of_last) return std::nullopt;
    return add(*start_of_last, elem);
}

/// Whether those elements lie inside [0, length).
inline bool span_fits(std::uint64_t offset, std::uint64_t count, std::uint64_t stride, std::uint64_t elem,
                      std::uint64_t length) {
    const auto end = span_end(offset, count, stride, elem);
    return end && *end <= length;
}

/// A number read from text (JSON holds doubles) as an exact whole number in [0, max], or nullopt
/// for a negative, fractional, non-finite or too large value.
inline std::optional<std::uint64_t> whole(double v, std::uint64_t max = std::uint64_t(1) << 53) {
    if (!(v >= 0.0) || !(v <= double(max)) || std::floor(v) != v) return std::nullopt;
    const auto u = static_cast<std::uint64_t>(v);
    if (u > max) return std::nullopt;
    return u;
}

} // namespace glance::checked
