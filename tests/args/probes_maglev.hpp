#pragma once
// Probes and fuzz cases of walters::maglev (Sections 3.3.2, 5.1.1, 5.1.3; ISO 2631-1 ride comfort).
#include "arg_probes.hpp"
#include "maglev_test_parameters.hpp"

#include "walters/maglev/coil_gaps.hpp"
#include "walters/maglev/control_mixing.hpp"
#include "walters/maglev/flexible_mode.hpp"
#include "walters/maglev/maglev_parameters.hpp"
#include "walters/maglev/maglev_state_space.hpp"
#include "walters/maglev/ride_comfort.hpp"
#include "walters/maglev/rigid_body_equations.hpp"
#include "walters/maglev/surface_comparison.hpp"

namespace walters::args {

inline Table maglev_table() {
  namespace mg = walters::maglev;
  using Eigen::VectorXd;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const mg::MaglevParameters p = ::maglev_test_parameters(); // tests/support
  const mg::MaglevState x{};
  const mg::MaglevControls c{};
  const mg::MaglevDisturbance d{};
  const mg::CoilGapSet gaps = mg::coil_gaps(p, x, d, true);
  const mg::LumpedAeroModel lumped{0.0024, 500.0, 20.0, 160.0, 3.0, 4.0};
  const auto p_with = [=](auto change) { auto q = p; change(q); return q; };
  const auto x_with = [=](auto change) { auto s = x; change(s); return s; };
  Table t{"maglev", {}, {}};
  t.probes = {
      {"walters::maglev::levitation_gap", "Section 3.3.2", {"psi", "got nan"}, [=] { (void)mg::levitation_gap(0, 0, 0, 0, nan, 40, 0.5, 1, 0, 0); }},
      {"walters::maglev::levitation_gap", "Section 3.3.2", {"track_y y_Tn", "got inf"}, [=] { (void)mg::levitation_gap(0, 0, 0, 0, 0, 40, 0.5, 1, 0, inf); }},
      {"walters::maglev::propulsion_gap", "Section 3.3.2", {"lever l_xpn", "got nan"}, [=] { (void)mg::propulsion_gap(0, 0, nan, 0); }},
      {"walters::maglev::propulsion_lateral_deviation", "Section 3.3.2", {"magnetic_height R", "got inf"}, [=] { (void)mg::propulsion_lateral_deviation(0, 0, 0, 35, inf, 1); }},
      {"walters::maglev::gap_force_factor", "Eq. (3.76)", {"h0 + h_n must be > 0", "got h_n = -0.5"}, [] { (void)mg::gap_force_factor(-0.5, 0.5, 1.5); }},
      {"walters::maglev::gap_force_factor", "Eq. (3.76)", {"force-law exponent", "got 0"}, [] { (void)mg::gap_force_factor(0.0, 0.5, 0.0); }},
      {"walters::maglev::surface_angles", "Section 5.1.1", {"control(3)", "got nan"}, [=] { Eigen::Matrix<double, 5, 1> a = Eigen::Matrix<double, 5, 1>::Zero(); a(3) = nan; (void)mg::surface_angles(a); }},
      {"walters::maglev::control_angles", "Section 5.1.1", {"surfaces(5)", "got inf"}, [=] { Eigen::Matrix<double, 6, 1> a = Eigen::Matrix<double, 6, 1>::Zero(); a(5) = inf; (void)mg::control_angles(a); }},
      {"walters::maglev::flexible_aero_moment", "Eq. (3.89)", {"state x.nu", "got nan"}, [=] { (void)mg::flexible_aero_moment(p, x_with([=](mg::MaglevState& s) { s.nu = nan; }), c, d, 10.0); }},
      {"walters::maglev::flexible_aero_moment", "Eq. (3.89)", {"disturbance d.w_gust", "got inf"}, [=] { auto dd = d; dd.w_gust = inf; (void)mg::flexible_aero_moment(p, x, c, dd, 10.0); }},
      {"walters::maglev::flexible_aero_moment", "Eq. (3.89)", {"aerodynamic drag D_A", "got nan"}, [=] { (void)mg::flexible_aero_moment(p, x, c, d, nan); }},
      {"walters::maglev::aft_aero_moment", "Eq. (3.91)", {"controls c.alpha_p", "got nan"}, [=] { auto cc = c; cc.alpha_p = nan; (void)mg::aft_aero_moment(p, x, cc, d); }},
      {"walters::maglev::aft_aero_moment", "Eq. (3.91)", {"wing area S_w", "got 0"}, [=] { (void)mg::aft_aero_moment(p_with([](mg::MaglevParameters& q) { q.wing_area = 0; }), x, c, d); }},
      {"walters::maglev::aft_magnetic_moment", "Eq. (3.91)", {"gaps.h[2]", "got nan"}, [=] { auto g = gaps; g.h[2] = nan; (void)mg::aft_magnetic_moment(p, g); }},
      {"walters::maglev::aft_magnetic_moment", "Eq. (3.76)", {"h0 + h_n must be > 0", "got h_n = -1"}, [=] { auto g = gaps; g.h[3] = -1.0; (void)mg::aft_magnetic_moment(p, g); }},
      {"walters::maglev::spring_moment", "Eq. (3.91)", {"bending frequency omega_B", "got 0"}, [=] { (void)mg::spring_moment(p_with([](mg::MaglevParameters& q) { q.bending_frequency = 0; }), 0.01); }},
      {"walters::maglev::spring_moment", "Eq. (3.91)", {"deflection delta", "got nan"}, [=] { (void)mg::spring_moment(p, nan); }},
      {"walters::maglev::bending_control_moment", "Eq. (3.91)", {"controls c.alpha_B", "got inf"}, [=] { auto cc = c; cc.alpha_B = inf; (void)mg::bending_control_moment(p, x, cc); }},
      {"walters::maglev::bending_control_moment", "Eq. (3.91)", {"speed u + u0", "got 0"}, [=] { (void)mg::bending_control_moment(p, x_with([](mg::MaglevState& s) { s.u = -500.0; }), c); }},
      {"walters::maglev::separate_printed", "Eq. (3.91)", {"pitch inertia B", "got 0"}, [] { (void)mg::separate_printed(0.0, 1.0, 1.0); }},
      {"walters::maglev::separate_printed", "Eq. (3.91)", {"aft moment", "got nan"}, [=] { (void)mg::separate_printed(2e6, 1.0, nan); }},
      {"walters::maglev::solve_pitch_bending", "Eq. (3.90)", {"sign sigma must be +1 or -1", "got 0.3"}, [] { (void)mg::solve_pitch_bending(2e6, 1e6, 1.0, 1.0, 0.0, 0.3); }},
      {"walters::maglev::solve_pitch_bending", "Eq. (3.90)", {"aft inertia B_A", "got -1"}, [] { (void)mg::solve_pitch_bending(2e6, -1.0, 1.0, 1.0, 0.0, 1.0); }},
      {"walters::maglev::flexible_rates", "Eq. (3.88)", {"bending frequency omega_B", "got 0"}, [=] { (void)mg::flexible_rates(p_with([](mg::MaglevParameters& q) { q.bending_frequency = 0; }), x, c, d); }},
      {"walters::maglev::flexible_rates", "Eq. (3.76)", {"state x.delta", "got nan"}, [=] { (void)mg::flexible_rates(p, x_with([=](mg::MaglevState& s) { s.delta = nan; }), c, d); }},
      {"walters::maglev::check_parameters", "Eq. (3.77)", {"coil cant theta_c", "got 2"}, [=] { (void)mg::check_parameters(p_with([](mg::MaglevParameters& q) { q.coil_cant = 2.0; }), "Eq. (3.77)"); }},
      {"walters::maglev::check_parameters", "Eq. (3.77)", {"mass m", "got nan"}, [=] { (void)mg::check_parameters(p_with([=](mg::MaglevParameters& q) { q.mass = nan; }), "Eq. (3.77)"); }},
      {"walters::maglev::longitudinal_rates", "Eq. (3.77)", {"state vector x must have 4 entries", "got 3"}, [=] { (void)mg::longitudinal_rates(p, mg::MaglevModel::rigid, VectorXd::Zero(3), VectorXd::Zero(2), Eigen::Vector2d::Zero()); }},
      {"walters::maglev::longitudinal_rates", "Eq. (3.77)", {"disturbance vector d(1)", "got nan"}, [=] { (void)mg::longitudinal_rates(p, mg::MaglevModel::rigid, VectorXd::Zero(4), VectorXd::Zero(2), Eigen::Vector2d(0.0, nan)); }},
      {"walters::maglev::longitudinal_rates", "Eq. (3.77)", {"control vector u must have 2 or 3 entries", "got 5"}, [=] { (void)mg::longitudinal_rates(p, mg::MaglevModel::flexible, VectorXd::Zero(6), VectorXd::Zero(5), Eigen::Vector2d::Zero()); }},
      {"walters::maglev::longitudinal_trim", "Eq. (3.77)", {"gravity g", "got -32"}, [=] { (void)mg::longitudinal_trim(p_with([](mg::MaglevParameters& q) { q.gravity = -32; }), mg::MaglevModel::rigid); }},
      {"walters::maglev::longitudinal_trim", "Eq. (3.77)", {"model must be rigid or flexible", "got 5"}, [=] { (void)mg::longitudinal_trim(p, static_cast<mg::MaglevModel>(5)); }},
      {"walters::maglev::linearise_longitudinal", "Eq. (3.77)", {"difference step", "got 0"}, [=] { (void)mg::linearise_longitudinal(p, mg::MaglevModel::rigid, false, {}, 0.0); }},
      {"walters::maglev::coil_gaps", "Section 3.3.2", {"disturbance d.track_z", "got nan"}, [=] { auto dd = d; dd.track_z = nan; (void)mg::coil_gaps(p, x, dd, false); }},
      {"walters::maglev::coil_gaps", "Section 3.3.2", {"state x.psi", "got inf"}, [=] { (void)mg::coil_gaps(p, x_with([=](mg::MaglevState& s) { s.psi = inf; }), d, false); }},
      {"walters::maglev::maglev_loads", "Eq. (3.76)", {"controls c.alpha_ro", "got nan"}, [=] { auto cc = c; cc.alpha_ro = nan; (void)mg::maglev_loads(p, x, cc, d); }},
      {"walters::maglev::maglev_loads", "Eq. (3.76)", {"disturbance d.v_gust", "got inf"}, [=] { auto dd = d; dd.v_gust = inf; (void)mg::maglev_loads(p, x, c, dd); }},
      {"walters::maglev::maglev_loads", "Eq. (3.76)", {"h0 + h_n must be > 0", "got h_n"}, [=] { (void)mg::maglev_loads(p, x_with([](mg::MaglevState& s) { s.z = -1.0; }), c, d); }},
      {"walters::maglev::trim_thrust_per_coil", "Eq. (3.76)", {"reference speed u_R", "got 0"}, [=] { (void)mg::trim_thrust_per_coil(p_with([](mg::MaglevParameters& q) { q.reference_speed = 0; })); }},
      {"walters::maglev::rigid_body_rates", "Eq. (3.76)", {"state x.r", "got nan"}, [=] { (void)mg::rigid_body_rates(p, x_with([=](mg::MaglevState& s) { s.r = nan; }), c, d); }},
      {"walters::maglev::rigid_body_rates", "Eq. (3.76)", {"controls c.alpha_y", "got inf"}, [=] { auto cc = c; cc.alpha_y = inf; (void)mg::rigid_body_rates(p, x, cc, d); }},
      {"walters::maglev::lumped_surface_contribution", "Section 5.1.1", {"surface number", "got 7"}, [=] { (void)mg::lumped_surface_contribution(lumped, 7, 0.1); }},
      {"walters::maglev::lumped_surface_contribution", "Section 5.1.1", {"angle alpha", "got nan"}, [=] { (void)mg::lumped_surface_contribution(lumped, 2, nan); }},
      {"walters::maglev::surface_contribution", "Section 5.1.1", {"roll_sign", "got 2"}, [] { (void)mg::surface_contribution(0.0024, 500, 10, 4, 100, 3, 2, 0.1); }},
      {"walters::maglev::surface_contribution", "Section 5.1.1", {"density rho", "got 0"}, [] { (void)mg::surface_contribution(0.0, 500, 10, 4, 100, 3, 0, 0.1); }},
      {"walters::maglev::iso2631_wk", "ISO 2631-1 Annex A", {"f_hz must be finite and >= 0", "got -1"}, [] { (void)mg::iso2631_wk(-1.0); }},
      {"walters::maglev::iso2631_wk", "ISO 2631-1 Annex A", {"f_hz", "got nan"}, [=] { (void)mg::iso2631_wk(nan); }},
      {"walters::maglev::iso2631_wk", "ISO 2631-1 Annex A", {"f_hz", "got inf"}, [=] { (void)mg::iso2631_wk(inf); }},
      {"walters::maglev::iso2631_wd", "ISO 2631-1 Annex A", {"f_hz must be finite and >= 0", "got -1"}, [] { (void)mg::iso2631_wd(-1.0); }},
  };
  const auto fuzz_p = [=](Fuzz& f) {
    auto q = p;
    q.mass = f.d(q.mass), q.pitch_inertia = f.d(q.pitch_inertia), q.speed = f.d(q.speed), q.nominal_gap = f.d(q.nominal_gap);
    q.coil_cant = f.d(q.coil_cant), q.bending_frequency = f.d(q.bending_frequency), q.lift_slope = f.d(q.lift_slope);
    return q;
  };
  const auto fuzz_x = [](Fuzz& f) { mg::MaglevState s; s.z = f.d(0.01), s.theta = f.d(0.001), s.u = f.d(0.0), s.q = f.d(0.0), s.delta = f.d(0.001), s.nu = f.d(0.0), s.y = f.d(0.0); return s; };
  const auto fuzz_c = [](Fuzz& f) { mg::MaglevControls s; s.alpha_z = f.d(0.01), s.alpha_p = f.d(0.01), s.alpha_B = f.d(0.0), s.alpha_ro = f.d(0.0); return s; };
  const auto fuzz_dist = [](Fuzz& f) { mg::MaglevDisturbance s; s.track_z = f.d(0.0), s.w_gust = f.d(1.0), s.v_gust = f.d(0.0); return s; };
  const auto reading = [](Fuzz& f) { mg::FlexibleReading r; r.rate_term_uses_nu = f.b(), r.aft_aero_with_arm = f.b(), r.aft_magnetic_consistent = f.b(), r.aft_weight = f.b(); return r; };
  const auto model = [](Fuzz& f) { return f.choose(2) == 0 ? mg::MaglevModel::rigid : mg::MaglevModel::flexible; };
  const auto put_state = [](Result& r, const mg::MaglevState& s) { r(s.x), r(s.y), r(s.z), r(s.phi), r(s.theta), r(s.psi), r(s.u), r(s.v), r(s.w), r(s.p), r(s.q), r(s.r), r(s.delta), r(s.nu); };
  t.fuzz = {
      {"walters::maglev::levitation_gap", [](Fuzz& f, Result& r) { r(mg::levitation_gap(f.d(0.0), f.d(0.0), f.d(0.0), f.d(0.01), f.d(0.0), f.d(40.0), f.d(0.5), f.d(1.0), f.d(0.0), f.d(0.0))); }},
      {"walters::maglev::propulsion_gap", [](Fuzz& f, Result& r) { r(mg::propulsion_gap(f.d(0.0), f.d(0.01), f.d(35.0), f.d(0.0))); }},
      {"walters::maglev::propulsion_lateral_deviation", [](Fuzz& f, Result& r) { r(mg::propulsion_lateral_deviation(f.d(0.0), f.d(0.0), f.d(0.0), f.d(35.0), f.d(5.0), f.d(1.0))); }},
      {"walters::maglev::gap_force_factor", [](Fuzz& f, Result& r) { r(mg::gap_force_factor(f.d(0.01), f.d(0.5), f.d(1.5))); }},
      {"walters::maglev::surface_angles", [](Fuzz& f, Result& r) { r(mg::surface_angles(f.fixed(Eigen::Matrix<double, 5, 1>(Eigen::Matrix<double, 5, 1>::Constant(0.01))))); }},
      {"walters::maglev::control_angles", [](Fuzz& f, Result& r) { r(mg::control_angles(f.fixed(Eigen::Matrix<double, 6, 1>(Eigen::Matrix<double, 6, 1>::Constant(0.01))))); }},
      {"walters::maglev::flexible_aero_moment", [=](Fuzz& f, Result& r) { r(mg::flexible_aero_moment(fuzz_p(f), fuzz_x(f), fuzz_c(f), fuzz_dist(f), f.d(10.0), reading(f))); }},
      {"walters::maglev::aft_aero_moment", [=](Fuzz& f, Result& r) { r(mg::aft_aero_moment(fuzz_p(f), fuzz_x(f), fuzz_c(f), fuzz_dist(f), reading(f))); }},
      {"walters::maglev::aft_magnetic_moment", [=](Fuzz& f, Result& r) { auto g = gaps; g.h[3] = f.d(g.h[3]); r(mg::aft_magnetic_moment(fuzz_p(f), g, reading(f))); }},
      {"walters::maglev::spring_moment", [=](Fuzz& f, Result& r) { r(mg::spring_moment(fuzz_p(f), f.d(0.01))); }},
      {"walters::maglev::bending_control_moment", [=](Fuzz& f, Result& r) { r(mg::bending_control_moment(fuzz_p(f), fuzz_x(f), fuzz_c(f))); }},
      {"walters::maglev::separate_printed", [](Fuzz& f, Result& r) { const auto s = mg::separate_printed(f.d(2e6), f.d(1.0), f.d(1.0), f.d(0.0)); r(s.theta_ddot), r(s.delta_ddot); }},
      {"walters::maglev::solve_pitch_bending", [](Fuzz& f, Result& r) { const auto s = mg::solve_pitch_bending(f.d(2e6), f.d(1e6), f.d(1.0), f.d(1.0), f.d(0.0), f.d(-1.0)); r(s.theta_ddot), r(s.delta_ddot); }},
      {"walters::maglev::flexible_rates", [=](Fuzz& f, Result& r) { put_state(r, mg::flexible_rates(fuzz_p(f), fuzz_x(f), fuzz_c(f), fuzz_dist(f), reading(f))); }},
      {"walters::maglev::check_parameters", [=](Fuzz& f, Result&) { (void)mg::check_parameters(fuzz_p(f), "Eq. (3.77)", f.b()); }},
      {"walters::maglev::longitudinal_rates", [=](Fuzz& f, Result& r) {
         const auto m = model(f);
         r(mg::longitudinal_rates(fuzz_p(f), m, f.v(VectorXd::Zero(m == mg::MaglevModel::rigid ? 4 : 6)), f.v(VectorXd::Zero(2)), f.fixed(Eigen::Vector2d(0.0, 0.0)), reading(f))); }},
      {"walters::maglev::longitudinal_trim", [=](Fuzz& f, Result& r) { r(mg::longitudinal_trim(fuzz_p(f), model(f), reading(f))); }, 15},
      {"walters::maglev::linearise_longitudinal", [=](Fuzz& f, Result& r) {
         const auto l = mg::linearise_longitudinal(fuzz_p(f), model(f), f.b(), reading(f), f.d(1e-6)); r(l.A), r(l.B), r(l.G); }, 10},
      {"walters::maglev::coil_gaps", [=](Fuzz& f, Result& r) { const auto g = mg::coil_gaps(fuzz_p(f), fuzz_x(f), fuzz_dist(f), f.b()); for (double v : g.h) r(v); for (double v : g.b) r(v); for (double v : g.yb) r(v); }},
      {"walters::maglev::maglev_loads", [=](Fuzz& f, Result& r) {
         const auto l = mg::maglev_loads(fuzz_p(f), fuzz_x(f), fuzz_c(f), fuzz_dist(f), f.b());
         for (double v : {l.D_A, l.D_M, l.T, l.Z_A, l.Z_M, l.M_A, l.M_M, l.Y_A, l.Y_M, l.N_A, l.N_M, l.L_A, l.L_M}) r(v); }},
      {"walters::maglev::trim_thrust_per_coil", [=](Fuzz& f, Result& r) { r(mg::trim_thrust_per_coil(fuzz_p(f))); }},
      {"walters::maglev::rigid_body_rates", [=](Fuzz& f, Result& r) { put_state(r, mg::rigid_body_rates(fuzz_p(f), fuzz_x(f), fuzz_c(f), fuzz_dist(f), f.b())); }},
      {"walters::maglev::lumped_surface_contribution", [](Fuzz& f, Result& r) {
         const mg::LumpedAeroModel m{f.d(0.0024), f.d(500.0), f.d(20.0), f.d(160.0), f.d(3.0), f.d(4.0)};
         const auto fm = mg::lumped_surface_contribution(m, f.i(3), f.d(0.1)); r(fm.force), r(fm.moment); }},
      {"walters::maglev::surface_contribution", [](Fuzz& f, Result& r) {
         const auto fm = mg::surface_contribution(f.d(0.0024), f.d(500.0), f.d(10.0), f.d(4.0), f.d(100.0), f.d(3.0), f.i(1), f.d(0.1)); r(fm.force), r(fm.moment); }},
      {"walters::maglev::iso2631_wk", [](Fuzz& f, Result& r) { r(mg::iso2631_wk(f.d(5.0))); }},
      {"walters::maglev::iso2631_wd", [](Fuzz& f, Result& r) { r(mg::iso2631_wd(f.d(2.0))); }},
  };
  return t;
}

} // namespace walters::args
