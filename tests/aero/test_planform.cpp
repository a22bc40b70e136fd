// Planform area and aspect ratio of the Table 5.1 surfaces.
#include <boost/test/unit_test.hpp>

#include "expect_error.hpp"
#include "walters/aero/planform.hpp"

#include <limits>

BOOST_AUTO_TEST_SUITE(test_planform)

namespace aero = walters::aero;
namespace tt = boost::test_tools;

BOOST_AUTO_TEST_CASE(trapezoid_area_is_mean_chord_times_span) {
  // Exact in binary: (3 + 1)/2 * 2.5 = 5; a rectangle 6 x 5.25 = 31.5.
  BOOST_TEST(aero::trapezoid_area(3.0, 1.0, 2.5) == 5.0);
  BOOST_TEST(aero::trapezoid_area(6.0, 6.0, 5.25) == 31.5);
  BOOST_TEST(aero::trapezoid_area(1.0, 3.0, 2.5) == aero::trapezoid_area(3.0, 1.0, 2.5));
}

BOOST_AUTO_TEST_CASE(aspect_ratio_of_full_and_reflected_half_wings) {
  // Full rectangle: AR = b/c. Reflected half rectangle of semi-span s: AR = 2s/c.
  BOOST_TEST(aero::aspect_ratio(8.0, 8.0 * 2.0, aero::Mounting::full_wing) == 4.0);
  BOOST_TEST(aero::aspect_ratio(5.0, 5.0 * 2.0, aero::Mounting::half_wing) == 5.0);
  // Trapezoid: the thesis's AR = 2b/(c_r + c_t) with b the full span (Section 3.2.1).
  const double c_r = 11.0, c_t = 8.5, s = 10.0;
  const double half = aero::aspect_ratio(s, aero::trapezoid_area(c_r, c_t, s), aero::Mounting::half_wing);
  BOOST_TEST(half == 2.0 * (2.0 * s) / (c_r + c_t), tt::tolerance(1e-15));
}

BOOST_AUTO_TEST_CASE(rejects_non_positive_or_non_finite_geometry) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  WALTERS_CHECK_DOMAIN_ERROR(aero::trapezoid_area(0.0, 1.0, 1.0), "Table 5.1", "root chord", "got 0");
  WALTERS_CHECK_DOMAIN_ERROR(aero::trapezoid_area(1.0, -1.0, 1.0), "Table 5.1", "tip chord", "got -1");
  WALTERS_CHECK_DOMAIN_ERROR(aero::trapezoid_area(1.0, 1.0, nan), "Table 5.1", "span", "got nan");
  WALTERS_CHECK_DOMAIN_ERROR(aero::aspect_ratio(1.0, 0.0, aero::Mounting::full_wing), "Table 5.1", "area", "got 0");
  WALTERS_CHECK_DOMAIN_ERROR(aero::aspect_ratio(-3.0, 1.0, aero::Mounting::half_wing), "Table 5.1", "span", "got -3");
}

BOOST_AUTO_TEST_SUITE_END()
