// Sections 3.3.3 and 5.2.2: LQR modal control of the towed vehicle, gust response, flexible mode.
#include <boost/test/unit_test.hpp>

#include "expect_error.hpp"
#include "walters/towed/modal_control.hpp"

#include "walters/linalg/lapack.hpp"

#include <cmath>
#include <complex>

BOOST_AUTO_TEST_SUITE(test_modal_control)

namespace tw = walters::towed;
namespace tt = boost::test_tools;

namespace {
// A 6-state system whose (delta, nu) block is a given 2x2 and whose other states are stable and
// decoupled, so the flexible mode is known analytically.
Eigen::MatrixXd with_flex_block(double a, double b, double c, double d) {
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(6, 6);
  A(0, 0) = -1.0;
  A(1, 1) = -2.0;
  A(2, 2) = -3.0; A(2, 3) = 1.0; A(3, 2) = -1.0; A(3, 3) = -3.0; // rigid pair -3 +- i
  A(4, 4) = a; A(4, 5) = b; A(5, 4) = c; A(5, 5) = d;
  return A;
}
tw::StateSpace sample_model() {
  const tw::MassProperties body{50.0, 25.0, 3.2, 1.6, 0.0, 0.0, 0.51};
  const tw::RingWingGeometry g{0.32, 0.25, 0.76, 0.52, 0.40, 0.76};
  const auto a = tw::stability_derivatives(g, {1.0, 100.0, 1470.0, 0.02}, -0.6495);
  return tw::towed_state_space(body, {100.0, 1470.0, a.D_v}, a.d, 2000.0);
}
} // namespace

BOOST_AUTO_TEST_CASE(flexible_mode_of_known_blocks) {
  // Oscillator delta'' + 4 delta' + 104 delta = 0: lambda = -2 +- 10i, omega_n = sqrt(104),
  // zeta = 2 / sqrt(104) (analytic).
  const auto m = tw::flexible_mode(with_flex_block(0, 1, -104, -4), Eigen::VectorXd::Zero(6), tw::nominal_bryson_maxima());
  BOOST_TEST(m.frequency == std::sqrt(104.0), tt::tolerance(1e-10));
  BOOST_TEST(m.damping == 2.0 / std::sqrt(104.0), tt::tolerance(1e-10));
  // Over-damped: roots -5 and -20, omega_n = 10, zeta = 25/20 = 1.25.
  const auto o = tw::flexible_mode(with_flex_block(0, 1, -100, -25), Eigen::VectorXd::Zero(6), tw::nominal_bryson_maxima());
  BOOST_TEST(o.frequency == 10.0, tt::tolerance(1e-10));
  BOOST_TEST(o.damping == 1.25, tt::tolerance(1e-10));
}

BOOST_AUTO_TEST_CASE(gust_response_equals_a_direct_solve) {
  // e2^T (j w I - A)^-1 L by a dense complex LU, independent of walters::control.
  const auto s = sample_model();
  Eigen::VectorXd om(3);
  om << 0.5, 40.0, 300.0;
  const Eigen::VectorXcd h = tw::gust_to_w_response(s.A, s.L, om);
  for (int i = 0; i < 3; ++i) {
    const Eigen::MatrixXcd M = std::complex<double>(0.0, om(i)) * Eigen::MatrixXcd::Identity(6, 6) - s.A.cast<std::complex<double>>();
    const Eigen::VectorXcd x = M.partialPivLu().solve(s.L.cast<std::complex<double>>());
    BOOST_TEST(std::abs(h(i) - x(1)) < 1e-10 * std::abs(x(1)));
  }
}

BOOST_AUTO_TEST_CASE(lqr_designs_stabilise_the_unstable_towed_model) {
  const auto s = sample_model();
  const Eigen::VectorXcd open = walters::linalg::eigenvalues(s.A);
  BOOST_TEST(open.real().maxCoeff() > 0.0); // the open loop is unstable (Section 5.2 model)
  BOOST_TEST(tw::towed_stabilisable(s, tw::ControlSet::eta_only));
  for (auto set : {tw::ControlSet::eta_only, tw::ControlSet::eta_and_xi}) {
    const auto d = tw::modal_lqr(s, tw::nominal_bryson_maxima(), set);
    BOOST_TEST(d.G.rows() == (set == tw::ControlSet::eta_only ? 1 : 2));
    const Eigen::VectorXcd ev = walters::linalg::eigenvalues(d.A_closed);
    BOOST_TEST(ev.real().maxCoeff() < 0.0);
    BOOST_TEST(d.closed_loop_poles.real().maxCoeff() == ev.real().maxCoeff(), tt::tolerance(1e-8));
  }
}

BOOST_AUTO_TEST_CASE(bad_maxima_name_the_section) {
  auto m = tw::nominal_bryson_maxima();
  m.delta = 0.0;
  WALTERS_CHECK_DOMAIN_ERROR(tw::modal_lqr(sample_model(), m, tw::ControlSet::eta_only), "Section 3.3.3 Bryson weights", "Bryson maximum", "got 0");
  m = tw::nominal_bryson_maxima();
  m.rho = -1.0;
  WALTERS_CHECK_DOMAIN_ERROR(tw::modal_lqr(sample_model(), m, tw::ControlSet::eta_and_xi), "Section 3.3.3 Bryson weights", "rho", "-1");
}

BOOST_AUTO_TEST_SUITE_END()
