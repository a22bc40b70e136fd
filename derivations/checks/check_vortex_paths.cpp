// Steps of derivations/vortex_paths.md: the primitive G_d of the image term and the closed form
// of theta(xbar) for constant abar.
#include <boost/test/unit_test.hpp>

#include "walters/vortex/half_wing_body.hpp"

#include <boost/math/differentiation/finite_difference.hpp>
#include <boost/math/quadrature/gauss_kronrod.hpp>

#include <cmath>

BOOST_AUTO_TEST_SUITE(check_vortex_paths)

namespace tt = boost::test_tools;

BOOST_AUTO_TEST_CASE(primitive_differentiates_to_the_image_term) {
  for (double d : {0.3, 0.82, 1.5})
    for (double x : {-3.0, 0.0, 2.0, 20.4}) {
      auto G = [d](double t) { return (t + std::hypot(t, d)) / d; };
      const double dG = boost::math::differentiation::finite_difference_derivative(G, x);
      BOOST_TEST(dG == (1.0 + x / std::hypot(x, d)) / d, tt::tolerance(1e-9));
    }
}

BOOST_AUTO_TEST_CASE(closed_form_equals_quadrature_of_eq_3_31) {
  const double nu = 0.010287, abar = 1.492;
  const double quad = boost::math::quadrature::gauss_kronrod<double, 61>::integrate(
      [&](double x) { return walters::vortex::half_wing_theta_rate(nu, abar, x); }, 0.0, 20.4, 15, 1e-15);
  BOOST_TEST(walters::vortex::half_wing_theta_closed_form(nu, abar, 0.0, 0.0, 20.4) == quad, tt::tolerance(1e-13));
  // Far downstream the rate tends to 2 nu (1/d1 - 1/d2) / abar.
  const double d1 = (abar * abar - 1) / abar;
  BOOST_TEST(walters::vortex::half_wing_theta_rate(nu, abar, 1e9) == 2 * nu * (1 / d1 - 1 / abar) / abar,
             tt::tolerance(1e-9));
}

BOOST_AUTO_TEST_SUITE_END()
