#pragma once
/// \file
/// \brief A linear time-invariant system \f$\dot x = Ax + Bu,\ y = Cx + Du\f$ as four matrices:
///        the controller type of the observer-based and robust designs (kalman.hpp, lqg.hpp,
///        hinf.hpp) and the operations that connect a plant and a controller.
///
/// Beyond the thesis: its Section 6.2 (Further Work) names output-feedback and robust designs.
/// Derivation: \ref derivation_robust_control. Tests: tests/control/test_lqg.cpp.

#include <Eigen/Dense>

namespace walters::control {

/// \f$\dot x = Ax + Bu,\ y = Cx + Du\f$ with \f$A\f$ \f$n\times n\f$, \f$B\f$ \f$n\times m\f$,
/// \f$C\f$ \f$p\times n\f$, \f$D\f$ \f$p\times m\f$.
struct StateSpace {
  Eigen::MatrixXd A; ///< state matrix
  Eigen::MatrixXd B; ///< input matrix
  Eigen::MatrixXd C; ///< output matrix
  Eigen::MatrixXd D; ///< feedthrough matrix
};

/// Checks the shapes (\f$n \ge 1\f$, \f$m, p \ge 1\f$) and that every entry is finite.
///
/// \param reference the item named in the exception, e.g. "Section 6.2 LQG" (not null, not
///        empty).
/// \param name the argument as the caller knows it, e.g. "controller" (not null, not empty).
/// \param sys the system.
/// \throws dimension_error, non_finite_error; walters::domain_error for a null or empty
///         `reference` or `name`.
void check_state_space(const char* reference, const char* name, const StateSpace& sys);

/// Closed loop of a plant \f$P\f$ (inputs \f$[w; u]\f$, outputs \f$[z; y]\f$) and a controller
/// \f$u = K(y)\f$ (positive feedback convention: the controller output is the plant input).
/// With \f$D_{22}\f$ and \f$D_K\f$ both present the loop is solved through
/// \f$(I - D_{22}D_K)^{-1}\f$.
///
/// \param plant \f$P\f$: \f$B = [B_w\; B_u]\f$, \f$C = [C_z; C_y]\f$, matching \f$D\f$.
/// \param controller \f$K\f$ (\f$m_u\f$ outputs, \f$p_y\f$ inputs; \f$A_K\f$ 0x0 for a static gain).
/// \param inputs_w number of exogenous inputs \f$w\f$ (the leading columns of \f$B\f$).
/// \param outputs_z number of performance outputs \f$z\f$ (the leading rows of \f$C\f$).
/// \return the map \f$w \to z\f$, state \f$(x, x_K)\f$.
/// \throws dimension_error, non_finite_error; convergence_error when \f$I - D_{22}D_K\f$ is
///         singular (ill-posed loop).
[[nodiscard]] StateSpace close_loop(const StateSpace& plant, const StateSpace& controller,
                                    Eigen::Index inputs_w, Eigen::Index outputs_z);

/// The loop broken at the plant input: \f$\mathcal L(s) = -K(s)\,P(s)\f$ for a strictly proper
/// plant \f$P = (A, B, C, 0)\f$ and a controller \f$u = K(y)\f$, so that the loop is closed by
/// \f$u = -\mathcal L u\f$ (negative feedback), as loop_margins() expects. For a state
/// feedback \f$u = -Gx\f$ use \f$(A, B, G, 0)\f$ directly.
///
/// \param plant \f$(A, B, C, D)\f$ with \f$D = 0\f$.
/// \param controller \f$(A_K, B_K, C_K, D_K)\f$ (\f$A_K\f$ 0x0 for a static gain).
/// \return \f$\mathcal L\f$ with state \f$(x, x_K)\f$.
/// \throws dimension_error (also when \f$D \ne 0\f$), non_finite_error.
[[nodiscard]] StateSpace plant_input_loop(const StateSpace& plant, const StateSpace& controller);

/// Eigenvalues of \f$A\f$ of a system.
///
/// \param sys the system (\f$A\f$ square, finite).
/// \return the eigenvalues.
/// \throws dimension_error, non_finite_error.
[[nodiscard]] Eigen::VectorXcd poles(const StateSpace& sys);

/// \f$H_2\f$ norm \f$\sqrt{\operatorname{tr}(C P C^T)}\f$ of a stable, strictly proper system,
/// \f$AP + PA^T + BB^T = 0\f$: the RMS output for unit-intensity white noise at every input.
///
/// \param sys \f$(A, B, C, D)\f$ with \f$A\f$ Hurwitz and \f$D = 0\f$.
/// \return \f$\|G\|_2\f$.
/// \throws dimension_error (also for \f$D \ne 0\f$), non_finite_error, unstable_system_error;
///         walters::domain_error when the norm exceeds the double range.
[[nodiscard]] double h2_norm(const StateSpace& sys);

} // namespace walters::control
