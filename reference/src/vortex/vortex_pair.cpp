#include "walters/vortex/vortex_pair.hpp"

#include "../input_checks.hpp"
#include "walters/error.hpp"

#include <cmath>
#include <numbers>

namespace walters::vortex {

namespace {
double speed_unchecked(double circulation, double distance, double x) {
  return circulation / (4.0 * std::numbers::pi * distance) * (1.0 + x / std::hypot(x, distance));
}
} // namespace

double semi_infinite_vortex_speed(double circulation, double distance, double x) {
  constexpr const char* eq = "Eq. (3.17)";
  check::finite(eq, "circulation Gamma", circulation);
  check::positive(eq, "distance d", distance);
  check::finite(eq, "station x", x);
  return walters::detail::finite_result(eq, "result of semi_infinite_vortex_speed", speed_unchecked(circulation, distance, x));
}

double pair_downwash(double circulation, double spacing, double x0) {
  constexpr const char* eq = "Eq. (3.17)";
  check::finite(eq, "circulation Gamma0", circulation);
  check::positive(eq, "vortex spacing h", spacing);
  check::finite(eq, "station x0", x0);
  return walters::detail::finite_result(eq, "result of pair_downwash", -speed_unchecked(circulation, spacing, x0));
}

double pair_descent_slope(double circulation, double spacing, double speed, double x) {
  constexpr const char* eq = "Eq. (3.18)";
  check::finite(eq, "circulation Gamma0", circulation);
  check::positive(eq, "vortex spacing h", spacing);
  check::positive(eq, "speed V", speed);
  check::finite(eq, "station x", x);
  return walters::detail::finite_result(eq, "result of pair_descent_slope", -speed_unchecked(circulation, spacing, x) / speed);
}

double pair_descent(double circulation, double spacing, double speed, double x) {
  constexpr const char* eq = "Eq. (3.19)";
  check::finite(eq, "circulation Gamma0", circulation);
  check::positive(eq, "vortex spacing h", spacing);
  check::positive(eq, "speed V", speed);
  check::finite(eq, "station x", x);
  return walters::detail::finite_result(eq, "descent z",
                                        -circulation / (4.0 * std::numbers::pi * spacing * speed) *
                                            ((x - spacing) + std::hypot(x, spacing)));
}

} // namespace walters::vortex
