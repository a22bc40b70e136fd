// Worked example of derivations/table_5_1.md: area, reflected aspect ratio and lift-curve
// slope (3.1) of the six Magneplane surfaces from their printed chords and spans.
#include "example.hpp"

#include "walters/aero/lift_curve_slope.hpp"
#include "walters/aero/planform.hpp"

#include <cmath>
#include <iomanip>

WALTERS_EXAMPLE(table_5_1) {
  using walters_examples::expect;
  namespace aero = walters::aero;
  //! [table_5_1]
  struct Surface { const char* name; double c_r, c_t, span; aero::Mounting mounting; };
  const Surface rows[] = {{"FVS ", 10.2, 8.5, 9.5, aero::Mounting::half_wing},
                          {"FPHS", 6.0, 6.0, 5.25, aero::Mounting::half_wing},
                          {"APVS", 11.0, 8.5, 10.0, aero::Mounting::half_wing},
                          {"AHS ", 8.5, 8.5, 8.5, aero::Mounting::full_wing}};
  out << "surface   S (ft^2)   AR      C_La (per rad)\n";
  for (const Surface& r : rows) {
    const double S = aero::trapezoid_area(r.c_r, r.c_t, r.span);
    const double ar = aero::aspect_ratio(r.span, S, r.mounting);
    out << r.name << std::setw(12) << S << std::setw(9) << ar << std::setw(12) << aero::lift_curve_slope(ar) << "\n";
    const double expected = r.mounting == aero::Mounting::half_wing ? 2.0 * r.span * r.span / S : r.span * r.span / S;
    expect(std::abs(ar - expected) < 1e-12, "reflection rule");
  }
  //! [table_5_1]
}
