// Worked example of derivations/vortex_paths.md: the FVS tip vortex past the Magneplane body
// (Section 5.1.2, Appendix B run: Gamma0 = 318 ft^2/s, R = 5 ft, V = 492 ft/s, a0 = 7.46 ft),
// its angular travel theta(x) by the closed form of Eq. (3.31) and by an adaptive integrator.
#include "example.hpp"

#include "walters/vortex/half_wing_body.hpp"

#include <cmath>
#include <iomanip>
#include <numbers>

WALTERS_EXAMPLE(vortex_paths) {
  using walters_examples::expect;
  namespace vx = walters::vortex;
  //! [vortex_paths]
  const double gamma0 = 318.0, radius = 5.0, speed = 492.0, a0 = 7.46;
  const double nu = vx::nondimensional_strength(gamma0, radius, speed); // Gamma0 / (4 pi R V)
  const double abar = a0 / radius;
  out << "nu = " << nu << ", a/R = " << abar << "\n   x (ft)   theta (deg)\n";
  double worst = 0.0;
  for (double x : {10.0, 25.0, 50.0, 102.0}) {
    const double theta = vx::half_wing_theta_closed_form(nu, abar, 0.0, 0.0, x / radius);
    const double adaptive = vx::half_wing_theta_adaptive(nu, abar, 0.0, 0.0, x / radius);
    worst = std::max(worst, std::abs(theta - adaptive));
    out << std::setw(9) << x << std::setw(13) << theta * 180.0 / std::numbers::pi << "\n";
  }
  out << "closed form vs adaptive integration: largest difference " << std::setprecision(2) << worst << " rad\n";
  //! [vortex_paths]
  expect(worst < 1e-9, "closed form = adaptive integration of Eq. (3.31)");
}
