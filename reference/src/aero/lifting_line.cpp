#include "walters/aero/lifting_line.hpp"

#include "walters/error.hpp"

#include "collocation_checks.hpp"

#include <cmath>
#include <numbers>
#include <string>

namespace walters::aero {

std::vector<double> lifting_line_stations(int count) {
  check::at_least("Eq. (3.4)", "number of stations N", count, 1);
  std::vector<double> theta(static_cast<std::size_t>(count));
  for (int j = 1; j <= count; ++j)
    theta[static_cast<std::size_t>(j - 1)] = j == count ? std::numbers::pi / 2.0 : j * std::numbers::pi / (2.0 * count);
  return theta;
}

std::vector<int> lifting_line_harmonics(int count) {
  check::at_least("Eq. (3.4)", "number of stations N", count, 1);
  std::vector<int> n(static_cast<std::size_t>(count));
  for (int k = 0; k < count; ++k) n[static_cast<std::size_t>(k)] = 2 * k + 1;
  return n;
}

CollocationSolution solve_collocation(const Eigen::MatrixXd& matrix, const Eigen::VectorXd& rhs,
                                      std::vector<int> harmonics) {
  constexpr const char* eq = "Eq. (3.5)";
  const auto size = matrix.rows();
  if (size < 1 || matrix.cols() != size || rhs.size() != size ||
      static_cast<Eigen::Index>(harmonics.size()) != size)
    throw domain_error(eq, "collocation matrix must be square and match the right-hand side and "
                           "harmonics, got " +
                               std::to_string(matrix.rows()) + " x " + std::to_string(matrix.cols()) +
                               " with " + std::to_string(rhs.size()) + " right-hand side entries");
  walters::detail::finite_entries(eq, "collocation matrix", matrix);
  walters::detail::finite_entries(eq, "right-hand side rhs", rhs);
  CollocationSolution out;
  out.harmonics = std::move(harmonics);
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(matrix);
  out.rank = static_cast<int>(qr.rank());
  if (out.rank == size) {
    out.coefficients = qr.solve(rhs);
  } else {
    out.least_squares = true;
    out.coefficients = Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd>(matrix).solve(rhs);
  }
  walters::detail::finite_result_entries(eq, "coefficient (the system overflows)", out.coefficients);
  return out;
}

double lift_moment_integral(int n) {
  constexpr const char* eq = "Eq. (3.6)";
  check::at_least(eq, "harmonic n", n, 1);
  if (n % 2 == 0)
    throw domain_error(eq, "harmonic n must be odd (symmetric loading), got " + std::to_string(n));
  // sin(n pi/2) = +1 for n = 1, 5, 9, ... and -1 for n = 3, 7, 11, ...
  const double s = (n % 4 == 1) ? 1.0 : -1.0;
  return -s / (static_cast<double>(n) * n - 4.0);
}

double spanwise_lift_location(const CollocationSolution& solution, SeriesTerms terms) {
  constexpr const char* eq = "Eq. (3.9)";
  const double a1 = detail::checked_first_coefficient(eq, solution);
  const Eigen::Index count = terms == SeriesTerms::first_only ? 1 : solution.coefficients.size();
  double sum = 0.0;
  for (Eigen::Index k = 0; k < count; ++k)
    sum += solution.coefficients[k] * lift_moment_integral(solution.harmonics[static_cast<std::size_t>(k)]);
  return walters::detail::finite_result(eq, "lift location y0/s", 4.0 / (std::numbers::pi * a1) * sum);
}

} // namespace walters::aero
