// Prints, after Google Benchmark's own table, each benchmark's time per element and its ratio to
// a baseline measured in the same run. Benchmarks report elements with SetItemsProcessed.
#pragma once

#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <string>
#include <utility>

class RatioReporter : public benchmark::ConsoleReporter {
  public:
    RatioReporter(std::string baseline, std::string what) : baseline_(std::move(baseline)), what_(std::move(what)) {}
    void ReportRuns(const std::vector<Run>& runs) override {
        for (const Run& r : runs)
            if (r.run_type == Run::RT_Iteration && r.counters.count("items_per_second"))
                ns_[r.benchmark_name()] = 1e9 / r.counters.at("items_per_second");
        ConsoleReporter::ReportRuns(runs);
    }
    void Finalize() override {
        ConsoleReporter::Finalize();
        const auto base = ns_.find(baseline_);
        if (base == ns_.end()) return;
        std::printf("\nper element, ratio to %s (same run):\n", what_.c_str());
        for (const auto& [name, ns] : ns_) std::printf("  %-24s %9.3f ns  %7.2fx\n", name.c_str(), ns, ns / base->second);
    }
    /// Time per element of a benchmark of this run, or 0 if it did not run.
    double ns(const std::string& name) const { return ns_.count(name) ? ns_.at(name) : 0.0; }

  private:
    std::string baseline_, what_;
    std::map<std::string, double> ns_;
};

/// main() for a benchmark program that reports ratios to baseline.
inline int run_with_ratios(int argc, char** argv, const char* baseline, const char* what, void (*after)(const RatioReporter&) = nullptr) {
    benchmark::Initialize(&argc, argv);
    RatioReporter reporter(baseline, what);
    benchmark::RunSpecifiedBenchmarks(&reporter);
    if (after) after(reporter);
    benchmark::Shutdown();
    return 0;
}
