#pragma once
// The aero section of the maglev case (`aero.model`, the lattice's panels and the vehicle's
// surfaces `[aero.surfaces.NAME]`): the Magneplane simulation's lumped C_La (Section 5.1.1)
// scaled by the area-weighted slopes of the case's own surfaces under the model, and the
// surfaces' slopes and centres of pressure for result.json and report.md.

#include "case.hpp"
#include "lifting_surfaces.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace walters::cli {

/// The keys of the aero section (appended to the maglev schema).
std::vector<Key> maglev_aero_keys();
/// Cross-key rules: surfaces present when the model needs them, tip chord <= root chord.
std::vector<std::string> maglev_aero_checks(const Case& c);

struct MaglevAero {
  AeroModel model = AeroModel::empirical;
  double scale = 1.0;               ///< factor on vehicle.lift_slope_per_rad
  nlohmann::ordered_json json;      ///< result.json's aero_model
  std::string markdown;             ///< report.md section
};
/// The model of the case (the surfaces are evaluated only when the model is not empirical).
MaglevAero maglev_aero(const Case& c, double lumped_slope);

} // namespace walters::cli
