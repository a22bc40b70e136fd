// Worked example of derivations/vortex_lattice.md: the vortex lattice on the FPHS rectangle
// (c = 6 ft, s = 5.25 ft) against Eq. (3.1) and the four-station lifting line.
#include "example.hpp"

#include "walters/aero/lift_curve_slope.hpp"
#include "walters/aero/lifting_line.hpp"
#include "walters/aero/rectangular_lifting_line.hpp"
#include "walters/aero/vortex_lattice.hpp"

#include <cmath>

WALTERS_EXAMPLE(vortex_lattice) {
  using walters_examples::expect;
  namespace aero = walters::aero;
  //! [vortex_lattice]
  const auto planform = aero::unswept_quarter_chord_planform(6.0, 6.0, 5.25);
  const aero::VortexLatticeResult vl = aero::vortex_lattice(planform, 8, 16);
  const auto ll = aero::rectangular_wing_coefficients(vl.aspect_ratio, 1.0);
  out << "AR = " << vl.aspect_ratio << " (" << vl.panels << " panels on the half)\n"
      << "C_La: vortex lattice " << vl.lift_slope << ", Eq. (3.1) " << aero::lift_curve_slope(vl.aspect_ratio)
      << ", lifting line " << aero::rectangular_wing_lift_coefficient(ll) << " per rad\n"
      << "y_cp/s: vortex lattice " << vl.spanwise_centre << ", lifting line " << aero::spanwise_lift_location(ll) << "\n";
  //! [vortex_lattice]
  expect(std::abs(vl.aspect_ratio - 1.75) < 1e-12, "reflected AR");
  expect(std::abs(vl.lift_slope / aero::lift_curve_slope(1.75) - 1.0) < 0.1, "lattice within 10 % of Eq. (3.1)");
}
