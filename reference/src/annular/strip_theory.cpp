#include "walters/annular/strip_theory.hpp"

#include "../input_checks.hpp"
#include "walters/error.hpp"

#include <cmath>

namespace walters::annular {

double strip_virtual_angle(double alpha_rad, double theta_rad) {
  constexpr const char* eq = "Eq. (3.37)";
  check::in_open(eq, "angle of attack alpha", alpha_rad, -std::numbers::pi / 2, std::numbers::pi / 2);
  check::finite(eq, "strip angle theta", theta_rad);
  return walters::detail::finite_result(eq, "result of strip_virtual_angle", std::atan(std::tan(alpha_rad) * std::sin(theta_rad)));
}

double strip_lift(double density, double speed, double radius, double chord, double alpha_rad,
                  double m0) {
  constexpr const char* eq = "Eq. (3.37)";
  check::positive(eq, "density rho", density);
  check::non_negative(eq, "speed V", speed);
  check::positive(eq, "radius r", radius);
  check::positive(eq, "chord c", chord);
  check::finite(eq, "angle of attack alpha", alpha_rad);
  check::positive(eq, "section slope m0", m0);
  return walters::detail::finite_result(eq, "result of strip_lift", 0.5 * std::numbers::pi * m0 * density * speed * speed * chord * radius * alpha_rad);
}

double lift_coefficient(double lift, double density, double speed, double radius, double chord) {
  constexpr const char* eq = "Eq. (3.38)";
  check::finite(eq, "lift L", lift);
  check::positive(eq, "density rho", density);
  check::positive(eq, "speed V", speed);
  check::positive(eq, "radius r", radius);
  check::positive(eq, "chord c", chord);
  return walters::detail::finite_result(eq, "result of lift_coefficient", lift / (0.5 * density * speed * speed * 2.0 * radius * chord));
}

double strip_lift_curve_slope(double m0) {
  check::positive("Eq. (3.39)", "section slope m0", m0);
  return walters::detail::finite_result("Eq. (3.39)", "result of strip_lift_curve_slope", 0.5 * std::numbers::pi * m0);
}

double strip_lift_coefficient(double alpha_rad, double m0) {
  constexpr const char* eq = "Eq. (3.39)";
  check::finite(eq, "angle of attack alpha", alpha_rad);
  check::positive(eq, "section slope m0", m0);
  return walters::detail::finite_result(eq, "result of strip_lift_coefficient", strip_lift_curve_slope(m0) * alpha_rad);
}

} // namespace walters::annular
