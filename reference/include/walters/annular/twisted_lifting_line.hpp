#pragma once
/// \file
/// \brief Lifting line of a ring wing with a twist distribution \f$\alpha_T(\theta)\f$,
/// Eqs. (3.52)–(3.57), solved as a truncated series.
///
/// The circulation is \f$\Gamma = \sum_{n\ge0} A_n\sin(2n+1)\theta + B_n\cos2n\theta\f$ (3.52).
/// Every term is symmetric about the vertical plane, \f$\Gamma(\pi-\theta) = \Gamma(\theta)\f$,
/// so the twist must satisfy \f$\alpha_T(\pi-\theta) = \alpha_T(\theta)\f$ (the thesis prints the
/// condition as \f$\alpha_T(\theta-\pi)=\alpha_T(\theta)\f$; see \ref errata). The induced
/// velocity (3.54) is diagonal in this basis, so the section condition
/// \f$\Gamma = \tfrac12 V_\infty c\,m_0(\alpha\sin\theta + \alpha_T - u_i/V_\infty)\f$ gives
/// \f[ A_n\Bigl(1 + (2n+1)\frac{m_0c}{8r}\Bigr) = \tfrac12 V_\infty c\,m_0\,a_n,\qquad
///     B_n\Bigl(1 + 2n\frac{m_0c}{8r}\Bigr) = \tfrac12 V_\infty c\,m_0\,b_n, \f]
/// with \f$a_n, b_n\f$ the Fourier coefficients of \f$\alpha\sin\theta+\alpha_T\f$. Eq. (3.57) as
/// printed has the common factor \f$1 + m_0c/8r\f$ on every term, which is right only for
/// \f$A_0\f$ (the factor of \f$B_0\f$ is 1).
/// Derivation: \ref derivation_annular_wing. Tests: tests/annular/test_twisted_lifting_line.cpp.

#include "walters/annular/strip_theory.hpp"

#include <functional>
#include <vector>

