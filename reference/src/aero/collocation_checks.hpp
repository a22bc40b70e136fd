#pragma once
// Private to the library: the check every consumer of a lifting-line series applies.

#include "walters/aero/lifting_line.hpp"
#include "../input_checks.hpp"
#include "walters/error.hpp"

#include <cstddef>
#include <string>

namespace walters::aero::detail {

/// A solution must hold at least A_1, one harmonic n >= 1 per coefficient and finite
/// coefficients (as solve_collocation() returns it).
inline const CollocationSolution& check_solution(const char* eq, const CollocationSolution& solution) {
  if (solution.coefficients.size() < 1)
    throw domain_error(eq, "solution.coefficients must hold at least A_1, got 0 coefficients");
  if (static_cast<std::size_t>(solution.coefficients.size()) != solution.harmonics.size())
    throw domain_error(eq, "solution.harmonics must have one entry per coefficient (" +
                               std::to_string(solution.coefficients.size()) + "), got " +
                               std::to_string(solution.harmonics.size()));
  for (Eigen::Index k = 0; k < solution.coefficients.size(); ++k) {
    if (!std::isfinite(solution.coefficients[k]))
      check::finite(eq, "solution.coefficients(" + std::to_string(k) + ")", solution.coefficients[k]);
    if (solution.harmonics[static_cast<std::size_t>(k)] < 1)
      check::at_least(eq, "solution.harmonics[" + std::to_string(k) + "]",
                      solution.harmonics[static_cast<std::size_t>(k)], 1);
  }
  return solution;
}

/// check_solution() and A_1 > 0; returns A_1.
inline double checked_first_coefficient(const char* eq, const CollocationSolution& solution) {
  check_solution(eq, solution);
  return check::positive(eq, "coefficient A_1 = solution.coefficients(0)", solution.coefficients[0]);
}

} // namespace walters::aero::detail
