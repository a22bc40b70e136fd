// Robust stability of the Section 6.2 designs, exactly: for each design (LQR, LQG, LQG/LTR,
// H-infinity and the robust design made here) the connected interval of the uncertain parameter
// around the design point on which the closed loop is stable, from the real roots of two
// pencils (walters::control::affine_stability_interval), confirmed by dense sampling of the
// true plant family. Towed body: spring stiffness k, which enters A affinely (Eq. 3.75, the
// delta column of rows w, q, nu). Maglev: the bending stiffness omega_B^2 = (2 pi f)^2 (the
// spring moment of Eq. 3.91), reported as f.
//
// The robust design pulls the parameter out as an uncertainty channel and synthesises an
// H-infinity controller whose uncertainty loop has gain below 1 (small-gain theorem) over
// k in [1000, 4000] N m and f in [0.75, 2.5] Hz (robust_designs.hpp). Its nominal performance is
// compared with the four other designs in the figures robust_towed_five_designs and
// robust_maglev_five_designs.
//
// These rows are the project's findings (the thesis proposes robust designs in Section 6.2 and
// states no range result); ledger validation/ledger/robust_intervals.tsv; the method is derived
// in derivations/robust_control.md.

#include "audit.hpp"
#include "maglev_inputs.hpp"
#include "robust_designs.hpp"
#include "towed_inputs.hpp"

#include "walters/control/frequency_response.hpp"
#include "walters/control/parametric_stability.hpp"
#include "walters/maglev/ride_comfort.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace {
using namespace robust_designs;

std::string fmt(double v, int digits = 4) {
  if (std::isinf(v)) return v > 0 ? "+inf" : "-inf";
  return walters::audit::format_number(v, digits);
}

// The frequency at which an interval's end crosses the imaginary axis; an unbounded end has none.
std::string axis_frequency(double w) { return std::isfinite(w) ? fmt(w) + " rad/s" : std::string("none (unbounded end)"); }

// The closed-loop state matrix of one design as a function of the parameter.
using LoopMatrix = std::function<MatrixXd(double)>;

// A_cl(p) = a0 + p a1 from the loop at two parameter values, and the relative departure from
// that line at a third (rounding only, when the parameter enters affinely).
struct AffineLoop {
  MatrixXd a0, a1;
  double nonaffinity = 0.0;
};

AffineLoop affine_loop(const LoopMatrix& loop, double pa, double pb, double pc) {
  const MatrixXd ma = loop(pa), mb = loop(pb), mc = loop(pc);
  AffineLoop f;
  f.a1 = (mb - ma) / (pb - pa);
  f.a0 = ma - pa * f.a1;
  f.nonaffinity = (mc - (f.a0 + pc * f.a1)).norm() / mc.norm();
  return f;
}

double abscissa(const MatrixXd& a) { return walters::linalg::eigenvalues(a).real().maxCoeff(); }

// An end of the stable interval on the true plant family: bisection on stability between points
// just inside and just outside the pencil's end, to rounding. For a family affine in the
// parameter the pencil's end is exact and the bisection moves it by rounding only; for one
// affine only approximately the pencil locates the end and the bisection finds it.
struct PolishedEnd {
  double value = not_a_number;
  double shift = 0.0; // relative move from the pencil's end
  bool bracketed = true;
};

PolishedEnd polish(const LoopMatrix& loop, double end, double p0) {
  PolishedEnd r;
  r.value = end;
  if (!std::isfinite(end) || end <= 0.0) return r; // unbounded, or beyond the physical edge p > 0
  const auto stable = [&](double p) { return abscissa(loop(p)) < 0.0; };
  const double dir = end > p0 ? 1.0 : -1.0, scale = std::abs(end);
  double in = end, out = end;
  r.bracketed = false;
  for (double rel = 1e-10; rel <= 0.5 && !r.bracketed; rel *= 2.0) {
    in = end - dir * rel * scale, out = end + dir * rel * scale;
    r.bracketed = stable(in) && !stable(out);
  }
  if (!r.bracketed) return r;
  while (std::abs(out - in) > 8.0 * std::numeric_limits<double>::epsilon() * scale) {
    const double mid = 0.5 * (in + out);
    if (mid == in || mid == out) break;
    (stable(mid) ? in : out) = mid;
  }
  r.value = 0.5 * (in + out);
  r.shift = (r.value - end) / scale;
  return r;
}

