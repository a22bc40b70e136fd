#include "walters/control/care_alternatives.hpp"
#include "walters/linalg/lapack.hpp"

#include "care_internal.hpp"
#include "balance.hpp"
#include "validate.hpp"
#include "walters/control/errors.hpp"
#include "walters/control/lyapunov.hpp"
#include "walters/error.hpp"


#include <cmath>

namespace walters::control {

namespace {
bool is_hurwitz(const Eigen::MatrixXd& m) {
  return (linalg::eigenvalues(m).real().array() < 0.0).all();
}
} // namespace

IterativeCareSolution solve_care_sign(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                                      const Eigen::MatrixXd& q_in, const Eigen::MatrixXd& r,
                                      int max_iterations) {
  constexpr const char* ref = "Section 3.3.3 CARE (sign function)";
  detail::check_care_problem(ref, a, b, q_in, r);
  check::at_least(ref, "max_iterations", max_iterations, 1);
  const Eigen::Index n = a.rows();
  const Eigen::MatrixXd q = detail::symmetric_part(q_in);
  const Eigen::MatrixXd s = detail::riccati_s(b, r);
  // On balanced coordinates x = D x~ (K = D^-T K~ D^-1): a badly scaled state otherwise makes
  // the first sign iterate numerically singular.
  const Eigen::VectorXd dv = detail::state_balance(a, b, q);
  const Eigen::MatrixXd di = dv.cwiseInverse().asDiagonal(), dd = dv.asDiagonal();
  Eigen::MatrixXd z = detail::hamiltonian(detail::balance_similarity(a, dv), di * s * di, dd * q * dd);
  IterativeCareSolution out;
  bool scaling = true, converged = false;
  for (int it = 0; it < max_iterations; ++it) {
    const Eigen::PartialPivLU<Eigen::MatrixXd> lu(z);
    const Eigen::VectorXd diag = lu.matrixLU().diagonal().cwiseAbs();
    if (!(diag.minCoeff() > 0.0) || !(lu.rcond() > 1e-14))
      throw imaginary_axis_error(ref, "Hamiltonian eigenvalues on the imaginary axis",
                                 "sign iterate " + std::to_string(it) +
                                     " is singular (reciprocal condition " +
                                     detail::fmt(lu.rcond()) + ")");
    double c = 1.0;
    if (scaling) c = std::exp(-diag.array().log().sum() / static_cast<double>(2 * n));
    const Eigen::MatrixXd z_new = 0.5 * (c * z + lu.inverse() / c);
    const double change = (z_new - z).cwiseAbs().colwise().sum().maxCoeff();
    const double size = z.cwiseAbs().colwise().sum().maxCoeff();
    z = z_new;
    out.iterations = it + 1;
    if (change <= 1e-2 * size) scaling = false; // close to sign(H): plain Newton converges fast
    if (change <= 1e-12 * size) {
      converged = true;
      break;
    }
  }
  if (!converged)
    throw convergence_error(ref, "sign iteration did not converge",
                            std::to_string(max_iterations) + " iterations");
  Eigen::MatrixXd lhs(2 * n, n), rhs(2 * n, n);
  lhs << z.topRightCorner(n, n), z.bottomRightCorner(n, n) + Eigen::MatrixXd::Identity(n, n);
  rhs << z.topLeftCorner(n, n) + Eigen::MatrixXd::Identity(n, n), z.bottomLeftCorner(n, n);
  out.K = detail::symmetric_part(di * lhs.colPivHouseholderQr().solve(-rhs) * di);
  out.relative_residual = detail::residual_y(a, detail::riccati_factor(b, r), q, out.K).relative;
  if (!is_hurwitz(a - s * out.K))
    throw convergence_error(ref, "solution not stabilising", "A - B R^-1 B^T K is not Hurwitz");
  return out;
}

IterativeCareSolution solve_care_newton_kleinman(const Eigen::MatrixXd& a,
                                                 const Eigen::MatrixXd& b,
                                                 const Eigen::MatrixXd& q_in,
                                                 const Eigen::MatrixXd& r,
                                                 const Eigen::MatrixXd& g0, int max_iterations) {
  constexpr const char* ref = "Section 3.3.3 CARE (Newton-Kleinman)";
  detail::check_care_problem(ref, a, b, q_in, r);
  detail::require_shape(ref, "G0", g0, b.cols(), a.rows());
  detail::require_finite(ref, "G0", g0);
  check::at_least(ref, "max_iterations", max_iterations, 1);
  const Eigen::MatrixXd q = detail::symmetric_part(q_in);
  const Eigen::MatrixXd rs = detail::symmetric_part(r);
  const Eigen::LLT<Eigen::MatrixXd> llt(rs);
  if (!is_hurwitz(a - b * g0))
    throw convergence_error(ref, "initial gain not stabilising", "A - B G0 is not Hurwitz");
  Eigen::MatrixXd g = g0;
  IterativeCareSolution out;
  Eigen::MatrixXd k_old;
  double change_old = std::numeric_limits<double>::infinity();
  bool settled = false;
  for (int it = 0; it < max_iterations; ++it) {
    const Eigen::MatrixXd k =
        solve_lyapunov(a - b * g, detail::symmetric_part(q + g.transpose() * rs * g));
    out.iterations = it + 1;
    out.K = k;
    g = llt.solve(b.transpose() * k);
    if (it == 0) {
      k_old = k;
      continue;
    }
    const double change = (k - k_old).norm() / std::max(k.norm(), std::numeric_limits<double>::min());
    k_old = k;
    // Quadratic convergence ends at rounding level: stop when the step is negligible or no
    // longer shrinking once small.
    if (change <= 1e-14 || (change >= change_old && change < 1e-8)) {
      settled = true;
      break;
    }
    change_old = change;
  }
  const double best = detail::residual_y(a, detail::riccati_factor(b, r), q, out.K).relative;
  if (!settled)
    throw convergence_error(ref, "Newton-Kleinman iteration did not settle",
                            std::to_string(max_iterations) + " iterations, relative residual " +
                                detail::fmt(best));
  out.relative_residual = best;
  if (!(best <= 1e-10))
    throw convergence_error(ref, "CARE residual above tolerance",
                            "relative residual " + detail::fmt(best) + " > 1e-10");
  if (!is_hurwitz(a - b * g))
    throw convergence_error(ref, "solution not stabilising", "A - B R^-1 B^T K is not Hurwitz");
  return out;
}

} // namespace walters::control
