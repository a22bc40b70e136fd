// Steady-state Kalman filter (walters/control/kalman.hpp): known scalar answers, duality with
// the CARE of Section 3.3.3, the filter Riccati residual and every precondition.
#include <boost/test/unit_test.hpp>

#include "walters/linalg/lapack.hpp"
#include "walters/control/care.hpp"
#include "walters/control/kalman.hpp"
#include "walters/control/synthesis_errors.hpp"
#include "walters/error.hpp"

#include <cmath>
#include <random>
#include <string>

BOOST_AUTO_TEST_SUITE(test_kalman)

namespace ctl = walters::control;
using Eigen::MatrixXd;

namespace {
MatrixXd m1(double v) { return MatrixXd::Constant(1, 1, v); }
MatrixXd random(int r, int c, unsigned seed) {
  std::mt19937 gen(seed);
  std::normal_distribution<double> nd;
  return MatrixXd::NullaryExpr(r, c, [&] { return nd(gen); });
}
} // namespace

BOOST_AUTO_TEST_CASE(scalar_filter_closed_form) {
  // xdot = a x + w, y = x + v: 2 a P + W - P^2 / V = 0, stabilising root
  // P = V (a + sqrt(a^2 + W/V)), estimator pole a - P/V = -sqrt(a^2 + W/V) (textbook algebra).
  struct Row { double a, w, v; };
  const Row rows[] = {{-1.0, 1.0, 1.0}, {1.0, 1.0, 1.0}, {2.0, 0.5, 0.01}, {-3.0, 100.0, 2.0}, {0.0, 1.0, 4.0}};
  for (const Row& r : rows) {
    const auto k = ctl::kalman(m1(r.a), m1(1.0), m1(1.0), m1(r.w), m1(r.v));
    const double p = r.v * (r.a + std::sqrt(r.a * r.a + r.w / r.v));
    BOOST_TEST(k.P(0, 0) == p, boost::test_tools::tolerance(1e-12));
    BOOST_TEST(k.L(0, 0) == p / r.v, boost::test_tools::tolerance(1e-12));
    BOOST_TEST(k.estimator_poles(0).real() == -std::sqrt(r.a * r.a + r.w / r.v), boost::test_tools::tolerance(1e-12));
  }
}

BOOST_AUTO_TEST_CASE(duality_with_the_care) {
  // The filter Riccati equation is the CARE for (A^T, C^T, G W G^T, V): P equals solve_care's K.
  const MatrixXd a = random(5, 5, 11), g = random(5, 2, 12), c = random(2, 5, 13);
  const MatrixXd w = (MatrixXd(2, 2) << 2.0, 0.5, 0.5, 1.0).finished();
  const MatrixXd v = (MatrixXd(2, 2) << 0.3, 0.1, 0.1, 0.2).finished();
  const auto k = ctl::kalman(a, g, c, w, v);
  const auto care = ctl::solve_care(a.transpose(), c.transpose(), g * w * g.transpose(), v);
  BOOST_TEST((k.P - care.K).norm() <= 1e-12 * care.K.norm());
  BOOST_TEST((k.L - k.P * c.transpose() * v.inverse()).norm() <= 1e-12 * k.L.norm());
  // Residual of A P + P A^T + G W G^T - P C^T V^-1 C P = 0.
  const MatrixXd res = a * k.P + k.P * a.transpose() + g * w * g.transpose() - k.P * c.transpose() * v.inverse() * c * k.P;
  BOOST_TEST(res.norm() <= 1e-10 * (1.0 + a.norm() * k.P.norm() + k.P.squaredNorm() * c.squaredNorm() / 0.1));
  BOOST_TEST(k.estimator_poles.real().maxCoeff() < 0.0);
  BOOST_TEST(walters::linalg::symmetric_eigenvalues(k.P).minCoeff() >= -1e-12 * k.P.norm());
}