// Dense sampling of the true family on [lo, hi] (n points): the sampled stable run that contains
// the design point must end where the interval (lower, upper) ends, within one sample spacing.
struct Sampling {
  int samples = 0;
  double run_lower = not_a_number, run_upper = not_a_number, spacing = not_a_number;
  bool agrees = false;
};

Sampling sample(const LoopMatrix& loop, double lower, double upper, double p0, double lo, double hi, int n) {
  Sampling s;
  s.samples = n;
  s.spacing = (hi - lo) / (n - 1);
  std::vector<double> p(static_cast<std::size_t>(n));
  std::vector<char> stable(p.size());
  for (int i = 0; i < n; ++i) {
    p[static_cast<std::size_t>(i)] = lo + s.spacing * i;
    stable[static_cast<std::size_t>(i)] = abscissa(loop(p[static_cast<std::size_t>(i)])) < 0.0;
  }
  const auto near = static_cast<std::size_t>(std::lround((p0 - lo) / s.spacing));
  if (!stable[near]) return s;
  std::size_t a = near, b = near;
  while (a > 0 && stable[a - 1]) --a;
  while (b + 1 < p.size() && stable[b + 1]) ++b;
  s.run_lower = p[a], s.run_upper = p[b];
  // The run reaches the sampled range's edge exactly when the end lies beyond it.
  const bool lower_ok = a == 0 ? lower <= p[0] : lower >= p[a - 1] && lower <= p[a];
  const bool upper_ok = b + 1 == p.size() ? upper >= p.back() : upper >= p[b] && upper <= p[b + 1];
  s.agrees = lower_ok && upper_ok;
  return s;
}

// Fraction of [lo, hi] covered by the interval (lower, upper).
double coverage(double lower, double upper, double lo, double hi) {
  return std::max(0.0, std::min(upper, hi) - std::max(lower, lo)) / (hi - lo);
}

struct Nominal {
  double peak_db, hinf_db, gm_lo, gm_hi, pm, rms_u1, rms_u2, comfort;
};

double band_peak_db(const ctl::StateSpace& s, double lo, double hi) {
  const VectorXd om = ctl::logspace_omega(lo, hi, 400);
  const auto fr = ctl::frequency_response(s.A, s.B, s.C, s.D, om);
  double best = -1e300;
  for (Eigen::Index i = 0; i < om.size(); ++i) best = std::max(best, ctl::magnitude_db(fr.values[i](0, 0)));
  return best;
}

// Nominal performance of a design on plant p: peak of the performance output per unit
// disturbance in [band_lo, band_hi] and overall, margins at the plant input, RMS of the first
// two controls per unit-intensity disturbance (times sqrt(W)).
Nominal nominal(const Plant& p, const MatrixXd& cz, const Design& d, double band_lo, double band_hi, double w_intensity) {
  const auto cl = closed(p, cz, d);
  const auto gw = select(cl, 0, 1, 0, 1);
  Nominal r{};
  r.peak_db = band_peak_db(gw, band_lo, band_hi);
  r.hinf_db = 20 * std::log10(ctl::hinf_norm(gw.A, gw.B, gw.C, gw.D));
  const double sw = std::sqrt(w_intensity);
  r.rms_u1 = sw * ctl::h2_norm(select(cl, 0, 1, 1, 1)) * deg;
  r.rms_u2 = sw * ctl::h2_norm(select(cl, 0, 1, 2, 1)) * deg;
  const auto mgn = margins(p, d);
  r.gm_lo = mgn.worst_gain_lower;
  r.gm_hi = mgn.worst_gain_upper;
  r.pm = mgn.worst_phase_margin_deg;
  r.comfort = not_a_number;
  return r;
}

