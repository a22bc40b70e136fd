#include "walters/maglev/rigid_body_equations.hpp"

#include "maglev_checks.hpp"
#include "walters/error.hpp"
#include "walters/maglev/coil_gaps.hpp"

#include <cmath>

namespace walters::maglev {

namespace {
constexpr int n_levitation = 4;
constexpr int n_propulsion = 2;

/// Levitation coil n (0-based): lever and cant; 0, 1 forward, 2, 3 aft.
double coil_lever(const MaglevParameters& p, int n) { return n < 2 ? p.coil_arm : -p.coil_arm; }
double coil_cant(const MaglevParameters& p, int n) { return (n % 2 == 0) ? p.coil_cant : -p.coil_cant; }
double prop_lever(const MaglevParameters& p, int n) { return n == 0 ? p.propulsion_arm : -p.propulsion_arm; }
} // namespace

CoilGapSet coil_gaps(const MaglevParameters& p, const MaglevState& x, const MaglevDisturbance& d,
                     bool flexible) {
  check_parameters(p, "Section 3.3.2");
  detail::check_state("Section 3.3.2", x);
  detail::check_disturbance("Section 3.3.2", d);
  CoilGapSet g;
  for (int n = 0; n < n_levitation; ++n) {
    const double pitch = (flexible && n >= 2) ? x.theta - x.delta : x.theta;
    g.h[n] = levitation_gap(x.z, x.y, x.phi, pitch, x.psi, coil_lever(p, n), coil_cant(p, n),
                            p.cg_depth, d.track_z, d.track_y);
  }
  for (int n = 0; n < n_propulsion; ++n) {
    const double pitch = (flexible && n == 1) ? x.theta - x.delta : x.theta;
    g.b[n] = propulsion_gap(x.z, pitch, prop_lever(p, n), d.track_z);
    g.yb[n] = propulsion_lateral_deviation(x.y - d.track_y, x.psi, x.phi, prop_lever(p, n),
                                           p.magnetic_height, p.cg_depth);
  }
  return g;
}

double trim_thrust_per_coil(const MaglevParameters& p) {
  check_parameters(p, "Eq. (3.76)");
  const double d_a = 0.5 * p.density * p.speed * p.speed * p.drag_area;
  const double d_m =
      p.magnetic_drag_ratio * std::sqrt(p.reference_speed / p.speed) * p.mass * p.gravity;
  return walters::detail::finite_result("Eq. (3.76)", "trim thrust T_0", (d_a + d_m) / n_propulsion);
}

MaglevLoads maglev_loads(const MaglevParameters& p, const MaglevState& x, const MaglevControls& c,
                         const MaglevDisturbance& d, bool flexible) {
  check_parameters(p, "Eq. (3.76)");
  detail::check_state("Eq. (3.76)", x);
  detail::check_controls("Eq. (3.76)", c);
  detail::check_disturbance("Eq. (3.76)", d);
  const double along = x.u + p.speed;
  check::positive("Eq. (3.76)", "speed u + u0", along);
  const CoilGapSet g = coil_gaps(p, x, d, flexible);
  const double mg = p.mass * p.gravity;
  const double lev = mg / (n_levitation * std::cos(p.coil_cant));
  MaglevLoads l;
  double sum_f = 0, sum_cos = 0, sum_lcos = 0, sum_sin = 0, sum_lsin = 0;
  for (int n = 0; n < n_levitation; ++n) {
    const double f = gap_force_factor(g.h[n], p.nominal_gap, p.levitation_exponent);
    const double cn = coil_cant(p, n), ln = coil_lever(p, n);
    sum_f += f;
    sum_cos += f * std::cos(cn);
    sum_lcos += f * ln * std::cos(cn);
    sum_sin += f * std::sin(cn);
    sum_lsin += f * ln * std::sin(cn);
  }
  const double t0 = trim_thrust_per_coil(p);
  double sum_t = 0, side = 0, side_moment = 0;
  for (int n = 0; n < n_propulsion; ++n) {
    sum_t += gap_force_factor(g.b[n], p.propulsion_gap, p.propulsion_exponent);
    const double y_mk = -p.lateral_stiffness * g.yb[n];
    side += y_mk;
    side_moment += y_mk * prop_lever(p, n);
  }
  const double half_rho = 0.5 * p.density;
  const double qa = half_rho * p.wing_area * p.lift_slope; // 1/2 rho S_w C_La
  l.D_A = half_rho * std::pow(along + d.u_gust, 2) * p.drag_area;
  l.D_M = p.magnetic_drag_ratio * std::sqrt(p.reference_speed / along) * mg / n_levitation * sum_f;
  l.T = t0 * sum_t;
  l.Z_M = lev * sum_cos;
  l.Z_A = qa * (along * along * c.alpha_z + p.speed * (2.0 * d.u_gust + d.w_gust));
  l.M_M = -lev * sum_lcos + (p.magnetic_height * std::cos(p.coil_cant) - p.cg_depth) * l.D_M -
          (p.magnetic_height - p.cg_depth) * l.T;
  l.M_A = -(p.cg_depth - p.aero_depth) * l.D_A +
          qa * p.wing_arm *
              (along * along * c.alpha_p + p.speed * (2.0 * d.u_gust + d.w_gust - x.q * p.wing_arm));
  const double body = half_rho * p.speed * d.v_gust;
  l.Y_A = qa * std::pow(along + d.u_gust, 2) * c.alpha_y +
          body * (p.wing_area * p.lift_slope + p.body_side_area * p.body_lift_slope);
  l.Y_M = -lev * sum_sin + side;
  l.N_M = -lev * sum_lsin + side_moment;
  l.N_A = qa * p.wing_arm * along * along * c.alpha_ya +
          body * (p.wing_area * p.wing_arm * p.lift_slope +
                  p.body_side_area * p.body_arm * p.body_lift_slope);
  l.L_M = lev * p.cg_depth * sum_sin + (p.magnetic_height - p.cg_depth) * side;
  l.L_A = qa * p.roll_arm * along * along * c.alpha_ro +
          body * p.body_side_area * p.aero_depth * p.body_lift_slope;
  return detail::check_loads_result("Eq. (3.76)", l);
}

MaglevState rigid_body_rates(const MaglevParameters& p, const MaglevState& x,
                             const MaglevControls& c, const MaglevDisturbance& d,
                             bool include_thrust) {
  const MaglevLoads l = maglev_loads(p, x, c, d, false);
  const double m = p.mass, mg = p.mass * p.gravity;
  MaglevState r;
  r.x = x.u; // (3.82)-(3.87)
  r.y = x.v;
  r.z = x.w;
  r.phi = x.p;
  r.theta = x.q;
  r.psi = x.r;
  r.u = (-l.D_A - l.D_M + (include_thrust ? l.T : 0.0) + mg * x.theta) / m; // (3.76)
  r.w = p.speed * x.q + (l.Z_M + l.Z_A - mg) / m;                          // (3.77)
  r.q = (l.M_M + l.M_A) / p.pitch_inertia;                                 // (3.78)
  r.v = p.speed * x.r + (l.Y_M + l.Y_A) / m;                               // (3.79)
  r.r = (l.N_M + l.N_A) / p.yaw_inertia;                                   // (3.80)
  r.p = (l.L_M + l.L_A) / p.roll_inertia;                                  // (3.81)
  return detail::check_rates("Eq. (3.76)-(3.87)", r);
}

} // namespace walters::maglev
