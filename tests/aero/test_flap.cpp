// Flap effectiveness, Eqs. (3.35)-(3.36), and the closed forms of the strip integrals.
#include <boost/test/unit_test.hpp>

#include "expect_error.hpp"
#include "walters/aero/flap.hpp"

#include <cmath>
#include <numbers>

BOOST_AUTO_TEST_SUITE(test_flap)

namespace aero = walters::aero;
namespace tt = boost::test_tools;
constexpr double pi = std::numbers::pi;

BOOST_AUTO_TEST_CASE(section_effectiveness_is_glauerts_thin_airfoil_result) {
  // Glauert: tau = 1 - (theta_f - sin theta_f)/pi with cos theta_f = 2 E - 1.
  for (double e : {0.05, 0.2, 1.0 / 3.0, 0.5, 0.8, 1.0}) {
    const double th = std::acos(2 * e - 1);
    BOOST_TEST(aero::flap_effectiveness(e) == 1 - (th - std::sin(th)) / pi, tt::tolerance(1e-13));
  }
  BOOST_TEST(aero::flap_effectiveness(1.0) == 1.0, tt::tolerance(1e-15)); // all-movable
  BOOST_TEST(aero::flap_effectiveness(0.5) == 0.5 + 1.0 / pi, tt::tolerance(1e-15));
}

BOOST_AUTO_TEST_CASE(strip_integral_of_a_rectangle_is_the_section_value) {
  BOOST_TEST(aero::strip_flap_effectiveness(2.0, 6.0, 1.0) == aero::flap_effectiveness(1.0 / 3.0), tt::tolerance(1e-13));
}

BOOST_AUTO_TEST_CASE(corrected_closed_forms_equal_quadrature) {
  for (double k1 : {0.05, 0.196, 1.0 / 3.0, 0.6})
    for (double k2 : {-1.667, -0.5, -0.1667, 1e-9, 0.1667, 0.3}) {
      if (!(1 - k2 > k1)) continue;
      const auto q = aero::flap_integrals(k1, k2);
      const auto c = aero::flap_integrals_closed_form(k1, k2);
      BOOST_TEST(c.i1 == q.i1, tt::tolerance(1e-9));
      BOOST_TEST(c.i2 == q.i2, tt::tolerance(1e-9));
    }
}

BOOST_AUTO_TEST_CASE(strip_effectiveness_from_integrals_and_bounds) {
  // tau = (2/pi)(I1 + I2) with k2 = 1 - lambda reproduces the direct quadrature of tau(eta);
  // tau lies between the root and tip section values (monotone chord).
  const double cr = 10.2, lam = 8.5 / 10.2, cf = 2.0;
  const double direct = aero::strip_flap_effectiveness(cf, cr, lam);
  const double via = aero::flap_effectiveness_from_integrals(aero::flap_integrals_closed_form(cf / cr, 1 - lam));
  BOOST_TEST(direct == via, tt::tolerance(1e-10));
  BOOST_TEST(direct > aero::flap_effectiveness(cf / cr));
  BOOST_TEST(direct < aero::flap_effectiveness(cf / (lam * cr)));
  BOOST_TEST(aero::flap_taper_parameter(lam, aero::ChordLaw::as_printed) == lam - 1);
}

BOOST_AUTO_TEST_CASE(printed_closed_forms_disagree_with_the_integrals) {
  // The printed I1 has the wrong sign: negative where the integrand is positive.
  const auto p = aero::flap_integrals_as_printed(1.0 / 3.0, -1.0 / 6.0);
  BOOST_TEST(p.i1 < 0.0);
  BOOST_TEST(aero::flap_integrals(1.0 / 3.0, -1.0 / 6.0).i1 > 0.0);
}

BOOST_AUTO_TEST_CASE(rejects_bad_input) {
  WALTERS_CHECK_DOMAIN_ERROR(aero::flap_effectiveness(0.0), "Eq. (3.35)", "lambda_f", "got 0");
  WALTERS_CHECK_DOMAIN_ERROR(aero::flap_effectiveness(1.2), "Eq. (3.35)", "lambda_f", "got 1.2");
  WALTERS_CHECK_DOMAIN_ERROR(aero::strip_flap_effectiveness(0.0, 6.0, 1.0), "Eq. (3.36)", "flap chord", "got 0");
  WALTERS_CHECK_DOMAIN_ERROR(aero::strip_flap_effectiveness(6.0, 6.0, 1.0), "Eq. (3.36)", "flap chord", "got 6");
  WALTERS_CHECK_DOMAIN_ERROR(aero::strip_flap_effectiveness(9.0, 10.2, 0.8333), "Eq. (3.36)", "flap chord", "got 9");
  WALTERS_CHECK_DOMAIN_ERROR(aero::strip_flap_effectiveness(2.0, 10.2, 1.3), "Eq. (3.36)", "taper", "got 1.3");
  WALTERS_CHECK_DOMAIN_ERROR(aero::flap_integrals(0.5, 0.6), "Eq. (3.36)", "tip chord", "k1 = 0.5");
  WALTERS_CHECK_DOMAIN_ERROR(aero::flap_integrals_as_printed(0.3, 0.0), "Eq. (3.36)", "k2", "got 0");
}

BOOST_AUTO_TEST_SUITE_END()
