#pragma once
/// \file
/// \brief LQG (\f$H_2\f$) output-feedback regulator and its loop-transfer-recovery (LTR)
///        variant: the LQR of Section 3.3.3 on the Kalman filter's estimate.
///
/// Regulator gain \f$K = R^{-1}B^TX\f$ from lqr(), filter gain \f$L\f$ from kalman(); the
/// controller \f$\dot x_K = (A - BK - LC)x_K + Ly,\ u = -Kx_K\f$ and, by the separation
/// principle, closed-loop poles \f$\lambda(A-BK)\cup\lambda(A-LC)\f$ (computed here from the
/// interconnection itself). LTR (Doyle and Stein 1979): the filter is designed for the process
/// noise \f$GWG^T + qBB^T\f$; as \f$q\to\infty\f$ the loop at the plant input tends to the LQR
/// loop \f$K(sI-A)^{-1}B\f$ when the plant is minimum phase with at least as many outputs as
/// inputs. Beyond the thesis (Section 6.2). Derivation: \ref derivation_robust_control. Tests:
/// tests/control/test_lqg.cpp.

#include "walters/control/state_space.hpp"

#include <Eigen/Dense>

namespace walters::control {

/// Result of lqg() and lqg_ltr(). Section 6.2 convention (\ref notation): `K` is the gain
/// (lqr()'s `G`), `X` the control Riccati solution (lqr()'s `K`).
struct LqgResult {
  Eigen::MatrixXd K;                  ///< regulator gain (\f$m\times n\f$), \f$u = -K\hat x\f$
  Eigen::MatrixXd L;                  ///< filter gain (\f$n\times p\f$)
  StateSpace controller;              ///< \f$y \to u\f$, \f$u = \text{controller}(y)\f$
  Eigen::VectorXcd closed_loop_poles; ///< eigenvalues of the plant–controller loop (\f$2n\f$)
  Eigen::MatrixXd X;                  ///< control Riccati solution (lqr()'s `K`)
  Eigen::MatrixXd P;                  ///< filter error covariance (kalman()'s `P`)
};

/// LQG regulator for \f$\dot x = Ax + Bu + Gw,\ y = Cx + v\f$, cost
/// \f$E[x^TQx + u^TRu]\f$.
///
/// \param a \f$A\f$ (\f$n\times n\f$). \param b \f$B\f$ (\f$n\times m\f$).
/// \param c \f$C\f$ (\f$p\times n\f$). \param q \f$Q\f$ (symmetric \f$\succeq 0\f$).
/// \param r \f$R\f$ (SPD). \param g \f$G\f$ (\f$n\times q\f$). \param w \f$W\f$
/// (\f$\succeq 0\f$). \param v \f$V\f$ (\f$\succ 0\f$).
/// \return gains, controller and closed-loop poles.
/// \throws everything lqr() throws (r_not_positive_definite_error, not_stabilisable_error,
///         not_detectable_error for \f$(A, Q)\f$, ...) and everything kalman() throws
///         (covariance_error, not_detectable_error for \f$(A, C)\f$, ...).
[[nodiscard]] LqgResult lqg(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                            const Eigen::MatrixXd& c, const Eigen::MatrixXd& q,
                            const Eigen::MatrixXd& r, const Eigen::MatrixXd& g,
                            const Eigen::MatrixXd& w, const Eigen::MatrixXd& v);

/// LQG/LTR at the plant input: lqg() with the process noise \f$[G\;B]\f$,
/// \f$\operatorname{diag}(W, q_{\mathrm{LTR}}I_m)\f$, i.e. \f$GWG^T + q_{\mathrm{LTR}}BB^T\f$.
///
/// \param a, b, c, q, r, g, w, v as lqg().
/// \param q_ltr recovery parameter \f$q_{\mathrm{LTR}} \ge 0\f$ (0 gives lqg()).
/// \return as lqg().
/// \throws as lqg(); walters::domain_error for a negative or non-finite \f$q_{\mathrm{LTR}}\f$.
[[nodiscard]] LqgResult lqg_ltr(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                                const Eigen::MatrixXd& c, const Eigen::MatrixXd& q,
                                const Eigen::MatrixXd& r, const Eigen::MatrixXd& g,
                                const Eigen::MatrixXd& w, const Eigen::MatrixXd& v, double q_ltr);

} // namespace walters::control
