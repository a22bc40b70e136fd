// Frequency response G(jw) = C (jw I - A)^-1 B + D and its dB/phase helpers.
#include <boost/test/unit_test.hpp>

#include "walters/control/errors.hpp"
#include "walters/control/frequency_response.hpp"

#include <cmath>
#include <complex>
#include <numbers>
#include <random>

BOOST_AUTO_TEST_SUITE(test_frequency_response)

namespace ctl = walters::control;
namespace tt = boost::test_tools;
using Eigen::MatrixXd;
using cd = std::complex<double>;

BOOST_AUTO_TEST_CASE(first_order_lag_is_analytic) {
  // G(s) = 1/(s + a): |G| = 1/sqrt(w^2 + a^2), arg G = -atan(w/a) (analytic).
  const double a = 2.0;
  const auto omega = ctl::logspace_omega(1e-2, 1e3, 50);
  const auto fr = ctl::frequency_response(MatrixXd::Constant(1, 1, -a), MatrixXd::Ones(1, 1),
                                          MatrixXd::Ones(1, 1), MatrixXd::Zero(1, 1), omega);
  const auto db = fr.magnitude_db(0, 0);
  const auto ph = fr.phase_deg(0, 0);
  for (Eigen::Index k = 0; k < omega.size(); ++k) {
    const double w = omega(k);
    BOOST_TEST(db(k) == -10.0 * std::log10(w * w + a * a), tt::tolerance(1e-12));
    BOOST_TEST(ph(k) == -std::atan(w / a) * 180.0 / std::numbers::pi, tt::tolerance(1e-12));
  }
}

BOOST_AUTO_TEST_CASE(random_mimo_matches_dense_solve) {
  // Independent method: dense complex LU of (jw I - A) for each w.
  std::mt19937 gen(7);
  std::normal_distribution<double> nd;
  const int n = 12, m = 3, p = 2;
  MatrixXd a = MatrixXd::NullaryExpr(n, n, [&] { return nd(gen); });
  MatrixXd b = MatrixXd::NullaryExpr(n, m, [&] { return nd(gen); });
  MatrixXd c = MatrixXd::NullaryExpr(p, n, [&] { return nd(gen); });
  MatrixXd d = MatrixXd::NullaryExpr(p, m, [&] { return nd(gen); });
  a.diagonal().array() -= 5.0;
  const auto omega = ctl::logspace_omega(1e-3, 1e3, 40);
  const auto fr = ctl::frequency_response(a, b, c, d, omega);
  double worst = 0.0;
  for (Eigen::Index k = 0; k < omega.size(); ++k) {
    Eigen::MatrixXcd m_ = -a.cast<cd>();
    m_.diagonal().array() += cd(0.0, omega(k));
    const Eigen::MatrixXcd g = c.cast<cd>() * m_.partialPivLu().solve(b.cast<cd>()) + d.cast<cd>();
    worst = std::max(worst, (fr.values[static_cast<std::size_t>(k)] - g).norm() / g.norm());
  }
  BOOST_TEST(worst < 1e-12);
  BOOST_TEST_MESSAGE("worst relative difference to dense LU: " << worst);
}

BOOST_AUTO_TEST_CASE(phase_unwrapping_of_a_triple_lag) {
  // (1/(s+1))^3: phase -3 atan(w), reaching -270 deg; unwrapped must be continuous.
  MatrixXd a(3, 3);
  a << -1, 1, 0, 0, -1, 1, 0, 0, -1;
  MatrixXd b = MatrixXd::Zero(3, 1), c = MatrixXd::Zero(1, 3);
  b(2, 0) = 1;
  c(0, 0) = 1;
  const auto omega = ctl::logspace_omega(1e-2, 1e2, 200);
  const auto ph = ctl::frequency_response(a, b, c, MatrixXd::Zero(1, 1), omega).phase_deg(0, 0);
  for (Eigen::Index k = 0; k < omega.size(); ++k)
    BOOST_TEST(ph(k) == -3.0 * std::atan(omega(k)) * 180.0 / std::numbers::pi, tt::tolerance(1e-10));
}

BOOST_AUTO_TEST_CASE(bad_input_is_refused) {
  const MatrixXd a = MatrixXd::Zero(2, 2);
  BOOST_CHECK_THROW((void)ctl::frequency_response(a, MatrixXd::Ones(3, 1), MatrixXd::Ones(1, 2),
                                                  MatrixXd::Zero(1, 1), Eigen::VectorXd::Ones(1)),
                    ctl::dimension_error);
  // jw = 0 is an eigenvalue of A = 0.
  BOOST_CHECK_THROW((void)ctl::frequency_response(a, MatrixXd::Ones(2, 1), MatrixXd::Ones(1, 2),
                                                  MatrixXd::Zero(1, 1), Eigen::VectorXd::Zero(1)),
                    ctl::convergence_error);
}

BOOST_AUTO_TEST_SUITE_END()
