// Eqs. (3.32)-(3.34): full wing-body, printed equations against the direct Biot-Savart sum.
#include <boost/test/unit_test.hpp>

#include "expect_error.hpp"
#include "walters/vortex/full_wing_body.hpp"
#include "walters/vortex/vortex_pair.hpp"

#include <cmath>

BOOST_AUTO_TEST_SUITE(test_full_wing_body)

namespace vx = walters::vortex;
namespace tt = boost::test_tools;

BOOST_AUTO_TEST_CASE(distances_match_the_vortex_positions) {
  // Real vortices at (+-a cos th, a sin th), images at radius 1/a on the same rays (R = 1).
  const double a = 1.7, th = 0.4;
  const auto g = vx::full_wing_distances(a, th);
  const double r1 = 1.0 / a, c = std::cos(th), s = std::sin(th);
  BOOST_TEST(g.d1 == a - r1, tt::tolerance(1e-14));
  BOOST_TEST(g.d2 == std::hypot(a * c + r1 * c, a * s - r1 * s), tt::tolerance(1e-14));
  BOOST_TEST(g.d3 == 2 * a * c, tt::tolerance(1e-14));
  BOOST_TEST(g.sin_phi * g.sin_phi + g.cos_phi * g.cos_phi == 1.0, tt::tolerance(1e-14));
}

BOOST_AUTO_TEST_CASE(printed_equations_against_the_direct_sum) {
  // With theta counter-clockwise (the library's direct sum) the printed dz/dx agrees, the printed
  // dy/dx and (3.33)-(3.34) are its exact negatives (docs/errata.md, E-VORTEX-VI-U1-SIGN).
  for (double a : {1.2, 1.5, 3.0})
    for (double th : {-0.6, 0.1, 1.0})
      for (double x : {0.0, 5.0}) {
        const auto p = vx::full_wing_rates_printed(0.01, a, th, x);
        const auto d = vx::full_wing_rates(0.01, a, th, x);
        BOOST_TEST(p.dz == d.dz, tt::tolerance(1e-12));
        BOOST_TEST(p.dy == -d.dy, tt::tolerance(1e-12));
        BOOST_TEST(p.dabar == -d.dabar, tt::tolerance(1e-11));
        BOOST_TEST(p.dtheta == -d.dtheta, tt::tolerance(1e-12));
      }
}

BOOST_AUTO_TEST_CASE(printed_equations_with_theta_clockwise) {
  // Expected: with theta clockwise (z = -a sin theta) the printed state theta is the library's
  // -theta, so every printed rate equals the direct sum there, d(theta)/dx with its sign reversed.
  for (double a : {1.2, 1.5, 3.0})
    for (double th : {-0.6, 0.1, 1.0})
      for (double x : {0.0, 5.0}) {
        const auto p = vx::full_wing_rates_printed(0.01, a, th, x);
        const auto d = vx::full_wing_rates(0.01, a, -th, x);
        BOOST_TEST(p.dz == d.dz, tt::tolerance(1e-12));
        BOOST_TEST(p.dy == d.dy, tt::tolerance(1e-12));
        BOOST_TEST(p.dabar == d.dabar, tt::tolerance(1e-11));
        BOOST_TEST(p.dtheta == -d.dtheta, tt::tolerance(1e-12));
      }
}

BOOST_AUTO_TEST_CASE(far_from_the_body_the_pair_descends_as_eq_3_17) {
  // abar large, theta = 0: only the other real vortex matters, w = pair downwash with h = 2a.
  const double a = 1e4, nu = 0.01, x = 3e4;
  const auto d = vx::full_wing_rates(nu, a, 0.0, x);
  const double gamma = 4 * 3.141592653589793 * nu;
  BOOST_TEST(d.dz == vx::pair_downwash(gamma, 2 * a, x), tt::tolerance(1e-6));
  BOOST_TEST(std::abs(d.dy) < 1e-6 * std::abs(d.dz));
  // integrated path: starts level, goes down (theta < 0) and the radius changes
  const auto end = vx::full_wing_path(0.01, {1.5, 0.0}, 0.0, 20.0);
  BOOST_TEST(end.theta < 0.0);
  BOOST_TEST(std::isfinite(end.abar));
}

BOOST_AUTO_TEST_CASE(bad_input_names_the_equation) {
  WALTERS_CHECK_DOMAIN_ERROR(vx::full_wing_distances(0.9, 0.1), "Eq. (3.32)", "abar", "got 0.9");
  WALTERS_CHECK_DOMAIN_ERROR(vx::full_wing_rates(0.01, 1.5, 1.6, 0.0), "Eq. (3.33)", "theta", "got 1.6");
  WALTERS_CHECK_DOMAIN_ERROR(vx::full_wing_rates_printed(0.01, 1.0, 0.1, 0.0), "Eq. (3.33)", "abar", "got 1");
  WALTERS_CHECK_DOMAIN_ERROR(vx::full_wing_path(0.01, {1.5, 0.0}, 1.0, 0.5), "Eq. (3.33)", "end station", "got 0.5");
}

BOOST_AUTO_TEST_SUITE_END()
