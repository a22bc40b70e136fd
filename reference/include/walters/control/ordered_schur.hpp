#pragma once
/// \file
/// \brief Real Schur form with the open-left-half-plane eigenvalues moved to the leading
///        block — the basis of the Schur method for the CARE (Section 3.3.3; Laub 1979).
///
/// Eigen's RealSchur does not reorder. Adjacent diagonal blocks (1×1 or 2×2) are exchanged
/// here by the direct swapping method of Bai and Demmel: solve the small Sylvester equation
/// \f$T_{11}X - XT_{22} = T_{12}\f$, take the orthogonal factor \f$Q\f$ of a QR factorisation of
/// \f$[-X;\;I]\f$ (for two 1×1 blocks \f$Q\f$ is a single Givens rotation) and apply
/// \f$T \leftarrow Q^T T Q\f$, \f$U \leftarrow UQ\f$. Tests: tests/control/test_numerics.cpp.

#include <Eigen/Dense>

namespace walters::control {

/// An ordered real Schur decomposition \f$M = U T U^T\f$.
struct OrderedSchur {
  Eigen::MatrixXd U;              ///< Orthogonal \f$U\f$.
  Eigen::MatrixXd T;              ///< Quasi-upper-triangular \f$T\f$ (1×1 and 2×2 blocks).
  Eigen::Index stable = 0;        ///< Number of eigenvalues with \f$\operatorname{Re}\lambda<0\f$;
                                  ///< they occupy the leading `stable` rows/columns of \f$T\f$.
  double min_abs_real = 0.0;      ///< \f$\min_i |\operatorname{Re}\lambda_i|\f$ (distance to the axis).
  double max_swap_residual = 0.0; ///< Largest entry discarded below a swapped block (accuracy).
};

/// Real Schur form of \f$M\f$ reordered so that the eigenvalues with
/// \f$\operatorname{Re}\lambda < 0\f$ lead; \f$U_{:,1:k}\f$ then spans the stable invariant
/// subspace, \f$k\f$ = `stable`.
///
/// \thesiseq{3.3.3-care}
///
/// \param m \f$M\f$, square, finite.
/// \return \f$U\f$, \f$T\f$, the number of stable eigenvalues and accuracy indicators.
/// \throws dimension_error, non_finite_error on bad input; convergence_error if Eigen's
///         Schur iteration fails.
/// \see Z. Bai and J. W. Demmel, Linear Algebra Appl. 186 (1993) 73–95.
[[nodiscard]] OrderedSchur stable_ordered_schur(const Eigen::MatrixXd& m);

} // namespace walters::control
