#pragma once
/// \file
/// \brief \f$H_\infty\f$ norm of a stable system (Bruinsma–Steinbuch) and output-feedback
///        \f$H_\infty\f$ synthesis by \f$\gamma\f$-iteration on the two Riccati equations of
///        Doyle, Glover, Khargonekar and Francis (DGKF, 1989).
///
/// Norm: \f$\gamma\f$ is a singular value of \f$G(j\omega)\f$ exactly when
/// \f$j\omega\f$ is an eigenvalue of the Hamiltonian \f$H(\gamma)\f$ of Boyd, Balakrishnan and
/// Kabamba (1989); Bruinsma and Steinbuch (1990) raise a lower bound by evaluating
/// \f$\bar\sigma(G)\f$ at the midpoints of the imaginary-axis eigenvalues of
/// \f$H((1+2\epsilon)\gamma_{lb})\f$ until there are none (quadratic convergence).
///
/// Synthesis: the plant
/// \f$\dot x = Ax + B_1w + B_2u,\ z = C_1x + D_{11}w + D_{12}u,\ y = C_2x + D_{21}w + D_{22}u\f$
/// is scaled to \f$D_{12}^TD_{12} = I\f$, \f$D_{21}D_{21}^T = I\f$ (which needs full rank);
/// cross terms \f$D_{12}^TC_1\f$, \f$B_1D_{21}^T\f$ are kept in the Riccati equations;
/// \f$D_{22} \ne 0\f$ is removed by the loop shift \f$K = K_0(I + D_{22}K_0)^{-1}\f$;
/// \f$D_{11}\f$ must be zero. A \f$\gamma\f$ is attainable iff both Hamiltonians have no
/// imaginary-axis eigenvalues, their stabilising solutions \f$X_\infty, Y_\infty \succeq 0\f$
/// and \f$\rho(X_\infty Y_\infty) < \gamma^2\f$; the central controller is returned.
/// Beyond the thesis (Section 6.2). Derivation: \ref derivation_robust_control. Tests:
/// tests/control/test_hinf.cpp.

#include "walters/control/state_space.hpp"

#include <Eigen/Dense>

