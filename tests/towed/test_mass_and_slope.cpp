// Section 3.3.1: the domain of the mass properties (G, Eqs. (3.65)-(3.75)) and the vehicle
// lift-curve slope of the derivatives.
#include <boost/test/unit_test.hpp>

#include "expect_error.hpp"
#include "walters/towed/derivatives.hpp"
#include "walters/towed/equations_of_motion.hpp"

#include <limits>

BOOST_AUTO_TEST_SUITE(test_mass_and_slope)

namespace tw = walters::towed;
namespace tt = boost::test_tools;

namespace {
tw::MassProperties body() { return {50.0, 25.0, 3.2, 1.6, 0.2, 0.3, 0.51}; }
} // namespace

BOOST_AUTO_TEST_CASE(valid_mass_properties_pass) {
  BOOST_CHECK_NO_THROW(tw::check_mass_properties(body(), "Eq. (3.72)"));
}

BOOST_AUTO_TEST_CASE(each_rule_names_the_callers_equation) {
  auto b = body();
  b.m_A = 50.0; // not below m
  WALTERS_CHECK_DOMAIN_ERROR(tw::check_mass_properties(b, "Eq. (3.72)"), "Eq. (3.72)", "m_A", "50");
  b = body();
  b.B = 0.0;
  WALTERS_CHECK_DOMAIN_ERROR(tw::check_mass_properties(b, "Eq. (3.66)"), "Eq. (3.66)", "pitch inertia B", "0");
  b = body();
  b.c1 = std::numeric_limits<double>::infinity();
  WALTERS_CHECK_DOMAIN_ERROR(tw::check_mass_properties(b, "Eq. (3.67)"), "Eq. (3.67)", "c1");
  // B - B_1 = 0: B = B_A + m_A c1 c3 = 1.6 + 25 * 0.2 * 0.51 = 4.15.
  b = body();
  b.B = 1.6 + 25.0 * 0.2 * 0.51;
  WALTERS_CHECK_DOMAIN_ERROR(tw::check_mass_properties(b, "Eq. (3.72)"), "Eq. (3.72)", "B");
}

BOOST_AUTO_TEST_CASE(vehicle_slope_by_hand) {
  // (dCL/da)_v = (dCL/da)_A + (S_F/S)(dCL/da)_F = 2 + (0.5/2) * 3 = 2.75 per rad.
  BOOST_TEST(tw::vehicle_lift_curve_slope(2.0, 3.0, 0.5, 2.0) == 2.75, tt::tolerance(1e-15));
  // Equal areas: the plain sum.
  BOOST_TEST(tw::vehicle_lift_curve_slope(1.2, 0.8, 0.42, 0.42) == 2.0, tt::tolerance(1e-15));
  WALTERS_CHECK_DOMAIN_ERROR(tw::vehicle_lift_curve_slope(2.0, 3.0, 0.5, 0.0), "Section 3.3.1 derivatives", "area S", "0");
  WALTERS_CHECK_DOMAIN_ERROR(tw::vehicle_lift_curve_slope(-1.0, 3.0, 0.5, 2.0), "Section 3.3.1 derivatives", "aft ring slope");
}

BOOST_AUTO_TEST_SUITE_END()
