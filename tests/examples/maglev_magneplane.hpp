#pragma once
// The Magneplane parameters of validation/cases/maglev.toml (ft, slug, s, lbf, rad), shared by
// the maglev worked example and its exercises. Section 5.1.1 prints speed, wing arm and area,
// density and lift slope; the rest are the project's stated choices (see the case file).
#include "walters/maglev/maglev_parameters.hpp"

#include <numbers>

namespace walters_examples {

inline walters::maglev::MaglevParameters magneplane() {
  walters::maglev::MaglevParameters p;
  p.speed = 492.2; p.wing_arm = 164.04; p.roll_arm = 3.28; p.wing_area = 21.53; // Section 5.1.1
  p.density = 0.0024; p.lift_slope = 4; p.nominal_gap = 0.5;                     // Sections 5.1.1, 2.1
  p.gravity = 32.174; p.magnetic_height = 5;
  p.mass = 2500; p.pitch_inertia = 2.5e6; p.yaw_inertia = 2.5e6; p.roll_inertia = 6.25e4; // choices
  p.coil_arm = 40; p.aft_weight_arm = 40; p.coil_cant = std::numbers::pi / 6; p.levitation_exponent = 1;
  p.propulsion_gap = 0.5; p.propulsion_exponent = 1; p.propulsion_arm = 40; p.cg_depth = 1; p.aero_depth = 0;
  p.drag_area = 15.7; p.magnetic_drag_ratio = 0.02; p.reference_speed = 492.2; p.lateral_stiffness = 1.6e5;
  p.body_side_area = 1100; p.body_lift_slope = 0.5; p.body_arm = 0;
  p.bending_frequency = 2.0 * std::numbers::pi * 1.5;
  return p;
}

} // namespace walters_examples
