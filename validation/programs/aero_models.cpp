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

#include "aero_model.hpp"
#include "audit.hpp"
#include "box_wing_lattice.hpp"
#include "maglev_inputs.hpp"
#include "maglev_slope_models.hpp"
#include "section_6_2_designs.hpp"
#include "towed_inputs.hpp"

#include "tsv.hpp"

#include "walters/aero/lifting_line.hpp"
#include "walters/aero/rectangular_lifting_line.hpp"
#include "walters/annular/lifting_line.hpp"
#include "walters/annular/vortex_ring_lattice.hpp"
#include "walters/control/frequency_response.hpp"
#include "walters/control/hinf.hpp"
#include "walters/control/time_response.hpp"
#include "walters/maglev/surface_comparison.hpp"
#include "walters/vortex/box_wing_downwash.hpp"
#include "walters/towed/modal_control.hpp"

#include "magneplane_surfaces.hpp"

#include <algorithm>
#include <array>
#include <map>
#include <numbers>
#include <stdexcept>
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
aero_model::Model model_at(int m) {
  return std::array{aero_model::Model::empirical, aero_model::Model::lifting_line, aero_model::Model::vortex_lattice}[static_cast<std::size_t>(m)];
}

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

// Section 5.1.1's conservatism (Table 5.2 claims) with the slopes (and, for the lattice, the
// spanwise centres of pressure) of model m: the largest
// |lumped simulation| / |surface| force and moment ratios over the five surfaces of Table 5.2.
std::array<double, 2> conservatism(const slope_models::Scales& sc, int m) {
  const walters::data::Table t(WALTERS_VALIDATION_DATA_DIR "/table_5_2_inputs.tsv");
  std::map<std::string, double> p;
  for (std::size_t i = 0; i < t.size(); ++i) p[t.text(i, "parameter")] = t.number(i, "value");
  const std::size_t mi = static_cast<std::size_t>(m);
  const mg::LumpedAeroModel sim{p.at("rho"), p.at("u0"), p.at("S_w"), p.at("l_w"), p.at("l_wr"), p.at("CLa_sim") * sc.scale[mi]};
  const double alpha = p.at("alpha");
  std::map<int, walters::audit::MagneplaneSurface> surface;
  for (const auto& s : walters::audit::magneplane_surfaces()) surface[s.n] = s;
  const double y0_over_s = walters::aero::spanwise_lift_location(
      walters::aero::rectangular_wing_coefficients(surface.at(2).aspect_ratio, alpha));
  std::array<double, 2> worst{};
  for (int n : {1, 2, 3, 4, 6}) {
    const int roll_sign = n == 2 ? 1 : n == 3 ? -1 : 0;
    const auto lumped = mg::lumped_surface_contribution(sim, n, alpha);
    // The roll arm l2 = (y0/s) s: Table 5.1's lifting-line y0/s, or the lattice's spanwise centre of pressure.
    const double y0 = m == 2 ? sc.surface.at(n).y_cp_lattice : y0_over_s;
    const auto real = mg::surface_contribution(sim.density, sim.speed, surface.at(n).area, sc.surface_slope.at(n)[mi], p.at("l1"),
                                               y0 * surface.at(n).span, roll_sign, alpha);
    worst[0] = std::max(worst[0], std::abs(lumped.force) / std::abs(real.force));
    worst[1] = std::max(worst[1], std::abs(lumped.moment) / std::abs(real.moment));
  }
  return worst;
}

