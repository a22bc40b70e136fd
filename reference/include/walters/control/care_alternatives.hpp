#pragma once
/// \file
/// \brief Two CARE solvers independent of the Schur method of solve_care(): the matrix sign
///        function with determinant scaling, and the Newton–Kleinman iteration from a
///        stabilising gain. They cross-check solve_care() in the tests and may be used on
///        their own.
///
/// Tests: tests/control/test_care_properties.cpp, tests/control/test_care_hard.cpp.

#include <Eigen/Dense>

namespace walters::control {

/// Result of an iterative CARE solver. Section 3.3.3 convention (\ref notation): `K` is the
/// CARE solution.
struct IterativeCareSolution {
  Eigen::MatrixXd K;              ///< Stabilising solution (symmetric).
  double relative_residual = 0.0; ///< care_relative_residual() of `K`.
  int iterations = 0;             ///< Iterations performed.
};

/// Stabilising CARE solution from the matrix sign function of the Hamiltonian \f$H\f$:
/// \f$Z_0 = H\f$, \f$Z_{k+1} = \tfrac12(c_kZ_k + c_k^{-1}Z_k^{-1})\f$ with
/// \f$c_k = |\det Z_k|^{-1/(2n)}\f$ (determinant scaling, dropped once the iteration
/// settles), \f$W = \operatorname{sign}(H)\f$; then \f$K\f$ solves the overdetermined system
/// \f$\begin{bmatrix}W_{12}\\ W_{22}+I\end{bmatrix}K = -\begin{bmatrix}W_{11}+I\\ W_{21}\end{bmatrix}\f$
/// (the stable subspace is the null space of \f$W+I\f$) by QR least squares. No refinement.
///
/// \thesiseq{3.3.3-care}
///
/// \param a \f$A\f$. \param b \f$B\f$. \param q \f$Q\f$ (symmetric). \param r \f$R\f$ (SPD).
/// \param max_iterations iteration limit (\f$\ge 1\f$).
/// \return \f$K\f$, its relative residual and the iteration count.
/// \throws dimension_error, non_finite_error, r_not_positive_definite_error,
///         q_not_symmetric_error; imaginary_axis_error when an iterate is singular;
///         convergence_error when the iteration does not settle to
///         \f$\|Z_{k+1}-Z_k\|_1 \le 10^{-12}\|Z_k\|_1\f$ within `max_iterations` or
///         \f$A - BR^{-1}B^TK\f$ is not Hurwitz.
/// \see J. D. Roberts, Int. J. Control 32 (1980) 677–687; R. Byers, Linear Algebra Appl. 85
///      (1987) 267–279 (determinant scaling).
[[nodiscard]] IterativeCareSolution solve_care_sign(const Eigen::MatrixXd& a,
                                                    const Eigen::MatrixXd& b,
                                                    const Eigen::MatrixXd& q,
                                                    const Eigen::MatrixXd& r,
                                                    int max_iterations = 100);

/// Newton–Kleinman iteration: from a stabilising gain \f$G_0\f$ (\f$A - BG_0\f$ Hurwitz) solve
/// \f$(A-BG_k)^TK_k + K_k(A-BG_k) = -(Q + G_k^TRG_k)\f$, set \f$G_{k+1} = R^{-1}B^TK_k\f$,
/// until the relative change of \f$K\f$ is below \f$10^{-14}\f$ (or stops shrinking below
/// \f$10^{-8}\f$). Converges quadratically and monotonically
/// (\f$K_{k+1} \preceq K_k\f$) for \f$Q \succeq 0\f$ and \f$(A, Q)\f$ detectable.
///
/// \thesiseq{3.3.3-care}
///
/// \param a \f$A\f$. \param b \f$B\f$. \param q \f$Q\f$. \param r \f$R\f$ (as solve_care()).
/// \param g0 initial gain \f$G_0\f$ (\f$m\times n\f$) with \f$A - BG_0\f$ Hurwitz.
/// \param max_iterations iteration limit (\f$\ge 1\f$).
/// \return \f$K\f$, its relative residual and the iteration count.
/// \throws dimension_error, non_finite_error, r_not_positive_definite_error,
///         q_not_symmetric_error; convergence_error when \f$A - BG_0\f$ is not Hurwitz, a
///         Lyapunov equation is singular, the iteration does not settle within
///         `max_iterations`, the final relative residual exceeds \f$10^{-10}\f$ or the final
///         gain is not stabilising.
/// \see D. L. Kleinman, IEEE Trans. Automat. Control 13 (1968) 114–115.
[[nodiscard]] IterativeCareSolution solve_care_newton_kleinman(const Eigen::MatrixXd& a,
                                                               const Eigen::MatrixXd& b,
                                                               const Eigen::MatrixXd& q,
                                                               const Eigen::MatrixXd& r,
                                                               const Eigen::MatrixXd& g0,
                                                               int max_iterations = 100);

} // namespace walters::control
