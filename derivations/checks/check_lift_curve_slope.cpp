// Numerical checks of the steps of derivations/lift_curve_slope.md.
#include <boost/test/unit_test.hpp>

#include "walters/aero/lift_curve_slope.hpp"

#include <cmath>
#include <numbers>

BOOST_AUTO_TEST_SUITE(check_lift_curve_slope)

namespace tt = boost::test_tools;

// Step 1: Eq. (3.1) equals the rationalised form m0 (sqrt(AR^2 + k^2) - k) / AR, k = m0/pi.
// The subtraction loses about log10(2 k^2 / AR^2) digits for small AR, so the identity is
// checked in long double on 0.1 <= AR <= 100 (four decades), where that loss is < 3 digits.
BOOST_AUTO_TEST_CASE(rationalised_form_is_identical) {
  for (long double m0 : {2.0L * std::numbers::pi_v<long double>, 5.7L, 4.0L}) {
    const long double k = m0 / std::numbers::pi_v<long double>;
    for (int i = -100; i <= 200; ++i) {
      const long double ar = std::pow(10.0L, i / 100.0L);
      const long double rationalised = m0 * (std::sqrt(ar * ar + k * k) - k) / ar;
      BOOST_TEST(walters::aero::lift_curve_slope(static_cast<double>(ar), static_cast<double>(m0)) ==
                     static_cast<double>(rationalised),
                 tt::tolerance(1e-14));
    }
  }
}

// Step 2: the large-AR expansion C_La/m0 = 1 - k/AR + k^2/(2 AR^2) + O(AR^-3): the scaled
// remainder AR^3 (C_La/m0 - 1 + k/AR - k^2/(2 AR^2)) stays bounded (its limit is 0, the
// k^3 term of the expansion of sqrt(1 + x^2) - x vanishing; the next term is -k^4/(8 AR^4)).
BOOST_AUTO_TEST_CASE(large_aspect_ratio_expansion) {
  const double m0 = 2.0 * std::numbers::pi, k = m0 / std::numbers::pi;
  for (double ar : {50.0, 100.0, 200.0}) {
    const double x = walters::aero::lift_curve_slope(ar, m0) / m0;
    const double remainder4 = (x - 1.0 + k / ar - k * k / (2.0 * ar * ar)) * std::pow(ar, 4);
    BOOST_TEST(remainder4 == -std::pow(k, 4) / 8.0, tt::tolerance(0.05));
  }
}

// Step 3: the small-AR limit pi AR / 2 with relative correction -AR^2/(4 k^2) + O(AR^4)
// (from sqrt(AR^2 + k^2) + k = k (2 + AR^2/(2 k^2) + ...)).
BOOST_AUTO_TEST_CASE(small_aspect_ratio_expansion) {
  const double m0 = 2.0 * std::numbers::pi, k = m0 / std::numbers::pi;
  for (double ar : {1e-2, 1e-3}) {
    const double ratio = walters::aero::lift_curve_slope(ar, m0) / (std::numbers::pi * ar / 2.0);
    BOOST_TEST((ratio - 1.0) / (ar * ar) == -1.0 / (4.0 * k * k), tt::tolerance(1e-3));
  }
}

BOOST_AUTO_TEST_SUITE_END()
