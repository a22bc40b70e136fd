// Eq. (3.1) lift-curve slope and Eq. (3.2) lift.
#include <boost/test/unit_test.hpp>

#include "expect_error.hpp"
#include "tsv.hpp"
#include "walters/aero/lift_curve_slope.hpp"

#include <cmath>
#include <limits>
#include <numbers>

BOOST_AUTO_TEST_SUITE(test_lift_curve_slope)

namespace aero = walters::aero;
namespace tt = boost::test_tools;

BOOST_AUTO_TEST_CASE(matches_high_precision_table) {
  // tests/data/lift_curve_slope.tsv: bc -l at 30 digits of the rationalised form.
  const walters::data::Table table(WALTERS_TEST_DATA_DIR "/lift_curve_slope.tsv");
  BOOST_TEST_REQUIRE(table.size() == 24u);
  double worst = 0.0;
  for (std::size_t i = 0; i < table.size(); ++i) {
    const double expected = table.number(i, "cla");
    const double got = aero::lift_curve_slope(table.number(i, "AR"), table.number(i, "m0"));
    worst = std::max(worst, std::abs(got - expected) / expected);
    BOOST_TEST(got == expected, tt::tolerance(4 * std::numeric_limits<double>::epsilon()));
  }
  BOOST_TEST_MESSAGE("Eq. (3.1): worst relative error against bc -l: " << worst);
}

BOOST_AUTO_TEST_CASE(slender_and_two_dimensional_limits) {
  // AR -> 0: slender-wing theory (R. T. Jones 1946), C_La -> pi AR / 2.
  for (double ar : {1e-4, 1e-6, 1e-8})
    BOOST_TEST(aero::lift_curve_slope(ar) / (std::numbers::pi * ar / 2.0) == 1.0, tt::tolerance(ar));
  // AR -> infinity: the section slope m0. Expanding the rationalised form,
  // C_La = m0 (1 - k/AR + k^2/(2 AR^2) + ...), k = m0/pi, so AR (1 - C_La/m0) -> k.
  for (double m0 : {aero::thin_airfoil_slope, 5.7}) {
    const double ar = 1e7, k = m0 / std::numbers::pi;
    BOOST_TEST(aero::lift_curve_slope(ar, m0) == m0, tt::tolerance(1.01 * k / ar));
    BOOST_TEST(ar * (1.0 - aero::lift_curve_slope(ar, m0) / m0) == k, tt::tolerance(1e-6));
  }
}

BOOST_AUTO_TEST_CASE(increases_with_aspect_ratio_and_section_slope) {
  double previous = 0.0;
  for (int i = 1; i <= 200; ++i) {
    const double value = aero::lift_curve_slope(0.05 * i);
    BOOST_TEST(value > previous);
    previous = value;
  }
  BOOST_TEST(aero::lift_curve_slope(2.0, 5.7) < aero::lift_curve_slope(2.0, 2.0 * std::numbers::pi));
}

BOOST_AUTO_TEST_CASE(lift_is_dynamic_pressure_times_area_slope_and_angle) {
  // Hand computation: 0.5 * 1.225 * 100^2 * 2 * 0.1 = 1225, times 2 pi = 7696.902001294993.
  BOOST_TEST(aero::lift(1.225, 100.0, 2.0, 2.0 * std::numbers::pi, 0.1) == 7696.902001294993,
             tt::tolerance(1e-15));
  // Quadratic in speed, linear in angle, zero at zero speed.
  const double base = aero::lift(0.0024, 492.2, 31.5, 2.36, 0.017);
  BOOST_TEST(aero::lift(0.0024, 2 * 492.2, 31.5, 2.36, 0.017) == 4.0 * base, tt::tolerance(1e-15));
  BOOST_TEST(aero::lift(0.0024, 492.2, 31.5, 2.36, -0.017) == -base, tt::tolerance(1e-15));
  BOOST_TEST(aero::lift(0.0024, 0.0, 31.5, 2.36, 0.017) == 0.0);
}

BOOST_AUTO_TEST_CASE(rejects_arguments_outside_the_domain) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  WALTERS_CHECK_DOMAIN_ERROR(aero::lift_curve_slope(0.0), "Eq. (3.1)", "aspect ratio AR", "got 0");
  WALTERS_CHECK_DOMAIN_ERROR(aero::lift_curve_slope(-1.5), "Eq. (3.1)", "AR", "> 0", "got -1.5");
  WALTERS_CHECK_DOMAIN_ERROR(aero::lift_curve_slope(nan), "Eq. (3.1)", "AR", "got nan");
  WALTERS_CHECK_DOMAIN_ERROR(aero::lift_curve_slope(inf), "Eq. (3.1)", "AR", "got inf");
  WALTERS_CHECK_DOMAIN_ERROR(aero::lift_curve_slope(2.0, 0.0), "Eq. (3.1)", "m0", "got 0");
  WALTERS_CHECK_DOMAIN_ERROR(aero::lift_curve_slope(2.0, -6.0), "Eq. (3.1)", "m0", "got -6");
  WALTERS_CHECK_DOMAIN_ERROR(aero::lift(0.0, 1.0, 1.0, 1.0, 0.1), "Eq. (3.2)", "density", "got 0");
  WALTERS_CHECK_DOMAIN_ERROR(aero::lift(1.0, -1.0, 1.0, 1.0, 0.1), "Eq. (3.2)", "speed", "got -1");
  WALTERS_CHECK_DOMAIN_ERROR(aero::lift(1.0, 1.0, -2.0, 1.0, 0.1), "Eq. (3.2)", "area", "got -2");
  WALTERS_CHECK_DOMAIN_ERROR(aero::lift(1.0, 1.0, 1.0, 0.0, 0.1), "Eq. (3.2)", "slope", "got 0");
  WALTERS_CHECK_DOMAIN_ERROR(aero::lift(1.0, 1.0, 1.0, 1.0, nan), "Eq. (3.2)", "angle", "got nan");
}

BOOST_AUTO_TEST_SUITE_END()
