// Principal-value integrals of Appendix A and the companion sin integral of Eq. (3.54).
#include <boost/test/unit_test.hpp>

#include "expect_error.hpp"
#include "walters/annular/principal_value.hpp"

#include <cmath>
#include <numbers>

BOOST_AUTO_TEST_SUITE(test_principal_value)

namespace an = walters::annular;
using std::numbers::pi;

BOOST_AUTO_TEST_CASE(cosine_integral_matches_the_closed_form) {
  // Closed form -2 pi sin(n phi) (Appendix A); both numerical routes, odd and even n.
  double worst = 0.0;
  for (int n : {0, 1, 2, 3, 5, 8, 21}) {
    for (double phi : {0.0, 0.3, pi / 2, 2.5, pi, 5.9, -1.2, 7.5}) {
      const double exact = an::cosine_cot_integral_closed_form(n, phi);
      const double gk = an::cosine_cot_integral(n, phi);
      const double ts = an::cot_kernel_principal_value_subtracted(
          [n](double t) { return std::cos(n * t); }, phi);
      worst = std::max({worst, std::abs(gk - exact), std::abs(ts - exact)});
      BOOST_TEST(std::abs(gk - exact) < 1e-10);
      BOOST_TEST(std::abs(ts - exact) < 1e-8);
    }
  }
  BOOST_TEST_MESSAGE("I_n: worst absolute error " << worst);
}

BOOST_AUTO_TEST_CASE(sine_integral_matches_the_closed_form) {
  // Companion: PV int sin(m theta) cot((theta - phi)/2) = 2 pi cos(m phi), m >= 1; 0 for m = 0.
  for (int m : {0, 1, 2, 4, 6, 10}) {
    for (double phi : {0.0, 0.7, 2.0, pi, 5.0}) {
      BOOST_TEST(std::abs(an::sine_cot_integral(m, phi) - an::sine_cot_integral_closed_form(m, phi)) < 1e-10);
    }
  }
  BOOST_TEST(an::sine_cot_integral_closed_form(2, 0.0) == 2 * pi);
  BOOST_TEST(an::sine_cot_integral_closed_form(0, 1.0) == 0.0);
}

BOOST_AUTO_TEST_CASE(general_periodic_factor) {
  // A factor that is not a single harmonic: the two numerical routes must agree.
  auto f = [](double t) { return std::exp(std::cos(t)) + 0.3 * std::sin(3 * t); };
  for (double phi : {0.1, 1.3, 3.0, 4.4}) {
    BOOST_TEST(std::abs(an::cot_kernel_principal_value(f, phi) -
                        an::cot_kernel_principal_value_subtracted(f, phi)) < 1e-8);
  }
}

BOOST_AUTO_TEST_CASE(rejects_bad_arguments) {
  WALTERS_CHECK_DOMAIN_ERROR(an::cosine_cot_integral(-1, 0.3), "Eq. (3.48)", "harmonic n", "got -1");
  WALTERS_CHECK_DOMAIN_ERROR(an::cosine_cot_integral(1, std::nan("")), "Eq. (3.48)", "phi", "got nan");
  WALTERS_CHECK_DOMAIN_ERROR(an::cosine_cot_integral_closed_form(-2, 0.3), "Eq. (3.49)", "n", "got -2");
  WALTERS_CHECK_DOMAIN_ERROR(an::sine_cot_integral(-3, 0.3), "Eq. (3.54)", "m", "got -3");
  WALTERS_CHECK_DOMAIN_ERROR(an::cot_kernel_principal_value([](double) { return std::nan(""); }, 0.2),
                             "Appendix A", "finite", "nan");
}

BOOST_AUTO_TEST_SUITE_END()
