#pragma once
/// \file
/// \brief Non-planar vortex lattice: flat trapezoidal surfaces placed anywhere in space, joined
///        or not (beyond the thesis: the joined box wing of Section 5.1, whose members the thesis
///        treats separately, Section 3.2.1).
///
/// Each surface is a flat trapezoid whose chords run along the free stream (+x). It is cut into
/// strips along its span and panels along its chord; each panel carries a horseshoe vortex with
/// its bound segment on the panel's quarter-chord line and trailing legs to +infinity along +x;
/// the normal velocity vanishes at each panel's three-quarter-chord point (mid-strip). No
/// symmetry is assumed: an image (a wall, a mirror half) is given as a surface of its own.
/// Small-angle, linear, inviscid. Method and validation: \ref derivation_nonplanar_lattice.

#include <Eigen/Dense>

#include <vector>

namespace walters::aero {

/// How the strip edges are spaced along a surface's span, from root (t = 0) to tip (t = 1).
enum class StripSpacing {
  uniform,            ///< \f$t_k = k/n\f$
  cosine_at_tip,      ///< \f$t_k = \sin(k\pi/2n)\f$, clustered at the tip (SpanwiseSpacing::cosine)
  cosine_at_both_ends ///< \f$t_k = (1-\cos(k\pi/n))/2\f$, clustered at root and tip
};

/// One flat trapezoidal surface (lengths in any one unit, the same for all surfaces).
struct LatticeSurface {
  Eigen::Vector3d root_leading_edge; ///< leading edge of the root chord
  Eigen::Vector3d tip_leading_edge;  ///< leading edge of the tip chord; root to tip must not be parallel to x
  double root_chord{};               ///< \f$c_r > 0\f$, along +x
  double tip_chord{};                ///< \f$c_t \ge 0\f$, along +x
  int chordwise{1};                  ///< panels along the chord, 1 ... 64
  int spanwise{1};                   ///< strips along the span, 1 ... 256
  StripSpacing spacing{StripSpacing::cosine_at_both_ends}; ///< strip spacing along the span
};

/// Solution for one onset flow. Forces are divided by the dynamic pressure q and the onset is
/// per unit free-stream speed, so a force is an area (unit²) and a moment a volume (unit³); all
/// results are linear in the onset.
struct NonplanarLatticeResult {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();    ///< total \f$\mathbf F/q\f$
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();   ///< total \f$\mathbf M/q\f$ about the origin
  std::vector<Eigen::Vector3d> surface_force;         ///< \f$\mathbf F/q\f$ of each surface, in input order
  std::vector<Eigen::Vector3d> surface_centre;        ///< each surface's centre of pressure (its bound segments' midpoints weighted by their force along the surface's force); NaN-free, the surface's centroid of panels when it carries no force
  Eigen::VectorXd circulation;                        ///< \f$\Gamma/V\f$ of each panel: surface by surface, strip by strip (root first), chordwise inner
  int panels{};                                       ///< panels in all
};

/// Solves the lattice of the surfaces for the onset velocity (the perturbation of the free
/// stream \f$V\hat{\mathbf x}\f$, divided by V: \f$(0,0,\alpha)\f$ for an incidence α, \f$(0,v/V,0)\f$
/// for a side wind v along +y). Forces by Kutta–Joukowski on the bound segments in the free stream,
/// \f$\mathbf F_j/q = 2\Gamma_j/V\,\hat{\mathbf x}\times\mathbf l_j\f$. The influence matrix is
/// solved by Eigen::PartialPivLU. Beyond the thesis (no thesis equation).
///
/// \param surfaces at least one, at most 2304 panels in all (the cost bound); \param onset finite.
/// \throws walters::domain_error naming "non-planar VLM", the surface (`surfaces[i].field`), the
/// rule and the value: non-finite points, chords out of range, panel counts out of range, a span
/// parallel to the free stream, or a singular influence matrix (overlapping surfaces).
/// \see Katz & Plotkin, *Low-Speed Aerodynamics* (2001), Sec. 12.3; Bertin & Smith,
///      *Aerodynamics for Engineers*, Ch. 7.
[[nodiscard]] NonplanarLatticeResult nonplanar_lattice(const std::vector<LatticeSurface>& surfaces,
                                                       const Eigen::Vector3d& onset);

} // namespace walters::aero
