// Worked example of derivations/lifting_line_integrals.md: the four-station lifting line of the
// APVS trapezoid (Table 5.1: c_r = 11 ft, c_t = 8.5 ft, s = 10 ft, reflected), its coefficients
// A_n, C_L, and the lift location by the centroid (3.9) and by Eq. (3.15) as printed.
#include "example.hpp"

#include "walters/aero/lifting_line.hpp"
#include "walters/aero/monoplane.hpp"

#include <boost/math/quadrature/gauss_kronrod.hpp>

#include <cmath>
#include <numbers>

WALTERS_EXAMPLE(lifting_line_integrals) {
  using walters_examples::expect;
  namespace aero = walters::aero;
  constexpr double pi = std::numbers::pi;
  //! [lifting_line_integrals]
  const double cr = 11.0, ct = 8.5, s = 10.0;
  const double area = 0.5 * (cr + ct) * s, ar = 2.0 * s * s / area, taper = ct / cr; // reflected
  const aero::CollocationSolution sol = aero::trapezoidal_wing_coefficients(ar, taper, 1.0); // alpha = 1 rad
  out << "AR = " << ar << ", taper = " << taper << "\n";
  for (std::size_t k = 0; k < sol.harmonics.size(); ++k)
    out << "A_" << sol.harmonics[k] << " = " << sol.coefficients(static_cast<Eigen::Index>(k)) << "\n";
  const double cl = aero::trapezoidal_wing_lift_coefficient(ar, sol);
  out << "C_L per rad = " << cl << "\n";
  out << "y0/s, centroid of the circulation (3.9): " << aero::spanwise_lift_location(sol) << "\n";
  out << "y0/s, Eq. (3.15) as printed:             " << aero::trapezoidal_wing_lift_location_as_printed(taper, sol) << "\n";
  //! [lifting_line_integrals]
  // Independent: the centroid by Gauss-Kronrod quadrature of Gamma cos(phi) sin(phi) / Gamma sin(phi).
  using gk = boost::math::quadrature::gauss_kronrod<double, 61>;
  const auto gamma = [&](double p) {
    double g = 0.0;
    for (std::size_t k = 0; k < sol.harmonics.size(); ++k)
      g += sol.coefficients(static_cast<Eigen::Index>(k)) * std::sin(sol.harmonics[k] * p);
    return g;
  };
  const double num = gk::integrate([&](double p) { return gamma(p) * std::cos(p) * std::sin(p); }, 0.0, pi / 2, 15, 1e-13);
  const double den = gk::integrate([&](double p) { return gamma(p) * std::sin(p); }, 0.0, pi / 2, 15, 1e-13);
  expect(std::abs(num / den - aero::spanwise_lift_location(sol)) < 1e-10, "centroid by quadrature");
}
