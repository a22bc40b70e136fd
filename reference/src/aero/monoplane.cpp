#include "walters/aero/monoplane.hpp"

#include "walters/error.hpp"

#include "collocation_checks.hpp"

#include <boost/math/quadrature/gauss_kronrod.hpp>

#include <cmath>
#include <numbers>

namespace walters::aero {

namespace {

void check_taper(const char* eq, double taper) { check::in_open_closed(eq, "taper ratio lambda", taper, 0.0, 1.0); }

void check_geometry(const char* eq, double aspect_ratio, double taper, double m0, int stations) {
  check::positive(eq, "aspect ratio AR", aspect_ratio);
  check_taper(eq, taper);
  check::positive(eq, "two-dimensional slope m0", m0);
  check::at_least(eq, "number of stations N", stations, 1);
}

void check_phi(const char* eq, double phi) {
  if (!std::isfinite(phi) || phi < 0.0 || phi > std::numbers::pi / 2.0 * (1.0 + 1e-14))
    throw domain_error(eq, "angle phi must be finite and in [0, pi/2], got " + format_value(phi));
}

} // namespace

double trapezoid_chord(double phi, double root_chord, double taper) {
  constexpr const char* eq = "Eq. (3.10)";
  check_phi(eq, phi);
  check::positive(eq, "root chord c_r", root_chord);
  check_taper(eq, taper);
  return walters::detail::finite_result(eq, "result of trapezoid_chord", root_chord * (1.0 + (taper - 1.0) * std::cos(phi)));
}

double trapezoid_semi_span(double root_chord, double aspect_ratio, double taper) {
  constexpr const char* eq = "Eq. (3.10)";
  check::positive(eq, "root chord c_r", root_chord);
  check::positive(eq, "aspect ratio AR", aspect_ratio);
  check_taper(eq, taper);
  return walters::detail::finite_result(eq, "result of trapezoid_semi_span", root_chord * aspect_ratio * (1.0 + taper) / 4.0);
}

double monoplane_mu(double phi, double aspect_ratio, double taper, double m0) {
  constexpr const char* eq = "Eq. (3.10)";
  check_phi(eq, phi);
  check::positive(eq, "aspect ratio AR", aspect_ratio);
  check_taper(eq, taper);
  check::positive(eq, "two-dimensional slope m0", m0);
  return walters::detail::finite_result(eq, "result of monoplane_mu", m0 / (2.0 * (1.0 + taper) * aspect_ratio) * (1.0 + (taper - 1.0) * std::cos(phi)));
}

Eigen::MatrixXd monoplane_matrix(double aspect_ratio, double taper, int stations, double m0) {
  constexpr const char* eq = "Eq. (3.12)";
  check_geometry(eq, aspect_ratio, taper, m0, stations);
  const auto phi = lifting_line_stations(stations);
  const auto n = lifting_line_harmonics(stations);
  Eigen::MatrixXd b(stations, stations);
  for (int j = 0; j < stations; ++j) {
    const double p = phi[static_cast<std::size_t>(j)];
    const double mu = monoplane_mu(p, aspect_ratio, taper, m0);
    for (int k = 0; k < stations; ++k) {
      const double nk = n[static_cast<std::size_t>(k)];
      b(j, k) = (nk * mu + std::sin(p)) * std::sin(nk * p);
    }
  }
  walters::detail::finite_result_entries(eq, "matrix entry B_jn (the inputs overflow it)", b);
  return b;
}

Eigen::VectorXd monoplane_vector(double aspect_ratio, double taper, int stations, double m0) {
  constexpr const char* eq = "Eq. (3.12)";
  check_geometry(eq, aspect_ratio, taper, m0, stations);
  const auto phi = lifting_line_stations(stations);
  Eigen::VectorXd c(stations);
  for (int j = 0; j < stations; ++j) {
    const double p = phi[static_cast<std::size_t>(j)];
    c[j] = monoplane_mu(p, aspect_ratio, taper, m0) * std::sin(p);
  }
  walters::detail::finite_result_entries(eq, "vector entry C_j (the inputs overflow it)", c);
  return c;
}

CollocationSolution trapezoidal_wing_coefficients(double aspect_ratio, double taper,
                                                  double alpha_rad, int stations, double m0) {
  check::finite("Eq. (3.13)", "angle of attack alpha", alpha_rad);
  const Eigen::MatrixXd b = monoplane_matrix(aspect_ratio, taper, stations, m0);
  const Eigen::VectorXd c = monoplane_vector(aspect_ratio, taper, stations, m0);
  return solve_collocation(b, c * alpha_rad, lifting_line_harmonics(stations));
}

double trapezoidal_wing_lift_coefficient(double aspect_ratio, const CollocationSolution& solution) {
  constexpr const char* eq = "Eq. (3.14)";
  check::positive(eq, "aspect ratio AR", aspect_ratio);
  detail::check_solution(eq, solution);
  return walters::detail::finite_result(eq, "lift coefficient C_L",
                                        std::numbers::pi * aspect_ratio * solution.coefficients[0]);
}

double trapezoidal_section_lift_coefficient(double phi, double aspect_ratio, double taper,
                                            const CollocationSolution& solution) {
  constexpr const char* eq = "Eq. (3.15)";
  check_phi(eq, phi);
  check::positive(eq, "aspect ratio AR", aspect_ratio);
  check_taper(eq, taper);
  detail::check_solution(eq, solution);
  double sum = 0.0;
  for (Eigen::Index k = 0; k < solution.coefficients.size(); ++k)
    sum += solution.coefficients[k] * std::sin(solution.harmonics[static_cast<std::size_t>(k)] * phi);
  return walters::detail::finite_result(
      eq, "section lift coefficient C_l",
      2.0 * aspect_ratio * (1.0 + taper) / (1.0 + (taper - 1.0) * std::cos(phi)) * sum);
}

double taper_integral(int n, double taper) {
  constexpr const char* eq = "Eq. (3.15)";
  check::at_least(eq, "harmonic n", n, 1);
  check_taper(eq, taper);
  const auto f = [n, taper](double p) {
    return std::sin(p) * std::sin(n * p) * std::cos(p) / (1.0 + (taper - 1.0) * std::cos(p));
  };
  return walters::detail::finite_result(
      eq, "taper integral I_n",
      boost::math::quadrature::gauss_kronrod<double, 61>::integrate(f, 0.0, std::numbers::pi / 2.0,
                                                                    15, 1e-12));
}

double trapezoidal_wing_lift_location_as_printed(double taper, const CollocationSolution& solution,
                                                 SeriesTerms terms) {
  constexpr const char* eq = "Eq. (3.15)";
  check_taper(eq, taper);
  const double a1 = detail::checked_first_coefficient(eq, solution);
  const Eigen::Index count = terms == SeriesTerms::first_only ? 1 : solution.coefficients.size();
  double sum = 0.0;
  for (Eigen::Index k = 0; k < count; ++k)
    sum += solution.coefficients[k] / a1 * taper_integral(solution.harmonics[static_cast<std::size_t>(k)], taper);
  return walters::detail::finite_result(eq, "lift location y0/s",
                                        2.0 / std::numbers::pi * (1.0 + taper) * sum);
}

} // namespace walters::aero
