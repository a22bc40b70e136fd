#pragma once
// The towed vehicle the benchmarks time: the thesis's body, rings and flight condition of
// Section 5.2.1 (as validation/cases/towed.toml), spring k = 2742 N m.
#include "walters/towed/modal_control.hpp"

namespace towed_benchmark {
namespace tw = walters::towed;
inline const tw::MassProperties body{50.0, 25.0, 3.2, 1.6, 0.0, 0.0, 0.51};
inline const tw::RingWingGeometry geometry{0.32, 0.25, 0.76, 0.52, 0.40, 0.76};
inline const tw::FlightCondition flight{1.0, 100.0, 1470.0, 0.02};

/// The state space at k = 2742 N m.
inline tw::StateSpace model() {
  const auto a = tw::stability_derivatives(geometry, flight, -0.6495);
  return tw::towed_state_space(body, {100.0, 1470.0, a.D_v}, a.d, 2742.0);
}
} // namespace towed_benchmark
