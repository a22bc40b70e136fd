#pragma once
/// \file
/// \brief Steady-state Kalman(–Bucy) filter for \f$\dot x = Ax + Bu + Gw,\ y = Cx + v\f$ with
///        white noises \f$E[w(t)w(\tau)^T] = W\delta(t-\tau)\f$,
///        \f$E[v(t)v(\tau)^T] = V\delta(t-\tau)\f$, uncorrelated.
///
/// The error covariance \f$P\f$ is the stabilising solution of the filter Riccati equation
/// \f$AP + PA^T + GWG^T - PC^TV^{-1}CP = 0\f$, which is the CARE of Section 3.3.3 for the dual
/// data \f$(A^T, C^T, GWG^T, V)\f$; it is solved by solve_care(). Gain \f$L = PC^TV^{-1}\f$,
/// estimator \f$\dot{\hat x} = A\hat x + Bu + L(y - C\hat x)\f$.
/// Beyond the thesis (Section 6.2, Further Work). Derivation: \ref derivation_robust_control.
/// Tests: tests/control/test_kalman.cpp.

#include <Eigen/Dense>

namespace walters::control {

/// Result of kalman(). Section 6.2 convention (\ref notation): `L` the gain, `P` the Riccati
/// solution.
struct KalmanResult {
  Eigen::MatrixXd L;                 ///< filter gain \f$L = PC^TV^{-1}\f$ (\f$n\times p\f$)
  Eigen::MatrixXd P;                 ///< steady error covariance (symmetric, \f$\succeq 0\f$)
  Eigen::VectorXcd estimator_poles;  ///< eigenvalues of \f$A - LC\f$ (open left half plane)
  double relative_residual = 0.0;    ///< relative residual of the dual CARE
};

/// Steady-state Kalman filter.
///
/// \param a \f$A\f$ (\f$n\times n\f$). \param g \f$G\f$ (\f$n\times q\f$).
/// \param c \f$C\f$ (\f$p\times n\f$), \f$(A, C)\f$ detectable.
/// \param w process-noise intensity \f$W\f$ (\f$q\times q\f$, symmetric \f$\succeq 0\f$).
/// \param v measurement-noise intensity \f$V\f$ (\f$p\times p\f$, symmetric \f$\succ 0\f$).
/// \return \f$L\f$, \f$P\f$, the estimator poles.
/// \throws dimension_error, non_finite_error, covariance_error (\f$V\f$ or \f$W\f$),
///         not_detectable_error (\f$(A, C)\f$), and what solve_care() throws
///         (imaginary_axis_error when a mode on the imaginary axis is neither observed nor
///         excited, convergence_error); walters::domain_error when
///         \f$GWG^T\f$ overflows.
[[nodiscard]] KalmanResult kalman(const Eigen::MatrixXd& a, const Eigen::MatrixXd& g,
                                  const Eigen::MatrixXd& c, const Eigen::MatrixXd& w,
                                  const Eigen::MatrixXd& v);

} // namespace walters::control
