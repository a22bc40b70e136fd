#pragma once
/// \file
/// \brief Response of a linear system to white noise by covariance analysis, passenger
///        accelerations as outputs, series connection of shaping filters, and the RMS response
///        to a periodic input.
///
/// Beyond the thesis: Section 4.2 judges ride quality by Bode plots; these functions give the
/// RMS responses to the modelled disturbances instead. For \f$\dot x = Ax + Bn\f$, \f$y = Cx\f$,
/// \f$E[n(t)n(t')^T] = W\delta(t-t')\f$ and \f$A\f$ Hurwitz, the stationary state covariance
/// solves \f$AX + XA^T + BWB^T = 0\f$ (walters::control::solve_lyapunov()). Derivation:
/// \ref derivation_ride_quality. Tests: tests/ride/test_covariance.cpp.

#include "walters/control/state_space.hpp"

#include <vector>

namespace walters::ride {

/// Stationary covariances and RMS values.
struct CovarianceResponse {
  Eigen::MatrixXd state;  ///< \f$X\f$, state covariance
  Eigen::MatrixXd output; ///< \f$CXC^T\f$, output covariance
  Eigen::VectorXd rms;    ///< \f$\sqrt{\operatorname{diag}(CXC^T)}\f$
};

/// Stationary response to white noise of intensity \f$W\f$.
///
/// \param sys \f$(A, B, C, D)\f$ with \f$A\f$ Hurwitz and \f$D = 0\f$ (a feedthrough of white
///        noise has infinite variance).
/// \param intensity \f$W\f$, symmetric, \f$m\times m\f$, positive semidefinite.
/// \return the covariances. \throws walters::domain_error naming "covariance analysis" on a
///         shape, finiteness, stability or \f$D \ne 0\f$ violation.
[[nodiscard]] CovarianceResponse covariance_response(const control::StateSpace& sys,
                                                     const Eigen::MatrixXd& intensity);

/// The second derivative of the positions \f$p = Hx\f$ as outputs:
/// \f$\ddot p = HA^2x + HABu\f$, valid when \f$HB = 0\f$ (positions are not driven directly).
///
/// \param sys \f$(A, B, \cdot, \cdot)\f$. \param positions \f$H\f$, \f$p\times n\f$.
/// \return \f$(A, B, HA^2, HAB)\f$. \throws walters::domain_error naming "covariance analysis"
///         on a shape or finiteness violation or when \f$HB \ne 0\f$.
[[nodiscard]] control::StateSpace acceleration_output(const control::StateSpace& sys,
                                                      const Eigen::MatrixXd& positions);

/// Series connection: `second` driven by the outputs of `first`, state \f$(x_1, x_2)\f$.
///
/// \param first \f$(A_1,B_1,C_1,D_1)\f$. \param second \f$(A_2,B_2,C_2,D_2)\f$ with as many
///        inputs as `first` has outputs (either may have no states).
/// \return the series system: \f$A = [A_1, 0; B_2C_1, A_2]\f$, \f$B = [B_1; B_2D_1]\f$,
///         \f$C = [D_2C_1, C_2]\f$, \f$D = D_2D_1\f$.
/// \throws walters::domain_error naming "covariance analysis" on a shape or finiteness violation.
[[nodiscard]] control::StateSpace cascade(const control::StateSpace& first,
                                          const control::StateSpace& second);

/// RMS of the stationary response of a single-input single-output system to the periodic
/// input \f$u(t) = a\sum_{k\ge1} c_k\cos(k\Omega t)\f$ (the mean \f$c_0\f$ is left out: it is a
/// static offset), \f$y_{rms} = a\sqrt{\sum_k |G(jk\Omega)|^2c_k^2/2}\f$.
///
/// \param sys SISO, \f$A\f$ Hurwitz. \param harmonics \f$c_0..c_K\f$ (e.g. span_deflection_harmonics()).
/// \param amplitude \f$a\f$ (finite). \param fundamental \f$\Omega > 0\f$, rad/s.
/// \return the RMS. \throws walters::domain_error naming "covariance analysis" on bad input.
[[nodiscard]] double periodic_rms(const control::StateSpace& sys, const std::vector<double>& harmonics,
                                  double amplitude, double fundamental);

} // namespace walters::ride
