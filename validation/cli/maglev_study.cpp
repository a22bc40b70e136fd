// Study "maglev": the Magneplane's longitudinal motion (Sections 3.3.2, 5.1.1, 5.1.3):
// parameters -> trim -> rigid (6-DOF, Eqs. (3.76)-(3.81)) or flexible (7-DOF, (3.88)-(3.91))
// linear model -> LQR with Bryson maxima -> gains, poles, track-step and frequency responses,
// and the control-mixing table.

#include "maglev_aero.hpp"
#include "maglev_case.hpp"
#include "ride_section.hpp"
#include "study.hpp"

#include "walters/control/bryson.hpp"
#include "walters/control/frequency_response.hpp"
#include "walters/control/lqr.hpp"
#include "stable_intervals.hpp"
#include "walters/control/modes_by_continuation.hpp"
#include "walters/maglev/control_mixing.hpp"
#include "walters/maglev/maglev_state_space.hpp"
#include "walters/maglev/rigid_body_equations.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace walters::cli {

namespace {

struct ParameterKey {
  const char* key;
  const char* name; // row of the former validation/data/maglev_parameters.tsv, used by the audit
  const char* unit;
  Range range;
  const char* doc;
};

const std::vector<ParameterKey>& parameter_keys() {
  static const std::vector<ParameterKey> keys{
    {"vehicle.speed_ft_s", "speed", "ft/s", positive(), "thesis Section 5.1.1 (u0 = 492.2 ft/s)"},
    {"vehicle.wing_arm_ft", "wing_arm", "ft", positive(), "thesis Section 5.1.1 (l_w = 164.04 ft)"},
    {"vehicle.roll_arm_ft", "roll_arm", "ft", positive(), "thesis Section 5.1.1 (l_wr = 3.28 ft)"},
    {"vehicle.wing_area_ft2", "wing_area", "ft^2", positive(), "thesis Section 5.1.1 (S_w = 21.53 ft^2)"},
    {"vehicle.density_slug_ft3", "density", "slug/ft^3", positive(), "thesis Section 5.1.1 (rho = 0.0024 slug/ft^3)"},
    {"vehicle.lift_slope_per_rad", "lift_slope", "1/rad", positive(), "thesis Section 5.1.1 (C_La = 4)"},
    {"vehicle.nominal_gap_ft", "nominal_gap", "ft", positive(), "thesis Section 2.1 (vehicle rides roughly six inches above the track)"},
    {"vehicle.magnetic_height_ft", "magnetic_height", "ft", positive(), "assumption: magnetic centre on the body axis, one body radius (R = 5 ft, thesis Section 5.1.2) above the track"},
    {"vehicle.gravity_ft_s2", "gravity", "ft/s^2", positive(), "standard gravity"},
    {"vehicle.mass_slug", "mass", "slug", positive(), "assumption: about 36 t, a 100-seat vehicle of the Magneplane class (not printed)"},
    {"vehicle.pitch_inertia_slug_ft2", "pitch_inertia", "slug ft^2", positive(), "assumption: uniform slender body 110 ft long, B = m L^2/12 (FVS to box wing 102 ft, thesis Section 5.1.2)"},
    {"vehicle.yaw_inertia_slug_ft2", "yaw_inertia", "slug ft^2", positive(), "assumption: C = B (axisymmetric body)"},
    {"vehicle.roll_inertia_slug_ft2", "roll_inertia", "slug ft^2", positive(), "assumption: thin shell of radius 5 ft, A = m R^2"},
    {"vehicle.coil_arm_ft", "coil_arm", "ft", positive(), "assumption: coil pairs at the centroids of the two halves (+-40 ft, inside the 50 ft surface arm l_1 of thesis Section 5.1.1)"},
    {"vehicle.aft_weight_arm_ft", "aft_weight_arm", "ft", positive(), "assumption: aft half's c.g. 40 ft behind G (equal to coil_arm, so coil and weight moments on the aft half balance at trim)"},
    {"vehicle.coil_cant_rad", "coil_cant", "rad", {0.0, 1.5707963267948966, false, true}, "assumption: levitation coils canted 30 deg on the rounded trough"},
    {"vehicle.levitation_exponent", "levitation_exponent", "-", positive(), "assumption: force ~ (h0/(h0+h))^1; gives rigid heave 1.19 Hz and pitch 1.50 Hz, comparable to the bending frequencies studied (thesis Section 4.1)"},
    {"vehicle.propulsion_gap_ft", "propulsion_gap", "ft", positive(), "assumption: equal to h0"},
    {"vehicle.propulsion_exponent", "propulsion_exponent", "-", positive(), "assumption"},
    {"vehicle.propulsion_arm_ft", "propulsion_arm", "ft", positive(), "assumption: equal to coil_arm"},
    {"vehicle.cg_depth_ft", "cg_depth", "ft", non_negative(), "assumption: c.g. 1 ft below the magnetic centre"},
    {"vehicle.aero_depth_ft", "aero_depth", "ft", non_negative(), "assumption: aerodynamic centre at the magnetic centre"},
    {"vehicle.drag_area_ft2", "drag_area", "ft^2", non_negative(), "assumption: S_R C_D = 0.2 x frontal area pi (5 ft)^2"},
    {"vehicle.magnetic_drag_ratio", "magnetic_drag_ratio", "-", non_negative(), "assumption: magnetic drag/lift 2 percent at u_R"},
    {"vehicle.reference_speed_ft_s", "reference_speed", "ft/s", positive(), "assumption: u_R = u0"},
    {"vehicle.lateral_stiffness_lbf_ft", "lateral_stiffness", "lbf/ft", positive(), "assumption: mg/h0 per propulsion coil (lateral model only)"},
    {"vehicle.body_side_area_ft2", "body_side_area", "ft^2", non_negative(), "assumption: 110 ft x 10 ft"},
    {"vehicle.body_lift_slope_per_rad", "body_lift_slope", "1/rad", non_negative(), "assumption"},
    {"vehicle.body_arm_ft", "body_arm", "ft", non_negative(), "assumption"},
    {"bryson.z_ft", "max_z", "ft", positive(), "assumption: Bryson maximum, 1/5 of the gap"},
    {"bryson.w_ft_s", "max_w", "ft/s", positive(), "assumption: Bryson maximum"},
    {"bryson.theta_rad", "max_theta", "rad", positive(), "assumption: Bryson maximum, 0.2 ft at the coils"},
    {"bryson.q_rad_s", "max_q", "rad/s", positive(), "assumption: Bryson maximum"},
    {"bryson.delta_rad", "max_delta", "rad", positive(), "assumption: Bryson maximum, as theta"},
    {"bryson.nu_rad_s", "max_nu", "rad/s", positive(), "assumption: Bryson maximum, as q"},
    {"bryson.alpha_rad", "max_alpha", "rad", positive(), "assumption: Bryson maximum of every surface angle (about 6 deg)"},
    {"bryson.control_weight", "bryson_rho", "-", positive(), "assumption: Bryson control-weight factor"},
  };
  return keys;
}

// The lateral open loop (states y, v, psi, r, phi, p; controls alpha_y, alpha_ya, alpha_ro; side
// gust v_G): central differences of the rigid-body equations (3.76)-(3.87) about the rigid
// longitudinal trim, controls and disturbances zero.
struct LateralModel {
  Eigen::MatrixXd A, B, G;
};

LateralModel lateral_model(const walters::maglev::MaglevParameters& p) {
  namespace mg = walters::maglev;
  const Eigen::VectorXd tr = mg::longitudinal_trim(p, mg::MaglevModel::rigid);
  mg::MaglevState x0;
  x0.z = tr(0);
  x0.w = tr(1);
  x0.theta = tr(2);
  x0.q = tr(3);
  x0.u = p.speed;
  double mg::MaglevState::*const lateral[] = {&mg::MaglevState::y, &mg::MaglevState::v, &mg::MaglevState::psi,
                                              &mg::MaglevState::r, &mg::MaglevState::phi, &mg::MaglevState::p};
  const double h = 1e-6;
  LateralModel m{Eigen::MatrixXd(6, 6), Eigen::MatrixXd(6, 3), Eigen::MatrixXd(6, 1)};
  auto column = [&](Eigen::MatrixXd& out, int j, const auto& plus, const auto& minus) {
    for (int i = 0; i < 6; ++i) out(i, j) = (plus.*lateral[i] - minus.*lateral[i]) / (2.0 * h);
  };
  for (int j = 0; j < 6; ++j) {
    mg::MaglevState xp = x0, xm = x0;
    xp.*lateral[j] += h;
    xm.*lateral[j] -= h;
    column(m.A, j, mg::rigid_body_rates(p, xp, {}, {}), mg::rigid_body_rates(p, xm, {}, {}));
  }
  double mg::MaglevControls::*const controls[] = {&mg::MaglevControls::alpha_y, &mg::MaglevControls::alpha_ya,
                                                  &mg::MaglevControls::alpha_ro};
  for (int j = 0; j < 3; ++j) {
    mg::MaglevControls cp, cm;
    cp.*controls[j] = h;
    cm.*controls[j] = -h;
    column(m.B, j, mg::rigid_body_rates(p, x0, cp, {}), mg::rigid_body_rates(p, x0, cm, {}));
  }
  mg::MaglevDisturbance dp, dm;
  dp.v_gust = h;
  dm.v_gust = -h;
  column(m.G, 0, mg::rigid_body_rates(p, x0, {}, dp), mg::rigid_body_rates(p, x0, {}, dm));
  return m;
}

} // namespace

