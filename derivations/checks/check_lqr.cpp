// Numerical checks of the steps of derivations/lqr.md.
#include <boost/test/unit_test.hpp>

#include "walters/control/care.hpp"
#include "walters/control/frequency_response.hpp"
#include "walters/control/lqr.hpp"


#include <complex>
#include <random>

BOOST_AUTO_TEST_SUITE(check_lqr)

namespace ctl = walters::control;
using Eigen::MatrixXd;
using cd = std::complex<double>;

namespace {
struct Case {
  MatrixXd a, b, q, r;
};
Case make_case() {
  std::mt19937 gen(314);
  std::normal_distribution<double> nd;
  const auto rnd = [&](int r, int c) { return MatrixXd::NullaryExpr(r, c, [&] { return nd(gen); }); };
  Case c{rnd(4, 4), rnd(4, 2), MatrixXd(), MatrixXd()};
  const MatrixXd cc = rnd(2, 4);
  c.q = cc.transpose() * cc;
  c.r = (MatrixXd(2, 2) << 2.0, 0.3, 0.3, 1.0).finished();
  return c;
}
} // namespace

BOOST_AUTO_TEST_CASE(completing_the_square) {
  // x^T Q x + u^T R u + dV/dt = x^T R(K) x + (u + Gx)^T R (u + Gx) for any x, u, symmetric K.
  const Case c = make_case();
  std::mt19937 gen(1);
  std::normal_distribution<double> nd;
  MatrixXd k = MatrixXd::NullaryExpr(4, 4, [&] { return nd(gen); });
  k = (k + k.transpose()).eval();
  const MatrixXd g = c.r.llt().solve(c.b.transpose() * k);
  const MatrixXd res = ctl::care_residual(c.a, c.b, c.q, c.r, k);
  for (int t = 0; t < 5; ++t) {
    const Eigen::VectorXd x = Eigen::VectorXd::NullaryExpr(4, [&] { return nd(gen); });
    const Eigen::VectorXd u = Eigen::VectorXd::NullaryExpr(2, [&] { return nd(gen); });
    const double vdot = x.dot((k * c.a + c.a.transpose() * k) * x) + 2.0 * u.dot(c.b.transpose() * k * x);
    const double lhs = x.dot(c.q * x) + u.dot(c.r * u) + vdot;
    const Eigen::VectorXd w = u + g * x;
    const double rhs = x.dot(res * x) + w.dot(c.r * w);
    BOOST_TEST(std::abs(lhs - rhs) <= 1e-12 * (std::abs(lhs) + 1.0));
  }
}

BOOST_AUTO_TEST_CASE(hamiltonian_spectrum_is_symmetric_and_splits_at_the_solution) {
  const Case c = make_case();
  const MatrixXd s = c.b * c.r.inverse() * c.b.transpose();
  MatrixXd h(8, 8), j = MatrixXd::Zero(8, 8);
  h << c.a, -s, -c.q, -c.a.transpose();
  j.topRightCorner(4, 4).setIdentity();
  j.bottomLeftCorner(4, 4) = -MatrixXd::Identity(4, 4);
  // J H symmetric.
  BOOST_TEST(((j * h) - (j * h).transpose()).norm() <= 1e-14 * h.norm());
  // H [I; K] = [I; K] (A - S K) at the stabilising K.
  const auto sol = ctl::solve_care(c.a, c.b, c.q, c.r);
  MatrixXd ik(8, 4);
  ik << MatrixXd::Identity(4, 4), sol.K;
  BOOST_TEST((h * ik - ik * (c.a - s * sol.K)).norm() <= 1e-12 * h.norm() * ik.norm());
}

BOOST_AUTO_TEST_CASE(kalman_identity) {
  // (I + L)^* R (I + L) = R + P^* Q P with P = (jw I - A)^-1 B, L = G P, at the LQR gain.
  const Case c = make_case();
  const auto d = ctl::lqr(c.a, c.b, c.q, c.r);
  for (double w : {0.01, 0.3, 1.0, 4.0, 50.0}) {
    Eigen::MatrixXcd m = -c.a.cast<cd>();
    m.diagonal().array() += cd(0.0, w);
    const Eigen::MatrixXcd p = m.partialPivLu().solve(c.b.cast<cd>());
    const Eigen::MatrixXcd f = Eigen::MatrixXcd::Identity(2, 2) + d.G.cast<cd>() * p;
    const Eigen::MatrixXcd lhs = f.adjoint() * c.r.cast<cd>() * f;
    const Eigen::MatrixXcd rhs = c.r.cast<cd>() + p.adjoint() * c.q.cast<cd>() * p;
    BOOST_TEST((lhs - rhs).norm() <= 1e-11 * rhs.norm());
  }
}

BOOST_AUTO_TEST_SUITE_END()
