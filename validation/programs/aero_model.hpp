#pragma once
// The `aero.model` option of the vehicle studies in the validation programs: which lift-curve
// slopes (and centres of pressure) build the Magneplane's state space and the towed body's
// derivatives. The models themselves are those of the `walters` command
// (validation/cli/lifting_surfaces.hpp), evaluated here for the thesis's vehicles:
//   empirical       the thesis's: C_La = 4 lumped (Section 5.1.1), rings by Eq. (3.59), each ring's
//                   lift at the printed arm (the lifting line's quarter chord);
//   lifting-line    C_La scaled by the four-station lifting line of Section 3.2.1 over Eq. (3.1)
//                   (area-weighted Table 5.1 slopes); rings as empirical;
//   vortex-lattice  C_La scaled by the planform lattice over Eq. (3.1); rings by the ring lattice,
//                   each ring's lift at the lattice's centre of pressure.
// The scaling and the panel counts: maglev_slope_models.hpp, derivations/aero_models.md.

#include "maglev_slope_models.hpp"
#include "towed_inputs.hpp"

#include "lifting_surfaces.hpp"

#include "walters/maglev/maglev_parameters.hpp"
#include "walters/towed/derivatives.hpp"

#include <cstddef>
#include <string>

namespace aero_model {

/// The aerodynamic model (`aero.model`).
using Model = walters::cli::AeroModel;

/// The options of the model; the ring lattice's panels are used by `vortex_lattice` only.
struct Options {
  Model model = Model::empirical;
  int ring_chordwise = 12; ///< chordwise panels of the ring lattice (aero.ring_lattice.chordwise)
  int ring_round = 96;     ///< facets round the ring (aero.ring_lattice.round)
};

inline std::size_t index(Model m) {
  (void)walters::cli::aero_model_name(m); // throws for a value out of range
  return static_cast<std::size_t>(m);
}

/// The option's text: "empirical", "lifting-line" or "vortex-lattice".
inline const std::string& name(Model m) { return walters::cli::aero_model_name(m); }

/// Reads `aero.model` from its text; throws std::invalid_argument naming the option otherwise.
inline Model parse(const std::string& text) { return walters::cli::parse_aero_model(text); }

inline walters::cli::RingPanels ring_panels(const Options& o) { return {o.ring_chordwise, o.ring_round}; }

/// Checks every field; throws std::invalid_argument naming the field, the rule and the value.
inline void validate(const Options& o) {
  (void)index(o.model);
  walters::cli::validate(ring_panels(o));
}

/// The factor on the lumped C_La (1 for the empirical model), computed once per run.
inline double maglev_lift_slope_scale(Model m) {
  static const slope_models::Scales scales = slope_models::maglev_slope_scales();
  return scales.scale[index(m)];
}

/// The Magneplane parameters under the model: the lumped C_La scaled (Section 5.1.1's lumping kept).
inline walters::maglev::MaglevParameters maglev_parameters(walters::maglev::MaglevParameters p, const Options& o) {
  validate(o);
  if (o.model != Model::empirical) p.lift_slope *= maglev_lift_slope_scale(o.model);
  return p;
}

/// The towed body under the model: the ring slopes, centres of pressure and lift arms, and the
/// Section 3.3.1 derivatives (walters::cli::towed_model; empirical: the thesis's own).
/// `arm_reference`: where the printed arms reach, x/c from the leading edge (the quarter chord,
/// the lifting line's lift; 0.5 for the sensitivity to the mid-chord reading).
inline walters::cli::TowedModel towed_model(const towed_inputs::Inputs& in, const Options& o, double arm_reference = 0.25) {
  validate(o);
  return walters::cli::towed_model(in.geometry, in.flight, towed_inputs::dCm_dxi(), o.model, ring_panels(o), arm_reference);
}

/// The aft and fore ring slopes (per rad, on their reference areas) under the model.
struct RingSlopes {
  double aft{}, fore{};
};
inline RingSlopes ring_slopes(const towed_inputs::Inputs& in, const Options& o) {
  const auto t = towed_model(in, o);
  return {t.aft.slope, t.fore.slope};
}

/// The towed body's Section 3.3.1 derivatives under the model.
inline walters::towed::TowedAerodynamics towed_derivatives(const towed_inputs::Inputs& in, const Options& o) {
  return towed_model(in, o).aero;
}

} // namespace aero_model