Schema maglev_schema() {
  Schema s;
  s.study = "maglev";
  s.title = "Magneplane maglev vehicle: trim, linear model, LQR, track response";
  s.reference = "Sections 3.3.2, 3.3.3, 5.1.1, 5.1.3; Eqs. (3.76)-(3.91)";
  for (const auto& k : parameter_keys()) s.keys.push_back(number(k.key, k.unit, k.range, std::nullopt, k.doc));
  s.keys.push_back(text("design.model", {"flexible", "rigid"}, "flexible",
                        "flexible: 7-DOF model with the bending mode (Eqs. (3.88)-(3.91)); rigid: 6-DOF (3.76)-(3.81)"));
  s.keys.push_back(number("design.bending_frequency_hz", "Hz", positive(), 1.5,
                          "bending frequency of the flexible model (Section 4.1 studies 1-2 Hz)"));
  s.keys.push_back(text("design.bending_surface", {"yes", "no"}, "yes",
                        "whether the bending-mode surface control alpha_B is available (flexible model)"));
  s.keys.push_back(text("design.weight_bending", {"yes", "no"}, "yes",
                        "whether delta and nu enter the LQR state weight (flexible model)"));
  s.keys.push_back(text("design.robust", {"yes", "no"}, "yes",
                        "whether the robust output-feedback H-infinity design (result designs.robust, flexible model) is "
                        "synthesised; about 40 ms of each run, so \"no\" makes long sweeps of a physical key several times "
                        "faster (designs.robust then says why it is not available)"));
  s.keys.push_back(number("response.track_step_ft", "ft", any_finite(), 0.1, "height of the track step z_T"));
  s.keys.push_back(number("response.duration_s", "s", {0.0, 600.0, true, false}, 5.0,
                          "length of the track-step response (at most 600 s: the RK4 step follows the fastest pole)"));
  s.keys.push_back(number("response.f_min_hz", "Hz", positive(), 0.01, "lowest frequency of |z/z_T|"));
  s.keys.push_back(number("response.f_max_hz", "Hz", positive(), 10.0, "highest frequency of |z/z_T|"));
  for (auto& k : maglev_aero_keys()) s.keys.push_back(std::move(k));
  s.results = {
      {"state_order", "-", "[z, w, theta, q] or [z, w, theta, q, delta, nu]"},
      {"controls", "-", "[alpha_z, alpha_p] or [alpha_z, alpha_p, alpha_B]"},
      {"trim", "ft, rad", "trim values of the states"},
      {"A", "SI (ft, s, rad)", "state matrix, nested rows"},
      {"B", "per rad", "control matrix"},
      {"G", "-", "disturbance matrix, columns (z_T, w_G)"},
      {"K", "rad per state unit", "LQR gain, u = -K (x - trim)"},
      {"closed_loop_poles", "1/s", "eigenvalues of A - B K as [[re, im], ...]"},
      {"open_loop_poles", "1/s", "eigenvalues of A"},
      {"open_loop_modes", "rad/s, -",
       "the open-loop modes [{name, omega_rad_s, damping, poles, stable}], named by continuation from the "
       "uncoupled heave (z, w), pitch (theta, q) and bending (delta, nu) subsystems, independent of any weight "
       "and unit; a real root is its own mode (NAME_divergence or NAME_subsidence)"},
      {"open_loop_stable", "-", "whether every open-loop pole has a negative real part"},
      {"lateral", "SI (ft, s, rad)",
       "the lateral open loop of the rigid vehicle (states y, v, psi, r, phi, p; central differences of Eqs. "
       "(3.76)-(3.87) about the longitudinal trim): A, B (alpha_y, alpha_ya, alpha_ro), G (side gust v_G), open_loop_poles, "
       "open_loop_modes named by continuation "
       "from the uncoupled sway (y, v), yaw (psi, r) and roll (phi, p) subsystems"},
      {"designs", "Hz", "flexible model only: lqr and robust (the output-feedback H-infinity design robust over f in [0.75, 2.5] Hz, sensors z, theta, q, q + nu: controller (A, B, C, D), uncertainty_channel_hinf_norm), each with stable_f_interval_Hz, the exact interval of f around design.bending_frequency_hz on which the loop is stable at the case's trim, [lower, upper] (null = unbounded; 0 = stable down to f = 0)"},
      {"track_step", "ft, rad", "peak |z - z_T| and the final z, theta (and delta) of the linear closed-loop step"},
      {"control_mixing", "-", "surface angles per control angle (6 x 5, Section 5.1.3)"},
      {"aero_model", "-, 1/rad, ft^2",
       "model, the lumped lift_slope_per_rad used, its scale on vehicle.lift_slope_per_rad, vortex_lattice_panels and "
       "per surface (empty for empirical): name, area_ft2, aspect_ratio, CLa_eq3_1_per_rad, CLa_lifting_line_per_rad, "
       "y0_over_s_lifting_line, CLa_vortex_lattice_per_rad, y_cp_over_s_vortex_lattice, x_cp_over_chord_vortex_lattice "
       "(extrapolated) and CLa_vortex_lattice_finest_per_rad (the lattice at the case's panels)"},
  };
  s.cross_check = [](const Case& c) {
    std::vector<std::string> p;
    if (c.num("response.f_max_hz") <= c.num("response.f_min_hz"))
      p.push_back(c.where("response.f_max_hz") + " must be > response.f_min_hz = " + num(c.num("response.f_min_hz")) +
                  ", got " + num(c.num("response.f_max_hz")));
    if (c.num("vehicle.cg_depth_ft") >= c.num("vehicle.magnetic_height_ft"))
      p.push_back(c.where("vehicle.cg_depth_ft") + " must be < vehicle.magnetic_height_ft = " +
                  num(c.num("vehicle.magnetic_height_ft")) + " (the centre of gravity above the track), got " +
                  num(c.num("vehicle.cg_depth_ft")));
    for (auto& q : maglev_aero_checks(c)) p.push_back(std::move(q));
    for (auto& q : ride_section::cross_check(c, ride_section::Vehicle::maglev)) p.push_back(std::move(q));
    return p;
  };
  ride_section::add_to_schema(s, ride_section::Vehicle::maglev);
  return s;
}

