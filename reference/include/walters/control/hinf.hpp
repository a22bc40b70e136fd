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
/// is brought to \f$D_{12} = [0;\ I]\f$, \f$D_{21} = [0\ \ I]\f$ by orthogonal changes of
/// \f$z\f$ and \f$w\f$ (which keep every norm) and invertible changes of \f$u\f$ and \f$y\f$
/// (which needs full rank); \f$D_{22} \ne 0\f$ is removed by the loop shift
/// \f$K = K_0(I + D_{22}K_0)^{-1}\f$. A \f$\gamma\f$ is attainable iff (Glover and Doyle
/// 1988) \f$\gamma\f$ exceeds the part of \f$D_{11}\f$ no controller reaches,
/// \f$\max(\bar\sigma[D_{1111}\ D_{1112}],\ \bar\sigma[D_{1111};\ D_{1121}])\f$, both
/// Hamiltonians (with the indefinite weights \f$R = D_{1\bullet}^TD_{1\bullet} -
/// \mathrm{diag}(\gamma^2I, 0)\f$ and its dual) have no imaginary-axis eigenvalues, their
/// stabilising solutions \f$X_\infty, Y_\infty \succeq 0\f$ and
/// \f$\rho(X_\infty Y_\infty) < \gamma^2\f$; the central controller is returned (with
/// \f$D_K \ne 0\f$ when \f$D_{11} \ne 0\f$). Every controller is verified: the closed loop
/// is stable and its evaluated \f$H_\infty\f$ norm, which is the reported \f$\gamma\f$, does
/// not exceed the \f$\gamma\f$ it was built for.
/// \see K. Glover and J. C. Doyle, Systems Control Lett. 11 (1988) 167–172; K. Zhou,
///      J. C. Doyle and K. Glover, Robust and Optimal Control (1996), Theorem 17.1.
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

/// The generalised plant of a system whose last `ncon` inputs are the controls \f$u\f$ and
/// whose last `nmeas` outputs are the measurements \f$y\f$ (the partition of MATLAB's and
/// Octave's `hinfsyn(P, nmeas, ncon)`).
///
/// \param sys \f$P\f$ with inputs \f$[w; u]\f$ and outputs \f$[z; y]\f$.
/// \param nmeas number of measurements (\f$1 \le\f$ nmeas \f$<\f$ outputs).
/// \param ncon number of controls (\f$1 \le\f$ ncon \f$<\f$ inputs).
/// \return the nine blocks.
/// \throws dimension_error, non_finite_error.
[[nodiscard]] GeneralizedPlant generalized_plant(const StateSpace& sys, Eigen::Index nmeas,
                                                 Eigen::Index ncon);

/// The generalised plant as one system: inputs \f$[w; u]\f$, outputs \f$[z; y]\f$ (the
/// inverse of generalized_plant(), the plant argument of close_loop()).
///
/// \param plant the nine blocks (shapes as hinf_synthesis() checks them).
/// \return \f$(A, [B_1\ B_2], [C_1; C_2], [D_{11}\ D_{12}; D_{21}\ D_{22}])\f$.
/// \throws dimension_error, non_finite_error.
[[nodiscard]] StateSpace to_state_space(const GeneralizedPlant& plant);

/// Result of hinf_synthesis() and hinf_controller(). Convention of the Section 6.2 toolkit
/// (\ref notation): the controller is \f$u = K(y)\f$, positive feedback, as MATLAB's and
/// Octave's `hinfsyn` return it.
struct HinfResult {
  double gamma = 0.0;                 ///< \f$\|T_{zw}\|_\infty\f$ of the closed loop, evaluated
                                      ///< (hinf_norm() of `closed_loop`; \f$\le\f$ `gamma_bound`)
  StateSpace controller;              ///< \f$u = \text{controller}(y)\f$
  Eigen::VectorXcd closed_loop_poles; ///< eigenvalues of the closed loop
  double gamma_lower = 0.0;           ///< largest \f$\gamma\f$ found to fail an existence condition
                                      ///< (or the \f$D_{11}\f$ bound; 0 if none), \f$\le\f$ `gamma`
  Eigen::MatrixXd X;                  ///< \f$X_\infty\f$ (plant state; \f$u\f$, \f$y\f$ normalised)
  Eigen::MatrixXd Y;                  ///< \f$Y_\infty\f$ (plant state; \f$u\f$, \f$y\f$ normalised)
  int iterations = 0;                 ///< bisection steps
  double gamma_bound = 0.0;           ///< the \f$\gamma\f$ the central controller was built for
  StateSpace closed_loop;             ///< \f$T_{zw}\f$: close_loop() of the plant and `controller`,
                                      ///< state \f$(x, x_K)\f$
};

