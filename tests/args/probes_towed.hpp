#pragma once
// Probes and fuzz cases of walters::towed (Sections 3.3.1, 5.2).
#include "arg_probes.hpp"

#include "walters/towed/derivatives.hpp"
#include "towed_printed_derivatives.hpp"
#include "walters/towed/equations_of_motion.hpp"
#include "walters/towed/modal_control.hpp"
#include "walters/towed/open_loop_modes.hpp"
#include "walters/towed/spring_stiffness.hpp"
#include "walters/towed/towed_state_space.hpp"

namespace walters::args {

/// The towed vehicle of Section 5.2.1 with the printed derivatives (times m or B).
struct TowedCase {
  walters::towed::MassProperties body = towed_printed_body;
  walters::towed::SteadyFlight flight = towed_printed_flight;
  walters::towed::RingWingGeometry geometry{0.32, 0.25, 0.76, 0.52, 0.40, 0.76};
  walters::towed::FlightCondition condition{1.0, 100.0, 1470.0, 0.02};
  walters::towed::Cable cable{1000.0, 0.2};
  walters::towed::StabilityDerivatives d = towed_printed_derivatives();
  double k = 2742.0;
};

inline Table towed_table() {
  namespace tw = walters::towed;
  using Eigen::MatrixXd;
  using Eigen::VectorXd;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const TowedCase c;
  const tw::StateSpace model = tw::towed_state_space(c.body, c.flight, c.d, c.k);
  const tw::BrysonMaxima maxima = tw::nominal_bryson_maxima();
  const tw::State x0 = (tw::State() << 100.0, 0.0, 0.05, 0.0, 0.01, 0.0).finished();
  const tw::Loads loads{10.0, -400.0, 1.0, -2.0};
  const VectorXd omega = VectorXd::LinSpaced(5, 1.0, 20.0);
  const MatrixXd A = model.A;
  const VectorXd L = model.L;
  const auto body_with = [=](auto change) { auto b = c.body; change(b); return b; };
  const auto state_with = [=](int i, double v) { tw::State x = x0; x(i) = v; return x; };
  const char* eom = "Eq. (3.65)-(3.68)";
  const char* der = "Section 3.3.1 derivatives";
  Table t{"towed", {}, {}};
  t.probes = {
      {"walters::towed::vehicle_lift_coefficient", der, {"speed U0", "got 0"}, [] { (void)tw::vehicle_lift_coefficient(1470.0, 1.0, 0.0, 0.4); }},
      {"walters::towed::vehicle_lift_curve_slope", der, {"fore area S_F", "got nan"}, [=] { (void)tw::vehicle_lift_curve_slope(4.0, 4.0, nan, 0.4); }},
      {"walters::towed::polar_induced_drag_factor", der, {"aspect ratio A", "got -1"}, [] { (void)tw::polar_induced_drag_factor(-1.0); }},
      {"walters::towed::vehicle_drag_coefficient", der, {"zero-lift drag C_D0", "got -0.1"}, [] { (void)tw::vehicle_drag_coefficient(-0.1, 0.5, 0.1); }},
      {"walters::towed::drag_curve_slope", der, {"induced-drag factor K", "got 0"}, [] { (void)tw::drag_curve_slope(0.5, 4.0, 0.0); }},
      {"walters::towed::control_surface_slope", der, {"aspect ratio A_c", "got inf"}, [=] { (void)tw::control_surface_slope(inf); }},
      {"walters::towed::thin_aerofoil_flap_moment_slope", der, {"flap-chord ratio E", "got 1"}, [] { (void)tw::thin_aerofoil_flap_moment_slope(1.0); }},
      {"walters::towed::stability_derivatives", der, {"aft radius R", "got 0"}, [=] { auto g = c.geometry; g.R = 0.0; (void)tw::stability_derivatives(g, c.condition, -0.5); }},
      {"walters::towed::stability_derivatives", der, {"density rho", "got nan"}, [=] { auto f = c.condition; f.rho = nan; (void)tw::stability_derivatives(c.geometry, f, -0.5); }},
      {"walters::towed::stability_derivatives", der, {"fore ring slope", "got -1"}, [=] { (void)tw::stability_derivatives(c.geometry, c.condition, 4.0, -1.0, -0.5, 0.1); }},
      {"walters::towed::perturbation_loads", "Section 3.3.1 perturbation loads", {"state x.theta", "got nan"}, [=] { (void)tw::perturbation_loads(c.d, state_with(2, nan), 0.0, 0.0); }},
      {"walters::towed::perturbation_loads", "Section 3.3.1 perturbation loads", {"derivatives d.M_q", "got inf"}, [=] { auto d = c.d; d.M_q = inf; (void)tw::perturbation_loads(d, x0, 0.0, 0.0); }},
      {"walters::towed::perturbation_loads", "Section 3.3.1 perturbation loads", {"control xi", "got nan"}, [=] { (void)tw::perturbation_loads(c.d, x0, 0.0, nan); }},
      {"walters::towed::check_mass_properties", "Eq. (3.72)", {"aft body mass m_A", "got 60"}, [=] { tw::check_mass_properties(body_with([](tw::MassProperties& b) { b.m_A = 60.0; }), "Eq. (3.72)"); }},
      {"walters::towed::check_mass_properties", "Eq. (3.72)", {"offset c3", "got nan"}, [=] { tw::check_mass_properties(body_with([=](tw::MassProperties& b) { b.c3 = nan; }), "Eq. (3.72)"); }},
      {"walters::towed::net_aft_inertia", "Eq. (3.67)", {"aft body inertia B_A", "got 0"}, [=] { (void)tw::net_aft_inertia(body_with([](tw::MassProperties& b) { b.B_A = 0.0; })); }},
      {"walters::towed::nonlinear_rates", eom, {"state x.q", "got nan"}, [=] { (void)tw::nonlinear_rates(c.body, c.cable, c.k, state_with(3, nan), loads); }},
      {"walters::towed::nonlinear_rates", eom, {"loads.M_A", "got inf"}, [=] { auto l = loads; l.M_A = inf; (void)tw::nonlinear_rates(c.body, c.cable, c.k, x0, l); }},
      {"walters::towed::nonlinear_rates", eom, {"spring stiffness k", "got 0"}, [=] { (void)tw::nonlinear_rates(c.body, c.cable, 0.0, x0, loads); }},
      {"walters::towed::nonlinear_rates", eom, {"cable angle gamma", "got nan"}, [=] { (void)tw::nonlinear_rates(c.body, {1000.0, nan}, c.k, x0, loads); }},
      {"walters::towed::small_angle_rates", "small angle", {"state x.u", "got inf"}, [=] { (void)tw::small_angle_rates(c.body, c.cable, c.k, state_with(0, inf), loads); }},
      {"walters::towed::small_angle_rates", "small angle", {"gravity g", "got -9.8"}, [=] { (void)tw::small_angle_rates(c.body, c.cable, c.k, x0, loads, -9.8); }},
      {"walters::towed::trim_loads", "Section 3.3.1 trim conditions", {"trim pitch theta0", "got nan"}, [=] { (void)tw::trim_loads(c.body, c.cable, c.k, nan, 0.0); }},
      {"walters::towed::trim_loads", "Section 3.3.1 trim conditions", {"tow force F", "got -1"}, [=] { (void)tw::trim_loads(c.body, {-1.0, 0.2}, c.k, 0.0, 0.0); }},
      {"walters::towed::cable_from_lift_and_drag", "Section 3.3.1 trim conditions", {"steady drag D_v", "got 0"}, [] { (void)tw::cable_from_lift_and_drag(1470.0, 0.0, 50.0); }},
      {"walters::towed::deflection_acceleration", "Section 3.3.1 G", {"deflection delta", "got nan"}, [=] { (void)tw::deflection_acceleration(c.body, c.k, 1.0, 1.0, nan); }},
      {"walters::towed::deflection_acceleration", "Section 3.3.1 G", {"B - B1", "got B = 3.2, B1 = 3.2"}, [=] { (void)tw::deflection_acceleration(body_with([](tw::MassProperties& b) { b.B_A = 3.2; }), c.k, 1.0, 1.0, 0.0); }},
      {"walters::towed::linear_rates", "Eq. (3.69)-(3.74)", {"state x.nu", "got nan"}, [=] { (void)tw::linear_rates(c.body, c.flight, c.k, state_with(5, nan), loads); }},
      {"walters::towed::linear_rates", "Eq. (3.69)-(3.74)", {"loads.X", "got nan"}, [=] { auto l = loads; l.X = nan; (void)tw::linear_rates(c.body, c.flight, c.k, x0, l); }},
      {"walters::towed::linear_rates", "Eq. (3.69)-(3.74)", {"trim speed u0", "got 0"}, [=] { (void)tw::linear_rates(c.body, {0.0, 1470.0, 168.0}, c.k, x0, loads); }},
      {"walters::towed::modal_lqr", "Section 3.3.3 Bryson weights", {"maxima.delta", "got 0"}, [=] { auto m = maxima; m.delta = 0.0; (void)tw::modal_lqr(model, m, tw::ControlSet::eta_only); }},
      {"walters::towed::modal_lqr", "Section 3.3.3 Bryson weights", {"control weight maxima.rho", "got -1"}, [=] { auto m = maxima; m.rho = -1.0; (void)tw::modal_lqr(model, m, tw::ControlSet::eta_and_xi); }},
      {"walters::towed::modal_lqr", "Section 3.3.3 Bryson weights", {"model.A(1,1)", "got nan"}, [=] { auto s = model; s.A(1, 1) = nan; (void)tw::modal_lqr(s, maxima, tw::ControlSet::eta_only); }},
      {"walters::towed::towed_stabilisable", "Section 3.3.3 PBH test", {"model.B(3,0)", "got inf"}, [=] { auto s = model; s.B(3, 0) = inf; (void)tw::towed_stabilisable(s, tw::ControlSet::eta_only); }},
      {"walters::towed::gust_to_w_response", "Figure 5-18 gust response", {"A must be 6x6", "got 1x1"}, [=] { (void)tw::gust_to_w_response(MatrixXd::Ones(1, 1), VectorXd::Ones(1), omega); }},
      {"walters::towed::gust_to_w_response", "Figure 5-18 gust response", {"L must have 6 entries", "got 5"}, [=] { (void)tw::gust_to_w_response(A, VectorXd::Ones(5), omega); }},
      {"walters::towed::gust_to_w_response", "Figure 5-18 gust response", {"omega(1)", "got nan"}, [=] { VectorXd w = omega; w(1) = nan; (void)tw::gust_to_w_response(A, L, w); }},
      {"walters::towed::flexible_mode", "Eq. (3.75) flexible mode", {"A must be 6x6", "got 4x4"}, [=] { (void)tw::flexible_mode(MatrixXd::Identity(4, 4), VectorXd::Ones(4), maxima); }},
      {"walters::towed::flexible_mode", "Eq. (3.75) flexible mode", {"A(2,3)", "got nan"}, [=] { MatrixXd a = A; a(2, 3) = nan; (void)tw::flexible_mode(a, L, maxima); }},
      {"walters::towed::flexible_mode", "Eq. (3.75) flexible mode", {"maxima.nu", "got 0"}, [=] { auto m = maxima; m.nu = 0.0; (void)tw::flexible_mode(A, L, m); }},
      {"walters::towed::open_loop_modes", "open-loop modes", {"A must be 6x6", "got 4x4"}, [] { (void)tw::open_loop_modes(MatrixXd::Identity(4, 4)); }},
      {"walters::towed::open_loop_modes", "open-loop modes", {"A(2,3) must be finite", "got nan"}, [=] { MatrixXd a = A; a(2, 3) = nan; (void)tw::open_loop_modes(a); }},
      {"walters::towed::rigid_body_matrix", "Section 5.2.1 spring stiffness", {"derivatives d.Z_w", "got nan"}, [=] { auto d = c.d; d.Z_w = nan; (void)tw::rigid_body_matrix(c.body, c.flight, d); }},
      {"walters::towed::short_period_eigenvalue", "Section 5.2.1 spring stiffness", {"rigid-body matrix A4(1,2)", "got nan"}, [=] { Eigen::Matrix4d a = Eigen::Matrix4d::Identity(); a(1, 2) = nan; (void)tw::short_period_eigenvalue(a); }},
      {"walters::towed::spring_stiffness", "Section 5.2.1 spring stiffness", {"frequency omega_s", "got -40"}, [] { (void)tw::spring_stiffness(-40.0, 1.6); }},
      {"walters::towed::towed_state_space", "Eq. (3.75)", {"derivatives d.M_Adelta", "got nan"}, [=] { auto d = c.d; d.M_Adelta = nan; (void)tw::towed_state_space(c.body, c.flight, d, c.k); }},
      {"walters::towed::towed_state_space", "Eq. (3.75)", {"steady drag D_v", "got inf"}, [=] { (void)tw::towed_state_space(c.body, {100.0, 1470.0, inf}, c.d, c.k); }},
      {"walters::towed::numerical_linearisation", "Eq. (3.65)-(3.68) linearisation", {"derivatives d.X_u", "got nan"}, [=] { auto d = c.d; d.X_u = nan; (void)tw::numerical_linearisation(c.body, c.cable, c.k, d, 100.0, 0.05, 0.0); }},
      {"walters::towed::numerical_linearisation", "linearisation", {"trim speed u0", "got -100"}, [=] { (void)tw::numerical_linearisation(c.body, c.cable, c.k, c.d, -100.0, 0.05, 0.0); }},
  };
  const auto fuzz_body = [=](Fuzz& f) {
    tw::MassProperties b = c.body;
    b.m = f.d(b.m), b.m_A = f.d(b.m_A), b.B = f.d(b.B), b.B_A = f.d(b.B_A), b.c1 = f.d(0.1), b.c2 = f.d(0.0), b.c3 = f.d(b.c3);
    return b;
  };
  const auto fuzz_state = [=](Fuzz& f) { return f.fixed(x0); };
  const auto fuzz_loads = [=](Fuzz& f) { return tw::Loads{f.d(loads.X), f.d(loads.Z), f.d(loads.M), f.d(loads.M_A)}; };
  const auto fuzz_cable = [=](Fuzz& f) { return tw::Cable{f.d(c.cable.F), f.d(c.cable.gamma)}; };
  const auto fuzz_d = [=](Fuzz& f) {
    tw::StabilityDerivatives d = c.d;
    d.M_w = f.d(d.M_w), d.Z_delta = f.d(d.Z_delta), d.M_Axi = f.d(d.M_Axi), d.X_u = f.d(d.X_u);
    return d;
  };
  const auto fuzz_flight = [=](Fuzz& f) { return tw::SteadyFlight{f.d(100.0), f.d(1470.0), f.d(168.0)}; };
  const auto fuzz_maxima = [=](Fuzz& f) { auto m = maxima; m.w = f.d(m.w), m.delta = f.d(m.delta), m.xi = f.d(m.xi), m.rho = f.d(m.rho); return m; };
  const auto fuzz_model = [=](Fuzz& f) { auto s = model; s.A = f.fixed(s.A); s.B = f.fixed(s.B); s.L = f.fixed(s.L); return s; };
  const auto set = [](Fuzz& f) { return f.choose(2) == 0 ? tw::ControlSet::eta_only : tw::ControlSet::eta_and_xi; };
  const auto put = [](Result& r, const tw::Loads& l) { r(l.X), r(l.Z), r(l.M), r(l.M_A); };
  const auto put_model = [](Result& r, const tw::StateSpace& s) { r(s.A), r(s.B), r(s.L); };
  t.fuzz = {
      {"walters::towed::vehicle_lift_coefficient", [](Fuzz& f, Result& r) { r(tw::vehicle_lift_coefficient(f.d(1470.0), f.d(1.0), f.d(100.0), f.d(0.4))); }},
      {"walters::towed::vehicle_lift_curve_slope", [](Fuzz& f, Result& r) { r(tw::vehicle_lift_curve_slope(f.d(4.0), f.d(4.0), f.d(0.16), f.d(0.4))); }},
      {"walters::towed::polar_induced_drag_factor", [](Fuzz& f, Result& r) { r(tw::polar_induced_drag_factor(f.d(2.6))); }},
      {"walters::towed::vehicle_drag_coefficient", [](Fuzz& f, Result& r) { r(tw::vehicle_drag_coefficient(f.d(0.02), f.d(0.5), f.d(0.1))); }},
      {"walters::towed::drag_curve_slope", [](Fuzz& f, Result& r) { r(tw::drag_curve_slope(f.d(0.5), f.d(4.0), f.d(0.1))); }},
      {"walters::towed::control_surface_slope", [](Fuzz& f, Result& r) { r(tw::control_surface_slope(f.d(2.6))); }},
      {"walters::towed::thin_aerofoil_flap_moment_slope", [](Fuzz& f, Result& r) { r(tw::thin_aerofoil_flap_moment_slope(f.d(0.3))); }},
      {"walters::towed::stability_derivatives", [=](Fuzz& f, Result& r) {
         auto g = c.geometry; g.R = f.d(g.R), g.c_F = f.d(g.c_F), g.l = f.d(g.l);
         auto fl = c.condition; fl.rho = f.d(fl.rho), fl.u0 = f.d(fl.u0), fl.C_D0 = f.d(fl.C_D0);
         const auto a = f.b() ? tw::stability_derivatives(g, fl, f.d(-0.5)) : tw::stability_derivatives(g, fl, f.d(4.0), f.d(4.0), f.d(-0.5), f.d(0.1));
         r(a.S), r(a.C_Lv), r(a.C_Dv), r(a.D_v), r(a.d.M_w), r(a.d.M_q), r(a.d.Z_w), r(a.d.M_xi); }},
      {"walters::towed::perturbation_loads", [=](Fuzz& f, Result& r) { put(r, tw::perturbation_loads(fuzz_d(f), fuzz_state(f), f.d(0.01), f.d(0.01))); }},
      {"walters::towed::check_mass_properties", [=](Fuzz& f, Result&) { tw::check_mass_properties(fuzz_body(f), "Eq. (3.72)"); }},
      {"walters::towed::net_aft_inertia", [=](Fuzz& f, Result& r) { r(tw::net_aft_inertia(fuzz_body(f))); }},
      {"walters::towed::nonlinear_rates", [=](Fuzz& f, Result& r) { r(tw::nonlinear_rates(fuzz_body(f), fuzz_cable(f), f.d(c.k), fuzz_state(f), fuzz_loads(f), f.d(9.8))); }},
      {"walters::towed::small_angle_rates", [=](Fuzz& f, Result& r) { r(tw::small_angle_rates(fuzz_body(f), fuzz_cable(f), f.d(c.k), fuzz_state(f), fuzz_loads(f), f.d(9.8))); }},
      {"walters::towed::trim_loads", [=](Fuzz& f, Result& r) { put(r, tw::trim_loads(fuzz_body(f), fuzz_cable(f), f.d(c.k), f.d(0.05), f.d(0.01), f.d(9.8))); }},
      {"walters::towed::cable_from_lift_and_drag", [](Fuzz& f, Result& r) { const auto cb = tw::cable_from_lift_and_drag(f.d(1470.0), f.d(168.0), f.d(50.0), f.d(9.8)); r(cb.F), r(cb.gamma); }},
      {"walters::towed::deflection_acceleration", [=](Fuzz& f, Result& r) { r(tw::deflection_acceleration(fuzz_body(f), f.d(c.k), f.d(1.0), f.d(1.0), f.d(0.01))); }},
      {"walters::towed::linear_rates", [=](Fuzz& f, Result& r) { r(tw::linear_rates(fuzz_body(f), fuzz_flight(f), f.d(c.k), fuzz_state(f), fuzz_loads(f))); }},
      {"walters::towed::modal_lqr", [=](Fuzz& f, Result& r) { const auto d = tw::modal_lqr(fuzz_model(f), fuzz_maxima(f), set(f)); r(d.G), r(d.A_closed), r(d.closed_loop_poles); }, 30},
      {"walters::towed::towed_stabilisable", [=](Fuzz& f, Result&) { (void)tw::towed_stabilisable(fuzz_model(f), set(f)); }, 30},
      {"walters::towed::gust_to_w_response", [=](Fuzz& f, Result& r) { r(tw::gust_to_w_response(f.m(A), f.v(L), f.v(omega))); }},
      {"walters::towed::flexible_mode", [=](Fuzz& f, Result& r) {
         const auto m = tw::flexible_mode(f.m(A), f.v(L), fuzz_maxima(f));
         r(m.eigenvalue), r(m.frequency), r(m.damping), r(m.peak_gain_db), r(m.peak_frequency); }, 30},
      {"walters::towed::open_loop_modes", [=](Fuzz& f, Result& r) {
         for (const auto& m : tw::open_loop_modes(f.m(A))) r(m.omega_rad_s), r(m.damping), r(m.poles); }, 30},
      {"walters::towed::rigid_body_matrix", [=](Fuzz& f, Result& r) { r(tw::rigid_body_matrix(fuzz_body(f), fuzz_flight(f), fuzz_d(f))); }},
      {"walters::towed::short_period_eigenvalue", [=](Fuzz& f, Result& r) { r(tw::short_period_eigenvalue(f.fixed(tw::rigid_body_matrix(c.body, c.flight, c.d)))); }},
      {"walters::towed::spring_stiffness", [](Fuzz& f, Result& r) { r(tw::spring_stiffness(f.d(40.0), f.d(1.6))); }},
      {"walters::towed::towed_state_space", [=](Fuzz& f, Result& r) { put_model(r, tw::towed_state_space(fuzz_body(f), fuzz_flight(f), fuzz_d(f), f.d(c.k))); }},
      {"walters::towed::numerical_linearisation", [=](Fuzz& f, Result& r) {
         put_model(r, tw::numerical_linearisation(fuzz_body(f), fuzz_cable(f), f.d(c.k), fuzz_d(f), f.d(100.0), f.d(0.05), f.d(0.0),
                                                  f.choose(2) == 0 ? tw::GustModel::thesis : tw::GustModel::relative_wind, f.d(9.8))); }, 30},
  };
  return t;
}

} // namespace walters::args
