#include "walters/aero/rectangular_lifting_line.hpp"

#include "collocation_checks.hpp"
#include "walters/error.hpp"

#include <cmath>
#include <numbers>

namespace walters::aero {

Eigen::MatrixXd rectangular_wing_matrix(double aspect_ratio, int stations) {
  constexpr const char* eq = "Eq. (3.4)";
  check::positive(eq, "aspect ratio AR", aspect_ratio);
  const auto theta = lifting_line_stations(stations);
  const auto n = lifting_line_harmonics(stations);
  Eigen::MatrixXd d(stations, stations);
  for (int j = 0; j < stations; ++j)
    for (int k = 0; k < stations; ++k) {
      const double t = theta[static_cast<std::size_t>(j)];
      const double nk = n[static_cast<std::size_t>(k)];
      d(j, k) = (1.0 + nk * std::numbers::pi / (2.0 * aspect_ratio * std::sin(t))) * std::sin(nk * t);
    }
  walters::detail::finite_result_entries(eq, "matrix entry D_jn (the inputs overflow it)", d);
  return d;
}

CollocationSolution rectangular_wing_coefficients(double aspect_ratio, double alpha_rad,
                                                  int stations) {
  check::finite("Eq. (3.5)", "angle of attack alpha", alpha_rad);
  const Eigen::MatrixXd d = rectangular_wing_matrix(aspect_ratio, stations);
  return solve_collocation(d, Eigen::VectorXd::Constant(stations, alpha_rad),
                           lifting_line_harmonics(stations));
}

double rectangular_wing_lift_coefficient(const CollocationSolution& solution) {
  detail::check_solution("Eq. (3.6)", solution);
  return walters::detail::finite_result(
      "Eq. (3.6)", "lift coefficient C_L", std::numbers::pi * std::numbers::pi / 2.0 * solution.coefficients[0]);
}

double quarter_chord(double chord) {
  check::positive("Eq. (3.8)", "chord c", chord);
  return walters::detail::finite_result("Eq. (3.8)", "result of quarter_chord", chord / 4.0);
}

double rectangular_wing_lift_location(double semi_span, const CollocationSolution& solution,
                                      SeriesTerms terms) {
  check::positive("Eq. (3.9)", "semi-span s", semi_span);
  return walters::detail::finite_result("Eq. (3.9)", "lift location y0",
                                        semi_span * spanwise_lift_location(solution, terms));
}

} // namespace walters::aero
