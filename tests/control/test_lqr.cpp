// Section 3.3.3 LQR gain, Eq. (3.92) optimal cost, and the Bryson weights.
#include <boost/test/unit_test.hpp>

#include "expect_error.hpp"
#include "walters/control/bryson.hpp"
#include "walters/control/errors.hpp"
#include "walters/control/lqr.hpp"
#include "walters/control/time_response.hpp"

#include <cmath>
#include <limits>

BOOST_AUTO_TEST_SUITE(test_lqr)

namespace ctl = walters::control;
namespace tt = boost::test_tools;
using Eigen::MatrixXd;
using Eigen::VectorXd;

BOOST_AUTO_TEST_CASE(double_integrator_gain_and_poles) {
  // Q = I, R = 1: K = [sqrt3 1; 1 sqrt3], G = [1 sqrt3], closed-loop characteristic
  // s^2 + sqrt3 s + 1, poles (-sqrt3 +- i)/2 (analytic).
  MatrixXd a(2, 2), b(2, 1);
  a << 0, 1, 0, 0;
  b << 0, 1;
  const auto res = ctl::lqr(a, b, MatrixXd::Identity(2, 2), MatrixXd::Identity(1, 1));
  const double s3 = std::sqrt(3.0);
  BOOST_TEST(res.G(0, 0) == 1.0, tt::tolerance(1e-14));
  BOOST_TEST(res.G(0, 1) == s3, tt::tolerance(1e-14));
  for (Eigen::Index i = 0; i < 2; ++i) {
    BOOST_TEST(res.closed_loop_poles(i).real() == -s3 / 2, tt::tolerance(1e-14));
    BOOST_TEST(std::abs(res.closed_loop_poles(i).imag()) == 0.5, tt::tolerance(1e-14));
  }
  BOOST_TEST(res.relative_residual < 1e-15);
}

BOOST_AUTO_TEST_CASE(cost_of_the_closed_loop_equals_x0_k_x0) {
  // Eq. (3.92) evaluated independently: J = int x^T (Q + G^T R G) x dt along the closed loop,
  // by the ZOH-sampled trajectory and the trapezoid rule on a fine grid, vs x0^T K x0.
  MatrixXd a(3, 3), b(3, 2);
  a << 0.2, 1.0, 0.0, -1.0, -0.3, 0.5, 0.0, 0.4, -0.1;
  b << 1.0, 0.0, 0.0, 0.5, 0.3, 1.0;
  const MatrixXd q = (MatrixXd(3, 3) << 2, 0.5, 0, 0.5, 1, 0, 0, 0, 0.5).finished();
  const MatrixXd r = (MatrixXd(2, 2) << 1, 0.2, 0.2, 2).finished();
  const auto res = ctl::lqr(a, b, q, r);
  const VectorXd x0 = (VectorXd(3) << 1.0, -0.5, 2.0).finished();
  const MatrixXd acl = a - b * res.G;
  const double h = 1e-3;
  const int steps = 40001; // 40 s; slowest closed-loop mode decays well before
  const auto traj = ctl::simulate_zoh(acl, MatrixXd::Zero(3, 1), MatrixXd::Identity(3, 3),
                                      MatrixXd::Zero(3, 1), MatrixXd::Zero(steps, 1), h, x0);
  const MatrixXd w = q + res.G.transpose() * r * res.G;
  double j = 0.0;
  for (int k = 0; k < steps; ++k) {
    const VectorXd x = traj.x.row(k).transpose();
    j += (k == 0 || k == steps - 1 ? 0.5 : 1.0) * h * x.dot(w * x);
  }
  // Trapezoid error O(h^2) relative ~ 1e-7 here.
  BOOST_TEST(j == ctl::optimal_cost(res.K, x0), tt::tolerance(1e-6));
}

BOOST_AUTO_TEST_CASE(lqr_refuses_indefinite_q) {
  MatrixXd a = MatrixXd::Identity(2, 2), b = MatrixXd::Identity(2, 2);
  const MatrixXd q = Eigen::Vector2d(1.0, -1.0).asDiagonal();
  bool thrown = false;
  try {
    (void)ctl::lqr(a, b, q, MatrixXd::Identity(2, 2));
  } catch (const ctl::q_not_positive_semidefinite_error& e) {
    thrown = true;
    BOOST_TEST(std::string(e.what()).find("Q not positive semidefinite") != std::string::npos);
    BOOST_TEST(e.reference() == "Section 3.3.3 LQR");
  }
  BOOST_TEST(thrown);
}

BOOST_AUTO_TEST_CASE(bryson_weights_follow_the_rule) {
  // Q = C^T diag(1/y_max^2) C, R = rho diag(1/u_max^2), by hand for a 2x3 C.
  const MatrixXd c = (MatrixXd(2, 3) << 1, 0, 2, 0, 3, 0).finished();
  const VectorXd ymax = Eigen::Vector2d(0.5, 2.0);
  const VectorXd umax = Eigen::Vector2d(0.1, 4.0);
  const auto w = ctl::bryson_weights(c, ymax, umax, 3.0);
  const MatrixXd q_hand = (MatrixXd(3, 3) << 4, 0, 8, 0, 9.0 / 4, 0, 8, 0, 16).finished();
  BOOST_TEST((w.Q - q_hand).norm() <= 1e-14 * q_hand.norm());
  BOOST_TEST(w.R(0, 0) == 300.0, tt::tolerance(1e-15));
  BOOST_TEST(w.R(1, 1) == 3.0 / 16.0, tt::tolerance(1e-15));
  BOOST_TEST(w.R(0, 1) == 0.0);
  // With C = I the state weight is diagonal and definite, as the thesis says of the method.
  const MatrixXd qi = ctl::bryson_q(MatrixXd::Identity(2, 2), ymax);
  BOOST_TEST(qi(0, 0) == 4.0);
  BOOST_TEST(qi(1, 1) == 0.25);
  BOOST_TEST(qi(0, 1) == 0.0);
  WALTERS_CHECK_DOMAIN_ERROR(ctl::bryson_r(umax, 0.0), "Section 3.3.3 Bryson weights", "rho", "got 0");
  WALTERS_CHECK_DOMAIN_ERROR(ctl::bryson_q(c, Eigen::Vector2d(1.0, -2.0)),
                             "Section 3.3.3 Bryson weights", "y_max(1)", "got -2");
  BOOST_CHECK_THROW((void)ctl::bryson_q(c, VectorXd::Ones(3)), ctl::dimension_error);
}

BOOST_AUTO_TEST_SUITE_END()
