#include "walters/control/care_condition.hpp"

#include "care_internal.hpp"
#include "validate.hpp"
#include "walters/control/lyapunov.hpp"
#include "walters/error.hpp"

#include <cmath>

namespace walters::control {

double care_condition_estimate(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                               const Eigen::MatrixXd& q, const Eigen::MatrixXd& r,
                               const Eigen::MatrixXd& k, int iterations) {
  constexpr const char* ref = "Section 3.3.3 CARE condition";
  detail::check_care_problem(ref, a, b, q, r);
  detail::require_shape(ref, "K", k, a.rows(), a.rows());
  detail::require_finite(ref, "K", k);
  check::at_least(ref, "iterations", iterations, 1);
  const double kn = k.norm();
  if (!(kn > 0.0)) throw walters::domain_error(ref, "K must be non-zero, got ||K||_F = 0");
  const Eigen::Index n = a.rows();
  const Eigen::MatrixXd s = detail::riccati_s(b, r);
  const Eigen::MatrixXd acl = a - s * k;
  // The estimate is that of the stabilising solution: Omega is then invertible and the
  // first-order theory applies. Another solution of the CARE (or any K) is refused.
  {
    const Eigen::VectorXcd ev = detail::spectrum(acl);
    Eigen::Index at = 0;
    const double worst = ev.real().maxCoeff(&at);
    if (!(worst < 0.0))
      throw convergence_error(ref, "K not stabilising",
                              "A - B R^-1 B^T K must be Hurwitz (K the stabilising solution), got eigenvalue " +
                                  detail::fmt(ev(at)));
  }
  // Power iteration on Omega^-* Omega^-1 from a fixed symmetric start.
  Eigen::MatrixXd x = Eigen::MatrixXd::Identity(n, n) + Eigen::MatrixXd::Constant(n, n, 0.5 / n);
  x /= x.norm();
  double gain = 0.0;
  for (int it = 0; it < iterations; ++it) {
    const Eigen::MatrixXd y = solve_lyapunov(acl, -x);              // Omega(y) = x
    const Eigen::MatrixXd z = solve_lyapunov(acl.transpose(), -y);  // Omega^*(z) = y
    gain = std::sqrt(z.norm());                                      // ~ ||Omega^-1||
    x = z / z.norm();
  }
  const double terms = q.norm() + 2.0 * a.norm() * kn + s.norm() * kn * kn;
  return detail::require_finite_result(ref, "condition estimate", gain * terms / kn);
}

} // namespace walters::control
