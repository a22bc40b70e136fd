#include "walters/annular/weissinger.hpp"

#include "../input_checks.hpp"
#include "walters/error.hpp"

#include <numbers>

namespace walters::annular {

namespace {
constexpr const char* section = "Section 3.2.2";
}

double equivalent_aspect_ratio(double aspect_ratio) {
  check::positive(section, "aspect ratio AR", aspect_ratio);
  return walters::detail::finite_result(section, "result of equivalent_aspect_ratio", 4.0 * aspect_ratio / std::numbers::pi);
}

double elliptic_lift_curve_slope(double a) {
  check::positive(section, "elliptic aspect ratio AR_n", a);
  return walters::detail::finite_result(section, "result of elliptic_lift_curve_slope", 2.0 * std::numbers::pi * a / (a + 2.0 * (a + 4.0) / (a + 2.0)));
}

double alternate_lift_curve_slope(double aspect_ratio) {
  return 0.5 * std::numbers::pi * elliptic_lift_curve_slope(equivalent_aspect_ratio(aspect_ratio));
}

double alternate_lift_coefficient(double aspect_ratio, double alpha_rad) {
  check::finite(section, "angle of attack alpha", alpha_rad);
  return walters::detail::finite_result(section, "result of alternate_lift_coefficient", alternate_lift_curve_slope(aspect_ratio) * alpha_rad);
}

} // namespace walters::annular
