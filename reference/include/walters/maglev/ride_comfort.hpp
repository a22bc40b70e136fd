#pragma once
/// \file
/// \brief Passenger ride comfort beyond the thesis: the frequency weighting \f$W_k\f$ of
///        ISO 2631-1:1997 for vertical (z-axis) whole-body vibration, as a state-space filter,
///        to weight the vertical acceleration of the Magneplane vehicle (Section 5.1 plants).
///
/// ISO 2631-1:1997, Annex A (normative), defines each weighting as the product of a band
/// limitation \f$H_h H_l\f$ (second-order Butterworth high pass at \f$f_1\f$ and low pass at
/// \f$f_2\f$), an acceleration–velocity transition \f$H_t = (1 + s/\omega_3)/(1 + s/(Q_4\omega_4)
/// + s^2/\omega_4^2)\f$ and an upward step \f$H_s = (s^2 + \omega_5s/Q_5 + \omega_5^2)/(s^2 +
/// \omega_6s/Q_6 + \omega_6^2)\f$ (gain \f$(f_5/f_6)^2\f$ at low and 1 at high frequency), with
/// the parameters of its Table A.1 and overall gain \f$K = 1\f$; for \f$W_k\f$:
/// \f$f_1 = 0.4\f$ Hz, \f$f_2 = 100\f$ Hz, \f$Q_1 = Q_2 = 1/\sqrt2\f$, \f$f_3 = f_4 = 12.5\f$ Hz,
/// \f$Q_4 = 0.63\f$, \f$f_5 = 2.37\f$ Hz, \f$Q_5 = 0.91\f$, \f$f_6 = 3.35\f$ Hz, \f$Q_6 = 0.91\f$
/// (the same values appear in ISO 8041); for \f$W_d\f$ (horizontal, x- and y-axis, Table A.2):
/// \f$f_1 = 0.4\f$ Hz, \f$f_2 = 100\f$ Hz, \f$f_3 = f_4 = 2\f$ Hz, \f$Q_4 = 0.63\f$ and no
/// upward step (\f$H_s = 1\f$). Derivation: \ref derivation_robust_control,
/// \ref derivation_ride_quality. Tests: tests/maglev/test_ride_comfort.cpp.

#include "walters/control/state_space.hpp"

#include <complex>

namespace walters::maglev {

/// \f$W_k(j2\pi f)\f$ from the factors of ISO 2631-1 Annex A evaluated directly.
///
/// \param f_hz frequency \f$f \ge 0\f$, Hz.
/// \return the complex weighting (dimensionless).
/// \throws walters::domain_error for a negative or non-finite frequency.
[[nodiscard]] std::complex<double> iso2631_wk(double f_hz);

/// \f$W_k\f$ as an 8-state filter (input: acceleration, output: weighted acceleration, same
/// unit), the four factors in series in controllable canonical form.
///
/// \return the filter, strictly proper (\f$D = 0\f$).
[[nodiscard]] control::StateSpace iso2631_wk_filter();

/// \f$W_d(j2\pi f)\f$ (horizontal whole-body vibration) from the factors of ISO 2631-1 Annex A.
///
/// \param f_hz frequency \f$f \ge 0\f$, Hz.
/// \return the complex weighting (dimensionless).
/// \throws walters::domain_error for a negative or non-finite frequency.
[[nodiscard]] std::complex<double> iso2631_wd(double f_hz);

/// \f$W_d\f$ as a 6-state filter (band limitation and transition in series, controllable
/// canonical form), strictly proper.
///
/// \return the filter.
[[nodiscard]] control::StateSpace iso2631_wd_filter();

} // namespace walters::maglev