std::map<std::string, double> maglev_values(const Case& c) {
  std::map<std::string, double> v;
  for (const auto& k : parameter_keys()) v[k.name] = c.num(k.key);
  return v;
}

Outcome run_maglev(const Case& c) {
  namespace mg = walters::maglev;
  namespace ctl = walters::control;
  const double two_pi = 2.0 * std::numbers::pi;
  const auto v = maglev_values(c);
  mg::MaglevParameters p;
  p.mass = v.at("mass");
  p.pitch_inertia = v.at("pitch_inertia");
  p.roll_inertia = v.at("roll_inertia");
  p.yaw_inertia = v.at("yaw_inertia");
  p.gravity = v.at("gravity");
  p.density = v.at("density");
  p.speed = v.at("speed");
  p.wing_area = v.at("wing_area");
  p.wing_arm = v.at("wing_arm");
  p.roll_arm = v.at("roll_arm");
  const MaglevAero aero = maglev_aero(c, v.at("lift_slope"));
  p.lift_slope = v.at("lift_slope") * aero.scale;
  p.body_side_area = v.at("body_side_area");
  p.body_lift_slope = v.at("body_lift_slope");
  p.body_arm = v.at("body_arm");
  p.drag_area = v.at("drag_area");
  p.magnetic_drag_ratio = v.at("magnetic_drag_ratio");
  p.reference_speed = v.at("reference_speed");
  p.nominal_gap = v.at("nominal_gap");
  p.levitation_exponent = v.at("levitation_exponent");
  p.coil_cant = v.at("coil_cant");
  p.coil_arm = v.at("coil_arm");
  p.propulsion_gap = v.at("propulsion_gap");
  p.propulsion_exponent = v.at("propulsion_exponent");
  p.propulsion_arm = v.at("propulsion_arm");
  p.magnetic_height = v.at("magnetic_height");
  p.cg_depth = v.at("cg_depth");
  p.aero_depth = v.at("aero_depth");
  p.lateral_stiffness = v.at("lateral_stiffness");
  p.aft_weight_arm = v.at("aft_weight_arm");
  const bool flexible = c.text("design.model") == "flexible";
  p.bending_frequency = two_pi * c.num("design.bending_frequency_hz");
  const bool surface = flexible && c.text("design.bending_surface") == "yes";
  const bool flex_cost = flexible && c.text("design.weight_bending") == "yes";
  const auto model = flexible ? mg::MaglevModel::flexible : mg::MaglevModel::rigid;

  const mg::LongitudinalModel lin = mg::linearise_longitudinal(p, model, surface);
  const Eigen::VectorXd trim = mg::longitudinal_trim(p, model);
  const Eigen::Index n = lin.A.rows(), m = lin.B.cols();
  const Eigen::Index outputs = flex_cost ? 6 : 4;
  const Eigen::MatrixXd cy = Eigen::MatrixXd::Identity(n, n).topRows(outputs);
  Eigen::VectorXd ymax(outputs);
  if (outputs == 6)
    ymax << v.at("max_z"), v.at("max_w"), v.at("max_theta"), v.at("max_q"), v.at("max_delta"), v.at("max_nu");
  else
    ymax << v.at("max_z"), v.at("max_w"), v.at("max_theta"), v.at("max_q");
  const auto w = ctl::bryson_weights(cy, ymax, Eigen::VectorXd::Constant(m, v.at("max_alpha")), v.at("bryson_rho"));
  const auto lq = ctl::lqr(lin.A, lin.B, w.Q, w.R);
  const Eigen::MatrixXd a_cl = lin.A - lin.B * lq.G;
  const Eigen::VectorXcd poles = a_cl.eigenvalues();
  const Eigen::VectorXcd open = lin.A.eigenvalues();

  Outcome o;
  auto& r = o.result;
  const std::vector<std::string> states = flexible ? std::vector<std::string>{"z", "w", "theta", "q", "delta", "nu"}
                                                   : std::vector<std::string>{"z", "w", "theta", "q"};
  const std::vector<std::string> controls = surface ? std::vector<std::string>{"alpha_z", "alpha_p", "alpha_B"}
                                                    : std::vector<std::string>{"alpha_z", "alpha_p"};
  r["state_order"] = states;
  r["controls"] = controls;
  std::vector<ride_section::Design> ride_designs{ride_section::state_feedback("lqr", lin.B, controls, lq.G)};
  r["trim"] = std::vector<double>(trim.data(), trim.data() + trim.size());
  r["A"] = rows_json(lin.A);
  r["B"] = rows_json(lin.B);
  r["G"] = rows_json(lin.G);
  r["K"] = rows_json(lq.G);
  r["closed_loop_poles"] = complex_json(poles);
  r["open_loop_poles"] = complex_json(open);
  std::vector<ctl::StateGroup> groups{{{0, 1}, {"heave"}}, {{2, 3}, {"pitch"}}};
  if (flexible) groups.push_back({{4, 5}, {"bending"}});
  const auto modes = ctl::modes_by_continuation(lin.A, groups);
  const bool open_stable = std::all_of(modes.begin(), modes.end(), [](const auto& md) { return md.stable; });
  r["open_loop_modes"] = modes_json(modes);
  r["open_loop_stable"] = open_stable;
  const LateralModel lat = lateral_model(p);
  const Eigen::MatrixXd& a_lat = lat.A;
  const auto lateral_modes = ctl::modes_by_continuation(a_lat, {{{0, 1}, {"sway"}}, {{2, 3}, {"yaw"}}, {{4, 5}, {"roll"}}});
  r["lateral"] = {{"state_order", {"y", "v", "psi", "r", "phi", "p"}},
                  {"controls", {"alpha_y", "alpha_ya", "alpha_ro"}},
                  {"A", rows_json(a_lat)},
                  {"B", rows_json(lat.B)},
                  {"G", rows_json(lat.G)},
                  {"open_loop_poles", complex_json(a_lat.eigenvalues())},
                  {"open_loop_modes", modes_json(lateral_modes)}};
  if (flexible) {
    // Exact intervals of f: at the case's trim the rates are affine in omega_B^2 (spring moment).
    namespace rd = robust_designs;
    const double w2 = p.bending_frequency * p.bending_frequency;
    const Eigen::MatrixXd a1 = rd::maglev_stiffness_derivative(p, c.num("design.bending_frequency_hz"), surface);
    const auto to_f = [two_pi](double a) { return a > 0.0 ? std::sqrt(a) / two_pi : 0.0; };
    nlohmann::ordered_json designs;
    const auto lqr_loop = [&](double a) { return Eigen::MatrixXd(lin.A + (a - w2) * a1 - lin.B * lq.G); };
    designs["lqr"] = {{"stable_f_interval_Hz", walters::cli::stable_interval_json(lqr_loop, w2, 2.0 * w2, to_f)}};
    try {
      if (c.text("design.robust") == "no") throw std::runtime_error("not synthesised: design.robust = \"no\"");
      rd::Plant pl = rd::maglev_plant(p, c.num("design.bending_frequency_hz"), surface);
      const auto plant = [&](double a) {
        rd::Plant shifted = pl;
        shifted.A += (a - w2) * a1;
        return shifted;
      };
      Eigen::MatrixXd q, rw;
      rd::maglev_weights(v, m, q, rw);
      const double lo = std::pow(two_pi * rd::robust_choices::f_range[0], 2), hi = std::pow(two_pi * rd::robust_choices::f_range[1], 2);
      const auto robust = cached_robust_design(plant(0.5 * (lo + hi)), a1, lo, hi, q, rw, rd::choices::maglev_track_intensity,
                                            rd::robust_choices::robust_target);
      const Eigen::MatrixXd cz = Eigen::MatrixXd::Identity(1, n);
      const auto loop = [&](double a) { return Eigen::MatrixXd(rd::closed(plant(a), cz, robust.design).A); };
      ride_designs.push_back({"robust", lin.B, controls, robust.design.K, pl.Cs});
      designs["robust"] = {{"controller", {{"A", rows_json(robust.design.K.A)}, {"B", rows_json(robust.design.K.B)},
                                           {"C", rows_json(robust.design.K.C)}, {"D", rows_json(robust.design.K.D)}}},
                           {"sensors", {"z", "theta", "q", "q + nu"}},
                           {"uncertainty_channel_hinf_norm", robust.delta_norm},
                           {"stable_f_interval_Hz", walters::cli::stable_interval_json(loop, w2, 2.0 * w2, to_f)}};
    } catch (const std::exception& e) { // no robust design for this vehicle: say why
      designs["robust"] = {{"not_available", e.what()}};
    }
    r["designs"] = designs;
  }

  // Track step, linear closed loop x' = A_cl x + G_zT z_T (deviation from trim), RK4.
  const Eigen::VectorXd gz = lin.G.col(0) * c.num("response.track_step_ft");
  const double t_end = c.num("response.duration_s");
  const double fastest = poles.cwiseAbs().maxCoeff();
  const int steps = std::max(2000, static_cast<int>(std::ceil(t_end * fastest * 4.0)));
  const double dt = t_end / steps;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  auto f = [&](const Eigen::VectorXd& s) -> Eigen::VectorXd { return a_cl * s + gz; };
  Figure fs{"track_step", "Maglev closed-loop response to a track step (linear model)",
            flexible ? std::vector<std::string>{"t_s", "z_ft", "theta_rad", "delta_rad"}
                     : std::vector<std::string>{"t_s", "z_ft", "theta_rad"},
            {}, 0, flexible ? std::vector<int>{1, 2, 3} : std::vector<int>{1, 2},
            "set xlabel 'time (s)'\nset ylabel 'deviation from trim (ft, rad)'\nset key top right", "l", {}};
  const int every = std::max(1, steps / 1000);
  double peak = 0.0;
  for (int i = 0; i <= steps; ++i) {
    if (i % every == 0 || i == steps) {
      std::vector<double> row{i * dt, x(0), x(2)};
      if (flexible) row.push_back(x(4));
      fs.rows.push_back(row);
    }
    peak = std::max(peak, std::abs(x(0) - c.num("response.track_step_ft")));
    if (i == steps) break;
    const Eigen::VectorXd k1 = f(x), k2 = f(x + 0.5 * dt * k1), k3 = f(x + 0.5 * dt * k2), k4 = f(x + dt * k3);
    x += dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  r["track_step"] = {{"step_ft", c.num("response.track_step_ft")},
                     {"peak_gap_change_ft", peak},
                     {"final_z_ft", x(0)},
                     {"final_theta_rad", x(2)},
                     {"final_delta_rad", flexible ? nlohmann::ordered_json(x(4)) : nlohmann::ordered_json()}};

  // |z/z_T| of the closed loop.
  const int nf = 400;
  Eigen::VectorXd f_hz(nf);
  const double f0 = c.num("response.f_min_hz"), f1 = c.num("response.f_max_hz");
  for (int i = 0; i < nf; ++i) f_hz(i) = f0 * std::pow(f1 / f0, static_cast<double>(i) / (nf - 1));
  Eigen::MatrixXd cz = Eigen::MatrixXd::Zero(1, n);
  cz(0, 0) = 1.0;
  const auto fr = ctl::frequency_response(a_cl, lin.G.col(0), cz, Eigen::MatrixXd::Zero(1, 1), two_pi * f_hz);
  const Eigen::VectorXd db = fr.magnitude_db(0, 0);
  Figure ff{"track_frequency_response", "Maglev closed loop: vertical motion per track input |z/z_T|",
            {"f_Hz", "z_over_zT_dB"}, {}, 0, {1},
            "set logscale x\nset xlabel 'frequency (Hz)'\nset ylabel '|z/z_T| (dB)'\nset key top right", "l", {}};
  for (int i = 0; i < nf; ++i) ff.rows.push_back({f_hz(i), db(i)});
  o.figures = {fs, ff};

  const Eigen::MatrixXd mix = mg::surface_from_control_matrix();
  r["control_mixing"] = rows_json(mix);
  r["aero_model"] = aero.json;

  o.summary = {{"open_loop_max_real_part", "1/s", open.real().maxCoeff()},
               {"closed_loop_max_real_part", "1/s", poles.real().maxCoeff()},
               {"peak_gap_change", "ft", peak},
               {"final_z", "ft", x(0)}};
  for (const auto& m : lateral_modes) o.summary.push_back({"lateral_" + m.name + "_omega", "rad/s", m.omega_rad_s});
  for (const auto& m : modes) {
    o.summary.push_back({"open_loop_" + m.name + "_omega", "rad/s", m.omega_rad_s});
    o.summary.push_back({"open_loop_" + m.name + "_damping", "-", m.damping});
  }
  std::string& md = o.report;
  md += aero.markdown;
  md += "### Open-loop modes (no control)\n\n";
  md += open_loop_markdown(modes, flexible ? "heave (z, w), pitch (θ, q) and bending (δ, ν) subsystems"
                                           : "heave (z, w) and pitch (θ, q) subsystems", "");
  md += "\n### Lateral open loop (rigid vehicle, no control)\n\n" +
        open_loop_markdown(lateral_modes, "sway (y, v), yaw (ψ, r) and roll (φ, p) subsystems", "");
  md += "\n### Linear model (" + std::string(flexible ? "flexible, 7-DOF" : "rigid, 6-DOF") + "), longitudinal states\n\nA:\n\n" +
        markdown_matrix(lin.A, states, states) + "\nB:\n\n" + markdown_matrix(lin.B, states, controls) +
        "\n### LQR gain K (u = -K (x - trim))\n\n" + markdown_matrix(lq.G, controls, states) + "\nclosed-loop poles (1/s):";
  for (Eigen::Index i = 0; i < poles.size(); ++i)
    md += std::string(i ? ", " : " ") + pole_text(poles(i));
  md += "\n\n### Track step of " + num(c.num("response.track_step_ft")) + " ft (linear closed loop, " + num(t_end) +
        " s)\n\nlargest |z − z_T| " + num(peak) + " ft; at the end z = " + num(x(0)) + " ft, θ = " + num(x(2)) + " rad" +
        (flexible ? ", δ = " + num(x(4)) + " rad" : std::string()) + ".\n\n### Control mixing (surfaces per control, Section 5.1.3)\n\n" +
        markdown_matrix(mix, {"α1", "α2", "α3", "α4", "α5", "α6"}, {"α_z", "α_p", "α_y", "α_ya", "α_ro"}) +
        "\nFigures: `figures/track_step.csv|svg`, `figures/track_frequency_response.csv|svg`.\n";

  // Ride quality under the disturbance sections: accelerations z'' - x q' at x = +station
  // (front) and 0 (centre); the rear (x = -station) on the aft half, z'' - x (q' - nu').
  const double ls = c.num("ride.station_ft");
  ride_section::Plant rp{lin.A, lin.G, Eigen::MatrixXd::Zero(3, n), Eigen::MatrixXd::Zero(3, n), 0.3048, states, 0, 1, 0, 0, "z/z_T", ""};
  const bool lateral_stable = std::all_of(lateral_modes.begin(), lateral_modes.end(), [](const auto& md) { return md.stable; });
  rp.w_d_reason = std::string("the designs act on the longitudinal motion only; the lateral model (field lateral) has no design") +
                  (lateral_stable ? "" : ", and its open loop is unstable, so it has no stationary lateral acceleration to weight");
  rp.acc_rate.col(1).setOnes();
  rp.acc_rate(0, 3) = -ls;
  rp.acc_rate(2, 3) = ls;
  if (flexible) rp.acc_rate(2, 5) = -ls;
  ride_section::RideOutcome ride = ride_section::evaluate(c, ride_section::Vehicle::maglev, rp, ride_designs, p.speed);
  r["ride"] = std::move(ride.json);
  for (auto& fg : ride.figures) o.figures.push_back(std::move(fg));
  for (auto& sv : ride.summary) o.summary.push_back(std::move(sv));
  md += "\n" + ride.markdown;
  return o;
}

} // namespace walters::cli
