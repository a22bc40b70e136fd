// Hard CARE problems: nearly unstabilisable pairs, closed-loop poles near the imaginary axis,
// badly scaled states. Each case logs the accuracy reached and records it for the table of
// derivations/lqr.md (tests/support/measurements.hpp).
#include <boost/test/unit_test.hpp>

#include "walters/control/care.hpp"
#include "walters/control/care_alternatives.hpp"
#include "walters/control/care_condition.hpp"
#include "walters/control/errors.hpp"

#include "measurements.hpp"

#include <cmath>
#include <limits>

BOOST_AUTO_TEST_SUITE(test_care_hard)

namespace ctl = walters::control;
using Eigen::MatrixXd;

namespace {
// Stabilising root of the scalar CARE 2ak + q - k^2 b^2/r = 0 without cancellation.
double scalar_k(double a, double b, double q, double r) {
  const double d = std::sqrt(a * a + b * b * q / r);
  return a > 0 ? r * (a + d) / (b * b) : q / (d - a);
}
MatrixXd rotation(double angle) {
  MatrixXd v(2, 2);
  v << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
  return v;
}
double rel(const MatrixXd& x, const MatrixXd& y) { return (x - y).norm() / y.norm(); }
} // namespace

BOOST_AUTO_TEST_CASE(nearly_unstabilisable_pair) {
  // A = diag(1, -1), B = diag(delta, 1), Q = I, R = I decouple into scalar CAREs; the unstable
  // mode is barely controllable, k1 ~ 2/delta^2. A rotation V couples the states:
  // (V A V^T, V B, V Q V^T, R) has solution V K V^T (exact up to the rounding of V).
  const MatrixXd v = rotation(0.7);
  walters::test::MaxMeasurement residual("care_hard/unstabilisable/max_residual");
  int index = 0;
  for (double delta : {1e-2, 1e-3, 1e-4, 1e-5}) {
    MatrixXd a = Eigen::Vector2d(1.0, -1.0).asDiagonal();
    MatrixXd b = Eigen::Vector2d(delta, 1.0).asDiagonal();
    const MatrixXd k = Eigen::Vector2d(scalar_k(1, delta, 1, 1), scalar_k(-1, 1, 1, 1)).asDiagonal();
    const MatrixXd ar = v * a * v.transpose(), br = v * b, qr = v * v.transpose();
    const auto sol = ctl::solve_care(ar, br, qr, MatrixXd::Identity(2, 2));
    const double err = rel(sol.K, v * k * v.transpose());
    BOOST_TEST_MESSAGE("delta " << delta << ": ||K|| " << sol.K.norm() << ", rel. error vs analytic "
                                << err << ", rel. residual " << sol.relative_residual
                                << " (Schur alone " << sol.schur_relative_residual << ", "
                                << sol.newton_steps << " Newton steps)");
    walters::test::record_measurement("care_hard/unstabilisable/error_" + std::to_string(++index), err);
    residual.add(sol.relative_residual);
    BOOST_TEST(sol.relative_residual <= 1e-15);
    // An unstructured perturbation eps ||S|| of S = B B^T changes k1 = (1 + sqrt(1 + delta^2))
    // / delta^2 by eps / delta^2 relative: that is the accuracy any backward-stable method can
    // promise here; allow 10x.
    BOOST_TEST(err <= 10 * 2.2e-16 / (delta * delta));
  }
  residual.record();
}

