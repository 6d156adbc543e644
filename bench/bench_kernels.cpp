// The environment and shading kernels: a bilinear lookup, the light search with SH projection
// (an Environment's construction), and one 16×16 tile of shading. Each prints its time per
// element and its ratio to a plain memory pass over the same data in the same run.
#include <glance/env/env.h>
#include <glance/render/render.h>

#include "ratio_reporter.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

namespace {
constexpr int kTile = 16 * 16;

std::vector<glm::vec3> directions(int n) {
    std::vector<glm::vec3> d(n);
    for (int i = 0; i < n; ++i) { // a Fibonacci sphere: evenly spread directions
        const float y = 1.0f - 2.0f * (float(i) + 0.5f) / float(n), r = std::sqrt(1.0f - y * y);
        const float phi = float(i) * 2.39996323f;
        d[i] = {r * std::cos(phi), y, r * std::sin(phi)};
    }
    return d;
}

const glance::Environment& environment() {
    static const glance::Environment env(glance::make_default_environment());
    return env;
}

void Baseline_SumDirections(benchmark::State& state) { // the yardstick: touch the same data
    const std::vector<glm::vec3> d = directions(kTile);
    for (auto _ : state) {
        glm::vec3 sum(0.0f);
        for (const glm::vec3& v : d) sum += v;
        benchmark::DoNotOptimize(sum);
    }
    state.SetItemsProcessed(state.iterations() * kTile);
}

void EnvLookup(benchmark::State& state) {
    const glance::Environment& env = environment();
    const std::vector<glm::vec3> d = directions(kTile);
    for (auto _ : state) {
        glm::vec3 sum(0.0f);
        for (const glm::vec3& v : d) sum += env.radiance(v);
        benchmark::DoNotOptimize(sum);
    }
    state.SetItemsProcessed(state.iterations() * kTile);
}

void ShadeTile(benchmark::State& state) {
    const glance::Environment& env = environment();
    const glance::ShadingInputs in = glance::resolve_shading(glance::Look{}, env);
    const std::vector<glm::vec3> n = directions(kTile);
    const glm::vec3 view(0.0f, 0.0f, 1.0f);
    for (auto _ : state) {
        glm::vec3 sum(0.0f);
        for (const glm::vec3& v : n) {
            const glm::vec3 nrm = v.z < 0.0f ? -v : v;
            sum += glance::shade(in, nrm, view, env.radiance(glance::mirror_direction(nrm, view)), 1.0f);
        }
        benchmark::DoNotOptimize(sum);
    }
    state.SetItemsProcessed(state.iterations() * kTile);
}

void LightSearchAndSh(benchmark::State& state) { // per texel of a 1024×512 map
    const glance::Image map = glance::make_default_environment();
    for (auto _ : state) {
        const glance::Environment env(map);
        benchmark::DoNotOptimize(env.light().irradiance);
    }
    state.SetItemsProcessed(state.iterations() * std::int64_t(map.width) * map.height);
}

BENCHMARK(Baseline_SumDirections);
BENCHMARK(EnvLookup);
BENCHMARK(ShadeTile);
BENCHMARK(LightSearchAndSh)->Unit(benchmark::kMillisecond);

} // namespace

int main(int argc, char** argv) { return run_with_ratios(argc, argv, "Baseline_SumDirections", "summing the directions"); }
