#pragma once
/// \file
/// \brief Atmospheric turbulence of the Dryden form (MIL-F-8785C Section 3.7, repeated in
///        MIL-HDBK-1797 Appendix A): scale lengths and intensities at low altitude, the
///        spectra, and their shaping filters driven by unit-intensity white noise.
///
/// Beyond the thesis: Section 4.1 names wind gusts and turbulence among the disturbances the
/// Magneplane simulation was built for, without a model. Conventions: the spectra are
/// one-sided in circular frequency, \f$\sigma^2 = \int_0^\infty \Phi(\omega)\,d\omega\f$; the
/// filters are driven by white noise \f$n\f$ with \f$E[n(t)n(t')] = \delta(t-t')\f$, whose
/// one-sided spectrum is \f$1/\pi\f$, so a filter \f$H\f$ gives \f$\Phi = |H|^2/\pi\f$. Any
/// consistent units (the low-altitude formulas are in feet). Derivation:
/// \ref derivation_ride_quality. Tests: tests/ride/test_dryden.cpp.

#include "walters/control/state_space.hpp"

namespace walters::ride {

/// Scale lengths and intensities of the three turbulence components.
struct DrydenTurbulence {
  double sigma_u = 0; ///< \f$\sigma_u\f$, longitudinal intensity (velocity unit)
  double sigma_v = 0; ///< \f$\sigma_v\f$, lateral intensity
  double sigma_w = 0; ///< \f$\sigma_w\f$, vertical intensity
  double L_u = 0;     ///< \f$L_u\f$, longitudinal scale length (length unit)
  double L_v = 0;     ///< \f$L_v\f$, lateral scale length
  double L_w = 0;     ///< \f$L_w\f$, vertical scale length
};

/// Low-altitude model of MIL-F-8785C 3.7.2.3 (altitude below 1000 ft):
/// \f$L_w = h\f$, \f$L_u = L_v = h/(0.177 + 0.000823h)^{1.2}\f$, \f$\sigma_w = 0.1\,W_{20}\f$,
/// \f$\sigma_u = \sigma_v = \sigma_w/(0.177 + 0.000823h)^{0.4}\f$ (feet, ft/s).
///
/// \param altitude_ft \f$h\f$, ft, in [10, 1000] (the range the handbook states).
/// \param wind_20ft_ft_s \f$W_{20}\f$, the mean wind at 20 ft, ft/s, \f$\ge 0\f$ (the handbook's
///        light, moderate and severe levels: 15, 30, 45 kt).
/// \return intensities (ft/s) and scale lengths (ft).
/// \throws walters::domain_error naming MIL-F-8785C on an argument outside its domain.
[[nodiscard]] DrydenTurbulence dryden_low_altitude(double altitude_ft, double wind_20ft_ft_s);

/// Longitudinal spectrum in time at airspeed \f$V\f$,
/// \f$\Phi_u(\omega) = \sigma^2 \frac{2L}{\pi V}\frac{1}{1 + (L\omega/V)^2}\f$.
///
/// \param sigma \f$\sigma\ge0\f$. \param scale_length \f$L>0\f$. \param speed \f$V>0\f$.
/// \param omega \f$\omega \ge 0\f$, rad/s.
/// \return \f$\Phi_u\f$ (velocity² per rad/s).
/// \throws walters::domain_error naming MIL-F-8785C on bad input.
[[nodiscard]] double dryden_longitudinal_psd(double sigma, double scale_length, double speed,
                                             double omega);

/// Transverse (lateral or vertical) spectrum,
/// \f$\Phi(\omega) = \sigma^2 \frac{L}{\pi V}\frac{1 + 3(L\omega/V)^2}{(1 + (L\omega/V)^2)^2}\f$.
///
/// \param sigma \f$\sigma\ge0\f$. \param scale_length \f$L>0\f$. \param speed \f$V>0\f$.
/// \param omega \f$\omega \ge 0\f$, rad/s.
/// \return \f$\Phi\f$ (velocity² per rad/s).
/// \throws walters::domain_error naming MIL-F-8785C on bad input.
[[nodiscard]] double dryden_transverse_psd(double sigma, double scale_length, double speed,
                                           double omega);

/// Shaping filter of the longitudinal component, \f$H_u(s) = \sigma\sqrt{2L/V}/(1 + Ls/V)\f$
/// (one state; output variance \f$\sigma^2\f$ for unit-intensity white noise).
///
/// \param sigma \f$\sigma\ge0\f$. \param scale_length \f$L>0\f$. \param speed \f$V>0\f$.
/// \return the filter (1 input, 1 output, \f$D = 0\f$).
/// \throws walters::domain_error naming MIL-F-8785C on bad input.
[[nodiscard]] control::StateSpace dryden_longitudinal_filter(double sigma, double scale_length,
                                                             double speed);

/// Shaping filter of a transverse component,
/// \f$H(s) = \sigma\sqrt{L/V}\,(1 + \sqrt3 Ls/V)/(1 + Ls/V)^2\f$ (two states, controllable
/// canonical form; output variance \f$\sigma^2\f$).
///
/// \param sigma \f$\sigma\ge0\f$. \param scale_length \f$L>0\f$. \param speed \f$V>0\f$.
/// \return the filter (1 input, 1 output, \f$D = 0\f$).
/// \throws walters::domain_error naming MIL-F-8785C on bad input.
[[nodiscard]] control::StateSpace dryden_transverse_filter(double sigma, double scale_length,
                                                           double speed);

} // namespace walters::ride
