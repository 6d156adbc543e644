// Cost per element of each Fresnel form over an array of cosines (scalar float), with each
// form's time printed as a ratio to Schlick measured in the same run.
#include <glance/fresnel.h>

#include "ratio_reporter.h"

#include <benchmark/benchmark.h>

#include <cstdio>
#include <string>
#include <vector>

namespace fr = glance::fresnel;

namespace {
constexpr int kN = 4096;

std::vector<float> cosines() {
    std::vector<float> c(kN);
    for (int i = 0; i < kN; ++i) c[i] = float(i) / float(kN - 1);
    return c;
}

template <class Fn> void run(benchmark::State& state, Fn fn) {
    const std::vector<float> c = cosines();
    std::vector<float> out(kN);
    for (auto _ : state) {
        for (int i = 0; i < kN; ++i) out[i] = fn(c[i]);
        benchmark::DoNotOptimize(out.data());
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(state.iterations() * kN);
}

void Schlick(benchmark::State& s) { run(s, [](float c) { return fr::schlick(0.04f, c); }); }
void SchlickDielectric(benchmark::State& s) { run(s, [](float c) { return fr::schlick_dielectric(c, 1.5f); }); }
void Exact(benchmark::State& s) { run(s, [](float c) { return fr::dielectric(c, 1.5f); }); }
void CookTorrance(benchmark::State& s) { run(s, [](float c) { return fr::cook_torrance(c, 1.5f); }); }
void Conductor(benchmark::State& s) { run(s, [](float c) { return fr::conductor(c, 0.35f, 2.714f); }); }
template <class Fn> void run_batch(benchmark::State& state, Fn batch) {
    const std::vector<float> c = cosines();
    std::vector<float> out(kN);
    for (auto _ : state) {
        batch(c.data(), out.data(), out.size());
        benchmark::DoNotOptimize(out.data());
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(state.iterations() * kN);
}
void SchlickBatch(benchmark::State& s) {
    run_batch(s, [](const float* c, float* out, std::size_t n) { fr::schlick_batch(c, 0.04f, out, n); });
}
void ExactBatch(benchmark::State& s) {
    run_batch(s, [](const float* c, float* out, std::size_t n) { fr::dielectric_batch(c, 1.5f, out, n); });
}
void CookTorranceBatch(benchmark::State& s) {
    run_batch(s, [](const float* c, float* out, std::size_t n) { fr::cook_torrance_batch(c, 1.5f, out, n); });
}
void ConductorBatch(benchmark::State& s) {
    run_batch(s, [](const float* c, float* out, std::size_t n) { fr::conductor_batch(c, 0.35f, 2.714f, out, n); });
}
BENCHMARK(SchlickBatch);
BENCHMARK(CookTorranceBatch);
BENCHMARK(ConductorBatch);
BENCHMARK(ExactBatch);
BENCHMARK(Schlick);
BENCHMARK(SchlickDielectric);
BENCHMARK(Exact);
BENCHMARK(CookTorrance);
BENCHMARK(Conductor);

} // namespace

int main(int argc, char** argv) {
    return run_with_ratios(argc, argv, "Schlick", "scalar Schlick", [](const RatioReporter& r) {
        if (r.ns("ExactBatch") > 0 && r.ns("SchlickBatch") > 0)
            std::printf("exact batch / Schlick batch: %.2fx\n", r.ns("ExactBatch") / r.ns("SchlickBatch"));
    });
}
