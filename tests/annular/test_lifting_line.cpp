// Lifting-line theory of the untwisted ring wing, Eqs. (3.57)-(3.60).
#include <boost/test/unit_test.hpp>

#include "expect_error.hpp"
#include "walters/annular/lifting_line.hpp"

#include <boost/math/quadrature/gauss_kronrod.hpp>

#include <cmath>
#include <limits>
#include <numbers>

BOOST_AUTO_TEST_SUITE(test_lifting_line)

namespace an = walters::annular;
namespace tt = boost::test_tools;
using std::numbers::pi;
using gk = boost::math::quadrature::gauss_kronrod<double, 31>;

BOOST_AUTO_TEST_CASE(section_condition_is_satisfied_at_every_station) {
  // Gamma = (1/2) V c m0 (alpha sin(theta) - u_i / V) with u_i = A0 sin(theta) / (4 r), Eq. (3.51).
  const double v = 30.0, r = 0.5, c = 0.3;
  for (double m0 : {2 * pi, 5.5}) {
    const double a0 = an::circulation_amplitude(v, r, c, 0.08, m0);
    for (double th : {0.2, 1.0, pi / 2, 3.0, 5.0}) {
      const double ui = a0 * std::sin(th) / (4 * r);
      const double rhs = 0.5 * v * c * m0 * (0.08 * std::sin(th) - ui / v);
      BOOST_TEST(an::circulation(v, r, c, 0.08, th, m0) == rhs, tt::tolerance(1e-13));
    }
  }
  // The two printed forms of A0 for m0 = 2 pi (Eq. (3.58) and the line before it).
  const double k = 4 * r / (pi * c);
  BOOST_TEST(an::circulation_amplitude(v, r, c, 0.08) == k / (1 + k) * pi * v * c * 0.08,
             tt::tolerance(1e-14));
  BOOST_TEST(an::circulation_amplitude(v, r, c, 0.08) == pi * v * c * 0.08 / (1 + pi * c / (4 * r)),
             tt::tolerance(1e-14));
}

BOOST_AUTO_TEST_CASE(lift_and_drag_from_integrating_the_loading) {
  // Independent: L = int rho V Gamma r sin(theta) dtheta and D_i = int rho u_i Gamma r dtheta by
  // Gauss-Kronrod, converted with S = 2rc, against Eqs. (3.59) and (3.60).
  const double rho = 1.1, v = 50.0, alpha = 0.06;
  for (double ar : {1.0 / 3, 2.0 / 3, 1.0, 1.5, 2.6, 3.0}) {
    const double c = 0.4, r = ar * c / 2;
    BOOST_TEST(an::aspect_ratio(r, c) == ar, tt::tolerance(1e-15));
    const double a0 = an::circulation_amplitude(v, r, c, alpha);
    auto lift = [&](double th) { return rho * v * a0 * std::sin(th) * r * std::sin(th); };
    auto drag = [&](double th) {
      return rho * (a0 * std::sin(th) / (4 * r)) * a0 * std::sin(th) * r;
    };
    const double q_s = 0.5 * rho * v * v * 2 * r * c;
    BOOST_TEST(gk::integrate(lift, 0.0, 2 * pi) / q_s == an::lifting_line_lift_coefficient(ar, alpha),
               tt::tolerance(1e-13));
    BOOST_TEST(gk::integrate(drag, 0.0, 2 * pi) / q_s ==
                   an::lifting_line_induced_drag_coefficient(ar, alpha),
               tt::tolerance(1e-13));
    // Printed closed forms for m0 = 2 pi.
    const double f = 2 * ar / pi;
    BOOST_TEST(an::lifting_line_lift_curve_slope(ar) == f / (1 + f) * pi * pi, tt::tolerance(1e-14));
    BOOST_TEST(an::lifting_line_induced_drag_coefficient(ar, alpha) ==
                   2 * pi * ar / ((1 + f) * (1 + f)) * alpha * alpha,
               tt::tolerance(1e-14));
  }
}

BOOST_AUTO_TEST_CASE(limits_of_the_lift_curve_slope) {
  // AR -> infinity: strip theory pi m0 / 2; AR -> 0: C_La -> 2 pi AR (independent of m0).
  BOOST_TEST(an::lifting_line_lift_curve_slope(1e9) == pi * pi, tt::tolerance(1e-8));
  BOOST_TEST(an::lifting_line_lift_curve_slope(1e9, 5.7) == 5.7 * pi / 2, tt::tolerance(1e-8));
  BOOST_TEST(an::lifting_line_lift_curve_slope(1e-8) == 2 * pi * 1e-8, tt::tolerance(1e-7));
  BOOST_TEST(an::lifting_line_lift_curve_slope(1e-8, 5.7) == 2 * pi * 1e-8, tt::tolerance(1e-7));
  // Hand value for AR = 2.6 (the towed vehicle's wings): pi^2 (5.2/pi)/(1 + 5.2/pi).
  BOOST_TEST(an::lifting_line_lift_curve_slope(2.6) == 6.1526, tt::tolerance(1e-4));
  BOOST_TEST(an::induced_drag_factor(2.0) == 1 / (4 * pi), tt::tolerance(1e-15));
}

BOOST_AUTO_TEST_CASE(rejects_arguments_outside_the_domain) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  WALTERS_CHECK_DOMAIN_ERROR(an::aspect_ratio(0.0, 1.0), "Eq. (3.59)", "radius r", "got 0");
  WALTERS_CHECK_DOMAIN_ERROR(an::aspect_ratio(1.0, -0.5), "Eq. (3.59)", "chord c", "got -0.5");
  WALTERS_CHECK_DOMAIN_ERROR(an::circulation_amplitude(1, -1, 1, 0.1), "Eq. (3.58)", "radius r", "got -1");
  WALTERS_CHECK_DOMAIN_ERROR(an::circulation_amplitude(1, 1, 0, 0.1), "Eq. (3.58)", "chord c", "got 0");
  WALTERS_CHECK_DOMAIN_ERROR(an::circulation_amplitude(1, 1, 1, nan), "Eq. (3.58)", "alpha", "got nan");
  WALTERS_CHECK_DOMAIN_ERROR(an::circulation(1, 1, 1, 0.1, nan), "Eq. (3.58)", "theta", "got nan");
  WALTERS_CHECK_DOMAIN_ERROR(an::lifting_line_lift_curve_slope(0.0), "Eq. (3.59)", "AR", "got 0");
  WALTERS_CHECK_DOMAIN_ERROR(an::lifting_line_lift_coefficient(1.0, nan), "Eq. (3.59)", "alpha", "got nan");
  WALTERS_CHECK_DOMAIN_ERROR(an::lifting_line_induced_drag_coefficient(-1.0, 0.1), "Eq. (3.60)", "AR", "got -1");
  WALTERS_CHECK_DOMAIN_ERROR(an::lifting_line_induced_drag_coefficient(1.0, std::numeric_limits<double>::infinity()),
                             "Eq. (3.60)", "alpha", "got inf");
}

BOOST_AUTO_TEST_SUITE_END()
