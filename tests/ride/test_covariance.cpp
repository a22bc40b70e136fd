// Covariance analysis (walters/ride/covariance.hpp) against closed forms: a mass-spring-damper
// driven by white force, x'' + 2 zeta w x' + w^2 x = n, E[n n'] = W delta, has
// var x = W/(4 zeta w^3), var x' = W/(4 zeta w) (e.g. Crandall & Mark, Random Vibration in
// Mechanical Systems, 1963, Section 2.4) and its acceleration x'' = -w^2 x - 2 zeta w x' + n
// carries the white noise (D != 0); the periodic RMS of a first-order lag against |G|.
#include <boost/test/unit_test.hpp>

#include "walters/error.hpp"
#include "walters/ride/covariance.hpp"

#include <cmath>

BOOST_AUTO_TEST_SUITE(test_covariance)

namespace rd = walters::ride;
using Eigen::MatrixXd;

walters::control::StateSpace oscillator(double w, double zeta) {
  return {(MatrixXd(2, 2) << 0.0, 1.0, -w * w, -2.0 * zeta * w).finished(), (MatrixXd(2, 1) << 0.0, 1.0).finished(),
          MatrixXd::Identity(2, 2), MatrixXd::Zero(2, 1)};
}

BOOST_AUTO_TEST_CASE(oscillator_closed_form) {
  const double w = 7.0, zeta = 0.05, W = 3.0;
  const auto r = rd::covariance_response(oscillator(w, zeta), MatrixXd::Constant(1, 1, W));
  BOOST_TEST(r.output(0, 0) == W / (4.0 * zeta * w * w * w), boost::test_tools::tolerance(1e-12));
  BOOST_TEST(r.output(1, 1) == W / (4.0 * zeta * w), boost::test_tools::tolerance(1e-12));
  BOOST_TEST(std::abs(r.output(0, 1)) <= 1e-14); // stationary: E[x x'] = 0
  // The acceleration of the mass is driven directly: D = 1, so its variance is infinite.
  const auto acc = rd::acceleration_output(oscillator(w, zeta), (MatrixXd(1, 2) << 1.0, 0.0).finished());
  BOOST_TEST(acc.D(0, 0) == 1.0);
  BOOST_CHECK_THROW((void)rd::covariance_response(acc, MatrixXd::Constant(1, 1, W)), walters::domain_error);
}

BOOST_AUTO_TEST_CASE(base_excited_acceleration) {
  // A mass on a spring-damper over a base driven by a first-order filtered input z_b:
  // x'' = -w^2 (x - z_b) - 2 zeta w (x' - z_b'), z_b' = -a z_b + n. Position H = [1 0 0] is not
  // driven directly, but x'' contains z_b' and so n: acceleration_output finds D = 2 zeta w.
  const double w = 5.0, zeta = 0.3, a = 2.0;
  walters::control::StateSpace s{(MatrixXd(3, 3) << 0, 1, 0, -w * w, -2 * zeta * w, w * w - 2 * zeta * w * a, 0, 0, -a).finished(),
                                 (MatrixXd(3, 1) << 0, 2 * zeta * w, 1).finished(), MatrixXd::Identity(3, 3),
                                 MatrixXd::Zero(3, 1)};
  const auto acc = rd::acceleration_output(s, (MatrixXd(1, 3) << 1, 0, 0).finished());
  BOOST_TEST(acc.D(0, 0) == 2 * zeta * w, boost::test_tools::tolerance(1e-14));
  // Independent check of C = H A^2 from the equations above.
  const MatrixXd expected = s.A.row(1); // H A = A.row(0) = e_1^T, so H A^2 = A.row(1)
  BOOST_TEST((acc.C - expected).norm() <= 1e-12);
  BOOST_CHECK_THROW((void)rd::acceleration_output(s, (MatrixXd(1, 3) << 0, 1, 0).finished()), walters::domain_error);
}

BOOST_AUTO_TEST_CASE(cascade_of_two_lags) {
  // 1/(s+1) then 1/(s+2) driven by unit white noise: var = int |1/((jw+1)(jw+2))|^2 dw / 2pi
  // = 1/(2 * 1 * 2 * (1 + 2)) = 1/12 (the standard table of integrals I_2 = b0^2/(2 a0 a1)).
  const walters::control::StateSpace g1{MatrixXd::Constant(1, 1, -1.0), MatrixXd::Constant(1, 1, 1.0),
                                        MatrixXd::Constant(1, 1, 1.0), MatrixXd::Zero(1, 1)};
  const walters::control::StateSpace g2{MatrixXd::Constant(1, 1, -2.0), MatrixXd::Constant(1, 1, 1.0),
                                        MatrixXd::Constant(1, 1, 1.0), MatrixXd::Zero(1, 1)};
  const auto s = rd::cascade(g1, g2);
  BOOST_TEST(rd::covariance_response(s, MatrixXd::Identity(1, 1)).output(0, 0) == 1.0 / 12.0, boost::test_tools::tolerance(1e-13));
  const walters::control::StateSpace split{MatrixXd::Zero(0, 0), MatrixXd::Zero(0, 1), MatrixXd::Zero(2, 0), MatrixXd::Ones(2, 1)};
  BOOST_CHECK_THROW((void)rd::cascade(split, g1), walters::domain_error); // 2 outputs into 1 input
}

BOOST_AUTO_TEST_CASE(periodic_response) {
  // G = 1/(s + a): a single harmonic a_0 c_1 cos(W t) gives RMS |c_1| a_0 / sqrt(2 (a^2 + W^2)).
  const double a = 3.0, w = 4.0;
  const walters::control::StateSpace g{MatrixXd::Constant(1, 1, -a), MatrixXd::Constant(1, 1, 1.0),
                                       MatrixXd::Constant(1, 1, 1.0), MatrixXd::Zero(1, 1)};
  BOOST_TEST(rd::periodic_rms(g, {0.5, -0.5}, 2.0, w) == 1.0 / std::sqrt(2.0 * (a * a + w * w)), boost::test_tools::tolerance(1e-14));
  // Two harmonics add in power.
  const double two = rd::periodic_rms(g, {0.0, 1.0, 1.0}, 1.0, w);
  BOOST_TEST(two * two == 0.5 / (a * a + w * w) + 0.5 / (a * a + 4 * w * w), boost::test_tools::tolerance(1e-14));
  BOOST_CHECK_THROW((void)rd::periodic_rms(g, {1.0}, 1.0, w), walters::domain_error);
  BOOST_CHECK_THROW((void)rd::periodic_rms(g, {0.0, 1.0}, 1.0, 0.0), walters::domain_error);
}

BOOST_AUTO_TEST_CASE(rejects_unstable_and_bad_intensity) {
  BOOST_CHECK_THROW((void)rd::covariance_response(oscillator(2.0, -0.1), MatrixXd::Identity(1, 1)), walters::domain_error);
  BOOST_CHECK_THROW((void)rd::covariance_response(oscillator(2.0, 0.1), MatrixXd::Constant(1, 1, -1.0)), walters::domain_error);
  BOOST_CHECK_THROW((void)rd::covariance_response(oscillator(2.0, 0.1), MatrixXd::Identity(2, 2)), walters::domain_error);
}

BOOST_AUTO_TEST_SUITE_END()
