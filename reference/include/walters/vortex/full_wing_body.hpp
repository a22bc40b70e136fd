#pragma once
/// \file
/// \brief Path of the two tip vortices of a full wing through a circular body,
/// Eqs. (3.32)–(3.34), as printed and as rederived from a direct Biot–Savart sum.
///
/// The wing spans ±y through a body of radius R. The starboard vortex \f$+\Gamma_0\f$ sits at
/// \f$y = a\cos\theta\f$, \f$z = a\sin\theta\f$ (θ measured from the +y axis, positive upward), its
/// mirror \f$-\Gamma_0\f$ at \f$y = -a\cos\theta\f$. Each has an inverse-point image inside the body;
/// the two centre images cancel. The subject vortex feels its own image (\f$\Gamma_1\f$, distance
/// \f$d_1\f$), the other vortex's image (\f$\Gamma_2\f$, \f$d_2\f$) and the other vortex
/// (\f$\Gamma_3\f$, \f$d_3\f$). Lengths are scaled by R, \f$\nu = \Gamma_0/(4\pi R V_\infty)\f$.
/// The printed equations take θ clockwise (from +y towards −z, the sense of the half-wing θ):
/// evaluated at θ they describe the vortex at \f$z = -a\sin\theta\f$ (E-VORTEX-VI-U1-SIGN);
/// derivation: \ref derivation_vortex_paths.

namespace walters::vortex {

/// Distances and the angle φ of Section 3.2.1 (full wing-body), lengths over R.
struct FullWingDistances {
  double d1;      ///< \f$\bar d_1 = (\bar a^2-1)/\bar a\f$, to the own image
  double d2;      ///< \f$\bar d_2 = \{\bar d_1^2 + 4\cos^2\theta\}^{1/2}\f$, to the other image
  double d3;      ///< \f$\bar d_3 = 2\bar a\cos\theta\f$, to the other real vortex
  double sin_phi; ///< \f$\sin\phi = (\bar d_1/\bar d_2)\sin\theta\f$
  double cos_phi; ///< \f$\cos\phi = (\bar a + 1/\bar a)\cos\theta/\bar d_2\f$ (geometry of Figure 3-7)
};

/// The distances of Section 3.2.1 for the full wing-body.
///
/// \thesiseq{3.32}
///
/// \param abar \f$\bar a > 1\f$; \param theta θ with \f$|\theta| < \pi/2\f$ (rad).
/// \throws walters::domain_error naming Eq. (3.32) if \f$\bar a \le 1\f$ (vortex inside the body)
///         or \f$|\theta| \ge \pi/2\f$ (the two vortices meet on the symmetry plane).
[[nodiscard]] FullWingDistances full_wing_distances(double abar, double theta);

/// Rates of change of the vortex position per \f$\bar x\f$.
struct PathRates {
  double dabar;  ///< \f$d\bar a/d\bar x\f$
  double dtheta; ///< \f$d\theta/d\bar x\f$ (rad)
  double dy;     ///< \f$d\bar y/d\bar x\f$
  double dz;     ///< \f$d\bar z/d\bar x\f$
};

/// The equations of motion exactly as printed: Cartesian
/// \f$ d\bar z/d\bar x = -\bar u_1\cos\theta + \bar u_2\cos\phi - \bar u_3 \f$,
/// \f$ d\bar y/d\bar x = -\bar u_1\sin\theta + \bar u_2\sin\phi \f$ and polar (3.33)–(3.34),
/// \f[ \frac{d\bar a}{d\bar x} = -\bar u_2\sin(\theta-\phi) + \bar u_3\sin\theta,\qquad
///     \frac{d\theta}{d\bar x} = \frac{1}{\bar a}\bigl(\bar u_1 - \bar u_2\cos(\theta-\phi) + \bar u_3\cos\theta\bigr), \f]
/// \f$\bar u_i = (\nu/\bar d_i)\bigl(1 + \bar x/\sqrt{\bar x^2+\bar d_i^2}\bigr)\f$.
///
/// \thesiseq{3.32}
/// \thesiseq{3.33}
/// \thesiseq{3.34}
///
/// \param nu ν (finite); \param abar \f$\bar a > 1\f$; \param theta θ, \f$|\theta| < \pi/2\f$;
/// \param xbar station \f$\bar x\f$ (finite).
/// \throws walters::domain_error naming Eq. (3.33) on a bad argument.
[[nodiscard]] PathRates full_wing_rates_printed(double nu, double abar, double theta, double xbar);

/// The same motion from first principles: the velocity at the starboard vortex is the direct
/// Biot–Savart sum (induced_velocity()) over the port vortex and all four circle images, and
/// \f$ d\bar a/d\bar x = \bar v\cos\theta + \bar w\sin\theta \f$,
/// \f$ \bar a\, d\theta/d\bar x = -\bar v\sin\theta + \bar w\cos\theta \f$. The result is
/// \f[ \frac{d\bar a}{d\bar x} = \bar u_2\sin(\theta-\phi) - \bar u_3\sin\theta,\qquad
///     \frac{d\theta}{d\bar x} = -\frac{1}{\bar a}\bigl(\bar u_1 - \bar u_2\cos(\theta-\phi) + \bar u_3\cos\theta\bigr), \f]
/// i.e. (3.33)–(3.34) with θ counter-clockwise; the printed forms, with θ clockwise, equal these
/// rates at −θ with the sign of dθ/dx̄ reversed (E-VORTEX-VI-U1-SIGN).
///
/// \thesiseq{3.33}
/// \thesiseq{3.34}
///
/// \param nu ν (finite; \f$\nu > 0\f$ makes the pair descend in free air); \param abar
/// \f$\bar a > 1\f$; \param theta θ, \f$|\theta| < \pi/2\f$; \param xbar \f$\bar x\f$.
/// \throws walters::domain_error naming Eq. (3.33) on a bad argument.
[[nodiscard]] PathRates full_wing_rates(double nu, double abar, double theta, double xbar);

/// Position of the starboard vortex.
struct PolarPosition {
  double abar;  ///< \f$\bar a\f$
  double theta; ///< θ (rad)
};

/// Integrates full_wing_rates() from \f$\bar x_0\f$ to \f$\bar x\f$ with Boost.Odeint's controlled
/// Dormand–Prince 5(4) stepper.
///
/// \thesiseq{3.33}
/// \thesiseq{3.34}
///
/// \param nu ν; \param start position at \f$\bar x_0\f$; \param xbar0 start; \param xbar end
/// (> xbar0); \param tolerance absolute and relative tolerance (> 0).
/// \throws walters::domain_error naming Eq. (3.33) on a bad argument, or if the path enters the
///         body or reaches the symmetry plane.
[[nodiscard]] PolarPosition full_wing_path(double nu, PolarPosition start, double xbar0, double xbar,
                                           double tolerance = 1e-10);

} // namespace walters::vortex
