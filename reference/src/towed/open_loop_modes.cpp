// Open-loop modes of the towed model (3.75) by continuation from its rigid and bending parts.

#include "walters/towed/open_loop_modes.hpp"

#include "walters/error.hpp"

namespace walters::towed {

std::vector<control::NamedMode> open_loop_modes(const Eigen::MatrixXd& A) {
  if (A.rows() != 6 || A.cols() != 6)
    throw walters::domain_error("open-loop modes", "A must be 6x6 (Eq. (3.75)), got " + std::to_string(A.rows()) + "x" +
                                                       std::to_string(A.cols()));
  return control::modes_by_continuation(
      A, {{{0, 1, 2, 3}, {"slow_rigid", "short_period"}}, {{4, 5}, {"bending"}}});
}

} // namespace walters::towed
