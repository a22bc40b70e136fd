#include "walters/vortex/full_wing_body.hpp"

#include "../input_checks.hpp"
#include "walters/error.hpp"
#include "walters/vortex/line_vortices.hpp"

#include <boost/numeric/odeint.hpp>

#include <array>
#include <cmath>
#include <numbers>

namespace walters::vortex {

namespace {

constexpr const char* eq33 = "Eq. (3.33)";

void check_state(const char* eq, double abar, double theta) {
  check::finite(eq, "vortex radius abar", abar);
  check::finite(eq, "angle theta", theta);
  if (!(abar > 1.0))
    throw domain_error(eq, "vortex radius abar = a/R must be > 1 (vortex outside the body), got " +
                               format_value(abar));
  if (!(std::abs(theta) < std::numbers::pi / 2))
    throw domain_error(eq, "angle theta must satisfy |theta| < pi/2 (vortices apart), got " +
                               format_value(theta));
}

double ubar(double nu, double d, double xbar) { return nu / d * (1.0 + xbar / std::hypot(xbar, d)); }

} // namespace

FullWingDistances full_wing_distances(double abar, double theta) {
  check_state("Eq. (3.32)", abar, theta);
  const double d1 = (abar * abar - 1.0) / abar;
  const double c = std::cos(theta);
  const double d2 = std::sqrt(d1 * d1 + 4.0 * c * c);
  const FullWingDistances out{d1, d2, 2.0 * abar * c, d1 / d2 * std::sin(theta),
                              (abar + 1.0 / abar) * c / d2};
  for (const double v : {out.d1, out.d2, out.d3, out.sin_phi, out.cos_phi})
    walters::detail::finite_result("Eq. (3.32)", "distance (abar overflows)", v);
  return out;
}

PathRates full_wing_rates_printed(double nu, double abar, double theta, double xbar) {
  check::finite(eq33, "strength nu", nu);
  check::finite(eq33, "station xbar", xbar);
  check_state(eq33, abar, theta);
  const FullWingDistances g = full_wing_distances(abar, theta);
  const double u1 = ubar(nu, g.d1, xbar), u2 = ubar(nu, g.d2, xbar), u3 = ubar(nu, g.d3, xbar);
  const double phi = std::atan2(g.sin_phi, g.cos_phi);
  PathRates r{};
  r.dz = -u1 * std::cos(theta) + u2 * g.cos_phi - u3;
  r.dy = -u1 * std::sin(theta) + u2 * g.sin_phi;
  r.dabar = -u2 * std::sin(theta - phi) + u3 * std::sin(theta);
  r.dtheta = (u1 - u2 * std::cos(theta - phi) + u3 * std::cos(theta)) / abar;
  for (const double v : {r.dabar, r.dtheta, r.dy, r.dz}) walters::detail::finite_result(eq33, "rate", v);
  return r;
}

PathRates full_wing_rates(double nu, double abar, double theta, double xbar) {
  check::finite(eq33, "strength nu", nu);
  check::finite(eq33, "station xbar", xbar);
  check_state(eq33, abar, theta);
  const double gamma = 4.0 * std::numbers::pi * nu; // circulation in units of R V
  const double c = std::cos(theta), s = std::sin(theta);
  const LineVortex starboard{abar * c, abar * s, gamma};
  const LineVortex port{-abar * c, abar * s, -gamma};
  const auto own = circle_images(starboard, 1.0);
  const auto other = circle_images(port, 1.0);
  const std::array<LineVortex, 5> inducing{port, own[0], own[1], other[0], other[1]};
  const CrossflowVelocity u = induced_velocity(inducing, starboard.y, starboard.z, xbar);
  const PathRates r{u.v * c + u.w * s, (-u.v * s + u.w * c) / abar, u.v, u.w};
  for (const double v : {r.dabar, r.dtheta, r.dy, r.dz}) walters::detail::finite_result(eq33, "rate", v);
  return r;
}

PolarPosition full_wing_path(double nu, PolarPosition start, double xbar0, double xbar,
                             double tolerance) {
  namespace odeint = boost::numeric::odeint;
  check::finite(eq33, "strength nu", nu);
  check_state(eq33, start.abar, start.theta);
  check::finite(eq33, "start xbar0", xbar0);
  check::finite(eq33, "station xbar", xbar);
  // Below ~1e-15 (relative) the adaptive stepper cannot meet the target and never finishes.
  if (!(tolerance >= 1e-15 && tolerance < 1.0))
    throw domain_error(eq33, "tolerance must be in [1e-15, 1), got " + format_value(tolerance));
  if (!(xbar > xbar0))
    throw domain_error(eq33, "end station xbar must exceed the start " + format_value(xbar0) +
                                 ", got " + format_value(xbar));
  using state = std::array<double, 2>;
  state s{start.abar, start.theta};
  auto system = [nu](const state& q, state& dq, double x) {
    const PathRates r = full_wing_rates(nu, q[0], q[1], x);
    dq[0] = r.dabar;
    dq[1] = r.dtheta;
  };
  auto stepper = odeint::make_controlled(tolerance, tolerance, odeint::runge_kutta_dopri5<state>());
  odeint::integrate_adaptive(stepper, system, s, xbar0, xbar, (xbar - xbar0) / 100.0);
  return {walters::detail::finite_result(eq33, "final abar", s[0]), walters::detail::finite_result(eq33, "final theta", s[1])};
}

} // namespace walters::vortex
