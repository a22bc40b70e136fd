// Property tests of solve_care on seeded random stabilisable systems, cross-checked by two
// independent algorithms (matrix sign function; Newton-Kleinman from Bass's stabilising gain).
#include <boost/test/unit_test.hpp>

#include "care_test_problems.hpp"
#include "walters/control/care.hpp"
#include "walters/control/care_alternatives.hpp"
#include "walters/control/care_condition.hpp"
#include "walters/control/lqr.hpp"
#include "walters/control/lyapunov.hpp"

#include "walters/linalg/lapack.hpp"

#include "measurements.hpp"

#include <limits>
#include <random>

BOOST_AUTO_TEST_SUITE(test_care_properties)

namespace ctl = walters::control;
using Eigen::MatrixXd;

namespace {
// Bass's stabilising gain: with beta > -min Re lambda(A), Z solves
// (A + beta I) Z + Z (A + beta I)^T = 2 B B^T and G0 = B^T Z^-1 makes A - B G0 Hurwitz
// (A_cl Z + Z A_cl^T = -2 beta Z). Independent of any Riccati solver.
MatrixXd bass_gain(const MatrixXd& a, const MatrixXd& b) {
  const double beta = a.norm() + 1.0;
  const MatrixXd f = -(a + beta * MatrixXd::Identity(a.rows(), a.cols())).transpose();
  const MatrixXd z = ctl::solve_lyapunov(f, 2.0 * b * b.transpose());
  return b.transpose() * z.llt().solve(MatrixXd::Identity(a.rows(), a.cols()));
}
} // namespace

BOOST_AUTO_TEST_CASE(random_systems_satisfy_the_properties_and_agree_across_methods) {
  std::mt19937 gen(20261214);
  double worst_res = 0.0, worst_sign = 0.0, worst_nk = 0.0, worst_sign_res = 0.0;
  int cases = 0, bass_failed = 0, max_n = 0;
  double worst_kappa = 0.0, worst_sign_ratio = 0.0, worst_nk_ratio = 0.0;
  constexpr double eps = std::numeric_limits<double>::epsilon();
  for (int n : {1, 2, 3, 5, 8, 13, 20})
    for (int m : {1, 2, 4}) {
      if (m > n + 1) continue;
      for (int rep = 0; rep < 3; ++rep) {
        const auto p = care_test::random_problem(gen, n, m);
        const auto sol = ctl::solve_care(p.A, p.B, p.Q, p.R);
        ++cases;
        max_n = std::max(max_n, n);
        const double kn = sol.K.norm();
        // K symmetric (exactly, by construction) and positive semidefinite.
        BOOST_TEST((sol.K - sol.K.transpose()).norm() == 0.0);
        const double kmin =
            walters::linalg::symmetric_eigenvalues(sol.K).minCoeff();
        BOOST_TEST(kmin >= -1e-12 * kn);
        // A - BG Hurwitz.
        BOOST_TEST(sol.closed_loop_poles.real().maxCoeff() < 0.0);
        // Residual small relative to the terms of the equation.
        BOOST_TEST(sol.relative_residual <= 1e-14);
        worst_res = std::max(worst_res, sol.relative_residual);
        // Agreement is judged against the first-order bound kappa * (rho_1 + rho_2) of the
        // forward error (care_condition.hpp), with rho floored at eps (rounding of the residual
        // evaluation) and a factor 10 for the estimate; random single-input problems reach
        // kappa ~ 1e10.
        const double kappa = ctl::care_condition_estimate(p.A, p.B, p.Q, p.R, sol.K);
        worst_kappa = std::max(worst_kappa, kappa);
        const auto bound = [&](double rho) {
          return 10.0 * kappa * (std::max(rho, eps) + std::max(sol.relative_residual, eps));
        };
        // Independent algorithm 1: matrix sign function (no refinement).
        const auto sg = ctl::solve_care_sign(p.A, p.B, p.Q, p.R);
        const double d_sign = (sg.K - sol.K).norm() / kn;
        BOOST_TEST(d_sign <= bound(sg.relative_residual));
        worst_sign_ratio = std::max(worst_sign_ratio, d_sign / (kappa * eps));
        worst_sign = std::max(worst_sign, d_sign);
        worst_sign_res = std::max(worst_sign_res, sg.relative_residual);
        // Independent algorithm 2: Newton-Kleinman from Bass's gain.
        // (Bass's Z is a Gramian, ill-conditioned for larger n with one input; skip those.)
        const MatrixXd g0 = bass_gain(p.A, p.B);
        if (walters::linalg::eigenvalues(MatrixXd(p.A - p.B * g0)).real().maxCoeff() >= 0) {
          ++bass_failed;
          continue;
        }
        const auto nk = ctl::solve_care_newton_kleinman(p.A, p.B, p.Q, p.R, g0);
        const double d_nk = (nk.K - sol.K).norm() / kn;
        BOOST_TEST(d_nk <= bound(nk.relative_residual));
        worst_nk_ratio = std::max(worst_nk_ratio, d_nk / (kappa * eps));
        worst_nk = std::max(worst_nk, d_nk);
      }
    }
  BOOST_TEST_MESSAGE(cases << " random problems: worst relative residual " << worst_res
                           << "; ||K_sign - K|| / ||K|| <= " << worst_sign
                           << " (sign residual <= " << worst_sign_res << "); ||K_NK - K|| / ||K|| <= "
                           << worst_nk << " (" << bass_failed << " cases without a usable Bass gain)"
                           << "; largest kappa " << worst_kappa << "; difference / (kappa eps) <= "
                           << worst_sign_ratio << " (sign), " << worst_nk_ratio << " (Newton-Kleinman)");
  BOOST_TEST(bass_failed <= cases / 4);
  walters::test::record_measurement("care_random/cases", cases);
  walters::test::record_measurement("care_random/max_n", max_n);
  walters::test::record_measurement("care_random/max_residual", worst_res);
  walters::test::record_measurement("care_random/max_kappa", worst_kappa);
  walters::test::record_measurement("care_random/max_sign_ratio", worst_sign_ratio);
  walters::test::record_measurement("care_random/max_nk_ratio", worst_nk_ratio);
}

BOOST_AUTO_TEST_CASE(optimal_gain_beats_perturbed_gains) {
  // Optimality of (3.92): for any stabilising G the cost from x0 is x0^T P x0 with
  // (A - BG)^T P + P (A - BG) + Q + G^T R G = 0; P - K is positive semidefinite.
  std::mt19937 gen(42);
  std::normal_distribution<double> nd;
  for (int rep = 0; rep < 5; ++rep) {
    const auto p = care_test::random_problem(gen, 6, 2);
    const auto res = ctl::lqr(p.A, p.B, p.Q, p.R);
    for (int t = 0; t < 4; ++t) {
      const MatrixXd dg = 1e-2 * MatrixXd::NullaryExpr(2, 6, [&] { return nd(gen); });
      const MatrixXd g = res.G + dg;
      const MatrixXd acl = p.A - p.B * g;
      if (walters::linalg::eigenvalues(acl).real().maxCoeff() >= 0) continue;
      const MatrixXd pc = ctl::solve_lyapunov(acl, p.Q + g.transpose() * p.R * g);
      const double lo = walters::linalg::symmetric_eigenvalues(pc - res.K).minCoeff();
      BOOST_TEST(lo >= -1e-10 * res.K.norm());
    }
  }
}

BOOST_AUTO_TEST_SUITE_END()
