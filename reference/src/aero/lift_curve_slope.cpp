#include "walters/aero/lift_curve_slope.hpp"

#include "../input_checks.hpp"
#include "walters/error.hpp"

#include <cmath>

namespace walters::aero {

double lift_curve_slope(double aspect_ratio, double m0) {
  constexpr const char* eq = "Eq. (3.1)";
  check::positive(eq, "aspect ratio AR", aspect_ratio);
  check::positive(eq, "two-dimensional slope m0", m0);
  const double k = m0 / std::numbers::pi;
  return walters::detail::finite_result(eq, "result of lift_curve_slope", m0 * aspect_ratio / (aspect_ratio * std::hypot(1.0, k / aspect_ratio) + k));
}

double lift(double density, double speed, double area, double lift_slope, double alpha_rad) {
  constexpr const char* eq = "Eq. (3.2)";
  check::positive(eq, "density rho", density);
  check::non_negative(eq, "speed V", speed);
  check::positive(eq, "area S", area);
  check::positive(eq, "lift-curve slope C_La", lift_slope);
  check::finite(eq, "angle of attack alpha", alpha_rad);
  return walters::detail::finite_result(eq, "result of lift", 0.5 * density * speed * speed * area * lift_slope * alpha_rad);
}

} // namespace walters::aero
