#pragma once
/// \file
/// \brief The comfort scale of ISO 2631-1:1997 Annex C.2.3 for frequency-weighted RMS
///        accelerations (public transport), and the vibration total value of Clause 8.2.
///
/// Beyond the thesis. The standard's bands overlap: below 0.315 m/s² not uncomfortable;
/// 0.315–0.63 a little uncomfortable; 0.5–1 fairly uncomfortable; 0.8–1.6 uncomfortable;
/// 1.25–2.5 very uncomfortable; above 2 extremely uncomfortable. Derivation:
/// \ref derivation_ride_quality. Tests: tests/ride/test_comfort.cpp.

#include <string>

namespace walters::ride {

/// The band (or the two overlapping bands, joined by " / ") of a weighted RMS acceleration.
///
/// \param weighted_rms_m_s2 \f$a_w \ge 0\f$, m/s².
/// \return e.g. "not uncomfortable", "a little uncomfortable / fairly uncomfortable".
/// \throws walters::domain_error naming ISO 2631-1 Annex C on a negative or non-finite value.
[[nodiscard]] std::string iso2631_comfort_band(double weighted_rms_m_s2);

/// Vibration total value \f$a_v = \sqrt{k_x^2a_{wx}^2 + k_y^2a_{wy}^2 + k_z^2a_{wz}^2}\f$ with
/// the comfort multipliers \f$k_x = k_y = k_z = 1\f$ (seated, Clause 8.2.3).
///
/// \param awx, awy, awz weighted RMS accelerations \f$\ge 0\f$, m/s².
/// \return \f$a_v\f$, m/s². \throws walters::domain_error naming ISO 2631-1 on bad input.
[[nodiscard]] double iso2631_total_value(double awx, double awy, double awz);

} // namespace walters::ride