// Section 5.1.2's downwash moments over the surface moments (AHS, ASVS, APVS) with the slopes of
// model m: the FVS circulation of Eq. (5.1) from the FVS slope (the thesis's 2.64 for the
// empirical model), the panels' moments and the Section 5.1.1 surface moments from theirs.
double largest_downwash_ratio(const slope_models::Scales& sc, int m) {
  namespace vx = walters::vortex;
  std::map<std::string, double> in;
  const walters::data::Table t(WALTERS_VALIDATION_DATA_DIR "/section_5_1_2_inputs.tsv");
  for (std::size_t i = 0; i < t.size(); ++i) in[t.text(i, "name")] = t.number(i, "value");
  std::map<std::string, walters::audit::MagneplaneSurface> surf;
  for (const auto& s : walters::audit::magneplane_surfaces()) surf[s.wing] = s;
  const std::size_t mi = static_cast<std::size_t>(m);
  const auto slope = [&](const std::string& w) { return sc.surface_slope.at(surf.at(w).n)[mi]; };
  const auto& fvs = surf.at("FVS");
  const double fvs_slope = m == 0 ? in["fvs_lift_slope"] : slope("FVS");
  const double gamma = vx::fvs_vortex_strength(in["speed"], fvs.c_r, fvs.c_t, fvs_slope, in["alpha_deg"] * std::numbers::pi / 180.0);
  const auto& side = surf.at("ASVS");
  const auto& ahs = surf.at("AHS");
  const vx::BoxWingGeometry box{in["l_y"], in["l_z"], ahs.c_r, side.c_r, side.c_t};
  const vx::BoxWingDownwash dw(box, {gamma, in["speed"], in["vortex1_a0"], in["station_y0"], in["station_z0"], in["x_box_wing"]});
  const double rho = in["density"], V1 = in["speed_section_5_1_1"];
  double worst = 0.0;
  for (const auto& [panel, w] : std::vector<std::pair<vx::BoxPanel, std::string>>{
           {vx::BoxPanel::ahs, "AHS"}, {vx::BoxPanel::asvs, "ASVS"}, {vx::BoxPanel::apvs, "APVS"}}) {
    const double s_slope = slope(w == "AHS" ? "AHS" : "ASVS");
    const double surface_moment = walters::aero::lift(rho, V1, surf.at(w).area, s_slope, in["control_angle"]) * in["moment_arm_l1"];
    worst = std::max(worst, std::abs(dw.moment(panel, rho, V1, s_slope) / surface_moment));
  }
  return worst;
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
    const mg::MaglevParameters p = aero_model::maglev_parameters(setup.p, {model_at(m)});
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
  std::map<std::string, std::array<double, 3>> maglev_verdict; // register id -> 1 holds / 0 fails per model
  double seven_dof_gap[3]{};
  {
    VectorXd fgrid(301);
    for (int i = 0; i <= 300; ++i) fgrid(i) = 0.05 * std::pow(10.0, 2.6 * i / 300.0);
    const auto at = [&](const VectorXd& db, double f0) {
      Eigen::Index best = 0;
      for (Eigen::Index i = 0; i < fgrid.size(); ++i)
        if (std::abs(std::log(fgrid(i) / f0)) < std::abs(std::log(fgrid(best) / f0))) best = i;
      return db(best);
    };
    double holds[6][3]{};
    for (int m = 0; m < 3; ++m) {
      const mg::MaglevParameters p = aero_model::maglev_parameters(setup.p, {model_at(m)});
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
      // C5.1.3/seven-dof-valid, the three claims of Figures 5-10 to 5-12 on the linear loops: the
      // largest |z| and |theta| gaps between the 7-DOF and the 6-DOF responses to a 2 cm track
      // step over 0-4 s fall as the bending frequency rises (to under a fifth of the 0.75 Hz gap
      // by 10 Hz), and the steady |delta| (trim plus closed-loop DC response) falls.
      {
        const double step_ft = 0.02 / 0.3048;
        const auto response = [&](const MaglevLoop& l) {
          const auto z = ctl::zoh_discretise(l.a_cl, l.e, 0.01);
          std::vector<std::array<double, 2>> out;
          VectorXd x = VectorXd::Zero(l.a_cl.rows());
          for (int k = 0; k <= 400; ++k, x = z.Phi * x + z.Gamma * step_ft) out.push_back({x(0), x(2)});
          return out;
        };
        const auto r6 = response(rigid);
        std::vector<double> dz, dth, dss;
        for (double f : {0.75, 1.5, 2.5, 5.0, 10.0}) {
          const MaglevLoop l = maglev_lqr(p, v, f, true, false, true);
          const auto r7 = response(l);
          double ez = 0, et = 0;
          for (std::size_t k = 0; k < r7.size(); ++k) {
            ez = std::max(ez, std::abs(r7[k][0] - r6[k][0]));
            et = std::max(et, std::abs(r7[k][1] - r6[k][1]));
          }
          dz.push_back(ez);
          dth.push_back(et);
          mg::MaglevParameters pf = p;
          pf.bending_frequency = two_pi * f;
          const VectorXd x_ss = -l.a_cl.fullPivLu().solve(l.e * step_ft);
          dss.push_back(std::abs(mg::longitudinal_trim(pf, mg::MaglevModel::flexible)(4) + x_ss(4)));
        }
        const auto falls = [](const std::vector<double>& g) { return std::is_sorted(g.rbegin(), g.rend()); };
        holds[5][m] = falls(dz) && dz.back() < 0.2 * dz.front() && falls(dth) && dth.back() < 0.2 * dth.front() && falls(dss);
        seven_dof_gap[m] = dz.back() / dz.front();
      }
    }
    for (int m = 0; m < 3; ++m) {
      maglev_verdict["C5.1.3/one-flexible-mode"][m] = holds[0][m];
      maglev_verdict["C5.1.3/flexibility-near-rigid-modes"][m] = holds[1][m];
      maglev_verdict["C5.1.3/delta-nu-weights"][m] = holds[2][m];
      maglev_verdict["C5.1.3/modal-control-resonance"][m] = holds[3][m];
      maglev_verdict["C6.1/maglev-modal-control-effective"][m] = holds[3][m];
      maglev_verdict["C5.1.3/low-frequency-mixed"][m] = holds[4][m];
      maglev_verdict["C5.1.3/seven-dof-valid"][m] = holds[5][m];
      maglev_verdict["C6.1/other-tests-positive"][m] = holds[0][m] && holds[1][m] && holds[2][m];
    }
  }

  // ============================================================================ towed body
  const auto in = towed_inputs::read();
  const double ar_aft = 2.0 * in.geometry.R / in.geometry.c, ar_fore = 2.0 * in.geometry.R_F / in.geometry.c_F;
  std::string tnote;
  bool survives = true;
  double zeta_gain_lattice = 0.0, zeta_gain_mid_chord = 0.0, ratio_aft = 0.0;
  double towed_holds[2][4]{};
  tw::StateSpace towed_ss[4]; // at the first k, per model (the empirical one is Eq. (3.59))
  // "empirical" is the thesis's own ring model, lifting line (3.59); m = 3 is the lattice with the
  // printed arms read as reaching the rings' mid-chord instead of the quarter chord (sensitivity).
  for (int m = 1; m < 4; ++m) {
    const int mm = std::min(m, 2);
    const auto sa = ring_slope(ar_aft, models[static_cast<std::size_t>(mm)]);
    const auto sf = ring_slope(ar_fore, models[static_cast<std::size_t>(mm)]);
    if (m == 2) ratio_aft = sa.value / an::lifting_line_lift_curve_slope(ar_aft);
    const auto model = aero_model::towed_model(in, {model_at(mm)}, m == 3 ? 0.5 : 0.25); // the ring lattice at the finest level of ring_levels
    const auto& aero = model.aero; // lattice: each ring's lift at its centre of pressure
    const tw::SteadyFlight flight{in.flight.u0, in.flight.L_v, aero.D_v};
    bool ok = true;
    tnote += (m == 3 ? std::string("vortex-lattice with the arms to the mid-chord") : models[static_cast<std::size_t>(m)]) + ": aft ring " + fmt(sa.value) + " (coarser lattice " + fmt(sa.previous) + "), fore ring " +
             fmt(sf.value) + " per rad; centres of pressure x_cp/c " + fmt(model.aft.centre) + ", " + fmt(model.fore.centre) +
             ", lift arms " + fmt(model.arm_aft) + ", " + fmt(model.arm_fore) + " m; ";
    towed_ss[m] = tw::towed_state_space(in.body, flight, aero.d, in.k_cases[0]);
    for (double k : in.k_cases) {
      const tw::StateSpace s = tw::towed_state_space(in.body, flight, aero.d, k);
      const auto m1 = tw::modal_lqr(s, tw::nominal_bryson_maxima(), tw::ControlSet::eta_only);
      const auto m2 = tw::modal_lqr(s, tw::nominal_bryson_maxima(), tw::ControlSet::eta_and_xi);
      const auto f1 = tw::flexible_mode(m1.A_closed, s.L, tw::nominal_bryson_maxima());
      const auto f2 = tw::flexible_mode(m2.A_closed, s.L, tw::nominal_bryson_maxima());
      const bool damped = f2.peak_gain_db < f1.peak_gain_db && f2.damping > f1.damping;
      ok = ok && damped;
      if (m == 2 && k == in.k_cases[0]) zeta_gain_lattice = f2.damping - f1.damping;
      if (m == 3 && k == in.k_cases[0]) zeta_gain_mid_chord = f2.damping - f1.damping;
      tnote += "k " + fmt(k) + ": zeta " + fmt(f1.damping, 3) + " -> " + fmt(f2.damping, 3) + ", peak " + fmt(f1.peak_gain_db, 3) + " -> " +
               fmt(f2.peak_gain_db, 3) + " dB; ";
    }
    if (m < 3) survives = survives && ok;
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
  for (int m = 0; m < 3; ++m) {
    maglev_verdict["C5.2.2/peak-damped"][m] = towed_holds[0][m];
    maglev_verdict["C6.1/towed-modal-control-effective"][m] = towed_holds[0][m];
    maglev_verdict["C5.2.2/no-flexibility-effect"][m] = towed_holds[1][m];
  }

  // ====================================== every conclusion of the register, under each model
  // Aerodynamic conclusions: Section 5.1.1's conservatism (T5.2 claims: ratios <= 1) and
  // Section 5.1.2's negligible downwash (S5.1.2 claims: ratio < 10 %), with each model's slopes.
  std::string anote;
  double worst_lattice_ratio[2]{}, downwash_lattice = 0.0;
  for (int m = 0; m < 3; ++m) {
    const auto c = conservatism(sc, m);
    const double d = largest_downwash_ratio(sc, m);
    const bool conservative = c[0] <= 1.0 && c[1] <= 1.0, negligible = d < 0.10;
    for (const char* id : {"C5.1.1/simulation-conservative", "C6.1/aerodynamics-adequate"}) maglev_verdict[id][static_cast<std::size_t>(m)] = conservative;
    for (const char* id : {"C5.1.2/downwash-negligible", "C5.2.2/fore-wing-downwash"}) maglev_verdict[id][static_cast<std::size_t>(m)] = negligible;
    if (m == 2) worst_lattice_ratio[0] = c[0], worst_lattice_ratio[1] = c[1], downwash_lattice = d;
    anote += models[static_cast<std::size_t>(m)] + ": largest simulation/surface force ratio " + fmt(c[0]) + ", moment ratio " + fmt(c[1]) +
             ", largest downwash/surface moment ratio " + fmt(d, 3) + "; ";
  }
  // The same aerodynamic conclusions with the box wing's members from the joined box lattice
  // (box_wing_lattice.hpp: AHS in heave with the fins as end plates, fins in side force with the
  // body as a wall), the other surfaces' lattice slopes kept; the lumped slope's scale from them.
  const slope_models::Scales box_sc = box_lattice::with_joined_box(sc, box_lattice::chosen());
  const auto box_c = conservatism(box_sc, 2);
  const double box_d = largest_downwash_ratio(box_sc, 2);
  double box_ll = 0.0;
  for (const auto& [n, a] : box_sc.surface_slope) box_ll = std::max(box_ll, std::abs(a[1] / a[2] - 1.0));
  const bool box_conservative = box_c[0] <= 1.0 && box_c[1] <= 1.0, box_negligible = box_d < 0.10, box_ll_unsuited = box_ll > 0.10;
  // C5.2.1/state-space: the printed A and B follow from the geometry under the thesis's ring
  // model; with lattice slopes the entries move (largest relative change over the entries above
  // 1e-9 of the largest, against the printed three significant figures: 0.5 %).
  double ss_change[3]{};
  for (int m = 1; m < 3; ++m) {
    Eigen::Matrix<double, 6, 8> a0, a1;
    a0 << towed_ss[1].A, towed_ss[1].B;
    a1 << towed_ss[m].A, towed_ss[m].B;
    const double floor = 1e-9 * a0.cwiseAbs().maxCoeff();
    for (Eigen::Index i = 0; i < a0.size(); ++i)
      if (std::abs(a0(i)) > floor) ss_change[m] = std::max(ss_change[m], std::abs(a1(i) / a0(i) - 1.0));
  }
  ss_change[0] = ss_change[1];
  for (int m = 0; m < 3; ++m) maglev_verdict["C5.2.1/state-space"][static_cast<std::size_t>(m)] = ss_change[m] < 0.005;
  // C6.2/lifting-line-low-aspect-ratio: lifting-line theory does not suit the Table 5.1 aspect
  // ratios when its slope departs from the model's by more than 10 % on some surface (a project
  // threshold); under the empirical model it is judged against Eq. (3.1).
  double ll_departure[3]{};
  for (int m = 0; m < 3; ++m)
    for (const auto& [n, a] : sc.surface_slope) ll_departure[m] = std::max(ll_departure[m], std::abs(a[1] / a[static_cast<std::size_t>(m == 1 ? 0 : m)] - 1.0));
  for (int m = 0; m < 3; ++m) maglev_verdict["C6.2/lifting-line-low-aspect-ratio"][static_cast<std::size_t>(m)] = ll_departure[m] > 0.10;

  const walters::data::Table reg(WALTERS_CONCLUSIONS_TSV);
  int changed = 0;
  for (std::size_t i = 0; i < reg.size(); ++i) {
    const std::string id = reg.text(i, "id");
    const auto it = maglev_verdict.find(id);
    if (it == maglev_verdict.end()) throw std::runtime_error("aero_models: conclusion " + id + " of the register is not re-judged");
    const auto& h = it->second;
    concl_rows.push_back({static_cast<double>(i + 1), h[0], h[1], h[2]});
    changed += h[2] != h[0];
    cnote += std::to_string(i + 1) + " " + id + ": " + (h[0] ? "holds" : "fails") + " / " + (h[1] ? "holds" : "fails") + " / " +
             (h[2] ? "holds" : "fails") + "; ";
    std::string how;
    if (id == "C5.1.1/simulation-conservative" || id == "C6.1/aerodynamics-adequate")
      how = "largest lumped-simulation / surface ratio, force " + fmt(worst_lattice_ratio[0]) + ", moment " + fmt(worst_lattice_ratio[1]) +
            " (conservative when both <= 1; the roll arm at the lattice's spanwise centre of pressure)";
    else if (id == "C5.1.2/downwash-negligible" || id == "C5.2.2/fore-wing-downwash")
      how = "largest downwash / surface moment ratio " + fmt(downwash_lattice, 3) + " (negligible under 10 %; station y0, z0 as stated)";
    else if (id == "C5.2.1/state-space")
      how = "largest relative change of an A or B entry from Eq. (3.59) slopes " + fmt(100.0 * ss_change[2], 3) + " % (the print's 3 figures: 0.5 %)";
    else if (id == "C6.2/lifting-line-low-aspect-ratio")
      how = "largest departure of a lifting-line slope from the lattice " + fmt(100.0 * ll_departure[2], 3) + " % (threshold 10 %; from Eq. (3.1): " +
            fmt(100.0 * ll_departure[0], 3) + " %)";
    else if (id == "C5.1.3/seven-dof-valid")
      how = "linear 2 cm step: 7-DOF/6-DOF |z| gap at 10 Hz over that at 0.75 Hz " + fmt(seven_dof_gap[2], 3) + " (holds below 0.2 and falling, likewise theta; steady |delta| falling)";
    else
      how = "recomputed as its audit program computes it, with the lattice slopes";
    audit.finding("A/lattice/" + id, h[2] != 0.0, h[2], "walters::aero::vortex_lattice",
                  "the register's conclusion " + id + " re-judged with the vortex-lattice slopes: " + how +
                      ". Empirical / lifting-line / vortex-lattice: " + (h[0] ? "holds" : "fails") + " / " + (h[1] ? "holds" : "fails") +
                      " / " + (h[2] ? "holds" : "fails"),
                  "Section 6.2 recommends a lifting-surface analysis; the thesis does not give its results, so the project re-judges "
                  "each conclusion of the register with the lattice slopes");
  }
  {
    int box_changed = 0;
    std::string bnote;
    for (const auto& [id, v] : std::vector<std::pair<std::string, bool>>{{"C5.1.1/simulation-conservative", box_conservative},
                                                                          {"C6.1/aerodynamics-adequate", box_conservative},
                                                                          {"C5.1.2/downwash-negligible", box_negligible},
                                                                          {"C5.2.2/fore-wing-downwash", box_negligible},
                                                                          {"C6.2/lifting-line-low-aspect-ratio", box_ll_unsuited}}) {
      const bool members = maglev_verdict.at(id)[2] != 0.0;
      box_changed += v != members;
      bnote += id + ": " + (members ? "holds" : "fails") + " -> " + (v ? "holds" : "fails") + "; ";
    }
    const auto bracket = std::minmax({scale[0], scale[1], scale[2]});
    bool vehicle_agree = true; // the Magneplane's vehicle conclusions: the same verdict under every model
    for (const auto& [id, h] : maglev_verdict)
      if (id.rfind("C5.1.3/", 0) == 0 || id == "C6.1/maglev-modal-control-effective" || id == "C6.1/other-tests-positive")
        vehicle_agree = vehicle_agree && h[0] == h[1] && h[1] == h[2];
    const bool bracketed = box_sc.scale[2] >= bracket.first && box_sc.scale[2] <= bracket.second;
    audit.finding("A/lattice-box/aero-conclusions-unchanged", box_changed == 0, box_changed, "walters::aero::nonplanar_lattice",
                  "number of the register's aerodynamic conclusions whose lattice verdict changes when the box wing's members take the "
                  "joined box lattice's slopes (members alone -> joined box): " + bnote + "largest simulation/surface force ratio " +
                      fmt(box_c[0]) + ", moment " + fmt(box_c[1]) + ", downwash/surface moment " + fmt(box_d, 3) +
                      ", lifting-line departure " + fmt(100.0 * box_ll, 3) + " %. The vehicle conclusions are not re-judged with the "
                      "box: its lumped-slope scale " + fmt(box_sc.scale[2]) + " lies " + (bracketed ? "within" : "outside") +
                      " the range of the three models' scales (" + fmt(bracket.first) + " to " + fmt(bracket.second) +
                      "), under which their verdicts " + (vehicle_agree ? "agree" : "differ"),
                  "Section 3.2.1 neglects the interference of the box wing's members; the project solves the joined box and re-judges "
                  "the conclusions that take the surfaces' slopes directly");
  }
  audit.figure("conclusions_lattice",
               "The conclusions of the register (in its order, 1 to " + std::to_string(reg.size()) +
                   ") recomputed with the thesis's slope (empirical), lifting line and vortex lattice (1 holds, 0 fails)",
               {"conclusion", "empirical", "lifting-line", "vortex-lattice"}, concl_rows,
               "set xlabel 'conclusion'\nset ylabel 'holds (1) / fails (0)'\nset yrange [-0.2:1.2]\nplot data u 1:2 w p pt 7 ps 2 t 'empirical', "
               "'' u 1:4 w p pt 6 ps 3 t 'vortex lattice'");
  audit.unstated("A/conclusions/changed-under-lattice", changed, "walters::aero::vortex_lattice",
                 "number of the " + std::to_string(reg.size()) +
                     " conclusions of the register whose verdict differs between the thesis's slope and the lattice; "
                     "each: empirical / lifting-line / vortex-lattice: " + cnote + anote);
  audit.unstated("A/towed/ring-slopes", ratio_aft,
                 "walters::annular::solve_vortex_ring_lattice",
                 "value: aft ring lattice / Eq. (3.59) slope ratio; ring lattices " + std::to_string(ring_levels[2][0]) + " chordwise x " +
                     std::to_string(ring_levels[2][1]) + " round (convergence from " + std::to_string(ring_levels[1][0]) + " x " +
                     std::to_string(ring_levels[1][1]) + " in the note of the next row)");
  audit.finding("A/towed/conclusions-under-mid-chord-arms", towed_holds[0][3] != 0.0 && towed_holds[1][3] != 0.0, zeta_gain_mid_chord,
                "walters::cli::towed_model",
                "C5.2.2/peak-damped (xi lowers the flexible-mode peak and raises its damping at k = 1000, 2000, 4000 N m) and "
                "C5.2.2/no-flexibility-effect (|w/w_F| with xi within 3 dB over k) with the ring lattice and the printed arms "
                "read as reaching the rings' mid-chord (lift arms l + (x_cp/c - 1/2) c, l_F - (x_cp/c_F - 1/2) c_F) instead of the "
                "quarter chord: " + std::string(towed_holds[0][3] != 0.0 ? "holds" : "fails") + " / " +
                    (towed_holds[1][3] != 0.0 ? "holds" : "fails") + "; value: damping gain at k = 1000. See the note of "
                    "A/towed/xi-damps-flexible-mode-under-lattice for every k",
                "the reading of the printed arms (Section 5.2.1: to the ring centres) is the project's; its other reading moves "
                "each ring's lift by a quarter chord, so the two towed conclusions are re-judged under it");
  audit.finding("A/towed/xi-damps-flexible-mode-under-lattice", survives, zeta_gain_lattice, "walters::towed::flexible_mode",
                "with xi the flexible-mode peak of |w/w_F| falls and its damping rises at k = 1000, 2000, 4000 N m under Eq. (3.59) and "
                "under the ring lattice; value: damping gain at k = 1000 with the lattice. " + tnote,
                "the Section 5.2.2 conclusion rests on Eq. (3.59) slopes; the project re-judges it with lifting-surface slopes, as "
                "Section 6.2 recommends");
  return audit.finish();
}
