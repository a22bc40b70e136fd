// Worked example of derivations/lift_curve_slope.md: Eq. (3.1) at the aspect ratios of the
// Magneplane surfaces (Table 5.1), against its two limits, and the lift (3.2) of the FPHS.
#include "example.hpp"

#include "walters/aero/lift_curve_slope.hpp"

#include <cmath>
#include <iomanip>
#include <numbers>

WALTERS_EXAMPLE(lift_curve_slope) {
  using walters_examples::expect;
  constexpr double pi = std::numbers::pi, m0 = 2.0 * pi;
  //! [lift_curve_slope]
  out << "   AR   Eq.(3.1)  slender pi AR/2  lifting line m0/(1+m0/(pi AR))\n";
  for (double ar : {1.0, 1.75, 2.03, 2.05, 6.0}) {
    const double cla = walters::aero::lift_curve_slope(ar, m0);
    const double slender = pi * ar / 2.0, line = m0 / (1.0 + m0 / (pi * ar));
    out << std::setw(5) << ar << std::setw(10) << cla << std::setw(17) << slender << std::setw(17) << line << '\n';
    expect(cla < slender && cla < line, "Eq. (3.1) lies below both limits");
  }
  // Lift of the FPHS (6 ft x 5.25 ft, AR 1.75) at 2 deg, 492 ft/s, sea-level density (slug/ft^3).
  const double area = 6.0 * 5.25, alpha = 2.0 * pi / 180.0;
  const double cla = walters::aero::lift_curve_slope(1.75, m0);
  const double lift = walters::aero::lift(0.0024, 492.0, area, cla, alpha);
  out << "FPHS lift at 2 deg, 492 ft/s: " << lift << " lbf\n";
  //! [lift_curve_slope]
  // Independent: the rationalised form m0 (sqrt(AR^2 + k^2) - k) / AR, k = m0 / pi.
  const double k = m0 / pi;
  expect(std::abs(cla - m0 * (std::sqrt(1.75 * 1.75 + k * k) - k) / 1.75) < 1e-13, "rationalised form");
  expect(std::abs(lift - 0.5 * 0.0024 * 492.0 * 492.0 * area * cla * alpha) < 1e-9 * lift, "Eq. (3.2)");
}
