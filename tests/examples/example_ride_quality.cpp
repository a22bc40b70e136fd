// Worked example of derivations/ride_quality.md: the (1 - cos) discrete gust met at 100 m/s,
// and the ISO 2631-1 total value and comfort band of three weighted RMS accelerations.
#include "example.hpp"

#include "walters/ride/comfort.hpp"
#include "walters/ride/discrete_gust.hpp"

#include <cmath>
#include <numbers>

WALTERS_EXAMPLE(ride_quality) {
  using walters_examples::expect;
  namespace ride = walters::ride;
  //! [ride_quality]
  const double U_m = 5.0, H = 30.0, V = 100.0; // gust amplitude m/s, gradient distance m, speed m/s
  out << "   t (s)   U (m/s)\n";
  for (double t : {0.0, 0.15, 0.3, 0.45, 0.6, 0.75}) {
    const double u = ride::one_minus_cosine_gust(U_m, H, V * t);
    out << "   " << t << "   " << u << "\n";
    expect(std::abs(u - (V * t <= 2 * H ? 0.5 * U_m * (1 - std::cos(std::numbers::pi * V * t / H)) : 0.0)) < 1e-12,
           "(1 - cos) shape");
  }
  const double av = ride::iso2631_total_value(0.1, 0.1, 0.3);
  out << "total value of (0.1, 0.1, 0.3) m/s^2: " << av << " m/s^2, " << ride::iso2631_comfort_band(av) << "\n";
  //! [ride_quality]
  expect(std::abs(av - std::sqrt(0.01 + 0.01 + 0.09)) < 1e-12, "root sum of squares with k = 1");
}
