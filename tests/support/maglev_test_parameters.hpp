#pragma once
// A round-number parameter set for the maglev unit tests, the derivation checks and the
// argument battery (not the audit's set: they check identities that hold for any parameters).
// Units ft, slug, s, lbf, rad.
#include "walters/maglev/maglev_parameters.hpp"

#include <numbers>

inline walters::maglev::MaglevParameters maglev_test_parameters() {
  walters::maglev::MaglevParameters p;
  p.mass = 2000;
  p.pitch_inertia = 2.0e6;
  p.roll_inertia = 5.0e4;
  p.yaw_inertia = 2.0e6;
  p.gravity = 32.0;
  p.density = 0.0024;
  p.speed = 500;
  p.wing_area = 20;
  p.wing_arm = 160;
  p.roll_arm = 3;
  p.lift_slope = 4;
  p.body_side_area = 1000;
  p.body_lift_slope = 0.5;
  p.body_arm = 2;
  p.drag_area = 15;
  p.magnetic_drag_ratio = 0.02;
  p.reference_speed = 500;
  p.nominal_gap = 0.5;
  p.levitation_exponent = 1.5;
  p.coil_cant = std::numbers::pi / 6.0;
  p.coil_arm = 40;
  p.propulsion_gap = 0.5;
  p.propulsion_exponent = 1.0;
  p.propulsion_arm = 35;
  p.magnetic_height = 5;
  p.cg_depth = 1;
  p.aero_depth = 0.5;
  p.lateral_stiffness = 1.0e5;
  p.bending_frequency = 2.0 * std::numbers::pi * 1.5;
  p.aft_weight_arm = 40;
  return p;
}
