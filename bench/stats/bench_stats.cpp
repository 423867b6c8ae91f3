// Benchmarks of the statistics library. Run: bench_stats [--benchmark_filter=...]. One thread.
// The target: maximum-likelihood BE fit of 1e6 energies under 1 s on one core.
#include <benchmark/benchmark.h>

#include <vector>

#include "elaston/stats/stats.h"

namespace es = elaston::stats;

namespace {

const std::vector<double>& energies(double beta, double mu, std::size_t n, std::uint64_t seed) {
  static std::vector<std::vector<double>> cache;
  for (const auto& v : cache)
    if (v.size() == n + 2 && v[n] == beta && v[n + 1] == mu) return v;
  es::Rng rng(seed);
  auto e = es::sampleBoseEinstein(es::BoseEinsteinEnergy(beta, mu), n, rng);
  e.push_back(beta);  // key, stripped by the span below
  e.push_back(mu);
  cache.push_back(std::move(e));
  return cache.back();
}

std::span<const double> sample(double beta, double mu, std::size_t n) {
  return std::span<const double>(energies(beta, mu, n, 2024).data(), n);
}

void runMl(benchmark::State& state, double mu, bool ks) {
  const auto e = sample(5.13, mu, static_cast<std::size_t>(state.range(0)));
  es::MlOptions o;
  o.computeKs = ks;
  int iterations = 0;
  for (auto _ : state) {
    const auto f = es::fitBoseEinsteinMl(e, o);
    benchmark::DoNotOptimize(f.beta);
    iterations = f.iterations;
  }
  state.counters["newton_iterations"] = iterations;
  state.counters["ns_per_energy"] =
      benchmark::Counter(static_cast<double>(e.size()),
                         benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// The letter's point (beta = 5.13, mu = -0.0056): interior, the plain fit.
void BM_BoseEinsteinMl(benchmark::State& state) {
  runMl(state, -0.0056, false);
}
// The normal case for real packings: mu at its bound 0-, including the profile-likelihood limit.
void BM_BoseEinsteinMlAtBoundary(benchmark::State& state) {
  runMl(state, 0.0, false);
}
// With the KS distance (one cdf evaluation per energy, after a sort).
void BM_BoseEinsteinMlWithKs(benchmark::State& state) {
  runMl(state, -0.0056, true);
}

void BM_SampleBoseEinstein(benchmark::State& state) {
  const es::BoseEinsteinEnergy law(5.13, -0.0056);
  es::Rng rng(1);
  for (auto _ : state) {
    auto v = es::sampleBoseEinstein(law, static_cast<std::size_t>(state.range(0)), rng);
    benchmark::DoNotOptimize(v.data());
  }
}

void BM_HistogramFitBoseEinstein(benchmark::State& state) {
  const auto h = es::Histogram::fromData(sample(5.13, -0.0056, static_cast<std::size_t>(state.range(0))));
  for (auto _ : state) {
    const auto f = es::fitHistogram(h, es::ModelKind::BoseEinstein);
    benchmark::DoNotOptimize(f.beta);
  }
  state.counters["bins"] = static_cast<double>(h.size());
}

}  // namespace

BENCHMARK(BM_BoseEinsteinMl)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BoseEinsteinMlAtBoundary)->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BoseEinsteinMlWithKs)->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SampleBoseEinstein)->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_HistogramFitBoseEinstein)->Arg(100000)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
