#pragma once
/// \file
/// \brief Guideway inputs of the Magneplane vehicle: random roughness of the ISO 8608 form and
///        the periodic deflection of the guideway between its supports.
///
/// Beyond the thesis: Section 4.1 names the periodic deflection between supports and track
/// roughness among the disturbances, without a model. Roughness: the displacement spectral
/// density of ISO 8608:2016 (Section 5.2, exponent \f$w = 2\f$), one-sided in spatial frequency
/// \f$n\f$ (cycles per length), \f$G_d(n) = G_d(n_0)(n/n_0)^{-2}\f$, given a finite variance
/// by a cut-on \f$n_b\f$: \f$G_d(n) = G_d(n_0)\,n_0^2/(n^2 + n_b^2)\f$ (the same shape as the
/// \f$A/\Omega^2\f$ guideway spectra of the high-speed ground transport literature). Deflection:
/// each span of length \f$L_s\f$ sags to depth \f$a\f$ at mid-span in the elastic curve of a
/// simply supported beam under uniform load, repeated span after span (period \f$L_s\f$),
/// or in the one-harmonic (1 − cos) approximation. Derivation: \ref derivation_ride_quality.
/// Tests: tests/ride/test_guideway.cpp.

#include "walters/control/state_space.hpp"

#include <vector>

namespace walters::ride {

/// ISO 8608 displacement spectrum with a cut-on. Any consistent length unit.
struct GuidewayRoughness {
  double reference_psd = 0;        ///< \f$G_d(n_0)\f$, length³ (ISO 8608 class A: up to 32e-6 m³)
  double reference_wavenumber = 0; ///< \f$n_0\f$, cycles per length (ISO 8608: 0.1 cycle/m)
  double cut_on_wavenumber = 0;    ///< \f$n_b\f$, cycles per length (> 0)
};

/// \f$G_d(n) = G_d(n_0)\,n_0^2/(n^2 + n_b^2)\f$.
///
/// \param r roughness (\f$G_d(n_0) \ge 0\f$, \f$n_0, n_b > 0\f$). \param n spatial frequency \f$\ge 0\f$.
/// \return length³. \throws walters::domain_error naming ISO 8608 on bad input.
[[nodiscard]] double roughness_psd(const GuidewayRoughness& r, double n);

/// Variance \f$\int_0^\infty G_d\,dn = \pi G_d(n_0) n_0^2/(2 n_b)\f$.
///
/// \param r roughness. \return length². \throws walters::domain_error naming ISO 8608 on bad input.
[[nodiscard]] double roughness_variance(const GuidewayRoughness& r);

/// Shaping filter in time at speed \f$V\f$: \f$\dot z = -2\pi V n_b z + \pi n_0\sqrt{2G_d(n_0)V}\,n\f$,
/// output \f$z\f$ (unit-intensity white \f$n\f$), whose one-sided spectrum in Hz is
/// \f$G_d(f/V)/V\f$.
///
/// \param r roughness. \param speed \f$V > 0\f$ (length per s).
/// \return the filter (1 state, \f$D = 0\f$). \throws walters::domain_error naming ISO 8608 on bad input.
[[nodiscard]] control::StateSpace roughness_filter(const GuidewayRoughness& r, double speed);

/// Shape of one span's deflection.
enum class SpanShape {
  uniform_load_beam, ///< \f$f(\xi) = \tfrac{16}{5}(\xi - 2\xi^3 + \xi^4)\f$, \f$\xi = x/L_s\f$
  one_minus_cosine,  ///< \f$f(\xi) = \tfrac12(1 - \cos 2\pi\xi)\f$
};

/// Downward deflection of the guideway at fraction \f$\xi\f$ of a span, as a fraction of the
/// mid-span sag (\f$f(0) = f(1) = 0\f$, \f$f(1/2) = 1\f$); periodic in \f$\xi\f$ with period 1.
///
/// \param shape span shape. \param xi position in spans (finite, any value).
/// \return \f$f(\xi)\f$. \throws walters::domain_error naming Section 4.1 on bad input.
[[nodiscard]] double span_deflection(SpanShape shape, double xi);

/// Fourier cosine coefficients \f$c_0 \ldots c_K\f$ of \f$f(\xi) = c_0 + \sum_k c_k\cos 2\pi k\xi\f$,
/// in closed form: \f$c_0 = 16/25\f$ and \f$c_k = -\tfrac{64}{5}\,\frac{(2\pi k)^2 + 12}{(2\pi k)^4}\f$
/// for the beam (from \f$\int_0^1 \xi^m\cos 2\pi k\xi\,d\xi\f$ by parts), \f$c_0 = 1/2\f$,
/// \f$c_1 = -1/2\f$ and zero above for the (1 − cos) shape.
///
/// \param shape span shape. \param harmonics \f$K \ge 1\f$.
/// \return \f$K+1\f$ coefficients. \throws walters::domain_error naming Section 4.1 on bad input.
[[nodiscard]] std::vector<double> span_deflection_harmonics(SpanShape shape, int harmonics);

} // namespace walters::ride
