// Study "towed": the towed vehicle of Sections 3.3.1 and 5.2 (geometry -> derivatives ->
// A, B, L of Eq. (3.75) -> LQR with Bryson maxima -> gains, poles, margins, gust response,
// flexible-mode table).

#include "ride_section.hpp"
#include "stable_intervals.hpp"
#include "study.hpp"
#include "towed_case.hpp"

#include "walters/control/frequency_response.hpp"
#include "walters/control/lqr_margins.hpp"
#include "walters/towed/modal_control.hpp"
#include "walters/towed/open_loop_modes.hpp"
#include "walters/towed/spring_stiffness.hpp"
#include "walters/towed/towed_state_space.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <tuple>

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
      integer("gust_response.points", {2.0, 100000.0, false, false}, 500, "log-spaced frequencies of the gust response"),
      text("aero.model", aero_model_names(), "empirical",
           "lift-curve slopes and centres of pressure of the two rings (Section 6.2): empirical, the thesis's (Eq. (3.59), "
           "each ring's lift at the arm l or l_F, read as reaching the quarter chord where the lifting line puts it); "
           "lifting-line, the same (Eq. (3.59) is the thesis's ring lifting line); vortex-lattice, the ring lattice's slope "
           "and chordwise centre of pressure x_cp for these rings, the arms moved by (x_cp/c - 1/4) c"),
      acting_with(integer("aero.ring_lattice.chordwise", {1.0, 24.0, false, false}, 12,
                          "chordwise panels of the ring lattice (used by aero.model = vortex-lattice; the convergence "
                          "check reruns at half the counts)"),
                  "aero.model=\"vortex-lattice\""),
      acting_with(integer("aero.ring_lattice.round", {8.0, 192.0, false, false}, 96,
                          "facets round each ring, a multiple of 4, chordwise x round at most 2304 (used by aero.model = "
                          "vortex-lattice)"),
                  "aero.model=\"vortex-lattice\""),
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
      {"flexible_mode_table", "rad/s, -, dB",
       "per k: frequency, damping ratio and peak_dB (the largest |w/w_F| in [omega/2, 2 omega], also as band_max_dB "
       "with band_max_omega_rad_s) of the flexible mode, open loop and both designs. open_loop is the mode named "
       "bending by open_loop_modes (mode, poles, stable); omega_rad_s, damping and peak_dB are null when that mode "
       "is not an oscillatory pair or the open loop is unstable. The designs' flexible mode is the closed-loop "
       "eigenvalue of largest delta/nu share after scaling by the Bryson maxima"},
      {"open_loop_poles", "1/s", "eigenvalues of A as [[re, im], ...]"},
      {"open_loop_modes", "rad/s, -",
       "the open-loop modes [{name, omega_rad_s, damping, poles, stable}], named by continuation from the rigid "
       "body (u, w, theta, q: slow_rigid, short_period) and the bending deflection (delta, nu: bending), "
       "independent of any weight and unit; a real root is its own mode (NAME_divergence or NAME_subsidence)"},
      {"open_loop_stable", "-", "whether every open-loop pole has a negative real part"},
      {"aero_model", "-, 1/rad, m",
       "the aerodynamic model used (model) and, per ring (aft_ring, fore_ring), its lift-curve slope CLa_per_rad on its "
       "own area, its chordwise centre of pressure centre_of_pressure_over_chord (x_cp/c from the leading edge; 0.25, the "
       "lifting line's quarter chord, for the thesis's models) and the lift arm lift_arm_m about the c.g. used in the lift derivatives; "
       "lattice: null, or the panels, the coarser_panels of the convergence check and each ring's slope and centre "
       "there (aft_ring_coarser, fore_ring_coarser)"},
      {"gust_peaks", "dB, rad/s",
       "true maximum of |w/w_F| over [omega_min, omega_max] (refined between grid points) with its frequency, "
       "for open_loop (null when the open loop is unstable: no steady response), eta_only and eta_and_xi; "
       "at_range_edge = the maximum lies at an end of the range"},
  };
  s.cross_check = [](const Case& c) {
    std::vector<std::string> p;
    const double B1 = c.num("mass.aft_pitch_inertia_kg_m2") +
                      c.num("mass.aft_body_kg") * c.num("mass.hinge_offset_c1_m") * c.num("mass.aft_cg_c3_m");
    if (B1 >= c.num("mass.pitch_inertia_kg_m2"))
      p.push_back(c.where("mass.aft_pitch_inertia_kg_m2") + " must give B_1 = B_A + m_A c1 c3 < mass.pitch_inertia_kg_m2 = " +
                  num(c.num("mass.pitch_inertia_kg_m2")) + " (the aft body's inertia is part of the vehicle's, Eq. (3.75)), got B_1 = " +
                  num(B1));
    if (c.list("flexible_mode_table.k_N_m").size() > 1000)
      p.push_back(c.where("flexible_mode_table.k_N_m") + " must hold at most 1000 stiffnesses, got " +
                  std::to_string(c.list("flexible_mode_table.k_N_m").size()));
    if (c.num("mass.aft_body_kg") >= c.num("mass.vehicle_kg"))
      p.push_back(c.where("mass.aft_body_kg") + " must be < mass.vehicle_kg = " + num(c.num("mass.vehicle_kg")) +
                  " (the aft body is part of the vehicle), got " + num(c.num("mass.aft_body_kg")));
    const std::int64_t round = c.integer("aero.ring_lattice.round"), chordwise = c.integer("aero.ring_lattice.chordwise");
    if (round % 4 != 0)
      p.push_back(c.where("aero.ring_lattice.round") + " must be a multiple of 4 (a lattice symmetric about both planes), got " +
                  std::to_string(round));
    if (round * chordwise > 2304)
      p.push_back(c.where("aero.ring_lattice.round") + " must give chordwise x round <= 2304 panels (the solve grows as the "
                  "cube of the count), got " + std::to_string(chordwise) + " x " + std::to_string(round) + " = " +
                  std::to_string(chordwise * round));
    if (c.num("gust_response.omega_max_rad_s") <= c.num("gust_response.omega_min_rad_s"))
      p.push_back(c.where("gust_response.omega_max_rad_s") + " must be > gust_response.omega_min_rad_s = " +
                  num(c.num("gust_response.omega_min_rad_s")) + ", got " + num(c.num("gust_response.omega_max_rad_s")));
    for (auto& q : ride_section::cross_check(c, ride_section::Vehicle::towed)) p.push_back(std::move(q));
    return p;
  };
  ride_section::add_to_schema(s, ride_section::Vehicle::towed);
  return s;
}