namespace walters::control {

/// Generalised plant of \f$H_\infty\f$ synthesis (see the file description).
/// \f$\dot x = Ax + B_1 w + B_2 u,\; z = C_1 x + D_{11} w + D_{12} u,\;
/// y = C_2 x + D_{21} w + D_{22} u\f$: \f$w\f$ disturbances, \f$u\f$ controls, \f$z\f$
/// penalised outputs, \f$y\f$ measurements.
struct GeneralizedPlant {
  Eigen::MatrixXd A;   ///< state matrix, n x n
  Eigen::MatrixXd B1;  ///< disturbance input, n x (number of w)
  Eigen::MatrixXd B2;  ///< control input, n x (number of u)
  Eigen::MatrixXd C1;  ///< penalised output, (number of z) x n
  Eigen::MatrixXd C2;  ///< measurement, (number of y) x n
  Eigen::MatrixXd D11; ///< feedthrough w to z
  Eigen::MatrixXd D12; ///< feedthrough u to z
  Eigen::MatrixXd D21; ///< feedthrough w to y
  Eigen::MatrixXd D22; ///< feedthrough u to y
};

/// Result of hinf_synthesis() and hinf_controller().
struct HinfResult {
  double gamma = 0.0;                 ///< the \f$\gamma\f$ the controller achieves (bound)
  StateSpace controller;              ///< \f$u = \text{controller}(y)\f$
  Eigen::VectorXcd closed_loop_poles; ///< eigenvalues of the closed loop
  double gamma_lower = 0.0;           ///< largest \f$\gamma\f$ found not attainable (0 if none)
  Eigen::MatrixXd X;                  ///< \f$X_\infty\f$ (scaled coordinates)
  Eigen::MatrixXd Y;                  ///< \f$Y_\infty\f$ (scaled coordinates)
  int iterations = 0;                 ///< bisection steps
};

/// Options of hinf_synthesis().
struct HinfOptions {
  double relative_tolerance = 1e-4; ///< stop when \f$(\gamma_{ub}-\gamma_{lb}) \le\f$ this
                                    ///< \f$\times\,\gamma_{ub}\f$
  double gamma_max = 1e8;           ///< ceiling of the search
  double backoff = 1.0;             ///< controller built at backoff \f$\times\,\gamma_{opt}\f$
                                    ///< (\f$\ge 1\f$; e.g. 1.1 for a suboptimal design)
  int max_iterations = 200;         ///< bisection steps at most
};

/// \f$\|G\|_\infty = \sup_\omega \bar\sigma(C(j\omega I - A)^{-1}B + D)\f$ and where it is
/// attained.
struct HinfNorm {
  double norm = 0.0;  ///< \f$\|G\|_\infty\f$
  double omega = 0.0; ///< a frequency (rad/s, \f$\ge 0\f$) at which it is attained
};

/// \f$H_\infty\f$ norm of a stable system by the Bruinsma–Steinbuch iteration, relative
/// accuracy \f$2\cdot10^{-10}\f$.
///
/// \param a \f$A\f$ (\f$n\times n\f$, Hurwitz). \param b \f$B\f$ (\f$n\times m\f$).
/// \param c \f$C\f$ (\f$p\times n\f$). \param d \f$D\f$ (\f$p\times m\f$).
/// \return \f$\|G\|_\infty\f$.
/// \throws dimension_error, non_finite_error, unstable_system_error (an eigenvalue of \f$A\f$
///         with \f$\operatorname{Re}\lambda \ge 0\f$), convergence_error; walters::domain_error
///         when the norm exceeds the double range.
/// \see N. A. Bruinsma and M. Steinbuch, Systems Control Lett. 14 (1990) 287–293; S. Boyd,
///      V. Balakrishnan and P. Kabamba, Math. Control Signals Systems 2 (1989) 207–219.
[[nodiscard]] double hinf_norm(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                               const Eigen::MatrixXd& c, const Eigen::MatrixXd& d);

/// hinf_norm() with the peak frequency.
///
/// \param sys the system (as hinf_norm()).
/// \return the norm and a frequency where it is attained.
/// \throws as hinf_norm().
[[nodiscard]] HinfNorm hinf_norm_peak(const StateSpace& sys);

/// Central controller of the DGKF conditions at a given \f$\gamma\f$.
///
/// \param plant the generalised plant. \param gamma \f$\gamma > 0\f$.
/// \return the controller, \f$X_\infty\f$, \f$Y_\infty\f$, the closed-loop poles.
/// \throws dimension_error, non_finite_error, rank_deficient_error (\f$D_{12}\f$, \f$D_{21}\f$),
///         walters::domain_error (\f$D_{11} \ne 0\f$, or \f$\gamma\f$ not finite and > 0 or so
///         small that \f$1/\gamma^2\f$ overflows),
///         not_stabilisable_error \f$(A, B_2)\f$, not_detectable_error \f$(A, C_2)\f$,
///         gamma_not_attainable_error (a DGKF condition fails; the message names it).
[[nodiscard]] HinfResult hinf_controller(const GeneralizedPlant& plant, double gamma);

/// Output-feedback \f$H_\infty\f$ synthesis: bisection on \f$\gamma\f$ over the DGKF
/// conditions (hinf_controller()), from \f$\gamma_{lb} = 0\f$ and the first attainable power
/// of two.
///
/// \param plant the generalised plant. \param options tolerances.
/// \return \f$\gamma\f$ (within the tolerance above the optimum, times the backoff), the
///         controller and the closed-loop poles.
/// \throws as hinf_controller(); gamma_not_attainable_error when no
///         \f$\gamma \le\f$ `gamma_max` is attainable; walters::domain_error for bad options.
[[nodiscard]] HinfResult hinf_synthesis(const GeneralizedPlant& plant,
                                        const HinfOptions& options);

/// hinf_synthesis() with the default HinfOptions.
///
/// \param plant the generalised plant.
/// \return as hinf_synthesis(plant, options).
/// \throws as hinf_synthesis(plant, options).
[[nodiscard]] HinfResult hinf_synthesis(const GeneralizedPlant& plant);

} // namespace walters::control
