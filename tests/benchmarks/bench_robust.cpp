// Google Benchmark: Kalman filter, LQG and H-infinity norm at n = 6 and 30, H-infinity synthesis
// at n = 6 (the towed-body and maglev size) and 12. Seeded random problems as in bench_care.cpp:
// A = N/sqrt(n) - 0.5 I, m = 2 inputs, p = 3 outputs, G = I, W = I, V = 0.1 I, Q = I, R = I;
// the H-infinity norm of a stable shift A - (max Re lambda + 0.5) I.
#include "walters/control/hinf.hpp"
#include "walters/control/kalman.hpp"
#include "walters/control/lqg.hpp"

#include <benchmark/benchmark.h>

#include "walters/linalg/lapack.hpp"

#include <random>

namespace {

struct Problem {
  Eigen::MatrixXd A, B, C;
};

Problem make_problem(int n) {
  std::mt19937 gen(1993);
  std::normal_distribution<double> nd;
  const auto rnd = [&](int r, int c) { return Eigen::MatrixXd::NullaryExpr(r, c, [&] { return nd(gen); }); };
  Problem p;
  p.A = rnd(n, n) / std::sqrt(static_cast<double>(n)) - 0.5 * Eigen::MatrixXd::Identity(n, n);
  p.B = rnd(n, 2);
  p.C = rnd(3, n);
  return p;
}

void bm_kalman(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const Problem p = make_problem(n);
  for (auto _ : state) {
    const auto k = walters::control::kalman(p.A, Eigen::MatrixXd::Identity(n, n), p.C, Eigen::MatrixXd::Identity(n, n),
                                            0.1 * Eigen::MatrixXd::Identity(3, 3));
    benchmark::DoNotOptimize(k.L.data());
  }
}
BENCHMARK(bm_kalman)->Arg(6)->Arg(30)->Unit(benchmark::kMillisecond);

void bm_lqg(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const Problem p = make_problem(n);
  const Eigen::MatrixXd i = Eigen::MatrixXd::Identity(n, n);
  for (auto _ : state) {
    const auto r = walters::control::lqg(p.A, p.B, p.C, i, Eigen::MatrixXd::Identity(2, 2), i, i,
                                         0.1 * Eigen::MatrixXd::Identity(3, 3));
    benchmark::DoNotOptimize(r.controller.A.data());
  }
}
BENCHMARK(bm_lqg)->Arg(6)->Arg(30)->Unit(benchmark::kMillisecond);

void bm_hinf_norm(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  Problem p = make_problem(n);
  const double shift = walters::linalg::eigenvalues(p.A).real().maxCoeff() + 0.5;
  p.A -= shift * Eigen::MatrixXd::Identity(n, n);
  double norm = 0.0;
  for (auto _ : state) {
    norm = walters::control::hinf_norm(p.A, p.B, p.C, Eigen::MatrixXd::Zero(3, 2));
    benchmark::DoNotOptimize(norm);
  }
  state.counters["norm"] = norm;
}
BENCHMARK(bm_hinf_norm)->Arg(6)->Arg(30)->Unit(benchmark::kMillisecond);

void bm_hinf_synthesis(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const Problem p = make_problem(n);
  walters::control::GeneralizedPlant g;
  g.A = p.A;
  g.B1 = Eigen::MatrixXd::Zero(n, n + 3);
  g.B1.leftCols(n) = Eigen::MatrixXd::Identity(n, n);
  g.B2 = p.B;
  g.C1 = Eigen::MatrixXd::Zero(n + 2, n);
  g.C1.topRows(n) = Eigen::MatrixXd::Identity(n, n);
  g.C2 = p.C;
  g.D11 = Eigen::MatrixXd::Zero(n + 2, n + 3);
  g.D12 = Eigen::MatrixXd::Zero(n + 2, 2);
  g.D12.bottomRows(2) = Eigen::MatrixXd::Identity(2, 2);
  g.D21 = Eigen::MatrixXd::Zero(3, n + 3);
  g.D21.rightCols(3) = Eigen::MatrixXd::Identity(3, 3);
  g.D22 = Eigen::MatrixXd::Zero(3, 2);
  double gamma = 0.0;
  for (auto _ : state) {
    const auto r = walters::control::hinf_synthesis(g);
    gamma = r.gamma;
    benchmark::DoNotOptimize(r.controller.A.data());
  }
  state.counters["gamma"] = gamma;
}
BENCHMARK(bm_hinf_synthesis)->Arg(6)->Arg(12)->Unit(benchmark::kMillisecond);

} // namespace
