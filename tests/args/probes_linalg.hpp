#pragma once
// Probes and fuzz cases of walters::linalg (the LAPACK kernels, lapack.hpp).
#include "arg_probes.hpp"

#include "walters/linalg/lapack.hpp"

namespace walters::args {

inline Table linalg_table() {
  namespace la = walters::linalg;
  using Eigen::MatrixXd;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const MatrixXd bad = [&] { MatrixXd m = MatrixXd::Identity(2, 2); m(1, 0) = nan; return m; }();
  const MatrixXd bad_inf = [&] { MatrixXd m = MatrixXd::Identity(2, 2); m(0, 1) = inf; return m; }();
  const MatrixXd i2 = MatrixXd::Identity(2, 2);
  const MatrixXd a3 = (MatrixXd(3, 3) << -1, 2, 0, 0, -3, 1, 1, 0, -2).finished();
  Table t{"linalg", {}, {}};
  t.probes = {
      {"walters::linalg::eigenvalues", "linalg::eigenvalues", {"A must be finite", "got nan", "(1, 0)"}, [=] { (void)la::eigenvalues(bad); }},
      {"walters::linalg::eigenvalues", "linalg::eigenvalues", {"A must be square", "got 2x3"}, [] { (void)la::eigenvalues(MatrixXd(2, 3)); }},
      {"walters::linalg::complex_eigenvalues", "linalg::complex_eigenvalues", {"A must be finite", "got inf"},
       [=] { (void)la::complex_eigenvalues(bad_inf.cast<std::complex<double>>()); }},
      {"walters::linalg::eigen_decomposition", "linalg::eigen_decomposition", {"A must be square", "got 0x0"}, [] { (void)la::eigen_decomposition(MatrixXd(0, 0)); }},
      {"walters::linalg::symmetric_eigenvalues", "linalg::symmetric_eigenvalues", {"A must be finite", "got nan"}, [=] { (void)la::symmetric_eigenvalues(bad); }},
      {"walters::linalg::singular_values", "linalg::singular_values", {"A must be finite", "got inf"}, [=] { (void)la::singular_values(bad_inf); }},
      {"walters::linalg::complex_singular_values", "linalg::complex_singular_values", {"A must be finite", "got nan"},
       [=] { (void)la::complex_singular_values(bad.cast<std::complex<double>>()); }},
      {"walters::linalg::thin_svd", "linalg::thin_svd", {"A must be non-empty", "got 0x2"}, [] { (void)la::thin_svd(MatrixXd(0, 2)); }},
      {"walters::linalg::thin_svd", "linalg::thin_svd", {"A must be finite", "got nan"}, [=] { (void)la::thin_svd(bad); }},
      {"walters::linalg::hessenberg", "linalg::hessenberg", {"A must be finite", "got nan"}, [=] { (void)la::hessenberg(bad); }},
      {"walters::linalg::rank", "linalg::rank", {"tol must be >= 0", "got nan"}, [=] { (void)la::rank(i2, nan); }},
      {"walters::linalg::ordered_real_schur", "linalg::ordered_real_schur", {"M must be square", "got 3x2"},
       [] { (void)la::ordered_real_schur(MatrixXd(3, 2), la::SchurSelect::open_left); }},
      {"walters::linalg::solve_sylvester_quasi_triangular", "linalg::solve_sylvester_quasi_triangular", {"sign must be +1 or -1", "got 2"},
       [=] { double s = 0; (void)la::solve_sylvester_quasi_triangular(i2, i2, i2, false, false, 2, s); }},
      {"walters::linalg::solve_sylvester_quasi_triangular", "linalg::solve_sylvester_quasi_triangular", {"C must be 2x2", "got 3x3"},
       [=] { double s = 0; (void)la::solve_sylvester_quasi_triangular(i2, i2, MatrixXd::Zero(3, 3), false, false, 1, s); }},
  };
  // Each fuzz case reports a finite summary of a result that returned normally.
  t.fuzz = {
      {"walters::linalg::eigenvalues", [=](Fuzz& f, Result& r) { r(la::eigenvalues(f.m(a3)).cwiseAbs().sum()); }},
      {"walters::linalg::complex_eigenvalues",
       [=](Fuzz& f, Result& r) { r(la::complex_eigenvalues(f.m(a3).cast<std::complex<double>>()).cwiseAbs().sum()); }},
      {"walters::linalg::eigen_decomposition", [=](Fuzz& f, Result& r) { r(la::eigen_decomposition(f.m(a3)).vectors.cwiseAbs().sum()); }},
      {"walters::linalg::symmetric_eigenvalues", [=](Fuzz& f, Result& r) { r(la::symmetric_eigenvalues(f.m(a3)).sum()); }},
      {"walters::linalg::singular_values", [=](Fuzz& f, Result& r) { r(la::singular_values(f.m(a3)).sum()); }},
      {"walters::linalg::complex_singular_values",
       [=](Fuzz& f, Result& r) { r(la::complex_singular_values(f.m(a3).cast<std::complex<double>>()).sum()); }},
      {"walters::linalg::thin_svd", [=](Fuzz& f, Result& r) { r(la::thin_svd(f.m(a3)).s.sum()); }},
      {"walters::linalg::hessenberg", [=](Fuzz& f, Result& r) { r(la::hessenberg(f.m(a3)).H.cwiseAbs().sum()); }},
      {"walters::linalg::rank", [=](Fuzz& f, Result& r) { r(static_cast<double>(la::rank(f.m(a3), f.d(1e-12)))); }},
      {"walters::linalg::ordered_real_schur",
       [=](Fuzz& f, Result& r) { r(la::ordered_real_schur(f.m(a3), la::SchurSelect::open_left).T.cwiseAbs().sum()); }},
      {"walters::linalg::solve_sylvester_quasi_triangular", [=](Fuzz& f, Result& r) {
         double s = 0.0;
         const MatrixXd ta = (MatrixXd(2, 2) << -1, 1, 0, -2).finished();
         r(la::solve_sylvester_quasi_triangular(f.m(ta), ta, f.m(i2), false, true, 1, s).cwiseAbs().sum());
       }},
  };
  return t;
}

} // namespace walters::args
