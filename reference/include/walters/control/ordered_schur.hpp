#pragma once
/// \file
/// \brief Real Schur form with the open-left-half-plane eigenvalues moved to the leading
///        block — the basis of the Schur method for the CARE (Section 3.3.3; Laub 1979).
///
/// Computed by LAPACK's `dgees` with an eigenvalue selection (walters::linalg::ordered_real_schur):
/// blocked Hessenberg QR, then `dtrsen`, which exchanges adjacent diagonal blocks (1×1 or 2×2)
/// by the direct swapping method of Bai and Demmel and refuses a swap whose residual would
/// spoil the similarity. Tests: tests/control/test_numerics.cpp.

#include <Eigen/Dense>

namespace walters::control {

/// An ordered real Schur decomposition \f$M = U T U^T\f$.
struct OrderedSchur {
  Eigen::MatrixXd U;              ///< Orthogonal \f$U\f$.
  Eigen::MatrixXd T;              ///< Quasi-upper-triangular \f$T\f$ (1×1 and 2×2 blocks).
  Eigen::Index stable = 0;        ///< Number of eigenvalues with \f$\operatorname{Re}\lambda<0\f$;
                                  ///< they occupy the leading `stable` rows/columns of \f$T\f$.
  Eigen::VectorXcd values;        ///< Eigenvalues in the order of \f$T\f$'s diagonal (stable first).
  double min_abs_real = 0.0;      ///< \f$\min_i |\operatorname{Re}\lambda_i|\f$ (distance to the axis).
  double max_swap_residual = 0.0; ///< Kept for compatibility; always 0: LAPACK's `dtrexc` checks
                                  ///< each swap itself and refuses an inaccurate one (an exception).
};

/// Real Schur form of \f$M\f$ reordered so that the eigenvalues with
/// \f$\operatorname{Re}\lambda < 0\f$ lead; \f$U_{:,1:k}\f$ then spans the stable invariant
/// subspace, \f$k\f$ = `stable`.
///
/// \thesiseq{3.3.3-care}
///
/// \param m \f$M\f$, square, finite.
/// \return \f$U\f$, \f$T\f$, the number of stable eigenvalues and accuracy indicators.
/// \throws dimension_error, non_finite_error on bad input; convergence_error if the Schur
///         iteration fails or LAPACK refuses a reordering swap.
/// \see Z. Bai and J. W. Demmel, Linear Algebra Appl. 186 (1993) 73–95.
[[nodiscard]] OrderedSchur stable_ordered_schur(const Eigen::MatrixXd& m);

} // namespace walters::control
