// Trailing vortices of the ring wing, Eqs. (3.61)-(3.64).
#include <boost/test/unit_test.hpp>

#include "expect_error.hpp"
#include "walters/annular/lifting_line.hpp"
#include "walters/annular/trailing_vortex.hpp"

#include <boost/math/quadrature/tanh_sinh.hpp>

#include <cmath>
#include <numbers>

BOOST_AUTO_TEST_SUITE(test_trailing_vortex)

namespace an = walters::annular;
namespace tt = boost::test_tools;
using std::numbers::pi;

BOOST_AUTO_TEST_CASE(strength_and_position_closed_form_and_quadrature) {
  const double v = 100.0, r = 0.52, c = 0.4, alpha = 0.05;
  const auto w = an::solve_twisted_wing(v, r, c, alpha, [](double) { return 0.0; }, 3);
  const double a0 = an::circulation_amplitude(v, r, c, alpha);
  BOOST_TEST(an::trailing_vortex_strength(a0) == 2 * a0);
  BOOST_TEST(an::trailing_vortex_strength_by_quadrature(w) == 2 * a0, tt::tolerance(1e-12));
  BOOST_TEST(an::trailing_vortex_position_ratio() == pi / 4);
  BOOST_TEST(an::trailing_vortex_position_ratio_by_quadrature(w) == pi / 4, tt::tolerance(1e-10));
  // Both integrals of (3.62) as printed: -A0 r pi/4 and -A0 (tanh-sinh; 1/sqrt end singularity).
  // Evaluated with (3.63) itself, whose sqrt(r^2 - y^2) loses digits next to y = r: 1e-7.
  boost::math::quadrature::tanh_sinh<double> ts;
  const double num = ts.integrate([&](double y) { return y * an::circulation_gradient_y(a0, r, y); }, 0.0, r);
  const double den = ts.integrate([&](double y) { return an::circulation_gradient_y(a0, r, y); }, 0.0, r);
  BOOST_TEST(num == -a0 * r * pi / 4, tt::tolerance(1e-7));
  BOOST_TEST(den == -a0, tt::tolerance(1e-7));
}

BOOST_AUTO_TEST_CASE(gradient_matches_a_finite_difference_of_the_circulation) {
  // Gamma on the upper half as a function of y: A0 sin(acos(y/r)) = A0 sqrt(1 - y^2/r^2).
  const double a0 = 3.0, r = 0.8, h = 1e-6;
  for (double y : {0.0, 0.2, 0.5, 0.75}) {
    auto g = [&](double yy) { return a0 * std::sqrt(1 - yy * yy / (r * r)); };
    const double fd = (g(y + h) - g(y - h)) / (2 * h);
    BOOST_TEST(std::abs(an::circulation_gradient_y(a0, r, y) - fd) < 1e-7);
  }
}

BOOST_AUTO_TEST_CASE(twist_moves_the_vortex) {
  // A sin 3 theta component shifts the centroid of shed vorticity; quadrature still agrees
  // with the theta-form: int r cos(theta) dGamma over (0, pi/2) / int dGamma.
  const double v = 50.0, r = 0.5, c = 0.4;
  const auto w = an::solve_twisted_wing(v, r, c, 0.05, [](double t) { return 0.02 * std::sin(3 * t); }, 3);
  const double a0 = w.a[0], a1 = w.a[1];
  // Numerator int_0^{pi/2} r cos(t) (a0 cos t + 3 a1 cos 3t) dt / r = a0 pi/4 (int cos t cos 3t
  // over (0, pi/2) is 0); denominator Gamma(pi/2) - Gamma(0) = a0 - a1 (B_n are zero here).
  BOOST_TEST(an::trailing_vortex_position_ratio_by_quadrature(w) == (a0 * pi / 4) / (a0 - a1), tt::tolerance(1e-9));
}

BOOST_AUTO_TEST_CASE(rejects_bad_input) {
  WALTERS_CHECK_DOMAIN_ERROR(an::circulation_gradient_y(1.0, 0.0, 0.1), "Eq. (3.63)", "radius r", "got 0");
  WALTERS_CHECK_DOMAIN_ERROR(an::circulation_gradient_y(1.0, 1.0, 1.0), "Eq. (3.63)", "y", "got 1");
  WALTERS_CHECK_DOMAIN_ERROR(an::trailing_vortex_strength(std::nan("")), "Eq. (3.61)", "A0", "got nan");
}

BOOST_AUTO_TEST_SUITE_END()
