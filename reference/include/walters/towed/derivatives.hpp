#pragma once
/// \file
/// \brief Towed vehicle stability and control derivatives from the ring-wing geometry and
/// the flight condition (Section 3.3.1, numbers in Section 5.2.1).
///
/// The ring-wing lift-curve slopes come from walters::annular (lifting-line theory,
/// Eq. (3.59)); the vehicle lift-curve slope, drag polar, control-surface slope and the
/// derivative formulas are those printed in Section 3.3.1. SI units. Derivation:
/// \ref derivation_towed_vehicle. Tests: tests/towed/test_derivatives.cpp.

#include "walters/towed/equations_of_motion.hpp"

namespace walters::towed {

/// Geometry of the two ring wings (Figure 3-24). Lengths in metres.
struct RingWingGeometry {
  double R_F{}; ///< fore ring radius
  double c_F{}; ///< fore ring chord
  double l_F{}; ///< distance from the fore ring centre to the vehicle centre of gravity
  double R{};   ///< aft ring radius
  double c{};   ///< aft ring chord
  double l{};   ///< distance from the vehicle centre of gravity to the aft ring centre
};

/// Flight condition of Section 5.2.1.
struct FlightCondition {
  double rho{};  ///< air density, kg/m³ (> 0)
  double u0{};   ///< true airspeed \f$U_0 = u_0\f$, m/s (> 0)
  double L_v{};  ///< net vehicle steady lift, N (> 0)
  double C_D0{}; ///< zero-lift drag coefficient on the aft ring area S (>= 0)
};

/// Dimensional stability and control derivatives (SI: N, N m, per m/s, per rad, per rad/s).
struct StabilityDerivatives {
  double X_u{};      ///< \f$\partial X/\partial u\f$, N s/m
  double X_w{};      ///< \f$\partial X/\partial w\f$, N s/m
  double Z_u{};      ///< \f$\partial Z/\partial u\f$, N s/m
  double Z_w{};      ///< \f$\partial Z/\partial w\f$, N s/m
  double Z_delta{};  ///< \f$\partial Z/\partial\delta\f$, N/rad
  double M_w{};      ///< \f$\partial M/\partial w\f$, N s
  double M_q{};      ///< \f$\partial M/\partial q\f$, N m s/rad
  double M_delta{};  ///< \f$\partial M/\partial\delta\f$, N m/rad
  double M_nu{};     ///< \f$\partial M/\partial\nu\f$, N m s/rad
  double M_eta{};    ///< \f$\partial M/\partial\eta\f$, N m/rad
  double M_xi{};     ///< \f$\partial M/\partial\xi\f$, N m/rad
  double M_Aw{};     ///< \f$\partial M_A/\partial w\f$, N s
  double M_Aq{};     ///< \f$\partial M_A/\partial q\f$, N m s/rad
  double M_Adelta{}; ///< \f$\partial M_A/\partial\delta\f$, N m/rad
  double M_Anu{};    ///< \f$\partial M_A/\partial\nu\f$, N m s/rad
  double M_Axi{};    ///< \f$\partial M_A/\partial\xi\f$, N m/rad
};

/// Intermediate aerodynamic quantities of Section 5.2.1.
struct TowedAerodynamics {
  double S{};                  ///< aft reference area \f$2Rc\f$, m²
  double S_F{};                ///< fore reference area \f$2R_Fc_F\f$, m²
  double A{};                  ///< aft aspect ratio \f$2R/c\f$
  double A_F{};                ///< fore aspect ratio \f$2R_F/c_F\f$
  double slope_aft{};          ///< \f$(\partial C_L/\partial\alpha)_A\f$ on S, per rad
  double slope_fore{};         ///< \f$(\partial C_L/\partial\alpha)_F\f$ on \f$S_F\f$, per rad
  double C_Lv{};               ///< vehicle lift coefficient on S
  double slope_vehicle{};      ///< \f$(\partial C_L/\partial\alpha)_v\f$ on S, per rad
  double C_Dv{};               ///< vehicle drag coefficient on S
  double drag_slope{};         ///< \f$(\partial C_D/\partial\alpha)_v\f$, per rad
  double D_v{};                ///< vehicle steady drag, N
  double control_slope{};      ///< \f$\partial C_L/\partial\eta\f$, per rad
  StabilityDerivatives d;      ///< the derivatives
};

/// Vehicle lift coefficient on the aft ring area, \f$C_{L_v} = L_v/(\tfrac12\rho U_0^2 S)\f$.
///
/// \thesiseq{3.3.1-derivatives}
///
/// \param lift \f$L_v > 0\f$, N. \param rho density > 0, kg/m³. \param u0 speed > 0, m/s.
/// \param area \f$S > 0\f$, m². \return \f$C_{L_v}\f$.
/// \throws walters::domain_error naming Section 3.3.1 on bad input.
[[nodiscard]] double vehicle_lift_coefficient(double lift, double rho, double u0, double area);

/// Vehicle lift-curve slope on S, \f$(\partial C_L/\partial\alpha)_v =
/// (\partial C_L/\partial\alpha)_A + (S_F/S)(\partial C_L/\partial\alpha)_F\f$ (the printed
/// formula with the ring slopes of Eq. (3.59)).
///
/// \thesiseq{3.3.1-derivatives}
///
/// \param slope_aft, slope_fore ring slopes per rad (> 0). \param area_fore \f$S_F > 0\f$.
/// \param area \f$S > 0\f$. \return per rad.
/// \throws walters::domain_error naming Section 3.3.1 on bad input.
[[nodiscard]] double vehicle_lift_curve_slope(double slope_aft, double slope_fore,
                                              double area_fore, double area);

/// Induced-drag factor of the printed vehicle drag polar, \f$K = 1/(\pi A)\f$ (the planar
/// elliptic-wing value; the ring wing's own lifting-line value is \f$1/(2\pi A)\f$,
/// walters::annular::induced_drag_factor()).
///
/// \thesiseq{3.3.1-derivatives}
///
/// \param aspect_ratio \f$A > 0\f$. \return \f$K\f$.
/// \throws walters::domain_error naming Section 3.3.1 on bad input.
[[nodiscard]] double polar_induced_drag_factor(double aspect_ratio);

/// Vehicle drag coefficient \f$C_{D_v} = C_{D_0} + K C_{L_v}^2\f$ (printed with
/// \f$K = 1/(\pi A)\f$).
///
/// \thesiseq{3.3.1-derivatives}
///
/// \param C_D0 \f$\ge 0\f$. \param C_Lv finite. \param K induced-drag factor > 0.
/// \return \f$C_{D_v}\f$. \throws walters::domain_error naming Section 3.3.1 on bad input.
[[nodiscard]] double vehicle_drag_coefficient(double C_D0, double C_Lv, double K);

/// Slope of the drag polar at the trim lift, \f$(\partial C_D/\partial\alpha)_v =
/// 2K\,C_{L_v}(\partial C_L/\partial\alpha)_v\f$ (the thesis uses it in \f$X_w\f$ without
/// printing a formula; this is the derivative of its polar).
///
/// \thesiseq{3.3.1-derivatives}
///
/// \param C_Lv finite. \param slope_vehicle > 0 per rad. \param K > 0.
/// \return per rad. \throws walters::domain_error naming Section 3.3.1 on bad input.
[[nodiscard]] double drag_curve_slope(double C_Lv, double slope_vehicle, double K);

/// Lift-curve slope of the control surface, \f$\partial C_L/\partial\eta = 2\pi A_c/(2 + A_c)\f$,
/// \f$A_c = 2R_F/c_F\f$.
///
/// \thesiseq{3.3.1-derivatives}
///
/// \param aspect_ratio \f$A_c > 0\f$. \return per rad.
/// \throws walters::domain_error naming Section 3.3.1 on bad input.
[[nodiscard]] double control_surface_slope(double aspect_ratio);

/// Pitching-moment slope of a plain flap by thin-aerofoil theory, about the quarter chord,
/// \f[ \frac{\partial C_M}{\partial\xi} = -\tfrac12\sin\theta_h(1 - \cos\theta_h),\qquad
///     \cos\theta_h = 2E - 1, \f]
/// with \f$E\f$ the flap-to-chord ratio. Not from the thesis: Section 3.3.1 leaves
/// \f$\partial C_M/\partial\xi\f$ unstated; this is the model this project uses to choose it.
///
/// \thesiseq{3.3.1-derivatives}
///
/// \param flap_chord_ratio \f$E\in(0, 1)\f$.
/// \return \f$\partial C_M/\partial\xi\f$ per rad (negative: trailing edge down, nose down).
/// \throws walters::domain_error naming Section 3.3.1 if E is outside (0, 1).
/// \see I. H. Abbott, A. E. von Doenhoff, Theory of Wing Sections (1959), Section 5.3.
[[nodiscard]] double thin_aerofoil_flap_moment_slope(double flap_chord_ratio);

/// All Section 3.3.1 derivatives:
/// \f$X_u = -\rho U_0SC_{D_v}\f$, \f$X_w = \tfrac12\rho U_0S[C_{L_v} - (\partial C_D/\partial\alpha)_v]\f$,
/// \f$Z_u = -\rho U_0SC_{L_v}\f$, \f$Z_w = -\tfrac12\rho U_0S[(\partial C_L/\partial\alpha)_v + C_{D_v}]\f$,
/// \f$Z_\delta = \tfrac12\rho U_0^2S\,C_{L\alpha A}\f$,
/// \f$M_w = -\tfrac12\rho U_0Sl[C_{L\alpha A} - \tfrac{l_FS_F}{lS}C_{L\alpha F}]\f$,
/// \f$M_q = -\tfrac12\rho U_0Sl^2[C_{L\alpha A} + (\tfrac{l_F}{l})^2\tfrac{S_F}{S}C_{L\alpha F}]\f$,
/// \f$M_\delta = M_{A\delta} = \tfrac12\rho U_0^2SlC_{L\alpha A}\f$,
/// \f$M_\nu = M_{A\nu} = \tfrac12\rho U_0Sl^2C_{L\alpha A}\f$,
/// \f$M_{Aw} = -\tfrac12\rho U_0SlC_{L\alpha A}\f$, \f$M_{Aq} = -\tfrac12\rho U_0Sl^2C_{L\alpha A}\f$,
/// \f$M_\eta = \tfrac12\rho U_0^2S_Fl_F\,\partial C_L/\partial\eta\f$,
/// \f$M_\xi = -M_{A\xi} = -\tfrac12\rho U_0^2Sl\,\partial C_M/\partial\xi\f$.
///
/// \thesiseq{3.3.1-derivatives}
///
/// \param geometry ring geometry (lengths > 0). \param flight flight condition.
/// \param slope_aft, slope_fore ring lift-curve slopes per rad (> 0), e.g. from
///        walters::annular::lifting_line_lift_curve_slope().
/// \param dCm_dxi \f$\partial C_M/\partial\xi\f$ per rad (finite; not stated in the thesis).
/// \param K induced-drag factor of the polar (> 0; the thesis's is polar_induced_drag_factor()).
/// \return the quantities and derivatives.
/// \throws walters::domain_error naming Section 3.3.1 on bad input.
[[nodiscard]] TowedAerodynamics stability_derivatives(const RingWingGeometry& geometry,
                                                      const FlightCondition& flight,
                                                      double slope_aft, double slope_fore,
                                                      double dCm_dxi, double K);

/// The same with the ring slopes of lifting-line theory, Eq. (3.59), and the printed polar
/// \f$K = 1/(\pi A)\f$.
///
/// \thesiseq{3.3.1-derivatives}
/// \thesiseq{3.59}
///
/// \param geometry, flight, dCm_dxi as for the general overload.
/// \return the quantities and derivatives.
/// \throws walters::domain_error naming Section 3.3.1 or Eq. (3.59) on bad input.
[[nodiscard]] TowedAerodynamics stability_derivatives(const RingWingGeometry& geometry,
                                                      const FlightCondition& flight,
                                                      double dCm_dxi);

/// Perturbation loads of the derivative model of Section 3.3.1:
/// \f$X = X_uu + X_ww\f$, \f$Z = Z_uu + Z_ww + Z_\delta\delta\f$,
/// \f$M = M_ww + M_qq + M_\delta\delta + M_\nu\nu + M_\eta\eta + M_\xi\xi\f$,
/// \f$M_A = M_{Aw}w + M_{Aq}q + M_{A\delta}\delta + M_{A\nu}\nu + M_{A\xi}\xi\f$.
///
/// \thesiseq{3.3.1-derivatives}
///
/// \param d derivatives. \param x perturbation state. \param eta, xi control deflections, rad.
/// \return the loads (N, N m).
/// \throws walters::domain_error naming Section 3.3.1 for a non-finite derivative (`d.M_q`),
///         state entry (`x.theta`) or control, or loads that overflow.
[[nodiscard]] Loads perturbation_loads(const StabilityDerivatives& d, const State& x, double eta,
                                       double xi);

} // namespace walters::towed
