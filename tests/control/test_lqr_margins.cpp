// Guaranteed margins of LQR loops (return difference at the plant input).
#include <boost/test/unit_test.hpp>

#include "care_test_problems.hpp"
#include "walters/control/lqr.hpp"
#include "walters/control/lqr_margins.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

BOOST_AUTO_TEST_SUITE(test_lqr_margins)

namespace ctl = walters::control;
namespace tt = boost::test_tools;
using Eigen::MatrixXd;

BOOST_AUTO_TEST_CASE(double_integrator_margins_are_analytic) {
  // Q = I, R = 1: G = [1, sqrt3], l(s) = (sqrt3 s + 1)/s^2. |l(jw)| = 1 at
  // w^4 = 3 w^2 + 1, w_c^2 = (3 + sqrt13)/2; phase margin = atan(sqrt3 w_c) in degrees
  // (arg l = -180 + atan(sqrt3 w)). Gain margin (0, inf): s^2 + k sqrt3 s + k stable for k > 0.
  MatrixXd a(2, 2), b(2, 1);
  a << 0, 1, 0, 0;
  b << 0, 1;
  const auto d = ctl::lqr(a, b, MatrixXd::Identity(2, 2), MatrixXd::Ones(1, 1));
  const auto mg = ctl::lqr_margins(a, b, d.G, MatrixXd::Ones(1, 1));
  const double wc = std::sqrt((3.0 + std::sqrt(13.0)) / 2.0);
  BOOST_TEST(mg.channels[0].phase_margin_deg == std::atan(std::sqrt(3.0) * wc) * 180.0 / std::numbers::pi,
             tt::tolerance(1e-9));
  BOOST_TEST(mg.channels[0].gain_lower == 0.0);
  BOOST_TEST(std::isinf(mg.channels[0].gain_upper));
  BOOST_TEST(mg.min_return_difference >= 1.0 - 1e-12);
  BOOST_TEST(mg.guaranteed_margins_hold);
}

BOOST_AUTO_TEST_CASE(random_designs_keep_the_guarantee) {
  // Kalman's inequality and the per-channel guarantee hold for every LQR design with diagonal R.
  std::mt19937 gen(99);
  for (int rep = 0; rep < 6; ++rep) {
    auto p = care_test::random_problem(gen, 5, 2);
    p.R = MatrixXd(p.R.diagonal().asDiagonal());
    const auto d = ctl::lqr(p.A, p.B, p.Q, p.R);
    const auto mg = ctl::lqr_margins(p.A, p.B, d.G, p.R);
    BOOST_TEST(mg.r_diagonal);
    BOOST_TEST(mg.min_return_difference >= 1.0 - 1e-9);
    BOOST_TEST(mg.guaranteed_margins_hold);
    for (const auto& ch : mg.channels) {
      BOOST_TEST(ch.phase_margin_deg >= 60.0);
      BOOST_TEST(ch.gain_lower <= 0.5);
    }
  }
}

BOOST_AUTO_TEST_CASE(two_input_channels_match_their_single_loops) {
  // Independent path: channel i of a two-input design is the single loop (A - b_j g_j, b_i, g_i)
  // (Section 3.3.3 form, input j closed), whose margins lqr_margins() evaluates directly, while
  // the two-input call takes l_i from the full loop, l_i = L_ii - L_ij L_ji / (1 + L_jj). The
  // crossings are refined to machine precision on both paths: equal to 1e-9.
  std::mt19937 gen(5);
  int compared = 0;
  for (int rep = 0; rep < 6; ++rep) {
    auto p = care_test::random_problem(gen, 5, 2);
    p.R = MatrixXd(p.R.diagonal().asDiagonal());
    const auto d = ctl::lqr(p.A, p.B, p.Q, p.R);
    const auto both = ctl::lqr_margins(p.A, p.B, d.G, p.R);
    for (Eigen::Index i = 0; i < 2; ++i) {
      const Eigen::Index j = 1 - i;
      const MatrixXd ai = p.A - p.B.col(j) * d.G.row(j);
      const auto one = ctl::lqr_margins(ai, p.B.col(i), d.G.row(i), p.R.block(i, i, 1, 1));
      const auto& a = both.channels[static_cast<std::size_t>(i)];
      const auto& b = one.channels[0];
      BOOST_TEST(a.gain_lower == b.gain_lower, tt::tolerance(1e-9));
      BOOST_TEST(std::isinf(a.gain_upper) == std::isinf(b.gain_upper));
      if (std::isfinite(b.gain_upper)) BOOST_TEST(a.gain_upper == b.gain_upper, tt::tolerance(1e-9));
      BOOST_TEST(std::isinf(a.phase_margin_deg) == std::isinf(b.phase_margin_deg));
      if (std::isfinite(b.phase_margin_deg)) {
        BOOST_TEST(a.phase_margin_deg == b.phase_margin_deg, tt::tolerance(1e-9));
        ++compared;
      }
    }
  }
  BOOST_TEST(compared > 0); // some channel crosses the unit circle
}

BOOST_AUTO_TEST_CASE(a_non_optimal_gain_can_fail) {
  // Double integrator with a high-gain, poorly damped G = [100, 1] (not an LQR gain for any
  // Q >= 0, R = 1): l = (s + 100)/s^2 crosses |l| = 1 near w = 10 with phase margin ~ 5.7 deg.
  MatrixXd a(2, 2), b(2, 1), g(1, 2);
  a << 0, 1, 0, 0;
  b << 0, 1;
  g << 100, 1;
  const auto mg = ctl::lqr_margins(a, b, g, MatrixXd::Ones(1, 1));
  BOOST_TEST(mg.channels[0].phase_margin_deg < 10.0);
  BOOST_TEST(mg.min_return_difference < 1.0);
  BOOST_TEST(!mg.guaranteed_margins_hold);
}

BOOST_AUTO_TEST_SUITE_END()
