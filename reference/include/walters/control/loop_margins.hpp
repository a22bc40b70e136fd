#pragma once
/// \file
/// \brief Per-channel gain and phase margins of a multivariable loop \f$\mathcal L(s)\f$
///        closed by negative feedback, found by eigenvalue tests of the perturbed closed loop
///        (no frequency grid): the comparison measure of the LQR, LQG, LTR and
///        \f$H_\infty\f$ designs at the plant input.
///
/// Channel \f$i\f$ is perturbed by a gain \f$k\f$ (real) or \f$e^{-j\phi}\f$ (phase) with the
/// other channels closed: \f$A_i(k) = A - B_{\neq i}C_{\neq i} - k\,b_ic_i\f$. The stable
/// interval of \f$k\f$ around 1 and the smallest destabilising \f$|\phi|\f$ are located by a
/// scan (241 gains from \f$10^{-6}\f$ to \f$10^{6}\f$, phases in steps of 0.5°) and refined by
/// bisection to \f$10^{-10}\f$ relative; a stability window narrower than a scan step can be
/// missed. Derivation: \ref derivation_robust_control. Tests: tests/control/test_lqg.cpp.

#include "walters/control/state_space.hpp"

#include <vector>

namespace walters::control {

/// Margins of one input channel.
struct LoopChannelMargins {
  double gain_lower = 0.0;       ///< smallest stable gain factor (0 when stable down to 0)
  double gain_upper = 0.0;       ///< largest stable gain factor (\f$\infty\f$ beyond \f$10^6\f$)
  double phase_margin_deg = 0.0; ///< smallest destabilising phase, degrees (\f$\infty\f$ if none)
  /// Frequency (rad/s) at which the loop crosses the imaginary axis at `gain_upper`: the phase
  /// crossover of the upper gain margin (\f$\infty\f$ when `gain_upper` is; 0 for a real
  /// crossing, read as 0 below \f$10^{-8}\f$ times the norm of the perturbed state matrix).
  double gain_upper_frequency = 0.0;
  /// Frequency (rad/s) of the crossing at `gain_lower` (\f$\infty\f$ when stable down to 0).
  double gain_lower_frequency = 0.0;
  /// Frequency (rad/s) of the crossing at `phase_margin_deg`: the gain crossover
  /// \f$|\mathcal L_i(j\omega)| = 1\f$ of the channel (\f$\infty\f$ when no phase destabilises).
  double phase_margin_frequency = 0.0;
};

/// Margins of all channels. Section 6.2 convention (\ref notation).
struct LoopMargins {
  std::vector<LoopChannelMargins> channels; ///< one per loop input
  double worst_gain_upper = 0.0;            ///< smallest `gain_upper`
  double worst_gain_lower = 0.0;            ///< largest `gain_lower`
  double worst_phase_margin_deg = 0.0;      ///< smallest `phase_margin_deg`
};

/// Gain and phase margins of the loop \f$\mathcal L = (A, B, C, 0)\f$ (square, \f$m\times m\f$)
/// closed by \f$u = -\mathcal L u\f$.
///
/// \param loop the loop transfer (\f$D = 0\f$; see plant_input_loop()).
/// \return per-channel and worst margins.
/// \throws dimension_error (non-square loop, \f$D \ne 0\f$), non_finite_error,
///         unstable_system_error when the nominal closed loop \f$A - BC\f$ is not Hurwitz.
[[nodiscard]] LoopMargins loop_margins(const StateSpace& loop);

} // namespace walters::control
