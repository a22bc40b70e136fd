// Cost of the towed-vehicle pipeline: derivatives + state space, one LQR design, one gust
// frequency response (500 points), and the numerical linearisation.
#include "towed_benchmark_vehicle.hpp"
#include "walters/towed/modal_control.hpp"

#include "walters/control/frequency_response.hpp"

#include <benchmark/benchmark.h>

namespace {
namespace tw = walters::towed;
using towed_benchmark::body;
using towed_benchmark::flight;
using towed_benchmark::geometry;
using towed_benchmark::model;

void BM_towed_state_space(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(model());
}
BENCHMARK(BM_towed_state_space);

void BM_towed_lqr_eta_xi(benchmark::State& state) {
  const auto s = model();
  for (auto _ : state) benchmark::DoNotOptimize(tw::modal_lqr(s, tw::nominal_bryson_maxima(), tw::ControlSet::eta_and_xi));
}
BENCHMARK(BM_towed_lqr_eta_xi);

void BM_towed_gust_response_500(benchmark::State& state) {
  const auto s = model();
  const auto d = tw::modal_lqr(s, tw::nominal_bryson_maxima(), tw::ControlSet::eta_and_xi);
  const Eigen::VectorXd om = walters::control::logspace_omega(0.1, 1000.0, 500);
  for (auto _ : state) benchmark::DoNotOptimize(tw::gust_to_w_response(d.A_closed, s.L, om));
}
BENCHMARK(BM_towed_gust_response_500);

void BM_towed_numerical_linearisation(benchmark::State& state) {
  const auto a = tw::stability_derivatives(geometry, flight, -0.6495);
  const auto c = tw::cable_from_lift_and_drag(1470.0, a.D_v, body.m);
  for (auto _ : state) benchmark::DoNotOptimize(tw::numerical_linearisation(body, c, 2742.0, a.d, 100.0, 0.0, 0.0));
}
BENCHMARK(BM_towed_numerical_linearisation);
} // namespace
