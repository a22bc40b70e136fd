// Sections 3.3.1 and 5.2.2: the hand linearisation checked against a numerical one, the
// printed trim conditions, and the modal-control claims behind Figures 5-18 to 5-20, with
// the figures regenerated (gust w_F to vertical velocity w, with and without xi).
//
// Model: Eq. (3.75) from the derivatives computed from the Section 5.2.1 geometry (the
// corrected model; see towed_vehicle.cpp and docs/errata.md). The model assembled from the
// printed derivatives ("as printed") and the relative-wind gust column are evaluated too.
// The Bryson maxima are unstated in the thesis: nominal_bryson_maxima() plus a 3 x 3 grid of
// the control weight rho and the deflection maxima (x0.1, x1, x10) show how the verdicts move.

#include "audit.hpp"
#include "towed_inputs.hpp"

#include "walters/annular/lifting_line.hpp"
#include "walters/control/frequency_response.hpp"
#include "walters/error.hpp"
#include "walters/towed/modal_control.hpp"
#include "walters/towed/towed_state_space.hpp"

#include <algorithm>
#include <map>
#include <numbers>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace walters::towed;
using walters::format_value;

std::string fmt(double v, int digits = 3) { return walters::audit::format_number(v, digits); }

struct Weights {
  std::string label;
  BrysonMaxima maxima;
};

std::vector<Weights> weight_grid() {
  std::vector<Weights> out;
  for (double rho : {0.1, 1.0, 10.0})
    for (double flex : {0.1, 1.0, 10.0}) {
      BrysonMaxima m = nominal_bryson_maxima();
      m.rho = rho;
      m.delta *= flex;
      m.nu *= flex;
      out.push_back({"rho " + fmt(rho) + ", delta/nu max x" + fmt(flex), m});
    }
  return out;
}

struct ClaimsAt {
  bool stab_eta = true, stab_both = true, stable = true;
  bool damped[3] = {true, true, true};
  double max_re = -1e300;       // largest real part of any closed-loop pole
  double peak_drop_db[3]{};     // flexible peak without xi minus with xi
  double zeta_eta[3]{}, zeta_both[3]{};
  double flex_spread_db = 0.0;  // largest difference between the k cases, with xi
};

// Closed-loop gust responses of the three figure cases, with xi, in dB.
ClaimsAt evaluate(const std::vector<StateSpace>& models, const BrysonMaxima& w,
                  const Eigen::VectorXd& omega) {
  ClaimsAt c;
  std::vector<Eigen::VectorXd> db_both;
  for (std::size_t i = 0; i < models.size(); ++i) {
    const auto& s = models[i];
    c.stab_eta = c.stab_eta && towed_stabilisable(s, ControlSet::eta_only);
    c.stab_both = c.stab_both && towed_stabilisable(s, ControlSet::eta_and_xi);
    const auto d1 = modal_lqr(s, w, ControlSet::eta_only);
    const auto d2 = modal_lqr(s, w, ControlSet::eta_and_xi);
    for (const auto* d : {&d1, &d2})
      for (Eigen::Index j = 0; j < d->closed_loop_poles.size(); ++j)
        c.max_re = std::max(c.max_re, d->closed_loop_poles(j).real());
    if (i < 3) {
      const auto f1 = flexible_mode(d1.A_closed, s.L, w);
      const auto f2 = flexible_mode(d2.A_closed, s.L, w);
      c.peak_drop_db[i] = f1.peak_gain_db - f2.peak_gain_db;
      c.zeta_eta[i] = f1.damping;
      c.zeta_both[i] = f2.damping;
      c.damped[i] = f2.peak_gain_db < f1.peak_gain_db && f2.damping > f1.damping;
      const Eigen::VectorXcd h = gust_to_w_response(d2.A_closed, s.L, omega);
      Eigen::VectorXd db(omega.size());
      for (Eigen::Index j = 0; j < omega.size(); ++j) db(j) = walters::control::magnitude_db(h(j));
      db_both.push_back(db);
    }
  }
  c.stable = c.max_re < 0.0;
  for (std::size_t a = 0; a < db_both.size(); ++a)
    for (std::size_t b = a + 1; b < db_both.size(); ++b)
      c.flex_spread_db = std::max(c.flex_spread_db, (db_both[a] - db_both[b]).cwiseAbs().maxCoeff());
  return c;
}

} // namespace