// The maglev passenger's ISO 2631-1 W_k-weighted RMS vertical acceleration (m/s^2) from the
// track (first-order filtered white z_T') and the sensor noise, as robust_control.cpp computes it.
double maglev_comfort(const Plant& mp, const Design& d) {
  const Eigen::Index n = mp.A.rows(), m = mp.B.cols();
  Plant t;
  t.A = MatrixXd::Zero(n + 1, n + 1);
  t.A.topLeftCorner(n, n) = mp.A;
  t.A.topRightCorner(n, 1) = mp.E;
  t.A(n, n) = -choices::maglev_track_corner;
  t.B = MatrixXd::Zero(n + 1, m);
  t.B.topRows(n) = mp.B;
  t.E = MatrixXd::Zero(n + 1, 1);
  t.E(n, 0) = 1.0;
  t.Cs = MatrixXd::Zero(mp.Cs.rows(), n + 1);
  t.Cs.leftCols(n) = mp.Cs;
  t.V = mp.V;
  Design de = d;
  if (d.full_state) {
    MatrixXd g = MatrixXd::Zero(d.K.D.rows(), n + 1);
    g.leftCols(n) = -d.K.D;
    de.K = static_gain(g);
  }
  MatrixXd c7 = MatrixXd::Zero(1, n + 1);
  c7(0, 0) = 1.0;
  const auto cl = closed(t, c7, de);
  MatrixXd arow = MatrixXd::Zero(1, cl.A.rows());
  arow.leftCols(n) = mp.A.row(1);
  arow(0, n) = mp.E(1, 0);
  arow += mp.B.row(1) * cl.C.middleRows(1, m);
  const MatrixXd adrow = mp.B.row(1) * cl.D.middleRows(1, m);
  const ctl::StateSpace wk = walters::maglev::iso2631_wk_filter();
  const Eigen::Index na = cl.A.rows(), nw = wk.A.rows();
  ctl::StateSpace aw;
  aw.A = MatrixXd::Zero(na + nw, na + nw);
  aw.A.topLeftCorner(na, na) = cl.A;
  aw.A.bottomLeftCorner(nw, na) = wk.B * arow;
  aw.A.bottomRightCorner(nw, nw) = wk.A;
  aw.B.resize(na + nw, cl.B.cols());
  aw.B << cl.B, wk.B * adrow;
  aw.C.resize(1, na + nw);
  aw.C << wk.D * arow, wk.C;
  aw.D = wk.D * adrow;
  const double ft = 0.3048;
  const double track = std::sqrt(choices::maglev_track_intensity) * ctl::h2_norm(select(aw, 0, 1, 0, 1)) * ft;
  const double noise = d.full_state ? 0.0 : ctl::h2_norm(select(aw, 1, mp.Cs.rows(), 0, 1)) * ft;
  return std::hypot(track, noise);
}

// One vehicle's study: the designs at the design point, the robust design over [range_lo,
// range_hi], every exact interval checked by sampling, the findings and the comparison figure.
struct Vehicle {
  std::string key;          // "towed" / "maglev"
  std::string parameter;    // "k" / "f"
  std::string unit;         // "N m" / "Hz"
  std::string affine_name;  // the parameter A depends on affinely, with its unit
  std::function<Plant(double)> plant;         // the family affine in the parameter a (exact intervals, robust design)
  std::function<Plant(double)> sampled_plant; // the model at the physical parameter (sampling, nominal performance)
  std::function<double(double)> to_affine, from_affine; // physical <-> affine parameter
  double design_point, range_lo, range_hi, sample_lo, sample_hi;
  int samples;
  MatrixXd q, r, cz;
  double w_intensity, band_lo, band_hi;
  double end_tolerance; // allowed relative move of an end by the bisection (rounding, or the non-affinity)
  bool comfort;
};

struct Outcome {
  std::string name;
  ctl::StabilityInterval affine; // in the affine parameter
  PolishedEnd lower_end, upper_end;
  double lower, upper;           // in the physical parameter (polished)
  Nominal nominal;
  Sampling sampling;
  double nonaffinity;
};

