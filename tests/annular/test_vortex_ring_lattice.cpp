// Vortex-ring lattice of the ring wing (beyond the thesis): symmetry, limits, convergence.
#include <boost/test/unit_test.hpp>

#include "expect_error.hpp"
#include "walters/annular/lifting_line.hpp"
#include "walters/annular/vortex_ring_lattice.hpp"
#include "walters/annular/weissinger.hpp"

#include <cmath>
#include <numbers>

BOOST_AUTO_TEST_SUITE(test_vortex_ring_lattice)

namespace an = walters::annular;
namespace tt = boost::test_tools;

BOOST_AUTO_TEST_CASE(no_side_force_by_symmetry) {
  const auto s = an::solve_vortex_ring_lattice(1.0, 2, 16);
  BOOST_TEST(std::abs(s.side_to_lift_ratio) < 1e-12);
  BOOST_TEST(s.lift_curve_slope > 0.0);
}

BOOST_AUTO_TEST_CASE(large_aspect_ratio_tends_to_the_lifting_line_results) {
  // AR = 20: the lifting-line slope (3.59) is 9.151 and the alternate formula 9.103; the
  // lattice must lie within 1 % of both (and below strip theory, pi^2 = 9.870).
  const double s = an::solve_vortex_ring_lattice(20.0, 2, 32).lift_curve_slope;
  BOOST_TEST(s == an::lifting_line_lift_curve_slope(20.0), tt::tolerance(0.01));
  BOOST_TEST(s == an::alternate_lift_curve_slope(20.0), tt::tolerance(0.01));
  BOOST_TEST(s < std::numbers::pi * std::numbers::pi);
}

BOOST_AUTO_TEST_CASE(one_chordwise_panel_is_weissingers_three_quarter_chord_method) {
  // N_x = 1 is the 3/4-chord lifting line the alternate formula approximates: within 3 %.
  for (double ar : {1.0 / 3, 1.0, 3.0})
    BOOST_TEST(an::solve_vortex_ring_lattice(ar, 1, 32).lift_curve_slope ==
                   an::alternate_lift_curve_slope(ar), tt::tolerance(0.03));
}

BOOST_AUTO_TEST_CASE(centre_of_pressure_limits) {
  // One chordwise panel: the only bound segment lies at the quarter chord, so x_cp/c = 1/4 to
  // round-off. Two-dimensional limit (AR = 40): the lumped-vortex lattice of a flat plate puts the
  // lift at the quarter chord for any panel count (thin-aerofoil theory), so within 1 % of 1/4.
  BOOST_TEST(an::solve_vortex_ring_lattice(2.6, 1, 32).chordwise_centre == 0.25, tt::tolerance(1e-12));
  BOOST_TEST(an::solve_vortex_ring_lattice(40.0, 8, 32).chordwise_centre == 0.25, tt::tolerance(0.01));
  // Low aspect ratio: the loading moves forward of the quarter chord, as on planar wings of
  // low AR (slender-wing theory puts the lift at the leading edge of a constant-span wing).
  const double low = an::solve_vortex_ring_lattice(0.5, 8, 32).chordwise_centre;
  BOOST_TEST(low < 0.25);
  BOOST_TEST(low > 0.0);
}

BOOST_AUTO_TEST_CASE(converges_with_panel_refinement) {
  // Successive differences shrink under refinement in either direction.
  const double c1 = an::solve_vortex_ring_lattice(1.0, 1, 24).lift_curve_slope;
  const double c2 = an::solve_vortex_ring_lattice(1.0, 2, 24).lift_curve_slope;
  const double c4 = an::solve_vortex_ring_lattice(1.0, 4, 24).lift_curve_slope;
  BOOST_TEST(std::abs(c4 - c2) < 0.5 * std::abs(c2 - c1));
  const double t1 = an::solve_vortex_ring_lattice(1.0, 2, 12).lift_curve_slope;
  const double t2 = an::solve_vortex_ring_lattice(1.0, 2, 24).lift_curve_slope;
  const double t3 = an::solve_vortex_ring_lattice(1.0, 2, 48).lift_curve_slope;
  BOOST_TEST(std::abs(t3 - t2) < 0.5 * std::abs(t2 - t1));
}

BOOST_AUTO_TEST_CASE(trefftz_drag_tends_to_munks_minimum) {
  // Tangency at alpha on a ring asks for a uniform downwash, i.e. the minimum-drag loading:
  // C_Di/C_L^2 -> 1/(2 pi AR), Eq. (3.60)'s factor, as the polygon of facets tends to the circle
  // (the inscribed polygon's excess falls like 1/N^2: about 0.45 % at 32, 0.12 % at 64 facets).
  for (double ar : {1.0 / 3, 1.0, 3.0}) {
    const double munk = an::induced_drag_factor(ar);
    const double k32 = an::solve_vortex_ring_lattice(ar, 2, 32).induced_drag_factor;
    const double k64 = an::solve_vortex_ring_lattice(ar, 1, 64).induced_drag_factor;
    BOOST_TEST(k32 == munk, tt::tolerance(0.006));
    BOOST_TEST(k64 == munk, tt::tolerance(0.0015));
    BOOST_TEST(k64 >= munk);
    BOOST_TEST(k64 < k32);
  }
}

BOOST_AUTO_TEST_CASE(rejects_bad_input) {
  WALTERS_CHECK_DOMAIN_ERROR(an::solve_vortex_ring_lattice(0.0, 2, 16), "Section 3.2.2", "AR", "got 0");
  WALTERS_CHECK_DOMAIN_ERROR(an::solve_vortex_ring_lattice(1.0, 0, 16), "Section 3.2.2", "chordwise", "got 0");
  WALTERS_CHECK_DOMAIN_ERROR(an::solve_vortex_ring_lattice(1.0, 2, 18), "Section 3.2.2", "multiple of 4", "2 x 18");
}

BOOST_AUTO_TEST_SUITE_END()