int main(int argc, char** argv) {
  walters::audit::Session audit("towed_control", argc, argv);
  const auto in = towed_inputs::read();
  const auto& body = in.body;
  const double g = standard_gravity;
  const TowedAerodynamics aero = stability_derivatives(in.geometry, in.flight, towed_inputs::dCm_dxi());
  const SteadyFlight sf{in.flight.u0, in.flight.L_v, aero.D_v};
  const Cable cable = cable_from_lift_and_drag(sf.L_v, sf.D_v, body.m, g);

  // --- Trim and linearisation ------------------------------------------------------------
  {
    // Printed trim: Z0 + F (sin gamma + theta0 cos gamma) - mg = 0 at theta0 = 0.
    const Loads correct = trim_loads(body, cable, in.k_nominal, 0.0, 0.0, g);
    Loads printed_trim = correct;
    printed_trim.Z = body.m * g - cable.F * std::sin(cable.gamma);
    State x0;
    x0 << sf.u0, 0, 0, 0, 0, 0;
    const double res = nonlinear_rates(body, cable, in.k_nominal, x0, printed_trim, g)(1);
    const double res_ok = nonlinear_rates(body, cable, in.k_nominal, x0, correct, g)(1);
    // Conventions weighed before the sign erratum: the cable angle measured the other way (gamma
    // -> -gamma in the trim condition and in (3.66) together), and z up instead of down (every
    // z-quantity of both printed equations changes sign together, so their mg terms keep opposite
    // signs and w_dot stays 2g in magnitude).
    const Cable reversed{cable.F, -cable.gamma};
    Loads printed_reversed = correct;
    printed_reversed.Z = body.m * g - reversed.F * std::sin(reversed.gamma);
    const double res_gamma = nonlinear_rates(body, reversed, in.k_nominal, x0, printed_reversed, g)(1);
    audit.claim("S3.3.1/trim/printed", std::abs(res) < 1e-9, res, "walters::towed::nonlinear_rates",
                "with the printed Z trim condition (-mg) Eq. (3.66) leaves w_dot = " + fmt(res, 5) +
                    " m/s^2 (= 2g) at trim; with +mg (walters::towed::trim_loads) " + fmt(res_ok, 3) +
                    ". Other conventions: the cable angle measured the other way leaves " + fmt(res_gamma, 5) +
                    " m/s^2; z up changes the sign of both printed mg terms together (-2g): no convention "
                    "consistent with both printed equations reproduces the trim");
  }
  const StateSpace hand = towed_state_space(body, sf, aero.d, in.k_nominal);
  {
    const StateSpace num = numerical_linearisation(body, cable, in.k_nominal, aero.d, sf.u0, 0.0, 0.0);
    const double ea = (num.A - hand.A).cwiseAbs().maxCoeff() / hand.A.cwiseAbs().maxCoeff();
    const double eb = (num.B - hand.B).cwiseAbs().maxCoeff() / hand.B.cwiseAbs().maxCoeff();
    const double el = (num.L - hand.L).cwiseAbs().maxCoeff() / hand.L.cwiseAbs().maxCoeff();
    audit.claim("S3.3.1/lin/A", ea < 1e-6, ea, "walters::towed::numerical_linearisation",
                "central-difference Jacobian of Eqs. (3.65)-(3.68) about trim (theta0 = delta0 = 0, "
                "k = 2742) against the a_ij of Eq. (3.75): largest entry difference / largest |a_ij| = " + fmt(ea, 2));
    audit.claim("S3.3.1/lin/B", eb < 1e-6, eb, "walters::towed::numerical_linearisation",
                "the same for the b_ij: " + fmt(eb, 2));
    audit.claim("S3.3.1/lin/L-thesis", el < 1e-6, el, "walters::towed::numerical_linearisation",
                "gust force Z_w w_F and moment M_w w_F added after eliminating delta_ddot, as the thesis does: " + fmt(el, 2));
    // About a non-level trim (theta0 = 5 deg, same cable) the hand linearisation keeps the
    // theta0 = 0 values of the cable and gravity terms: list the entries that then disagree.
    const double th0 = 5.0 * std::numbers::pi / 180.0;
    const StateSpace tilt = numerical_linearisation(body, cable, in.k_nominal, aero.d, sf.u0, th0, 0.0);
    std::string which;
    double worst = 0.0;
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) {
        const double dlt = std::abs(tilt.A(i, j) - hand.A(i, j));
        if (dlt > 1e-6 * hand.A.cwiseAbs().maxCoeff()) {
          which += (which.empty() ? "" : ", ") + std::string("a") + std::to_string(i + 1) + std::to_string(j + 1) +
                   " " + fmt(hand.A(i, j), 4) + " -> " + fmt(tilt.A(i, j), 4);
          worst = std::max(worst, dlt / std::max(std::abs(hand.A(i, j)), 1e-300));
        }
      }
    audit.claim("S3.3.1/lin/A-theta0", which.empty(), worst, "walters::towed::numerical_linearisation",
                "Jacobian about theta0 = 5 deg against the a_ij (which use L_v = F sin(gamma) + mg and D_v = F cos(gamma)): "
                "entries that differ (hand -> numerical): " + (which.empty() ? std::string("none") : which) +
                    "; largest relative change " + fmt(worst, 3) +
                    ". The printed a13, a23 hold about theta0 = 0 only; a23 is sensitive because mg sin(theta0) "
                    "(42.7 N at 5 deg) is a quarter of D_v.");
    const StateSpace rel = numerical_linearisation(body, cable, in.k_nominal, aero.d, sf.u0, 0.0, 0.0,
                                                   GustModel::relative_wind);
    const double er = (rel.L - hand.L).cwiseAbs().maxCoeff() / rel.L.cwiseAbs().maxCoeff();
    audit.claim("S3.3.1/lin/L-relative-wind", er < 1e-6, er, "walters::towed::numerical_linearisation",
                "gust as a change of the relative wind (w_F enters every w-derivative): L = (" +
                    fmt(rel.L(0)) + ", " + fmt(rel.L(1)) + ", 0, " + fmt(rel.L(3)) + ", 0, " + fmt(rel.L(5)) +
                    ") against the thesis's (0, " + fmt(hand.L(1)) + ", 0, " + fmt(hand.L(3)) +
                    ", 0, 0): l1, l2, l4, l6 disagree (X_w and the G coupling are missing)");
  }

  // --- Models of the four stiffnesses ------------------------------------------------------
  const double ks[4] = {in.k_cases[0], in.k_cases[1], in.k_cases[2], in.k_nominal};
  std::vector<StateSpace> models, models_rel, models_printed, models_ring;
  // Variant: the ring wing's own induced-drag factor 1/(2 pi A) of Eq. (3.60) in the polar.
  const TowedAerodynamics aero_ring = stability_derivatives(
      in.geometry, in.flight, aero.slope_aft, aero.slope_fore, towed_inputs::dCm_dxi(),
      walters::annular::induced_drag_factor(aero.A));
  const SteadyFlight sf_ring{in.flight.u0, in.flight.L_v, aero_ring.D_v};
  // "As printed": the thesis's own model, Eq. (3.75) assembled from the derivatives printed in
  // Section 5.2.1, read from the towed_vehicle ledger (a variant, never an input of the
  // verdicts). The sign of xi follows the printed B (E-TOWED-XI-SIGN).
  StabilityDerivatives p;
  double printed_Dv = 0.0;
  {
    std::map<std::string, double> pr;
    for (const auto& row : walters::audit::read_ledger(WALTERS_LEDGER_DIR))
      if (row.program == "towed_vehicle" && row.printed) pr[row.key] = walters::audit::printed_value(*row.printed);
    const double m = body.m, B = body.B;
    p.X_u = pr.at("S5.2.1/Xu_m") * m; p.X_w = pr.at("S5.2.1/Xw_m") * m; p.Z_u = pr.at("S5.2.1/Zu_m") * m;
    p.Z_w = pr.at("S5.2.1/Zw_m") * m; p.Z_delta = pr.at("S5.2.1/Zd_m") * m;
    p.M_w = pr.at("S5.2.1/Mw_B") * B; p.M_q = pr.at("S5.2.1/Mq_B") * B; p.M_delta = pr.at("S5.2.1/Md_B") * B;
    p.M_nu = pr.at("S5.2.1/Mn_B") * B; p.M_eta = pr.at("S5.2.1/Me_B") * B;
    p.M_Aw = pr.at("S5.2.1/MAw_B") * B; p.M_Aq = pr.at("S5.2.1/MAq_B") * B; p.M_Adelta = pr.at("S5.2.1/MAd_B") * B;
    p.M_Anu = pr.at("S5.2.1/MAn_B") * B;
    p.M_xi = -pr.at("S5.2.1/Mx_B") * B;
    p.M_Axi = -p.M_xi;
    printed_Dv = pr.at("S5.2.1/D_v");
  }
  const SteadyFlight pf{in.flight.u0, in.flight.L_v, printed_Dv};
  for (double k : ks) {
    models.push_back(towed_state_space(body, sf, aero.d, k));
    StateSpace r = models.back();
    r.L = numerical_linearisation(body, cable, k, aero.d, sf.u0, 0.0, 0.0, GustModel::relative_wind).L;
    models_rel.push_back(r);
    models_printed.push_back(towed_state_space(body, pf, p, k));
    models_ring.push_back(towed_state_space(body, sf_ring, aero_ring.d, k));
  }

  // --- Claims, nominal weights and the grid -------------------------------------------------
  const Eigen::VectorXd omega = walters::control::logspace_omega(0.1, 1000.0, 500);
  const BrysonMaxima nominal = nominal_bryson_maxima();
  const ClaimsAt c = evaluate(models, nominal, omega);
  const ClaimsAt cp = evaluate(models_printed, nominal, omega);
  const ClaimsAt cr = evaluate(models_rel, nominal, omega);
  const ClaimsAt cq = evaluate(models_ring, nominal, omega);
  // The unstated flap moment slope dC_M/dxi halved and doubled.
  ClaimsAt cxi[2];
  for (int j = 0; j < 2; ++j) {
    const double f = j == 0 ? 0.5 : 2.0;
    const TowedAerodynamics ax = stability_derivatives(in.geometry, in.flight, f * towed_inputs::dCm_dxi());
    std::vector<StateSpace> mx;
    for (double k : ks) mx.push_back(towed_state_space(body, sf, ax.d, k));
    cxi[j] = evaluate(mx, nominal, omega);
  }
  const auto grid = weight_grid();
  std::vector<ClaimsAt> cg;
  for (const auto& w : grid) cg.push_back(evaluate(models, w.maxima, omega));
  std::string failing; // grid points at which the last counted claim fails
  auto count = [&](auto pred) {
    int n = 0;
    failing.clear();
    for (std::size_t i = 0; i < cg.size(); ++i) {
      if (pred(cg[i])) ++n;
      else failing += (failing.empty() ? "" : "; ") + grid[i].label;
    }
    return n;
  };
  const std::string grid_note = " Bryson grid (rho 0.1/1/10 x delta,nu maxima x0.1/1/10): ";
  const std::string f_mc = "walters::towed::modal_lqr";

  // A claim whose verdict does not move over the weight grid is recorded as a claim; one that
  // moves is recorded as depending on the unstated weights.
  auto record = [&](const std::string& key, bool nominal_holds, int grid_holds, double value,
                    const std::string& f, const std::string& note) {
    const std::string n = note + grid_note + std::to_string(grid_holds) + " of " + std::to_string(grid.size()) +
                          " hold" + (failing.empty() ? std::string(".") : " (fails at: " + failing + ").");
    if (grid_holds == 0 || grid_holds == static_cast<int>(grid.size()))
      audit.claim(key, nominal_holds, value, f, n);
    else
      audit.unstated(key, value, f, "verdict depends on the unstated Bryson maxima; nominal " +
                                        std::string(nominal_holds ? "holds" : "fails") + ". " + n);
  };

  record("S5.2.2/stabilisable/eta", c.stab_eta, count([](const ClaimsAt& x) { return x.stab_eta; }), 0.0,
         "walters::towed::towed_stabilisable",
         "PBH test of (A, B_eta) for k = 1000, 2000, 4000, 2742: " + std::string(c.stab_eta ? "stabilisable" : "NOT stabilisable") +
             " (as-printed model: " + (cp.stab_eta ? "yes" : "no") + ").");
  record("S5.2.2/stabilisable/eta-xi", c.stab_both, count([](const ClaimsAt& x) { return x.stab_both; }), 0.0,
         "walters::towed::towed_stabilisable",
         "PBH test of (A, [B_eta B_xi]) for the four k: " + std::string(c.stab_both ? "stabilisable" : "NOT stabilisable") +
             " (as-printed model: " + (cp.stab_both ? "yes" : "no") + ").");
  record("S5.2.2/closed-loop-stable", c.stable, count([](const ClaimsAt& x) { return x.stable; }), c.max_re, f_mc,
         "largest real part of the closed-loop poles over the 8 designs (4 k, with/without xi) = " + fmt(c.max_re, 4) +
             " 1/s (as-printed model " + fmt(cp.max_re, 4) + ", Eq. (3.60) polar " + fmt(cq.max_re, 4) +
             "; the relative-wind gust model has the same A).");
  double worst_drop[3] = {1e300, 1e300, 1e300}, worst_spread = 0.0;
  for (const auto& x : cg) {
    for (int i = 0; i < 3; ++i) worst_drop[i] = std::min(worst_drop[i], x.peak_drop_db[i]);
    worst_spread = std::max(worst_spread, x.flex_spread_db);
  }
  const char* fig_keys[3] = {"S5.2.2/peak-damped/k1000", "S5.2.2/peak-damped/k2000", "S5.2.2/peak-damped/k4000"};
  for (int i = 0; i < 3; ++i)
    record(fig_keys[i], c.damped[i], count([i](const ClaimsAt& x) { return x.damped[i]; }), c.peak_drop_db[i], f_mc,
           "k = " + fmt(ks[i], 4) + ": flexible-mode peak of |w/w_F| lower with xi by " + fmt(c.peak_drop_db[i]) +
               " dB, damping ratio " + fmt(c.zeta_eta[i]) + " (eta only) -> " + fmt(c.zeta_both[i]) +
               " (eta and xi). As-printed model: peak lower by " + fmt(cp.peak_drop_db[i]) + " dB, zeta " +
               fmt(cp.zeta_eta[i]) + " -> " + fmt(cp.zeta_both[i]) + "; relative-wind gust: " + fmt(cr.peak_drop_db[i]) +
               " dB; Eq. (3.60) polar: " + fmt(cq.peak_drop_db[i]) + " dB; dC_M/dxi x0.5: " +
               fmt(cxi[0].peak_drop_db[i]) + " dB, x2: " + fmt(cxi[1].peak_drop_db[i]) + " dB. Smallest peak reduction over the grid " + fmt(worst_drop[i]) + " dB.");
  const double threshold_db = 3.0;
  record("S5.2.2/no-flex-effect", c.flex_spread_db < threshold_db,
         count([&](const ClaimsAt& x) { return x.flex_spread_db < threshold_db; }), c.flex_spread_db, f_mc,
         "'no noticeable effect' read as: the closed-loop |w/w_F| with xi for k = 1000, 2000, 4000 differ by less than "
         "3 dB at every frequency in 0.1-1000 rad/s (a factor 1.41; chosen before computing). Largest difference " +
             fmt(c.flex_spread_db) + " dB (as-printed model " + fmt(cp.flex_spread_db) + " dB, relative-wind gust " +
             fmt(cr.flex_spread_db) + " dB, Eq. (3.60) polar " + fmt(cq.flex_spread_db) + " dB); largest over the grid " + fmt(worst_spread) + " dB.");

  // --- Impact (issue 13): the control claims from the printed model against the corrected one,
  // and, for the one root erratum of the derivatives that can be isolated, from the derivatives
  // computed with the rounded S = 0.42 m^2 (E-TOWED-S-ROUNDED) against the exact S = 0.416.
  {
    RingWingGeometry g42 = in.geometry;
    g42.c = 0.42 / (2.0 * g42.R); // S = 2 R c = 0.42, ring slopes kept at the exact A
    const TowedAerodynamics a42 = stability_derivatives(g42, in.flight, aero.slope_aft, aero.slope_fore,
                                                        towed_inputs::dCm_dxi(), polar_induced_drag_factor(aero.A));
    const SteadyFlight sf42{in.flight.u0, in.flight.L_v, a42.D_v};
    std::vector<StateSpace> m42;
    for (double k : ks) m42.push_back(towed_state_space(body, sf42, a42.d, k));
    const ClaimsAt c42 = evaluate(m42, nominal, omega);
    const std::string id = "E-TOWED-S-ROUNDED";
    const std::string why = "as printed: derivatives from the rounded S = 0.42 m^2; corrected: S = 2Rc = 0.416 m^2; "
                            "nominal Bryson maxima";
    audit.impact({id, "S5.2.2/closed-loop-stable", "largest closed-loop real part (1/s)", c42.max_re, c.max_re,
                  (c42.max_re < 0) != (c.max_re < 0), why});
    for (int i = 0; i < 3; ++i)
      audit.impact({id, fig_keys[i], "flexible peak reduction by xi (dB)", c42.peak_drop_db[i], c.peak_drop_db[i],
                    c42.damped[i] != c.damped[i], why});
    audit.impact({id, "S5.2.2/no-flex-effect", "largest spread of |w/w_F| over k (dB)", c42.flex_spread_db,
                  c.flex_spread_db, (c42.flex_spread_db < threshold_db) != (c.flex_spread_db < threshold_db),
                  why + "; threshold 3 dB"});
  }
  {
    const std::string id = "E-TOWED-FROM-PRINTED";
    const std::string why = "as printed: Eq. (3.75) from the printed derivatives; corrected: from the geometry; "
                            "nominal Bryson maxima";
    auto b = [](bool v) { return v ? 1.0 : 0.0; };
    audit.impact({id, "S5.2.2/stabilisable/eta", "(A, B_eta) stabilisable, 1 = yes", b(cp.stab_eta), b(c.stab_eta),
                  cp.stab_eta != c.stab_eta, why});
    audit.impact({id, "S5.2.2/stabilisable/eta-xi", "(A, [B_eta B_xi]) stabilisable, 1 = yes", b(cp.stab_both),
                  b(c.stab_both), cp.stab_both != c.stab_both, why});
    audit.impact({id, "S5.2.2/closed-loop-stable", "largest closed-loop real part (1/s)", cp.max_re, c.max_re,
                  (cp.max_re < 0) != (c.max_re < 0), why});
    for (int i = 0; i < 3; ++i)
      audit.impact({id, fig_keys[i], "flexible peak reduction by xi (dB)", cp.peak_drop_db[i], c.peak_drop_db[i],
                    cp.damped[i] != c.damped[i], why});
    audit.impact({id, "S5.2.2/no-flex-effect", "largest spread of |w/w_F| over k (dB)", cp.flex_spread_db,
                  c.flex_spread_db, (cp.flex_spread_db < threshold_db) != (c.flex_spread_db < threshold_db),
                  why + "; threshold 3 dB"});
  }

  // --- Figures 5-18 to 5-20 -------------------------------------------------------------------
  const char* fig_names[3] = {"fig_5-18", "fig_5-19", "fig_5-20"};
  std::vector<std::vector<double>> table_rows;
  for (int i = 0; i < 4; ++i) {
    const StateSpace& s = models[static_cast<std::size_t>(i)];
    const StateSpace& sp = models_printed[static_cast<std::size_t>(i)];
    const auto d1 = modal_lqr(s, nominal, ControlSet::eta_only);
    const auto d2 = modal_lqr(s, nominal, ControlSet::eta_and_xi);
    const auto p1 = modal_lqr(sp, nominal, ControlSet::eta_only);
    const auto p2 = modal_lqr(sp, nominal, ControlSet::eta_and_xi);
    const Eigen::MatrixXd A_open = s.A;
    const auto fo = flexible_mode(A_open, s.L, nominal);
    const auto f1 = flexible_mode(d1.A_closed, s.L, nominal);
    const auto f2 = flexible_mode(d2.A_closed, s.L, nominal);
    table_rows.push_back({ks[i], fo.frequency, fo.damping, fo.peak_gain_db, f1.frequency, f1.damping,
                          f1.peak_gain_db, f2.frequency, f2.damping, f2.peak_gain_db});
    if (i == 3) break; // the nominal k has no thesis figure
    const Eigen::VectorXcd h0 = gust_to_w_response(A_open, s.L, omega);
    const Eigen::VectorXcd h1 = gust_to_w_response(d1.A_closed, s.L, omega);
    const Eigen::VectorXcd h2 = gust_to_w_response(d2.A_closed, s.L, omega);
    const Eigen::VectorXcd q1 = gust_to_w_response(p1.A_closed, sp.L, omega);
    const Eigen::VectorXcd q2 = gust_to_w_response(p2.A_closed, sp.L, omega);
    std::vector<std::vector<double>> rows;
    using walters::control::magnitude_db;
    for (Eigen::Index j = 0; j < omega.size(); ++j)
      rows.push_back({omega(j), magnitude_db(h0(j)), magnitude_db(h1(j)), magnitude_db(h2(j)),
                      magnitude_db(q1(j)), magnitude_db(q2(j))});
    audit.figure(fig_names[i],
                 "Figure " + std::string(fig_names[i]).substr(4) + ": towed vehicle gust response w/w_F, k = " + fmt(ks[i], 4) +
                     " N m, LQR with η only and with η and ξ",
                 {"omega_rad_s", "open_loop_dB", "eta_only_dB", "eta_xi_dB", "as_printed_eta_only_dB",
                  "as_printed_eta_xi_dB"},
                 rows,
                 "set logscale x\nset xlabel 'frequency (rad/s)'\nset ylabel '|w/w_F| (dB)'\nset key bottom left\n"
                 "plot data u 1:2 w l dt 3 lc rgb 'gray' t 'open loop (unstable, formal)', "
                 "'' u 1:3 w l lw 2 t 'LQR, η only', '' u 1:4 w l lw 2 t 'LQR, η and ξ', "
                 "'' u 1:5 w l dt 2 t 'as printed, η only', '' u 1:6 w l dt 2 t 'as printed, η and ξ'");
  }
  std::sort(table_rows.begin(), table_rows.end());
  audit.figure("towed_flexible_mode_table",
               "Supplementary to Section 5.2.2: towed vehicle flexible mode, frequency, damping and peak gain",
               {"k_N_m", "open_omega", "open_zeta", "open_peak_dB", "eta_omega", "eta_zeta", "eta_peak_dB",
                "eta_xi_omega", "eta_xi_zeta", "eta_xi_peak_dB"},
               table_rows,
               "set xlabel 'spring stiffness k (N m)'\nset ylabel 'damping ratio of the flexible mode'\nset key top left\n"
               "plot data u 1:3 w lp t 'open loop', '' u 1:6 w lp t 'LQR, η only', '' u 1:9 w lp t 'LQR, η and ξ'");
  return audit.finish();
}
