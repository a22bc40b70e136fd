#include "walters/vortex/line_vortices.hpp"

#include "../input_checks.hpp"
#include "walters/error.hpp"

#include <cmath>
#include <numbers>
#include <string>

namespace walters::vortex {

CrossflowVelocity induced_velocity(std::span<const LineVortex> vortices, double y, double z,
                                   double x) {
  constexpr const char* eq = "Eq. (3.16)";
  check::finite(eq, "field point y", y);
  check::finite(eq, "field point z", z);
  check::finite(eq, "station x", x);
  CrossflowVelocity sum{0.0, 0.0};
  for (std::size_t i = 0; i < vortices.size(); ++i) {
    const LineVortex& k = vortices[i];
    const auto at = [i] { return "vortices[" + std::to_string(i) + "]"; };
    if (!std::isfinite(k.y) || !std::isfinite(k.z) || !std::isfinite(k.circulation))
      walters::detail::finite_fields(eq, at(), {{"y", k.y}, {"z", k.z}, {"circulation", k.circulation}});
    const double dy = y - k.y, dz = z - k.z;
    const double d = std::hypot(dy, dz);
    if (!(d > 0.0))
      throw domain_error(eq, "field point (y, z) must lie off every vortex line, got distance d = " +
                               format_value(d) + " from " + at());
    const double factor =
        k.circulation / (4.0 * std::numbers::pi * d * d) * (1.0 + x / std::hypot(x, d));
    sum.v += -factor * dz;
    sum.w += factor * dy;
  }
  walters::detail::finite_result(eq, "velocity v", sum.v);
  walters::detail::finite_result(eq, "velocity w", sum.w);
  return sum;
}

double inverse_point_radius(double radius, double a) {
  constexpr const char* eq = "Eq. (3.20)";
  check::positive(eq, "body radius R", radius);
  check::finite(eq, "vortex radius a", a);
  if (!(a > radius))
    throw domain_error(eq, "vortex radius a must exceed the body radius R = " +
                               format_value(radius) + " (vortex outside the body), got " +
                               format_value(a));
  return walters::detail::finite_result(eq, "result of inverse_point_radius", radius * radius / a);
}

std::array<LineVortex, 2> circle_images(const LineVortex& real, double radius) {
  check::finite("Eq. (3.20)", "real.y", real.y);
  check::finite("Eq. (3.20)", "real.z", real.z);
  check::finite("Eq. (3.20)", "real.circulation", real.circulation);
  const double a = std::hypot(real.y, real.z);
  const double r1 = inverse_point_radius(radius, a);
  return {LineVortex{real.y * r1 / a, real.z * r1 / a, -real.circulation},
          LineVortex{0.0, 0.0, real.circulation}};
}

} // namespace walters::vortex
