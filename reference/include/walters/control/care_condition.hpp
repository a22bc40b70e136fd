#pragma once
/// \file
/// \brief Condition estimate of the CARE: how much the computed \f$K\f$ may differ from the
///        exact one, given its relative residual.
///
/// To first order a perturbation of the data gives
/// \f$\Omega(\delta K) = \delta Q + \delta A^TK + K\delta A - K\,\delta S\,K\f$ with the Lyapunov
/// operator \f$\Omega(X) = (A-SK)^TX + X(A-SK)\f$, \f$S = BR^{-1}B^T\f$. With normwise relative
/// perturbations \f$\eta\f$ this bounds the relative change of \f$K\f$ by \f$\kappa\,\eta\f$,
/// \f[ \kappa = \|\Omega^{-1}\|\,\frac{\|Q\|_F + 2\|A\|_F\|K\|_F + \|S\|_F\|K\|_F^2}{\|K\|_F}, \f]
/// and, since the residual is \f$\Omega(\delta K)\f$ to first order, a computed solution with
/// relative residual \f$\rho\f$ (care_relative_residual()) is within about \f$\kappa\rho\f$ of
/// the exact one. \f$\|\Omega^{-1}\|\f$ (Frobenius-induced) is estimated by a few power
/// iterations on \f$\Omega^{-*}\Omega^{-1}\f$ (a lower bound, usually within a small factor).
/// Tests: tests/control/test_care_properties.cpp.

#include <Eigen/Dense>

namespace walters::control {

/// Relative condition estimate \f$\kappa\f$ of the CARE at its stabilising solution \f$K\f$
/// (see the file description).
///
/// \thesiseq{3.3.3-care}
///
/// \param a \f$A\f$. \param b \f$B\f$. \param q \f$Q\f$. \param r \f$R\f$ (as solve_care()).
/// \param k the stabilising solution (\f$n\times n\f$, \f$A - SK\f$ Hurwitz, \f$K \ne 0\f$).
/// \param iterations power iterations (\f$\ge 1\f$; 4 are usually plenty).
/// \return \f$\kappa \ge 0\f$ (dimensionless).
/// \throws dimension_error, non_finite_error, r_not_positive_definite_error,
///         q_not_symmetric_error; convergence_error when \f$A - SK\f$ is not Hurwitz (`K` not
///         stabilising) or (nearly) singular in the Lyapunov sense; walters::domain_error when \f$K = 0\f$ or `iterations` < 1.
[[nodiscard]] double care_condition_estimate(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                                             const Eigen::MatrixXd& q, const Eigen::MatrixXd& r,
                                             const Eigen::MatrixXd& k, int iterations = 4);

} // namespace walters::control
