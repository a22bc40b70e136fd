#include "walters/control/lyapunov.hpp"

#include "validate.hpp"
#include "walters/linalg/lapack.hpp"

#include <limits>

namespace walters::control {

Eigen::MatrixXd solve_lyapunov(const Eigen::MatrixXd& f, const Eigen::MatrixXd& w) {
  constexpr const char* ref = "Section 3.3.3 Lyapunov equation";
  detail::require_nonempty_square(ref, "F", f);
  detail::require_shape(ref, "W", w, f.rows(), f.cols());
  detail::require_finite(ref, "F", f);
  detail::require_finite(ref, "W", w);
  linalg::RealSchur schur;
  try {
    schur = linalg::ordered_real_schur(f);
  } catch (const linalg::lapack_error& e) {
    throw convergence_error(ref, "real Schur form of F not computed", e.what());
  }
  // Singular when lambda_i + conj(lambda_j) = 0 for some pair; the smallest such sum is
  // the distance of the spectrum of F from that of -F^*.
  const double floor = 10.0 * std::numeric_limits<double>::epsilon() * f.norm();
  const Eigen::VectorXcd& lam = schur.values;
  double smallest = std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < lam.size(); ++i)
    for (Eigen::Index j = 0; j < lam.size(); ++j)
      smallest = std::min(smallest, std::abs(lam(i) + std::conj(lam(j))));
  if (!(smallest > floor))
    throw convergence_error(ref, "singular Lyapunov equation",
                            "|lambda_i + conj(lambda_j)| = " + detail::fmt(smallest) +
                                " for an eigenvalue pair of F");
  // F = U T U^T: T^T Y + Y T = -U^T W U, X = U Y U^T.
  const Eigen::MatrixXd& u = schur.U;
  const Eigen::MatrixXd c = -(u.transpose() * w * u);
  double scale = 1.0;
  Eigen::MatrixXd y;
  try {
    y = linalg::solve_sylvester_quasi_triangular(schur.T, schur.T, c, true, false, 1, scale);
  } catch (const linalg::lapack_error& e) {
    throw convergence_error(ref, "singular Lyapunov equation", e.what());
  }
  if (!(scale == 1.0))
    throw convergence_error(ref, "Lyapunov solution overflows",
                            "LAPACK dtrsyl scaled the right-hand side by " + detail::fmt(scale));
  Eigen::MatrixXd x = u * (y / scale) * u.transpose();
  if ((w - w.transpose()).norm() <= detail::symmetry_tol * w.norm()) x = detail::symmetric_part(x);
  return x;
}

} // namespace walters::control
