// Section 5.1.2: gap of the vortex below the AHS (5.2), panel chords (5.9) and the lift per
// unit span (5.6) of the box wing.
#include <boost/test/unit_test.hpp>

#include "expect_error.hpp"
#include "walters/vortex/box_wing_downwash.hpp"

#include <cmath>

BOOST_AUTO_TEST_SUITE(test_box_wing_panels)

namespace vx = walters::vortex;
namespace tt = boost::test_tools;
using vx::BoxPanel;

namespace {
// Box of Section 5.1.2 (l_y, l_z, AHS chord, side root and tip chords, ft) and a vortex station.
const vx::BoxWingGeometry box{4.25, 10.0, 8.5, 11.0, 8.5};
const vx::VortexAtBoxWing vortex = vx::vortex_at_box_wing(318.0, 492.0, 7.46, 0.1529, 102.0);
} // namespace

BOOST_AUTO_TEST_CASE(ahs_gap_by_hand) {
  // h = l_z - a_0 + z_0 with z_0 = a_0 (1 - cos theta): h = l_z - a_0 cos theta.
  const vx::BoxWingDownwash d(box, vortex);
  BOOST_TEST(d.ahs_gap() == 10.0 - 7.46 * std::cos(0.1529), tt::tolerance(1e-14));
}

BOOST_AUTO_TEST_CASE(chords_of_the_panels) {
  const vx::BoxWingDownwash d(box, vortex);
  // AHS: rectangular. Sides: linear from c_r at z = 0 to c_t at z = l_z (hand values).
  for (double y : {-4.0, 0.0, 3.0}) BOOST_TEST(d.chord(BoxPanel::ahs, y) == 8.5);
  for (BoxPanel side : {BoxPanel::asvs, BoxPanel::apvs}) {
    BOOST_TEST(d.chord(side, 0.0) == 11.0, tt::tolerance(1e-15));
    BOOST_TEST(d.chord(side, 10.0) == 8.5, tt::tolerance(1e-15));
    BOOST_TEST(d.chord(side, 5.0) == 9.75, tt::tolerance(1e-15));
  }
}

BOOST_AUTO_TEST_CASE(lift_per_span_by_hand) {
  const vx::BoxWingDownwash d(box, vortex);
  const double rho = 0.0024, v = 492.0, cla = 1.48, alpha = 0.017;
  // Right below the vortex (y = y_0) the vortex induces no normal velocity on the AHS, so
  // dL/dy = rho V^2 c C_La alpha / 2 = 0.0012 * 492^2 * 8.5 * 1.48 * 0.017 (hand value).
  BOOST_TEST(std::abs(d.epsilon(BoxPanel::ahs, vortex.y0)) < 1e-15);
  BOOST_TEST(d.lift_per_span(BoxPanel::ahs, rho, v, cla, alpha, vortex.y0) ==
                 0.0012 * 492.0 * 492.0 * 8.5 * 1.48 * 0.017, tt::tolerance(1e-13));
  // Elsewhere the induced angle (5.5) adds to alpha, on the local chord (5.9).
  for (double z : {0.0, 4.0, 10.0}) {
    const double expected = 0.5 * rho * v * v * d.chord(BoxPanel::asvs, z) * cla * d.epsilon(BoxPanel::asvs, z);
    BOOST_TEST(d.lift_per_span(BoxPanel::asvs, rho, v, cla, 0.0, z) == expected, tt::tolerance(1e-13));
  }
  // The moment (5.7) is the lift times the arm.
  BOOST_TEST(d.moment_per_span(BoxPanel::ahs, rho, v, cla, alpha, 2.0) ==
                 2.0 * d.lift_per_span(BoxPanel::ahs, rho, v, cla, alpha, 2.0), tt::tolerance(1e-14));
}

BOOST_AUTO_TEST_CASE(lift_per_span_rejects_bad_input) {
  const vx::BoxWingDownwash d(box, vortex);
  WALTERS_CHECK_DOMAIN_ERROR(d.lift_per_span(BoxPanel::ahs, 0.0, 492.0, 1.48, 0.0, 0.0), "Eq. (5.6)", "density rho", "0");
  WALTERS_CHECK_DOMAIN_ERROR(d.lift_per_span(BoxPanel::ahs, 0.0024, 492.0, -1.0, 0.0, 0.0), "Eq. (5.6)", "C_La", "-1");
}

BOOST_AUTO_TEST_SUITE_END()
