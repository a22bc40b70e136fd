// Worked example of derivations/annular_wing.md: the two ring wings of the towed vehicle
// (Section 5.2.1: aft R = 0.52 m, c = 0.40 m; fore R_F = 0.32 m, c_F = 0.25 m): lift-curve
// slope by strip theory (3.39), lifting line (3.59) and the alternate lifting line, induced
// drag (3.60) and the trailing-vortex position (3.62).
#include "example.hpp"

#include "walters/annular/lifting_line.hpp"
#include "walters/annular/strip_theory.hpp"
#include "walters/annular/trailing_vortex.hpp"
#include "walters/annular/weissinger.hpp"

#include <cmath>
#include <numbers>

WALTERS_EXAMPLE(annular_wing) {
  using walters_examples::expect;
  namespace an = walters::annular;
  constexpr double pi = std::numbers::pi;
  //! [annular_wing]
  struct Ring { const char* name; double R, c; };
  for (const Ring ring : {Ring{"aft ring ", 0.52, 0.40}, Ring{"fore ring", 0.32, 0.25}}) {
    const double A = an::aspect_ratio(ring.R, ring.c); // 2R/c
    out << ring.name << ": A = " << A << ", C_La strip " << an::strip_lift_curve_slope() << ", lifting line "
        << an::lifting_line_lift_curve_slope(A) << ", alternate " << an::alternate_lift_curve_slope(A)
        << " per rad; C_Di/C_L^2 = " << an::induced_drag_factor(A) << "\n";
  }
  out << "trailing vortices at b_a/r = " << an::trailing_vortex_position_ratio() << " (pi/4)\n";
  //! [annular_wing]
  const double A = 2.6;
  expect(std::abs(an::lifting_line_lift_curve_slope(A) - pi * pi * A / (pi / 2 + A)) < 1e-12, "Eq. (3.59)");
  expect(std::abs(an::induced_drag_factor(A) - 1.0 / (2.0 * pi * A)) < 1e-15, "Eq. (3.60): half the planar value");
  expect(std::abs(an::strip_lift_curve_slope() - pi * pi) < 1e-14, "Eq. (3.39)");
}
