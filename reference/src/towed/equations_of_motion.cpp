#include "walters/towed/equations_of_motion.hpp"

#include "towed_checks.hpp"
#include "walters/error.hpp"

#include <cmath>
#include <string>

namespace walters::towed {

namespace {

double b_minus_b1(const MassProperties& body, const char* equation) {
  const double b1 = body.B_A + body.m_A * body.c1 * body.c3;
  const double d = body.B - b1;
  if (!(std::abs(d) > 1e-12 * body.B))
    throw domain_error(equation, "B - B1 = B - (B_A + m_A c1 c3) must be non-zero (singular "
                                 "inertia combination), got B = " +
                                     format_value(body.B) + ", B1 = " + format_value(b1));
  return d;
}

// Accelerations delta_ddot and q_dot from the two moment equations, given P (complete-body
// moment about the CG) and Q (aft-body moment about the hinge including spring and gravity).
void moment_balance(const MassProperties& body, double P, double Q, const char* eq,
                    double& delta_ddot, double& q_dot) {
  const double b1 = body.B_A + body.m_A * body.c1 * body.c3;
  delta_ddot = (body.B_A * P - body.B * Q) / (b_minus_b1(body, eq) * body.B_A);
  q_dot = (P + b1 * delta_ddot) / body.B;
}

} // namespace

void check_mass_properties(const MassProperties& body, const char* equation) {
  check::positive(equation, "vehicle mass m", body.m);
  check::positive(equation, "aft body mass m_A", body.m_A);
  if (!(body.m_A < body.m))
    throw domain_error(equation, "aft body mass m_A must be below the vehicle mass m = " +
                                     format_value(body.m) + ", got " + format_value(body.m_A));
  check::positive(equation, "pitch inertia B", body.B);
  check::positive(equation, "aft body inertia B_A", body.B_A);
  check::finite(equation, "offset c1", body.c1);
  check::finite(equation, "offset c2", body.c2);
  check::finite(equation, "offset c3", body.c3);
  b_minus_b1(body, equation);
}

double net_aft_inertia(const MassProperties& body) {
  constexpr const char* eq = "Eq. (3.67)";
  check::positive(eq, "aft body mass m_A", body.m_A);
  check::positive(eq, "aft body inertia B_A", body.B_A);
  check::finite(eq, "offset c1", body.c1);
  check::finite(eq, "offset c3", body.c3);
  return walters::detail::finite_result(eq, "net aft inertia B1",
                                        body.B_A + body.m_A * body.c1 * body.c3);
}

namespace {
// Arguments shared by the rate and trim functions of Eqs. (3.65)-(3.74).
void check_rate_inputs(const MassProperties& body, const Cable& cable, double k, double g,
                       const char* eq) {
  check_mass_properties(body, eq);
  check::positive(eq, "spring stiffness k", k);
  check::positive(eq, "gravity g", g);
  check::non_negative(eq, "tow force F", cable.F);
  check::finite(eq, "cable angle gamma", cable.gamma);
}
} // namespace

State nonlinear_rates(const MassProperties& body, const Cable& cable, double k, const State& x,
                      const Loads& loads, double g) {
  constexpr const char* eq = "Eq. (3.65)-(3.68)";
  check_rate_inputs(body, cable, k, g, eq);
  detail::check_state(eq, x);
  detail::check_loads(eq, loads);
  const double u = x(0), q = x(3), th = x(2), de = x(4);
  const double P = loads.M - body.c2 * cable.F * std::sin(th + cable.gamma);
  const double Q = loads.M_A + k * de + body.m_A * body.c3 * g;
  double dd = 0.0, qd = 0.0;
  moment_balance(body, P, Q, eq, dd, qd);
  State r;
  r(0) = (loads.X + cable.F * std::cos(th + cable.gamma) - body.m * g * std::sin(th)) / body.m;
  r(1) = u * q +
         (loads.Z + cable.F * std::sin(th + cable.gamma) + body.m * g * std::cos(th) +
          body.m_A * body.c3 * dd) /
             body.m;
  r(2) = q;
  r(3) = qd;
  r(4) = x(5);
  r(5) = dd;
  return detail::check_rates(eq, r);
}

State small_angle_rates(const MassProperties& body, const Cable& cable, double k, const State& x,
                        const Loads& loads, double g) {
  constexpr const char* eq = "Eq. (3.65)-(3.68), small angle, c2 = 0";
  check_rate_inputs(body, cable, k, g, eq);
  detail::check_state(eq, x);
  detail::check_loads(eq, loads);
  const double u = x(0), q = x(3), th = x(2), de = x(4);
  const double sg = std::sin(cable.gamma), cg = std::cos(cable.gamma);
  const double Q = loads.M_A + k * de + body.m_A * body.c3 * g;
  double dd = 0.0, qd = 0.0;
  moment_balance(body, loads.M, Q, eq, dd, qd);
  State r;
  r(0) = (loads.X + cable.F * (cg - th * sg) - body.m * g * th) / body.m;
  r(1) = u * q + (loads.Z + cable.F * (sg + th * cg) + body.m * g + body.m_A * body.c3 * dd) / body.m;
  r(2) = q;
  r(3) = qd;
  r(4) = x(5);
  r(5) = dd;
  return detail::check_rates(eq, r);
}

Loads trim_loads(const MassProperties& body, const Cable& cable, double k, double theta0,
                 double delta0, double g) {
  constexpr const char* eq = "Section 3.3.1 trim conditions";
  check_rate_inputs(body, cable, k, g, eq);
  check::finite(eq, "trim pitch theta0", theta0);
  check::finite(eq, "trim deflection delta0", delta0);
  const double a = theta0 + cable.gamma;
  const Loads l{body.m * g * std::sin(theta0) - cable.F * std::cos(a),
          -cable.F * std::sin(a) - body.m * g * std::cos(theta0), body.c2 * cable.F * std::sin(a),
          -k * delta0 - body.m_A * body.c3 * g};
  for (const double v : {l.X, l.Z, l.M, l.M_A}) walters::detail::finite_result(eq, "trim load", v);
  return l;
}

Cable cable_from_lift_and_drag(double lift, double drag, double mass, double g) {
  constexpr const char* eq = "Section 3.3.1 trim conditions";
  check::finite(eq, "steady lift L_v", lift);
  check::positive(eq, "steady drag D_v", drag);
  check::positive(eq, "vehicle mass m", mass);
  check::positive(eq, "gravity g", g);
  const double fs = lift - mass * g;
  return {walters::detail::finite_result(eq, "tow force F", std::hypot(fs, drag)),
          std::atan2(fs, drag)};
}

double deflection_acceleration(const MassProperties& body, double k, double M, double M_A,
                               double delta) {
  constexpr const char* eq = "Section 3.3.1 G";
  check_mass_properties(body, eq);
  check::positive(eq, "spring stiffness k", k);
  check::finite(eq, "moment M", M);
  check::finite(eq, "aft moment M_A", M_A);
  check::finite(eq, "deflection delta", delta);
  return walters::detail::finite_result(
      eq, "deflection acceleration G",
      (body.B_A * M - body.B * (M_A + k * delta)) / (b_minus_b1(body, eq) * body.B_A));
}

State linear_rates(const MassProperties& body, const SteadyFlight& flight, double k,
                   const State& x, const Loads& loads) {
  constexpr const char* eq = "Eq. (3.69)-(3.74)";
  check_mass_properties(body, eq);
  check::positive(eq, "spring stiffness k", k);
  check::positive(eq, "trim speed u0", flight.u0);
  check::finite(eq, "steady lift L_v", flight.L_v);
  check::finite(eq, "steady drag D_v", flight.D_v);
  detail::check_state(eq, x);
  detail::check_loads(eq, loads);
  const double G = deflection_acceleration(body, k, loads.M, loads.M_A, x(4));
  const double b1 = net_aft_inertia(body);
  State r;
  r(0) = (loads.X - x(2) * flight.L_v) / body.m;
  r(1) = flight.u0 * x(3) + (loads.Z + x(2) * flight.D_v + body.m_A * body.c3 * G) / body.m;
  r(2) = x(3);
  r(3) = (loads.M + b1 * G) / body.B;
  r(4) = x(5);
  r(5) = G;
  return detail::check_rates(eq, r);
}

} // namespace walters::towed
