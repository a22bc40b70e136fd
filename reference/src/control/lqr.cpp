#include "walters/control/lqr.hpp"
#include "walters/linalg/lapack.hpp"

#include "validate.hpp"


namespace walters::control {

LqrResult lqr(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, const Eigen::MatrixXd& q,
              const Eigen::MatrixXd& r, const CareOptions& options) {
  constexpr const char* ref = "Section 3.3.3 LQR";
  detail::check_care_problem(ref, a, b, q, r);
  detail::require_q_psd(ref, q);
  CareOptions opts = options;
  opts.require_detectable = true;
  const CareSolution care = solve_care(a, b, q, r, opts);
  LqrResult out;
  out.K = care.K;
  out.G = Eigen::LLT<Eigen::MatrixXd>(detail::symmetric_part(r)).solve(b.transpose() * care.K);
  out.closed_loop_poles = linalg::eigenvalues(a - b * out.G);
  out.relative_residual = care.relative_residual;
  return out;
}

double optimal_cost(const Eigen::MatrixXd& k, const Eigen::VectorXd& x0) {
  constexpr const char* ref = "Eq. (3.92)";
  detail::require_nonempty_square(ref, "K", k);
  if (x0.size() != k.rows())
    throw dimension_error(ref, "mismatched shapes",
                          "x0 must have " + std::to_string(k.rows()) + " entries, got " +
                              std::to_string(x0.size()));
  detail::require_finite(ref, "K", k);
  detail::require_finite(ref, "x0", x0);
  return x0.dot(k * x0);
}

} // namespace walters::control
