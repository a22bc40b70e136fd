#include "validate.hpp"
#include "walters/linalg/lapack.hpp"

#include "walters/error.hpp"


#include <limits>

namespace walters::control::detail {

std::string fmt(double value) { return walters::format_value(value); }

std::string fmt(std::complex<double> value) {
  const std::string im = walters::format_value(std::abs(value.imag()));
  return walters::format_value(value.real()) + (value.imag() < 0 ? "-" : "+") + im + "i";
}

std::string shape(const Eigen::MatrixXd& m) {
  return std::to_string(m.rows()) + "x" + std::to_string(m.cols());
}

void require_nonempty_square(std::string_view ref, std::string_view name, const Eigen::MatrixXd& m) {
  if (m.rows() == 0 || m.rows() != m.cols())
    throw dimension_error(ref, "mismatched shapes",
                          std::string(name) + " must be square and non-empty, got " + shape(m));
}

void require_shape(std::string_view ref, std::string_view name, const Eigen::MatrixXd& m,
                   Eigen::Index rows, Eigen::Index cols) {
  if (m.rows() != rows || m.cols() != cols)
    throw dimension_error(ref, "mismatched shapes",
                          std::string(name) + " must be " + std::to_string(rows) + "x" +
                              std::to_string(cols) + ", got " + shape(m));
}

void require_finite(std::string_view ref, std::string_view name, const Eigen::MatrixXd& m) {
  for (Eigen::Index j = 0; j < m.cols(); ++j)
    for (Eigen::Index i = 0; i < m.rows(); ++i)
      if (!std::isfinite(m(i, j)))
        throw non_finite_error(ref, "non-finite entry",
                               std::string(name) + "(" + std::to_string(i) + "," +
                                   std::to_string(j) + ") = " + fmt(m(i, j)));
}

void require_finite(std::string_view ref, std::string_view name, const Eigen::VectorXd& v) {
  for (Eigen::Index i = 0; i < v.size(); ++i)
    if (!std::isfinite(v(i)))
      throw non_finite_error(ref, "non-finite entry",
                             std::string(name) + "(" + std::to_string(i) + ") = " + fmt(v(i)));
}

namespace {
double asymmetry(const Eigen::MatrixXd& m) { return (m - m.transpose()).norm(); }
} // namespace

void require_r_spd(std::string_view ref, const Eigen::MatrixXd& r) {
  const double asym = asymmetry(r);
  if (asym > symmetry_tol * r.norm())
    throw r_not_positive_definite_error(ref, "R not symmetric positive definite",
                                        "||R - R^T||_F = " + fmt(asym) + " > " +
                                            fmt(symmetry_tol) + " ||R||_F");
  const Eigen::VectorXd eig = linalg::symmetric_eigenvalues(r);
  const double lo = eig.minCoeff(), hi = eig.maxCoeff();
  const double floor =
      static_cast<double>(r.rows()) * std::numeric_limits<double>::epsilon() * std::abs(hi);
  if (!(lo > floor) || !(hi > 0.0))
    throw r_not_positive_definite_error(ref, "R not symmetric positive definite",
                                        "smallest eigenvalue of R is " + fmt(lo) +
                                            ", need > m eps lambda_max = " + fmt(floor));
}

void require_q_symmetric(std::string_view ref, const Eigen::MatrixXd& q) {
  const double asym = asymmetry(q);
  if (asym > symmetry_tol * q.norm())
    throw q_not_symmetric_error(ref, "Q not symmetric",
                                "||Q - Q^T||_F = " + fmt(asym) + " > " + fmt(symmetry_tol) +
                                    " ||Q||_F = " + fmt(symmetry_tol * q.norm()));
}

void require_q_psd(std::string_view ref, const Eigen::MatrixXd& q) {
  const Eigen::VectorXd eig = linalg::symmetric_eigenvalues(q);
  const double lo = eig.minCoeff(), hi = eig.maxCoeff();
  const double floor = -1e-12 * std::max(hi, 0.0);
  if (lo < floor)
    throw q_not_positive_semidefinite_error(ref, "Q not positive semidefinite",
                                            "smallest eigenvalue of Q is " + fmt(lo) +
                                                " < -1e-12 lambda_max(Q) = " + fmt(floor));
}

void check_care_problem(std::string_view ref, const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                        const Eigen::MatrixXd& q, const Eigen::MatrixXd& r) {
  require_nonempty_square(ref, "A", a);
  const Eigen::Index n = a.rows();
  if (b.rows() != n || b.cols() == 0)
    throw dimension_error(ref, "mismatched shapes",
                          "B must have " + std::to_string(n) + " rows (as A) and >= 1 column, got " +
                              shape(b));
  require_shape(ref, "Q", q, n, n);
  require_shape(ref, "R", r, b.cols(), b.cols());
  require_finite(ref, "A", a);
  require_finite(ref, "B", b);
  require_finite(ref, "Q", q);
  require_finite(ref, "R", r);
  require_r_spd(ref, r);
  require_q_symmetric(ref, q);
}

} // namespace walters::control::detail
