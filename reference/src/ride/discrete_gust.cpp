#include "walters/ride/discrete_gust.hpp"

#include "walters/error.hpp"

#include <cmath>
#include <numbers>

namespace walters::ride {

double one_minus_cosine_gust(double amplitude, double gradient_distance, double distance) {
  constexpr const char* ref = "FAR 25.341 (1 - cos) gust";
  check::finite(ref, "amplitude U_m", amplitude);
  check::positive(ref, "gradient distance H", gradient_distance);
  check::finite(ref, "distance s", distance);
  if (distance <= 0.0 || distance >= 2.0 * gradient_distance) return 0.0;
  return 0.5 * amplitude * (1.0 - std::cos(std::numbers::pi * distance / gradient_distance));
}

} // namespace walters::ride