std::vector<Outcome> study(const Vehicle& v, RobustDesign& rd) {
  const double a0 = v.to_affine(v.design_point);
  const Plant nominal_plant = v.sampled_plant(v.design_point);
  double gamma_opt = 0.0;
  std::vector<Design> ds = designs(nominal_plant, v.q, v.r, v.w_intensity, gamma_opt);
  // The robust design, on the plant at the centre of the range of the affine parameter.
  const double a_lo = v.to_affine(v.range_lo), a_hi = v.to_affine(v.range_hi), a_c = 0.5 * (a_lo + a_hi);
  const MatrixXd a1 = (v.plant(a_hi).A - v.plant(a_lo).A) / (a_hi - a_lo);
  rd = robust_design(v.plant(a_c), a1, a_lo, a_hi, v.q, v.r, v.w_intensity, robust_choices::robust_target);
  ds.push_back(rd.design);

  std::vector<Outcome> out;
  const double pa = a_lo, pb = a_hi;
  for (const Design& d : ds) {
    const LoopMatrix loop_affine = [&](double a) { return closed(v.plant(a), v.cz, d).A; };
    const LoopMatrix loop_sampled = [&](double x) { return closed(v.sampled_plant(x), v.cz, d).A; };
    const AffineLoop f = affine_loop(loop_affine, pa, pb, a0);
    Outcome o;
    o.name = d.name;
    o.affine = ctl::affine_stability_interval(f.a0, f.a1, a0);
    o.nonaffinity = f.nonaffinity;
    const auto back = [&](double a) { return std::isinf(a) ? a : v.from_affine(a); };
    o.lower = back(o.affine.lower);
    o.upper = back(o.affine.upper);
    // Cross-checks on the model itself: bisection next to each end inside the sampled window, and
    // dense sampling.
    const auto check_end = [&](double end) {
      return end >= v.sample_lo && end <= v.sample_hi ? polish(loop_sampled, end, v.design_point) : PolishedEnd{end, 0.0, true};
    };
    o.lower_end = check_end(o.lower);
    o.upper_end = check_end(o.upper);
    o.sampling = sample(loop_sampled, o.lower, o.upper, v.design_point, v.sample_lo, v.sample_hi, v.samples);
    o.nominal = nominal(nominal_plant, v.cz, d, v.band_lo, v.band_hi, v.w_intensity);
    if (v.comfort) o.nominal.comfort = maglev_comfort(nominal_plant, d);
    out.push_back(o);
  }
  return out;
}

