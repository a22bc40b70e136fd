#pragma once
// The Section 6.2 (Further Work) designs on the towed body and Magneplane plants, shared by
// robust_control.cpp (margins, robustness, comfort) and ride_quality.cpp (RMS responses):
// the plants with their chosen sensors, and the LQR, LQG, LQG/LTR and H-infinity designs.
// Every input the thesis does not state is in `choices`, justified in
// derivations/robust_control.md.

#include "walters/control/bryson.hpp"
#include "walters/control/hinf.hpp"
#include "walters/control/loop_margins.hpp"
#include "walters/control/lqg.hpp"
#include "walters/control/lqr.hpp"
#include "walters/control/state_space.hpp"
#include "walters/maglev/maglev_state_space.hpp"
#include "walters/towed/modal_control.hpp"
#include "walters/towed/towed_state_space.hpp"

#include <Eigen/Dense>

#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <string>
#include <vector>

namespace section_6_2 {
namespace ctl = walters::control;
using Eigen::MatrixXd;
using Eigen::VectorXd;
constexpr double deg = 180.0 / std::numbers::pi;
constexpr double two_pi = 2.0 * std::numbers::pi;
const double not_a_number = std::numeric_limits<double>::quiet_NaN();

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

// The towed plant (3.75) at spring stiffness k with the sensors theta, q, q + nu.
inline Plant towed_plant(const walters::towed::MassProperties& body, const walters::towed::SteadyFlight& sf,
                         const walters::towed::StabilityDerivatives& d, double k) {
  const walters::towed::StateSpace s = walters::towed::towed_state_space(body, sf, d, k);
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

// Bryson weights of the towed LQR (nominal_bryson_maxima(), both controls).
inline void towed_weights(MatrixXd& q, MatrixXd& r) {
  const walters::towed::BrysonMaxima bm = walters::towed::nominal_bryson_maxima();
  q = MatrixXd::Zero(6, 6);
  r = MatrixXd::Zero(2, 2);
  const double xm[6] = {bm.u, bm.w, bm.theta, bm.q, bm.delta, bm.nu};
  for (int i = 0; i < 6; ++i) q(i, i) = 1.0 / (xm[i] * xm[i]);
  r(0, 0) = bm.rho / (bm.eta * bm.eta);
  r(1, 1) = bm.rho / (bm.xi * bm.xi);
}

// The 7-DOF maglev plant at bending frequency f (Hz), track input z_T, sensors z, theta, q, q + nu.
inline Plant maglev_plant(walters::maglev::MaglevParameters p, double f_hz, bool surface) {
  p.bending_frequency = two_pi * f_hz;
  const auto lin = walters::maglev::linearise_longitudinal(p, walters::maglev::MaglevModel::flexible, surface);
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

// Bryson weights of the maglev designs from the case's maxima (max_z ... bryson_rho).
inline void maglev_weights(const std::map<std::string, double>& v, Eigen::Index m, MatrixXd& q, MatrixXd& r) {
  VectorXd ym(6);
  ym << v.at("max_z"), v.at("max_w"), v.at("max_theta"), v.at("max_q"), v.at("max_delta"), v.at("max_nu");
  const auto bw = ctl::bryson_weights(MatrixXd::Identity(6, 6), ym, VectorXd::Constant(m, v.at("max_alpha")), v.at("bryson_rho"));
  q = bw.Q;
  r = bw.R;
}

} // namespace section_6_2