/// Options of hinf_synthesis().
struct HinfOptions {
  double relative_tolerance = 1e-4; ///< stop when \f$(\gamma_{ub}-\gamma_{lb}) \le\f$ this
                                    ///< \f$\times\,\gamma_{ub}\f$
  double gamma_max = 1e8;           ///< ceiling: no controller is built for a \f$\gamma\f$ above it
  double backoff = 1.0;             ///< controller built at backoff \f$\times\,\gamma_{opt}\f$
                                    ///< (\f$\ge 1\f$, and that product \f$\le\f$ `gamma_max`;
                                    ///< e.g. 1.1 for a suboptimal design)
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

/// hinf_norm() of a StateSpace.
///
/// \param sys \f$(A, B, C, D)\f$ (as hinf_norm()).
/// \return \f$\|G\|_\infty\f$.
/// \throws as hinf_norm() (the messages name `sys.A`, ...).
[[nodiscard]] double hinf_norm(const StateSpace& sys);

/// hinf_norm() with the peak frequency.
///
/// \param sys the system (as hinf_norm()).
/// \return the norm and a frequency where it is attained.
/// \throws as hinf_norm().
[[nodiscard]] HinfNorm hinf_norm_peak(const StateSpace& sys);

/// Central controller of the DGKF conditions at a given \f$\gamma\f$.
///
/// \param plant the generalised plant. \param gamma \f$\gamma > 0\f$.
/// \return the controller, \f$X_\infty\f$, \f$Y_\infty\f$, the closed loop, its poles and
///         its norm.
/// \throws dimension_error, non_finite_error, rank_deficient_error (\f$D_{12}\f$, \f$D_{21}\f$),
///         walters::domain_error (\f$\gamma\f$ not finite and > 0 or so small that
///         \f$1/\gamma^2\f$ overflows),
///         not_stabilisable_error \f$(A, B_2)\f$, not_detectable_error \f$(A, C_2)\f$,
///         gamma_not_attainable_error (a condition fails, or the closed-loop norm exceeds
///         \f$\gamma\f$; the message names it); convergence_error when
///         \f$I + D_{K0}D_{22}\f$ is singular (ill-posed loop).
[[nodiscard]] HinfResult hinf_controller(const GeneralizedPlant& plant, double gamma);

/// Output-feedback \f$H_\infty\f$ synthesis: bisection on \f$\gamma\f$ over the DGKF
/// conditions (hinf_controller()), from \f$\gamma_{lb}\f$ = the \f$D_{11}\f$ bound and the first
/// attainable power of two; each attainable step lowers \f$\gamma_{ub}\f$ to the evaluated
/// closed-loop norm (so a plant with \f$\gamma_{opt} = 0\f$ ends at once).
///
/// \param plant the generalised plant. \param options tolerances.
/// \return \f$\gamma\f$ (the evaluated closed-loop norm: within the tolerance above the
///         optimum, or below backoff \f$\times\f$ that), the controller and the closed loop.
/// \throws as hinf_controller(); gamma_not_attainable_error when no
///         \f$\gamma \le\f$ `gamma_max` is attainable; walters::domain_error for bad options
///         (also backoff \f$\times\,\gamma_{opt} >\f$ `gamma_max`).
[[nodiscard]] HinfResult hinf_synthesis(const GeneralizedPlant& plant,
                                        const HinfOptions& options);

/// hinf_synthesis() with the default HinfOptions.
///
/// \param plant the generalised plant.
/// \return as hinf_synthesis(plant, options).
/// \throws as hinf_synthesis(plant, options).
[[nodiscard]] HinfResult hinf_synthesis(const GeneralizedPlant& plant);

} // namespace walters::control