// The findings of one vehicle and its comparison figure.
void report(walters::audit::Session& audit, const Vehicle& v, const std::vector<Outcome>& out, const RobustDesign& rd) {
  const std::string range = "[" + fmt(v.range_lo) + ", " + fmt(v.range_hi) + "] " + v.unit;
  std::vector<std::vector<double>> table;
  for (std::size_t i = 0; i < out.size(); ++i) {
    const Outcome& o = out[i];
    std::string name = o.name;
    std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    std::string ends = "(" + fmt(o.lower) + ", " + fmt(o.upper) + ") " + v.unit;
    if (std::isinf(o.upper))
      ends += " (no crossing up to " + v.affine_name + " = " + fmt(o.affine.resolved_upper, 3) + ", the resolved range)";
    const double shift = std::max(std::abs(o.lower_end.shift), std::abs(o.upper_end.shift));
    const bool holds = o.sampling.agrees && o.lower_end.bracketed && o.upper_end.bracketed && shift <= v.end_tolerance;
    audit.finding("S6.2/" + v.key + "/" + v.parameter + "-interval/" + name, holds, o.lower,
                  "walters::control::affine_stability_interval",
                  o.name + " made at " + v.parameter + " = " + fmt(v.design_point) + " " + v.unit + ": stable interval " + ends +
                      ", an eigenvalue on the axis at the ends at " + axis_frequency(o.affine.lower_frequency) + " and " +
                      axis_frequency(o.affine.upper_frequency) + " (0 rad/s: through s = 0). Closed-loop matrix affine in " +
                      v.affine_name + " to " + fmt(o.nonaffinity, 2) + " (relative, at the design point); pencil ends in " +
                      v.affine_name + " (" + fmt(o.affine.lower, 7) + ", " + fmt(o.affine.upper, 7) +
                      "), moved by the bisection on the plant family by at most " + fmt(shift, 2) + " (relative; allowed " +
                      fmt(v.end_tolerance, 1) + "). Dense sampling (" + std::to_string(o.sampling.samples) + " values of " +
                      v.parameter + " in [" + fmt(v.sample_lo) + ", " + fmt(v.sample_hi) + "], spacing " + fmt(o.sampling.spacing, 3) +
                      "): stable run [" + fmt(o.sampling.run_lower) + ", " + fmt(o.sampling.run_upper) + "]. Value: the lower end.",
                  "the closed-loop eigenvalues cross the imaginary axis only at real roots of det(A0 + pA1) and of its "
                  "bialternate sum; the ends must be where dense sampling of the plant family sees stability change (within "
                  "one sample spacing), and bisection on the family must bracket them next to the pencil's roots");
    const double cov = coverage(o.lower, o.upper, v.range_lo, v.range_hi);
    audit.finding("S6.2/" + v.key + "/" + v.parameter + "-range-proven/" + name, cov == 1.0, cov,
                  "walters::control::affine_stability_interval",
                  o.name + ": the exact interval " + ends + " covers " + fmt(100.0 * cov, 3) + " % of " + range + " (value: fraction)",
                  "whether the design is proven stable over the whole range of " + v.parameter + " (" + range +
                      "), from its exact interval, not from samples");
    table.push_back({static_cast<double>(i + 1), o.nominal.peak_db, o.nominal.hinf_db, o.nominal.gm_lo,
                     std::isinf(o.nominal.gm_hi) ? 1e6 : o.nominal.gm_hi, o.nominal.pm, o.nominal.rms_u1, o.nominal.rms_u2,
                     o.nominal.comfort, std::isinf(o.lower) ? -1e300 : o.lower, std::isinf(o.upper) ? 1e300 : o.upper, cov});
  }
  audit.finding("S6.2/" + v.key + "/robust/small-gain", rd.delta_norm < 1.0, rd.delta_norm, "walters::control::hinf_norm",
                "robust design: ||T_zD_wD||inf = " + fmt(rd.delta_norm) + " (Bruinsma-Steinbuch) for the uncertainty channel " +
                    v.affine_name + " = " + fmt(rd.p_centre) + " + " + fmt(rd.p_half_width) + " Delta; performance weight beta = " +
                    fmt(rd.beta, 3) + " (largest on the bisection with the norm <= " + fmt(robust_choices::robust_target, 3) +
                    "), H-infinity gamma " + fmt(rd.design.gamma) + ", " + std::to_string(rd.syntheses) +
                    " syntheses. Guaranteed for |Delta| < 1/norm: " + v.affine_name + " in (" +
                    fmt(rd.p_centre - rd.p_half_width / rd.delta_norm) + ", " + fmt(rd.p_centre + rd.p_half_width / rd.delta_norm) + ")",
                "small-gain theorem: an uncertainty loop of gain below 1 cannot be destabilised by any |Delta| <= 1, so the "
                "design is guaranteed stable over " + range + " before the exact interval is computed");
  audit.figure("robust_" + v.key + "_five_designs",
               "Section 6.2 (" + v.key + ", " + v.parameter + " = " + fmt(v.design_point) + " " + v.unit +
                   "): designs 1 LQR, 2 LQG, 3 LTR, 4 H-infinity, 5 robust; nominal performance and exact stable interval of " +
                   v.parameter + " (" + v.unit + "; +-1e300 = unbounded)",
               {"design", "flex_peak_dB", "hinf_dB", "gain_margin_lower", "gain_margin_upper", "phase_margin_deg",
                "rms_u1_deg", "rms_u2_deg", "wk_rms_m_s2", "stable_lower", "stable_upper", "range_covered"},
               table,
               "set xlabel 'design (1 LQR, 2 LQG, 3 LTR, 4 H-infinity, 5 robust)'\nset ylabel 'dB / deg'\nset xtics 1\n"
               "set style fill solid 0.5\nset boxwidth 0.25\nplot data u ($1-0.15):2 w boxes t 'flexible peak (dB)', "
               "'' u ($1+0.15):6 w boxes t 'phase margin (deg)'");
}

} // namespace

