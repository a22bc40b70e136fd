// Numerical checks of the steps of derivations/robust_control.md.
#include <boost/test/unit_test.hpp>

#include "hinf_test_plant.hpp"
#include "walters/linalg/lapack.hpp"
#include "walters/control/frequency_response.hpp"
#include "walters/control/hinf.hpp"
#include "walters/control/kalman.hpp"
#include "walters/control/lqg.hpp"
#include "walters/control/lqr.hpp"

#include <cmath>
#include <random>

BOOST_AUTO_TEST_SUITE(check_robust_control)

namespace ctl = walters::control;
using Eigen::MatrixXd;
using cd = std::complex<double>;

namespace {
MatrixXd m1(double v) { return MatrixXd::Constant(1, 1, v); }
}

BOOST_AUTO_TEST_CASE(filter_completing_the_square) {
  // (A-LC)P + P(A-LC)^T + GWG^T + LVL^T = Ric(P) + (L - PC^T V^-1) V (L - PC^T V^-1)^T for any L, P.
  std::mt19937 gen(5);
  std::normal_distribution<double> nd;
  const auto rnd = [&](int r, int c) { return MatrixXd::NullaryExpr(r, c, [&] { return nd(gen); }); };
  const MatrixXd a = rnd(3, 3), c = rnd(2, 3), g = rnd(3, 2), l = rnd(3, 2);
  MatrixXd p = rnd(3, 3);
  p = (p * p.transpose()).eval();
  const MatrixXd w = MatrixXd::Identity(2, 2), v = (MatrixXd(2, 2) << 2.0, 0.3, 0.3, 1.0).finished();
  const MatrixXd lhs = (a - l * c) * p + p * (a - l * c).transpose() + g * w * g.transpose() + l * v * l.transpose();
  const MatrixXd l0 = p * c.transpose() * v.inverse();
  const MatrixXd ric = a * p + p * a.transpose() + g * w * g.transpose() - p * c.transpose() * v.inverse() * c * p;
  const MatrixXd rhs = ric + (l - l0) * v * (l - l0).transpose();
  BOOST_TEST((lhs - rhs).norm() <= 1e-12 * lhs.norm());
}

BOOST_AUTO_TEST_CASE(ltr_recovery_limit) {
  // Minimum phase: the LQG loop at the plant input converges to the LQR loop at s = j; a plant
  // zero in the right half plane (s = +2) leaves a gap that does not close.
  const MatrixXd a = (MatrixXd(2, 2) << 0, 1, 3, -2).finished(), b = (MatrixXd(2, 1) << 0, 1).finished();
  const MatrixXd q = MatrixXd::Identity(2, 2), r = m1(1.0);
  const auto k = ctl::lqr(a, b, q, r);
  const Eigen::VectorXd w = (Eigen::VectorXd(1) << 1.0).finished();
  const cd lqr_loop = ctl::frequency_response(a, b, k.G, m1(0.0), w).values[0](0, 0);
  const auto gap = [&](const MatrixXd& c, double qq) {
    const auto res = ctl::lqg_ltr(a, b, c, q, r, b, m1(1.0), m1(1.0), qq);
    const ctl::StateSpace plant{a, b, c, m1(0.0)};
    const auto loop = ctl::plant_input_loop(plant, res.controller);
    return std::abs(ctl::frequency_response(loop.A, loop.B, loop.C, loop.D, w).values[0](0, 0) - lqr_loop);
  };
  const MatrixXd c_mp = (MatrixXd(1, 2) << 2, 1).finished();   // zero at s = -2
  const MatrixXd c_nmp = (MatrixXd(1, 2) << -2, 1).finished(); // zero at s = +2
  BOOST_TEST(gap(c_mp, 1e8) < 1e-2 * gap(c_mp, 1.0));
  BOOST_TEST(gap(c_nmp, 1e8) > 0.1 * gap(c_nmp, 1.0));
}

BOOST_AUTO_TEST_CASE(dgkf_scalar_closed_form) {
  // xdot = a x + w1 + u, z = [x; u], y = x + w2: X_inf = (a + sqrt(a^2 + s))/s, s = 1 - 1/g^2.
  const double a = 1.0, g = 5.0;
  const ctl::GeneralizedPlant p = scalar_hinf_plant(a); // tests/support
  const auto r = ctl::hinf_controller(p, g);
  const double s = 1.0 - 1.0 / (g * g);
  BOOST_TEST(r.X(0, 0) == (a + std::sqrt(a * a + s)) / s, boost::test_tools::tolerance(1e-10));
  BOOST_TEST(r.Y(0, 0) == (a + std::sqrt(a * a + s)) / s, boost::test_tools::tolerance(1e-10));
}

BOOST_AUTO_TEST_CASE(hamiltonian_eigenvalue_at_a_singular_value) {
  // gamma = sigma_max(G(j w0)) makes j w0 an eigenvalue of H(gamma) (Boyd-Balakrishnan-Kabamba).
  const double wn = 2.0, z = 0.1, w0 = 1.3;
  const MatrixXd a = (MatrixXd(2, 2) << 0, 1, -wn * wn, -2 * z * wn).finished();
  const MatrixXd b = (MatrixXd(2, 1) << 0, wn * wn).finished(), c = (MatrixXd(1, 2) << 1, 0).finished();
  const Eigen::VectorXd w = (Eigen::VectorXd(1) << w0).finished();
  const double gamma = std::abs(ctl::frequency_response(a, b, c, m1(0.0), w).values[0](0, 0));
  MatrixXd h(4, 4);
  h << a, b * b.transpose() / gamma, -c.transpose() * c / gamma, -a.transpose();
  const Eigen::MatrixXcd m = h.cast<cd>() - cd(0.0, w0) * Eigen::MatrixXcd::Identity(4, 4);
  const double smin = walters::linalg::complex_singular_values(m)(3);
  BOOST_TEST(smin <= 1e-12 * h.norm());
}

BOOST_AUTO_TEST_SUITE_END()
