#include "walters/control/bryson.hpp"

#include "validate.hpp"
#include "walters/error.hpp"

namespace walters::control {

namespace {
constexpr const char* bryson_ref = "Section 3.3.3 Bryson weights";
}

Eigen::MatrixXd bryson_q(const Eigen::MatrixXd& c, const Eigen::VectorXd& y_max) {
  if (c.rows() == 0 || c.cols() == 0)
    throw dimension_error(bryson_ref, "mismatched shapes", "C must be non-empty, got " + detail::shape(c));
  if (y_max.size() != c.rows())
    throw dimension_error(bryson_ref, "mismatched shapes",
                          "y_max must have " + std::to_string(c.rows()) +
                              " entries (rows of C), got " + std::to_string(y_max.size()));
  detail::require_finite(bryson_ref, "C", c);
  for (Eigen::Index k = 0; k < y_max.size(); ++k)
    check::positive(bryson_ref, "y_max(" + std::to_string(k) + ")", y_max(k));
  const Eigen::VectorXd w = y_max.array().square().inverse();
  Eigen::MatrixXd q = c.transpose() * w.asDiagonal() * c;
  return detail::require_finite_result(bryson_ref, "Q = C' diag(1/y_max^2) C", 0.5 * (q + q.transpose()));
}

Eigen::MatrixXd bryson_r(const Eigen::VectorXd& u_max, double rho) {
  if (u_max.size() == 0)
    throw walters::domain_error(bryson_ref, "u_max must have at least one entry, got 0");
  check::positive(bryson_ref, "rho", rho);
  for (Eigen::Index j = 0; j < u_max.size(); ++j)
    check::positive(bryson_ref, "u_max(" + std::to_string(j) + ")", u_max(j));
  const Eigen::MatrixXd r = (rho * u_max.array().square().inverse()).matrix().asDiagonal();
  return detail::require_finite_result(bryson_ref, "R = rho diag(1/u_max^2)", r);
}

BrysonWeights bryson_weights(const Eigen::MatrixXd& c, const Eigen::VectorXd& y_max,
                             const Eigen::VectorXd& u_max, double rho) {
  return {bryson_q(c, y_max), bryson_r(u_max, rho)};
}

} // namespace walters::control
