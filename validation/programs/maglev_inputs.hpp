#pragma once
// Inputs of the maglev validation programs: the parameters of the shipped case
// validation/cases/maglev.toml (mostly project choices; each key states its source) and the
// Bryson maxima listed there. The same reading as maglev_modal_control.cpp's load().

#include "maglev_case.hpp"

#include "walters/maglev/maglev_parameters.hpp"

#include <map>
#include <numbers>
#include <string>

namespace maglev_inputs {

struct Setup {
  walters::maglev::MaglevParameters p;
  std::map<std::string, double> v; // every row of the data file, incl. the Bryson maxima
};

inline Setup load() {
  Setup s;
  s.v = walters::cli::maglev_values(walters::cli::load_case(WALTERS_CASES_DIR "/maglev.toml"));
  auto& p = s.p;
  auto g = [&](const char* k) { return s.v.at(k); };
  p.mass = g("mass");
  p.pitch_inertia = g("pitch_inertia");
  p.roll_inertia = g("roll_inertia");
  p.yaw_inertia = g("yaw_inertia");
  p.gravity = g("gravity");
  p.density = g("density");
  p.speed = g("speed");
  p.wing_area = g("wing_area");
  p.wing_arm = g("wing_arm");
  p.roll_arm = g("roll_arm");
  p.lift_slope = g("lift_slope");
  p.body_side_area = g("body_side_area");
  p.body_lift_slope = g("body_lift_slope");
  p.body_arm = g("body_arm");
  p.drag_area = g("drag_area");
  p.magnetic_drag_ratio = g("magnetic_drag_ratio");
  p.reference_speed = g("reference_speed");
  p.nominal_gap = g("nominal_gap");
  p.levitation_exponent = g("levitation_exponent");
  p.coil_cant = g("coil_cant");
  p.coil_arm = g("coil_arm");
  p.propulsion_gap = g("propulsion_gap");
  p.propulsion_exponent = g("propulsion_exponent");
  p.propulsion_arm = g("propulsion_arm");
  p.magnetic_height = g("magnetic_height");
  p.cg_depth = g("cg_depth");
  p.aero_depth = g("aero_depth");
  p.lateral_stiffness = g("lateral_stiffness");
  p.aft_weight_arm = g("aft_weight_arm");
  p.bending_frequency = 2.0 * std::numbers::pi * 1.5;
  return s;
}

} // namespace maglev_inputs
