#include "walters/annular/lifting_line.hpp"

#include "../input_checks.hpp"
#include "walters/error.hpp"

#include <cmath>

namespace walters::annular {

double aspect_ratio(double radius, double chord) {
  constexpr const char* eq = "Eq. (3.59)";
  check::positive(eq, "radius r", radius);
  check::positive(eq, "chord c", chord);
  return walters::detail::finite_result(eq, "result of aspect_ratio", 2.0 * radius / chord);
}

double circulation_amplitude(double speed, double radius, double chord, double alpha_rad,
                             double m0) {
  constexpr const char* eq = "Eq. (3.58)";
  check::non_negative(eq, "speed V", speed);
  check::positive(eq, "radius r", radius);
  check::positive(eq, "chord c", chord);
  check::finite(eq, "angle of attack alpha", alpha_rad);
  check::positive(eq, "section slope m0", m0);
  return walters::detail::finite_result(eq, "result of circulation_amplitude", 0.5 * speed * chord * m0 * alpha_rad / (1.0 + m0 * chord / (8.0 * radius)));
}

double circulation(double speed, double radius, double chord, double alpha_rad, double theta_rad,
                   double m0) {
  check::finite("Eq. (3.58)", "polar angle theta", theta_rad);
  return walters::detail::finite_result("Eq. (3.58)", "result of circulation", circulation_amplitude(speed, radius, chord, alpha_rad, m0) * std::sin(theta_rad));
}

double lifting_line_lift_curve_slope(double aspect_ratio, double m0) {
  constexpr const char* eq = "Eq. (3.59)";
  check::positive(eq, "aspect ratio AR", aspect_ratio);
  check::positive(eq, "section slope m0", m0);
  return walters::detail::finite_result(eq, "result of lifting_line_lift_curve_slope", 0.5 * std::numbers::pi * m0 / (1.0 + m0 / (4.0 * aspect_ratio)));
}

double lifting_line_lift_coefficient(double aspect_ratio, double alpha_rad, double m0) {
  check::finite("Eq. (3.59)", "angle of attack alpha", alpha_rad);
  return walters::detail::finite_result("Eq. (3.59)", "result of lifting_line_lift_coefficient", lifting_line_lift_curve_slope(aspect_ratio, m0) * alpha_rad);
}

double induced_drag_factor(double aspect_ratio) {
  check::positive("Eq. (3.60)", "aspect ratio AR", aspect_ratio);
  return walters::detail::finite_result("Eq. (3.60)", "result of induced_drag_factor", 1.0 / (2.0 * std::numbers::pi * aspect_ratio));
}

double lifting_line_induced_drag_coefficient(double aspect_ratio, double alpha_rad, double m0) {
  constexpr const char* eq = "Eq. (3.60)";
  check::positive(eq, "aspect ratio AR", aspect_ratio);
  check::finite(eq, "angle of attack alpha", alpha_rad);
  check::positive(eq, "section slope m0", m0);
  const double cl = lifting_line_lift_coefficient(aspect_ratio, alpha_rad, m0);
  return walters::detail::finite_result(eq, "result of lifting_line_induced_drag_coefficient", induced_drag_factor(aspect_ratio) * cl * cl);
}

} // namespace walters::annular
