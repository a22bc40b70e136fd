// Cost of the LQR margins of the towed vehicle's designs at k = 2742 N m (walters run computes
// both per run), on the default 4000-point grid, and of the frequency response they rest on.
#include "towed_benchmark_vehicle.hpp"
#include "walters/towed/modal_control.hpp"

#include "walters/control/frequency_response.hpp"
#include "walters/control/lqr_margins.hpp"

#include <benchmark/benchmark.h>

namespace {
namespace tw = walters::towed;
namespace ctl = walters::control;
using towed_benchmark::model;

Eigen::MatrixXd weight(const tw::BrysonMaxima& w, int m) {
  Eigen::MatrixXd r = Eigen::MatrixXd::Zero(m, m);
  r(0, 0) = w.rho / (w.eta * w.eta);
  if (m == 2) r(1, 1) = w.rho / (w.xi * w.xi);
  return r;
}

void margins(benchmark::State& state, tw::ControlSet set) {
  const auto s = model();
  const auto d = tw::modal_lqr(s, tw::nominal_bryson_maxima(), set);
  const int m = set == tw::ControlSet::eta_only ? 1 : 2;
  const Eigen::MatrixXd b = s.B.leftCols(m);
  const Eigen::MatrixXd r = weight(tw::nominal_bryson_maxima(), m);
  for (auto _ : state) benchmark::DoNotOptimize(ctl::lqr_margins(s.A, b, d.G, r));
}

void BM_towed_lqr_margins_eta(benchmark::State& state) { margins(state, tw::ControlSet::eta_only); }
BENCHMARK(BM_towed_lqr_margins_eta)->Unit(benchmark::kMicrosecond);

void BM_towed_lqr_margins_eta_xi(benchmark::State& state) { margins(state, tw::ControlSet::eta_and_xi); }
BENCHMARK(BM_towed_lqr_margins_eta_xi)->Unit(benchmark::kMicrosecond);

// The full loop G (jw I - A)^{-1} B of the eta, xi design on 4000 points (6 states, 2 inputs).
void BM_towed_loop_response_4000(benchmark::State& state) {
  const auto s = model();
  const auto d = tw::modal_lqr(s, tw::nominal_bryson_maxima(), tw::ControlSet::eta_and_xi);
  const Eigen::VectorXd om = ctl::logspace_omega(1e-2, 1e4, 4000);
  for (auto _ : state)
    benchmark::DoNotOptimize(ctl::frequency_response(s.A, s.B, d.G, Eigen::MatrixXd::Zero(2, 2), om));
}
BENCHMARK(BM_towed_loop_response_4000)->Unit(benchmark::kMicrosecond);
} // namespace
