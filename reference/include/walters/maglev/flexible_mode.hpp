#pragma once
/// \file
/// \brief The flexible (seventh) degree of freedom of the Magneplane vehicle, Eqs. (3.88)–(3.91).
///
/// The vehicle is two rigid halves joined at the c.g. \f$G\f$ by a torsional spring; the aft
/// half pitches at \f$\theta-\delta\f$ (the sign implied by the printed rear-coil gaps), its
/// inertia about \f$G\f$ is \f$B_A = B/2\f$. Derivation, the readings chosen where the printed
/// terms are inconsistent, and their evidence: \ref derivation_maglev_flexible_mode.
/// Tests: tests/maglev/test_flexible_mode.cpp.

#include "walters/maglev/maglev_parameters.hpp"
#include "walters/maglev/rigid_body_equations.hpp"

namespace walters::maglev {

/// How the printed flexible terms are read. The defaults are the project's corrected reading;
/// each flag set the other way reproduces one printed detail (see docs/errata.md).
struct FlexibleReading {
  /// \f$M_A\f$ of Eq. (3.89): rate term \f$(q-\nu/2)l_w\f$ (true) or the printed \f$(q-\delta/2)l_w\f$.
  bool rate_term_uses_nu = true;
  /// \f$M_{A_{aft}}\f$: with the arm \f$l_w\f$ (true, a moment) or as printed without it (a force).
  bool aft_aero_with_arm = true;
  /// \f$M_{M_{aft}}\f$: aft coils 3–4 with each coil's share \f$mg/(n_L\cos\theta_c)\f$ (true), or
  /// as printed: coils \f$n_L/2..n_L\f$ (2–4) with the share \f$mg/((n_L/2)\cos\theta_c)\f$.
  bool aft_magnetic_consistent = true;
  /// Add the weight moment of the aft half about \f$G\f$, \f$-\tfrac12 m g\, l_{aft}\f$, which the
  /// printed torque balance (3.90) omits (true), or leave it out as printed.
  bool aft_weight = true;
};

/// Aerodynamic pitching moment of the flexible vehicle, Eq. (3.89):
/// \f[ M_A = -(s-s_A)D_A + \tfrac12\rho S_w l_w C_{L\alpha}\{(u+u_0)^2(\alpha_p+\delta/2)
///          + u_0(2u_G + w_G - (q-\nu/2)l_w)\}. \f]
///
/// \thesiseq{3.89}
///
/// \param p parameters. \param x state. \param c controls. \param d disturbance.
/// \param aero_drag \f$D_A\f$, lbf (from maglev_loads()). \param reading see FlexibleReading.
/// \return \f$M_A\f$, lbf ft. \throws walters::domain_error naming Eq. (3.89) on bad input.
[[nodiscard]] double flexible_aero_moment(const MaglevParameters& p, const MaglevState& x,
                                          const MaglevControls& c, const MaglevDisturbance& d,
                                          double aero_drag, const FlexibleReading& reading = {});

/// Aft-body aerodynamic moment about \f$G\f$ (Eq. 3.91):
/// \f$ M_{A_{aft}} = \tfrac12[\tfrac12\rho S_w l_w C_{L\alpha}\{(u+u_0)^2(\alpha_p+\delta)
///   + u_0(2u_G+w_G-(q-\nu)l_w)\}] \f$ (without \f$l_w\f$ as printed when
/// `reading.aft_aero_with_arm` is false).
///
/// \thesiseq{3.91}
///
/// \param p parameters. \param x state. \param c controls. \param d disturbance.
/// \param reading see FlexibleReading.
/// \return lbf ft. \throws walters::domain_error naming Eq. (3.91) on bad input.
[[nodiscard]] double aft_aero_moment(const MaglevParameters& p, const MaglevState& x,
                                     const MaglevControls& c, const MaglevDisturbance& d,
                                     const FlexibleReading& reading = {});

/// Aft-body magnetic moment about \f$G\f$ (Eq. 3.91),
/// \f$ M_{M_{aft}} = -\frac{mg}{n_L\cos\theta_c}\sum_{n=3}^{4} f_n l_{xcn}\cos\theta_{cn} \f$
/// (printed variant: see FlexibleReading::aft_magnetic_consistent).
///
/// \thesiseq{3.91}
///
/// \param p parameters. \param gaps coil gaps of the flexible vehicle. \param reading see FlexibleReading.
/// \return lbf ft. \throws walters::domain_error naming Eq. (3.91) on bad input.
[[nodiscard]] double aft_magnetic_moment(const MaglevParameters& p, const CoilGapSet& gaps,
                                         const FlexibleReading& reading = {});

/// Torsional spring moment \f$M_S = k\delta = \omega_B^2 \frac{B}{4}\delta\f$.
///
/// \thesiseq{3.91}
///
/// \param p parameters (\f$\omega_B>0\f$). \param delta \f$\delta\f$, rad.
/// \return lbf ft. \throws walters::domain_error naming Eq. (3.91) if \f$\omega_B\le 0\f$ or \f$B\le0\f$.
[[nodiscard]] double spring_moment(const MaglevParameters& p, double delta);

/// Bending-surface moment \f$M_C = \tfrac12\rho S_w l_w C_{L\alpha}(u+u_0)^2\alpha_B\f$.
///
/// \thesiseq{3.91}
///
/// \param p parameters. \param x state. \param c controls (\f$\alpha_B\f$, rad).
/// \return lbf ft. \throws walters::domain_error naming Eq. (3.91) on bad input.
[[nodiscard]] double bending_control_moment(const MaglevParameters& p, const MaglevState& x,
                                            const MaglevControls& c);

/// Pitch and bending accelerations.
struct PitchBending {
  double theta_ddot = 0; ///< \f$\ddot\theta\f$, rad/s².
  double delta_ddot = 0; ///< \f$\ddot\delta = \dot\nu\f$, rad/s².
};

/// The printed separation, Eq. (3.91) and the line before it:
/// \f[ \ddot\delta = -2\dot q_0 + \tfrac{2}{B}(M_A+M_M) - \tfrac{4}{B}M_{aft},\qquad
///     \ddot\theta = \tfrac{M_M+M_A}{B} - \dot q_0 + \tfrac{B_A}{B}\ddot\delta,\quad B_A = B/2, \f]
/// \f$M_{aft} = M_{A_{aft}} + M_{M_{aft}} + M_S + M_C\f$.
///
/// \thesiseq{3.91}
///
/// \param pitch_inertia \f$B>0\f$. \param body_moment \f$M_A+M_M\f$. \param aft_moment \f$M_{aft}\f$.
/// \param track_pitch_accel \f$\dot q_0\f$.
/// \return the accelerations. \throws walters::domain_error naming Eq. (3.91) on bad input.
[[nodiscard]] PitchBending separate_printed(double pitch_inertia, double body_moment,
                                            double aft_moment, double track_pitch_accel = 0.0);

/// Solves the pitch equation (3.89), \f$B(\ddot\theta+\dot q_0) = M_A+M_M+\tfrac12B\ddot\delta\f$,
/// together with the aft-body torque balance (3.90), \f$B_A(\ddot\theta+\sigma\ddot\delta) = M_{aft}\f$,
/// as a 2×2 linear system (Eigen LU). \f$\sigma=+1\f$ is Eq. (3.90) as printed; \f$\sigma=-1\f$ is the
/// aft pitch \f$\theta-\delta\f$ of the rear-coil gaps, which reproduces the printed (3.91).
///
/// \thesiseq{3.89}
/// \thesiseq{3.90}
///
/// \param pitch_inertia \f$B>0\f$. \param aft_inertia \f$B_A>0\f$. \param body_moment \f$M_A+M_M\f$.
/// \param aft_moment \f$M_{aft}\f$. \param track_pitch_accel \f$\dot q_0\f$. \param sigma \f$\pm1\f$.
/// \return the accelerations. \throws walters::domain_error naming Eq. (3.90) on bad input
///         (σ other than ±1) or a singular system.
[[nodiscard]] PitchBending solve_pitch_bending(double pitch_inertia, double aft_inertia,
                                               double body_moment, double aft_moment,
                                               double track_pitch_accel, double sigma);

/// Rates of the 7-DOF vehicle: the rigid rates of rigid_body_rates() with the rear-coil gaps
/// modified, the heave equation (3.88)
/// \f$ m(\dot w - u_0 q) = Z_M + Z_A - mg - \tfrac14 m l_w\ddot\delta \f$, the pitch and bending
/// accelerations of separate_printed() with the flexible \f$M_A\f$, and \f$\dot\delta=\nu\f$.
///
/// \thesiseq{3.88}
/// \thesiseq{3.89}
/// \thesiseq{3.90}
/// \thesiseq{3.91}
///
/// \param p parameters (\f$\omega_B>0\f$). \param x state. \param c controls. \param d disturbance.
/// \param reading see FlexibleReading.
/// \return \f$\dot x\f$. \throws walters::domain_error naming the equation on bad input.
[[nodiscard]] MaglevState flexible_rates(const MaglevParameters& p, const MaglevState& x,
                                         const MaglevControls& c, const MaglevDisturbance& d,
                                         const FlexibleReading& reading = {});

} // namespace walters::maglev
