#include "walters/aero/flap.hpp"

#include "../input_checks.hpp"
#include "walters/error.hpp"

#include <boost/math/quadrature/gauss_kronrod.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace walters::aero {

namespace {

constexpr const char* eq36 = "Eq. (3.36)";

template <class F> double integrate01(F f) {
  return boost::math::quadrature::gauss_kronrod<double, 31>::integrate(f, 0.0, 1.0, 15, 1e-13);
}

void check_k(double k1, double k2) {
  check::in_open(eq36, "flap-chord ratio k1 = c_f/c_r", k1, 0.0, 1.0);
  check::finite(eq36, "taper parameter k2", k2);
  if (!(1.0 - k2 > k1))
    throw domain_error(eq36, "flap chord must be shorter than the tip chord, 1 - k2 > k1, got k1 = " +
                                 format_value(k1) + ", k2 = " + format_value(k2));
}

} // namespace

double flap_effectiveness(double flap_chord_ratio) {
  const double e = check::in_open_closed("Eq. (3.35)", "flap-chord ratio lambda_f", flap_chord_ratio, 0.0, 1.0);
  return walters::detail::finite_result("Eq. (3.35)", "result of flap_effectiveness", 2.0 / std::numbers::pi * (std::sqrt(e * (1.0 - e)) + std::asin(std::sqrt(e))));
}

double flap_taper_parameter(double taper, ChordLaw law) {
  check::in_open_closed(eq36, "taper ratio lambda", taper, 0.0, 1.0);
  return walters::detail::finite_result(eq36, "result of flap_taper_parameter", law == ChordLaw::as_printed ? taper - 1.0 : 1.0 - taper);
}

double strip_flap_effectiveness(double flap_chord, double root_chord, double taper, ChordLaw law) {
  check::positive(eq36, "root chord c_r", root_chord);
  const double k2 = flap_taper_parameter(taper, law);
  const double smallest = root_chord * std::min(1.0, 1.0 - k2);
  check::in_open(eq36, "flap chord c_f", flap_chord, 0.0, smallest);
  const double k1 = flap_chord / root_chord;
  return walters::detail::finite_result(eq36, "result of strip_flap_effectiveness", integrate01([k1, k2](double eta) { return flap_effectiveness(k1 / (1.0 - k2 * eta)); }));
}

FlapIntegrals flap_integrals(double k1, double k2) {
  check_k(k1, k2);
  const double i1 = integrate01([k1, k2](double eta) {
    const double u = 1.0 - k2 * eta;
    return std::sqrt(k1 * (u - k1)) / u;
  });
  const double i2 = integrate01([k1, k2](double eta) { return std::asin(std::sqrt(k1 / (1.0 - k2 * eta))); });
  return {i1, i2};
}

FlapIntegrals flap_integrals_closed_form(double k1, double k2) {
  check_k(k1, k2);
  if (std::abs(k2) < 1e-7) return {std::sqrt(k1 * (1.0 - k1)), std::asin(std::sqrt(k1))};
  const auto w = [k1, k2](double eta) { return std::sqrt(k1 * (1.0 - k1) - k1 * k2 * eta); };
  const auto f1 = [k1, &w](double eta) { return w(eta) - k1 * std::atan(w(eta) / k1); };
  const auto g = [](double x) { return std::asin(x) / (x * x) + std::sqrt(1.0 - x * x) / x; };
  const double x0 = std::sqrt(k1), x1 = std::sqrt(k1 / (1.0 - k2));
  const FlapIntegrals out{-2.0 / k2 * (f1(1.0) - f1(0.0)), -k1 / k2 * (g(x1) - g(x0))};
  walters::detail::finite_result(eq36, "I_1", out.i1);
  walters::detail::finite_result(eq36, "I_2", out.i2);
  return out;
}

FlapIntegrals flap_integrals_as_printed(double k1, double k2) {
  check::in_open(eq36, "flap-chord ratio k1 = c_f/c_r", k1, 0.0, 1.0);
  check::finite(eq36, "taper parameter k2", k2);
  if (k2 == 0.0)
    throw domain_error(eq36, "taper parameter k2 must be != 0 for the printed closed forms, got 0");
  const auto w = [k1, k2](double eta) { return std::sqrt(k1 * (1.0 - k1) - k1 * k2 * eta); };
  const auto f1 = [k1, k2, &w](double eta) { return w(eta) / k2 - k1 / k2 * std::atan(w(eta) / (k1 * k2)); };
  const auto g = [](double x) { return std::asin(x) / (x * x) + std::sqrt(1.0 - x * x) / (2.0 * x); };
  if (!(k1 * (1.0 - k2) > 0.0 && k1 * (1.0 - k2) <= 1.0))
    throw domain_error(eq36, "the printed upper limit x1 = sqrt(k1 (1 - k2)) must be in (0, 1] (else the "
                             "printed I_2 is undefined), got " +
                                 format_value(std::sqrt(k1 * (1.0 - k2))) + " for k1 = " +
                                 format_value(k1) + ", k2 = " + format_value(k2));
  if (!(k1 * (1.0 - k1) - k1 * k2 >= 0.0))
    throw domain_error(eq36, "w(1)^2 = k1 (1 - k1) - k1 k2 must be >= 0 (else the printed I_1 is "
                             "undefined), got " +
                                 format_value(k1 * (1.0 - k1) - k1 * k2));
  const double x0 = std::sqrt(k1), x1 = std::sqrt(k1 * (1.0 - k2));
  const FlapIntegrals out{2.0 * (f1(1.0) - f1(0.0)), k1 / k2 * (g(x1) - g(x0))};
  walters::detail::finite_result(eq36, "printed I_1", out.i1);
  walters::detail::finite_result(eq36, "printed I_2", out.i2);
  return out;
}

double flap_effectiveness_from_integrals(const FlapIntegrals& integrals) {
  check::finite(eq36, "integral I_1", integrals.i1);
  check::finite(eq36, "integral I_2", integrals.i2);
  return walters::detail::finite_result(eq36, "result of flap_effectiveness_from_integrals", 2.0 / std::numbers::pi * (integrals.i1 + integrals.i2));
}

} // namespace walters::aero
