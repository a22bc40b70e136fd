#pragma once
/// \file
/// \brief Control algebraic Riccati equation (CARE) of Section 3.3.3,
///        \f$KA + A^TK + Q - KBR^{-1}B^TK = 0\f$, solved for its stabilising solution.
///
/// Method (Laub 1979 with refinement): the Hamiltonian
/// \f$H = \begin{bmatrix} A & -BR^{-1}B^T \\ -Q & -A^T \end{bmatrix}\f$ is balanced by a
/// symplectic diagonal similarity \f$\operatorname{diag}(D, D^{-1})\f$ (powers of two, so
/// exact), its real Schur form is reordered so that the \f$n\f$ stable eigenvalues lead
/// (stable_ordered_schur()), and \f$K = U_{21}U_{11}^{-1}\f$ from the stable invariant
/// subspace \f$\operatorname{span}[U_{11}; U_{21}]\f$. Newton (Kleinman) correction steps
/// \f$(A-SK)^T\Delta + \Delta(A-SK) = -\mathcal{R}(K)\f$, \f$S = BR^{-1}B^T\f$, then refine
/// \f$K\f$ while the residual falls. The first step reuses the Schur form:
/// \f$A - SK = V T_{11} V^{-1}\f$ with \f$V = DU_{11}\f$ (up to the rounding of the Schur
/// form), so it costs one quasi-triangular Sylvester solve; if it does not reduce the residual,
/// and for any later step, the Lyapunov equation is solved with its own Schur form.
/// \f$S\f$ enters the residual in factored form, \f$KSK = (YK)^T(YK)\f$ with
/// \f$Y = L^{-1}B^T\f$, \f$R = LL^T\f$ (see care_relative_residual()). Derivation:
/// \ref derivation_lqr. Tests: tests/control/test_care.cpp, tests/control/test_care_hard.cpp.

#include "walters/control/stabilisability.hpp"

#include <Eigen/Dense>

