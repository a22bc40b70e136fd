// Exact zero-order-hold discretisation (Section 3.3.3 time responses), against closed forms.
#include <boost/test/unit_test.hpp>

#include "walters/control/errors.hpp"
#include "walters/control/time_response.hpp"
#include "walters/error.hpp"

#include <cmath>

BOOST_AUTO_TEST_SUITE(test_time_response)

namespace ctl = walters::control;
namespace tt = boost::test_tools;

BOOST_AUTO_TEST_CASE(first_order_lag) {
  // xdot = a x + b u: Phi = e^{ah}, Gamma = (e^{ah} - 1) b / a (analytic).
  const double a = -2.0, b = 3.0, h = 0.1;
  const auto z = ctl::zoh_discretise(Eigen::MatrixXd::Constant(1, 1, a), Eigen::MatrixXd::Constant(1, 1, b), h);
  BOOST_TEST(z.Phi(0, 0) == std::exp(a * h), tt::tolerance(1e-14));
  BOOST_TEST(z.Gamma(0, 0) == (std::exp(a * h) - 1.0) * b / a, tt::tolerance(1e-14));
}

BOOST_AUTO_TEST_CASE(double_integrator) {
  // xdot = [x2, u]: Phi = [[1, h], [0, 1]], Gamma = [h^2/2, h] (analytic).
  Eigen::MatrixXd a(2, 2), b(2, 1);
  a << 0, 1, 0, 0;
  b << 0, 1;
  const double h = 0.25;
  const auto z = ctl::zoh_discretise(a, b, h);
  BOOST_TEST(z.Phi(0, 0) == 1.0, tt::tolerance(1e-15));
  BOOST_TEST(z.Phi(0, 1) == h, tt::tolerance(1e-15));
  BOOST_TEST(std::abs(z.Phi(1, 0)) < 1e-15);
  BOOST_TEST(z.Phi(1, 1) == 1.0, tt::tolerance(1e-15));
  BOOST_TEST(z.Gamma(0, 0) == h * h / 2.0, tt::tolerance(1e-14));
  BOOST_TEST(z.Gamma(1, 0) == h, tt::tolerance(1e-15));
}

BOOST_AUTO_TEST_CASE(undamped_oscillator) {
  // xdot = [x2, -w^2 x1 + u]: Phi = [[cos wh, sin(wh)/w], [-w sin wh, cos wh]],
  // Gamma = [(1 - cos wh)/w^2, sin(wh)/w] (analytic).
  const double w = 3.0, h = 0.2;
  Eigen::MatrixXd a(2, 2), b(2, 1);
  a << 0, 1, -w * w, 0;
  b << 0, 1;
  const auto z = ctl::zoh_discretise(a, b, h);
  BOOST_TEST(z.Phi(0, 0) == std::cos(w * h), tt::tolerance(1e-13));
  BOOST_TEST(z.Phi(0, 1) == std::sin(w * h) / w, tt::tolerance(1e-13));
  BOOST_TEST(z.Phi(1, 0) == -w * std::sin(w * h), tt::tolerance(1e-13));
  BOOST_TEST(z.Gamma(0, 0) == (1.0 - std::cos(w * h)) / (w * w), tt::tolerance(1e-13));
  BOOST_TEST(z.Gamma(1, 0) == std::sin(w * h) / w, tt::tolerance(1e-13));
}

BOOST_AUTO_TEST_CASE(rejects_bad_interval_and_shapes) {
  const Eigen::MatrixXd one = Eigen::MatrixXd::Constant(1, 1, 1.0);
  BOOST_CHECK_THROW((void)ctl::zoh_discretise(one, one, 0.0), walters::domain_error);
  BOOST_CHECK_THROW((void)ctl::zoh_discretise(one, one, -0.1), walters::domain_error);
  BOOST_CHECK_THROW((void)ctl::zoh_discretise(one, Eigen::MatrixXd::Zero(2, 1), 0.1), ctl::dimension_error);
}

BOOST_AUTO_TEST_SUITE_END()
