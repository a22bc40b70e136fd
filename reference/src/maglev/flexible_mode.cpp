#include "walters/maglev/flexible_mode.hpp"

#include "maglev_checks.hpp"
#include "walters/error.hpp"
#include "walters/maglev/coil_gaps.hpp"

#include <Eigen/Dense>

#include <cmath>

namespace walters::maglev {

namespace {
double along_speed(const MaglevParameters& p, const MaglevState& x, const char* eq) {
  return check::positive(eq, "speed u + u0", x.u + p.speed);
}
} // namespace

double flexible_aero_moment(const MaglevParameters& p, const MaglevState& x,
                            const MaglevControls& c, const MaglevDisturbance& d, double aero_drag,
                            const FlexibleReading& reading) {
  constexpr const char* eq = "Eq. (3.89)";
  check_parameters(p, eq);
  check::finite(eq, "aerodynamic drag D_A", aero_drag);
  detail::check_state(eq, x);
  detail::check_controls(eq, c);
  detail::check_disturbance(eq, d);
  const double v = along_speed(p, x, eq);
  const double rate = reading.rate_term_uses_nu ? x.nu : x.delta;
  return walters::detail::finite_result(
      eq, "moment M_A",
      -(p.cg_depth - p.aero_depth) * aero_drag +
          0.5 * p.density * p.wing_area * p.wing_arm * p.lift_slope *
              (v * v * (c.alpha_p + 0.5 * x.delta) +
               p.speed * (2.0 * d.u_gust + d.w_gust - (x.q - 0.5 * rate) * p.wing_arm)));
}

double aft_aero_moment(const MaglevParameters& p, const MaglevState& x, const MaglevControls& c,
                       const MaglevDisturbance& d, const FlexibleReading& reading) {
  constexpr const char* eq = "Eq. (3.91)";
  check_parameters(p, eq);
  detail::check_state(eq, x);
  detail::check_controls(eq, c);
  detail::check_disturbance(eq, d);
  const double v = along_speed(p, x, eq);
  const double arm = reading.aft_aero_with_arm ? p.wing_arm : 1.0;
  return walters::detail::finite_result(
      eq, "aft moment M_A_aft",
      0.5 * (0.5 * p.density * p.wing_area * arm * p.lift_slope *
             (v * v * (c.alpha_p + x.delta) +
              p.speed * (2.0 * d.u_gust + d.w_gust - (x.q - x.nu) * p.wing_arm))));
}

double aft_magnetic_moment(const MaglevParameters& p, const CoilGapSet& gaps,
                           const FlexibleReading& reading) {
  constexpr const char* eq = "Eq. (3.91)";
  check_parameters(p, eq);
  detail::check_gaps(eq, gaps);
  constexpr int n_l = 4;
  const double share = reading.aft_magnetic_consistent ? n_l : n_l / 2.0;
  const int first = reading.aft_magnetic_consistent ? 2 : 1; // 0-based: coils 3-4, or 2-4
  double sum = 0.0;
  for (int n = first; n < n_l; ++n) {
    const double lever = n < 2 ? p.coil_arm : -p.coil_arm;
    const double cant = (n % 2 == 0) ? p.coil_cant : -p.coil_cant;
    sum += gap_force_factor(gaps.h[n], p.nominal_gap, p.levitation_exponent) * lever * std::cos(cant);
  }
  return walters::detail::finite_result(eq, "aft magnetic moment M_M_aft",
                                        -p.mass * p.gravity / (share * std::cos(p.coil_cant)) * sum);
}

double spring_moment(const MaglevParameters& p, double delta) {
  constexpr const char* eq = "Eq. (3.91)";
  check::positive(eq, "pitch inertia B", p.pitch_inertia);
  check::positive(eq, "bending frequency omega_B", p.bending_frequency);
  check::finite(eq, "deflection delta", delta);
  return walters::detail::finite_result(
      eq, "spring moment M_S", p.bending_frequency * p.bending_frequency * p.pitch_inertia / 4.0 * delta);
}

double bending_control_moment(const MaglevParameters& p, const MaglevState& x,
                              const MaglevControls& c) {
  constexpr const char* eq = "Eq. (3.91)";
  check_parameters(p, eq);
  detail::check_state(eq, x);
  detail::check_controls(eq, c);
  const double v = along_speed(p, x, eq);
  return walters::detail::finite_result(
      eq, "bending moment M_C", 0.5 * p.density * p.wing_area * p.wing_arm * p.lift_slope * v * v * c.alpha_B);
}

PitchBending separate_printed(double pitch_inertia, double body_moment, double aft_moment,
                              double track_pitch_accel) {
  constexpr const char* eq = "Eq. (3.91)";
  check::positive(eq, "pitch inertia B", pitch_inertia);
  check::finite(eq, "body moment M_A + M_M", body_moment);
  check::finite(eq, "aft moment", aft_moment);
  check::finite(eq, "track pitch acceleration", track_pitch_accel);
  PitchBending r;
  r.delta_ddot = -2.0 * track_pitch_accel + 2.0 / pitch_inertia * body_moment -
                 4.0 / pitch_inertia * aft_moment;
  r.theta_ddot = body_moment / pitch_inertia - track_pitch_accel + 0.5 * r.delta_ddot;
  walters::detail::finite_result(eq, "bending acceleration", r.delta_ddot);
  walters::detail::finite_result(eq, "pitch acceleration", r.theta_ddot);
  return r;
}

PitchBending solve_pitch_bending(double pitch_inertia, double aft_inertia, double body_moment,
                                 double aft_moment, double track_pitch_accel, double sigma) {
  constexpr const char* eq = "Eq. (3.90)";
  check::positive(eq, "pitch inertia B", pitch_inertia);
  check::positive(eq, "aft inertia B_A", aft_inertia);
  check::finite(eq, "body moment M_A + M_M", body_moment);
  check::finite(eq, "aft moment", aft_moment);
  check::finite(eq, "track pitch acceleration", track_pitch_accel);
  if (!(sigma == 1.0 || sigma == -1.0))
    throw domain_error(eq, "sign sigma must be +1 or -1, got " + format_value(sigma));
  Eigen::Matrix2d a;
  a << pitch_inertia, -0.5 * pitch_inertia, aft_inertia, sigma * aft_inertia;
  const Eigen::Vector2d rhs(body_moment - pitch_inertia * track_pitch_accel, aft_moment);
  const Eigen::FullPivLU<Eigen::Matrix2d> lu(a);
  if (!lu.isInvertible())
    throw domain_error(eq, "pitch/bending system is singular for sigma = " + format_value(sigma));
  const Eigen::Vector2d s = lu.solve(rhs);
  walters::detail::finite_result(eq, "pitch acceleration", s(0));
  walters::detail::finite_result(eq, "bending acceleration", s(1));
  return {s(0), s(1)};
}

MaglevState flexible_rates(const MaglevParameters& p, const MaglevState& x,
                           const MaglevControls& c, const MaglevDisturbance& d,
                           const FlexibleReading& reading) {
  check_parameters(p, "Eq. (3.88)", true);
  const MaglevLoads l = maglev_loads(p, x, c, d, true);
  const CoilGapSet gaps = coil_gaps(p, x, d, true);
  const double m = p.mass, mg = p.mass * p.gravity;
  const double m_a = flexible_aero_moment(p, x, c, d, l.D_A, reading);
  double m_aft = aft_aero_moment(p, x, c, d, reading) + aft_magnetic_moment(p, gaps, reading) +
                 spring_moment(p, x.delta) + bending_control_moment(p, x, c);
  if (reading.aft_weight) m_aft += -0.5 * mg * p.aft_weight_arm;
  const PitchBending pb = separate_printed(p.pitch_inertia, l.M_M + m_a, m_aft);
  MaglevState r;
  r.x = x.u;
  r.y = x.v;
  r.z = x.w;
  r.phi = x.p;
  r.theta = x.q;
  r.psi = x.r;
  r.delta = x.nu;
  r.nu = pb.delta_ddot;
  r.q = pb.theta_ddot;
  r.u = (-l.D_A - l.D_M + l.T + mg * x.theta) / m;
  r.w = p.speed * x.q + (l.Z_M + l.Z_A - mg) / m - 0.25 * p.wing_arm * pb.delta_ddot; // (3.88)
  r.v = p.speed * x.r + (l.Y_M + l.Y_A) / m;
  r.r = (l.N_M + l.N_A) / p.yaw_inertia;
  r.p = (l.L_M + l.L_A) / p.roll_inertia;
  return detail::check_rates("Eq. (3.88)-(3.91)", r);
}

} // namespace walters::maglev