int main(int argc, char** argv) {
  walters::audit::Session audit("robust_intervals", argc, argv);

  // Towed body: k enters A affinely.
  const auto in = towed_inputs::read();
  const auto aero = tw::stability_derivatives(in.geometry, in.flight, towed_inputs::dCm_dxi());
  const tw::SteadyFlight sf{in.flight.u0, in.flight.L_v, aero.D_v};
  Vehicle towed;
  towed.key = "towed", towed.parameter = "k", towed.unit = "N m", towed.affine_name = "k (N m)";
  towed.plant = [&](double k) { return towed_plant(in.body, sf, aero.d, k); };
  towed.sampled_plant = towed.plant;
  towed.to_affine = [](double k) { return k; };
  towed.from_affine = [](double k) { return k; };
  towed.design_point = choices::k_design;
  towed.range_lo = robust_choices::k_range[0], towed.range_hi = robust_choices::k_range[1];
  towed.sample_lo = 10.0, towed.sample_hi = 30000.0, towed.samples = 6000;
  towed_weights(towed.q, towed.r);
  towed.cz = (MatrixXd(1, 6) << 0, 1, 0, 0, 0, 0).finished(); // w per unit w_F
  towed.w_intensity = choices::towed_gust_intensity;
  {
    const auto fm = tw::flexible_mode(towed.plant(choices::k_design).A, towed.plant(choices::k_design).E, tw::nominal_bryson_maxima());
    towed.band_lo = fm.frequency / 2, towed.band_hi = 2 * fm.frequency;
  }
  towed.comfort = false;
  towed.end_tolerance = 1e-5; // A is affine in k: rounding only (2.5e-6 in the high-gain LTR loop)
  RobustDesign towed_rd;
  const auto towed_out = study(towed, towed_rd);
  report(audit, towed, towed_out, towed_rd);

  // Maglev (with alpha_B): the spring moment omega_B^2 B/4 delta, parameter omega_B^2.
  const auto setup = maglev_inputs::load();
  Vehicle maglev;
  maglev.key = "maglev", maglev.parameter = "f", maglev.unit = "Hz", maglev.affine_name = "omega_B^2 (rad^2/s^2)";
  // The linearisation at the design trim with the spring stiffness varied (affine in omega_B^2);
  // sampled against the re-trimmed linearisation at each f.
  const Plant maglev_design = maglev_plant(setup.p, choices::f_design, true);
  const MatrixXd maglev_a1 = maglev_stiffness_derivative(setup.p, choices::f_design, true);
  const double w2_design = std::pow(two_pi * choices::f_design, 2);
  maglev.plant = [&](double w2) {
    Plant p = maglev_design;
    p.A += (w2 - w2_design) * maglev_a1;
    return p;
  };
  maglev.sampled_plant = [&](double f) { return maglev_plant(setup.p, f, true); };
  maglev.to_affine = [](double f) { return std::pow(two_pi * f, 2); };
  maglev.from_affine = [](double w2) { return w2 > 0.0 ? std::sqrt(w2) / two_pi : 0.0; };
  maglev.design_point = choices::f_design;
  maglev.range_lo = robust_choices::f_range[0], maglev.range_hi = robust_choices::f_range[1];
  maglev.sample_lo = 0.05, maglev.sample_hi = 10.0, maglev.samples = 2000;
  maglev_weights(setup.v, 3, maglev.q, maglev.r);
  maglev.cz = (MatrixXd(1, 6) << 1, 0, 0, 0, 0, 0).finished(); // z per unit z_T
  maglev.w_intensity = choices::maglev_track_intensity;
  maglev.band_lo = two_pi * choices::f_design / 2, maglev.band_hi = two_pi * choices::f_design * 2;
  maglev.comfort = true;
  maglev.end_tolerance = 1e-3; // the re-trimmed model departs from the fixed-trim family by about 1e-4
  RobustDesign maglev_rd;
  const auto maglev_out = study(maglev, maglev_rd);
  report(audit, maglev, maglev_out, maglev_rd);
  return audit.finish();
}
