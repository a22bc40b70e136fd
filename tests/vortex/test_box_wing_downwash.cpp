// Section 5.1.2, Eqs. (5.1)-(5.9): induced angles and moments on the box wing.
#include <boost/test/unit_test.hpp>

#include "expect_error.hpp"
#include "walters/vortex/box_wing_downwash.hpp"
#include "walters/vortex/line_vortices.hpp"

#include <boost/math/quadrature/tanh_sinh.hpp>

#include <array>
#include <cmath>
#include <numbers>

BOOST_AUTO_TEST_SUITE(test_box_wing_downwash)

namespace vx = walters::vortex;
namespace tt = boost::test_tools;
using vx::BoxPanel;

namespace {
const vx::BoxWingGeometry box{4.25, 10.0, 8.5, 11.0, 8.5};
const vx::VortexAtBoxWing vortex = vx::vortex_at_box_wing(318.0, 492.0, 7.46, 0.1529, 102.0);
} // namespace

BOOST_AUTO_TEST_CASE(vortex_strength_eq_5_1) {
  // Hand value: 492/4 * 18.7 * 2.64 * 0.05 = 123 * 18.7 * 0.132 = 303.6132.
  BOOST_TEST(vx::fvs_vortex_strength(492.0, 10.2, 8.5, 2.64, 0.05) == 303.6132, tt::tolerance(1e-14));
  WALTERS_CHECK_DOMAIN_ERROR(vx::fvs_vortex_strength(0.0, 10.2, 8.5, 2.64, 0.05), "Eq. (5.1)", "speed V", "got 0");
}

BOOST_AUTO_TEST_CASE(epsilon_is_the_biot_savart_velocity_over_v) {
  // Independent: the direct sum of one semi-infinite line at (y0, a0 - z0): w/V on the AHS,
  // v/V on the sides (the component normal to each panel).
  const vx::BoxWingDownwash d(box, vortex);
  const std::array<vx::LineVortex, 1> line{{{vortex.y0, vortex.a0 - vortex.z0, vortex.circulation}}};
  for (double s : {-4.0, 0.0, 1.0, 4.25}) {
    const auto u = vx::induced_velocity(line, s, box.l_z, vortex.x0);
    BOOST_TEST(d.epsilon(BoxPanel::ahs, s) == u.w / vortex.speed, tt::tolerance(1e-13));
  }
  for (double z : {0.0, 3.0, 7.0, 10.0}) {
    const auto us = vx::induced_velocity(line, box.l_y, z, vortex.x0);
    const auto up = vx::induced_velocity(line, -box.l_y, z, vortex.x0);
    BOOST_TEST(d.epsilon(BoxPanel::asvs, z) == us.v / vortex.speed, tt::tolerance(1e-13));
    BOOST_TEST(d.epsilon(BoxPanel::apvs, z) == up.v / vortex.speed, tt::tolerance(1e-13));
  }
}

BOOST_AUTO_TEST_CASE(psi_forms_5_2_to_5_4_agree_with_the_coordinate_forms) {
  const vx::BoxWingDownwash d(box, vortex);
  for (BoxPanel p : {BoxPanel::ahs, BoxPanel::asvs, BoxPanel::apvs}) {
    const auto b = d.psi_bounds(p);
    // bounds map to the panel ends
    const double end0 = p == BoxPanel::ahs ? box.l_y : box.l_z;
    const double end1 = p == BoxPanel::ahs ? -box.l_y : 0.0;
    BOOST_TEST(d.coordinate_at_psi(p, b[0]) == end0, tt::tolerance(1e-12));
    BOOST_TEST(std::abs(d.coordinate_at_psi(p, b[1]) - end1) < 1e-12);
    for (int i = 1; i < 10; ++i) {
      const double psi = b[0] + (b[1] - b[0]) * i / 10.0;
      const double s = d.coordinate_at_psi(p, psi);
      BOOST_TEST(d.induced_velocity_psi(p, psi) / vortex.speed == d.epsilon(p, s), tt::tolerance(1e-12));
    }
  }
  // The printed cos^2 in (5.4) changes the APVS value (slightly, x0 >> distance).
  const double psi = 3.5;
  BOOST_TEST(d.induced_velocity_psi(BoxPanel::apvs, psi, true) != d.induced_velocity_psi(BoxPanel::apvs, psi));
}

BOOST_AUTO_TEST_CASE(moment_integrals_against_tanh_sinh) {
  const vx::BoxWingDownwash d(box, vortex);
  boost::math::quadrature::tanh_sinh<double> ts;
  const double ahs = ts.integrate([&](double y) { return y * d.epsilon(BoxPanel::ahs, y); }, -4.25, 4.25);
  BOOST_TEST(d.moment_integral(BoxPanel::ahs) == ahs, tt::tolerance(1e-12));
  for (BoxPanel p : {BoxPanel::asvs, BoxPanel::apvs}) {
    const double side = ts.integrate(
        [&](double z) { return z * 11.0 * (1.0 + (8.5 / 11.0 - 1.0) * z / 10.0) * d.epsilon(p, z); }, 0.0, 10.0);
    BOOST_TEST(d.moment_integral(p) == side, tt::tolerance(1e-12));
    BOOST_TEST(d.moment(p, 0.0024, 492.0, 2.649) == 0.5 * 0.0024 * 492.0 * 492.0 * 2.649 * side,
               tt::tolerance(1e-12));
  }
  BOOST_TEST(d.moment(BoxPanel::ahs, 0.0024, 492.0, 1.483) == 0.5 * 0.0024 * 492.0 * 492.0 * 8.5 * 1.483 * ahs,
             tt::tolerance(1e-12));
  // (5.7) = y (5.6); with alpha = 0 the moment integrand is q c C_La y eps
  BOOST_TEST(d.moment_per_span(BoxPanel::ahs, 0.0024, 492.0, 1.483, 0.0, 2.0) ==
                 2.0 * 0.5 * 0.0024 * 492.0 * 492.0 * 8.5 * 1.483 * d.epsilon(BoxPanel::ahs, 2.0),
             tt::tolerance(1e-13));
}

BOOST_AUTO_TEST_CASE(bad_input_names_section_5_1_2) {
  vx::VortexAtBoxWing outside = vortex;
  outside.y0 = 5.0;
  WALTERS_CHECK_DOMAIN_ERROR(vx::BoxWingDownwash(box, outside), "Section 5.1.2", "between the sides", "got y0 = 5");
  outside = vortex;
  outside.a0 = 12.0;
  WALTERS_CHECK_DOMAIN_ERROR(vx::BoxWingDownwash(box, outside), "Section 5.1.2", "below the AHS");
  outside = vortex;
  outside.speed = 0.0;
  WALTERS_CHECK_DOMAIN_ERROR(vx::BoxWingDownwash(box, outside), "Section 5.1.2", "speed V", "got 0");
  WALTERS_CHECK_DOMAIN_ERROR(vx::vortex_at_box_wing(318, 492, -7.46, 0.1, 102), "Section 5.1.2", "a0", "got -7.46");
  const vx::BoxWingDownwash d(box, vortex);
  WALTERS_CHECK_DOMAIN_ERROR(d.moment(BoxPanel::ahs, 0.0024, -1.0, 1.48), "Eq. (5.8)", "speed V", "got -1");
}

BOOST_AUTO_TEST_SUITE_END()
