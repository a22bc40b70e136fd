#include "walters/vortex/half_wing_body.hpp"

#include "../input_checks.hpp"
#include "walters/error.hpp"
#include "walters/vortex/line_vortices.hpp"

#include <boost/numeric/odeint.hpp>

#include <array>
#include <cmath>
#include <numbers>

namespace walters::vortex {

namespace {

constexpr const char* eq31 = "Eq. (3.31)";

double check_abar(double abar) {
  check::finite(eq31, "vortex radius abar", abar);
  if (!(abar > 1.0))
    throw domain_error(eq31, "vortex radius abar = a/R must be > 1 (vortex outside the body), got " +
                                 format_value(abar));
  return abar;
}

// One image term, (1/d)(1 + x / sqrt(x^2 + d^2)), lengths in units of R.
double term(double d, double xbar) { return (1.0 + xbar / std::hypot(xbar, d)) / d; }

double rate_unchecked(double nu, double abar, double xbar) {
  const double d1 = (abar * abar - 1.0) / abar, d2 = abar;
  return nu / abar * (term(d1, xbar) - term(d2, xbar));
}

double primitive(double d, double xbar) { return (xbar + std::hypot(xbar, d)) / d; }

} // namespace

ImageSpeeds half_wing_image_speeds(double circulation, double radius, double a, double x) {
  constexpr const char* eq = "Eq. (3.22)";
  check::finite(eq, "circulation Gamma0", circulation);
  check::positive(eq, "body radius R", radius);
  check::finite(eq, "vortex radius a", a);
  check::finite(eq, "station x", x);
  if (!(a > radius))
    throw domain_error(eq, "vortex radius a must exceed the body radius R = " + format_value(radius) +
                               " (vortex outside the body), got " + format_value(a));
  const double d1 = (a * a - radius * radius) / a;
  const double k = circulation / (4.0 * std::numbers::pi);
  return {walters::detail::finite_result(eq, "speed u1", k / d1 * (1.0 + x / std::hypot(x, d1))),
          walters::detail::finite_result(eq, "speed u2", k / a * (1.0 + x / std::hypot(x, a)))};
}

HalfWingSlopes half_wing_slopes(double circulation, double radius, double speed, double a,
                                double theta, double x) {
  constexpr const char* eq = "Eq. (3.29)";
  check::positive(eq, "speed V", speed);
  check::finite(eq, "angle theta", theta);
  const ImageSpeeds u = half_wing_image_speeds(circulation, radius, a, x);
  const double du = u.u1 - u.u2;
  return {walters::detail::finite_result(eq, "slope dy/dx", du * std::cos(theta) / speed),
          walters::detail::finite_result(eq, "slope dz/dx", -du * std::sin(theta) / speed), 0.0,
          walters::detail::finite_result(eq, "rate dtheta/dx", du / (a * speed))};
}

double nondimensional_strength(double circulation, double radius, double speed) {
  check::finite(eq31, "circulation Gamma0", circulation);
  check::positive(eq31, "body radius R", radius);
  check::positive(eq31, "speed V", speed);
  return walters::detail::finite_result(eq31, "result of nondimensional_strength", circulation / (4.0 * std::numbers::pi * radius * speed));
}

double half_wing_theta_rate(double nu, double abar, double xbar) {
  check::finite(eq31, "strength nu", nu);
  check_abar(abar);
  check::finite(eq31, "station xbar", xbar);
  return walters::detail::finite_result(eq31, "result of half_wing_theta_rate", rate_unchecked(nu, abar, xbar));
}

double half_wing_theta_closed_form(double nu, double abar, double theta0, double xbar0,
                                   double xbar) {
  check::finite(eq31, "strength nu", nu);
  check_abar(abar);
  check::finite(eq31, "initial angle theta0", theta0);
  check::finite(eq31, "start xbar0", xbar0);
  check::finite(eq31, "station xbar", xbar);
  const double d1 = (abar * abar - 1.0) / abar, d2 = abar;
  const double bracket = (primitive(d1, xbar) - primitive(d1, xbar0)) -
                         (primitive(d2, xbar) - primitive(d2, xbar0));
  return walters::detail::finite_result(eq31, "result of half_wing_theta_closed_form", theta0 + nu / abar * bracket);
}

double half_wing_theta_adaptive(double nu, double abar, double theta0, double xbar0, double xbar,
                                double tolerance) {
  namespace odeint = boost::numeric::odeint;
  check::finite(eq31, "strength nu", nu);
  check_abar(abar);
  check::finite(eq31, "initial angle theta0", theta0);
  check::finite(eq31, "start xbar0", xbar0);
  check::finite(eq31, "station xbar", xbar);
  // Below ~1e-15 (relative) the adaptive stepper cannot meet the target and never finishes.
  if (!(tolerance >= 1e-15 && tolerance < 1.0))
    throw domain_error(eq31, "tolerance must be in [1e-15, 1), got " + format_value(tolerance));
  if (!(xbar > xbar0))
    throw domain_error(eq31, "end station xbar must exceed the start " + format_value(xbar0) +
                                 ", got " + format_value(xbar));
  using state = std::array<double, 1>;
  state th{theta0};
  auto system = [nu, abar](const state&, state& dth, double x) {
    dth[0] = rate_unchecked(nu, abar, x);
  };
  auto stepper = odeint::make_controlled(tolerance, tolerance, odeint::runge_kutta_dopri5<state>());
  odeint::integrate_adaptive(stepper, system, th, xbar0, xbar, (xbar - xbar0) / 100.0);
  return walters::detail::finite_result(eq31, "result of half_wing_theta_adaptive", th[0]);
}

} // namespace walters::vortex
