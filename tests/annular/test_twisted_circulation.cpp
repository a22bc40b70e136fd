// Twisted ring wing: the twist symmetry of Eq. (3.52) and the circulation derivative of
// Eqs. (3.44)/(3.53) (printed with cot and from n = 1; see errata E-ANNULAR-344, E-ANNULAR-353).
#include <boost/test/unit_test.hpp>

#include "expect_error.hpp"
#include "walters/annular/twisted_lifting_line.hpp"

#include <cmath>
#include <limits>
#include <numbers>

BOOST_AUTO_TEST_SUITE(test_twisted_circulation)

namespace an = walters::annular;
namespace tt = boost::test_tools;
using std::numbers::pi;

namespace {
double twist(double th) { return 0.02 * std::sin(3 * th) - 0.015 * std::cos(2 * th) + 0.01; }
} // namespace

BOOST_AUTO_TEST_CASE(symmetric_twists_pass) {
  // alpha_T(pi - theta) = alpha_T(theta) holds for sin((2n+1) theta), cos(2n theta), constants.
  BOOST_CHECK_NO_THROW(an::check_twist_symmetry(twist));
  BOOST_CHECK_NO_THROW(an::check_twist_symmetry([](double) { return 0.0; }));
  BOOST_CHECK_NO_THROW(an::check_twist_symmetry([](double th) { return 0.01 * std::abs(std::cos(th)); }));
}

BOOST_AUTO_TEST_CASE(asymmetric_or_non_finite_twists_fail) {
  // cos(theta) is odd about pi/2: cos(pi - theta) = -cos(theta).
  WALTERS_CHECK_DOMAIN_ERROR(an::check_twist_symmetry([](double th) { return 0.01 * std::cos(th); }),
                             "Eq. (3.52)", "alpha_T(pi - theta) = alpha_T(theta)");
  WALTERS_CHECK_DOMAIN_ERROR(
      an::check_twist_symmetry([](double) { return std::numeric_limits<double>::quiet_NaN(); }),
      "Eq. (3.52)", "alpha_T", "finite");
}

BOOST_AUTO_TEST_CASE(derivative_matches_central_difference_of_the_circulation) {
  // Independent method: (Gamma(theta + h) - Gamma(theta - h)) / 2h, h = 1e-5 (error ~ h^2 Gamma''').
  const auto w = an::solve_twisted_wing(40.0, 0.5, 0.4, 0.05, twist, 5);
  const double h = 1e-5;
  for (double th : {0.0, 0.3, 1.1, 2.0, 3.5, 5.9}) {
    const double fd = (an::circulation(w, th + h) - an::circulation(w, th - h)) / (2 * h);
    BOOST_TEST(an::circulation_derivative(w, th) == fd, tt::tolerance(1e-7));
  }
}

BOOST_AUTO_TEST_CASE(untwisted_wing_gives_the_corrected_eq_3_44) {
  // All B_n = 0 and only A_0 (the sin theta mode) non-zero: dGamma/dtheta = A_0 cos theta,
  // the cosine (not cotangent) form of (3.44); the printed (3.53) sum from n = 1 would give 0.
  const auto w = an::solve_twisted_wing(40.0, 0.5, 0.4, 0.05, [](double) { return 0.0; }, 4);
  for (double th : {0.0, 0.7, pi / 2, 2.5}) {
    BOOST_TEST(an::circulation_derivative(w, th) == w.a[0] * std::cos(th), tt::tolerance(1e-10));
  }
  BOOST_TEST(std::abs(an::circulation_derivative(w, pi / 2)) < 1e-12);
}

BOOST_AUTO_TEST_CASE(derivative_rejects_non_finite_theta) {
  const auto w = an::solve_twisted_wing(40.0, 0.5, 0.4, 0.05, twist, 3);
  WALTERS_CHECK_DOMAIN_ERROR(an::circulation_derivative(w, std::numeric_limits<double>::infinity()),
                             "Eq. (3.53)", "theta");
}

BOOST_AUTO_TEST_SUITE_END()
