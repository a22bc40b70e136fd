// Worked example of derivations/box_wing_downwash.md: the FVS vortex strength (5.1) and where
// the vortex meets the box wing, 102 ft downstream.
#include "example.hpp"

#include "walters/vortex/box_wing_downwash.hpp"
#include "walters/vortex/half_wing_body.hpp"

#include <cmath>
#include <numbers>

WALTERS_EXAMPLE(box_wing_downwash) {
  using walters_examples::expect;
  namespace vx = walters::vortex;
  constexpr double pi = std::numbers::pi;
  //! [box_wing_downwash]
  const double V = 492.0, cr = 10.2, ct = 8.5, cla = 2.64, alpha = 3.0 * pi / 180.0; // Table 5.1, Section 5.1.2
  const double gamma0 = vx::fvs_vortex_strength(V, cr, ct, cla, alpha);
  out << "Gamma0 = " << gamma0 << " ft^2/s (Eq. 5.1)\n";
  const double s = 9.5, radius = 5.0, a0 = pi * s / 4.0; // elliptic loading: vortex at pi s / 4
  const double theta = vx::half_wing_theta_closed_form(vx::nondimensional_strength(gamma0, radius, V), a0 / radius,
                                                       0.0, 0.0, 102.0 / radius);
  const vx::VortexAtBoxWing at = vx::vortex_at_box_wing(gamma0, V, a0, theta, 102.0);
  out << "a0 = " << a0 << " ft, theta(102 ft) = " << theta * 180.0 / pi << " deg\n"
      << "station at the box wing: y0 = " << at.y0 << " ft, z0 = " << at.z0 << " ft\n";
  //! [box_wing_downwash]
  // Independent: Kutta-Joukowski, s rho V Gamma0 = rho V^2 s (c_r + c_t) / 2 CLa alpha / 2.
  expect(std::abs(gamma0 - V * (cr + ct) * cla * alpha / 4.0) < 1e-9 * gamma0, "Eq. (5.1)");
  expect(std::abs(at.y0 - a0 * std::sin(theta)) < 1e-12 && std::abs(at.z0 - a0 * (1 - std::cos(theta))) < 1e-12,
         "station on the circle of radius a0");
}
