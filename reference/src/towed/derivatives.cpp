#include "walters/towed/derivatives.hpp"

#include "walters/annular/lifting_line.hpp"
#include "towed_checks.hpp"
#include "walters/error.hpp"

#include <cmath>
#include <numbers>

namespace walters::towed {

namespace {
constexpr const char* derivatives_eq = "Section 3.3.1 derivatives";
constexpr double pi = std::numbers::pi;
} // namespace

double vehicle_lift_coefficient(double lift, double rho, double u0, double area) {
  check::positive(derivatives_eq, "steady lift L_v", lift);
  check::positive(derivatives_eq, "density rho", rho);
  check::positive(derivatives_eq, "speed U0", u0);
  check::positive(derivatives_eq, "area S", area);
  return walters::detail::finite_result(derivatives_eq, "lift coefficient C_Lv", lift / (0.5 * rho * u0 * u0 * area));
}

double vehicle_lift_curve_slope(double slope_aft, double slope_fore, double area_fore,
                                double area) {
  check::positive(derivatives_eq, "aft ring slope", slope_aft);
  check::positive(derivatives_eq, "fore ring slope", slope_fore);
  check::positive(derivatives_eq, "fore area S_F", area_fore);
  check::positive(derivatives_eq, "aft area S", area);
  return walters::detail::finite_result(derivatives_eq, "vehicle slope", slope_aft + area_fore / area * slope_fore);
}

double polar_induced_drag_factor(double aspect_ratio) {
  check::positive(derivatives_eq, "aspect ratio A", aspect_ratio);
  return walters::detail::finite_result(derivatives_eq, "induced-drag factor K", 1.0 / (pi * aspect_ratio));
}

double vehicle_drag_coefficient(double C_D0, double C_Lv, double K) {
  check::non_negative(derivatives_eq, "zero-lift drag C_D0", C_D0);
  check::finite(derivatives_eq, "lift coefficient C_Lv", C_Lv);
  check::positive(derivatives_eq, "induced-drag factor K", K);
  return walters::detail::finite_result(derivatives_eq, "drag coefficient C_Dv", C_D0 + K * C_Lv * C_Lv);
}

double drag_curve_slope(double C_Lv, double slope_vehicle, double K) {
  check::finite(derivatives_eq, "lift coefficient C_Lv", C_Lv);
  check::positive(derivatives_eq, "vehicle slope", slope_vehicle);
  check::positive(derivatives_eq, "induced-drag factor K", K);
  return walters::detail::finite_result(derivatives_eq, "drag slope", 2.0 * K * C_Lv * slope_vehicle);
}

double control_surface_slope(double aspect_ratio) {
  check::positive(derivatives_eq, "control surface aspect ratio A_c", aspect_ratio);
  return walters::detail::finite_result(derivatives_eq, "control slope", 2.0 * pi * aspect_ratio / (2.0 + aspect_ratio));
}

double thin_aerofoil_flap_moment_slope(double flap_chord_ratio) {
  check::in_open(derivatives_eq, "flap-chord ratio E", flap_chord_ratio, 0.0, 1.0);
  const double c = 2.0 * flap_chord_ratio - 1.0; // cos(theta_h)
  return -0.5 * std::sqrt(1.0 - c * c) * (1.0 - c);
}

TowedAerodynamics stability_derivatives(const RingWingGeometry& g, const FlightCondition& f,
                                        double slope_aft, double slope_fore, double dCm_dxi,
                                        double K) {
  check::positive(derivatives_eq, "fore radius R_F", g.R_F);
  check::positive(derivatives_eq, "fore chord c_F", g.c_F);
  check::positive(derivatives_eq, "fore arm l_F", g.l_F);
  check::positive(derivatives_eq, "aft radius R", g.R);
  check::positive(derivatives_eq, "aft chord c", g.c);
  check::positive(derivatives_eq, "aft arm l", g.l);
  check::positive(derivatives_eq, "density rho", f.rho);
  check::positive(derivatives_eq, "speed U0", f.u0);
  check::positive(derivatives_eq, "steady lift L_v", f.L_v);
  check::non_negative(derivatives_eq, "zero-lift drag C_D0", f.C_D0);
  check::finite(derivatives_eq, "flap moment slope dCm/dxi", dCm_dxi);

  TowedAerodynamics a;
  a.S = 2.0 * g.R * g.c;
  a.S_F = 2.0 * g.R_F * g.c_F;
  a.A = 2.0 * g.R / g.c;
  a.A_F = 2.0 * g.R_F / g.c_F;
  a.slope_aft = check::positive(derivatives_eq, "aft ring slope", slope_aft);
  a.slope_fore = check::positive(derivatives_eq, "fore ring slope", slope_fore);
  a.C_Lv = vehicle_lift_coefficient(f.L_v, f.rho, f.u0, a.S);
  a.slope_vehicle = vehicle_lift_curve_slope(slope_aft, slope_fore, a.S_F, a.S);
  a.C_Dv = vehicle_drag_coefficient(f.C_D0, a.C_Lv, K);
  a.drag_slope = drag_curve_slope(a.C_Lv, a.slope_vehicle, K);
  const double q = 0.5 * f.rho * f.u0 * f.u0; // dynamic pressure
  const double h = 0.5 * f.rho * f.u0;        // half rho U0
  a.D_v = q * a.S * a.C_Dv;
  a.control_slope = control_surface_slope(a.A_F); // A_c = 2 R_F / c_F

  StabilityDerivatives& d = a.d;
  const double S = a.S, l = g.l, rF = g.l_F / g.l, sF = a.S_F / a.S;
  d.X_u = -f.rho * f.u0 * S * a.C_Dv;
  d.X_w = h * S * (a.C_Lv - a.drag_slope);
  d.Z_u = -f.rho * f.u0 * S * a.C_Lv;
  d.Z_w = -h * S * (a.slope_vehicle + a.C_Dv);
  d.Z_delta = q * S * slope_aft;
  d.M_w = -h * S * l * (slope_aft - rF * sF * slope_fore);
  d.M_q = -h * S * l * l * (slope_aft + rF * rF * sF * slope_fore);
  d.M_delta = q * S * l * slope_aft;
  d.M_nu = h * S * l * l * slope_aft;
  d.M_Aw = -h * S * l * slope_aft;
  d.M_Aq = -h * S * l * l * slope_aft;
  d.M_Adelta = d.M_delta;
  d.M_Anu = d.M_nu;
  d.M_eta = q * S * l * rF * sF * a.control_slope;
  d.M_xi = -q * S * l * dCm_dxi;
  d.M_Axi = -d.M_xi;
  detail::check_derivatives(derivatives_eq, d, "derivative (the inputs overflow it) d");
  walters::detail::finite_result(derivatives_eq, "steady drag D_v", a.D_v);
  return a;
}

TowedAerodynamics stability_derivatives(const RingWingGeometry& g, const FlightCondition& f,
                                        double dCm_dxi) {
  using walters::annular::aspect_ratio;
  using walters::annular::lifting_line_lift_curve_slope;
  check::positive(derivatives_eq, "aft radius R", g.R);
  check::positive(derivatives_eq, "aft chord c", g.c);
  const double A = aspect_ratio(g.R, g.c);
  return stability_derivatives(g, f, lifting_line_lift_curve_slope(A),
                               lifting_line_lift_curve_slope(aspect_ratio(g.R_F, g.c_F)), dCm_dxi,
                               polar_induced_drag_factor(A));
}

Loads perturbation_loads(const StabilityDerivatives& d, const State& x, double eta, double xi) {
  constexpr const char* eq_loads = "Section 3.3.1 perturbation loads";
  detail::check_derivatives(eq_loads, d);
  detail::check_state(eq_loads, x);
  check::finite(eq_loads, "control eta", eta);
  check::finite(eq_loads, "control xi", xi);
  const double u = x(0), w = x(1), q = x(3), de = x(4), nu = x(5);
  const Loads l{d.X_u * u + d.X_w * w, d.Z_u * u + d.Z_w * w + d.Z_delta * de,
                d.M_w * w + d.M_q * q + d.M_delta * de + d.M_nu * nu + d.M_eta * eta + d.M_xi * xi,
                d.M_Aw * w + d.M_Aq * q + d.M_Adelta * de + d.M_Anu * nu + d.M_Axi * xi};
  for (const double v : {l.X, l.Z, l.M, l.M_A}) walters::detail::finite_result(eq_loads, "load", v);
  return l;
}

} // namespace walters::towed
