// Eq. (3.89): aerodynamic pitching moment of the flexible Magneplane, by hand.
#include <boost/test/unit_test.hpp>

#include "expect_error.hpp"
#include "maglev_test_parameters.hpp"
#include "walters/maglev/flexible_mode.hpp"

#include <limits>

BOOST_AUTO_TEST_SUITE(test_flexible_aero_moment)

namespace mg = walters::maglev;
namespace tt = boost::test_tools;

namespace {
struct Case {
  mg::MaglevState x;
  mg::MaglevControls c;
  mg::MaglevDisturbance d;
};
Case sample() {
  Case k;
  k.x.u = 10;
  k.x.delta = 0.01;
  k.x.nu = 0.2;
  k.x.q = 0.05;
  k.c.alpha_p = 0.02;
  k.d.u_gust = 1;
  k.d.w_gust = 2;
  return k;
}
} // namespace

BOOST_AUTO_TEST_CASE(moment_by_hand) {
  // Test parameters: s - s_A = 1 - 0.5 ft, rho S_w l_w C_La / 2 = 0.0012 * 20 * 160 * 4 = 15.36.
  // M_A = -0.5 * 100 + 15.36 * (510^2 * (0.02 + 0.005) + 500 * (2 + 2 - (0.05 - 0.1) * 160))
  //     = -50 + 15.36 * (6502.5 + 6000) = 191988.4 lbf ft.
  const auto p = maglev_test_parameters();
  const auto k = sample();
  BOOST_TEST(mg::flexible_aero_moment(p, k.x, k.c, k.d, 100.0) == 191988.4, tt::tolerance(1e-12));
  // The printed rate term (q - delta/2) l_w: 2 + 2 - (0.05 - 0.005) * 160 = -3.2, so
  // M_A = -50 + 15.36 * (6502.5 - 1600) = 75252.4 lbf ft.
  mg::FlexibleReading printed;
  printed.rate_term_uses_nu = false;
  BOOST_TEST(mg::flexible_aero_moment(p, k.x, k.c, k.d, 100.0, printed) == 75252.4, tt::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(trim_moment_is_the_drag_couple) {
  // At rest in still air with no control: only -(s - s_A) D_A remains.
  const auto p = maglev_test_parameters();
  BOOST_TEST(mg::flexible_aero_moment(p, {}, {}, {}, 300.0) == -0.5 * 300.0, tt::tolerance(1e-14));
}

BOOST_AUTO_TEST_CASE(rejects_bad_input) {
  const auto p = maglev_test_parameters();
  WALTERS_CHECK_DOMAIN_ERROR(
      mg::flexible_aero_moment(p, {}, {}, {}, std::numeric_limits<double>::quiet_NaN()), "Eq. (3.89)", "D_A");
  mg::MaglevState backwards;
  backwards.u = -p.speed;
  WALTERS_CHECK_DOMAIN_ERROR(mg::flexible_aero_moment(p, backwards, {}, {}, 0.0), "Eq. (3.89)", "speed");
}

BOOST_AUTO_TEST_SUITE_END()
