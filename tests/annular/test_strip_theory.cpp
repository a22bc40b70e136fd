// Strip theory of the ring wing, Eqs. (3.37)-(3.39).
#include <boost/test/unit_test.hpp>

#include "expect_error.hpp"
#include "walters/annular/strip_theory.hpp"

#include <boost/math/quadrature/gauss_kronrod.hpp>

#include <cmath>
#include <limits>
#include <numbers>

BOOST_AUTO_TEST_SUITE(test_strip_theory)

namespace an = walters::annular;
namespace tt = boost::test_tools;
using std::numbers::pi;

BOOST_AUTO_TEST_CASE(lift_equals_the_integral_of_the_strip_normal_force) {
  // Independent: integrate the vertical component dN sin(theta) of the strip normal force
  // with phi = alpha sin(theta) numerically (Gauss-Kronrod) and compare with Eq. (3.37).
  const double rho = 1.225, v = 40.0, r = 0.52, c = 0.40;
  for (double alpha : {-0.05, 0.02, 0.1}) {
    for (double m0 : {2.0 * pi, 5.7}) {
      auto dn = [&](double th) {
        return 0.5 * rho * v * v * c * r * m0 * alpha * std::sin(th) * std::sin(th);
      };
      const double quad = boost::math::quadrature::gauss_kronrod<double, 31>::integrate(dn, 0.0, 2 * pi);
      BOOST_TEST(an::strip_lift(rho, v, r, c, alpha, m0) == quad, tt::tolerance(1e-13));
    }
    // As printed for m0 = 2 pi: L = pi^2 rho V^2 c r alpha.
    BOOST_TEST(an::strip_lift(rho, v, r, c, alpha) == pi * pi * rho * v * v * c * r * alpha,
               tt::tolerance(1e-14));
  }
}

BOOST_AUTO_TEST_CASE(lift_coefficient_is_pi_squared_alpha) {
  // Eq. (3.38) with S = 2rc applied to Eq. (3.37) gives Eq. (3.39), C_L = pi^2 alpha.
  const double rho = 1.0, v = 100.0, r = 0.32, c = 0.25, alpha = 0.07;
  const double cl = an::lift_coefficient(an::strip_lift(rho, v, r, c, alpha), rho, v, r, c);
  BOOST_TEST(cl == pi * pi * alpha, tt::tolerance(1e-14));
  BOOST_TEST(an::strip_lift_coefficient(alpha) == cl, tt::tolerance(1e-14));
  BOOST_TEST(an::strip_lift_curve_slope() == pi * pi, tt::tolerance(1e-15));
  BOOST_TEST(an::strip_lift_curve_slope(5.7) == 5.7 * pi / 2, tt::tolerance(1e-15));
}

BOOST_AUTO_TEST_CASE(virtual_angle_tends_to_alpha_sin_theta) {
  // phi = atan(tan(alpha) sin(theta)); the small-angle error is O(alpha^3).
  for (double alpha : {0.01, 0.05, 0.1}) {
    for (double th : {0.3, pi / 2, 2.0, 4.0}) {
      const double phi = an::strip_virtual_angle(alpha, th);
      BOOST_TEST(std::abs(phi - alpha * std::sin(th)) <= alpha * alpha * alpha);
    }
  }
  BOOST_TEST(an::strip_virtual_angle(0.3, pi / 2) == 0.3, tt::tolerance(1e-15));
  BOOST_TEST(an::strip_virtual_angle(0.3, 0.0) == 0.0);
}

BOOST_AUTO_TEST_CASE(rejects_arguments_outside_the_domain) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  WALTERS_CHECK_DOMAIN_ERROR(an::strip_lift(1, 1, 0.0, 1, 0.1), "Eq. (3.37)", "radius r", "got 0");
  WALTERS_CHECK_DOMAIN_ERROR(an::strip_lift(1, 1, -2.0, 1, 0.1), "Eq. (3.37)", "radius r", "got -2");
  WALTERS_CHECK_DOMAIN_ERROR(an::strip_lift(1, 1, 1, 0.0, 0.1), "Eq. (3.37)", "chord c", "got 0");
  WALTERS_CHECK_DOMAIN_ERROR(an::strip_lift(1, 1, 1, 1, nan), "Eq. (3.37)", "alpha", "got nan");
  WALTERS_CHECK_DOMAIN_ERROR(an::strip_lift(1, 1, 1, 1, inf), "Eq. (3.37)", "alpha", "got inf");
  WALTERS_CHECK_DOMAIN_ERROR(an::lift_coefficient(1, 1, 1, 1, -1), "Eq. (3.38)", "chord c", "got -1");
  WALTERS_CHECK_DOMAIN_ERROR(an::lift_coefficient(1, 1, 0, 1, 1), "Eq. (3.38)", "speed V", "got 0");
  WALTERS_CHECK_DOMAIN_ERROR(an::strip_lift_coefficient(nan), "Eq. (3.39)", "alpha", "got nan");
  WALTERS_CHECK_DOMAIN_ERROR(an::strip_lift_curve_slope(0.0), "Eq. (3.39)", "m0", "got 0");
  WALTERS_CHECK_DOMAIN_ERROR(an::strip_virtual_angle(2.0, 0.1), "Eq. (3.37)", "alpha", "got 2");
}

BOOST_AUTO_TEST_SUITE_END()