TowedCase towed_case(const Case& c) {
  TowedCase t;
  t.geometry = {c.num("fore_ring.radius_m"), c.num("fore_ring.chord_m"), c.num("fore_ring.arm_m"),
                c.num("aft_ring.radius_m"),  c.num("aft_ring.chord_m"),  c.num("aft_ring.arm_m")};
  t.body = {c.num("mass.vehicle_kg"),           c.num("mass.aft_body_kg"),     c.num("mass.pitch_inertia_kg_m2"),
            c.num("mass.aft_pitch_inertia_kg_m2"), c.num("mass.hinge_offset_c1_m"), 0.0 /* c2 = 0: Section 3.3.1 linearises (3.75) towed at the c.g. */,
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
  t.aero_model = parse_aero_model(c.text("aero.model"));
  t.ring_panels = {static_cast<int>(c.integer("aero.ring_lattice.chordwise")), static_cast<int>(c.integer("aero.ring_lattice.round"))};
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

// The open-loop bending mode for the flexible-mode table: the oscillatory mode whose name
// contains "bending" (else its real roots), and its gust band maximum when the loop is stable.
struct OpenBending {
  std::string name, shown;
  std::vector<std::complex<double>> poles;
  double omega = std::nan(""), damping = std::nan(""), band_max_db = std::nan(""), band_max_omega = std::nan("");
};

OpenBending open_bending(const std::vector<walters::control::NamedMode>& modes, const StateSpace& s, bool stable) {
  OpenBending b;
  const walters::control::NamedMode* pair = nullptr;
  for (const auto& m : modes)
    if (m.poles.size() == 2 && m.name.find("bending") != std::string::npos && (!pair || m.name == "bending")) pair = &m;
  if (pair) {
    b.name = pair->name;
    b.poles = pair->poles;
    b.omega = pair->omega_rad_s;
    b.damping = pair->damping;
    b.shown = pair->name;
    if (stable) {
      const Eigen::VectorXd om = walters::control::logspace_omega(b.omega / 2.0, 2.0 * b.omega, 400);
      const Eigen::VectorXcd h = gust_to_w_response(s.A, s.L, om);
      Eigen::Index j = 0;
      h.cwiseAbs().maxCoeff(&j);
      b.band_max_db = walters::control::magnitude_db(h(j));
      b.band_max_omega = om(j);
    }
    return b;
  }
  for (const auto& m : modes)
    if (m.name.find("bending") != std::string::npos) {
      b.name += (b.name.empty() ? "" : ", ") + m.name;
      b.poles.insert(b.poles.end(), m.poles.begin(), m.poles.end());
      b.shown += (b.shown.empty() ? "real: " : ", ") + num(m.poles.front().real(), 4) + " (" + m.name + ")";
    }
  return b;
}

// The largest |w/w_F| of a curve: the grid maximum, refined by golden-section search on log
// omega between its neighbours (the grid's end when the maximum lies there).
struct GustPeak {
  double db = std::nan(""), omega = std::nan("");
  bool at_edge = false;
};

GustPeak gust_peak(const Eigen::MatrixXd& A, const Eigen::VectorXd& L, const Eigen::VectorXd& omega, const Eigen::VectorXd& db) {
  Eigen::Index j = 0;
  db.maxCoeff(&j);
  GustPeak p{db(j), omega(j), j == 0 || j == omega.size() - 1};
  if (p.at_edge) return p;
  auto f = [&](double lw) {
    const Eigen::VectorXd w = Eigen::VectorXd::Constant(1, std::exp(lw));
    return walters::control::magnitude_db(gust_to_w_response(A, L, w)(0));
  };
  double lo = std::log(omega(j - 1)), hi = std::log(omega(j + 1));
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo), f1 = f(x1), f2 = f(x2);
  for (int it = 0; it < 60 && hi - lo > 1e-12; ++it) {
    if (f1 > f2) {
      hi = x2; x2 = x1; f2 = f1; x1 = hi - g * (hi - lo); f1 = f(x1);
    } else {
      lo = x1; x1 = x2; f1 = f2; x2 = lo + g * (hi - lo); f2 = f(x2);
    }
  }
  const double best = f1 > f2 ? x1 : x2, fb = std::max(f1, f2);
  if (fb > p.db) {
    p.db = fb;
    p.omega = std::exp(best);
  }
  return p;
}

nlohmann::ordered_json peak_json(const GustPeak& p) {
  return {{"peak_dB", p.db}, {"omega_rad_s", p.omega}, {"at_range_edge", p.at_edge}};
}

std::string peak_cells(const GustPeak& p) {
  return num(p.db, 4) + " | " + num(p.omega, 4) + (p.at_edge ? " (end of the range)" : "");
}

// One row of the flexible-mode table: the designs at stiffness k (given when they are the
// model's own), the open-loop bending mode and the designs' flexible modes.
struct TableRow {
  nlohmann::ordered_json json;
  std::vector<double> figure;
  std::string markdown;
  FlexibleMode f1, f2;
};

TableRow table_row(const TowedCase& t, double k, const StateSpace& sk, const ModalDesign* e1, const ModalDesign* e2) {
  const auto mk = open_loop_modes(sk.A);
  const bool stable_k = std::all_of(mk.begin(), mk.end(), [](const auto& m) { return m.stable; });
  TableRow row;
  row.f1 = flexible_mode(e1->A_closed, sk.L, t.maxima);
  row.f2 = flexible_mode(e2->A_closed, sk.L, t.maxima);
  const OpenBending ob = open_bending(mk, sk, stable_k);
  auto mode = [](const FlexibleMode& f) {
    return nlohmann::ordered_json{{"omega_rad_s", f.frequency}, {"damping", f.damping}, {"peak_dB", f.peak_gain_db},
                                  {"band_max_dB", f.peak_gain_db}, {"band_max_omega_rad_s", f.peak_frequency}};
  };
  auto or_null = [](double v) { return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(); };
  nlohmann::ordered_json open{{"omega_rad_s", or_null(ob.omega)}, {"damping", or_null(ob.damping)},
                              {"peak_dB", or_null(ob.band_max_db)}, {"band_max_dB", or_null(ob.band_max_db)},
                              {"band_max_omega_rad_s", or_null(ob.band_max_omega)}, {"mode", ob.name},
                              {"poles", nlohmann::ordered_json::array()}, {"stable", stable_k}};
  for (const auto& z : ob.poles) open["poles"].push_back({z.real(), z.imag()});
  const FlexibleMode &f1 = row.f1, &f2 = row.f2;
  row.json = {{"k_N_m", k}, {"open_loop", open}, {"eta_only", mode(f1)}, {"eta_and_xi", mode(f2)}};
  row.figure = {k, ob.omega, ob.damping, ob.band_max_db, f1.frequency, f1.damping, f1.peak_gain_db,
                f2.frequency, f2.damping, f2.peak_gain_db};
  row.markdown = "| " + num(k) + " | " + ob.shown + " | " + (std::isfinite(ob.omega) ? num(ob.omega, 4) : "-") + " | " +
                 (std::isfinite(ob.damping) ? num(ob.damping, 3) : "-") + " | " + num(f1.frequency, 4) + " | " +
                 num(f1.damping, 3) + " | " + num(f1.peak_gain_db, 3) + " | " + num(f2.frequency, 4) + " | " +
                 num(f2.damping, 3) + " | " + num(f2.peak_gain_db, 3) + " |\n";
  return row;
}

// The table's rows at the listed stiffnesses recur unchanged through a sweep of any other key
// that leaves the model alone (spring.k_N_m itself, gust_response.*): computed once per process
// for each distinct set of inputs they depend on (a pure function of those, so bit for bit the
// same), at most 4096 kept.
TableRow cached_table_row(const TowedCase& t, const SteadyFlight& sf, const StabilityDerivatives& d, double k) {
  static std::mutex mutex;
  static std::map<std::vector<double>, TableRow> cache;
  const auto& b = t.body;
  const auto& x = t.maxima;
  const std::vector<double> key{b.m, b.m_A, b.B, b.B_A, b.c1, b.c2, b.c3, sf.u0, sf.L_v, sf.D_v,
                                d.X_u, d.X_w, d.Z_u, d.Z_w, d.Z_delta, d.M_w, d.M_q, d.M_delta, d.M_nu, d.M_eta, d.M_xi,
                                d.M_Aw, d.M_Aq, d.M_Adelta, d.M_Anu, d.M_Axi,
                                x.u, x.w, x.theta, x.q, x.delta, x.nu, x.eta, x.xi, x.rho, k};
  {
    const std::lock_guard lock(mutex);
    if (const auto it = cache.find(key); it != cache.end()) return it->second;
  }
  const StateSpace sk = towed_state_space(t.body, sf, d, k);
  const auto e1 = modal_lqr(sk, t.maxima, ControlSet::eta_only);
  const auto e2 = modal_lqr(sk, t.maxima, ControlSet::eta_and_xi);
  TableRow row = table_row(t, k, sk, &e1, &e2);
  const std::lock_guard lock(mutex);
  if (cache.size() >= 4096) cache.clear();
  cache.emplace(key, row);
  return row;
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
  const TowedModel tm = towed_model(t.geometry, t.flight, dcm, t.aero_model, t.ring_panels);
  const TowedAerodynamics& a = tm.aero;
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
  {
    auto ring = [](const RingAero& ra, double arm) {
      return nlohmann::ordered_json{{"CLa_per_rad", ra.slope}, {"centre_of_pressure_over_chord", ra.centre}, {"lift_arm_m", arm}};
    };
    nlohmann::ordered_json lattice; // null unless the lattice is used
    if (tm.aft.lattice) {
      auto coarse = [](const RingAero& ra) {
        return nlohmann::ordered_json{{"CLa_per_rad", ra.coarse_slope}, {"centre_of_pressure_over_chord", ra.coarse_centre}};
      };
      lattice = {{"panels", {tm.aft.panels.chordwise, tm.aft.panels.round}},
                 {"coarser_panels", {tm.aft.coarse.chordwise, tm.aft.coarse.round}},
                 {"aft_ring_coarser", coarse(tm.aft)},
                 {"fore_ring_coarser", coarse(tm.fore)}};
    }
    r["aero_model"] = {{"model", aero_model_name(t.aero_model)},
                       {"aft_ring", ring(tm.aft, tm.arm_aft)},
                       {"fore_ring", ring(tm.fore, tm.arm_fore)},
                       {"lattice", lattice}};
  }
  r["derivatives"] = {{"X_u", a.d.X_u},     {"X_w", a.d.X_w},       {"Z_u", a.d.Z_u},     {"Z_w", a.d.Z_w},
                      {"Z_delta", a.d.Z_delta}, {"M_w", a.d.M_w},   {"M_q", a.d.M_q},     {"M_delta", a.d.M_delta},
                      {"M_nu", a.d.M_nu},   {"M_eta", a.d.M_eta},   {"M_xi", a.d.M_xi},   {"M_Aw", a.d.M_Aw},
                      {"M_Aq", a.d.M_Aq},   {"M_Adelta", a.d.M_Adelta}, {"M_Anu", a.d.M_Anu}, {"M_Axi", a.d.M_Axi}};
  const auto lam = short_period_eigenvalue(rigid_body_matrix(t.body, sf, a.d));
  r["short_period"] = {{"eigenvalue", {lam.real(), lam.imag()}},
                       {"k_from_short_period_N_m", spring_stiffness(lam.imag(), t.body.B_A)}};
  nlohmann::ordered_json designs;
  const Eigen::MatrixXd Bfull = s.B;
  std::vector<ride_section::Design> ride_designs{
      ride_section::state_feedback("eta_only", Bfull.leftCols(1), {"eta"}, d_eta.G),
      ride_section::state_feedback("eta_and_xi", Bfull, {"eta", "xi"}, d_both.G)};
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
    const auto robust = cached_robust_design(plant(0.5 * (lo + hi)), (plant(hi).A - plant(lo).A) / (hi - lo), lo, hi, q, rw,
                                          rd::choices::towed_gust_intensity, rd::robust_choices::robust_target);
    const Eigen::MatrixXd cw = (Eigen::MatrixXd(1, 6) << 0, 1, 0, 0, 0, 0).finished();
    const auto loop = [&](double k) { return Eigen::MatrixXd(rd::closed(plant(k), cw, robust.design).A); };
    ride_designs.push_back({"robust", Bfull, {"eta", "xi"}, robust.design.K, plant(t.k).Cs});
    designs["robust"] = {{"controller", {{"A", rows_json(robust.design.K.A)}, {"B", rows_json(robust.design.K.B)},
                                         {"C", rows_json(robust.design.K.C)}, {"D", rows_json(robust.design.K.D)}}},
                         {"sensors", {"theta", "q", "q + nu"}},
                         {"uncertainty_channel_hinf_norm", robust.delta_norm},
                         {"stable_k_interval_N_m", stable_interval_json(loop, t.k, 2.0 * t.k)}};
  } catch (const std::exception& e) { // no robust design for this vehicle: say why
    designs["robust"] = {{"not_available", e.what()}};
  }
  r["designs"] = designs;

  // Open-loop modes, named by continuation from the rigid and bending subsystems.
  const auto modes = open_loop_modes(s.A);
  const Eigen::VectorXcd open_poles = Eigen::MatrixXd(s.A).eigenvalues();
  const bool open_stable = std::all_of(modes.begin(), modes.end(), [](const auto& m) { return m.stable; });
  r["open_loop_poles"] = complex_json(open_poles);
  r["open_loop_modes"] = modes_json(modes);
  r["open_loop_stable"] = open_stable;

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
  std::string md_table = "| k (N m) | open-loop bending mode | open ω (rad/s) | open ζ | η only ω | η only ζ | η only band max (dB) | η, ξ ω | η, ξ ζ | η, ξ band max (dB) |\n"
                         "|---|---|---|---|---|---|---|---|---|---|\n";
  FlexibleMode at_k_eta{}, at_k_both{};
  for (double k : ks) {
    const TableRow row = k == t.k ? table_row(t, k, s, &d_eta, &d_both) : cached_table_row(t, sf, a.d, k);
    if (k == t.k) {
      at_k_eta = row.f1;
      at_k_both = row.f2;
    }
    table.push_back(row.json);
    ft.rows.push_back(row.figure);
    md_table += row.markdown;
  }
  r["flexible_mode_table"] = table;

  // Gust response at the model's k (Figures 5-18 to 5-20 when k = 1000, 2000, 4000).
  const Eigen::VectorXd omega = walters::control::logspace_omega(t.omega_min, t.omega_max, t.omega_points);
  const Eigen::MatrixXd A_open = s.A;
  const Eigen::VectorXcd h0 = gust_to_w_response(A_open, s.L, omega);
  const Eigen::VectorXcd h1 = gust_to_w_response(d_eta.A_closed, s.L, omega);
  const Eigen::VectorXcd h2 = gust_to_w_response(d_both.A_closed, s.L, omega);
  Figure fg{"gust_response",
            std::string("Gust response w/w_F, Figures 5-18 to 5-20") +
                (open_stable ? "" : " (open loop unstable: not drawn)"),
            {"omega_rad_s", "open_loop_dB", "eta_only_dB", "eta_xi_dB"}, {}, 0,
            open_stable ? std::vector<int>{1, 2, 3} : std::vector<int>{2, 3},
            "set logscale x\nset xlabel 'frequency (rad/s)'\nset ylabel '|w/w_F| (dB)'\nset key bottom left", "l", {}};
  Eigen::VectorXd db0(omega.size()), db1(omega.size()), db2(omega.size());
  for (Eigen::Index j = 0; j < omega.size(); ++j) {
    db0(j) = walters::control::magnitude_db(h0(j));
    db1(j) = walters::control::magnitude_db(h1(j));
    db2(j) = walters::control::magnitude_db(h2(j));
    fg.rows.push_back({omega(j), db0(j), db1(j), db2(j)});
  }
  o.figures = {fg, ft};
  const GustPeak p0 = open_stable ? gust_peak(A_open, s.L, omega, db0) : GustPeak{};
  const GustPeak p1 = gust_peak(d_eta.A_closed, s.L, omega, db1);
  const GustPeak p2 = gust_peak(d_both.A_closed, s.L, omega, db2);
  r["gust_peaks"] = {{"open_loop", open_stable ? peak_json(p0) : nlohmann::ordered_json()},
                     {"eta_only", peak_json(p1)},
                     {"eta_and_xi", peak_json(p2)}};

  // Quantities a sweep summarises.
  auto max_re = [](const Eigen::VectorXcd& v) { return v.real().maxCoeff(); };
  const OpenBending ob_k = open_bending(modes, s, open_stable);
  o.summary = {{"open_loop_max_real_part", "1/s", max_re(open_poles)},
               {"eta_only_max_real_part", "1/s", max_re(d_eta.closed_loop_poles)},
               {"eta_and_xi_max_real_part", "1/s", max_re(d_both.closed_loop_poles)},
               {"open_loop_bending_omega", "rad/s", ob_k.omega},
               {"eta_only_flexible_omega", "rad/s", at_k_eta.frequency},
               {"eta_and_xi_flexible_omega", "rad/s", at_k_both.frequency},
               {"open_loop_bending_damping", "-", ob_k.damping},
               {"eta_only_flexible_damping", "-", at_k_eta.damping},
               {"eta_and_xi_flexible_damping", "-", at_k_both.damping},
               {"open_loop_gust_peak", "dB", p0.db},
               {"eta_only_gust_peak", "dB", p1.db},
               {"eta_and_xi_gust_peak", "dB", p2.db}};

  // Report.
  const std::vector<std::string> states{"u", "w", "θ", "q", "δ", "ν"};
  std::string& md = o.report;
  md += "### Geometry and aerodynamics (Section 5.2.1)\n\n| quantity | value | unit |\n|---|---|---|\n";
  md += "| S = 2Rc | " + num(a.S) + " | m² |\n| S_F = 2R_F c_F | " + num(a.S_F) + " | m² |\n";
  md += "| A = 2R/c | " + num(a.A) + " | - |\n| A_F | " + num(a.A_F) + " | - |\n";
  md += "| C_Lv | " + num(a.C_Lv) + " | - |\n| (dC_L/dα)_v | " + num(a.slope_vehicle) + " | 1/rad |\n";
  md += "| C_Dv | " + num(a.C_Dv) + " | - |\n| D_v | " + num(a.D_v) + " | N |\n";
  md += "| dC_M/dξ (thin aerofoil, E = " + num(t.flap_chord_ratio) + ") | " + num(dcm) + " | 1/rad |\n";
  md += "| rigid short period λ | " + pole_text(lam) + " | 1/s |\n";
  md += "| k = ω_d² B_A | " + num(spring_stiffness(lam.imag(), t.body.B_A)) + " | N m |\n\n";
  md += "### Aerodynamic model: " + aero_model_name(t.aero_model) + "\n\n| ring | C_Lα (1/rad) | x_cp/c | lift arm (m) |" +
        (tm.aft.lattice ? " C_Lα at " + std::to_string(tm.aft.coarse.chordwise) + " × " + std::to_string(tm.aft.coarse.round) +
                              " panels | x_cp/c there |\n|---|---|---|---|---|---|\n"
                        : std::string("\n|---|---|---|---|\n"));
  for (const auto& [name, ra, arm] : {std::tuple<std::string, const RingAero*, double>{"aft", &tm.aft, tm.arm_aft},
                                      {"fore", &tm.fore, tm.arm_fore}}) {
    md += "| " + name + " | " + num(ra->slope) + " | " + num(ra->centre, 4) + " | " + num(arm) + " |";
    if (ra->lattice) md += " " + num(ra->coarse_slope) + " | " + num(ra->coarse_centre, 4) + " |";
    md += "\n";
  }
  md += tm.aft.lattice ? "\nRing lattice " + std::to_string(tm.aft.panels.chordwise) + " × " + std::to_string(tm.aft.panels.round) +
                             " panels (chordwise × round); each ring's lift acts at its centre of pressure, so the lift arms "
                             "move from l and l_F (the arms of the lifting line's lift, at the quarter chord) by (x_cp/c − 1/4) c.\n\n"
                       : std::string("\nEq. (3.59) slopes; each ring's lift at the quarter chord, the thesis's arms l and l_F.\n\n");
  md += "### Linear model, Eq. (3.75), k = " + num(t.k) + " N m\n\nA:\n\n" + markdown_matrix(s.A, states, states);
  md += "\nB:\n\n" + markdown_matrix(s.B, states, {"η", "ξ"}) + "\nL:\n\n" + markdown_matrix(s.L, states, {"w_F"});
  md += "\n### Open loop (no control), k = " + num(t.k) + " N m\n\n";
  md += open_loop_markdown(modes, "rigid body (u, w, θ, q) and bending deflection (δ, ν)",
                           "An unstable system has no steady response to a sinusoidal gust, so its |w/w_F| is neither "
                           "drawn in `figures/gust_response` nor given a peak.");
  md += "\n### LQR designs (Bryson weights)\n\n";
  for (const auto& [name, dd] : {std::pair<std::string, const ModalDesign*>{"η only", &d_eta}, {"η and ξ", &d_both}}) {
    md += "**" + name + "**: gain K\n\n" +
          markdown_matrix(dd->G, dd->G.rows() == 1 ? std::vector<std::string>{"η"} : std::vector<std::string>{"η", "ξ"}, states);
    md += "\nclosed-loop poles (1/s):";
    for (Eigen::Index i = 0; i < dd->closed_loop_poles.size(); ++i)
      md += std::string(i ? ", " : " ") + pole_text(dd->closed_loop_poles(i));
    md += "\n\n";
  }
  md += "### Gust response peaks (largest |w/w_F| over " + num(t.omega_min) + " to " + num(t.omega_max) + " rad/s)\n\n"
        "| system | peak (dB) | at ω (rad/s) |\n|---|---|---|\n";
  md += "| open loop | " + (open_stable ? peak_cells(p0) : std::string("unstable: no response | -")) + " |\n";
  md += "| η only | " + peak_cells(p1) + " |\n| η and ξ | " + peak_cells(p2) + " |\n\n";
  md += "### Flexible mode (frequency, damping, gust band maximum)\n\n" + md_table +
        "\nThe open-loop columns are the mode named bending above (its ω and ζ are left blank when it is not an "
        "oscillatory pair); the designs' flexible mode is the closed-loop eigenvalue of largest δ/ν share after "
        "scaling by the Bryson maxima. \"Band max\" is the largest |w/w_F| in [ω/2, 2ω] of that mode, not the "
        "curve's peak (see the gust response peaks).\n"
        "\nFigures: `figures/gust_response.csv|svg|png`, `figures/towed_flexible_mode_table.csv|svg|png`.\n";

  // Ride quality under the disturbance sections: normal acceleration w' - U0 q at the c.g., at
  // the fore ring (l_F ahead) - l_F q', at the aft ring (l behind, aft body) + l (q' - nu').
  ride_section::Plant rp{s.A, s.L, Eigen::MatrixXd::Zero(3, 6), Eigen::MatrixXd::Zero(3, 6), 1.0,
                         {"u", "w", "theta", "q", "delta", "nu"}, -1, 0, 1, 0, "w/w_F", ""};
  rp.w_d_reason = "the towed model, Eq. (3.75), is longitudinal: it has no lateral acceleration";
  rp.acc_rate.col(1).setOnes();
  rp.acc_state.col(3).setConstant(-t.flight.u0);
  rp.acc_rate(0, 3) = -t.geometry.l_F;
  rp.acc_rate(2, 3) = t.geometry.l;
  rp.acc_rate(2, 5) = -t.geometry.l;
  ride_section::RideOutcome ride = ride_section::evaluate(c, ride_section::Vehicle::towed, rp, ride_designs, t.flight.u0);
  r["ride"] = std::move(ride.json);
  for (auto& fg : ride.figures) o.figures.push_back(std::move(fg));
  for (auto& sv : ride.summary) o.summary.push_back(std::move(sv));
  md += "\n" + ride.markdown;
  return o;
}

} // namespace walters::cli
