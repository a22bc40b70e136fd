#pragma once
// Inputs of the towed-vehicle validation programs (towed_vehicle.cpp, towed_control.cpp):
// the Section 5.2.1 geometry, masses and flight condition of validation/cases/towed.toml,
// and the one input the thesis leaves unstated, the flap moment slope dC_M/dxi.

#include "towed_case.hpp"

#include "walters/towed/derivatives.hpp"

namespace towed_inputs {

struct Inputs {
  walters::towed::RingWingGeometry geometry;
  walters::towed::MassProperties body;
  walters::towed::FlightCondition flight;
  double k_nominal{};
  double k_cases[3]{};
  double flap_chord_ratio{};
};

// The shipped case validation/cases/towed.toml, the same file `walters run` reads.
inline Inputs read() {
  static const walters::cli::TowedCase t =
      walters::cli::towed_case(walters::cli::load_case(WALTERS_CASES_DIR "/towed.toml"));
  if (t.table_k.size() != 3) throw std::runtime_error("towed.toml: flexible_mode_table.k_N_m must list the 3 figure stiffnesses");
  Inputs in;
  in.geometry = t.geometry;
  in.body = t.body;
  in.flight = t.flight;
  in.k_nominal = t.k;
  for (int i = 0; i < 3; ++i) in.k_cases[i] = t.table_k[static_cast<std::size_t>(i)];
  in.flap_chord_ratio = t.flap_chord_ratio;
  return in;
}

// Unstated input: dC_M/dxi of the bending-mode flaps, thin-aerofoil theory for a plain flap of
// the chord ratio bending_flaps.chord_ratio of the case (0.25, a common flap size: -0.6495 per
// rad). The printed M_xi/B = 329 would correspond to -0.660 (E about 0.26); that number is NOT used.
inline double dCm_dxi() { return walters::towed::thin_aerofoil_flap_moment_slope(read().flap_chord_ratio); }

} // namespace towed_inputs
