#pragma once
// The six Magneplane lifting surfaces of Table 5.1, recomputed from their printed chords and
// spans (validation/cases/planform.toml): shared by the programs that audit Table 5.1
// and the computations that use it downstream.

#include "planform_case.hpp"

#include "walters/aero/lift_curve_slope.hpp"
#include "walters/aero/planform.hpp"

#include <string>
#include <vector>

namespace walters::audit {

struct MagneplaneSurface {
  int n;            ///< row number of Table 5.1
  std::string wing; ///< FVS, FPHS, ...
  double c_r, c_t, span;
  aero::Mounting mounting;
  double area, aspect_ratio, lift_slope; ///< recomputed (ft², -, 1/rad)
};

inline MagneplaneSurface evaluate_surface(int n, const std::string& wing, double c_r, double c_t,
                                          double span, aero::Mounting m) {
  const double area = aero::trapezoid_area(c_r, c_t, span);
  const double ar = aero::aspect_ratio(span, area, m);
  return {n, wing, c_r, c_t, span, m, area, ar, aero::lift_curve_slope(ar)};
}

/// All six surfaces in Table 5.1 order.
inline std::vector<MagneplaneSurface> magneplane_surfaces() {
  const cli::PlanformTable geometry(WALTERS_CASES_DIR "/planform.toml");
  std::vector<MagneplaneSurface> out;
  for (std::size_t i = 0; i < geometry.size(); ++i)
    out.push_back(evaluate_surface(
        static_cast<int>(geometry.number(i, "n")), geometry.text(i, "wing"),
        geometry.number(i, "root_chord_ft"), geometry.number(i, "tip_chord_ft"),
        geometry.number(i, "span_ft"),
        geometry.text(i, "mounting") == "half" ? aero::Mounting::half_wing : aero::Mounting::full_wing));
  return out;
}

} // namespace walters::audit
