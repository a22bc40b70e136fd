#pragma once
// The Section 6.2 comparison designs shared by robust_control.cpp and robust_intervals.cpp:
// the design choices the thesis leaves unstated (sensors, noise, LTR level, H-infinity backoff;
// justified in derivations/robust_control.md), the towed-body and maglev plants with those
// sensors, their Bryson weights, the four designs LQR, LQG, LQG/LTR and H-infinity on one plant,
// and the plant-controller interconnections the programs evaluate.

#include "walters/control/bryson.hpp"
#include "walters/control/errors.hpp"
#include "walters/control/hinf.hpp"
#include "walters/control/loop_margins.hpp"
#include "walters/control/lqg.hpp"
#include "walters/control/lqr.hpp"
#include "walters/control/state_space.hpp"
#include "walters/linalg/lapack.hpp"
#include "walters/maglev/maglev_parameters.hpp"
#include "walters/maglev/maglev_state_space.hpp"
#include "walters/towed/modal_control.hpp"
#include "walters/towed/towed_state_space.hpp"

#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <numbers>
#include <string>
#include <vector>

namespace robust_designs {
namespace ctl = walters::control;
namespace mg = walters::maglev;
namespace tw = walters::towed;
using Eigen::MatrixXd;
using Eigen::VectorXd;
inline constexpr double deg = 180.0 / std::numbers::pi;
inline constexpr double two_pi = 2.0 * std::numbers::pi;
inline const double not_a_number = std::numeric_limits<double>::quiet_NaN();

namespace choices {
// Towed body sensors: pitch attitude theta (attitude reference), fore-body pitch rate q and
// aft-body pitch rate q + nu (two rate gyros). Noise densities (one-sided, per sqrt(Hz)),
// white-noise intensity V = density^2 / 2.
constexpr double towed_attitude_density = 0.02 / deg;   // rad/sqrt(Hz)
constexpr double towed_rate_density = 0.02 / deg;       // rad/s/sqrt(Hz)
constexpr double towed_gust_intensity = 1.0;            // (m/s)^2 s, W of w_F for the filter
// Maglev sensors: heave z and pitch theta (inertially referenced, fused), pitch rates of the
// fore and aft halves (q, q + nu).
constexpr double maglev_heave_density = 0.002;          // ft/sqrt(Hz)
constexpr double maglev_attitude_density = 1e-4;        // rad/sqrt(Hz)
constexpr double maglev_rate_density = 0.02 / deg;      // rad/s/sqrt(Hz)
constexpr double maglev_track_intensity = 1e-4;         // ft^2/s, white z_T' (and z_T for design)
constexpr double maglev_track_corner = two_pi * 0.05;   // rad/s, first-order track filter corner
constexpr double ltr_q = 1e6; // LTR level: q ||B B^T|| = 1e6 ||E W E^T|| (ltr_parameter())
constexpr double hinf_backoff = 1.1;                    // H-infinity design at 1.1 gamma_opt
constexpr double k_design = 2742.0;                     // N m
constexpr double f_design = 1.5;                        // Hz
// Robust design: small-gain target for ||T_{z_D w_D}||_inf, the performance-weight search.
constexpr double robust_target = 0.95;
constexpr double robust_beta_min = 1e-4;
constexpr int robust_beta_steps = 12;
// Parameter ranges of the robust designs (the thesis's k range, Section 5.2; the maglev f range
// of the comparison).
constexpr double k_range[2] = {1000.0, 4000.0};         // N m
constexpr double f_range[2] = {0.75, 2.5};              // Hz
} // namespace choices

// A plant xdot = A x + B u + E d with sensors y = Cs x + n, E[n n^T] = V.
struct Plant {
  MatrixXd A, B, E, Cs, V;
};

// A controller u = K(y); full_state designs read y = x without noise.
struct Design {
  std::string name;
  ctl::StateSpace K;
  bool full_state = false;
  double gamma = not_a_number;
};

inline MatrixXd sqrt_diag(const MatrixXd& m) { return m.diagonal().cwiseSqrt().asDiagonal(); }

inline ctl::StateSpace static_gain(const MatrixXd& g) {
  return {MatrixXd(0, 0), MatrixXd(0, g.cols()), MatrixXd(g.rows(), 0), -g};
}

// Closed loop from [d; n] (n: sensor noise normalised to unit intensity) to [perf; u], perf =
// Cz x. For full-state designs the noise inputs are present and have no effect.
inline ctl::StateSpace closed(const Plant& p, const MatrixXd& cz, const Design& d) {
  const Eigen::Index n = p.A.rows(), m = p.B.cols(), nd = p.E.cols(), ns = p.Cs.rows();
  const Eigen::Index ny = d.full_state ? n : ns, nz = cz.rows() + m;
  ctl::StateSpace s;
  s.A = p.A;
  s.B.resize(n, nd + ns + m);
  s.B << p.E, MatrixXd::Zero(n, ns), p.B;
  s.C = MatrixXd::Zero(nz + ny, n);
  s.C.topRows(cz.rows()) = cz;
  s.C.bottomRows(ny) = d.full_state ? MatrixXd::Identity(n, n) : p.Cs;
  s.D = MatrixXd::Zero(nz + ny, nd + ns + m);
  s.D.block(cz.rows(), nd + ns, m, m) = MatrixXd::Identity(m, m);
  if (!d.full_state) s.D.block(nz, nd, ns, ns) = sqrt_diag(p.V);
  return ctl::close_loop(s, d.K, nd + ns, nz);
}

inline ctl::StateSpace select(const ctl::StateSpace& s, Eigen::Index in0, Eigen::Index nin, Eigen::Index out0, Eigen::Index nout) {
  return {s.A, s.B.middleCols(in0, nin), s.C.middleRows(out0, nout), s.D.block(out0, in0, nout, nin)};
}

inline double max_real(const ctl::StateSpace& s) { return ctl::poles(s).real().maxCoeff(); }

inline ctl::LoopMargins margins(const Plant& p, const Design& d) {
  const Eigen::Index n = p.A.rows();
  const ctl::StateSpace plant{p.A, p.B, d.full_state ? MatrixXd::Identity(n, n) : p.Cs,
                              MatrixXd::Zero(d.full_state ? n : p.Cs.rows(), p.B.cols())};
  return ctl::loop_margins(ctl::plant_input_loop(plant, d.K));
}

// LTR parameter q of lqg_ltr() for a relative recovery level q_rel: q ||B B^T|| = q_rel ||E W E^T||.
inline double ltr_parameter(const Plant& p, double w_intensity, double q_rel) {
  return q_rel * w_intensity * (p.E * p.E.transpose()).norm() / (p.B * p.B.transpose()).norm();
}

// The four designs on one plant: LQR (full state), LQG, LQG/LTR, H-infinity (same Q, R; the
// disturbance and sensor noise as in the LQG problem).
inline std::vector<Design> designs(const Plant& p, const MatrixXd& q, const MatrixXd& r, double w_intensity, double& gamma_opt) {
  std::vector<Design> out;
  const auto reg = ctl::lqr(p.A, p.B, q, r);
  out.push_back({"LQR", static_gain(reg.G), true});
  const MatrixXd w = MatrixXd::Identity(p.E.cols(), p.E.cols()) * w_intensity;
  out.push_back({"LQG", ctl::lqg(p.A, p.B, p.Cs, q, r, p.E, w, p.V).controller, false});
  out.push_back({"LTR", ctl::lqg_ltr(p.A, p.B, p.Cs, q, r, p.E, w, p.V, ltr_parameter(p, w_intensity, choices::ltr_q)).controller, false});
  ctl::GeneralizedPlant gp;
  const Eigen::Index n = p.A.rows(), m = p.B.cols(), nd = p.E.cols(), ns = p.Cs.rows();
  gp.A = p.A;
  gp.B1 = MatrixXd::Zero(n, nd + ns);
  gp.B1.leftCols(nd) = p.E * std::sqrt(w_intensity);
  gp.B2 = p.B;
  gp.C1 = MatrixXd::Zero(n + m, n);
  gp.C1.topRows(n) = sqrt_diag(q);
  gp.D11 = MatrixXd::Zero(n + m, nd + ns);
  gp.D12 = MatrixXd::Zero(n + m, m);
  gp.D12.bottomRows(m) = sqrt_diag(r);
  gp.C2 = p.Cs;
  gp.D21 = MatrixXd::Zero(ns, nd + ns);
  gp.D21.rightCols(ns) = sqrt_diag(p.V);
  gp.D22 = MatrixXd::Zero(ns, m);
  ctl::HinfOptions o;
  o.backoff = choices::hinf_backoff;
  const auto h = ctl::hinf_synthesis(gp, o);
  gamma_opt = h.gamma / choices::hinf_backoff;
  out.push_back({"Hinf", h.controller, false, h.gamma});
  return out;
}

// The robust design. The plant's A depends affinely on a parameter p, A(p) = A(p_c) + (p - p_c) A1
// with A1 = U S V^T of rank r. Writing p = p_c + h Delta (h the half-width of [p_lo, p_hi],
// |Delta| <= 1) pulls p out as the uncertainty channel w_D = Delta z_D, z_D = h S^1/2 V^T x, which
// enters through U S^1/2 (an LFT). The performance channels are those of the H-infinity design,
// scaled by beta: disturbance and sensor noise in, beta [Q^1/2 x; R^1/2 u] out. By the small-gain
// theorem the loop is stable for every |Delta| < 1 / ||T_{z_D w_D}||_inf, so a controller with that
// norm below 1 is stable over the whole range; beta is the largest (bisection on log beta) for
// which it is at most `target`.
struct RobustDesign {
  Design design;
  double beta = not_a_number;        // performance weight
  double delta_norm = not_a_number;  // ||T_{z_D w_D}||_inf of the closed loop
  double p_centre = not_a_number, p_half_width = not_a_number;
  int syntheses = 0;
};

// The generalised plant of the robust design (inputs [w_D; d sqrt(W); unit noise], outputs
// [z_D; beta Q^1/2 x; beta R^1/2 u]) and, as a StateSpace with the controls and measurements
// appended, the loop for evaluating T_{z_D w_D}.
inline ctl::GeneralizedPlant robust_plant(const Plant& centre, const MatrixXd& u_s, const MatrixXd& s_v, double h,
                                          const MatrixXd& q, const MatrixXd& r, double w_intensity, double beta) {
  const Eigen::Index n = centre.A.rows(), m = centre.B.cols(), nd = centre.E.cols(), ns = centre.Cs.rows(), nr = u_s.cols();
  ctl::GeneralizedPlant gp;
  gp.A = centre.A;
  gp.B1 = MatrixXd::Zero(n, nr + nd + ns);
  gp.B1.leftCols(nr) = u_s;
  gp.B1.middleCols(nr, nd) = beta * centre.E * std::sqrt(w_intensity);
  gp.B2 = centre.B;
  gp.C1 = MatrixXd::Zero(nr + n + m, n);
  gp.C1.topRows(nr) = h * s_v;
  gp.C1.middleRows(nr, n) = beta * sqrt_diag(q);
  gp.D11 = MatrixXd::Zero(nr + n + m, nr + nd + ns);
  gp.D12 = MatrixXd::Zero(nr + n + m, m);
  gp.D12.bottomRows(m) = beta * sqrt_diag(r);
  gp.C2 = centre.Cs;
  gp.D21 = MatrixXd::Zero(ns, nr + nd + ns);
  gp.D21.rightCols(ns) = beta * sqrt_diag(centre.V);
  gp.D22 = MatrixXd::Zero(ns, m);
  return gp;
}

// ||T_{z_D w_D}||_inf of plant gp (its first nr inputs and outputs) closed by the controller k.
inline double uncertainty_channel_norm(const ctl::GeneralizedPlant& gp, const ctl::StateSpace& k, Eigen::Index nr) {
  const Eigen::Index n = gp.A.rows(), nw = gp.B1.cols(), m = gp.B2.cols(), nz = gp.C1.rows(), ny = gp.C2.rows();
  ctl::StateSpace s;
  s.A = gp.A;
  s.B.resize(n, nw + m);
  s.B << gp.B1, gp.B2;
  s.C.resize(nz + ny, n);
  s.C << gp.C1, gp.C2;
  s.D.resize(nz + ny, nw + m);
  s.D << gp.D11, gp.D12, gp.D21, gp.D22;
  const ctl::StateSpace cl = ctl::close_loop(s, k, nw, nz);
  return ctl::hinf_norm(cl.A, cl.B.leftCols(nr), cl.C.topRows(nr), cl.D.topLeftCorner(nr, nr));
}

inline RobustDesign robust_design(const Plant& centre, const MatrixXd& a1, double p_lo, double p_hi, const MatrixXd& q,
                                  const MatrixXd& r, double w_intensity, double target) {
  const auto svd = walters::linalg::thin_svd(a1);
  Eigen::Index nr = 0;
  while (nr < svd.s.size() && svd.s(nr) > 1e-12 * svd.s(0)) ++nr;
  const VectorXd root = svd.s.head(nr).cwiseSqrt();
  const MatrixXd u_s = svd.U.leftCols(nr) * root.asDiagonal();
  const MatrixXd s_v = root.asDiagonal() * svd.V.leftCols(nr).transpose();
  RobustDesign out;
  out.p_centre = 0.5 * (p_lo + p_hi);
  out.p_half_width = 0.5 * (p_hi - p_lo);
  ctl::HinfOptions o;
  o.backoff = choices::hinf_backoff;
  const auto attempt = [&](double beta, RobustDesign& d) {
    const ctl::GeneralizedPlant gp = robust_plant(centre, u_s, s_v, out.p_half_width, q, r, w_intensity, beta);
    const auto h = ctl::hinf_synthesis(gp, o);
    ++out.syntheses;
    d.design = {"robust", h.controller, false, h.gamma};
    d.beta = beta;
    d.delta_norm = uncertainty_channel_norm(gp, h.controller, nr);
    return d.delta_norm <= target;
  };
  // Descend from beta = 1 by half decades to the first feasible weight (a weight whose synthesis
  // fails counts as infeasible), then bisect on log beta between it and the one above.
  RobustDesign best = out, trial = out;
  double hi = 0.0, lo = 0.0; // log beta
  const auto feasible = [&](double log_beta, RobustDesign& d) {
    try {
      return attempt(std::exp(log_beta), d);
    } catch (const ctl::control_error&) {
      return false;
    }
  };
  const double step = 0.5 * std::log(10.0);
  while (!feasible(lo, best)) {
    hi = lo;
    lo -= step;
    if (lo < std::log(choices::robust_beta_min))
      throw std::runtime_error("robust design: no performance weight down to beta = " + std::to_string(choices::robust_beta_min) +
                               " gives ||T_zD_wD||_inf <= the target (last " + std::to_string(best.delta_norm) + ")");
  }
  if (hi > lo)
    for (int i = 0; i < choices::robust_beta_steps; ++i) {
      const double mid = 0.5 * (lo + hi);
      if (feasible(mid, trial)) best = trial, lo = mid;
      else hi = mid;
    }
  best.p_centre = out.p_centre;
  best.p_half_width = out.p_half_width;
  best.syntheses = out.syntheses;
  return best;
}

// Towed body, Eq. (3.75) at spring stiffness k (N m/rad), with the sensors theta, q, q + nu.
inline Plant towed_plant(const tw::MassProperties& body, const tw::SteadyFlight& flight, const tw::StabilityDerivatives& d,
                         double k) {
  const tw::StateSpace s = tw::towed_state_space(body, flight, d, k);
  Plant p;
  p.A = s.A;
  p.B = s.B;
  p.E = s.L;
  p.Cs = MatrixXd::Zero(3, 6);
  p.Cs(0, 2) = 1.0;                  // theta
  p.Cs(1, 3) = 1.0;                  // q (fore-body rate gyro)
  p.Cs(2, 3) = 1.0, p.Cs(2, 5) = 1.0; // q + nu (aft-body rate gyro)
  const double va = 0.5 * std::pow(choices::towed_attitude_density, 2), vr = 0.5 * std::pow(choices::towed_rate_density, 2);
  p.V = VectorXd((VectorXd(3) << va, vr, vr).finished()).asDiagonal();
  return p;
}

// Bryson weights of the towed-body LQR of Section 5.2.2 (nominal maxima).
inline void towed_weights(MatrixXd& q, MatrixXd& r) {
  const tw::BrysonMaxima bm = tw::nominal_bryson_maxima();
  q = MatrixXd::Zero(6, 6), r = MatrixXd::Zero(2, 2);
  const double xm[6] = {bm.u, bm.w, bm.theta, bm.q, bm.delta, bm.nu};
  for (int i = 0; i < 6; ++i) q(i, i) = 1.0 / (xm[i] * xm[i]);
  r(0, 0) = bm.rho / (bm.eta * bm.eta);
  r(1, 1) = bm.rho / (bm.xi * bm.xi);
}

// Maglev 7-DOF flexible model at bending frequency f_hz (Hz), with or without alpha_B, with the
// sensors z, theta, q, q + nu.
inline Plant maglev_plant(const mg::MaglevParameters& base, double f_hz, bool surface) {
  mg::MaglevParameters p = base;
  p.bending_frequency = two_pi * f_hz;
  const auto lin = mg::linearise_longitudinal(p, mg::MaglevModel::flexible, surface);
  Plant pl;
  pl.A = lin.A;
  pl.B = lin.B;
  pl.E = lin.G.col(0);
  pl.Cs = MatrixXd::Zero(4, 6);
  pl.Cs(0, 0) = 1.0;                   // z
  pl.Cs(1, 2) = 1.0;                   // theta
  pl.Cs(2, 3) = 1.0;                   // q
  pl.Cs(3, 3) = 1.0, pl.Cs(3, 5) = 1.0; // q + nu
  pl.V = VectorXd((VectorXd(4) << 0.5 * std::pow(choices::maglev_heave_density, 2),
                   0.5 * std::pow(choices::maglev_attitude_density, 2), 0.5 * std::pow(choices::maglev_rate_density, 2),
                   0.5 * std::pow(choices::maglev_rate_density, 2))
                      .finished())
             .asDiagonal();
  return pl;
}

// How the bending frequency enters the maglev model: omega_B^2 multiplies delta in the spring
// moment M_S = omega_B^2 B/4 delta (Eq. 3.91), so at a fixed trim state the rates are affine in
// omega_B^2 and dA/d(omega_B^2) is a single column (delta) of constants, found exactly by
// differencing the rates at two stiffnesses. (omega_B^2 also sets the static deflection of the
// trim, which the re-trimmed linearisation of maglev_plant() follows; that part is not affine.)
inline MatrixXd maglev_stiffness_derivative(const mg::MaglevParameters& base, double f_hz, bool surface) {
  mg::MaglevParameters pa = base, pb = base;
  pa.bending_frequency = two_pi * f_hz;
  pb.bending_frequency = two_pi * f_hz * std::sqrt(2.0);
  const double dw2 = pb.bending_frequency * pb.bending_frequency - pa.bending_frequency * pa.bending_frequency;
  const VectorXd x0 = mg::longitudinal_trim(pa, mg::MaglevModel::flexible);
  const VectorXd u0 = VectorXd::Zero(surface ? 3 : 2);
  const Eigen::Vector2d d0 = Eigen::Vector2d::Zero();
  const auto rate_change = [&](const VectorXd& x) {
    return VectorXd(mg::longitudinal_rates(pb, mg::MaglevModel::flexible, x, u0, d0) -
                    mg::longitudinal_rates(pa, mg::MaglevModel::flexible, x, u0, d0));
  };
  const VectorXd base_change = rate_change(x0);
  const double h = 1e-3; // the change is linear in the state: any step; a small one keeps the coil gaps open
  MatrixXd a1(x0.size(), x0.size());
  for (Eigen::Index j = 0; j < x0.size(); ++j) {
    VectorXd x = x0;
    x(j) += h;
    a1.col(j) = (rate_change(x) - base_change) / (h * dw2);
  }
  return a1;
}

// Bryson weights of the maglev LQR (Section 5.1.3 maxima of the case file), m controls.
inline void maglev_weights(const std::map<std::string, double>& v, Eigen::Index m, MatrixXd& q, MatrixXd& r) {
  VectorXd ym(6);
  ym << v.at("max_z"), v.at("max_w"), v.at("max_theta"), v.at("max_q"), v.at("max_delta"), v.at("max_nu");
  const auto bw = ctl::bryson_weights(MatrixXd::Identity(6, 6), ym, VectorXd::Constant(m, v.at("max_alpha")), v.at("bryson_rho"));
  q = bw.Q;
  r = bw.R;
}

} // namespace robust_designs
