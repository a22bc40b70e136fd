// Section 6.2 (Further Work), built: LQG, LQG/LTR and H-infinity modal control of the towed
// body (Section 5.2 plants) and of the Magneplane vehicle (Section 5.1 plants), compared with
// the thesis's full-state LQR on the same plants, weights and disturbances: flexible-mode peak,
// control activity, sensor-noise sensitivity, margins at the plant input, robustness to the
// spring stiffness k (towed) or bending frequency f (maglev), and ISO 2631-1 W_k ride comfort.
//
// Every design input the thesis does not state (sensors, noise intensities, LTR parameter,
// H-infinity backoff, track roughness) is chosen in the `choices` namespace below and justified
// in derivations/robust_control.md; the ledger is validation/ledger/robust_control.tsv.

#include "audit.hpp"
#include "maglev_inputs.hpp"
#include "section_6_2_designs.hpp"
#include "towed_inputs.hpp"

#include "walters/control/bryson.hpp"
#include "walters/control/errors.hpp"
#include "walters/control/frequency_response.hpp"
#include "walters/control/hinf.hpp"
#include "walters/control/lqg.hpp"
#include "walters/control/loop_margins.hpp"
#include "walters/control/lqr.hpp"
#include "walters/control/state_space.hpp"
#include "walters/maglev/maglev_state_space.hpp"
#include "walters/maglev/ride_comfort.hpp"
#include "walters/towed/modal_control.hpp"
#include "walters/towed/towed_state_space.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

namespace {
namespace ctl = walters::control;
namespace mg = walters::maglev;
namespace tw = walters::towed;
using Eigen::MatrixXd;
using Eigen::VectorXd;
using namespace section_6_2;

std::string fmt(double v, int digits = 3) { return walters::audit::format_number(v, digits); }

// The same generalised plant's closed loop w -> z (for the gamma check).
double hinf_check(const Plant& p, const MatrixXd& q, const MatrixXd& r, double w_intensity, const Design& d) {
  const Eigen::Index n = p.A.rows(), m = p.B.cols();
  const ctl::StateSpace cl = closed(p, sqrt_diag(q), d);
  // Scale inputs: d by sqrt(W) (noise already unit intensity), outputs: [Q^1/2 x; R^1/2 u].
  ctl::StateSpace s = cl;
  s.B.leftCols(p.E.cols()) *= std::sqrt(w_intensity);
  s.D.leftCols(p.E.cols()) *= std::sqrt(w_intensity);
  s.C.bottomRows(m) = sqrt_diag(r) * s.C.bottomRows(m);
  s.D.bottomRows(m) = sqrt_diag(r) * s.D.bottomRows(m);
  (void)n;
  return ctl::hinf_norm(s.A, s.B, s.C, s.D);
}

double band_peak_db(const ctl::StateSpace& s, double lo, double hi) {
  const VectorXd om = ctl::logspace_omega(lo, hi, 400);
  const auto fr = ctl::frequency_response(s.A, s.B, s.C, s.D, om);
  double best = -1e300;
  for (Eigen::Index i = 0; i < om.size(); ++i) best = std::max(best, ctl::magnitude_db(fr.values[i](0, 0)));
  return best;
}

double rms(const ctl::StateSpace& s) {
  ctl::StateSpace t = s;
  return ctl::h2_norm(t);
}

} // namespace

