// Section 6.2's first recommendation carried into the vehicle studies: the lift-curve slopes of
// the thesis's models (Eq. (3.1) for the Magneplane surfaces, lifting-line theory Eq. (3.59) for
// the towed body's rings) replaced by the lifting-surface lattices of the library
// (walters::aero::vortex_lattice, walters::annular::solve_vortex_ring_lattice), and the
// vehicle conclusions recomputed under each model: aero.model = empirical | lifting-line |
// vortex-lattice.
//
// Maglev: the simulation's lumped slope C_La = 4 (Section 5.1.1) is scaled by the ratio of the
// area-weighted Table 5.1 surface slopes under the chosen model to those of Eq. (3.1) (the
// lumping itself is kept). Towed: the ring slopes enter the Section 3.3.1 derivatives directly.
// Panel counts and convergence are reported. Ledger: validation/ledger/aero_models.tsv.

#include "audit.hpp"
#include "maglev_inputs.hpp"
#include "maglev_slope_models.hpp"
#include "section_6_2_designs.hpp"
#include "towed_inputs.hpp"

#include "walters/annular/lifting_line.hpp"
#include "walters/annular/vortex_ring_lattice.hpp"
#include "walters/control/frequency_response.hpp"
#include "walters/control/hinf.hpp"
#include "walters/towed/modal_control.hpp"

#include <algorithm>
#include <array>
#include <map>
#include <cmath>
#include <string>
#include <vector>

namespace {
using namespace section_6_2;
namespace an = walters::annular;
namespace mg = walters::maglev;
namespace tw = walters::towed;

std::string fmt(double v, int digits = 4) { return walters::audit::format_number(v, digits); }

const auto& models = slope_models::names;

// Ring lattice levels (chordwise x circumferential); the finest is used.
const std::array<std::array<int, 2>, 3> ring_levels{{{4, 32}, {8, 64}, {12, 96}}};
using slope_models::planform_levels;

struct RingSlope {
  double value = 0, previous = 0; // finest and next-finest lattice (convergence)
};

RingSlope ring_slope(double aspect_ratio, const std::string& model) {
  if (model != "vortex-lattice") return {an::lifting_line_lift_curve_slope(aspect_ratio), an::lifting_line_lift_curve_slope(aspect_ratio)};
  RingSlope r;
  for (const auto& lv : ring_levels) {
    r.previous = r.value;
    r.value = an::solve_vortex_ring_lattice(aspect_ratio, lv[0], lv[1]).lift_curve_slope;
  }
  return r;
}

// Peak of |z/z_T| (dB) of the maglev LQR at bending frequency f, with or without alpha_B.
double maglev_peak_db(const mg::MaglevParameters& p, const std::map<std::string, double>& v, double f_hz, bool surface) {
  const Plant pl = maglev_plant(p, f_hz, surface);
  MatrixXd q, r;
  maglev_weights(v, pl.B.cols(), q, r);
  const MatrixXd g = ctl::lqr(pl.A, pl.B, q, r).G;
  const MatrixXd c = MatrixXd::Identity(1, pl.A.rows());
  return 20.0 * std::log10(ctl::hinf_norm(pl.A - pl.B * g, pl.E, c, MatrixXd::Zero(1, 1)));
}

// Closed-loop |z/z_T| (dB) of a maglev LQR on a grid (Hz). `flexible`: 7-DOF at f_hz, else the
// rigid 6-DOF model; `flex_cost`: delta and nu in Q (flexible only).
struct MaglevLoop {
  MatrixXd a_cl, e;
};
MaglevLoop maglev_lqr(mg::MaglevParameters p, const std::map<std::string, double>& v, double f_hz, bool flexible, bool surface,
                      bool flex_cost) {
  if (flexible) p.bending_frequency = two_pi * f_hz;
  const auto lin = mg::linearise_longitudinal(p, flexible ? mg::MaglevModel::flexible : mg::MaglevModel::rigid, surface);
  const Eigen::Index n = lin.A.rows(), outs = (flexible && flex_cost) ? 6 : 4;
  VectorXd ym(6);
  ym << v.at("max_z"), v.at("max_w"), v.at("max_theta"), v.at("max_q"), v.at("max_delta"), v.at("max_nu");
  const auto bw = ctl::bryson_weights(MatrixXd::Identity(n, n).topRows(outs), ym.head(outs), VectorXd::Constant(lin.B.cols(), v.at("max_alpha")),
                                      v.at("bryson_rho"));
  return {lin.A - lin.B * ctl::lqr(lin.A, lin.B, bw.Q, bw.R).G, lin.G.col(0)};
}
VectorXd bode_z_db(const MaglevLoop& l, const VectorXd& f_hz) {
  MatrixXd c = MatrixXd::Zero(1, l.a_cl.rows());
  c(0, 0) = 1.0;
  return ctl::frequency_response(l.a_cl, l.e, c, MatrixXd::Zero(1, 1), two_pi * f_hz).magnitude_db(0, 0);
}
int light_pairs(const MaglevLoop& l) {
  int k = 0;
  for (const auto& z : l.a_cl.eigenvalues())
    if (z.imag() > 1e-9 && -z.real() / std::abs(z) < 0.3) ++k;
  return k;
}

} // namespace

