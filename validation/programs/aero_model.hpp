#pragma once
// The `aero.model` option of the vehicle studies: which lift-curve slopes build the Magneplane's
// state space and the towed body's derivatives.
//   empirical       the thesis's: C_La = 4 lumped (Section 5.1.1), rings by Eq. (3.59);
//   lifting-line    C_La scaled by the four-station lifting line of Section 3.2.1 over Eq. (3.1)
//                   (area-weighted Table 5.1 slopes); rings by Eq. (3.59), the thesis's ring model;
//   vortex-lattice  C_La scaled by the planform lattice over Eq. (3.1); rings by the ring lattice.
// The scaling and the panel counts: maglev_slope_models.hpp, derivations/aero_models.md.

#include "maglev_slope_models.hpp"
#include "towed_inputs.hpp"

#include "walters/annular/lifting_line.hpp"
#include "walters/annular/vortex_ring_lattice.hpp"
#include "walters/maglev/maglev_parameters.hpp"
#include "walters/towed/derivatives.hpp"

#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>

namespace aero_model {

/// The aerodynamic model (`aero.model`).
enum class Model { empirical, lifting_line, vortex_lattice };

/// The options of the model; the ring lattice's panels are used by `vortex_lattice` only.
struct Options {
  Model model = Model::empirical;
  int ring_chordwise = 12; ///< chordwise panels of the ring lattice, 1 ... 32
  int ring_round = 96;     ///< facets round the ring, 8 ... 256, a multiple of 4
};

inline std::size_t index(Model m) {
  switch (m) {
  case Model::empirical: return 0;
  case Model::lifting_line: return 1;
  case Model::vortex_lattice: return 2;
  }
  throw std::invalid_argument("aero.model: not one of empirical, lifting-line, vortex-lattice (enum value " +
                              std::to_string(static_cast<int>(m)) + ")");
}

/// The option's text: "empirical", "lifting-line" or "vortex-lattice".
inline const std::string& name(Model m) { return slope_models::names[index(m)]; }

/// Reads `aero.model` from its text; throws std::invalid_argument naming the option otherwise.
inline Model parse(const std::string& text) {
  for (Model m : {Model::empirical, Model::lifting_line, Model::vortex_lattice})
    if (text == name(m)) return m;
  throw std::invalid_argument("aero.model: must be empirical, lifting-line or vortex-lattice, got '" + text + "'");
}

/// Checks every field; throws std::invalid_argument naming the field, the rule and the value.
inline void validate(const Options& o) {
  (void)index(o.model);
  if (o.ring_chordwise < 1 || o.ring_chordwise > 32)
    throw std::invalid_argument("aero.ring_chordwise: must be 1 ... 32, got " + std::to_string(o.ring_chordwise));
  if (o.ring_round < 8 || o.ring_round > 256 || o.ring_round % 4 != 0)
    throw std::invalid_argument("aero.ring_round: must be 8 ... 256 and a multiple of 4, got " + std::to_string(o.ring_round));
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

/// The aft and fore ring slopes (per rad, on their reference areas) under the model.
struct RingSlopes {
  double aft{}, fore{};
};
inline RingSlopes ring_slopes(const towed_inputs::Inputs& in, const Options& o) {
  validate(o);
  const double ar_aft = 2.0 * in.geometry.R / in.geometry.c, ar_fore = 2.0 * in.geometry.R_F / in.geometry.c_F;
  if (o.model != Model::vortex_lattice)
    return {walters::annular::lifting_line_lift_curve_slope(ar_aft), walters::annular::lifting_line_lift_curve_slope(ar_fore)};
  namespace an = walters::annular;
  return {an::solve_vortex_ring_lattice(ar_aft, o.ring_chordwise, o.ring_round).lift_curve_slope,
          an::solve_vortex_ring_lattice(ar_fore, o.ring_chordwise, o.ring_round).lift_curve_slope};
}

/// The towed body's Section 3.3.1 derivatives under the model; the empirical and lifting-line
/// models are the thesis's own (Eq. (3.59) slopes, polar K = 1/(pi A)).
inline walters::towed::TowedAerodynamics towed_derivatives(const towed_inputs::Inputs& in, const Options& o) {
  validate(o);
  if (o.model != Model::vortex_lattice) return walters::towed::stability_derivatives(in.geometry, in.flight, towed_inputs::dCm_dxi());
  const RingSlopes s = ring_slopes(in, o);
  return walters::towed::stability_derivatives(in.geometry, in.flight, s.aft, s.fore, towed_inputs::dCm_dxi(),
                                               walters::towed::polar_induced_drag_factor(2.0 * in.geometry.R / in.geometry.c));
}

} // namespace aero_model
