// Eqs. (3.16)-(3.19): semi-infinite vortex, pair downwash and descent.
#include <boost/test/unit_test.hpp>

#include "expect_error.hpp"
#include "walters/vortex/vortex_pair.hpp"

#include <boost/math/quadrature/exp_sinh.hpp>
#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <boost/math/quadrature/tanh_sinh.hpp>

#include <array>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

BOOST_AUTO_TEST_SUITE(test_vortex_pair)

namespace vx = walters::vortex;
namespace tt = boost::test_tools;

namespace {
// Independent reference: the Biot-Savart law dV = Gamma/(4 pi) dl x r / |r|^3 integrated
// numerically along the line {(s, 0, 0), s >= 0} (unit vector +x) at the point (x0, 0, -h);
// returns the z component of the induced velocity.
double biot_savart_w(double gamma, double h, double x0) {
  boost::math::quadrature::exp_sinh<double> tail;
  boost::math::quadrature::tanh_sinh<double> finite;
  auto integrand = [&](double s) {
    const std::array<double, 3> r{x0 - s, 0.0, -h}; // from the line element to the point
    const double r3 = std::pow(r[0] * r[0] + r[2] * r[2], 1.5);
    // dl = (1, 0, 0) ds: (dl x r)_z = dl_x r_y - dl_y r_x = 0; (dl x r)_y = dl_z r_x - dl_x r_z = h
    return h / r3; // y component; by symmetry it is the normal speed
  };
  // the integrand peaks at s = x0: integrate [0, x0] and [x0, inf) separately
  const double split = std::max(x0, 0.0);
  const double head = split > 0.0 ? finite.integrate(integrand, 0.0, split) : 0.0;
  return gamma / (4.0 * std::numbers::pi) *
         (head + tail.integrate(integrand, split, std::numeric_limits<double>::infinity()));
}
} // namespace

BOOST_AUTO_TEST_CASE(closed_form_matches_biot_savart_quadrature) {
  // (3.17) is the closed form of (3.16); the quadrature above is independent of it.
  for (double h : {0.3, 1.0, 7.46})
    for (double x0 : {-5.0, 0.0, 0.5, 3.0, 102.0}) {
      const double quad = biot_savart_w(318.0, h, x0);
      BOOST_TEST(vx::semi_infinite_vortex_speed(318.0, h, x0) == quad, tt::tolerance(1e-10));
      BOOST_TEST(vx::pair_downwash(318.0, h, x0) == -quad, tt::tolerance(1e-10));
    }
}

BOOST_AUTO_TEST_CASE(limits_printed_before_eq_3_16) {
  // x = 0: -Gamma/(4 pi h); x -> infinity: -Gamma/(2 pi h) (Section 3.2.1).
  const double g = 10.0, h = 2.0;
  BOOST_TEST(vx::pair_downwash(g, h, 0.0) == -g / (4 * std::numbers::pi * h), tt::tolerance(1e-15));
  BOOST_TEST(vx::pair_downwash(g, h, 1e9) == -g / (2 * std::numbers::pi * h), tt::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(descent_is_the_integral_of_the_slope) {
  // (3.19) = integral of (3.18) from 0, checked by Gauss-Kronrod quadrature; z(0) = 0.
  const double g = 318.0, h = 9.0, v = 492.0;
  BOOST_TEST(vx::pair_descent(g, h, v, 0.0) == 0.0, tt::tolerance(1e-15));
  for (double x : {1.0, 10.0, 102.0}) {
    const double q = boost::math::quadrature::gauss_kronrod<double, 31>::integrate(
        [&](double s) { return vx::pair_descent_slope(g, h, v, s); }, 0.0, x, 10, 1e-14);
    BOOST_TEST(vx::pair_descent(g, h, v, x) == q, tt::tolerance(1e-12));
  }
}

BOOST_AUTO_TEST_CASE(bad_input_names_the_equation) {
  WALTERS_CHECK_DOMAIN_ERROR(vx::semi_infinite_vortex_speed(1.0, 0.0, 1.0), "Eq. (3.17)", "distance d", "got 0");
  WALTERS_CHECK_DOMAIN_ERROR(vx::pair_downwash(1.0, -2.0, 1.0), "Eq. (3.17)", "spacing h", "got -2");
  WALTERS_CHECK_DOMAIN_ERROR(vx::pair_descent_slope(1.0, 1.0, 0.0, 1.0), "Eq. (3.18)", "speed V", "got 0");
  WALTERS_CHECK_DOMAIN_ERROR(vx::pair_descent(1.0, 1.0, -3.0, 1.0), "Eq. (3.19)", "speed V", "got -3");
}

BOOST_AUTO_TEST_SUITE_END()