int main(int argc, char** argv) {
  walters::audit::Session audit("robust_control", argc, argv);

  // =========================================================================== towed body
  const auto in = towed_inputs::read();
  const auto aero = tw::stability_derivatives(in.geometry, in.flight, towed_inputs::dCm_dxi());
  const tw::SteadyFlight sf{in.flight.u0, in.flight.L_v, aero.D_v};
  const auto towed_plant = [&](double k) { return section_6_2::towed_plant(in.body, sf, aero.d, k); };
  const tw::BrysonMaxima bm = tw::nominal_bryson_maxima();
  MatrixXd tq, tr;
  section_6_2::towed_weights(tq, tr);
  const Plant tp = towed_plant(choices::k_design);
  const MatrixXd cw = (MatrixXd(1, 6) << 0, 1, 0, 0, 0, 0).finished();
  double t_gamma = 0.0;
  const std::vector<Design> td = designs(tp, tq, tr, choices::towed_gust_intensity, t_gamma);
  const auto fm = tw::flexible_mode(tp.A, tp.E, bm);
  const double wf = fm.frequency;

  // Observability of the chosen sensors (PBH) and the separation principle on the LQG design.
  {
    const bool det = ctl::is_detectable(tp.A, tp.Cs);
    const bool obs = ctl::is_observable(tp.A, tp.Cs);
    audit.claim("S6.2/towed/sensors-detectable", det, std::nullopt, "walters::control::is_detectable",
                std::string("PBH test of (A, C) for the sensors theta, q, q + nu at k = 2742: detectable ") + (det ? "yes" : "no") +
                    ", observable " + (obs ? "yes" : "no"));
    const MatrixXd w = MatrixXd::Identity(1, 1) * choices::towed_gust_intensity;
    const auto g = ctl::lqg(tp.A, tp.B, tp.Cs, tq, tr, tp.E, w, tp.V);
    std::vector<std::complex<double>> a(g.closed_loop_poles.data(), g.closed_loop_poles.data() + 12), b;
    const Eigen::VectorXcd e1 = (tp.A - tp.B * g.K).eigenvalues(), e2 = (tp.A - g.L * tp.Cs).eigenvalues();
    for (int i = 0; i < 6; ++i) b.push_back(e1(i)), b.push_back(e2(i));
    double worst = 0.0;
    for (const auto& x : a) {
      double best = 1e300;
      for (const auto& y : b) best = std::min(best, std::abs(x - y) / std::max(1.0, std::abs(y)));
      worst = std::max(worst, best);
    }
    audit.claim("S6.2/towed/separation", worst < 1e-6, worst, "walters::control::lqg",
                "largest relative distance of an LQG closed-loop pole from eig(A - BK) u eig(A - LC): " + fmt(worst, 2));
  }

  // Comparison at k = 2742.
  struct Row {
    double peak_db, hinf_db, rms_eta, rms_xi, noise_eta, noise_xi, gm_lo, gm_hi, pm;
    double k_stable_fraction, k_worst_re, k_worst_peak_db;
  };
  std::vector<Row> rows;
  const std::vector<double> k_grid = [] {
    std::vector<double> v;
    for (int i = 0; i <= 30; ++i) v.push_back(1000.0 + 100.0 * i);
    return v;
  }();
  std::vector<std::vector<double>> k_sweep_rows(k_grid.size());
  std::vector<Plant> k_plants;
  for (double k : k_grid) k_plants.push_back(towed_plant(k));
  const VectorXd omega = ctl::logspace_omega(0.1, 1000.0, 400);
  std::vector<std::vector<double>> fr_rows(static_cast<std::size_t>(omega.size()));
  {
    const auto open = ctl::frequency_response(tp.A, tp.E, cw, MatrixXd::Zero(1, 1), omega);
    for (Eigen::Index i = 0; i < omega.size(); ++i)
      fr_rows[static_cast<std::size_t>(i)] = {omega(i), ctl::magnitude_db(open.values[i](0, 0))};
  }
  for (std::size_t k = 0; k < k_grid.size(); ++k) k_sweep_rows[k] = {k_grid[k]};
  std::string table;
  for (const Design& d : td) {
    const auto cl = closed(tp, cw, d);
    const auto gw = select(cl, 0, 1, 0, 1);
    const auto gu = select(cl, 0, 1, 1, 2);
    const auto nu = select(cl, 1, 3, 1, 2);
    Row r{};
    r.peak_db = band_peak_db(gw, wf / 2, 2 * wf);
    r.hinf_db = 20 * std::log10(ctl::hinf_norm(gw.A, gw.B, gw.C, gw.D));
    const double sw = std::sqrt(choices::towed_gust_intensity);
    r.rms_eta = sw * rms(select(gu, 0, 1, 0, 1)) * deg;
    r.rms_xi = sw * rms(select(gu, 0, 1, 1, 1)) * deg;
    r.noise_eta = d.full_state ? 0.0 : rms(select(nu, 0, 3, 0, 1)) * deg;
    r.noise_xi = d.full_state ? 0.0 : rms(select(nu, 0, 3, 1, 1)) * deg;
    const auto mgn = margins(tp, d);
    r.gm_lo = mgn.worst_gain_lower;
    r.gm_hi = mgn.worst_gain_upper;
    r.pm = mgn.worst_phase_margin_deg;
    int stable = 0;
    r.k_worst_re = -1e300;
    r.k_worst_peak_db = -1e300;
    for (std::size_t k = 0; k < k_grid.size(); ++k) {
      const auto c = closed(k_plants[k], cw, d);
      const double re = max_real(c);
      r.k_worst_re = std::max(r.k_worst_re, re);
      double pk = not_a_number;
      if (re < 0) {
        ++stable;
        const auto g = select(c, 0, 1, 0, 1);
        pk = 20 * std::log10(ctl::hinf_norm(g.A, g.B, g.C, g.D));
        r.k_worst_peak_db = std::max(r.k_worst_peak_db, pk);
      }
      k_sweep_rows[k].push_back(re);
      k_sweep_rows[k].push_back(pk);
    }
    r.k_stable_fraction = static_cast<double>(stable) / static_cast<double>(k_grid.size());
    rows.push_back(r);
    const auto fr = ctl::frequency_response(gw.A, gw.B, gw.C, gw.D, omega);
    for (Eigen::Index i = 0; i < omega.size(); ++i) fr_rows[static_cast<std::size_t>(i)].push_back(ctl::magnitude_db(fr.values[i](0, 0)));
    table += d.name + ": flexible peak " + fmt(r.peak_db) + " dB, ||w/w_F||inf " + fmt(r.hinf_db) + " dB, rms eta/xi (gust) " +
             fmt(r.rms_eta) + "/" + fmt(r.rms_xi) + " deg, (noise) " + fmt(r.noise_eta) + "/" + fmt(r.noise_xi) +
             " deg, gain margin [" + fmt(r.gm_lo) + ", " + fmt(r.gm_hi) + "], phase margin " + fmt(r.pm) + " deg, stable over " +
             fmt(100 * r.k_stable_fraction) + " % of k in [1000, 4000]; ";
  }
  const Row& lqr = rows[0];
  const Row& lqg = rows[1];
  const Row& ltr = rows[2];
  const Row& hin = rows[3];
  audit.unstated("S6.2/towed/comparison", lqg.peak_db - lqr.peak_db, "walters::control::lqg",
                 "k = 2742, sensors theta, q, q + nu, gust intensity " + fmt(choices::towed_gust_intensity) +
                     " (m/s)^2 s, LTR q = " + fmt(choices::ltr_q) + ", H-infinity at " + fmt(choices::hinf_backoff) +
                     " gamma_opt. Value: LQG minus LQR flexible peak (dB). " + table);
  audit.unstated("S6.2/towed/hinf-gamma", t_gamma, "walters::control::hinf_synthesis",
                 "optimal gamma of the towed generalised plant (w = [w_F sqrt(W); unit sensor noise], z = [Q^1/2 x; R^1/2 u], "
                 "Bryson Q, R of the LQR design)");
  {
    const double achieved = hinf_check(tp, tq, tr, choices::towed_gust_intensity, td[3]);
    audit.claim("S6.2/towed/hinf-norm-bound", achieved <= td[3].gamma * (1 + 1e-9), achieved, "walters::control::hinf_norm",
                "closed-loop ||T_zw||inf of the H-infinity design " + fmt(achieved, 5) + " <= its gamma " + fmt(td[3].gamma, 5) +
                    " (independent evaluation by the Bruinsma-Steinbuch norm)");
  }
  audit.claim("S6.2/towed/lqg-margin-loss", lqg.pm < lqr.pm, lqg.pm, "walters::control::loop_margins",
              "phase margin at the plant input: LQR " + fmt(lqr.pm) + " deg (>= 60 guaranteed), LQG " + fmt(lqg.pm) +
                  " deg: the observer removes the LQR guarantee (Doyle 1978)");
  audit.claim("S6.2/towed/ltr-phase-recovery", ltr.pm >= 0.9 * lqr.pm, ltr.pm / lqr.pm, "walters::control::lqg_ltr",
              "LTR (q ||BB^T|| = " + fmt(choices::ltr_q) + " ||E W E^T||) phase margin " + fmt(ltr.pm) + " deg against LQR " + fmt(lqr.pm) +
                  " deg: ratio " + fmt(ltr.pm / lqr.pm) + " (claim: at least 0.9)");
  const char* names[4] = {"lqr", "lqg", "ltr", "hinf"};
  for (int i = 0; i < 4; ++i)
    audit.claim(std::string("S6.2/towed/k-range-stable/") + names[i], rows[static_cast<std::size_t>(i)].k_stable_fraction == 1.0,
                rows[static_cast<std::size_t>(i)].k_worst_re, "walters::control::close_loop",
                td[static_cast<std::size_t>(i)].name + " designed at k = 2742, applied for k = 1000..4000 N m (31 values): stable in " +
                    fmt(100 * rows[static_cast<std::size_t>(i)].k_stable_fraction) + " %; largest closed-loop real part " +
                    fmt(rows[static_cast<std::size_t>(i)].k_worst_re, 4) + " 1/s; worst ||w/w_F||inf " +
                    fmt(rows[static_cast<std::size_t>(i)].k_worst_peak_db) + " dB");
  (void)hin;

  // LTR recovery curve.
  {
    std::vector<std::vector<double>> lr;
    const MatrixXd w = MatrixXd::Identity(1, 1) * choices::towed_gust_intensity;
    for (double qq : {0.0, 1e0, 1e2, 1e4, 1e6, 1e8, 1e10}) {
      try {
        const auto g = ctl::lqg_ltr(tp.A, tp.B, tp.Cs, tq, tr, tp.E, w, tp.V, ltr_parameter(tp, choices::towed_gust_intensity, qq));
        const auto m = margins(tp, Design{"", g.controller, false});
        lr.push_back({qq, m.worst_phase_margin_deg, m.worst_gain_lower, std::isinf(m.worst_gain_upper) ? 1e6 : m.worst_gain_upper});
      } catch (const ctl::control_error&) { // the filter CARE beyond working precision: no point
        lr.push_back({qq, not_a_number, not_a_number, not_a_number});
      }
    }
    audit.figure("robust_towed_ltr", "Section 6.2 (towed body): LQG/LTR phase and gain margins at the plant input against the relative LTR level q",
                 {"q_relative", "phase_margin_deg", "gain_lower", "gain_upper"}, lr,
                 "set logscale x\nset xlabel 'LTR parameter q (q = 0 plotted at the left edge)'\nset ylabel 'phase margin (deg)'\n"
                 "plot data u ($1 > 0 ? $1 : 1e-1):2 w lp t 'worst phase margin, LQG/LTR', " +
                     std::to_string(lqr.pm) + " w l dt 2 t 'LQR'");
  }
  {
    std::vector<std::vector<double>> t;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const Row& r = rows[i];
      t.push_back({static_cast<double>(i + 1), r.peak_db, r.hinf_db, r.rms_eta, r.rms_xi, r.noise_eta, r.noise_xi, r.gm_lo,
                   std::isinf(r.gm_hi) ? 1e6 : r.gm_hi, r.pm, r.k_stable_fraction, r.k_worst_peak_db});
    }
    audit.figure("robust_towed_comparison",
                 "Section 6.2 (towed body, k = 2742): designs 1 LQR, 2 LQG, 3 LTR, 4 H-infinity compared",
                 {"design", "flex_peak_dB", "hinf_w_wF_dB", "rms_eta_deg", "rms_xi_deg", "noise_rms_eta_deg", "noise_rms_xi_deg",
                  "gain_margin_lower", "gain_margin_upper", "phase_margin_deg", "k_stable_fraction", "k_worst_peak_dB"},
                 t,
                 "set xlabel 'design (1 LQR, 2 LQG, 3 LTR, 4 H-infinity)'\nset ylabel 'dB / deg'\nset xtics 1\nset style fill solid 0.5\n"
                 "set boxwidth 0.25\nplot data u ($1-0.15):2 w boxes t 'flexible peak |w/w_F| (dB)', '' u ($1+0.15):10 w boxes t 'phase margin (deg)'");
    audit.figure("robust_towed_gust_response", "Section 6.2 (towed body, k = 2742): gust response |w/w_F| of the four designs",
                 {"omega_rad_s", "open_loop_dB", "lqr_dB", "lqg_dB", "ltr_dB", "hinf_dB"}, fr_rows,
                 "set logscale x\nset xlabel 'frequency (rad/s)'\nset ylabel '|w/w_F| (dB)'\nset key bottom left\n"
                 "plot data u 1:2 w l dt 3 lc rgb 'gray' t 'open loop', '' u 1:3 w l lw 2 t 'LQR', '' u 1:4 w l t 'LQG', "
                 "'' u 1:5 w l t 'LQG/LTR', '' u 1:6 w l lw 2 t 'H-infinity'");
    audit.figure("robust_towed_k_sweep", "Section 6.2 (towed body): designs made at k = 2742 applied over k = 1000..4000 N m",
                 {"k_N_m", "lqr_max_re", "lqr_peak_dB", "lqg_max_re", "lqg_peak_dB", "ltr_max_re", "ltr_peak_dB", "hinf_max_re",
                  "hinf_peak_dB"},
                 k_sweep_rows,
                 "set xlabel 'spring stiffness k (N m)'\nset ylabel '||w/w_F||inf (dB)'\n"
                 "plot data u 1:3 w lp t 'LQR', '' u 1:5 w lp t 'LQG', '' u 1:7 w lp t 'LQG/LTR', '' u 1:9 w lp t 'H-infinity'");
  }

  // ================================================================================ maglev
  const auto setup = maglev_inputs::load();
  const auto maglev_plant = [&](double f_hz, bool surface) { return section_6_2::maglev_plant(setup.p, f_hz, surface); };
  const auto maglev_weights = [&](Eigen::Index m, MatrixXd& q, MatrixXd& r) { section_6_2::maglev_weights(setup.v, m, q, r); };
  const ctl::StateSpace wk = mg::iso2631_wk_filter();
  const MatrixXd cz = (MatrixXd(1, 6) << 1, 0, 0, 0, 0, 0).finished();
  const std::vector<double> f_grid = [] {
    std::vector<double> v;
    for (int i = 0; i <= 35; ++i) v.push_back(0.75 + 0.05 * i);
    return v;
  }();
  std::vector<std::vector<double>> m_table, f_rows(f_grid.size());
  for (std::size_t i = 0; i < f_grid.size(); ++i) f_rows[i] = {f_grid[i]};
  const VectorXd fhz = [] {
    VectorXd v(300);
    for (int i = 0; i < 300; ++i) v(i) = 0.05 * std::pow(10.0, 2.6 * i / 299.0);
    return v;
  }();
  std::vector<std::vector<double>> m_fr(static_cast<std::size_t>(fhz.size()));
  for (Eigen::Index i = 0; i < fhz.size(); ++i) m_fr[static_cast<std::size_t>(i)] = {fhz(i)};
  std::string m_text;
  double comfort[2][4]{}, comfort_track[2][4]{}, m_gamma[2]{};
  bool m_stable_all = true;
  int m_f_stable[2][4]{};
  for (int s = 0; s < 2; ++s) {
    const bool surface = s == 1;
    const Plant mp = maglev_plant(choices::f_design, surface);
    MatrixXd q, r;
    maglev_weights(mp.B.cols(), q, r);
    const std::vector<Design> md = designs(mp, q, r, choices::maglev_track_intensity, m_gamma[s]);
    // Evaluation plant with the track filter: states [x; z_T], input white n_t, z_T' = -a z_T + n_t.
    const auto with_track = [&](const Plant& p) {
      Plant t;
      const Eigen::Index n = p.A.rows();
      t.A = MatrixXd::Zero(n + 1, n + 1);
      t.A.topLeftCorner(n, n) = p.A;
      t.A.topRightCorner(n, 1) = p.E;
      t.A(n, n) = -choices::maglev_track_corner;
      t.B = MatrixXd::Zero(n + 1, p.B.cols());
      t.B.topRows(n) = p.B;
      t.E = MatrixXd::Zero(n + 1, 1);
      t.E(n, 0) = 1.0;
      t.Cs = MatrixXd::Zero(p.Cs.rows(), n + 1);
      t.Cs.leftCols(n) = p.Cs;
      t.V = p.V;
      return t;
    };
    for (std::size_t di = 0; di < md.size(); ++di) {
      const Design& d = md[di];
      // Controllers designed on the 6-state plant; for the augmented plant a full-state design
      // ignores z_T (not measurable).
      Design de = d;
      if (d.full_state) {
        MatrixXd g = MatrixXd::Zero(d.K.D.rows(), 7);
        g.leftCols(6) = -d.K.D;
        de.K = static_gain(g);
      }
      const Plant tp7 = with_track(mp);
      // Performance outputs: z and the vertical acceleration w' = A_2 x + B_2 u + G_2 z_T.
      MatrixXd c7 = MatrixXd::Zero(1, 7);
      c7(0, 0) = 1.0;
      const auto cl = closed(tp7, c7, de);
      // z / z_T frequency response: closed loop of the 6-state plant with z_T as input.
      const auto cl6 = closed(mp, cz, d);
      const auto gz = select(cl6, 0, 1, 0, 1);
      const double peak = 20 * std::log10(ctl::hinf_norm(gz.A, gz.B, gz.C, gz.D));
      const auto frz = ctl::frequency_response(gz.A, gz.B, gz.C, gz.D, two_pi * fhz);
      for (Eigen::Index i = 0; i < fhz.size(); ++i) m_fr[static_cast<std::size_t>(i)].push_back(ctl::magnitude_db(frz.values[i](0, 0)));
      // Acceleration: from the closed loop's state, a = [A_2, G_2] x7 + B_2 u, u the closed
      // loop's u outputs (rows 1.. of cl.C).
      const Eigen::Index m = mp.B.cols();
      MatrixXd arow = MatrixXd::Zero(1, cl.A.rows());
      arow.leftCols(6) = mp.A.row(1);
      arow(0, 6) = mp.E(1, 0);
      arow += mp.B.row(1) * cl.C.middleRows(1, m);
      MatrixXd adrow = mp.B.row(1) * cl.D.middleRows(1, m);
      const ctl::StateSpace acc{cl.A, cl.B, arow, adrow};
      // Series with W_k and RMS per input group (track, sensor noise).
      const Eigen::Index na = acc.A.rows(), nw = wk.A.rows();
      ctl::StateSpace aw;
      aw.A = MatrixXd::Zero(na + nw, na + nw);
      aw.A.topLeftCorner(na, na) = acc.A;
      aw.A.bottomLeftCorner(nw, na) = wk.B * acc.C;
      aw.A.bottomRightCorner(nw, nw) = wk.A;
      aw.B.resize(na + nw, acc.B.cols());
      aw.B << acc.B, wk.B * acc.D;
      aw.C.resize(1, na + nw);
      aw.C << wk.D * acc.C, wk.C;
      aw.D = wk.D * acc.D;
      const double ft = 0.3048;
      const double rms_track = std::sqrt(choices::maglev_track_intensity) * ctl::h2_norm(select(aw, 0, 1, 0, 1)) * ft;
      const double rms_noise = d.full_state ? 0.0 : ctl::h2_norm(select(aw, 1, 4, 0, 1)) * ft;
      const double aw_rms = std::sqrt(rms_track * rms_track + rms_noise * rms_noise);
      comfort[s][di] = aw_rms;
      comfort_track[s][di] = rms_track;
      const auto mgn = margins(mp, d);
      int fstab = 0;
      for (std::size_t fi = 0; fi < f_grid.size(); ++fi) {
        const auto c = closed(maglev_plant(f_grid[fi], surface), cz, d);
        const double re = max_real(c);
        double pk = not_a_number;
        if (re < 0) {
          ++fstab;
          const auto g = select(c, 0, 1, 0, 1);
          pk = 20 * std::log10(ctl::hinf_norm(g.A, g.B, g.C, g.D));
        }
        f_rows[fi].push_back(re);
        f_rows[fi].push_back(pk);
      }
      m_f_stable[s][di] = fstab;
      m_stable_all = m_stable_all && max_real(cl) < 0;
      m_table.push_back({static_cast<double>(s), static_cast<double>(di + 1), peak, aw_rms, rms_track, rms_noise,
                         mgn.worst_gain_lower, std::isinf(mgn.worst_gain_upper) ? 1e6 : mgn.worst_gain_upper,
                         mgn.worst_phase_margin_deg, static_cast<double>(fstab) / static_cast<double>(f_grid.size())});
      m_text += d.name + (surface ? " with alpha_B" : " without alpha_B") + ": ||z/z_T||inf " + fmt(peak) + " dB, W_k rms " +
                fmt(aw_rms) + " m/s^2 (track " + fmt(rms_track) + ", sensor noise " + fmt(rms_noise) + "), phase margin " +
                fmt(mgn.worst_phase_margin_deg) + " deg, stable over " + fmt(100.0 * fstab / static_cast<double>(f_grid.size())) +
                " % of f in [0.75, 2.5] Hz; ";
    }
  }
  audit.unstated("S6.2/maglev/comparison", comfort[1][0] / comfort[0][0], "walters::maglev::iso2631_wk_filter",
                 "f = 1.5 Hz, sensors z, theta, q, q + nu; track z_T first-order (corner 0.05 Hz) driven by white noise of "
                 "intensity " + fmt(choices::maglev_track_intensity) + " ft^2/s. Value: LQR W_k-weighted rms acceleration with "
                 "alpha_B / without. " + m_text);
  audit.claim("S6.2/maglev/closed-loop-stable", m_stable_all, std::nullopt, "walters::control::close_loop",
              "all eight maglev designs (LQR, LQG, LTR, H-infinity; with and without alpha_B) stable at f = 1.5 Hz, "
              "H-infinity gamma_opt " + fmt(m_gamma[0]) + " (no alpha_B), " + fmt(m_gamma[1]) + " (alpha_B)");
  for (int i = 0; i < 4; ++i)
    audit.claim(std::string("S6.2/maglev/alphaB-comfort/") + names[i], comfort_track[1][i] < comfort_track[0][i],
                comfort_track[1][i] / comfort_track[0][i], "walters::maglev::iso2631_wk_filter",
                "ISO 2631-1 W_k-weighted rms vertical acceleration driven by the track: with alpha_B " + fmt(comfort_track[1][i]) +
                    " m/s^2 against " + fmt(comfort_track[0][i]) + " m/s^2 without (ratio shown). Including the sensor noise "
                    "(the chosen densities): " + fmt(comfort[1][i]) + " against " + fmt(comfort[0][i]) + " m/s^2" +
                    (comfort[1][i] < comfort[0][i] ? "" : " - with alpha_B the output-feedback loop passes more sensor noise "
                                                          "to the passengers than it removes track motion"));
  for (int i = 0; i < 4; ++i)
    audit.claim(std::string("S6.2/maglev/f-range-stable/") + names[i], m_f_stable[1][i] == static_cast<int>(f_grid.size()),
                static_cast<double>(m_f_stable[1][i]) / static_cast<double>(f_grid.size()), "walters::control::close_loop",
                "design with alpha_B made at f = 1.5 Hz, applied for f = 0.75..2.5 Hz (36 values): stable fraction shown "
                "(without alpha_B: " + fmt(static_cast<double>(m_f_stable[0][i]) / static_cast<double>(f_grid.size())) + ")");
  audit.figure("robust_maglev_comparison",
               "Section 6.2 (maglev, f = 1.5 Hz): designs 1 LQR, 2 LQG, 3 LTR, 4 H-infinity without (0) and with (1) alpha_B",
               {"alpha_B", "design", "hinf_z_zT_dB", "wk_rms_m_s2", "wk_rms_track_m_s2", "wk_rms_noise_m_s2", "gain_margin_lower",
                "gain_margin_upper", "phase_margin_deg", "f_stable_fraction"},
               m_table,
               "set xlabel 'design (1 LQR, 2 LQG, 3 LTR, 4 H-infinity)'\nset ylabel 'W_k-weighted rms acceleration (m/s^2)'\n"
               "set xtics 1\nplot data u ($1 == 0 ? $2 : 1/0):4 w lp t 'without alpha_B', '' u ($1 == 1 ? $2 : 1/0):4 w lp t 'with alpha_B'");
  audit.figure("robust_maglev_track_response", "Section 6.2 (maglev, f = 1.5 Hz): closed-loop |z/z_T| of the eight designs",
               {"f_Hz", "lqr_dB", "lqg_dB", "ltr_dB", "hinf_dB", "lqr_aB_dB", "lqg_aB_dB", "ltr_aB_dB", "hinf_aB_dB"}, m_fr,
               "set logscale x\nset xlabel 'frequency (Hz)'\nset ylabel '|z/z_T| (dB)'\nset key bottom left\n"
               "plot data u 1:2 w l t 'LQR', '' u 1:3 w l t 'LQG', '' u 1:4 w l t 'LTR', '' u 1:5 w l t 'H-infinity', "
               "'' u 1:6 w l dt 2 t 'LQR, alpha_B', '' u 1:7 w l dt 2 t 'LQG, alpha_B', '' u 1:8 w l dt 2 t 'LTR, alpha_B', "
               "'' u 1:9 w l dt 2 t 'H-infinity, alpha_B'");
  audit.figure("robust_maglev_f_sweep", "Section 6.2 (maglev): designs made at f = 1.5 Hz applied over f = 0.75..2.5 Hz",
               {"f_Hz", "lqr_max_re", "lqr_dB", "lqg_max_re", "lqg_dB", "ltr_max_re", "ltr_dB", "hinf_max_re", "hinf_dB",
                "lqr_aB_max_re", "lqr_aB_dB", "lqg_aB_max_re", "lqg_aB_dB", "ltr_aB_max_re", "ltr_aB_dB", "hinf_aB_max_re",
                "hinf_aB_dB"},
               f_rows,
               "set xlabel 'bending frequency f (Hz)'\nset ylabel '||z/z_T||inf (dB)'\n"
               "plot data u 1:11 w lp t 'LQR, alpha_B', '' u 1:13 w lp t 'LQG, alpha_B', '' u 1:15 w lp t 'LTR, alpha_B', "
               "'' u 1:17 w lp t 'H-infinity, alpha_B'");
  {
    std::vector<std::vector<double>> w;
    for (Eigen::Index i = 0; i < fhz.size(); ++i) w.push_back({fhz(i), std::abs(mg::iso2631_wk(fhz(i)))});
    audit.figure("robust_iso2631_wk", "ISO 2631-1 frequency weighting W_k (Annex A), used for the maglev ride comfort",
                 {"f_Hz", "Wk"}, w,
                 "set logscale xy\nset xlabel 'frequency (Hz)'\nset ylabel '|W_k|'\nplot data u 1:2 w l lw 2 t 'W_k'");
  }
  return audit.finish();
}
