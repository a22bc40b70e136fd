// Eqs. (3.20)-(3.31): half wing-body vortex path; closed form as the oracle.
#include <boost/test/unit_test.hpp>

#include "expect_error.hpp"
#include "walters/vortex/half_wing_body.hpp"
#include "walters/vortex/line_vortices.hpp"

#include <boost/math/quadrature/gauss_kronrod.hpp>

#include <array>
#include <cmath>

BOOST_AUTO_TEST_SUITE(test_half_wing_body)

namespace vx = walters::vortex;
namespace tt = boost::test_tools;

BOOST_AUTO_TEST_CASE(slopes_equal_the_direct_image_sum) {
  // Independent: Biot-Savart sum of the two images at the real vortex (y = a sin th, z = a cos th).
  const double G = 318.0, R = 5.0, V = 492.0;
  for (double a : {5.5, 7.46, 20.0})
    for (double th : {0.0, 0.4, 2.0})
      for (double x : {0.0, 10.0, 102.0}) {
        const vx::LineVortex real{a * std::sin(th), a * std::cos(th), G};
        const auto img = vx::circle_images(real, R);
        const auto u = vx::induced_velocity(img, real.y, real.z, x);
        const auto s = vx::half_wing_slopes(G, R, V, a, th, x);
        BOOST_TEST(s.dy_dx == u.v / V, tt::tolerance(1e-12));
        BOOST_TEST(s.dz_dx == u.w / V, tt::tolerance(1e-12));
        // radial component zero (3.28); tangential / a gives (3.29) with 1/a
        BOOST_TEST(std::abs(u.v * std::sin(th) + u.w * std::cos(th)) < 1e-14 * std::abs(u.v) + 1e-18);
        BOOST_TEST(s.dtheta_dx == (u.v * std::cos(th) - u.w * std::sin(th)) / (a * V), tt::tolerance(1e-12));
        // (3.31) is (3.29) with lengths over R
        const double nu = vx::nondimensional_strength(G, R, V);
        BOOST_TEST(vx::half_wing_theta_rate(nu, a / R, x / R) == R * s.dtheta_dx, tt::tolerance(1e-12));
      }
}

BOOST_AUTO_TEST_CASE(closed_form_matches_quadrature_and_adaptive_integration) {
  for (double abar : {1.05, 1.492, 4.0})
    for (double X : {0.5, 20.4, 200.0}) {
      const double nu = 0.0103;
      const double quad = boost::math::quadrature::gauss_kronrod<double, 61>::integrate(
          [&](double x) { return vx::half_wing_theta_rate(nu, abar, x); }, 0.0, X, 15, 1e-15);
      const double closed = vx::half_wing_theta_closed_form(nu, abar, 0.1, 0.0, X);
      BOOST_TEST(closed == 0.1 + quad, tt::tolerance(1e-13));
      BOOST_TEST(vx::half_wing_theta_adaptive(nu, abar, 0.1, 0.0, X, 1e-12) == closed, tt::tolerance(1e-10));
    }
  // Start away from the wing: the primitive differences are taken from xbar0.
  BOOST_TEST(vx::half_wing_theta_closed_form(0.01, 1.5, 0.0, 2.0, 5.0) ==
                 vx::half_wing_theta_closed_form(0.01, 1.5, 0.0, 0.0, 5.0) -
                     vx::half_wing_theta_closed_form(0.01, 1.5, 0.0, 0.0, 2.0),
             tt::tolerance(1e-13));
}

BOOST_AUTO_TEST_CASE(bad_input_names_the_equation) {
  WALTERS_CHECK_DOMAIN_ERROR(vx::half_wing_theta_rate(0.01, 1.0, 1.0), "Eq. (3.31)", "abar", "got 1");
  WALTERS_CHECK_DOMAIN_ERROR(vx::half_wing_theta_closed_form(0.01, 0.5, 0, 0, 1), "Eq. (3.31)", "abar", "got 0.5");
  WALTERS_CHECK_DOMAIN_ERROR(vx::half_wing_theta_adaptive(0.01, 1.5, 0, 1, 1), "Eq. (3.31)", "end station", "got 1");
  WALTERS_CHECK_DOMAIN_ERROR(vx::nondimensional_strength(1.0, 0.0, 1.0), "Eq. (3.31)", "radius R", "got 0");
  WALTERS_CHECK_DOMAIN_ERROR(vx::nondimensional_strength(1.0, 5.0, -492.0), "Eq. (3.31)", "speed V", "got -492");
  WALTERS_CHECK_DOMAIN_ERROR(vx::half_wing_image_speeds(1.0, 5.0, 4.0, 0.0), "Eq. (3.22)", "outside the body", "got 4");
  WALTERS_CHECK_DOMAIN_ERROR(vx::half_wing_slopes(1.0, 5.0, 0.0, 6.0, 0.0, 0.0), "Eq. (3.29)", "speed V", "got 0");
}

BOOST_AUTO_TEST_SUITE_END()
