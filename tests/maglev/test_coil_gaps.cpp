// Section 3.3.2 coil gaps: levitation h_n, propulsion b_n, lateral yb_n and the 7-DOF rear coils.
#include <boost/test/unit_test.hpp>

#include "expect_error.hpp"
#include "maglev_test_parameters.hpp"
#include "walters/maglev/coil_gaps.hpp"
#include "walters/maglev/rigid_body_equations.hpp"

#include <cmath>
#include <limits>

BOOST_AUTO_TEST_SUITE(test_coil_gaps)

namespace mg = walters::maglev;

BOOST_AUTO_TEST_CASE(levitation_gap_hand_values) {
  // Hand evaluation of the printed expression: (z - l theta - zT) cos c - (y + l psi - phi s - yT) sin c
  // with z = 0.1, l = 40, theta = 0.001, zT = 0.02, c = 0.5, y = 0.05, psi = 0.002, phi = 0.01, s = 1, yT = 0.
  const double expected = (0.1 - 0.04 - 0.02) * std::cos(0.5) - (0.05 + 0.08 - 0.01) * std::sin(0.5);
  BOOST_TEST(mg::levitation_gap(0.1, 0.05, 0.01, 0.001, 0.002, 40, 0.5, 1, 0.02, 0) ==
             expected, boost::test_tools::tolerance(1e-14));
  // Uncanted coil: pure vertical gap.
  BOOST_TEST(mg::levitation_gap(0.1, 9.0, 0.3, 0.0, 0.0, 40, 0.0, 1, 0.0, 0.0) == 0.1);
}

BOOST_AUTO_TEST_CASE(propulsion_gaps_hand_values) {
  BOOST_TEST(mg::propulsion_gap(0.1, 0.001, 35, 0.02) == 0.1 - 0.035 - 0.02,
             boost::test_tools::tolerance(1e-14));
  // yb = y + l psi + (R - s) phi = 0.05 + 35*0.002 + 4*0.01
  BOOST_TEST(mg::propulsion_lateral_deviation(0.05, 0.002, 0.01, 35, 5, 1) == 0.16,
             boost::test_tools::tolerance(1e-14));
}

BOOST_AUTO_TEST_CASE(rear_coils_see_aft_body_pitch) {
  const auto p = maglev_test_parameters();
  mg::MaglevState x;
  x.theta = 0.002;
  x.delta = 0.0005;
  const mg::MaglevDisturbance d;
  const auto rigid = mg::coil_gaps(p, x, d, false);
  const auto flex = mg::coil_gaps(p, x, d, true);
  // Front coils unchanged by delta (Section 3.3.2); rear coils: theta -> theta - delta, lever -l_xc,
  // so the gap changes by -l_xc * delta * cos(theta_c) (analytic).
  BOOST_TEST(flex.h[0] == rigid.h[0]);
  BOOST_TEST(flex.h[1] == rigid.h[1]);
  BOOST_TEST(flex.h[2] - rigid.h[2] == -p.coil_arm * x.delta * std::cos(p.coil_cant),
             boost::test_tools::tolerance(1e-12));
  BOOST_TEST(flex.b[1] - rigid.b[1] == -p.propulsion_arm * x.delta, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(flex.b[0] == rigid.b[0]);
  // delta = 0: the flexible gaps equal the rigid ones.
  x.delta = 0;
  const auto same = mg::coil_gaps(p, x, d, true);
  for (int n = 0; n < 4; ++n) BOOST_TEST(same.h[n] == rigid.h[n]);
}

BOOST_AUTO_TEST_CASE(force_factor) {
  BOOST_TEST(mg::gap_force_factor(0.0, 0.5, 1.7) == 1.0);
  // (0.5 / 1.0)^2 = 0.25
  BOOST_TEST(mg::gap_force_factor(0.5, 0.5, 2.0) == 0.25, boost::test_tools::tolerance(1e-15));
}

BOOST_AUTO_TEST_CASE(bad_input) {
  WALTERS_CHECK_DOMAIN_ERROR(mg::gap_force_factor(-0.5, 0.5, 1.0), "Eq. (3.76)", "touches", "-0.5");
  WALTERS_CHECK_DOMAIN_ERROR(mg::gap_force_factor(0.0, -0.5, 1.0), "Eq. (3.76)", "h0", "-0.5");
  WALTERS_CHECK_DOMAIN_ERROR(mg::propulsion_gap(std::numeric_limits<double>::quiet_NaN(), 0, 1, 0),
                             "Section 3.3.2", "nan");
  auto p = maglev_test_parameters();
  p.nominal_gap = 0.0;
  WALTERS_CHECK_DOMAIN_ERROR(mg::coil_gaps(p, {}, {}, false), "Section 3.3.2", "nominal gap h0", "got 0");
}

BOOST_AUTO_TEST_SUITE_END()
