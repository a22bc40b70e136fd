#pragma once
// The towed vehicle of Section 5.2.1 (pp. 130-131), inputs as printed (SI units), shared by
// the towed worked examples. The flap moment slope dC_M/dxi is not stated in the thesis:
// thin-aerofoil theory for a quarter-chord flap, the project's documented choice.
#include "walters/towed/derivatives.hpp"
#include "walters/towed/towed_state_space.hpp"

namespace walters_examples::towed_5_2_1 {

inline walters::towed::RingWingGeometry geometry() {
  // fore ring R_F, c_F, l_F; aft ring R, c, l (m)
  return {0.32, 0.25, 0.76, 0.52, 0.40, 0.76};
}
inline walters::towed::MassProperties body() {
  // m, m_A (kg), B, B_A (kg m^2), c1, c2, c3 (m)
  return {50.0, 25.0, 3.2, 1.6, 0.0, 0.0, 0.51};
}
inline walters::towed::FlightCondition flight() {
  // rho (kg/m^3), U0 (m/s), L_v (N), C_D0
  return {1.0, 100.0, 1470.0, 0.02};
}
inline constexpr double k_printed = 2742.0; // spring stiffness, N m/rad (p. 131)

inline walters::towed::TowedAerodynamics aerodynamics() {
  return walters::towed::stability_derivatives(
      geometry(), flight(), walters::towed::thin_aerofoil_flap_moment_slope(0.25));
}
inline walters::towed::StateSpace model(double k = k_printed) {
  const auto a = aerodynamics();
  return walters::towed::towed_state_space(body(), {flight().u0, flight().L_v, a.D_v}, a.d, k);
}

} // namespace walters_examples::towed_5_2_1
