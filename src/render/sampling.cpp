// Where in a pixel each sample lies (glance/render/plan.h): deterministic per pixel, so an image does
// not depend on the thread count or the tile order.
#include "glance/render/plan.h"

#include <cmath>
#include <utility>

namespace glance {

namespace {
float to_unit(std::uint32_t x) { return float(x >> 8) * (1.0f / 16777216.0f); } // 24 bits to [0, 1)

// The shared pattern's seeds: its jitter unseeded, its n-rooks rows shuffled from this constant.
constexpr std::uint32_t kSharedJitterSeed = 0u, kSharedRowSeed = 0x51ed27u;
} // namespace

// PCG-style integer hash (M. O'Neill, "PCG: A Family of Simple Fast Space-Efficient Statistically
// Good Algorithms for Random Number Generation", 2014; the "pcg_hash" variant of Jarzynski &
// Olano, "Hash Functions for GPU Rendering", JCGT 9(3), 2020).
std::uint32_t pcg_hash(std::uint32_t v) {
    const std::uint32_t state = v * 747796405u + 2891336453u;
    const std::uint32_t word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
    return (word >> 22u) ^ word;
}

std::uint32_t pixel_seed(int px, int py) { return pcg_hash(std::uint32_t(py) * 65599u + std::uint32_t(px)); }

void shuffle_rows(std::uint32_t seed, std::vector<int>& perm) {
    const int n = int(perm.size());
    for (int k = 0; k < n; ++k) perm[std::size_t(k)] = k;
    for (int k = n - 1; k > 0; --k)
        std::swap(perm[std::size_t(k)], perm[pcg_hash(seed + std::uint32_t(k)) % std::uint32_t(k + 1)]);
}

glm::vec2 stratified(int k, int n, std::uint32_t seed, const std::vector<int>& perm) {
    if (n == 1) return {0.5f, 0.5f};
    const float jx = to_unit(pcg_hash(seed ^ (std::uint32_t(k) * 2u + 1u)));
    const float jy = to_unit(pcg_hash(seed ^ (std::uint32_t(k) * 2u + 2u) * 0x9e3779b9u));
    const int root = int(std::lround(std::sqrt(float(n))));
    if (root * root == n) return {(float(k % root) + jx) / float(root), (float(k / root) + jy) / float(root)};
    return {(float(k) + jx) / float(n), (float(perm[std::size_t(k)]) + jy) / float(n)};
}

std::vector<glm::vec2> shared_pattern(int n) {
    std::vector<int> perm(std::size_t(n > 0 ? n : 0));
    shuffle_rows(kSharedRowSeed, perm);
    std::vector<glm::vec2> out;
    for (int k = 0; k < n; ++k) out.push_back(stratified(k, n, kSharedJitterSeed, perm));
    return out;
}

} // namespace glance
