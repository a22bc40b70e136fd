#pragma once
// The aerodynamic model of the vehicle studies (`aero.model = "empirical" | "lifting-line" |
// "vortex-lattice"`, Section 6.2's first recommendation), evaluated for a user's own geometry:
// the slopes and centres of pressure of rings (towed vehicle) and planforms (Magneplane
// surfaces) under each model, the towed derivatives built from them, and the Magneplane's lumped
// lift-curve slope scaled by its surfaces. Shared by the `walters` command and the validation
// programs. Method and choices: derivations/aero_models.md.
//
//   empirical       the thesis's models: planforms by Eq. (3.1), rings by Eq. (3.59), each
//                   ring's lift at the arms l, l_F of Section 5.2.1, read as reaching the ring's
//                   quarter chord, where its lifting line puts the lift (Sections 3.2.1, 3.2.2);
//   lifting-line    planforms by the four-station lifting line of Section 3.2.1 (lift location
//                   Eq. (3.9)); rings as empirical (Eq. (3.59) is the thesis's ring lifting line);
//   vortex-lattice  planforms by walters::aero::vortex_lattice, rings by
//                   walters::annular::solve_vortex_ring_lattice, slopes and centres of pressure.

#include "walters/towed/derivatives.hpp"

#include <string>
#include <vector>

namespace walters::cli {

/// The aerodynamic model (`aero.model`).
enum class AeroModel { empirical, lifting_line, vortex_lattice };

/// "empirical", "lifting-line", "vortex-lattice", in enum order.
const std::vector<std::string>& aero_model_names();
/// The text of a model; throws std::invalid_argument naming aero.model for a value out of range.
const std::string& aero_model_name(AeroModel m);
/// Reads aero.model from its text; throws std::invalid_argument naming aero.model otherwise.
AeroModel parse_aero_model(const std::string& text);

/// Panels of the ring lattice (`aero.ring_lattice.*`).
struct RingPanels {
  int chordwise = 12; ///< along the chord, 1 ... 24
  int round = 96;     ///< facets round the ring, 8 ... 192, a multiple of 4
};
/// Checks the counts (and chordwise x round <= 2304, the cost bound); throws std::invalid_argument
/// naming aero.ring_lattice.chordwise or .round, the rule and the value.
void validate(const RingPanels& p);
/// The next coarser lattice for the convergence check: half the counts (round kept a multiple of
/// 4, at least 8; chordwise at least 1).
RingPanels coarser(const RingPanels& p);

/// One ring under a model: lift-curve slope per rad on S = 2 r c and the chordwise centre of
/// pressure x_cp/c from the leading edge; for the lattice also the coarser lattice's values.
struct RingAero {
  double slope{}, centre{};
  bool lattice = false;
  RingPanels panels, coarse;
  double coarse_slope{}, coarse_centre{};
};
/// The ring of aspect ratio 2r/c under the model (lattices cached per process by AR and panels).
/// empirical and lifting-line: Eq. (3.59), lift at the quarter chord (x_cp/c = 1/4, the lifting line's).
/// \throws walters::domain_error (Eq. (3.59), Section 3.2.2) or std::invalid_argument (panels).
RingAero ring_aero(double aspect_ratio, AeroModel m, const RingPanels& panels);

/// The towed vehicle's aerodynamics under a model: the Section 3.3.1 derivatives with the
/// model's ring slopes, and each ring's lift at its centre of pressure. The printed arms l, l_F
/// are those of the thesis's lift, at the quarter chord of its lifting line; the lift arms
/// l' = l + (x_cp/c - 1/4) c (aft) and l_F' = l_F - (x_cp,F/c_F - 1/4) c_F (fore) replace l and
/// l_F in every lift term (M_w, M_q, M_delta, M_nu, M_Aw, M_Aq, M_Adelta, M_Anu); the control
/// derivatives M_eta, M_xi, M_Axi keep the printed arms (a flap's lift does not act at the
/// incidence centre of pressure). empirical: exactly walters::towed::stability_derivatives().
struct TowedModel {
  towed::TowedAerodynamics aero;
  RingAero aft, fore;
  double arm_aft{}, arm_fore{}; ///< lift arms used, m
};
/// `arm_reference` is where the printed arms reach, x/c from the leading edge, in [0, 1] (the
/// quarter chord; 0.5 reads them as reaching the mid-chord), used by the lattice only.
/// \throws walters::domain_error (Section 3.3.1) or std::invalid_argument naming aero.model when a
/// lift arm at the centre of pressure is not positive or arm_reference is outside [0, 1].
TowedModel towed_model(const towed::RingWingGeometry& g, const towed::FlightCondition& f, double dCm_dxi, AeroModel m,
                       const RingPanels& panels, double arm_reference = 0.25);

/// A Magneplane surface as Table 5.1 gives it (feet): chords, spanwise length, mounting.
struct Planform {
  std::string name;
  double root_chord{}, tip_chord{}, span{};
  bool half = true; ///< a panel on a wall reflected about its root; false: a free wing of span `span`
};

/// Panels of the planform lattice (`aero.vortex_lattice.*`) on each half wing.
struct LatticePanels {
  int chordwise = 24; ///< 2 ... 32
  int spanwise = 24;  ///< 2 ... 32
};
/// Checks the counts; throws std::invalid_argument naming aero.vortex_lattice.chordwise or
/// .spanwise, the rule and the value.
void validate(const LatticePanels& p);

/// One surface under every model. The lattice value is the first-order extrapolation to zero
/// panel size from the lattices at the case's counts and at half of them, 2 L(N) - L(N/2), for
/// the slope and both centres of pressure; `lattice_fine` is L(N) (its change from the
/// extrapolation is the convergence measure).
struct PlanformAero {
  double area{}, aspect_ratio{};
  double slope_eq3_1{};                         ///< Eq. (3.1), m0 = 2 pi
  double slope_lifting_line{}, y0_lifting_line{}; ///< four stations; y0/s by Eq. (3.9) (0 for a full wing)
  double slope_lattice{}, y_cp_lattice{}, x_cp_lattice{}; ///< extrapolated; y_cp/s (0 for a full wing), x_cp/c_local
  double slope_lattice_fine{}, y_cp_lattice_fine{};
  [[nodiscard]] double slope(AeroModel m) const;   ///< Eq. (3.1), lifting line or lattice
  [[nodiscard]] double y0_over_s(AeroModel m) const; ///< lifting line for empirical (Table 5.1's column), else the model's
};
/// \throws walters::domain_error (Table 5.1, Eqs. (3.1), (3.13), "VLM") or std::invalid_argument.
PlanformAero planform_aero(const Planform& p, const LatticePanels& panels);

/// The factor on a lumped C_La under the model: sum_n S_n a_n(model) / sum_n S_n a_n(Eq. (3.1))
/// over the surfaces (1 for empirical). \throws std::invalid_argument for no surfaces.
double lumped_slope_scale(const std::vector<PlanformAero>& surfaces, AeroModel m);

} // namespace walters::cli
