#include "walters/control/lyapunov.hpp"

#include "validate.hpp"

#include <Eigen/Eigenvalues>

#include <limits>

namespace walters::control {

Eigen::MatrixXd solve_lyapunov(const Eigen::MatrixXd& f, const Eigen::MatrixXd& w) {
  constexpr const char* ref = "Section 3.3.3 Lyapunov equation";
  detail::require_nonempty_square(ref, "F", f);
  detail::require_shape(ref, "W", w, f.rows(), f.cols());
  detail::require_finite(ref, "F", f);
  detail::require_finite(ref, "W", w);
  const Eigen::Index n = f.rows();
  using cmat = Eigen::MatrixXcd;
  const Eigen::ComplexSchur<cmat> schur(f.cast<std::complex<double>>());
  const cmat& u = schur.matrixU();
  const cmat& t = schur.matrixT();
  const cmat c = -(u.adjoint() * w.cast<std::complex<double>>() * u);
  const cmat ts = t.adjoint(); // lower triangular
  const double floor = 10.0 * std::numeric_limits<double>::epsilon() * f.norm();
  cmat y(n, n);
  cmat lhs(n, n);
  for (Eigen::Index j = 0; j < n; ++j) {
    Eigen::VectorXcd rhs = c.col(j);
    if (j > 0) rhs.noalias() -= y.leftCols(j) * t.col(j).head(j);
    lhs = ts;
    lhs.diagonal().array() += t(j, j);
    const double smallest = lhs.diagonal().cwiseAbs().minCoeff();
    if (!(smallest > floor))
      throw convergence_error(ref, "singular Lyapunov equation",
                              "|lambda_i + conj(lambda_j)| = " + detail::fmt(smallest) +
                                  " for an eigenvalue pair of F");
    y.col(j) = lhs.triangularView<Eigen::Lower>().solve(rhs);
  }
  Eigen::MatrixXd x = (u * y * u.adjoint()).real();
  if ((w - w.transpose()).norm() <= detail::symmetry_tol * w.norm()) x = detail::symmetric_part(x);
  return detail::require_finite_result(ref, "solution X", x);
}

} // namespace walters::control
