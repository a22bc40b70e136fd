#include "walters/control/kalman.hpp"

#include "walters/control/care.hpp"
#include "walters/control/stabilisability.hpp"
#include "walters/control/synthesis_errors.hpp"
#include "balance.hpp"
#include "validate.hpp"


#include <cmath>
#include <limits>

namespace walters::control {

namespace {
void require_psd(const char* ref, const char* name, const Eigen::MatrixXd& m, bool definite) {
  const std::string nm(name);
  const double asym = (m - m.transpose()).norm();
  if (asym > detail::symmetry_tol * m.norm())
    throw covariance_error(ref, nm + " not symmetric",
                           nm + " must be symmetric (||" + nm + " - " + nm + "^T||_F <= " + detail::fmt(detail::symmetry_tol) +
                               " ||" + nm + "||_F), got ||" + nm + " - " + nm + "^T||_F = " + detail::fmt(asym));
  const Eigen::VectorXd ev =
      linalg::symmetric_eigenvalues(detail::symmetric_part(m));
  const double hi = ev.maxCoeff(), lo = ev.minCoeff();
  const double eps = std::numeric_limits<double>::epsilon();
  if (definite) {
    const double floor = static_cast<double>(m.rows()) * eps * std::abs(hi);
    if (!(lo > floor) || !(hi > 0.0))
      throw covariance_error(ref, nm + " not positive definite",
                             nm + " must be symmetric positive definite (smallest eigenvalue > p eps lambda_max = " +
                                 detail::fmt(floor) + "), got smallest eigenvalue " + detail::fmt(lo));
  } else if (lo < -1e-12 * std::max(hi, 0.0)) {
    throw covariance_error(ref, nm + " not positive semidefinite",
                           nm + " must be symmetric positive semidefinite (smallest eigenvalue >= -1e-12 lambda_max), "
                                "got smallest eigenvalue " + detail::fmt(lo));
  }
}
} // namespace

KalmanResult kalman(const Eigen::MatrixXd& a, const Eigen::MatrixXd& g, const Eigen::MatrixXd& c,
                    const Eigen::MatrixXd& w, const Eigen::MatrixXd& v) {
  constexpr const char* ref = "Section 6.2 Kalman filter";
  detail::require_nonempty_square(ref, "A", a);
  const Eigen::Index n = a.rows();
  if (g.rows() != n || g.cols() == 0)
    throw dimension_error(ref, "mismatched shapes", "G must be " + std::to_string(n) + "xq with q >= 1, got " + detail::shape(g));
  if (c.cols() != n || c.rows() == 0)
    throw dimension_error(ref, "mismatched shapes", "C must be px" + std::to_string(n) + " with p >= 1, got " + detail::shape(c));
  detail::require_shape(ref, "W", w, g.cols(), g.cols());
  detail::require_shape(ref, "V", v, c.rows(), c.rows());
  detail::require_finite(ref, "A", a);
  detail::require_finite(ref, "G", g);
  detail::require_finite(ref, "C", c);
  detail::require_finite(ref, "W", w);
  detail::require_finite(ref, "V", v);
  require_psd(ref, "V", v, true);
  require_psd(ref, "W", w, false);
  // On balanced state coordinates (x = D x~): the PBH thresholds then do not depend on the
  // units of the states.
  const Eigen::VectorXd d = detail::state_balance(a, Eigen::MatrixXd(n, 0), c);
  const PbhResult det = pbh_observability(detail::balance_similarity(a, d), c * d.asDiagonal(), true);
  if (!det.passed)
    throw not_detectable_error(ref, "(A, C) not detectable",
                               "(A, C) must be detectable, got mode lambda = " + detail::fmt(det.failing.front().eigenvalue) +
                                   " unobservable (sigma_min = " + detail::fmt(det.failing.front().sigma_min) +
                                   " <= " + detail::fmt(det.threshold) + " in balanced coordinates) and not asymptotically stable");
  const Eigen::MatrixXd gwg = detail::symmetric_part(g * detail::symmetric_part(w) * g.transpose());
  // Named here: overflowing G W G^T would otherwise surface as the dual CARE's "Q".
  detail::require_finite_result(ref, "the process-noise covariance G W G^T", gwg);
  CareOptions opts;
  opts.require_detectable = false; // (A, G W^1/2) need only have no uncontrollable mode on the axis
  // Precise sensors (tiny V) and LTR noise make ||H||_F large while slow filter poles stay well
  // resolved (eigenvalue error ~ eps ||H||_F); 1e-13 ||H||_F is still ~500 eps. The residual and
  // Hurwitz checks of solve_care() stay in force.
  opts.axis_tolerance = 1e-13;
  // Scale P = alpha P~ (alpha a power of two, exact): P~ solves the same equation with W/alpha and
  // V/alpha, whose Hamiltonian has blocks of equal norm sqrt(||GWG^T|| ||C^T V^-1 C||). Without it
  // a precise sensor (V ~ 1e-8) inflates ||H|| and a slow mode looks like an axis eigenvalue.
  const Eigen::MatrixXd vs = detail::symmetric_part(v);
  // stableNorm() and a difference of logarithms: norm() squares entries near 1e154 and up, and
  // qn / sn overflows for W, V near 1e+-300 (alpha 0 or inf).
  const double sn = (c.transpose() * Eigen::LLT<Eigen::MatrixXd>(vs).solve(c)).stableNorm(), qn = gwg.stableNorm();
  const double alpha = (sn > 0.0 && qn > 0.0) ? std::exp2(std::round(0.5 * (std::log2(qn) - std::log2(sn)))) : 1.0;
  const CareSolution dual = solve_care(a.transpose(), c.transpose(), gwg / alpha, vs / alpha, opts);
  KalmanResult out;
  out.P = alpha * detail::symmetric_part(dual.K);
  out.L = Eigen::LLT<Eigen::MatrixXd>(detail::symmetric_part(v)).solve(c * out.P).transpose();
  out.estimator_poles = detail::spectrum(a - out.L * c);
  out.relative_residual = dual.relative_residual;
  return out;
}

} // namespace walters::control
