// Checks of derivations/flap_integrals.md: Eq. (3.35) as Glauert's result, the corrected closed
// forms of the strip integrals of Eq. (3.36), the failure of the printed ones, and the bounds.
#include <boost/test/unit_test.hpp>

#include "walters/aero/flap.hpp"

#include <boost/math/quadrature/tanh_sinh.hpp>

#include <cmath>
#include <numbers>

BOOST_AUTO_TEST_SUITE(check_flap_integrals)

namespace aero = walters::aero;
namespace tt = boost::test_tools;
constexpr double pi = std::numbers::pi;

BOOST_AUTO_TEST_CASE(closed_forms_against_two_quadratures) {
  // Reference: tanh-sinh quadrature, independent of the library's Gauss-Kronrod.
  boost::math::quadrature::tanh_sinh<double> ts;
  int cases = 0;
  for (double k1 = 0.05; k1 < 0.95; k1 += 0.1)
    for (double k2 = -2.0; k2 <= 0.9; k2 += 0.1) {
      if (!(1 - k2 > k1 + 1e-3)) continue;
      const double r1 = ts.integrate([=](double e) { const double u = 1 - k2 * e; return std::sqrt(k1 * (u - k1)) / u; }, 0.0, 1.0);
      const double r2 = ts.integrate([=](double e) { return std::asin(std::sqrt(k1 / (1 - k2 * e))); }, 0.0, 1.0);
      const auto c = aero::flap_integrals_closed_form(k1, k2);
      const auto q = aero::flap_integrals(k1, k2);
      BOOST_TEST(c.i1 == r1, tt::tolerance(1e-9));
      BOOST_TEST(c.i2 == r2, tt::tolerance(1e-9));
      BOOST_TEST(q.i1 == r1, tt::tolerance(1e-9));
      BOOST_TEST(q.i2 == r2, tt::tolerance(1e-9)); // derivative singular where c_f -> c(eta)
      ++cases;
    }
  BOOST_TEST(cases > 150);
}

BOOST_AUTO_TEST_CASE(small_k2_limit_is_the_rectangle) {
  for (double k1 : {0.1, 1.0 / 3.0, 0.7}) {
    const auto lim = aero::flap_integrals_closed_form(k1, 0.0);
    const auto near = aero::flap_integrals_closed_form(k1, 1e-4);
    BOOST_TEST(lim.i1 == std::sqrt(k1 * (1 - k1)), tt::tolerance(1e-15));
    BOOST_TEST(lim.i2 == std::asin(std::sqrt(k1)), tt::tolerance(1e-15));
    BOOST_TEST(near.i1 == lim.i1, tt::tolerance(1e-3));
    BOOST_TEST(aero::flap_effectiveness_from_integrals(lim) == aero::flap_effectiveness(k1), tt::tolerance(1e-14));
  }
}

BOOST_AUTO_TEST_CASE(printed_closed_forms_are_not_the_integrals) {
  // Example wing at the thesis's own k2 = lambda - 1: the numbers quoted in the page.
  const double k1 = 2.0 / 10.2, k2 = 8.5 / 10.2 - 1.0;
  const auto p = aero::flap_integrals_as_printed(k1, k2);
  const auto q = aero::flap_integrals(k1, k2);
  BOOST_TEST(std::abs(p.i1 - (-0.4879)) < 0.5e-4);
  BOOST_TEST(std::abs(p.i2 - 0.2986) < 0.5e-4);
  BOOST_TEST(std::abs(q.i1 - 0.3852) < 0.5e-4);
  BOOST_TEST(std::abs(q.i2 - 0.4398) < 0.5e-4);
  // Fixing only the sign, the arctangent argument, the 1/2 and the upper limit recovers the integrals.
  const auto w = [&](double e) { return std::sqrt(k1 * (1 - k1) - k1 * k2 * e); };
  const double i1_fixed = -2.0 / k2 * ((w(1) - k1 * std::atan(w(1) / k1)) - (w(0) - k1 * std::atan(w(0) / k1)));
  BOOST_TEST(i1_fixed == q.i1, tt::tolerance(1e-10));
}

BOOST_AUTO_TEST_CASE(example_values_and_bounds) {
  const double cr = 10.2, ct = 8.5, cf = 2.0, lam = ct / cr;
  const auto c = aero::flap_integrals(cf / cr, 1 - lam);
  BOOST_TEST(std::abs(c.i1 - 0.41024) < 0.5e-5);
  BOOST_TEST(std::abs(c.i2 - 0.48140) < 0.5e-5);
  BOOST_TEST(std::abs(aero::strip_flap_effectiveness(cf, cr, lam) - 0.56764) < 0.5e-5);
  BOOST_TEST(std::abs(aero::strip_flap_effectiveness(cf, cr, lam, aero::ChordLaw::as_printed) - 0.52520) < 0.5e-5);
  BOOST_TEST(std::abs(aero::flap_effectiveness(1.0 / 3.0) - 0.69193) < 0.5e-5);
  // I1 <= 1/2 (integrand sqrt(k1 (u - k1))/u peaks at u = 2 k1 with value 1/2) and I2 > 0, so the
  // printed I1 = 2 and I2 = -.39 are impossible; and tau <= 1 because the section value (3.35) is
  // at most 1 everywhere, so the printed tau = 1.025 is impossible too.
  for (double k1 = 0.05; k1 < 0.95; k1 += 0.15)
    for (double k2 = -3.0; k2 <= 0.9; k2 += 0.3) {
      if (!(1 - k2 > k1 + 1e-3)) continue;
      const auto q = aero::flap_integrals(k1, k2);
      BOOST_TEST(q.i1 <= 0.5 + 1e-12);
      BOOST_TEST(q.i2 > 0.0);
      BOOST_TEST(aero::flap_effectiveness_from_integrals(q) <= 1.0 + 1e-12);
    }
  BOOST_TEST(2.0 / pi * (2.0 - 0.39) > 1.0);
}

BOOST_AUTO_TEST_SUITE_END()
