// Google Benchmark: CARE (solve_care) at n = 6, 50, 200 and a 1000-point frequency sweep at
// n = 6 and 100. Seeded random problems: A = N/sqrt(n) - 0.5 I (circular law: about a fifth
// of the modes unstable), m = 4 inputs (2 for n = 6), Q = C^T C + 0.1 I with n/2 rows in C,
// R = I. (A 200-state plant driven by two inputs alone is beyond working precision: its
// stable subspace is not a graph to 1e-18.)
//
// With WALTERS_BENCH_DUMP=<dir> set, each problem is also written to <dir>/care_<n>_{A,B,Q,R}.txt
// (17 significant digits), so that scripts/benchmark-care can time SciPy on the same matrices.
#include "walters/control/care.hpp"
#include "walters/control/frequency_response.hpp"

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <random>
#include <string>

namespace {

struct Problem {
  Eigen::MatrixXd A, B, Q, R, C, D;
};

Problem make_problem(int n) {
  std::mt19937 gen(1993);
  std::normal_distribution<double> nd;
  const auto rnd = [&](int r, int c) {
    return Eigen::MatrixXd::NullaryExpr(r, c, [&] { return nd(gen); });
  };
  Problem p;
  const int m = n > 6 ? 4 : 2;
  p.A = rnd(n, n) / std::sqrt(static_cast<double>(n)) - 0.5 * Eigen::MatrixXd::Identity(n, n);
  p.B = rnd(n, m);
  p.C = rnd(std::max(1, n / 2), n);
  p.Q = p.C.transpose() * p.C + 0.1 * Eigen::MatrixXd::Identity(n, n);
  p.R = Eigen::MatrixXd::Identity(m, m);
  p.D = Eigen::MatrixXd::Zero(p.C.rows(), m);
  if (const char* dir = std::getenv("WALTERS_BENCH_DUMP")) {
    const auto dump = [&](const char* name, const Eigen::MatrixXd& x) {
      std::ofstream out(std::string(dir) + "/care_" + std::to_string(n) + "_" + name + ".txt");
      out << std::setprecision(17);
      for (Eigen::Index i = 0; i < x.rows(); ++i)
        for (Eigen::Index j = 0; j < x.cols(); ++j) out << x(i, j) << (j + 1 < x.cols() ? ' ' : '\n');
    };
    dump("A", p.A);
    dump("B", p.B);
    dump("Q", p.Q);
    dump("R", p.R);
  }
  return p;
}

void bm_solve_care(benchmark::State& state) {
  const Problem p = make_problem(static_cast<int>(state.range(0)));
  double residual = 0.0;
  for (auto _ : state) {
    const auto sol = walters::control::solve_care(p.A, p.B, p.Q, p.R);
    residual = sol.relative_residual;
    benchmark::DoNotOptimize(sol.K.data());
  }
  state.counters["rel_residual"] = residual;
  if (const char* dir = std::getenv("WALTERS_BENCH_DUMP")) { // the solution, for an independent residual
    const auto sol = walters::control::solve_care(p.A, p.B, p.Q, p.R);
    std::ofstream out(std::string(dir) + "/care_" + std::to_string(state.range(0)) + "_K.txt");
    out << std::setprecision(17);
    for (Eigen::Index i = 0; i < sol.K.rows(); ++i)
      for (Eigen::Index j = 0; j < sol.K.cols(); ++j) out << sol.K(i, j) << (j + 1 < sol.K.cols() ? ' ' : '\n');
  }
}
BENCHMARK(bm_solve_care)->Arg(6)->Arg(50)->Arg(200)->Unit(benchmark::kMillisecond);

void bm_frequency_sweep(benchmark::State& state) {
  const Problem p = make_problem(static_cast<int>(state.range(0)));
  const Eigen::VectorXd omega = walters::control::logspace_omega(1e-2, 1e3, 1000);
  for (auto _ : state) {
    const auto fr = walters::control::frequency_response(p.A, p.B, p.C, p.D, omega);
    benchmark::DoNotOptimize(fr.values.data());
  }
}
BENCHMARK(bm_frequency_sweep)->Arg(6)->Arg(100)->Unit(benchmark::kMillisecond);

} // namespace
