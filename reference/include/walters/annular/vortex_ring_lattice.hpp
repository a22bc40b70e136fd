#pragma once
/// \file
/// \brief Vortex-ring lattice (lifting-surface) model of a ring wing — beyond the thesis, an
/// independent check of its lifting-line results.
///
/// The cylinder of radius r and chord c is divided into \f$N_x\f$ panels along the chord and
/// \f$N_\theta\f$ flat facets round the circumference. Each panel carries a vortex ring whose
/// front side lies on the panel's quarter-chord line and whose rear side lies a panel length
/// further aft; the trailing-edge rings shed wake rings of equal strength that run straight
/// downstream (linearised, undeflected wake). Flow tangency is imposed at each panel's
/// three-quarter-chord point; the lift follows from the Kutta–Joukowski force on the
/// circumferential bound segments, the induced drag from the Trefftz plane. Linear in \f$\alpha\f$: the result is a lift-curve slope.
/// With \f$N_x = 1\f$ this is Weissinger's three-quarter-chord lifting line for the ring.
/// Tests: tests/annular/test_vortex_ring_lattice.cpp.

namespace walters::annular {

/// Result of one lattice solution.
struct RingLatticeSolution {
  int chordwise{};        ///< \f$N_x\f$
  int circumferential{};  ///< \f$N_\theta\f$
  double lift_curve_slope{}; ///< \f$C_{L\alpha}\f$ per radian on \f$S = 2rc\f$
  double side_to_lift_ratio{}; ///< side force over lift, a symmetry diagnostic (zero to round-off)
  /// \f$k = C_{D_i}/C_L^2\f$ from the Trefftz plane: the trailing vortex lines at the facet
  /// edges, taken as infinite two-dimensional vortices, induce \f$\mathbf v_j\f$ at the facet
  /// midpoints, and \f$D_i = -\tfrac{\rho}{2}\sum_j G_j\ell_j\,\mathbf v_j\cdot\mathbf n_{L,j}\f$
  /// (\f$G_j\f$ the strip circulation, \f$\ell_j\f$ the facet width, \f$\mathbf n_{L,j}\f$ the
  /// direction of its lift). Munk's minimum for a ring is \f$1/(2\pi AR)\f$.
  double induced_drag_factor{};
  /// Chordwise centre of pressure \f$x_{cp}/c\f$ from the leading edge: the first moment of the
  /// lift of the circumferential bound segments (at each panel's quarter chord) over the lift.
  /// One chordwise panel puts it at 1/4 exactly; in the two-dimensional limit (large AR) it tends
  /// to the thin-aerofoil quarter chord.
  double chordwise_centre{};
};

/// Solves the vortex-ring lattice of a ring wing of aspect ratio \f$AR = 2r/c\f$.
///
/// \thesiseq{3.2.2-weissinger}
///
/// \param aspect_ratio \f$AR > 0\f$.
/// \param chordwise panels along the chord, 1 … 32.
/// \param circumferential facets round the ring, 8 … 256, a multiple of 4 (keeps the
///        lattice symmetric about both planes).
/// \return slope, centre of pressure, induced-drag factor and a symmetry diagnostic.
/// \throws walters::domain_error naming Section 3.2.2 on a bad aspect ratio or panel count.
[[nodiscard]] RingLatticeSolution solve_vortex_ring_lattice(double aspect_ratio, int chordwise,
                                                            int circumferential);

} // namespace walters::annular
