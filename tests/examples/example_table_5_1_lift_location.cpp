// Worked example of derivations/table_5_1_lift_location.md: y0/s of a Table 5.1 half wing by
// the four-station lifting line, for the FPHS rectangle (3.9) and the FVS trapezoid (3.15).
#include "example.hpp"

#include "walters/aero/lifting_line.hpp"
#include "walters/aero/monoplane.hpp"
#include "walters/aero/rectangular_lifting_line.hpp"

#include <cmath>

WALTERS_EXAMPLE(table_5_1_lift_location) {
  using walters_examples::expect;
  namespace aero = walters::aero;
  //! [table_5_1_lift_location]
  // FPHS: rectangle 6 ft x 5.25 ft, reflected AR = 2 s / c = 1.75.
  const auto rect = aero::rectangular_wing_coefficients(1.75, 1.0);
  out << "FPHS y0/s = " << aero::spanwise_lift_location(rect) << "\n";
  // FVS: trapezoid c_r = 10.2, c_t = 8.5, s = 9.5 ft, reflected AR = 2 s^2 / S.
  const double S = 0.5 * (10.2 + 8.5) * 9.5, ar = 2.0 * 9.5 * 9.5 / S, taper = 8.5 / 10.2;
  const auto trap = aero::trapezoidal_wing_coefficients(ar, taper, 1.0);
  out << "FVS  AR = " << ar << ", taper = " << taper << ", y0/s = "
      << aero::trapezoidal_wing_lift_location_as_printed(taper, trap) << " (Eq. 3.15 as printed), "
      << aero::spanwise_lift_location(trap) << " (centroid)\n";
  //! [table_5_1_lift_location]
  // Independent: elliptic loading has its centroid at 4 / (3 pi); a finite rectangle lies outboard.
  expect(aero::spanwise_lift_location(rect) > 4.0 / (3.0 * 3.141592653589793), "rectangle outboard of elliptic");
}
