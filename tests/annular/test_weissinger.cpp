// Alternate lifting line (Weissinger, McCormick) as quoted in Section 3.2.2.
#include <boost/test/unit_test.hpp>

#include "expect_error.hpp"
#include "walters/annular/lifting_line.hpp"
#include "walters/annular/weissinger.hpp"

#include <cmath>
#include <limits>
#include <numbers>

BOOST_AUTO_TEST_SUITE(test_weissinger)

namespace an = walters::annular;
namespace tt = boost::test_tools;
using std::numbers::pi;

BOOST_AUTO_TEST_CASE(hand_values) {
  // AR_n = 8r/(pi c) = 4 AR / pi; r = 0.5, c = 0.25 gives AR = 4, AR_n = 16/pi.
  BOOST_TEST(an::equivalent_aspect_ratio(an::aspect_ratio(0.5, 0.25)) == 16 / pi, tt::tolerance(1e-15));
  // Elliptic slope at A = 2: 2 pi 2 / (2 + 2*6/4) = 4 pi / 5 (exact rational arithmetic by hand).
  BOOST_TEST(an::elliptic_lift_curve_slope(2.0) == 4 * pi / 5, tt::tolerance(1e-15));
  // AR = pi/2 gives AR_n = 2, so C_La = (pi/2)(4 pi/5) = 2 pi^2 / 5.
  BOOST_TEST(an::alternate_lift_curve_slope(pi / 2) == 2 * pi * pi / 5, tt::tolerance(1e-15));
  BOOST_TEST(an::alternate_lift_coefficient(pi / 2, 0.1) == 0.2 * pi * pi / 5, tt::tolerance(1e-15));
}

BOOST_AUTO_TEST_CASE(limits) {
  // A -> infinity: 2 pi A/(A + 2) -> 2 pi, so the ring slope tends to pi^2 (strip theory);
  // A -> 0: 2 pi A / 4 = pi A / 2, so the ring slope tends to (pi/2)(pi/2)(4 AR/pi) = pi AR,
  // half the lifting-line value 2 pi AR.
  BOOST_TEST(an::alternate_lift_curve_slope(1e9) == pi * pi, tt::tolerance(1e-8));
  BOOST_TEST(an::alternate_lift_curve_slope(1e-9) == pi * 1e-9, tt::tolerance(1e-8));
  // Below the lifting-line slope of the thesis at every AR of the comparison.
  for (double ar : {1.0 / 3, 2.0 / 3, 1.0, 1.5, 3.0})
    BOOST_TEST(an::alternate_lift_curve_slope(ar) < an::lifting_line_lift_curve_slope(ar));
}

BOOST_AUTO_TEST_CASE(rejects_arguments_outside_the_domain) {
  WALTERS_CHECK_DOMAIN_ERROR(an::equivalent_aspect_ratio(0.0), "Section 3.2.2", "AR", "got 0");
  WALTERS_CHECK_DOMAIN_ERROR(an::alternate_lift_curve_slope(-3.0), "Section 3.2.2", "AR", "got -3");
  WALTERS_CHECK_DOMAIN_ERROR(an::alternate_lift_coefficient(1.0, std::nan("")), "Section 3.2.2", "alpha",
                             "got nan");
}

BOOST_AUTO_TEST_SUITE_END()
