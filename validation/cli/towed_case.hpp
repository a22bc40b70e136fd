#pragma once
// The towed-vehicle case (study "towed", validation/cases/towed.toml) as library inputs: used
// by the `walters` command and by the validation programs towed_vehicle and towed_control.

#include "case.hpp"
#include "lifting_surfaces.hpp"

#include "walters/towed/derivatives.hpp"
#include "walters/towed/modal_control.hpp"

#include <vector>

namespace walters::cli {

struct TowedCase {
  towed::RingWingGeometry geometry;
  towed::MassProperties body;
  towed::FlightCondition flight;
  double k{};                       ///< spring stiffness of the model, N m
  double flap_chord_ratio{};        ///< bending-mode flap chord / ring chord (sets dC_M/dxi)
  towed::BrysonMaxima maxima;
  std::vector<double> table_k;      ///< stiffnesses of the flexible-mode table, N m
  double omega_min{}, omega_max{};  ///< gust-response grid, rad/s
  int omega_points{};
  AeroModel aero_model = AeroModel::empirical; ///< aero.model
  RingPanels ring_panels;                      ///< aero.ring_lattice.*
};

TowedCase towed_case(const Case& c);

} // namespace walters::cli
