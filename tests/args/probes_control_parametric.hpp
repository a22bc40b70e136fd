#pragma once
// Probes and fuzz cases of the exact parametric stability interval (walters/control/
// parametric_stability.hpp) and of the kernels it uses (linalg::generalized_eigenvalues, linalg::balance).
#include "arg_probes.hpp"

#include "walters/control/parametric_stability.hpp"
#include "walters/linalg/lapack.hpp"

namespace walters::args {

inline Table control_parametric_table() {
  namespace ct = walters::control;
  namespace la = walters::linalg;
  using Eigen::MatrixXd;
  using K = Kind;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  // s^3 + 3 s^2 + 3 s + p: stable for 0 < p < 9.
  const MatrixXd a0 = (MatrixXd(3, 3) << 0, 1, 0, 0, 0, 1, 0, -3, -3).finished();
  const MatrixXd a1 = (MatrixXd(3, 3) << 0, 0, 0, 0, 0, 0, -1, 0, 0).finished();
  const auto with = [](MatrixXd m, Eigen::Index i, Eigen::Index j, double v) { m(i, j) = v; return m; };
  const char* si = "Section 6.2 stability interval";
  Table t{"control_parametric", {}, {}};
  t.probes = {
      {"walters::control::bialternate_sum", si, {"A must be square and non-empty", "got 2x3"}, [] { (void)ct::bialternate_sum(MatrixXd::Ones(2, 3)); }, K::dimension},
      {"walters::control::bialternate_sum", si, {"A(1,0) must be finite", "got nan"}, [=] { (void)ct::bialternate_sum(with(a0, 1, 0, nan)); }, K::non_finite},
      {"walters::control::affine_stability_interval", si, {"A0 must be square and non-empty", "got 0x0"}, [=] { (void)ct::affine_stability_interval(MatrixXd(0, 0), a1, 1.0); }, K::dimension},
      {"walters::control::affine_stability_interval", si, {"A1 must be 3x3", "got 2x2"}, [=] { (void)ct::affine_stability_interval(a0, MatrixXd::Zero(2, 2), 1.0); }, K::dimension},
      {"walters::control::affine_stability_interval", si, {"A1(2,0) must be finite", "got inf"}, [=] { (void)ct::affine_stability_interval(a0, with(a1, 2, 0, inf), 1.0); }, K::non_finite},
      {"walters::control::affine_stability_interval", si, {"design point p0 must be finite", "got nan"}, [=] { (void)ct::affine_stability_interval(a0, a1, nan); }},
      {"walters::control::affine_stability_interval", si, {"A0 + p0 A1 must be Hurwitz", "p0 = 10"}, [=] { (void)ct::affine_stability_interval(a0, a1, 10.0); }, K::control},
      {"walters::control::affine_stability_interval", si, {"A(p0) = A0 + p0 A1 must be finite"}, [=] { (void)ct::affine_stability_interval(a0, with(a1, 2, 0, -1e300), 1e300); }},
      {"walters::linalg::generalized_eigenvalues", "linalg::generalized_eigenvalues", {"B must have the order of A", "got 2x2"}, [=] { (void)la::generalized_eigenvalues(a0, MatrixXd::Identity(2, 2)); }},
      {"walters::linalg::generalized_eigenvalues", "linalg::generalized_eigenvalues", {"A must be finite", "got nan"}, [=] { (void)la::generalized_eigenvalues(with(a0, 0, 0, nan), a1); }},
      {"walters::linalg::balance", "linalg::balance", {"A must be square", "got 2x3"}, [] { (void)la::balance(MatrixXd::Ones(2, 3)); }},
  };
  // Infinite ends and NaN frequencies of unbounded intervals are documented: pass them as 0.
  const auto finite_or_zero = [](double x) { return std::isfinite(x) ? x : 0.0; };
  t.fuzz = {
      {"walters::control::bialternate_sum", [=](Fuzz& f, Result& out) { out(ct::bialternate_sum(f.m(a0))); }},
      {"walters::control::affine_stability_interval", [=](Fuzz& f, Result& out) {
         const auto r = ct::affine_stability_interval(f.m(a0), f.m(a1), f.d(1.0));
         out(finite_or_zero(r.lower)), out(finite_or_zero(r.upper)), out(finite_or_zero(r.lower_frequency)),
             out(finite_or_zero(r.upper_frequency)), out(finite_or_zero(r.resolved_lower)), out(finite_or_zero(r.resolved_upper));
         for (const auto& c : r.crossings) out(c.parameter), out(c.frequency); }, 40},
      {"walters::linalg::balance", [=](Fuzz& f, Result& out) { const auto b = la::balance(f.m(a0)); out(b.A), out(b.scale); }},
      {"walters::linalg::generalized_eigenvalues", [=](Fuzz& f, Result& out) {
         const auto g = la::generalized_eigenvalues(f.m(a0), f.m(a1));
         out(g.alpha), out(g.beta); }},
  };
  return t;
}

} // namespace walters::args
