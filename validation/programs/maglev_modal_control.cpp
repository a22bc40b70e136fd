// Section 3.3.2, Chapter 4 and Section 5.1.3: the Magneplane maglev vehicle with a flexible
// longitudinal mode, its LQR modal control and the Bode and step-response comparisons.
//
// Inputs: validation/cases/maglev.toml. The thesis does not print the vehicle
// parameters (they come from its ref. [4]); every value there carries its source, and the
// conclusions are swept over the most uncertain ones below. Printed items:
// validation/ledger/maglev_modal_control.tsv. Errata: docs/errata.md (E-MAGLEV-*).

#include "audit.hpp"
#include "maglev_case.hpp"
#include "maglev_inputs.hpp"
#include "tsv.hpp"

#include "walters/control/bryson.hpp"
#include "walters/control/frequency_response.hpp"
#include "walters/control/lqr.hpp"
#include "walters/control/stabilisability.hpp"
#include "walters/maglev/flexible_mode.hpp"
#include "walters/maglev/maglev_state_space.hpp"

#include <boost/numeric/odeint.hpp>

#include <algorithm>
#include <cmath>
#include <complex>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

namespace {
namespace mg = walters::maglev;
namespace ctl = walters::control;
using Eigen::MatrixXd;
using Eigen::VectorXd;
constexpr double two_pi = 2.0 * std::numbers::pi;
const std::string unstated_title = " (unstated inputs: parameters chosen by this project)";

// Parameters and Bryson maxima of validation/cases/maglev.toml (shared with robust_control).
using maglev_inputs::Setup;
using maglev_inputs::load;

/// Bryson maxima (scaled by the sweep factors).
struct Maxima {
  double z, w, theta, q, delta, nu, alpha, rho;
};

struct Design {
  mg::LongitudinalModel lin;
  MatrixXd gain;  // u = -gain (x - trim)
  MatrixXd a_cl;  // A - B gain
  VectorXd trim;
  bool flexible = false;
};

/// f_hz <= 0: rigid 6-DOF model. `surface`: alpha_B available. `flex_cost`: delta, nu in Q.
Design design(mg::MaglevParameters p, const Maxima& mx, double f_hz, bool surface, bool flex_cost) {
  const bool flexible = f_hz > 0;
  if (flexible) p.bending_frequency = two_pi * f_hz;
  Design d;
  d.flexible = flexible;
  const auto model = flexible ? mg::MaglevModel::flexible : mg::MaglevModel::rigid;
  d.lin = mg::linearise_longitudinal(p, model, surface);
  d.trim = mg::longitudinal_trim(p, model);
  const Eigen::Index n = d.lin.A.rows(), m = d.lin.B.cols();
  const Eigen::Index outputs = (flexible && flex_cost) ? 6 : 4;
  MatrixXd c = MatrixXd::Identity(n, n).topRows(outputs);
  VectorXd ymax(outputs);
  if (outputs == 6)
    ymax << mx.z, mx.w, mx.theta, mx.q, mx.delta, mx.nu;
  else
    ymax << mx.z, mx.w, mx.theta, mx.q;
  const auto w = ctl::bryson_weights(c, ymax, VectorXd::Constant(m, mx.alpha), mx.rho);
  const auto r = ctl::lqr(d.lin.A, d.lin.B, w.Q, w.R);
  d.gain = r.G;
  d.a_cl = d.lin.A - d.lin.B * r.G;
  return d;
}

/// |z / z_T| in dB of the closed loop at the frequencies f (Hz).
VectorXd bode_z(const Design& d, const VectorXd& f_hz) {
  const Eigen::Index n = d.a_cl.rows();
  MatrixXd c = MatrixXd::Zero(1, n);
  c(0, 0) = 1.0;
  const auto fr = ctl::frequency_response(d.a_cl, d.lin.G.col(0), c, MatrixXd::Zero(1, 1), two_pi * f_hz);
  return fr.magnitude_db(0, 0);
}

/// Closed-loop poles (upper half plane) with damping ratio below `zeta_max`.
std::vector<std::complex<double>> light_poles(const Design& d, double zeta_max) {
  std::vector<std::complex<double>> out;
  const Eigen::VectorXcd ev = d.a_cl.eigenvalues();
  for (const auto& l : ev)
    if (l.imag() > 1e-9 && -l.real() / std::abs(l) < zeta_max) out.push_back(l);
  return out;
}

/// The least-damped closed-loop pole (upper half plane).
std::complex<double> least_damped(const Design& d) {
  const Eigen::VectorXcd ev = d.a_cl.eigenvalues();
  std::complex<double> best(-1e300, 0);
  double zbest = 2;
  for (const auto& l : ev)
    if (l.imag() > 1e-9 && -l.real() / std::abs(l) < zbest) {
      zbest = -l.real() / std::abs(l);
      best = l;
    }
  return best;
}

double max_real(const MatrixXd& a) { return a.eigenvalues().real().maxCoeff(); }

double at_freq(const VectorXd& f, const VectorXd& db, double f0) {
  Eigen::Index best = 0;
  for (Eigen::Index i = 0; i < f.size(); ++i)
    if (std::abs(std::log(f(i) / f0)) < std::abs(std::log(f(best) / f0))) best = i;
  return db(best);
}

/// Non-linear closed-loop step response: the linear LQR gain on the non-linear equations
/// (as the thesis's ode23a.m did), track step of `step_ft` under every coil. Returns rows
/// [t, z, theta, delta] with z, theta relative to the unperturbed trim.
std::vector<std::array<double, 4>> nonlinear_step(mg::MaglevParameters p, const Design& d,
                                                  double f_hz, double step_ft, double t_end,
                                                  double dt_out) {
  const auto model = d.flexible ? mg::MaglevModel::flexible : mg::MaglevModel::rigid;
  if (d.flexible) p.bending_frequency = two_pi * f_hz;
  const Eigen::Index n = d.trim.size();
  using state_t = std::vector<double>;
  state_t x(d.trim.data(), d.trim.data() + n);
  const Eigen::Vector2d dist(step_ft, 0.0);
  auto rhs = [&](const state_t& xs, state_t& dx, double) {
    const VectorXd xv = Eigen::Map<const VectorXd>(xs.data(), n);
    const VectorXd u = -d.gain * (xv - d.trim);
    const VectorXd r = mg::longitudinal_rates(p, model, xv, u, dist);
    dx.assign(r.data(), r.data() + n);
  };
  std::vector<std::array<double, 4>> out;
  auto obs = [&](const state_t& xs, double t) {
    out.push_back({t, xs[0] - d.trim(0), xs[2] - d.trim(2), d.flexible ? xs[4] - d.trim(4) : 0.0});
  };
  namespace ode = boost::numeric::odeint;
  auto stepper = ode::make_dense_output(1e-10, 1e-8, ode::runge_kutta_dopri5<state_t>());
  ode::integrate_const(stepper, rhs, x, 0.0, t_end, dt_out, obs);
  return out;
}

std::string fmt(double x, int prec = 4) { return walters::audit::format_number(x, prec); }

} // namespace

