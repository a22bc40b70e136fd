#pragma once
/// \file
/// \brief Continuous Lyapunov equation \f$F^T X + X F + W = 0\f$, the linear step of the
///        Newton (Kleinman) iteration for the CARE of Section 3.3.3.
///
/// Method: Bartels–Stewart on the real Schur form \f$F = U T U^T\f$ (LAPACK `dgees`); the
/// transformed equation \f$T^T Y + Y T = -U^T W U\f$ is solved by LAPACK's quasi-triangular
/// Sylvester solver `dtrsyl`. Tests: tests/control/test_numerics.cpp.

#include <Eigen/Dense>

namespace walters::control {

/// Solution \f$X\f$ of \f$F^T X + X F + W = 0\f$; unique when no two eigenvalues of \f$F\f$
/// satisfy \f$\lambda_i + \bar\lambda_j = 0\f$ (e.g. \f$F\f$ Hurwitz). For symmetric \f$W\f$
/// the result is symmetrised.
///
/// \thesiseq{3.3.3-care}
///
/// \param f \f$F\f$, \f$n\times n\f$, finite.
/// \param w \f$W\f$, \f$n\times n\f$, finite.
/// \return \f$X\f$ (\f$n\times n\f$, real).
/// \throws dimension_error, non_finite_error on bad input; convergence_error when
///         \f$|\lambda_i + \bar\lambda_j| \le 10\,\varepsilon\,\|F\|_F\f$ for some pair (singular
///         equation).
/// \see R. H. Bartels and G. W. Stewart, Comm. ACM 15 (1972) 820–826.
[[nodiscard]] Eigen::MatrixXd solve_lyapunov(const Eigen::MatrixXd& f, const Eigen::MatrixXd& w);

} // namespace walters::control
