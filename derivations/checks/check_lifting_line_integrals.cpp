// Checks of derivations/lifting_line_integrals.md: the exact integrals behind Eq. (3.6), the
// normalisation of the lift, and what Eq. (3.15) computes for a tapered wing.
#include <boost/test/unit_test.hpp>

#include "walters/aero/monoplane.hpp"
#include "walters/aero/rectangular_lifting_line.hpp"

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <boost/math/quadrature/tanh_sinh.hpp>

#include <cmath>
#include <numbers>

BOOST_AUTO_TEST_SUITE(check_lifting_line_integrals)

namespace aero = walters::aero;
namespace tt = boost::test_tools;
constexpr double pi = std::numbers::pi;
using gk = boost::math::quadrature::gauss_kronrod<double, 61>;

BOOST_AUTO_TEST_CASE(lift_integral_keeps_only_the_first_harmonic) {
  // int_0^{pi/2} sin(n t) sin t dt = pi/4 for n = 1 and 0 for odd n > 1 (tanh-sinh quadrature).
  boost::math::quadrature::tanh_sinh<double> ts;
  for (int n = 1; n <= 15; n += 2) {
    const double q = ts.integrate([n](double t) { return std::sin(n * t) * std::sin(t); }, 0.0, pi / 2);
    if (n == 1) BOOST_TEST(q == pi / 4, tt::tolerance(1e-12));
    else BOOST_TEST(std::abs(q) < 1e-12);
  }
}

BOOST_AUTO_TEST_CASE(moment_integrals_closed_form) {
  // J_n = -sin(n pi/2)/(n^2 - 4): the printed 1/3, 1/5, -1/21, 1/45 and beyond.
  boost::math::quadrature::tanh_sinh<double> ts;
  const double printed[] = {1.0 / 3, 1.0 / 5, -1.0 / 21, 1.0 / 45};
  for (int k = 0; k < 4; ++k) BOOST_TEST(aero::lift_moment_integral(2 * k + 1) == printed[k], tt::tolerance(1e-15));
  for (int n = 1; n <= 31; n += 2) {
    const double q = ts.integrate([n](double t) { return std::sin(n * t) * std::cos(t) * std::sin(t); }, 0.0, pi / 2);
    BOOST_TEST(aero::lift_moment_integral(n) == q, tt::tolerance(1e-12));
  }
}

BOOST_AUTO_TEST_CASE(centroid_of_the_circulation_equals_eq_3_9) {
  // Direct quadrature of int Gamma y dy / (s int Gamma dy) for a four-station trapezoid loading.
  const double ar = 2.0 * 10.0 * 10.0 / 97.5, lam = 8.5 / 11.0;
  const auto sol = aero::trapezoidal_wing_coefficients(ar, lam, 1.0);
  const auto gamma = [&](double p) {
    double g = 0.0;
    for (int k = 0; k < 4; ++k) g += sol.coefficients[k] * std::sin(sol.harmonics[static_cast<std::size_t>(k)] * p);
    return g;
  };
  const double m = gk::integrate([&](double p) { return gamma(p) * std::cos(p) * std::sin(p); }, 0.0, pi / 2, 15, 1e-13);
  const double l = gk::integrate([&](double p) { return gamma(p) * std::sin(p); }, 0.0, pi / 2, 15, 1e-13);
  BOOST_TEST(m / l == aero::spanwise_lift_location(sol), tt::tolerance(1e-11));
}

BOOST_AUTO_TEST_CASE(chord_weighted_sectional_lift_gives_the_centroid_and_eq_3_15_does_not) {
  const double cr = 11.0, ct = 8.5, s = 10.0, lam = ct / cr;
  const double area = 0.5 * (cr + ct) * s, ar = 2 * s * s / area;
  const auto sol = aero::trapezoidal_wing_coefficients(ar, lam, 1.0);
  const double cl_total = aero::trapezoidal_wing_lift_coefficient(ar, sol);
  const auto cl = [&](double p) { return aero::trapezoidal_section_lift_coefficient(p, ar, lam, sol); };
  const auto c = [&](double p) { return aero::trapezoid_chord(p, cr, lam); };
  // eta = cos(phi), d eta = sin(phi) d phi on the half.
  const double weighted_m = gk::integrate([&](double p) { return c(p) * cl(p) * std::cos(p) * std::sin(p); }, 0.0, pi / 2, 15, 1e-13);
  const double weighted_l = gk::integrate([&](double p) { return c(p) * cl(p) * std::sin(p); }, 0.0, pi / 2, 15, 1e-13);
  BOOST_TEST(weighted_l / (area / s) == cl_total, tt::tolerance(1e-10)); // chord-weighted C_l integrates to C_L
  BOOST_TEST(weighted_m / weighted_l == aero::spanwise_lift_location(sol), tt::tolerance(1e-10));
  // Eq. (3.15): unweighted moment over C_L; its normalisation int C_l d eta differs from C_L.
  const double plain_m = gk::integrate([&](double p) { return cl(p) * std::cos(p) * std::sin(p); }, 0.0, pi / 2, 15, 1e-13);
  const double plain_l = gk::integrate([&](double p) { return cl(p) * std::sin(p); }, 0.0, pi / 2, 15, 1e-13);
  BOOST_TEST(plain_m / cl_total == aero::trapezoidal_wing_lift_location_as_printed(lam, sol), tt::tolerance(1e-10));
  BOOST_TEST_MESSAGE("int C_l d eta / C_L = " << plain_l / cl_total);
  BOOST_TEST(plain_l / cl_total == 0.98794, tt::tolerance(1e-5)); // quoted in the page
  BOOST_TEST(aero::trapezoidal_wing_lift_location_as_printed(lam, sol) - aero::spanwise_lift_location(sol) > 0.012);
}

BOOST_AUTO_TEST_CASE(taper_integrals) {
  // I_n(1) = J_n; the Gauss-Kronrod values quoted in the page (6 decimals).
  for (int n : {1, 3, 5, 7}) BOOST_TEST(aero::taper_integral(n, 1.0) == aero::lift_moment_integral(n), tt::tolerance(1e-12));
  const auto near = [](double got, double quoted) { return std::abs(got - quoted) <= 0.5e-6; };
  BOOST_TEST(near(aero::taper_integral(1, 8.5 / 11.0), 0.386247));
  BOOST_TEST(near(aero::taper_integral(3, 8.5 / 11.0), 0.255631));
  BOOST_TEST(near(aero::taper_integral(5, 8.5 / 11.0), -0.045201));
  BOOST_TEST(near(aero::taper_integral(7, 8.5 / 11.0), 0.022041));
  BOOST_TEST(near(aero::taper_integral(1, 8.5 / 10.2), 0.370284));
  BOOST_TEST(near(aero::taper_integral(3, 8.5 / 10.2), 0.238283));
  BOOST_TEST(near(aero::taper_integral(5, 8.5 / 10.2), -0.046456));
  BOOST_TEST(near(aero::taper_integral(7, 8.5 / 10.2), 0.022117));
  BOOST_TEST(near(aero::taper_integral(1, 0.77), 0.387004));
}

BOOST_AUTO_TEST_SUITE_END()