int main(int argc, char** argv) {
  walters::audit::Session audit("maglev_modal_control", argc, argv);
  const Setup setup = load();
  const auto& p = setup.p;
  const Maxima mx{setup.v.at("max_z"),     setup.v.at("max_w"),  setup.v.at("max_theta"),
                  setup.v.at("max_q"),     setup.v.at("max_delta"), setup.v.at("max_nu"),
                  setup.v.at("max_alpha"), setup.v.at("bryson_rho")};

  // ---------------------------------------------------------------- Eq. (3.91) coefficients
  {
    const std::string f = "walters::maglev::solve_pitch_bending";
    const double b = p.pitch_inertia, ba = b / 2.0;
    auto coef = [&](double body, double aft, double q0, double sigma) {
      return mg::solve_pitch_bending(b, ba, body, aft, q0, sigma).delta_ddot;
    };
    const std::string how = "(3.89) and (3.90) as printed (aft body at theta + delta), solved as a 2x2 system with unit ";
    audit.compare("Eq3.91/coef-q0dot", coef(0, 0, 1, 1.0), f, how + "q0-dot");
    audit.explain("Eq3.91/coef-q0dot", "E-MAGLEV-390-SIGN", "(3.90) with theta'' - delta'' (aft pitch theta - delta of the rear-coil gaps)", coef(0, 0, 1, -1.0));
    audit.compare("Eq3.91/coef-body", b * coef(1, 0, 0, 1.0), f, how + "(M_A + M_M)/B");
    audit.explain("Eq3.91/coef-body", "E-MAGLEV-390-SIGN", "(3.90) with theta'' - delta''", b * coef(1, 0, 0, -1.0));
    audit.compare("Eq3.91/coef-aft", -b * coef(0, 1, 0, 1.0), f, how + "M_aft/B; minus the coefficient");
    audit.explain("Eq3.91/coef-aft", "E-MAGLEV-390-SIGN", "(3.90) with theta'' - delta''", -b * coef(0, 1, 0, -1.0));
    audit.tried("Eq3.91/coef-aft", "(3.90) as printed with B_A = B (not B/2)", -b * mg::solve_pitch_bending(b, b, 0, 1, 0, 1.0).delta_ddot);

    // Spring constant: the k that gives a free bending frequency omega_B in the printed (3.91).
    const double k = 1.0;
    const double lam = -mg::separate_printed(b, 0.0, k).delta_ddot; // delta'' = -lam delta
    audit.compare("Eq3.91/spring-denominator", b * lam / k, "walters::maglev::separate_printed",
                  "k with omega_B^2 = (4/B) k from the printed (3.91): B omega_B^2 / k");
    audit.claim("Eq3.90/spring-restoring-as-printed", mg::solve_pitch_bending(b, ba, 0, k, 0, 1.0).delta_ddot < 0,
                mg::solve_pitch_bending(b, ba, 0, k, 0, 1.0).delta_ddot * b,
                f, "with (3.90) as printed, M_S = k delta gives B delta'' = +4/3 k delta: the spring would be destabilising; "
                   "with theta'' - delta'' it gives -4 k delta (restoring)");
    // Impact (issue 13): the thesis's results use the printed (3.91), which is right for the
    // corrected (3.90), so no printed result moves; the as-printed (3.90) only flips the spring.
    audit.impact({"E-MAGLEV-390-SIGN", "Eq3.90/spring-restoring-as-printed", "B delta'' per unit delta from M_S = k delta",
                  mg::solve_pitch_bending(b, ba, 0, k, 0, 1.0).delta_ddot * b,
                  mg::separate_printed(b, 0.0, k).delta_ddot * b, false,
                  "as printed (3.90): destabilising spring; corrected (= the printed (3.91) the thesis integrates): "
                  "restoring. The Section 5.1.3 results rest on (3.91), so they are not affected"});
    // B_A = B / 2 for two equal uniform halves of a slender body of length L (about the joint).
    const double len = 110.0, mass = p.mass;
    const double b_full = mass * len * len / 12.0;
    const double b_half = 0.5 * mass * (len / 2.0) * (len / 2.0) / 3.0;
    audit.compare("Eq3.91/BA-ratio", b_full / b_half, "(uniform slender body)",
                  "B / B_A with B = m L^2/12 and B_A = (m/2)(L/2)^2/3 about the joint G");
  }

  // ---------------------------------------------------------- dimensional checks, printed terms
  {
    audit.claim("Eq3.89/MA-rate-term-units", false, std::nullopt, "walters::maglev::flexible_aero_moment",
                "(q - delta/2) l_w adds rad/s to rad; the project reads (q - nu/2) l_w, as in M_A_aft's (q - nu) l_w");
    audit.claim("Eq3.91/MAaft-units", false, std::nullopt, "walters::maglev::aft_aero_moment",
                "printed M_A_aft = (1/2)[(1/2) rho S_w C_La {...}] is a force (lbf), not a moment; the project multiplies by l_w like M_A and M_C");
    mg::MaglevState x;
    const double no_t = mg::rigid_body_rates(p, x, {}, {}, false).u;
    audit.impact({"E-MAGLEV-376-THRUST", "Eq3.76/X-trim-without-T", "u-dot at trim (ft/s^2)", no_t,
                  mg::rigid_body_rates(p, x, {}, {}, true).u, false,
                  "without T the vehicle decelerates; with T_0 = (D_A + D_M)/n_P it trims. The thesis's maglev "
                  "parameters are not stated, so its figures cannot be recomputed with the printed equations"});
    audit.claim("Eq3.76/X-trim-without-T", std::abs(no_t) < 1e-9, no_t, "walters::maglev::rigid_body_rates",
                "Eq. (3.76) as printed omits the thrust T defined under it: at trim u-dot = -(D_A + D_M)/m = " + fmt(no_t) +
                    " ft/s^2; the project adds +T");
    // Printed M_M_aft (coils n_L/2..n_L, share mg/((n_L/2) cos theta_c)) against the aft coils' own moment:
    mg::FlexibleReading printed;
    printed.aft_magnetic_consistent = false;
    auto pp = p;
    pp.bending_frequency = two_pi * 1.5;
    const double h = 1e-6;
    auto mmaft_slope = [&](const mg::FlexibleReading& r) {
      mg::MaglevState a, bb;
      a.delta = h;
      bb.delta = -h;
      return (mg::aft_magnetic_moment(pp, mg::coil_gaps(pp, a, {}, true), r) -
              mg::aft_magnetic_moment(pp, mg::coil_gaps(pp, bb, {}, true), r)) / (2 * h);
    };
    const double s_ok = mmaft_slope({}), s_pr = mmaft_slope(printed);
    audit.claim("Eq3.91/MMaft-printed-share", std::abs(s_pr / s_ok - 1.0) < 1e-6, s_pr / s_ok,
                "walters::maglev::aft_magnetic_moment",
                "printed sum n = n_L/2..n_L with share mg/((n_L/2) cos theta_c) gives dM_M_aft/d delta = " + fmt(s_pr) +
                    " lbf ft/rad, twice the aft coils' own " + fmt(s_ok) + " (ratio shown); equal at the nominal gap only");
    // Lateral set (3.79)-(3.81), (3.83), (3.85), (3.87) (issue 13): unaffected by bending, and
    // decoupled from the longitudinal set at zero roll, yaw and side motion (central differences).
    {
      using Field = double mg::MaglevState::*;
      const Field lat[] = {&mg::MaglevState::y, &mg::MaglevState::phi, &mg::MaglevState::psi,
                           &mg::MaglevState::v, &mg::MaglevState::p,   &mg::MaglevState::r};
      const Field lon[] = {&mg::MaglevState::z, &mg::MaglevState::theta, &mg::MaglevState::u,
                           &mg::MaglevState::w, &mg::MaglevState::q};
      auto d = [&](bool flexible, Field out, Field in) {
        const double step = 1e-6;
        mg::MaglevState a, bb;
        a.*in += step;
        bb.*in -= step;
        auto f = [&](const mg::MaglevState& x) {
          return flexible ? mg::flexible_rates(pp, x, {}, {}) : mg::rigid_body_rates(pp, x, {}, {});
        };
        return (f(a).*out - f(bb).*out) / (2 * step);
      };
      double own = 0.0, bend = 0.0, cross = 0.0;
      for (Field o : lat)
        for (Field i : lat) own = std::max(own, std::abs(d(false, o, i)));
      for (Field o : lat)
        for (Field i : {&mg::MaglevState::delta, &mg::MaglevState::nu}) bend = std::max(bend, std::abs(d(true, o, i)));
      for (Field o : lat)
        for (Field i : lon) cross = std::max(cross, std::abs(d(false, o, i)));
      for (Field o : lon)
        for (Field i : lat) cross = std::max(cross, std::abs(d(false, o, i)));
      audit.claim("S3.3.2/lateral/unaffected-by-bending", bend <= 1e-9 * own, bend / own, "walters::maglev::flexible_rates",
                  "largest |d(lateral rate)/d(delta, nu)| of the 7-DOF model at trim over the largest lateral-lateral "
                  "derivative " + fmt(own) + " (threshold 1e-9): the rear-coil gap changes of a cant pair are equal, "
                  "so their side forces and yaw moments cancel");
      audit.claim("S3.3.2/lateral/decoupled", cross <= 1e-9 * own, cross / own, "walters::maglev::rigid_body_rates",
                  "largest cross derivative between the lateral (y, phi, psi, v, p, r) and longitudinal (z, theta, u, w, q) "
                  "sets at trim over the largest lateral-lateral derivative (threshold 1e-9); the hand linearisation "
                  "of the lateral set is checked in derivations/checks/check_maglev_lateral.cpp");
    }
  }

  // ------------------------------------------------------------------ designs and Bode plots
  const std::vector<double> freqs{0.75, 1.5, 2.5, 5.0};
  std::vector<double> fgrid_v;
  for (int i = 0; i <= 300; ++i) fgrid_v.push_back(0.05 * std::pow(10.0, 2.6 * i / 300.0)); // 0.05 .. 20 Hz
  const VectorXd fgrid = Eigen::Map<VectorXd>(fgrid_v.data(), static_cast<Eigen::Index>(fgrid_v.size()));

  const Design rigid = design(p, mx, 0.0, false, false);
  const VectorXd bode_rigid = bode_z(rigid, fgrid);
  std::map<double, Design> no_surf, with_surf, no_flex_cost;
  std::map<double, VectorXd> b_no, b_with, b_nocost;
  for (double f : freqs) {
    no_surf.emplace(f, design(p, mx, f, false, true));
    with_surf.emplace(f, design(p, mx, f, true, true));
    no_flex_cost.emplace(f, design(p, mx, f, false, false));
    b_no[f] = bode_z(no_surf.at(f), fgrid);
    b_with[f] = bode_z(with_surf.at(f), fgrid);
    b_nocost[f] = bode_z(no_flex_cost.at(f), fgrid);
  }
  // Rigid-body suspension frequencies of the open loop (from the linearised 6-DOF model).
  {
    const auto& a = rigid.lin.A;
    audit.unstated("S5.1.3/rigid-heave-frequency", std::sqrt(-a(1, 0)) / two_pi, "walters::maglev::linearise_longitudinal",
                   "open-loop heave frequency sqrt(-dw'/dz)/2pi in Hz from h0 = 0.5 ft (Section 2.1), eps_L = 1, theta_c = 30 deg (assumed)");
    audit.unstated("S5.1.3/rigid-pitch-frequency", std::sqrt(-a(3, 2)) / two_pi, "walters::maglev::linearise_longitudinal",
                   "open-loop pitch frequency sqrt(-dq'/dtheta)/2pi in Hz with the assumed m, B, l_xc");
  }

  // Stability and stabilisability.
  {
    double worst = max_real(rigid.a_cl);
    for (double f : freqs)
      for (const auto* m : {&no_surf, &with_surf, &no_flex_cost}) worst = std::max(worst, max_real(m->at(f).a_cl));
    audit.claim("S3.3.3/closed-loop-stable", worst < 0, worst, "walters::control::lqr",
                "largest closed-loop real part (1/s) over the 13 LQR designs (rigid; 4 bending frequencies x "
                "{no alpha_B, alpha_B, delta-nu unweighted})");
    bool stab_no = true, stab_with = true;
    for (double f : freqs) {
      stab_no = stab_no && ctl::is_stabilisable(no_surf.at(f).lin.A, no_surf.at(f).lin.B);
      stab_with = stab_with && ctl::is_stabilisable(with_surf.at(f).lin.A, with_surf.at(f).lin.B);
    }
    audit.claim("S3.3.3/stabilisable-without-alphaB", stab_no, std::nullopt, "walters::control::is_stabilisable",
                "PBH test of the 7-DOF (A, B) with alpha_z, alpha_p only, f = 0.75, 1.5, 2.5, 5 Hz");
    audit.claim("S3.3.3/stabilisable-with-alphaB", stab_with, std::nullopt, "walters::control::is_stabilisable",
                "PBH test of the 7-DOF (A, B) with alpha_z, alpha_p, alpha_B, f = 0.75, 1.5, 2.5, 5 Hz");
  }

  // Figure 5-13 claims: one lightly damped flexible mode whose frequency falls with omega_B.
  {
    bool one_more = true;
    std::vector<double> wn;
    std::string note;
    const std::size_t n_rigid = light_poles(rigid, 0.3).size();
    for (double f : freqs) {
      const auto lp = light_poles(no_surf.at(f), 0.3);
      one_more = one_more && lp.size() == n_rigid + 1;
      const auto pole = least_damped(no_surf.at(f));
      wn.push_back(std::abs(pole) / two_pi);
      note += "f=" + fmt(f) + " Hz: " + std::to_string(lp.size()) + " pole pair(s) with zeta < 0.3, least damped " +
              fmt(std::abs(pole) / two_pi) + " Hz zeta " + fmt(-pole.real() / std::abs(pole), 3) + "; ";
    }
    audit.claim("S5.1.3/F5-13/lightly-damped-mode", one_more, static_cast<double>(n_rigid),
                "walters::control::lqr",
                "7-DOF closed loop without alpha_B has exactly one more pole pair with zeta < 0.3 than the rigid design "
                "(rigid: computed value) at every f: " + note);
    audit.claim("S5.1.3/F5-13/mode-frequency-falls", std::is_sorted(wn.begin(), wn.end()), wn.front(),
                "walters::control::lqr", "frequency (Hz) of the least-damped closed-loop pole rises monotonically with f: " + note);
    const double low = 0.1;
    std::vector<double> dev;
    for (double f : freqs) dev.push_back(std::abs(at_freq(fgrid, b_no[f], low) - at_freq(fgrid, bode_rigid, low)));
    audit.claim("S5.1.3/F5-13/low-frequency-effect", dev.front() > dev.back(), dev.front(), "walters::control::frequency_response",
                "|change of |z/z_T| at 0.1 Hz from the rigid design| (dB): f=0.75: " + fmt(dev[0]) + ", 1.5: " + fmt(dev[1]) +
                    ", 2.5: " + fmt(dev[2]) + ", 5: " + fmt(dev[3]) + "; largest when f is near the suspension frequencies");
  }
  // Figure 5-14: weighting delta, nu hardly matters (at 1.5 Hz).
  {
    const VectorXd diff = (b_no[1.5] - b_nocost[1.5]).cwiseAbs();
    audit.claim("S5.1.3/F5-14/insensitive-to-delta-nu-weights", diff.maxCoeff() < 3.0, diff.maxCoeff(),
                "walters::control::lqr", "largest |difference| (dB) of |z/z_T| over 0.05-20 Hz between the designs with and "
                "without delta, nu in Q at f = 1.5 Hz (insensitive: < 3 dB)");
  }
  // Figures 5-15/5-16: modal control reduces the resonance; low-frequency effect larger at 0.75 Hz.
  {
    // The closed-loop resonance does not stay near f (at f = 0.75 Hz it sits near 3 Hz), so the
    // resonant response is measured as the peak of |z/z_T| over the whole 0.05-20 Hz grid.
    auto peak_change = [&](double f) { return b_with[f].maxCoeff() - b_no[f].maxCoeff(); };
    for (const auto& [f, key] : {std::pair{2.5, "S5.1.3/F5-15/resonance-reduced"}, std::pair{0.75, "S5.1.3/F5-16/resonance-reduced"}}) {
      const double dpk = peak_change(f);
      audit.claim(key, dpk < 0, dpk, "walters::control::frequency_response",
                  "change (dB) of the peak of |z/z_T| over 0.05-20 Hz when alpha_B is added, f = " + fmt(f) + " Hz");
    }
    auto low_gain = [&](double f) { return at_freq(fgrid, b_no[f], 0.1) - at_freq(fgrid, b_with[f], 0.1); };
    audit.claim("S5.1.3/F5-16/low-frequency-better-at-0.75Hz", low_gain(0.75) > low_gain(2.5), low_gain(0.75),
                "walters::control::frequency_response",
                "reduction (dB) of |z/z_T| at 0.1 Hz by alpha_B: f = 0.75 Hz: " + fmt(low_gain(0.75)) + ", f = 2.5 Hz: " + fmt(low_gain(2.5)));
  }

  // ------------------------------------------------------------------------------- figures
  {
    const std::string gp_bode = "set logscale x\nset xlabel 'frequency (Hz)'\nset ylabel '|z/z_T| (dB)'\nset key left bottom\n";
    std::vector<std::vector<double>> rows;
    for (Eigen::Index i = 0; i < fgrid.size(); ++i)
      rows.push_back({fgrid(i), bode_rigid(i), b_no[0.75](i), b_no[1.5](i), b_no[2.5](i), b_no[5.0](i)});
    audit.figure("fig_5-13", "Figure 5-13: effect of flexibility without modal control, closed-loop |z/z_T|" + unstated_title,
                 {"f_Hz", "rigid 6DOF", "7DOF f=0.75 Hz", "7DOF f=1.5 Hz", "7DOF f=2.5 Hz", "7DOF f=5 Hz"}, rows,
                 gp_bode + "plot for [c=2:6] data u 1:c w l t columnheader(c)");
    rows.clear();
    for (Eigen::Index i = 0; i < fgrid.size(); ++i) rows.push_back({fgrid(i), b_no[1.5](i), b_nocost[1.5](i), bode_rigid(i)});
    audit.figure("fig_5-14", "Figure 5-14: δ and ν in the cost function, f = 1.5 Hz" + unstated_title,
                 {"f_Hz", "delta and nu weighted", "delta and nu not weighted", "rigid 6DOF"}, rows,
                 gp_bode + "plot data u 1:2 w l lw 2 t columnheader(2), '' u 1:3 w l dt 2 lw 2 t columnheader(3), '' u 1:4 w l dt 3 t columnheader(4)");
    for (const auto& [f, name] : {std::pair{2.5, "fig_5-15"}, std::pair{0.75, "fig_5-16"}}) {
      rows.clear();
      for (Eigen::Index i = 0; i < fgrid.size(); ++i) rows.push_back({fgrid(i), b_no[f](i), b_with[f](i), bode_rigid(i)});
      // Appended piecewise: GCC 12 at -O2 reports a false -Warray-bounds on a chain of
      // operator+ starting from a temporary std::string.
      std::string title = std::string(name) == "fig_5-15" ? "Figure 5-15" : "Figure 5-16";
      title += ": effect of modal control (alpha_B), f = ";
      title += fmt(f);
      title += " Hz";
      title += unstated_title;
      audit.figure(name, title,
                   {"f_Hz", "without alpha_B", "with alpha_B", "rigid 6DOF"}, rows,
                   gp_bode + "plot data u 1:2 w l lw 2 t columnheader(2), '' u 1:3 w l lw 2 t columnheader(3), '' u 1:4 w l dt 3 t columnheader(4)");
    }
    rows.clear();
    for (Eigen::Index i = 0; i < fgrid.size(); ++i)
      rows.push_back({fgrid(i), bode_rigid(i), b_with[0.75](i), b_with[1.5](i), b_with[2.5](i), b_with[5.0](i)});
    audit.figure("fig_5-17", "Figure 5-17: modal control and flexibility summary, with alpha_B" + unstated_title,
                 {"f_Hz", "rigid 6DOF", "7DOF f=0.75 Hz", "7DOF f=1.5 Hz", "7DOF f=2.5 Hz", "7DOF f=5 Hz"}, rows,
                 gp_bode + "plot for [c=2:6] data u 1:c w l t columnheader(c)");
  }

  // ------------------------------------------- Figures 5-10..5-12: non-linear step responses
  {
    const double step_ft = 0.02 / 0.3048; // 2 cm track step (Section 5.1.3)
    const std::vector<double> sfreq{0.75, 1.5, 2.5, 5.0, 10.0};
    const auto r6 = nonlinear_step(p, rigid, 0.0, step_ft, 4.0, 0.01);
    std::vector<std::vector<std::array<double, 4>>> r7;
    std::vector<double> dss;
    for (double f : sfreq) {
      const Design d7 = design(p, mx, f, false, true);
      r7.push_back(nonlinear_step(p, d7, f, step_ft, 4.0, 0.01));
      // steady deflection after the step: non-linear trim plus the closed-loop DC response
      const VectorXd x_ss = -d7.a_cl.fullPivLu().solve(d7.lin.G.col(0) * step_ft);
      dss.push_back(std::abs(d7.trim(4) + x_ss(4)));
    }
    std::vector<double> dz, dth;
    for (const auto& r : r7) {
      double ez = 0, et = 0;
      const std::size_t nn = std::min(r.size(), r6.size());
      for (std::size_t i = 0; i < nn; ++i) {
        ez = std::max(ez, std::abs(r[i][1] - r6[i][1]));
        et = std::max(et, std::abs(r[i][2] - r6[i][2]));
      }
      dz.push_back(ez);
      dth.push_back(et);
    }
    auto decreasing = [](const std::vector<double>& v) { return std::is_sorted(v.rbegin(), v.rend()); };
    auto list = [&](const std::vector<double>& v) {
      std::string s;
      for (std::size_t i = 0; i < v.size(); ++i) s += "f=" + fmt(sfreq[i]) + ": " + fmt(v[i], 3) + "; ";
      return s;
    };
    audit.claim("S5.1.3/F5-10/z-approaches-6DOF", decreasing(dz) && dz.back() < 0.2 * dz.front(), dz.back(),
                "walters::maglev::flexible_rates", "max |z_7DOF - z_6DOF| (ft) over 0-4 s after the 2 cm step, non-linear, LQR gain: " + list(dz));
    audit.claim("S5.1.3/F5-11/theta-approaches-6DOF", decreasing(dth) && dth.back() < 0.2 * dth.front(), dth.back(),
                "walters::maglev::flexible_rates", "max |theta_7DOF - theta_6DOF| (rad): " + list(dth));
    audit.claim("S5.1.3/F5-12/delta-falls-with-stiffness", decreasing(dss), dss.back(), "walters::maglev::flexible_rates",
                "steady |delta| (rad) after the step: non-linear trim deflection plus the closed-loop DC response to 2 cm: " + list(dss));
    const char* names[3] = {"fig_5-10", "fig_5-11", "fig_5-12"};
    const char* caps[3] = {"Figure 5-10: 6DOF and 7DOF non-linear responses to a 2 cm track step, z",
                           "Figure 5-11: 6DOF and 7DOF non-linear responses to a 2 cm track step, θ",
                           "Figure 5-12: 7DOF non-linear responses to a 2 cm track step, δ"};
    const char* units[3] = {"z (ft)", "theta (rad)", "delta (rad)"};
    for (int k = 0; k < 3; ++k) {
      std::vector<std::vector<double>> rows;
      for (std::size_t i = 0; i < r6.size(); ++i) {
        std::vector<double> row{r6[i][0], k == 2 ? 0.0 : r6[i][k + 1]};
        for (const auto& r : r7) row.push_back(i < r.size() ? r[i][k + 1] : std::nan(""));
        rows.push_back(row);
      }
      audit.figure(names[k], std::string(caps[k]) + unstated_title,
                   {"t_s", "6DOF", "7DOF f=0.75 Hz", "7DOF f=1.5 Hz", "7DOF f=2.5 Hz", "7DOF f=5 Hz", "7DOF f=10 Hz"}, rows,
                   std::string("set xlabel 't (s)'\nset ylabel '") + units[k] +
                       "'\nset key right bottom\nplot data u 1:2 w l lw 3 t columnheader(2), for [c=3:7] '' u 1:c w l t columnheader(c)");
    }
  }

  // -------------------------------------- sensitivity of the conclusions to the assumptions
  {
    struct Case {
      std::string label;
      double eps, inertia, zmax, dmax, amax;
    };
    const std::vector<Case> cases{{"nominal", 1, 1, 1, 1, 1},      {"eps_L x0.5", 0.5, 1, 1, 1, 1},
                                  {"eps_L x2", 2, 1, 1, 1, 1},     {"m,B x0.6", 1, 0.6, 1, 1, 1},
                                  {"m,B x1.6", 1, 1.6, 1, 1, 1},   {"z_max x0.3", 1, 1, 0.3, 1, 1},
                                  {"z_max x3", 1, 1, 3, 1, 1},     {"delta,nu max x0.2", 1, 1, 1, 0.2, 1},
                                  {"alpha_max x0.3", 1, 1, 1, 1, 0.3}, {"alpha_max x3", 1, 1, 1, 1, 3}};
    int n_peak = 0, n_low = 0, n_insens = 0;
    std::string note;
    std::vector<std::vector<double>> rows;
    int idx = 0;
    for (const auto& c : cases) {
      auto pc = p;
      pc.levitation_exponent *= c.eps;
      pc.mass *= c.inertia;
      pc.pitch_inertia *= c.inertia;
      pc.yaw_inertia *= c.inertia;
      pc.roll_inertia *= c.inertia;
      Maxima m2 = mx;
      m2.z *= c.zmax;
      m2.delta *= c.dmax;
      m2.nu *= c.dmax;
      m2.alpha *= c.amax;
      double pk[2], lg[2];
      int j = 0;
      for (double f : {2.5, 0.75}) {
        const VectorXd bn = bode_z(design(pc, m2, f, false, true), fgrid);
        const VectorXd bw = bode_z(design(pc, m2, f, true, true), fgrid);
        pk[j] = bw.maxCoeff() - bn.maxCoeff();
        lg[j] = at_freq(fgrid, bn, 0.1) - at_freq(fgrid, bw, 0.1);
        ++j;
      }
      const VectorXd b1 = bode_z(design(pc, m2, 1.5, false, true), fgrid);
      const VectorXd b2 = bode_z(design(pc, m2, 1.5, false, false), fgrid);
      const double ins = (b1 - b2).cwiseAbs().maxCoeff();
      const bool ok_peak = pk[0] < 0 && pk[1] < 0, ok_low = lg[1] > lg[0], ok_ins = ins < 3.0;
      n_peak += ok_peak;
      n_low += ok_low;
      n_insens += ok_ins;
      note += c.label + ": peak " + fmt(pk[0], 3) + "/" + fmt(pk[1], 3) + " dB, low " + fmt(lg[1], 3) + " vs " + fmt(lg[0], 3) +
              ", delta-nu " + fmt(ins, 3) + " dB; ";
      rows.push_back({double(idx++), pk[0], pk[1], lg[1] - lg[0], ins});
    }
    const double total = static_cast<double>(cases.size());
    audit.unstated("S5.1.3/sensitivity/resonance-reduced", n_peak / total, "walters::control::lqr",
                   "fraction of the " + fmt(total) + " parameter/weight cases in which alpha_B lowers the resonant peak at both 2.5 and 0.75 Hz: " + note);
    audit.unstated("S5.1.3/sensitivity/low-frequency-better-at-0.75Hz", n_low / total, "walters::control::lqr",
                   "fraction of cases in which the 0.1 Hz gain of alpha_B is larger at 0.75 Hz than at 2.5 Hz (same cases)");
    audit.unstated("S5.1.3/sensitivity/insensitive-to-delta-nu", n_insens / total, "walters::control::lqr",
                   "fraction of cases in which weighting delta, nu changes |z/z_T| by < 3 dB at 1.5 Hz (same cases)");
    audit.figure("maglev_sensitivity", "Sensitivity of the Section 5.1.3 conclusions to the assumed parameters (case index: see ledger note)",
                 {"case", "peak change 2.5 Hz (dB)", "peak change 0.75 Hz (dB)", "low-freq gain 0.75 minus 2.5 (dB)", "delta-nu effect (dB)"}, rows,
                 "set xlabel 'case'\nset ylabel 'dB'\nset key outside\nplot for [c=2:5] data u 1:c w lp t columnheader(c)");
  }

  return audit.finish();
}