BOOST_AUTO_TEST_CASE(closed_loop_poles_near_the_imaginary_axis) {
  // a = 0, b = 1, r = 1, q = s^2: k = s, closed-loop pole -s (analytic); Hamiltonian
  // eigenvalues +-s, i.e. distance s from the axis relative to ||H||_F ~ 1.
  walters::test::MaxMeasurement axis_error("care_hard/near_axis/max_error"),
      axis_residual("care_hard/near_axis/max_residual"),
      osc_residual("care_hard/oscillator/max_residual"),
      osc_difference("care_hard/oscillator/max_nk_difference"),
      osc_ratio("care_hard/oscillator/max_nk_ratio");
  for (double s : {1e-2, 1e-4, 1e-6, 1e-7}) {
    const auto sol = ctl::solve_care(MatrixXd::Zero(1, 1), MatrixXd::Ones(1, 1),
                                     MatrixXd::Constant(1, 1, s * s), MatrixXd::Ones(1, 1));
    const double err = std::abs(sol.K(0, 0) - s) / s;
    BOOST_TEST_MESSAGE("scalar, pole -" << s << ": rel. error of K " << err << ", residual "
                                        << sol.relative_residual);
    axis_error.add(err);
    axis_residual.add(sol.relative_residual);
    BOOST_TEST(err <= 1e-14);
  }
  // Lightly damped oscillator, damping zeta, weakly weighted (Q = 1e-6 I): closed-loop poles
  // stay near -zeta +- i. Reference: Newton-Kleinman from G0 = 0 (A is stable).
  for (double zeta : {1e-2, 1e-4, 1e-6}) {
    MatrixXd a(2, 2), b(2, 1);
    a << 0, 1, -1, -2 * zeta;
    b << 0, 1;
    const MatrixXd q = 1e-6 * MatrixXd::Identity(2, 2), r = MatrixXd::Ones(1, 1);
    const auto sol = ctl::solve_care(a, b, q, r);
    const auto nk = ctl::solve_care_newton_kleinman(a, b, q, r, MatrixXd::Zero(1, 2));
    const double d = rel(sol.K, nk.K);
    BOOST_TEST_MESSAGE("oscillator zeta " << zeta << ": max Re pole " << sol.closed_loop_poles.real().maxCoeff()
                                          << ", axis distance " << sol.hamiltonian_axis_distance
                                          << ", residual " << sol.relative_residual
                                          << ", ||K - K_NK|| / ||K|| " << d);
    osc_residual.add(sol.relative_residual);
    osc_difference.add(d);
    // The difference in units of kappa eps (care_condition.hpp): the conditioning explains it.
    const double kappa = ctl::care_condition_estimate(a, b, q, r, sol.K);
    osc_ratio.add(d / (kappa * std::numeric_limits<double>::epsilon()));
    BOOST_TEST(sol.relative_residual <= 1e-14);
    BOOST_TEST(d <= 1e-8);
  }
  for (const auto* m : {&axis_error, &axis_residual, &osc_residual, &osc_difference, &osc_ratio})
    m->record();
}

BOOST_AUTO_TEST_CASE(badly_scaled_states) {
  // Double integrator (Q = I, R = 1; K0 = [sqrt3 1; 1 sqrt3]) in scaled states x = D x~ with
  // D = diag(s^-1, s): A~ = D^-1 A D, B~ = D^-1 B, Q~ = D Q D, and K~ = D K0 D exactly. The
  // entries of K~ span s^4 (up to 1e16); entrywise relative accuracy is the measure.
  const double s3 = std::sqrt(3.0);
  const MatrixXd k0 = (MatrixXd(2, 2) << s3, 1, 1, s3).finished();
  MatrixXd a(2, 2), b(2, 1);
  a << 0, 1, 0, 0;
  b << 0, 1;
  walters::test::MaxMeasurement scaled_error("care_hard/scaled/max_error_balanced"),
      scaled_residual("care_hard/scaled/max_residual_balanced");
  for (double s : {1e1, 1e2, 1e3, 1e4}) {
    const Eigen::Vector2d d(1.0 / s, s);
    const MatrixXd as = d.cwiseInverse().asDiagonal() * a * d.asDiagonal();
    const MatrixXd bs = d.cwiseInverse().asDiagonal() * b;
    const MatrixXd qs = d.array().square().matrix().asDiagonal();
    const MatrixXd kexact = d.asDiagonal() * k0 * d.asDiagonal();
    for (bool balance : {true, false}) {
      ctl::CareOptions opt;
      opt.balance = balance;
      double err = -1.0, res = -1.0;
      try {
        const auto sol = ctl::solve_care(as, bs, qs, MatrixXd::Ones(1, 1), opt);
        err = ((sol.K - kexact).array() / kexact.array()).abs().maxCoeff();
        res = sol.relative_residual;
      } catch (const ctl::control_error& e) {
        BOOST_TEST_MESSAGE("scale " << s << (balance ? " balanced" : " unbalanced") << ": " << e.what());
      }
      BOOST_TEST_MESSAGE("scale " << s << (balance ? " balanced" : " unbalanced")
                                  << ": max entrywise rel. error " << err << ", residual " << res);
      if (balance) {
        scaled_error.add(err);
        scaled_residual.add(res);
        BOOST_TEST(err >= 0.0);
        BOOST_TEST(err <= 1e-14);
      }
    }
  }
  scaled_error.record();
  scaled_residual.record();
}

BOOST_AUTO_TEST_SUITE_END()
