#pragma once
// Internal argument checks of the control toolkit (not installed). Each check throws the
// toolkit's exception for its condition, naming the thesis item given as `ref`.

#include "walters/control/errors.hpp"
#include "walters/error.hpp"
#include "walters/linalg/lapack.hpp"

#include <Eigen/Dense>

#include <cmath>
#include <complex>
#include <string>
#include <string_view>

namespace walters::control::detail {

/// Relative tolerance of the symmetry tests: ||M - M^T||_F <= symmetry_tol * ||M||_F.
inline constexpr double symmetry_tol = 1e-12;

std::string fmt(double value);
std::string fmt(std::complex<double> value);
std::string shape(const Eigen::MatrixXd& m);

void require_nonempty_square(std::string_view ref, std::string_view name, const Eigen::MatrixXd& m);
void require_shape(std::string_view ref, std::string_view name, const Eigen::MatrixXd& m,
                   Eigen::Index rows, Eigen::Index cols);
void require_finite(std::string_view ref, std::string_view name, const Eigen::MatrixXd& m);
void require_finite(std::string_view ref, std::string_view name, const Eigen::VectorXd& v);

/// R symmetric and lambda_min(R) > m eps lambda_max(R).
void require_r_spd(std::string_view ref, const Eigen::MatrixXd& r);
/// ||Q - Q^T||_F <= symmetry_tol ||Q||_F.
void require_q_symmetric(std::string_view ref, const Eigen::MatrixXd& q);
/// lambda_min(Q) >= -psd_tol * max(lambda_max(Q), 0) with psd_tol = 1e-12 (n eps-ish slack).
void require_q_psd(std::string_view ref, const Eigen::MatrixXd& q);

/// PBH tolerances finite and >= 0 (`name`.rank, `name`.stability); walters::domain_error.
void require_pbh_tolerance(std::string_view ref, std::string_view name, double rank,
                           double stability);

/// Checks of a full (A, B, Q, R) problem: shapes, finiteness, R SPD, Q symmetric.
void check_care_problem(std::string_view ref, const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                        const Eigen::MatrixXd& q, const Eigen::MatrixXd& r);

/// A computed matrix must be finite: walters::domain_error `<ref>: <what> must be finite (the
/// inputs overflow it), got a non-finite entry`.
inline const Eigen::MatrixXd& require_finite_result(std::string_view ref, std::string_view what,
                                                    const Eigen::MatrixXd& m) {
  if (!m.allFinite())
    throw walters::domain_error(ref, std::string(what) +
                                         " must be finite (the inputs overflow it), got a "
                                         "non-finite entry");
  return m;
}
inline double require_finite_result(std::string_view ref, std::string_view what, double v) {
  if (!std::isfinite(v))
    throw walters::domain_error(ref, std::string(what) +
                                         " must be finite (the inputs overflow it), got " +
                                         walters::format_value(v));
  return v;
}

/// (M + M^T)/2.
inline Eigen::MatrixXd symmetric_part(const Eigen::MatrixXd& m) { return 0.5 * (m + m.transpose()); }

/// Eigenvalues of a square matrix through LAPACK (linalg::eigenvalues, dgeev), and none for a
/// 0x0 one (a static system has no poles).
inline Eigen::VectorXcd spectrum(const Eigen::MatrixXd& a) {
  return a.size() == 0 ? Eigen::VectorXcd() : linalg::eigenvalues(a);
}

} // namespace walters::control::detail
