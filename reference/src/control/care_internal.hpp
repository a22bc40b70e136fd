#pragma once
// Helpers shared by the CARE solvers (not installed).

#include "walters/control/ordered_schur.hpp"

#include <Eigen/Dense>

namespace walters::control::detail {

/// Y = L^{-1} B^T (m x n) with R = L L^T (Cholesky of the symmetric part of R): S = Y^T Y.
Eigen::MatrixXd riccati_factor(const Eigen::MatrixXd& b, const Eigen::MatrixXd& r);

/// S = B R^{-1} B^T = Y^T Y via the Cholesky factor of R (exactly symmetric).
Eigen::MatrixXd riccati_s(const Eigen::MatrixXd& b, const Eigen::MatrixXd& r);

/// The CARE residual of a candidate K and its relative size.
struct CareResidual {
  Eigen::MatrixXd r;     ///< R(K) = K A + A^T K + Q - K S K.
  Eigen::MatrixXd yk;    ///< Y K (m x n), K S K = (Y K)^T (Y K).
  double relative = 0.0; ///< ||R||_F / (||Q||_F + 2 ||A||_F ||K||_F + ||S||_F ||K||_F^2).
};

/// R(K) with S = Y^T Y in factored form (K S K = (Y K)^T (Y K): O(n^2 m), and no rounding of
/// S itself), and the relative residual of care_relative_residual() (no argument checks).
CareResidual residual_y(const Eigen::MatrixXd& a, const Eigen::MatrixXd& y,
                        const Eigen::MatrixXd& q, const Eigen::MatrixXd& k);

/// Hamiltonian [A, -S; -Q, -A^T].
Eigen::MatrixXd hamiltonian(const Eigen::MatrixXd& a, const Eigen::MatrixXd& s,
                            const Eigen::MatrixXd& q);

/// stable_ordered_schur() computed in the storage of `m` (moved from: no copy of the 2n x 2n
/// matrix). On LAPACK's info = n + 2 it reports distance 0 with the Schur form LAPACK returned
/// rather than recomputing an unordered one (the caller refuses the case either way).
OrderedSchur stable_ordered_schur_in_place(Eigen::MatrixXd&& m);

/// Stabilisability of (A, B) and (optionally) detectability of (A, Q); throws the toolkit's
/// error naming the failing mode.
void require_stabilisable(const char* ref, const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                          double rank_tol, double stability_tol);
void require_detectable(const char* ref, const Eigen::MatrixXd& a, const Eigen::MatrixXd& q,
                        double rank_tol, double stability_tol);

} // namespace walters::control::detail
