#include "walters/annular/trailing_vortex.hpp"

#include "../input_checks.hpp"
#include "walters/error.hpp"
#include "wing_checks.hpp"

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <boost/math/quadrature/tanh_sinh.hpp>

#include <cmath>
#include <numbers>

namespace walters::annular {

double trailing_vortex_strength(double a0) {
  check::finite("Eq. (3.61)", "circulation amplitude A0", a0);
  return walters::detail::finite_result("Eq. (3.61)", "result of trailing_vortex_strength", 2.0 * a0);
}

double trailing_vortex_strength_by_quadrature(const TwistedWing& wing) {
  detail::check_wing("Eq. (3.61)", wing);
  auto f = [&](double t) { return circulation_derivative(wing, t); };
  return walters::detail::finite_result(
      "Eq. (3.61)", "strength Gamma0",
      boost::math::quadrature::gauss_kronrod<double, 61>::integrate(
          f, -0.5 * std::numbers::pi, 0.5 * std::numbers::pi, 10, 1e-13));
}

double circulation_gradient_y(double a0, double radius, double y) {
  constexpr const char* eq = "Eq. (3.63)";
  check::finite(eq, "circulation amplitude A0", a0);
  check::positive(eq, "radius r", radius);
  check::non_negative(eq, "lateral position y", y);
  if (!(y < radius))
    throw domain_error(eq, "lateral position y must be < r = " + format_value(radius) + ", got " +
                               format_value(y));
  return walters::detail::finite_result(eq, "result of circulation_gradient_y", -(y / radius) * a0 / std::sqrt(radius * radius - y * y));
}

double trailing_vortex_position_ratio() { return 0.25 * std::numbers::pi; }

double trailing_vortex_position_ratio_by_quadrature(const TwistedWing& wing) {
  detail::check_wing("Eq. (3.62)", wing);
  const double r = wing.radius;
  // Upper half: theta = acos(y/r) in (0, pi/2], d theta/dy = -1/sqrt(r^2 - y^2). Boost's
  // two-argument form passes the distance to the nearer end (b - y on the right half), so
  // r^2 - y^2 = (r - y)(r + y) keeps its digits next to the singular end y = r.
  auto dgdy = [&](double y, double yc) {
    const double gap = yc > 0.0 ? yc : r - y;
    const double th = std::acos(y / r);
    return -circulation_derivative(wing, th) / std::sqrt(gap * (r + y));
  };
  static boost::math::quadrature::tanh_sinh<double> ts; // costly to build; reused
  const double num = ts.integrate([&](double y, double yc) { return y * dgdy(y, yc); }, 0.0, r);
  const double den = ts.integrate(dgdy, 0.0, r);
  if (!(std::abs(den) > 0.0))
    throw domain_error("Eq. (3.62)", "net shed circulation of the half ring must be non-zero, got " +
                                         format_value(den));
  return walters::detail::finite_result("Eq. (3.62)", "position ratio b_a/r", num / den / r);
}

} // namespace walters::annular
