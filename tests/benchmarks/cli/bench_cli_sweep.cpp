// Throughput of a `walters run` sweep of spring.k_N_m on the shipped towed case: one run of the
// study (load + run_study) per iteration, on one thread. Counters: runs/s and the process's peak
// resident memory (MiB) at the end of the benchmark.
#include "case.hpp"
#include "study.hpp"

#include <benchmark/benchmark.h>

#include <sys/resource.h>

#include <string>

namespace {

double peak_rss_mib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0; // ru_maxrss is in KiB on Linux
}

void BM_towed_sweep_run(benchmark::State& state) {
  const std::string file = WALTERS_BENCH_CASES_DIR "/towed.toml";
  long i = 0;
  for (auto _ : state) {
    const double k = 1000.0 + static_cast<double>(i++ % 4000);
    const auto c = walters::cli::load_case(file, {{"spring.k_N_m", std::to_string(k)}});
    benchmark::DoNotOptimize(walters::cli::run_study(c));
  }
  state.counters["runs_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["peak_rss_MiB"] = peak_rss_mib();
}
BENCHMARK(BM_towed_sweep_run)->Unit(benchmark::kMillisecond);

} // namespace
