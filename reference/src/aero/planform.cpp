#include "walters/aero/planform.hpp"

#include "../input_checks.hpp"
#include "walters/error.hpp"

namespace walters::aero {

double trapezoid_area(double root_chord, double tip_chord, double span_length) {
  constexpr const char* where = "Table 5.1";
  check::positive(where, "root chord c_r", root_chord);
  check::positive(where, "tip chord c_t", tip_chord);
  check::positive(where, "span", span_length);
  return walters::detail::finite_result(where, "result of trapezoid_area", 0.5 * (root_chord + tip_chord) * span_length);
}

double aspect_ratio(double span_length, double area, Mounting mounting) {
  constexpr const char* where = "Table 5.1";
  check::positive(where, "span", span_length);
  check::positive(where, "area S", area);
  const double full = span_length * span_length / area;
  return walters::detail::finite_result(where, "result of aspect_ratio", mounting == Mounting::half_wing ? 2.0 * full : full);
}

} // namespace walters::aero
