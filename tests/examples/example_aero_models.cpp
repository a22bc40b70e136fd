// Worked example of derivations/aero_models.md: how much a lifting-surface model changes the
// lift-curve slope of two Magneplane surfaces against Eq. (3.1).
#include "example.hpp"

#include "walters/aero/lift_curve_slope.hpp"
#include "walters/aero/vortex_lattice.hpp"

#include <cmath>

WALTERS_EXAMPLE(aero_models) {
  using walters_examples::expect;
  namespace aero = walters::aero;
  //! [aero_models]
  struct Surface { const char* name; double c_r, c_t, s; };
  for (const Surface& w : {Surface{"FPHS", 6.0, 6.0, 5.25}, Surface{"APVS", 11.0, 8.5, 10.0}}) {
    const auto vl = aero::vortex_lattice(aero::unswept_quarter_chord_planform(w.c_r, w.c_t, w.s), 8, 16);
    const double helmbold = aero::lift_curve_slope(vl.aspect_ratio);
    out << w.name << ": AR " << vl.aspect_ratio << ", lattice " << vl.lift_slope << ", Eq. (3.1) " << helmbold
        << " per rad, ratio " << vl.lift_slope / helmbold << "\n";
    expect(std::abs(vl.lift_slope / helmbold - 1.0) < 0.1, "lattice within 10 % of Eq. (3.1)");
  }
  //! [aero_models]
}
