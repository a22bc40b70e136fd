#pragma once
// The towed body's test inputs from Section 5.2.1: the mass properties, the steady flight and the
// stability derivatives as printed (per unit m or B there, multiplied out here). Inputs only: the
// tests that use them check identities of the model, not the print.
// Units SI (kg, m, s, N, rad).
#include "walters/towed/towed_state_space.hpp"

inline const walters::towed::MassProperties towed_printed_body{50.0, 25.0, 3.2, 1.6, 0.0, 0.0, 0.51};
inline const walters::towed::SteadyFlight towed_printed_flight{100.0, 1470.0, 168.0};

inline walters::towed::StabilityDerivatives towed_printed_derivatives() {
  const double m = 50.0, B = 3.2;
  walters::towed::StabilityDerivatives d;
  d.X_u = -0.84 * m; d.X_w = -0.32 * m; d.Z_u = -0.58 * m; d.Z_w = -3.6 * m; d.Z_delta = 260 * m;
  d.M_w = -19.2 * B; d.M_q = -32.5 * B; d.M_delta = 3100 * B; d.M_nu = 23.6 * B; d.M_eta = 676 * B;
  d.M_xi = 329 * B; d.M_Aw = -31.0 * B; d.M_Aq = -23.6 * B; d.M_Adelta = 3100 * B;
  d.M_Anu = 23.6 * B; d.M_Axi = -329 * B;
  return d;
}
