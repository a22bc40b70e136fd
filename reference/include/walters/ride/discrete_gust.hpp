#pragma once
/// \file
/// \brief The discrete (1 − cos) gust.
///
/// Beyond the thesis (Section 4.1 names wind gusts). The shape of the design gust of the
/// airworthiness codes (FAR/CS 25.341(a)): at distance \f$s\f$ penetrated into the gust,
/// \f$U(s) = \tfrac{U_m}{2}\bigl(1 - \cos(\pi s/H)\bigr)\f$ for \f$0 \le s \le 2H\f$ and zero
/// elsewhere, \f$H\f$ the gust gradient distance (MIL-F-8785C 3.7.4 uses the same shape over
/// its half-length \f$d_m = H\f$ and then holds \f$U_m\f$). A vehicle at speed \f$V\f$ meets
/// \f$s = Vt\f$. Derivation: \ref derivation_ride_quality. Tests: tests/ride/test_discrete_gust.cpp.

namespace walters::ride {

/// Gust velocity \f$U(s)\f$ of the (1 − cos) gust.
///
/// \param amplitude \f$U_m\f$ (velocity, finite, any sign). \param gradient_distance \f$H > 0\f$.
/// \param distance \f$s\f$ (finite).
/// \return \f$U(s)\f$. \throws walters::domain_error naming FAR 25.341 on bad input.
[[nodiscard]] double one_minus_cosine_gust(double amplitude, double gradient_distance,
                                           double distance);

} // namespace walters::ride
