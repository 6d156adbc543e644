// Cost per element of each Fresnel form over an array of cosines, in float, with each form's time
// printed as a ratio to scalar Schlick measured in the same run. Each form is one template of
// glance/fresnel/fresnel.h, timed twice: on float, one cosine at a time (Schlick, Exact, ...), and on the
// SIMD batch glance::simd::Float<kLanes>, kLanes cosines at a time (SchlickBatch, ExactBatch, ...).
#include <glance/fresnel/fresnel.h>
#include <glance/fresnel/simd.h>

#include "ratio_reporter.h"

#include <benchmark/benchmark.h>

#include <cstdio>
#include <vector>

namespace fr = glance::fresnel;

namespace {
constexpr int kN = 4096;
constexpr int kLanes = glance::simd::kNativeLanes; // 4 on the x86-64 baseline (SSE2)
using Batch = glance::simd::Float<kLanes>;
static_assert(kN % kLanes == 0);

std::vector<float> cosines() {
    std::vector<float> c(kN);
    for (int i = 0; i < kN; ++i) c[i] = float(i) / float(kN - 1);
    return c;
}

// The forms, each a generic lambda called with float or with Batch.
constexpr auto kSchlick = [](auto c) { return fr::schlick(decltype(c)(0.04f), c); };
constexpr auto kSchlickDielectric = [](auto c) { return fr::schlick_dielectric(c, decltype(c)(1.5f)); };
constexpr auto kExact = [](auto c) { return fr::dielectric(c, decltype(c)(1.5f)); };
constexpr auto kCookTorrance = [](auto c) { return fr::cook_torrance(c, decltype(c)(1.5f)); };
constexpr auto kConductor = [](auto c) {
    using T = decltype(c);
    return fr::conductor(c, T(0.35f), T(2.714f));
};
constexpr auto kF82Tint = [](auto c) {
    using T = decltype(c);
    return fr::f82_tint(T(0.848f), T(0.98f), c);
};

template <class Form> void scalar(benchmark::State& state, Form form) {
    const std::vector<float> c = cosines();
    std::vector<float> out(kN);
    for (auto _ : state) {
        for (int i = 0; i < kN; ++i) out[i] = form(c[i]);
        benchmark::DoNotOptimize(out.data());
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(state.iterations() * kN);
}

template <class Form> void batch(benchmark::State& state, Form form) {
    const std::vector<float> c = cosines();
    std::vector<float> out(kN);
    for (auto _ : state) {
        for (int i = 0; i < kN; i += kLanes) form(Batch::load(&c[i])).store(&out[i]);
        benchmark::DoNotOptimize(out.data());
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(state.iterations() * kN);
}

void Schlick(benchmark::State& s) { scalar(s, kSchlick); }
void SchlickBatch(benchmark::State& s) { batch(s, kSchlick); }
void SchlickDielectric(benchmark::State& s) { scalar(s, kSchlickDielectric); }
void SchlickDielectricBatch(benchmark::State& s) { batch(s, kSchlickDielectric); }
void Exact(benchmark::State& s) { scalar(s, kExact); }
void ExactBatch(benchmark::State& s) { batch(s, kExact); }
void CookTorrance(benchmark::State& s) { scalar(s, kCookTorrance); }
void CookTorranceBatch(benchmark::State& s) { batch(s, kCookTorrance); }
void Conductor(benchmark::State& s) { scalar(s, kConductor); }
void ConductorBatch(benchmark::State& s) { batch(s, kConductor); }
void F82Tint(benchmark::State& s) { scalar(s, kF82Tint); }
void F82TintBatch(benchmark::State& s) { batch(s, kF82Tint); }

BENCHMARK(SchlickBatch);
BENCHMARK(SchlickDielectricBatch);
BENCHMARK(ExactBatch);
BENCHMARK(CookTorranceBatch);
BENCHMARK(ConductorBatch);
BENCHMARK(F82TintBatch);
BENCHMARK(Schlick);
BENCHMARK(SchlickDielectric);
BENCHMARK(Exact);
BENCHMARK(CookTorrance);
BENCHMARK(Conductor);
BENCHMARK(F82Tint);

} // namespace

int main(int argc, char** argv) {
    return run_with_ratios(argc, argv, "Schlick", "scalar Schlick", [](const RatioReporter& r) {
        if (r.ns("ExactBatch") > 0 && r.ns("SchlickBatch") > 0)
            std::printf("exact batch / Schlick batch: %.2fx\n", r.ns("ExactBatch") / r.ns("SchlickBatch"));
    });
}