int main(int argc, char** argv) {
  walters::audit::Session audit("aero_models", argc, argv);

  // ===================================================================== Magneplane surfaces
  const slope_models::Scales sc = slope_models::maglev_slope_scales();
  const double* scale = sc.scale;
  audit.unstated("A/maglev/lift-slope-scale", scale[2], "walters::aero::vortex_lattice",
                 "value: lattice / Eq. (3.1) ratio of the area-weighted Table 5.1 slopes, applied to the lumped C_La = 4 (lifting line: " +
                     fmt(scale[1]) + "). Unswept quarter-chord planforms, lattices " + std::to_string(planform_levels[0]) + "x" +
                     std::to_string(planform_levels[0]) + " and " + std::to_string(planform_levels[1]) + "x" +
                     std::to_string(planform_levels[1]) + " per half wing, Richardson-extrapolated (largest change from the finer lattice " +
                     fmt(100.0 * sc.worst_change, 2) + " %). " + sc.note);

  // Section 5.1.3 conclusions under each model: alpha_B lowers the resonant peak of |z/z_T| at
  // f = 2.5 and 0.75 Hz (Figures 5-15, 5-16).
  const auto setup = maglev_inputs::load();
  bool survives_peak = true;
  std::string mnote;
  double drop_lattice = 0.0;
  for (int m = 0; m < 3; ++m) {
    mg::MaglevParameters p = setup.p;
    p.lift_slope *= scale[m];
    bool ok = true;
    mnote += models[static_cast<std::size_t>(m)] + " (C_La " + fmt(p.lift_slope) + "): ";
    for (double f : {2.5, 0.75}) {
      const double drop = maglev_peak_db(p, setup.v, f, false) - maglev_peak_db(p, setup.v, f, true);
      ok = ok && drop > 0.0;
      if (m == 2 && f == 2.5) drop_lattice = drop;
      mnote += "f " + fmt(f, 2) + " Hz peak drop " + fmt(drop, 3) + " dB; ";
    }
    if (m > 0) survives_peak = survives_peak && ok;
  }
  audit.finding("A/maglev/alphaB-lowers-peak-under-lattice", survives_peak, drop_lattice, "walters::control::hinf_norm",
                "alpha_B lowers the peak of |z/z_T| (LQR, Bryson weights of the case) at f = 2.5 and 0.75 Hz under every model; value: "
                "drop at 2.5 Hz with the lattice (dB). " + mnote,
                "Section 6.2 asks whether a lifting-surface analysis changes the results; the thesis does not give them, so the "
                "project re-judges the Figure 5-15/5-16 conclusion with the lattice slope");

  // The Section 5.1.3 conclusions of the conclusions register under each model, computed as
  // maglev_modal_control.cpp computes them (grid 0.05-20 Hz; light poles: zeta < 0.3).
  std::vector<std::vector<double>> concl_rows;
  std::string cnote;
  {
    VectorXd fgrid(301);
    for (int i = 0; i <= 300; ++i) fgrid(i) = 0.05 * std::pow(10.0, 2.6 * i / 300.0);
    const auto at = [&](const VectorXd& db, double f0) {
      Eigen::Index best = 0;
      for (Eigen::Index i = 0; i < fgrid.size(); ++i)
        if (std::abs(std::log(fgrid(i) / f0)) < std::abs(std::log(fgrid(best) / f0))) best = i;
      return db(best);
    };
    double holds[5][3]{};
    for (int m = 0; m < 3; ++m) {
      mg::MaglevParameters p = setup.p;
      p.lift_slope *= scale[m];
      const auto& v = setup.v;
      const MaglevLoop rigid = maglev_lqr(p, v, 0.0, false, false, false);
      const VectorXd b_rigid = bode_z_db(rigid, fgrid);
      bool one_more = true;
      std::vector<double> wn, dev;
      for (double f : {0.75, 1.5, 2.5, 5.0}) {
        const MaglevLoop l = maglev_lqr(p, v, f, true, false, true);
        one_more = one_more && light_pairs(l) == light_pairs(rigid) + 1;
        double zmin = 2.0, w = 0.0;
        for (const auto& z : l.a_cl.eigenvalues())
          if (z.imag() > 1e-9 && -z.real() / std::abs(z) < zmin) zmin = -z.real() / std::abs(z), w = std::abs(z);
        wn.push_back(w);
        dev.push_back(std::abs(at(bode_z_db(l, fgrid), 0.1) - at(b_rigid, 0.1)));
      }
      holds[0][m] = one_more && std::is_sorted(wn.begin(), wn.end());              // C5.1.3/one-flexible-mode
      holds[1][m] = dev.front() > dev.back();                                       // C5.1.3/flexibility-near-rigid-modes
      holds[2][m] = (bode_z_db(maglev_lqr(p, v, 1.5, true, false, true), fgrid) -
                     bode_z_db(maglev_lqr(p, v, 1.5, true, false, false), fgrid)).cwiseAbs().maxCoeff() < 3.0; // delta-nu-weights
      double pk[2], lg[2];
      int j = 0;
      for (double f : {2.5, 0.75}) {
        const VectorXd bn = bode_z_db(maglev_lqr(p, v, f, true, false, true), fgrid);
        const VectorXd bw = bode_z_db(maglev_lqr(p, v, f, true, true, true), fgrid);
        pk[j] = bw.maxCoeff() - bn.maxCoeff();
        lg[j] = at(bn, 0.1) - at(bw, 0.1);
        ++j;
      }
      holds[3][m] = pk[0] < 0 && pk[1] < 0; // C5.1.3/modal-control-resonance, C6.1/maglev-modal-control-effective
      holds[4][m] = lg[1] > lg[0];          // C5.1.3/low-frequency-mixed
    }
    const char* ids[5] = {"C5.1.3/one-flexible-mode", "C5.1.3/flexibility-near-rigid-modes", "C5.1.3/delta-nu-weights",
                          "C5.1.3/modal-control-resonance", "C5.1.3/low-frequency-mixed"};
    for (int i = 0; i < 5; ++i) {
      concl_rows.push_back({static_cast<double>(i + 1), holds[i][0], holds[i][1], holds[i][2]});
      cnote += std::to_string(i + 1) + " " + ids[i] + ": " + (holds[i][0] ? "holds" : "fails") + " / " + (holds[i][1] ? "holds" : "fails") +
               " / " + (holds[i][2] ? "holds" : "fails") + "; ";
    }
  }

  // ============================================================================ towed body
  const auto in = towed_inputs::read();
  const double ar_aft = 2.0 * in.geometry.R / in.geometry.c, ar_fore = 2.0 * in.geometry.R_F / in.geometry.c_F;
  std::string tnote;
  bool survives = true;
  double zeta_gain_lattice = 0.0, ratio_aft = 0.0;
  double towed_holds[2][3]{};
  for (int m = 1; m < 3; ++m) { // "empirical" is the thesis's own ring model, lifting line (3.59)
    const auto sa = ring_slope(ar_aft, models[static_cast<std::size_t>(m)]);
    const auto sf = ring_slope(ar_fore, models[static_cast<std::size_t>(m)]);
    if (m == 2) ratio_aft = sa.value / an::lifting_line_lift_curve_slope(ar_aft);
    const auto aero = tw::stability_derivatives(in.geometry, in.flight, sa.value, sf.value, towed_inputs::dCm_dxi(),
                                                tw::polar_induced_drag_factor(ar_aft));
    const tw::SteadyFlight flight{in.flight.u0, in.flight.L_v, aero.D_v};
    bool ok = true;
    tnote += models[static_cast<std::size_t>(m)] + ": aft ring " + fmt(sa.value) + " (coarser lattice " + fmt(sa.previous) + "), fore ring " +
             fmt(sf.value) + " per rad; ";
    for (double k : in.k_cases) {
      const tw::StateSpace s = tw::towed_state_space(in.body, flight, aero.d, k);
      const auto m1 = tw::modal_lqr(s, tw::nominal_bryson_maxima(), tw::ControlSet::eta_only);
      const auto m2 = tw::modal_lqr(s, tw::nominal_bryson_maxima(), tw::ControlSet::eta_and_xi);
      const auto f1 = tw::flexible_mode(m1.A_closed, s.L, tw::nominal_bryson_maxima());
      const auto f2 = tw::flexible_mode(m2.A_closed, s.L, tw::nominal_bryson_maxima());
      const bool damped = f2.peak_gain_db < f1.peak_gain_db && f2.damping > f1.damping;
      ok = ok && damped;
      if (m == 2 && k == in.k_cases[0]) zeta_gain_lattice = f2.damping - f1.damping;
      tnote += "k " + fmt(k) + ": zeta " + fmt(f1.damping, 3) + " -> " + fmt(f2.damping, 3) + ", peak " + fmt(f1.peak_gain_db, 3) + " -> " +
               fmt(f2.peak_gain_db, 3) + " dB; ";
    }
    survives = survives && ok;
    // C5.2.2/no-flexibility-effect: |w/w_F| with xi for the three k within 3 dB (0.1-1000 rad/s).
    const VectorXd omega = ctl::logspace_omega(0.1, 1000.0, 400);
    std::vector<VectorXd> dbs;
    for (double k : in.k_cases) {
      const tw::StateSpace s = tw::towed_state_space(in.body, flight, aero.d, k);
      const auto d2 = tw::modal_lqr(s, tw::nominal_bryson_maxima(), tw::ControlSet::eta_and_xi);
      const Eigen::VectorXcd hw = tw::gust_to_w_response(d2.A_closed, s.L, omega);
      VectorXd db(omega.size());
      for (Eigen::Index j = 0; j < omega.size(); ++j) db(j) = ctl::magnitude_db(hw(j));
      dbs.push_back(db);
    }
    double spread = 0.0;
    for (std::size_t a = 0; a < dbs.size(); ++a)
      for (std::size_t b = a + 1; b < dbs.size(); ++b) spread = std::max(spread, (dbs[a] - dbs[b]).cwiseAbs().maxCoeff());
    towed_holds[0][m] = ok;
    towed_holds[1][m] = spread < 3.0;
  }
  towed_holds[0][0] = towed_holds[0][1]; // "empirical" for the rings is Eq. (3.59)
  towed_holds[1][0] = towed_holds[1][1];
  {
    const char* ids[2] = {"C5.2.2/peak-damped", "C5.2.2/no-flexibility-effect"};
    for (int i = 0; i < 2; ++i) {
      concl_rows.push_back({static_cast<double>(6 + i), towed_holds[i][0], towed_holds[i][1], towed_holds[i][2]});
      cnote += std::to_string(6 + i) + " " + ids[i] + ": " + (towed_holds[i][0] ? "holds" : "fails") + " / " +
               (towed_holds[i][1] ? "holds" : "fails") + " / " + (towed_holds[i][2] ? "holds" : "fails") + "; ";
    }
  }
  int changed = 0;
  for (const auto& r : concl_rows) changed += r[3] != r[1];
  audit.figure("conclusions_lattice",
               "Vehicle conclusions of the register recomputed with the thesis's slope (empirical), lifting line and vortex lattice "
               "(1 holds, 0 fails): 1 C5.1.3/one-flexible-mode, 2 C5.1.3/flexibility-near-rigid-modes, 3 C5.1.3/delta-nu-weights, "
               "4 C5.1.3/modal-control-resonance (and C6.1/maglev-modal-control-effective), 5 C5.1.3/low-frequency-mixed, "
               "6 C5.2.2/peak-damped (and C6.1/towed-modal-control-effective), 7 C5.2.2/no-flexibility-effect",
               {"conclusion", "empirical", "lifting-line", "vortex-lattice"}, concl_rows,
               "set xlabel 'conclusion'\nset ylabel 'holds (1) / fails (0)'\nset yrange [-0.2:1.2]\nplot data u 1:2 w p pt 7 ps 2 t 'empirical', "
               "'' u 1:4 w p pt 6 ps 3 t 'vortex lattice'");
  audit.unstated("A/conclusions/changed-under-lattice", changed, "walters::aero::vortex_lattice",
                 "number of the 7 recomputed vehicle conclusions whose verdict differs between the thesis's slope and the lattice; "
                 "each: empirical / lifting-line / vortex-lattice: " + cnote);
  audit.unstated("A/towed/ring-slopes", ratio_aft,
                 "walters::annular::solve_vortex_ring_lattice",
                 "value: aft ring lattice / Eq. (3.59) slope ratio; ring lattices " + std::to_string(ring_levels[2][0]) + " chordwise x " +
                     std::to_string(ring_levels[2][1]) + " round (convergence from " + std::to_string(ring_levels[1][0]) + " x " +
                     std::to_string(ring_levels[1][1]) + " in the note of the next row)");
  audit.finding("A/towed/xi-damps-flexible-mode-under-lattice", survives, zeta_gain_lattice, "walters::towed::flexible_mode",
                "with xi the flexible-mode peak of |w/w_F| falls and its damping rises at k = 1000, 2000, 4000 N m under Eq. (3.59) and "
                "under the ring lattice; value: damping gain at k = 1000 with the lattice. " + tnote,
                "the Section 5.2.2 conclusion rests on Eq. (3.59) slopes; the project re-judges it with lifting-surface slopes, as "
                "Section 6.2 recommends");
  return audit.finish();
}
