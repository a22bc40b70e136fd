#pragma once
/// \file
/// \brief Linear-quadratic regulator of Section 3.3.3: the control \f$u = -Gx\f$,
///        \f$G = R^{-1}B^TK\f$, that minimises the cost (3.92)
///        \f$J = \int_0^\infty x^TQx + u^TRu\,dt\f$ for \f$\dot x = Ax + Bu\f$.
///
/// Derivation: \ref derivation_lqr. Tests: tests/control/test_lqr.cpp.

#include "walters/control/care.hpp"

#include <Eigen/Dense>

namespace walters::control {

/// Result of lqr(). Section 3.3.3 convention (\ref notation): `K` is the CARE solution, `G`
/// the gain, \f$u = -Gx\f$.
struct LqrResult {
  Eigen::MatrixXd K;                 ///< Stabilising CARE solution (symmetric, \f$\succeq 0\f$).
  Eigen::MatrixXd G;                 ///< Gain \f$G = R^{-1}B^TK\f$ (\f$m\times n\f$), \f$u=-Gx\f$.
  Eigen::VectorXcd closed_loop_poles; ///< Eigenvalues of \f$A - BG\f$ (all in the open LHP).
  double relative_residual = 0.0;    ///< CARE relative residual of `K` (care_relative_residual()).
};

/// LQR design of Section 3.3.3: solves the CARE for the stabilising \f$K\f$ (solve_care()) and
/// forms \f$G = R^{-1}B^TK\f$ and the closed-loop poles \f$\lambda(A - BG)\f$. Requires, as the
/// thesis states, \f$(A, B)\f$ stabilisable, \f$(A, Q)\f$ detectable, \f$Q \succeq 0\f$,
/// \f$R \succ 0\f$; the optimal cost from \f$x_0\f$ is \f$x_0^TKx_0\f$.
///
/// \thesiseq{3.92}
/// \thesiseq{3.3.3-care}
///
/// \param a \f$A\f$, \f$n\times n\f$. \param b \f$B\f$, \f$n\times m\f$.
/// \param q \f$Q\f$, \f$n\times n\f$, symmetric positive semidefinite (to \f$10^{-12}\f$ relative).
/// \param r \f$R\f$, \f$m\times m\f$, symmetric positive definite.
/// \param options CARE options (the detectability requirement is always enforced).
/// \return \f$K\f$, \f$G\f$, closed-loop poles, relative residual.
/// \throws q_not_positive_semidefinite_error, and everything solve_care() throws.
[[nodiscard]] LqrResult lqr(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                            const Eigen::MatrixXd& q, const Eigen::MatrixXd& r,
                            const CareOptions& options = {});

/// The optimal cost (3.92) from initial state \f$x_0\f$, \f$J^* = x_0^TKx_0\f$.
///
/// \thesiseq{3.92}
///
/// \param k stabilising CARE solution (\f$n\times n\f$). \param x0 initial state (\f$n\f$).
/// \return \f$x_0^TKx_0\f$ (units of the cost).
/// \throws dimension_error, non_finite_error.
[[nodiscard]] double optimal_cost(const Eigen::MatrixXd& k, const Eigen::VectorXd& x0);

} // namespace walters::control