namespace walters::annular {

/// Wing, flight condition and the coefficients of the truncated series (3.52).
struct TwistedWing {
  double speed{};           ///< \f$V_\infty\f$
  double radius{};          ///< r
  double chord{};           ///< c
  double m0{};              ///< section lift-curve slope per radian
  std::vector<double> a;    ///< \f$A_n\f$, n = 0 … N−1, coefficient of \f$\sin(2n+1)\theta\f$
  std::vector<double> b;    ///< \f$B_n\f$, n = 0 … N−1, coefficient of \f$\cos 2n\theta\f$
};

/// How the coefficients are found.
enum class TwistedWingMethod {
  projection,          ///< Fourier projection, diagonal system (the correct form of (3.57))
  collocation,         ///< collocation at 2N stations with u_i from the numerical PV of (3.42)
  as_printed_eq_3_57   ///< projection with the common factor of (3.57) as printed (audit only)
};

/// Checks the symmetry the series needs, \f$\alpha_T(\pi-\theta) = \alpha_T(\theta)\f$, at 97
/// stations, to \f$10^{-12}(1+\max|\alpha_T|)\f$.
///
/// \thesiseq{3.52}
///
/// \param twist \f$\alpha_T(\theta)\f$ in radians, finite.
/// \throws walters::domain_error naming Eq. (3.52), with the station and both values, if the
///         twist is non-finite somewhere or breaks the symmetry.
void check_twist_symmetry(const std::function<double(double)>& twist);

/// Solves the twisted ring wing for \f$A_n\f$, \f$B_n\f$ (n < terms).
///
/// \thesiseq{3.52}
/// \thesiseq{3.55}
/// \thesiseq{3.56}
/// \thesiseq{3.57}
///
/// \param speed \f$V_\infty > 0\f$. \param radius \f$r>0\f$. \param chord \f$c>0\f$.
/// \param alpha_rad angle of attack, radians, finite.
/// \param twist \f$\alpha_T(\theta)\f$ in radians, symmetric (see check_twist_symmetry()).
/// \param terms number N of terms of each series, 1 … 40.
/// \param method projection (default), collocation or the printed (3.57).
/// \param m0 section slope per radian, \f$>0\f$.
/// \return the solved wing.
/// \throws walters::domain_error naming Eq. (3.57) for bad r, c, V, alpha, terms or m0, and
///         Eq. (3.52) for a twist that breaks the symmetry.
[[nodiscard]] TwistedWing solve_twisted_wing(double speed, double radius, double chord,
                                             double alpha_rad,
                                             const std::function<double(double)>& twist, int terms,
                                             TwistedWingMethod method = TwistedWingMethod::projection,
                                             double m0 = thin_airfoil_slope);

/// Circulation (3.52) of a solved wing at polar angle \f$\theta\f$; with all
/// \f$B_n = 0\f$ it is the odd-harmonic series (3.43).
///
/// \thesiseq{3.43}
/// \thesiseq{3.52}
///
/// \param wing solved wing. \param theta_rad polar angle, finite.
/// \return \f$\Gamma(\theta)\f$.
/// \throws walters::domain_error naming Eq. (3.52) if theta is not finite or the wing was not
///         solved (as lift_coefficient()).
[[nodiscard]] double circulation(const TwistedWing& wing, double theta_rad);

/// Derivative of (3.52), \f$d\Gamma/d\theta = \sum_{n\ge0}(2n+1)A_n\cos(2n+1)\theta -
/// 2nB_n\sin2n\theta\f$ — (3.53) with the sum starting at n = 0 (printed from n = 1, which
/// drops the \f$A_0\f$ term). With all \f$B_n = 0\f$ it is
/// \f$\sum nA_n\cos n\theta\f$, the correct form of (3.44) (printed with \f$\cot\f$).
///
/// \thesiseq{3.44}
/// \thesiseq{3.53}
///
/// \param wing solved wing. \param theta_rad polar angle, finite.
/// \return \f$d\Gamma/d\theta\f$.
/// \throws walters::domain_error naming Eq. (3.53) if theta is not finite.
[[nodiscard]] double circulation_derivative(const TwistedWing& wing, double theta_rad);

/// Induced normal velocity (3.54),
/// \f$u_i = \frac{1}{4r}\sum_{n\ge0}(2n+1)A_n\sin(2n+1)\phi + 2nB_n\cos2n\phi\f$.
///
/// \thesiseq{3.50}
/// \thesiseq{3.51}
/// \thesiseq{3.54}
///
/// \param wing solved wing. \param phi_rad station, finite.
/// \return \f$u_i\f$ (speed unit), positive where it reduces the local incidence.
/// \throws walters::domain_error naming Eq. (3.54) if phi is not finite.
[[nodiscard]] double induced_velocity(const TwistedWing& wing, double phi_rad);

/// Induced normal velocity from the kernel (3.42) by numerical principal value,
/// \f$u_i(\phi) = \frac{1}{8\pi r}\,\mathrm{PV}\!\int_0^{2\pi}\cot\frac{\phi-\theta}{2}\,
/// \frac{d\Gamma}{d\theta}\,d\theta\f$ (independent check of induced_velocity()): the
/// semi-infinite trailing vortex shed at \f$\theta\f$, at the chord distance
/// \f$s = 2r\sin\frac{\phi-\theta}{2}\f$, induces \f$\frac{1}{4\pi s}\cos\frac{\phi-\theta}{2}\f$
/// per unit strength normal to the ring at \f$\phi\f$.
///
/// \thesiseq{3.40}
/// \thesiseq{3.41}
/// \thesiseq{3.42}
///
/// \param wing solved wing. \param phi_rad station, finite.
/// \return \f$u_i\f$.
/// \throws walters::domain_error naming Eq. (3.42) if phi is not finite.
[[nodiscard]] double induced_velocity_by_quadrature(const TwistedWing& wing, double phi_rad);

/// Lift coefficient on \f$S=2rc\f$; only \f$A_0\f$ lifts: \f$C_L = \pi A_0/(V_\infty c)\f$.
///
/// \thesiseq{3.59}
///
/// \param wing solved wing. \return \f$C_L\f$.
/// \throws walters::domain_error naming Eq. (3.59) if `wing` was not solved by solve_twisted_wing()
///         (speed, radius, chord or m0 not finite and > 0, no coefficients, unequal series or a
///         non-finite coefficient) or the result overflows.
[[nodiscard]] double lift_coefficient(const TwistedWing& wing);

/// \f$C_L\f$ by Gauss–Kronrod quadrature of \f$L=\int_0^{2\pi}\rho V_\infty\Gamma r\sin\theta\,d\theta\f$.
///
/// \thesiseq{3.59}
///
/// \param wing solved wing. \return \f$C_L\f$.
/// \throws walters::domain_error naming Eq. (3.59) if `wing` was not solved by solve_twisted_wing()
///         (speed, radius, chord or m0 not finite and > 0, no coefficients, unequal series or a
///         non-finite coefficient) or the result overflows.
[[nodiscard]] double lift_coefficient_by_quadrature(const TwistedWing& wing);

/// Induced-drag coefficient on \f$S=2rc\f$ from the series,
/// \f$C_{D_i} = \frac{\pi}{4V_\infty^2rc}\bigl[\sum(2n+1)A_n^2 + \sum 2nB_n^2\bigr]\f$.
///
/// \thesiseq{3.60}
///
/// \param wing solved wing. \return \f$C_{D_i}\f$.
/// \throws walters::domain_error naming Eq. (3.60) if `wing` was not solved by solve_twisted_wing()
///         (speed, radius, chord or m0 not finite and > 0, no coefficients, unequal series or a
///         non-finite coefficient) or the result overflows.
[[nodiscard]] double induced_drag_coefficient(const TwistedWing& wing);

/// \f$C_{D_i}\f$ by quadrature of \f$D_i=\int_0^{2\pi}\rho u_i\Gamma r\,d\theta\f$.
///
/// \thesiseq{3.60}
///
/// \param wing solved wing. \return \f$C_{D_i}\f$.
/// \throws walters::domain_error naming Eq. (3.60) if `wing` was not solved by solve_twisted_wing()
///         (speed, radius, chord or m0 not finite and > 0, no coefficients, unequal series or a
///         non-finite coefficient) or the result overflows.
[[nodiscard]] double induced_drag_coefficient_by_quadrature(const TwistedWing& wing);

/// Largest residual of the section condition
/// \f$\Gamma - \tfrac12V_\infty c\,m_0(\alpha\sin\theta+\alpha_T-u_i/V_\infty)\f$ over 181
/// stations, divided by \f$\tfrac12V_\infty c\,m_0\f$ (radians).
///
/// \thesiseq{3.57}
///
/// \param wing solved wing. \param alpha_rad, twist as given to solve_twisted_wing().
/// \return the residual as an angle in radians.
/// \throws walters::domain_error naming Eq. (3.57) for an unsolved wing (as lift_coefficient()),
///         a non-finite alpha, an empty or non-finite twist or a non-finite residual.
[[nodiscard]] double section_condition_residual(const TwistedWing& wing, double alpha_rad,
                                                const std::function<double(double)>& twist);

} // namespace walters::annular
