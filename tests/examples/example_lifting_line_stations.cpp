// Worked example of derivations/lifting_line_stations.md: how C_L and y0/s of the FPHS
// rectangle (AR 1.75) settle as the number of collocation stations grows.
#include "example.hpp"

#include "walters/aero/lifting_line.hpp"
#include "walters/aero/rectangular_lifting_line.hpp"

#include <cmath>
#include <iomanip>

WALTERS_EXAMPLE(lifting_line_stations) {
  using walters_examples::expect;
  namespace aero = walters::aero;
  //! [lifting_line_stations]
  out << " stations   C_L/alpha   y0/s\n";
  double cl4 = 0.0, cl64 = 0.0;
  for (int n : {1, 2, 4, 8, 16, 64}) {
    const auto sol = aero::rectangular_wing_coefficients(1.75, 1.0, n);
    const double cl = aero::rectangular_wing_lift_coefficient(sol);
    out << std::setw(9) << n << std::setw(12) << cl << std::setw(11) << aero::spanwise_lift_location(sol) << "\n";
    if (n == 4) cl4 = cl;
    if (n == 64) cl64 = cl;
  }
  out << "four stations (the thesis's choice) are within " << std::setprecision(2)
      << 100.0 * std::abs(cl4 - cl64) / cl64 << " % of 64 in C_L\n";
  //! [lifting_line_stations]
  expect(std::abs(cl4 - cl64) < 0.01 * cl64, "four stations within 1 %");
}
