// Study "towed": the towed vehicle of Sections 3.3.1 and 5.2 (geometry -> derivatives ->
// A, B, L of Eq. (3.75) -> LQR with Bryson maxima -> gains, poles, margins, gust response,
// flexible-mode table).

#include "stable_intervals.hpp"
#include "study.hpp"
#include "towed_case.hpp"

#include "walters/control/frequency_response.hpp"
#include "walters/control/lqr_margins.hpp"
#include "walters/towed/modal_control.hpp"
#include "walters/towed/spring_stiffness.hpp"
#include "walters/towed/towed_state_space.hpp"

#include <cmath>

namespace walters::cli {

using namespace walters::towed;

Schema towed_schema() {
  const BrysonMaxima b = nominal_bryson_maxima();
  Schema s;
  s.study = "towed";
  s.title = "towed vehicle with a flexible aft body";
  s.reference = "Sections 3.3.1, 3.3.3, 5.2; Eqs. (3.59)-(3.75); Figures 5-18 to 5-20";
  s.keys = {
      number("fore_ring.radius_m", "m", positive(), std::nullopt, "fore ring radius R_F (Figure 3-24)"),
      number("fore_ring.chord_m", "m", positive(), std::nullopt, "fore ring chord c_F"),
      number("fore_ring.arm_m", "m", positive(), std::nullopt, "fore ring centre to vehicle c.g., l_F"),
      number("aft_ring.radius_m", "m", positive(), std::nullopt, "aft ring radius R"),
      number("aft_ring.chord_m", "m", positive(), std::nullopt, "aft ring chord c"),
      number("aft_ring.arm_m", "m", positive(), std::nullopt, "vehicle c.g. to aft ring centre, l"),
      number("mass.vehicle_kg", "kg", positive(), std::nullopt, "complete vehicle mass m"),
      number("mass.aft_body_kg", "kg", positive(), std::nullopt, "aft body mass m_A (< m)"),
      number("mass.pitch_inertia_kg_m2", "kg m^2", positive(), std::nullopt,
             "pitch inertia B of the complete vehicle about its c.g."),
      number("mass.aft_pitch_inertia_kg_m2", "kg m^2", positive(), std::nullopt,
             "pitch inertia B_A of the aft body about the hinge"),
      number("mass.hinge_offset_c1_m", "m", any_finite(), 0.0, "hinge offset c1 of B_1 = B_A + m_A c1 c3 (Section 3.3.1)"),
      number("mass.tow_arm_c2_m", "m", any_finite(), 0.0, "moment arm c2 of the tow force about the c.g."),
      number("mass.aft_cg_c3_m", "m", any_finite(), std::nullopt, "hinge to aft body c.g., c3"),
      number("flight.air_density_kg_m3", "kg/m^3", positive(), std::nullopt, "air density rho"),
      number("flight.speed_m_s", "m/s", positive(), std::nullopt, "towing speed U0 = u0"),
      number("flight.lift_N", "N", positive(), std::nullopt, "net steady vehicle lift L_v"),
      number("flight.zero_lift_drag_coefficient", "-", non_negative(), std::nullopt,
             "zero-lift drag coefficient C_D0 on the aft ring area S"),
      number("spring.k_N_m", "N m", positive(), std::nullopt, "hinge spring stiffness k (per rad) of the model A, B, L"),
      number("bending_flaps.chord_ratio", "-", open_unit(), 0.25,
             "flap chord / ring chord E of the bending-mode flaps; sets dC_M/dxi by thin-aerofoil theory "
             "(unstated in the thesis; 0.25 is this project's choice)"),
      text("lqr.controls", {"eta_and_xi", "eta_only"}, "eta_and_xi",
           "controls of the design reported as K and closed_loop_poles (both designs are in `designs`)"),
      number("bryson.u_m_s", "m/s", positive(), b.u, "Bryson maximum of u (Section 3.3.3; project choice)"),
      number("bryson.w_m_s", "m/s", positive(), b.w, "Bryson maximum of w"),
      number("bryson.theta_rad", "rad", positive(), b.theta, "Bryson maximum of theta"),
      number("bryson.q_rad_s", "rad/s", positive(), b.q, "Bryson maximum of q"),
      number("bryson.delta_rad", "rad", positive(), b.delta, "Bryson maximum of the bending angle delta"),
      number("bryson.nu_rad_s", "rad/s", positive(), b.nu, "Bryson maximum of the bending rate nu"),
      number("bryson.eta_rad", "rad", positive(), b.eta, "Bryson maximum of the pitch control eta"),
      number("bryson.xi_rad", "rad", positive(), b.xi, "Bryson maximum of the bending-mode control xi"),
      number("bryson.control_weight", "-", positive(), b.rho, "control weight rho of R = rho diag(1/u_max^2)"),
      number_list("flexible_mode_table.k_N_m", "N m", positive(), std::vector<double>{1000, 2000, 4000},
                  "stiffnesses of the flexible-mode table (with spring.k_N_m added); Figures 5-18 to 5-20"),
      number("gust_response.omega_min_rad_s", "rad/s", positive(), 0.1, "lowest frequency of the gust response"),
      number("gust_response.omega_max_rad_s", "rad/s", positive(), 1000.0, "highest frequency of the gust response"),
      integer("gust_response.points", at_least(2), 500, "log-spaced frequencies of the gust response"),
  };
  s.results = {
      {"A", "SI (Eq. 3.75)", "system matrix, rows in state order (u, w, theta, q, delta, nu)"},
      {"B", "SI", "control matrix, rows as A, columns (eta, xi)"},
      {"L", "SI", "gust column w_F, rows as A"},
      {"K", "SI", "LQR gain of the design chosen by lqr.controls, u = -K x (1x6 or 2x6)"},
      {"closed_loop_poles", "1/s", "eigenvalues of A - B K as [[re, im], ...]"},
      {"state_order", "-", "[\"u\", \"w\", \"theta\", \"q\", \"delta\", \"nu\"]"},
      {"geometry", "m^2, -", "S, S_F, A, A_F"},
      {"aerodynamics", "SI", "C_Lv, CLa_v_per_rad, C_Dv, D_v_N, ring slopes, control slope, dCm_dxi_per_rad"},
      {"derivatives", "SI", "dimensional stability and control derivatives (Section 5.2.1)"},
      {"short_period", "rad/s, N m", "rigid short-period eigenvalue and k = omega_d^2 B_A (the thesis's way of choosing k)"},
      {"designs", "SI", "eta_only and eta_and_xi: K, closed_loop_poles, margins (return difference, per-channel gain and phase margins; null = infinite), stable_k_interval_N_m (exact interval of k around spring.k_N_m on which the loop is stable, [lower, upper], null = unbounded); robust: the output-feedback H-infinity design robust over k in [1000, 4000] N m (sensors theta, q, q + nu), its controller (A, B, C, D), uncertainty_channel_hinf_norm (< 1: stable over the range by small gain) and stable_k_interval_N_m"},
      {"flexible_mode_table", "rad/s, -, dB", "per k: frequency, damping ratio and gust peak of the flexible mode, open loop and both designs"},
  };
  s.cross_check = [](const Case& c) {
    std::vector<std::string> p;
    if (c.num("mass.aft_body_kg") >= c.num("mass.vehicle_kg"))
      p.push_back(c.where("mass.aft_body_kg") + " must be < mass.vehicle_kg = " + num(c.num("mass.vehicle_kg")) +
                  " (the aft body is part of the vehicle), got " + num(c.num("mass.aft_body_kg")));
    if (c.num("gust_response.omega_max_rad_s") <= c.num("gust_response.omega_min_rad_s"))
      p.push_back(c.where("gust_response.omega_max_rad_s") + " must be > gust_response.omega_min_rad_s = " +
                  num(c.num("gust_response.omega_min_rad_s")) + ", got " + num(c.num("gust_response.omega_max_rad_s")));
    return p;
  };
  return s;
}

TowedCase towed_case(const Case& c) {
  TowedCase t;
  t.geometry = {c.num("fore_ring.radius_m"), c.num("fore_ring.chord_m"), c.num("fore_ring.arm_m"),
                c.num("aft_ring.radius_m"),  c.num("aft_ring.chord_m"),  c.num("aft_ring.arm_m")};
  t.body = {c.num("mass.vehicle_kg"),           c.num("mass.aft_body_kg"),     c.num("mass.pitch_inertia_kg_m2"),
            c.num("mass.aft_pitch_inertia_kg_m2"), c.num("mass.hinge_offset_c1_m"), c.num("mass.tow_arm_c2_m"),
            c.num("mass.aft_cg_c3_m")};
  t.flight = {c.num("flight.air_density_kg_m3"), c.num("flight.speed_m_s"), c.num("flight.lift_N"),
              c.num("flight.zero_lift_drag_coefficient")};
  t.k = c.num("spring.k_N_m");
  t.flap_chord_ratio = c.num("bending_flaps.chord_ratio");
  t.maxima = {c.num("bryson.u_m_s"),     c.num("bryson.w_m_s"),    c.num("bryson.theta_rad"),
              c.num("bryson.q_rad_s"),   c.num("bryson.delta_rad"), c.num("bryson.nu_rad_s"),
              c.num("bryson.eta_rad"),   c.num("bryson.xi_rad"),   c.num("bryson.control_weight")};
  t.table_k = c.list("flexible_mode_table.k_N_m");
  t.omega_min = c.num("gust_response.omega_min_rad_s");
  t.omega_max = c.num("gust_response.omega_max_rad_s");
  t.omega_points = static_cast<int>(c.integer("gust_response.points"));
  return t;
}

namespace {

nlohmann::ordered_json margins_json(const walters::control::LqrMargins& m) {
  nlohmann::ordered_json j;
  j["min_return_difference"] = m.min_return_difference;
  j["omega_at_min_rad_s"] = m.omega_at_min;
  j["guaranteed_margins_hold"] = m.guaranteed_margins_hold;
  auto finite_or_null = [](double v) { return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(); };
  nlohmann::ordered_json ch = nlohmann::ordered_json::array();
  for (const auto& c : m.channels)
    ch.push_back({{"gain_lower", finite_or_null(c.gain_lower)},
                  {"gain_upper", finite_or_null(c.gain_upper)},
                  {"phase_margin_deg", finite_or_null(c.phase_margin_deg)}});
  j["channels"] = ch;
  return j;
}

Eigen::MatrixXd control_weight(const BrysonMaxima& w, ControlSet set) {
  const int m = set == ControlSet::eta_only ? 1 : 2;
  Eigen::MatrixXd r = Eigen::MatrixXd::Zero(m, m);
  r(0, 0) = w.rho / (w.eta * w.eta);
  if (m == 2) r(1, 1) = w.rho / (w.xi * w.xi);
  return r;
}

} // namespace

Outcome run_towed(const Case& c) {
  const TowedCase t = towed_case(c);
  Outcome o;
  auto& r = o.result;
  const double dcm = thin_aerofoil_flap_moment_slope(t.flap_chord_ratio);
  const TowedAerodynamics a = stability_derivatives(t.geometry, t.flight, dcm);
  const SteadyFlight sf{t.flight.u0, t.flight.L_v, a.D_v};
  const StateSpace s = towed_state_space(t.body, sf, a.d, t.k);

  r["state_order"] = {"u", "w", "theta", "q", "delta", "nu"};
  r["A"] = rows_json(s.A);
  r["B"] = rows_json(s.B);
  r["L"] = rows_json(s.L);
  const ControlSet chosen = c.text("lqr.controls") == "eta_only" ? ControlSet::eta_only : ControlSet::eta_and_xi;
  const ModalDesign d_eta = modal_lqr(s, t.maxima, ControlSet::eta_only);
  const ModalDesign d_both = modal_lqr(s, t.maxima, ControlSet::eta_and_xi);
  const ModalDesign& d = chosen == ControlSet::eta_only ? d_eta : d_both;
  r["K"] = rows_json(d.G);
  r["closed_loop_poles"] = complex_json(d.closed_loop_poles);
  r["geometry"] = {{"S_m2", a.S}, {"S_F_m2", a.S_F}, {"A", a.A}, {"A_F", a.A_F}};
  r["aerodynamics"] = {{"C_Lv", a.C_Lv},
                       {"CLa_v_per_rad", a.slope_vehicle},
                       {"C_Dv", a.C_Dv},
                       {"D_v_N", a.D_v},
                       {"CLa_aft_per_rad", a.slope_aft},
                       {"CLa_fore_per_rad", a.slope_fore},
                       {"CD_alpha_per_rad", a.drag_slope},
                       {"CL_eta_per_rad", a.control_slope},
                       {"dCm_dxi_per_rad", dcm}};
  r["derivatives"] = {{"X_u", a.d.X_u},     {"X_w", a.d.X_w},       {"Z_u", a.d.Z_u},     {"Z_w", a.d.Z_w},
                      {"Z_delta", a.d.Z_delta}, {"M_w", a.d.M_w},   {"M_q", a.d.M_q},     {"M_delta", a.d.M_delta},
                      {"M_nu", a.d.M_nu},   {"M_eta", a.d.M_eta},   {"M_xi", a.d.M_xi},   {"M_Aw", a.d.M_Aw},
                      {"M_Aq", a.d.M_Aq},   {"M_Adelta", a.d.M_Adelta}, {"M_Anu", a.d.M_Anu}, {"M_Axi", a.d.M_Axi}};
  const auto lam = short_period_eigenvalue(rigid_body_matrix(t.body, sf, a.d));
  r["short_period"] = {{"eigenvalue", {lam.real(), lam.imag()}},
                       {"k_from_short_period_N_m", spring_stiffness(lam.imag(), t.body.B_A)}};
  nlohmann::ordered_json designs;
  const Eigen::MatrixXd Bfull = s.B;
  for (const auto* dd : {&d_eta, &d_both}) {
    const bool eta = dd == &d_eta;
    const ControlSet set = eta ? ControlSet::eta_only : ControlSet::eta_and_xi;
    const Eigen::MatrixXd Bu = eta ? Eigen::MatrixXd(Bfull.leftCols(1)) : Bfull;
    const auto m = walters::control::lqr_margins(s.A, Bu, dd->G, control_weight(t.maxima, set));
    // A - B_u G at k: affine in k (the delta column of rows w, q, nu).
    const auto loop = [&](double k) {
      return Eigen::MatrixXd(towed_state_space(t.body, sf, a.d, k).A - (eta ? Eigen::MatrixXd(Bfull.leftCols(1)) : Bfull) * dd->G);
    };
    designs[eta ? "eta_only" : "eta_and_xi"] = {{"K", rows_json(dd->G)},
                                                {"closed_loop_poles", complex_json(dd->closed_loop_poles)},
                                                {"margins", margins_json(m)},
                                                {"stable_k_interval_N_m", stable_interval_json(loop, t.k, 2.0 * t.k)}};
  }
  try {
    // The output-feedback design robust over k in [1000, 4000] N m (small gain), with the
    // Section 6.2 sensors theta, q, q + nu and their noise.
    namespace rd = robust_designs;
    const auto plant = [&](double k) { return rd::towed_plant(t.body, sf, a.d, k); };
    Eigen::MatrixXd q, rw;
    rd::towed_weights(q, rw);
    const double lo = rd::robust_choices::k_range[0], hi = rd::robust_choices::k_range[1];
    const auto robust = rd::robust_design(plant(0.5 * (lo + hi)), (plant(hi).A - plant(lo).A) / (hi - lo), lo, hi, q, rw,
                                          rd::choices::towed_gust_intensity, rd::robust_choices::robust_target);
    const Eigen::MatrixXd cw = (Eigen::MatrixXd(1, 6) << 0, 1, 0, 0, 0, 0).finished();
    const auto loop = [&](double k) { return Eigen::MatrixXd(rd::closed(plant(k), cw, robust.design).A); };
    designs["robust"] = {{"controller", {{"A", rows_json(robust.design.K.A)}, {"B", rows_json(robust.design.K.B)},
                                         {"C", rows_json(robust.design.K.C)}, {"D", rows_json(robust.design.K.D)}}},
                         {"sensors", {"theta", "q", "q + nu"}},
                         {"uncertainty_channel_hinf_norm", robust.delta_norm},
                         {"stable_k_interval_N_m", stable_interval_json(loop, t.k, 2.0 * t.k)}};
  } catch (const std::exception& e) { // no robust design for this vehicle: say why
    designs["robust"] = {{"not_available", e.what()}};
  }
  r["designs"] = designs;

  // Flexible-mode table over the stiffnesses.
  std::vector<double> ks = t.table_k;
  ks.push_back(t.k);
  std::sort(ks.begin(), ks.end());
  ks.erase(std::unique(ks.begin(), ks.end()), ks.end());
  nlohmann::ordered_json table = nlohmann::ordered_json::array();
  Figure ft{"towed_flexible_mode_table", "Towed vehicle flexible mode against spring stiffness",
            {"k_N_m", "open_omega", "open_zeta", "open_peak_dB", "eta_omega", "eta_zeta", "eta_peak_dB",
             "eta_xi_omega", "eta_xi_zeta", "eta_xi_peak_dB"},
            {}, 0, {2, 5, 8},
            "set xlabel 'spring stiffness k (N m)'\nset ylabel 'damping ratio of the flexible mode'\nset key top left",
            "lp", {}};
  std::string md_table = "| k (N m) | open ω (rad/s) | open ζ | η only ω | η only ζ | η only peak (dB) | η, ξ ω | η, ξ ζ | η, ξ peak (dB) |\n"
                         "|---|---|---|---|---|---|---|---|---|\n";
  for (double k : ks) {
    const StateSpace sk = towed_state_space(t.body, sf, a.d, k);
    const auto e1 = modal_lqr(sk, t.maxima, ControlSet::eta_only);
    const auto e2 = modal_lqr(sk, t.maxima, ControlSet::eta_and_xi);
    const Eigen::MatrixXd A_open = sk.A;
    const auto fo = flexible_mode(A_open, sk.L, t.maxima);
    const auto f1 = flexible_mode(e1.A_closed, sk.L, t.maxima);
    const auto f2 = flexible_mode(e2.A_closed, sk.L, t.maxima);
    auto mode = [](const FlexibleMode& f) {
      return nlohmann::ordered_json{{"omega_rad_s", f.frequency}, {"damping", f.damping}, {"peak_dB", f.peak_gain_db}};
    };
    table.push_back({{"k_N_m", k}, {"open_loop", mode(fo)}, {"eta_only", mode(f1)}, {"eta_and_xi", mode(f2)}});
    ft.rows.push_back({k, fo.frequency, fo.damping, fo.peak_gain_db, f1.frequency, f1.damping, f1.peak_gain_db,
                       f2.frequency, f2.damping, f2.peak_gain_db});
    md_table += "| " + num(k) + " | " + num(fo.frequency, 4) + " | " + num(fo.damping, 3) + " | " + num(f1.frequency, 4) +
                " | " + num(f1.damping, 3) + " | " + num(f1.peak_gain_db, 3) + " | " + num(f2.frequency, 4) + " | " +
                num(f2.damping, 3) + " | " + num(f2.peak_gain_db, 3) + " |\n";
  }
  r["flexible_mode_table"] = table;

  // Gust response at the model's k (Figures 5-18 to 5-20 when k = 1000, 2000, 4000).
  const Eigen::VectorXd omega = walters::control::logspace_omega(t.omega_min, t.omega_max, t.omega_points);
  const Eigen::MatrixXd A_open = s.A;
  const Eigen::VectorXcd h0 = gust_to_w_response(A_open, s.L, omega);
  const Eigen::VectorXcd h1 = gust_to_w_response(d_eta.A_closed, s.L, omega);
  const Eigen::VectorXcd h2 = gust_to_w_response(d_both.A_closed, s.L, omega);
  Figure fg{"gust_response", "Towed vehicle gust response w/w_F (Figures 5-18 to 5-20)",
            {"omega_rad_s", "open_loop_dB", "eta_only_dB", "eta_xi_dB"}, {}, 0, {1, 2, 3},
            "set logscale x\nset xlabel 'frequency (rad/s)'\nset ylabel '|w/w_F| (dB)'\nset key bottom left", "l", {}};
  for (Eigen::Index j = 0; j < omega.size(); ++j)
    fg.rows.push_back({omega(j), walters::control::magnitude_db(h0(j)), walters::control::magnitude_db(h1(j)),
                       walters::control::magnitude_db(h2(j))});
  o.figures = {fg, ft};

  // Report.
  const std::vector<std::string> states{"u", "w", "θ", "q", "δ", "ν"};
  std::string& md = o.report;
  md += "### Geometry and aerodynamics (Section 5.2.1)\n\n| quantity | value | unit |\n|---|---|---|\n";
  md += "| S = 2Rc | " + num(a.S) + " | m² |\n| S_F = 2R_F c_F | " + num(a.S_F) + " | m² |\n";
  md += "| A = 2R/c | " + num(a.A) + " | - |\n| A_F | " + num(a.A_F) + " | - |\n";
  md += "| C_Lv | " + num(a.C_Lv) + " | - |\n| (dC_L/dα)_v | " + num(a.slope_vehicle) + " | 1/rad |\n";
  md += "| C_Dv | " + num(a.C_Dv) + " | - |\n| D_v | " + num(a.D_v) + " | N |\n";
  md += "| dC_M/dξ (thin aerofoil, E = " + num(t.flap_chord_ratio) + ") | " + num(dcm) + " | 1/rad |\n";
  md += "| rigid short period λ | " + num(lam.real()) + " ± " + num(lam.imag()) + "i | 1/s |\n";
  md += "| k = ω_d² B_A | " + num(spring_stiffness(lam.imag(), t.body.B_A)) + " | N m |\n\n";
  md += "### Linear model, Eq. (3.75), k = " + num(t.k) + " N m\n\nA:\n\n" + markdown_matrix(s.A, states, states);
  md += "\nB:\n\n" + markdown_matrix(s.B, states, {"η", "ξ"}) + "\nL:\n\n" + markdown_matrix(s.L, states, {"w_F"});
  md += "\n### LQR designs (Bryson weights)\n\n";
  for (const auto& [name, dd] : {std::pair<std::string, const ModalDesign*>{"η only", &d_eta}, {"η and ξ", &d_both}}) {
    md += "**" + name + "**: gain K\n\n" +
          markdown_matrix(dd->G, dd->G.rows() == 1 ? std::vector<std::string>{"η"} : std::vector<std::string>{"η", "ξ"}, states);
    md += "\nclosed-loop poles (1/s):";
    for (Eigen::Index i = 0; i < dd->closed_loop_poles.size(); ++i)
      md += std::string(i ? ", " : " ") + num(dd->closed_loop_poles(i).real(), 5) +
            (dd->closed_loop_poles(i).imag() >= 0 ? " + " : " − ") + num(std::abs(dd->closed_loop_poles(i).imag()), 5) + "i";
    md += "\n\n";
  }
  md += "### Flexible mode (frequency, damping, gust peak)\n\n" + md_table +
        "\nFigures: `figures/gust_response.csv|svg`, `figures/towed_flexible_mode_table.csv|svg`.\n";
  return o;
}

} // namespace walters::cli
