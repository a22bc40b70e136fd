// The (1 - cos) gust (walters/ride/discrete_gust.hpp): shape and integral (U_m H, closed form),
// and the response of a first-order lag y' = a (U - y) integrated by Boost.Odeint against
// its closed-form convolution.
#include <boost/math/quadrature/tanh_sinh.hpp>
#include <boost/numeric/odeint.hpp>
#include <boost/test/unit_test.hpp>

#include "walters/error.hpp"
#include "walters/ride/discrete_gust.hpp"

#include <array>
#include <cmath>
#include <numbers>

BOOST_AUTO_TEST_SUITE(test_discrete_gust)

namespace rd = walters::ride;

BOOST_AUTO_TEST_CASE(shape_and_integral) {
  const double um = 20.0, h = 350.0;
  BOOST_TEST(rd::one_minus_cosine_gust(um, h, -1.0) == 0.0);
  BOOST_TEST(rd::one_minus_cosine_gust(um, h, h) == um, boost::test_tools::tolerance(1e-15));
  BOOST_TEST(rd::one_minus_cosine_gust(um, h, 2.5 * h) == 0.0);
  boost::math::quadrature::tanh_sinh<double> q;
  BOOST_TEST(q.integrate([&](double s) { return rd::one_minus_cosine_gust(um, h, s); }, 0.0, 2.0 * h) == um * h,
             boost::test_tools::tolerance(1e-12));
  BOOST_CHECK_THROW((void)rd::one_minus_cosine_gust(um, 0.0, 1.0), walters::domain_error);
}

BOOST_AUTO_TEST_CASE(first_order_lag_response) {
  // y' + a y = a U(t), U = (Um/2)(1 - cos W t) on [0, T], W = pi V / H, T = 2H/V: for t <= T,
  // y = (Um/2)[1 - e^{-at}] - (Um/2) a [a cos Wt + W sin Wt - a e^{-at}] / (a^2 + W^2).
  const double um = 3.0, h = 100.0, v = 150.0, a = 4.0, w = std::numbers::pi * v / h, tend = 2.0 * h / v;
  using state = std::array<double, 1>;
  state y{0.0};
  auto rhs = [&](const state& x, state& dx, double t) { dx[0] = a * (rd::one_minus_cosine_gust(um, h, v * t) - x[0]); };
  namespace ode = boost::numeric::odeint;
  ode::integrate_adaptive(ode::make_controlled(1e-12, 1e-12, ode::runge_kutta_dopri5<state>()), rhs, y, 0.0, tend, 1e-3);
  const double e = std::exp(-a * tend);
  const double exact = um / 2.0 * (1.0 - e) - um / 2.0 * a * (a * std::cos(w * tend) + w * std::sin(w * tend) - a * e) / (a * a + w * w);
  BOOST_TEST(y[0] == exact, boost::test_tools::tolerance(1e-8));
}

BOOST_AUTO_TEST_SUITE_END()