BOOST_AUTO_TEST_CASE(filter_is_the_minimum_variance_gain) {
  // Any other stabilising gain L' gives a larger error covariance: the Lyapunov solution of
  // (A - L'C) P' + P'(A - L'C)^T + G W G^T + L' V L'^T = 0 exceeds P (independent check by
  // perturbing the gain).
  const MatrixXd a = (MatrixXd(2, 2) << 0.0, 1.0, -2.0, -0.3).finished();
  const MatrixXd g = (MatrixXd(2, 1) << 0.0, 1.0).finished(), c = (MatrixXd(1, 2) << 1.0, 0.0).finished();
  const auto k = ctl::kalman(a, g, c, m1(1.0), m1(0.1));
  for (double eps : {-0.1, 0.1}) {
    const MatrixXd lp = k.L * (1.0 + eps);
    const MatrixXd f = a - lp * c;
    // Solve f P + P f^T + Q = 0 by Kronecker vectorisation (2x2).
    const MatrixXd qq = g * g.transpose() + lp * 0.1 * lp.transpose();
    MatrixXd kron = MatrixXd::Zero(4, 4);
    const MatrixXd i2 = MatrixXd::Identity(2, 2);
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j) kron.block(2 * i, 2 * j, 2, 2) = f * i2(i, j) + i2 * f(i, j);
    Eigen::VectorXd vq = Eigen::Map<const Eigen::VectorXd>(qq.data(), 4);
    Eigen::VectorXd vp = kron.lu().solve(-vq);
    const MatrixXd pp = Eigen::Map<MatrixXd>(vp.data(), 2, 2);
    BOOST_TEST(pp.trace() > k.P.trace());
  }
}

BOOST_AUTO_TEST_CASE(preconditions) {
  const MatrixXd a = (MatrixXd(2, 2) << 1.0, 0.0, 0.0, -1.0).finished();
  const MatrixXd g = MatrixXd::Identity(2, 2), c = (MatrixXd(1, 2) << 1.0, 0.0).finished();
  BOOST_CHECK_THROW((void)ctl::kalman(a, g, c, MatrixXd::Identity(2, 2), m1(0.0)), ctl::covariance_error);
  BOOST_CHECK_THROW((void)ctl::kalman(a, g, c, MatrixXd::Identity(2, 2), m1(-1.0)), ctl::covariance_error);
  BOOST_CHECK_THROW((void)ctl::kalman(a, g, c, -MatrixXd::Identity(2, 2), m1(1.0)), ctl::covariance_error);
  const MatrixXd wasym = (MatrixXd(2, 2) << 1.0, 0.5, 0.0, 1.0).finished();
  BOOST_CHECK_THROW((void)ctl::kalman(a, g, c, wasym, m1(1.0)), ctl::covariance_error);
  // Unstable mode lambda = 1 unobserved by C = [0 1].
  const MatrixXd c2 = (MatrixXd(1, 2) << 0.0, 1.0).finished();
  BOOST_CHECK_THROW((void)ctl::kalman(a, g, c2, MatrixXd::Identity(2, 2), m1(1.0)), ctl::not_detectable_error);
  BOOST_CHECK_THROW((void)ctl::kalman(a, g, MatrixXd::Ones(1, 3), MatrixXd::Identity(2, 2), m1(1.0)), ctl::dimension_error);
  BOOST_CHECK_THROW((void)ctl::kalman(a, g, c, MatrixXd::Identity(3, 3), m1(1.0)), ctl::dimension_error);
  // G W G^T overflows (entries 1e400): named as such, not as the dual CARE's Q.
  try {
    (void)ctl::kalman(a, 1e200 * g, c, MatrixXd::Identity(2, 2), m1(1.0));
    BOOST_ERROR("an overflowing G W G^T was accepted");
  } catch (const walters::domain_error& e) {
    BOOST_TEST(std::string(e.what()).find("G W G^T") != std::string::npos);
  }
  MatrixXd bad = a;
  bad(0, 1) = std::nan("");
  BOOST_CHECK_THROW((void)ctl::kalman(bad, g, c, MatrixXd::Identity(2, 2), m1(1.0)), ctl::non_finite_error);
  try {
    (void)ctl::kalman(a, g, c, MatrixXd::Identity(2, 2), m1(-1.0));
  } catch (const ctl::control_error& e) {
    BOOST_TEST(std::string(e.what()).find("V not positive definite") != std::string::npos);
  }
}

BOOST_AUTO_TEST_SUITE_END()
