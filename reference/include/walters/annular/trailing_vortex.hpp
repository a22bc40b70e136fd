#pragma once
/// \file
/// \brief Rolled-up wake of a ring wing: strength \f$\Gamma_0\f$ (3.61) and lateral position
/// \f$b_a\f$ (3.62)–(3.64) of each of the two trailing line vortices.
///
/// Derivation: \ref derivation_annular_wing. Tests: tests/annular/test_trailing_vortex.cpp.

#include "walters/annular/twisted_lifting_line.hpp"

namespace walters::annular {

/// Strength of each rolled-up vortex of the untwisted wing,
/// \f$\Gamma_0 = \int_{-\pi/2}^{\pi/2} A_0\cos\theta\,d\theta = 2A_0\f$.
///
/// \thesiseq{3.61}
///
/// \param a0 circulation amplitude \f$A_0\f$ (finite), e.g. from circulation_amplitude().
/// \return \f$\Gamma_0\f$ in the unit of \f$A_0\f$.
/// \throws walters::domain_error naming Eq. (3.61) if a0 is not finite.
[[nodiscard]] double trailing_vortex_strength(double a0);

/// \f$\Gamma_0 = \int_{-\pi/2}^{\pi/2} (d\Gamma/d\theta)\,d\theta\f$ by Gauss–Kronrod
/// quadrature of the derivative of a solved wing's circulation (any symmetric twist).
///
/// \thesiseq{3.61}
///
/// \param wing solved wing. \return \f$\Gamma_0\f$.
/// \throws walters::domain_error naming Eq. (3.61) if the wing was not solved (see
///         walters::annular::lift_coefficient(const TwistedWing&)).
[[nodiscard]] double trailing_vortex_strength_by_quadrature(const TwistedWing& wing);

/// Spanwise gradient of the untwisted-wing circulation on the upper half of the ring,
/// \f$d\Gamma/dy = -\frac{y}{r}\frac{A_0}{\sqrt{r^2-y^2}}\f$, \f$y = r\cos\theta\f$.
///
/// \thesiseq{3.63}
///
/// \param a0 \f$A_0\f$ (finite). \param radius \f$r>0\f$.
/// \param y lateral position, \f$0 \le y < r\f$.
/// \return \f$d\Gamma/dy\f$.
/// \throws walters::domain_error naming Eq. (3.63) on a non-finite or out-of-range argument.
[[nodiscard]] double circulation_gradient_y(double a0, double radius, double y);

/// Lateral position of each trailing vortex as a fraction of the radius, the closed form
/// \f$b_a/r = \pi/4\f$ of the untwisted wing.
///
/// \thesiseq{3.64}
///
/// \return \f$\pi/4\f$.
[[nodiscard]] double trailing_vortex_position_ratio();

/// \f$b_a/r\f$ from (3.62),
/// \f$b_a = \int_0^r y\,\frac{d\Gamma}{dy}dy \big/ \int_0^r \frac{d\Gamma}{dy}dy\f$, by tanh-sinh
/// quadrature in y (the gradient has an inverse-square-root singularity at y = r) of a
/// solved wing's circulation on the upper half of the ring.
///
/// \thesiseq{3.62}
///
/// \param wing solved wing. \return \f$b_a/r\f$.
/// \throws walters::domain_error naming Eq. (3.62) if the wing was not solved or sheds no net vorticity
///         from the half ring (denominator zero).
[[nodiscard]] double trailing_vortex_position_ratio_by_quadrature(const TwistedWing& wing);

} // namespace walters::annular
