#pragma once
// The Magneplane's lumped lift-curve slope under each aerodynamic model (aero.model =
// empirical | lifting-line | vortex-lattice), shared by aero_models.cpp, ride_quality.cpp and
// table_5_models.cpp: the simulation's C_La = 4 (Section 5.1.1) scaled by the ratio of the
// area-weighted Table 5.1 surface slopes under the model to those of Eq. (3.1)
// (walters::cli::lumped_slope_scale). Planforms: unswept quarter-chord line; lattices 12x12 and
// 24x24 per half wing, extrapolated to zero panel size (first order): walters::cli::planform_aero.

#include "audit.hpp"
#include "lifting_surfaces.hpp"
#include "planform_case.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <string>
#include <vector>

namespace slope_models {

inline const std::array<std::string, 3> names{"empirical", "lifting-line", "vortex-lattice"};
inline const std::array<int, 2> planform_levels{12, 24};

struct Scales {
  double scale[3]{};        // C_La multiplier per model (empirical = 1)
  double worst_change = 0;  // largest relative change of a surface slope from the 24x24 lattice
  std::string note;         // each surface's slopes
  std::map<int, std::array<double, 3>> surface_slope; // per rad, by Table 5.1 row n, per model
  std::map<int, walters::cli::PlanformAero> surface;  // every model's slopes and centres, by row n
};

/// The Table 5.1 surfaces of validation/cases/planform.toml, in file order (Table 5.1 row n).
inline std::vector<std::pair<int, walters::cli::Planform>> table_5_1_planforms() {
  const walters::cli::PlanformTable geometry(WALTERS_CASES_DIR "/planform.toml");
  std::vector<std::pair<int, walters::cli::Planform>> out;
  for (std::size_t i = 0; i < geometry.size(); ++i)
    out.push_back({static_cast<int>(geometry.number(i, "n")),
                   {geometry.text(i, "wing"), geometry.number(i, "root_chord_ft"), geometry.number(i, "tip_chord_ft"),
                    geometry.number(i, "span_ft"), geometry.text(i, "mounting") == "half"}});
  return out;
}

inline Scales maglev_slope_scales() {
  const auto fmt = [](double v) { return walters::audit::format_number(v, 4); };
  Scales out;
  std::vector<walters::cli::PlanformAero> all;
  for (const auto& [n, pf] : table_5_1_planforms()) {
    const auto a = walters::cli::planform_aero(pf, {planform_levels[1], planform_levels[1]});
    all.push_back(a);
    out.surface[n] = a;
    out.worst_change = std::max(out.worst_change, std::abs(a.slope_lattice - a.slope_lattice_fine) / a.slope_lattice);
    out.surface_slope[n] = {a.slope_eq3_1, a.slope_lifting_line, a.slope_lattice};
    out.note += pf.name + " AR " + walters::audit::format_number(a.aspect_ratio, 3) + ": Eq. (3.1) " + fmt(a.slope_eq3_1) +
                ", lifting line " + fmt(a.slope_lifting_line) + ", lattice " + fmt(a.slope_lattice) + " (24x24: " +
                fmt(a.slope_lattice_fine) + "); ";
  }
  for (int m = 0; m < 3; ++m) out.scale[m] = walters::cli::lumped_slope_scale(all, static_cast<walters::cli::AeroModel>(m));
  return out;
}

} // namespace slope_models