namespace walters::control {

/// Options of solve_care(). Defaults are what solve_care(A, B, Q, R) uses.
struct CareOptions {
  /// Accept only a solution whose relative residual (care_relative_residual()) is at most this.
  double residual_tolerance = 1e-10;
  /// Hamiltonian eigenvalues with \f$|\operatorname{Re}\lambda| \le\f$ this
  /// \f$\times\,\|H\|_F\f$ (balanced \f$H\f$) count as on the imaginary axis.
  double axis_tolerance = 1e-8;
  /// Maximum number of Newton correction steps after the Schur solution.
  int max_newton_steps = 10;
  /// Balance the Hamiltonian before the Schur decomposition.
  bool balance = true;
  /// Refuse \f$(A, Q)\f$ that is not detectable (the thesis's condition, which makes the
  /// stabilising solution the unique positive semidefinite one). Without it a stabilising
  /// solution is still returned when one exists.
  bool require_detectable = true;
  /// Tolerances of the PBH stabilisability/detectability tests.
  PbhTolerance pbh{};
};

/// Result of solve_care(). Section 3.3.3 convention (\ref notation): `K` is the CARE solution.
struct CareSolution {
  Eigen::MatrixXd K;                    ///< Stabilising solution (symmetric).
  /// care_relative_residual() of `K`, evaluated in double with \f$S = Y^TY\f$ factored. Its
  /// rounding error is up to about \f$(n + m)\,\varepsilon\f$, so a value below
  /// \f$\varepsilon\f$ means "at the rounding level" (checked against a long-double
  /// recomputation in tests/control/test_care_residual.cpp).
  double relative_residual = 0.0;
  double schur_relative_residual = 0.0; ///< Relative residual before the Newton refinement.
  int newton_steps = 0;                 ///< Newton corrections accepted.
  double hamiltonian_axis_distance = 0.0; ///< \f$\min|\operatorname{Re}\lambda(H)|/\|H\|_F\f$.
  /// Eigenvalues of \f$A - BR^{-1}B^TK\f$, taken from the ordered Schur form: the stable
  /// eigenvalues of \f$H\f$ (the leading block \f$T_{11}\f$), which are the closed-loop poles of
  /// the stabilising solution; they agree with the eigenvalues of the computed \f$A - SK\f$ to
  /// within the sensitivity of the latter.
  Eigen::VectorXcd closed_loop_poles;
};

/// Residual \f$\mathcal{R}(K) = KA + A^TK + Q - KBR^{-1}B^TK\f$ of the CARE.
///
/// \thesiseq{3.3.3-care}
///
/// \param a \f$A\f$ (\f$n\times n\f$). \param b \f$B\f$ (\f$n\times m\f$).
/// \param q \f$Q\f$ (\f$n\times n\f$, symmetric). \param r \f$R\f$ (\f$m\times m\f$, SPD).
/// \param k candidate \f$K\f$ (\f$n\times n\f$).
/// \return \f$\mathcal{R}(K)\f$.
/// \throws dimension_error, non_finite_error, r_not_positive_definite_error,
///         q_not_symmetric_error.
[[nodiscard]] Eigen::MatrixXd care_residual(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                                            const Eigen::MatrixXd& q, const Eigen::MatrixXd& r,
                                            const Eigen::MatrixXd& k);

/// Relative residual
/// \f[ \frac{\|\mathcal{R}(K)\|_F}{\|Q\|_F + 2\|A\|_F\|K\|_F + \|S\|_F\|K\|_F^2},\qquad
///     S = BR^{-1}B^T, \f]
/// a normwise backward-error measure: the denominator bounds the terms of the equation, so
/// the quotient is of the order of \f$\varepsilon\f$ when \f$K\f$ is the exact solution of a
/// problem perturbed at the level of rounding (evaluating \f$\mathcal{R}\f$ in floating point
/// itself errs by about \f$\varepsilon\f$ times the denominator). \f$KSK\f$ is evaluated as
/// \f$(YK)^T(YK)\f$, \f$Y = L^{-1}B^T\f$ with \f$R = LL^T\f$, so that \f$S\f$ is never rounded
/// (for a nearly uncontrollable mode \f$YK\f$ is far smaller than \f$\|B\|\,\|K\|\f$). Zero when
/// numerator and denominator both vanish.
///
/// \thesiseq{3.3.3-care}
///
/// \param a \f$A\f$. \param b \f$B\f$. \param q \f$Q\f$. \param r \f$R\f$. \param k \f$K\f$.
/// \return the relative residual (dimensionless, \f$\ge 0\f$).
/// \throws as care_residual().
[[nodiscard]] double care_relative_residual(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                                            const Eigen::MatrixXd& q, const Eigen::MatrixXd& r,
                                            const Eigen::MatrixXd& k);

/// Stabilising solution of the CARE \f$KA + A^TK + Q - KBR^{-1}B^TK = 0\f$ (Section 3.3.3):
/// the symmetric \f$K\f$ for which \f$A - BR^{-1}B^TK\f$ is Hurwitz. With \f$Q \succeq 0\f$ and
/// \f$(A, Q)\f$ detectable it is the unique positive semidefinite solution, and
/// \f$x_0^TKx_0\f$ is the minimum of the cost (3.92).
///
/// \thesiseq{3.3.3-care}
/// \thesiseq{3.92}
///
/// \param a \f$A\f$, \f$n\times n\f$, finite, \f$n\ge1\f$.
/// \param b \f$B\f$, \f$n\times m\f$, finite, \f$m\ge1\f$.
/// \param q \f$Q\f$, \f$n\times n\f$, symmetric (to \f$10^{-12}\f$ relative), finite.
/// \param r \f$R\f$, \f$m\times m\f$, symmetric positive definite.
/// \param options tolerances (see CareOptions).
/// \return \f$K\f$, its relative residual and diagnostics.
/// \throws dimension_error (shapes), non_finite_error (NaN/Inf), r_not_positive_definite_error,
///         q_not_symmetric_error, not_stabilisable_error (PBH test on the balanced
///         \f$(D^{-1}AD, D^{-1}B)\f$, run when the solve fails or \f$(A, Q)\f$ is not
///         detectable: a returned \f$K\f$ is verified stabilising, which proves
///         \f$(A, B)\f$ stabilisable; it is raised in place of not_detectable_error and of
///         the solve's own errors),
///         not_detectable_error (PBH test on the balanced
///         \f$(D^{-1}AD, DQD)\f$, when required),
///         imaginary_axis_error (Hamiltonian eigenvalues on the axis), convergence_error (the
///         stable subspace is not a graph, the residual stays above the tolerance, or
///         \f$A - BR^{-1}B^TK\f$ is not Hurwitz: verified for the returned \f$K\f$ by Lyapunov's
///         inequality \f$K \succ 0\f$, \f$(A-SK)^TK + K(A-SK) \prec 0\f$ (two Cholesky
///         factorisations with margins for rounding), or when that gives no verdict by the
///         eigenvalues of \f$A - SK\f$); walters::domain_error for bad `options`
///         (residual_tolerance, axis_tolerance or a PBH tolerance not finite and >= 0,
///         max_newton_steps < 0). It never returns a result that failed.
/// \see A. J. Laub, IEEE Trans. Automat. Control 24 (1979) 913–921; D. L. Kleinman, IEEE
///      Trans. Automat. Control 13 (1968) 114–115.
[[nodiscard]] CareSolution solve_care(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                                      const Eigen::MatrixXd& q, const Eigen::MatrixXd& r,
                                      const CareOptions& options);

/// solve_care() with the default CareOptions.
///
/// \thesiseq{3.3.3-care}
///
/// \param a \f$A\f$. \param b \f$B\f$. \param q \f$Q\f$. \param r \f$R\f$ (as above).
/// \return the stabilising solution and its relative residual.
/// \throws as solve_care(a, b, q, r, options).
[[nodiscard]] CareSolution solve_care(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                                      const Eigen::MatrixXd& q, const Eigen::MatrixXd& r);

} // namespace walters::control
