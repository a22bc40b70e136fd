#pragma once
// The Magneplane's lumped lift-curve slope under each aerodynamic model (aero.model =
// empirical | lifting-line | vortex-lattice), shared by aero_models.cpp and ride_quality.cpp:
// the simulation's C_La = 4 (Section 5.1.1) scaled by the ratio of the area-weighted Table 5.1
// surface slopes under the model to those of Eq. (3.1). Planforms: unswept quarter-chord line;
// lattices 12x12 and 24x24 per half wing, extrapolated to zero panel size (first order).

#include "audit.hpp"
#include "planform_case.hpp"

#include "walters/aero/lift_curve_slope.hpp"
#include "walters/aero/monoplane.hpp"
#include "walters/aero/planform.hpp"
#include "walters/aero/vortex_lattice.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <string>

namespace slope_models {

inline const std::array<std::string, 3> names{"empirical", "lifting-line", "vortex-lattice"};
inline const std::array<int, 2> planform_levels{12, 24};

struct Scales {
  double scale[3]{};        // C_La multiplier per model (empirical = 1)
  double worst_change = 0;  // largest relative change of a surface slope from the 24x24 lattice
  std::string note;         // each surface's slopes
  std::map<int, std::array<double, 3>> surface_slope; // per rad, by Table 5.1 row n, per model
};

inline Scales maglev_slope_scales() {
  namespace aero = walters::aero;
  const auto fmt = [](double v) { return walters::audit::format_number(v, 4); };
  const walters::cli::PlanformTable geometry(WALTERS_CASES_DIR "/planform.toml");
  double weighted[3]{};
  Scales out;
  for (std::size_t i = 0; i < geometry.size(); ++i) {
    const bool half = geometry.text(i, "mounting") == "half";
    const double cr = geometry.number(i, "root_chord_ft"), ct = geometry.number(i, "tip_chord_ft"), span = geometry.number(i, "span_ft");
    const double area = aero::trapezoid_area(cr, ct, span);
    const double ar = aero::aspect_ratio(span, area, half ? aero::Mounting::half_wing : aero::Mounting::full_wing);
    const double a31 = aero::lift_curve_slope(ar);
    const double all = aero::trapezoidal_wing_lift_coefficient(ar, aero::trapezoidal_wing_coefficients(ar, ct / cr, 1.0, 4));
    const auto pf = aero::unswept_quarter_chord_planform(cr, ct, half ? span : span / 2.0);
    const auto coarse = aero::vortex_lattice(pf, planform_levels[0], planform_levels[0]);
    const auto fine = aero::vortex_lattice(pf, planform_levels[1], planform_levels[1]);
    const double avl = 2.0 * fine.lift_slope - coarse.lift_slope;
    out.worst_change = std::max(out.worst_change, std::abs(avl - fine.lift_slope) / avl);
    out.surface_slope[static_cast<int>(geometry.number(i, "n"))] = {a31, all, avl};
    weighted[0] += area * a31;
    weighted[1] += area * all;
    weighted[2] += area * avl;
    out.note += geometry.text(i, "wing") + " AR " + walters::audit::format_number(ar, 3) + ": Eq. (3.1) " + fmt(a31) + ", lifting line " +
                fmt(all) + ", lattice " + fmt(avl) + " (24x24: " + fmt(fine.lift_slope) + "); ";
  }
  for (int m = 0; m < 3; ++m) out.scale[m] = weighted[m] / weighted[0];
  return out;
}

} // namespace slope_models
