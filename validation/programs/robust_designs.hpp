#pragma once
// The robust designs of the Section 6.2 comparison, on top of the four designs of
// section_6_2_designs.hpp: how the uncertain parameter enters each plant (spring stiffness k of
// the towed body, bending stiffness omega_B^2 of the maglev) and an output-feedback H-infinity
// design robust over the parameter range by the small-gain theorem. Used by robust_intervals.cpp
// and by the `walters` command; justified in derivations/robust_control.md.

#include "section_6_2_designs.hpp"

#include "walters/control/errors.hpp"
#include "walters/control/hinf.hpp"
#include "walters/control/state_space.hpp"
#include "walters/linalg/lapack.hpp"
#include "walters/maglev/maglev_parameters.hpp"
#include "walters/maglev/maglev_state_space.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace robust_designs {
using namespace section_6_2;
namespace mg = walters::maglev;
namespace tw = walters::towed;

// Choices of the robust designs (the others are section_6_2::choices).
namespace robust_choices {
// Robust design: small-gain target for ||T_{z_D w_D}||_inf, the performance-weight search.
constexpr double robust_target = 0.95;
constexpr double robust_beta_min = 1e-4;
constexpr int robust_beta_steps = 12;
// Parameter ranges of the robust designs (the thesis's k range, Section 5.2; the maglev f range
// of the comparison).
constexpr double k_range[2] = {1000.0, 4000.0}; // N m
constexpr double f_range[2] = {0.75, 2.5};      // Hz
} // namespace robust_choices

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
    if (lo < std::log(robust_choices::robust_beta_min))
      throw std::runtime_error("robust design: no performance weight down to beta = " + std::to_string(robust_choices::robust_beta_min) +
                               " gives ||T_zD_wD||_inf <= the target (last " + std::to_string(best.delta_norm) + ")");
  }
  if (hi > lo)
    for (int i = 0; i < robust_choices::robust_beta_steps; ++i) {
      const double mid = 0.5 * (lo + hi);
      if (feasible(mid, trial)) best = trial, lo = mid;
      else hi = mid;
    }
  best.p_centre = out.p_centre;
  best.p_half_width = out.p_half_width;
  best.syntheses = out.syntheses;
  return best;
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

} // namespace robust_designs
