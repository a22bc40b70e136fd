#include "walters/control/care.hpp"
#include "walters/linalg/lapack.hpp"

#include "care_internal.hpp"
#include "validate.hpp"
#include "walters/control/errors.hpp"
#include "walters/control/lyapunov.hpp"
#include "walters/control/ordered_schur.hpp"


#include <cmath>
#include <limits>

namespace walters::control {

namespace detail {

Eigen::MatrixXd riccati_s(const Eigen::MatrixXd& b, const Eigen::MatrixXd& r) {
  const Eigen::LLT<Eigen::MatrixXd> llt(symmetric_part(r));
  const Eigen::MatrixXd y = llt.matrixL().solve(b.transpose()); // L^{-1} B^T
  return y.transpose() * y;
}

Eigen::MatrixXd residual_s(const Eigen::MatrixXd& a, const Eigen::MatrixXd& s,
                           const Eigen::MatrixXd& q, const Eigen::MatrixXd& k) {
  const Eigen::MatrixXd ka = k * a;
  return ka + ka.transpose() + q - k * s * k;
}

double relative_residual_s(const Eigen::MatrixXd& a, const Eigen::MatrixXd& s,
                           const Eigen::MatrixXd& q, const Eigen::MatrixXd& k) {
  const Eigen::MatrixXd ka = k * a;
  const double kn = k.norm();
  const double num = (ka + ka.transpose() + q - k * s * k).norm();
  const double den = q.norm() + 2.0 * a.norm() * kn + s.norm() * kn * kn;
  if (den == 0.0) return num == 0.0 ? 0.0 : std::numeric_limits<double>::infinity();
  return num / den;
}

Eigen::MatrixXd hamiltonian(const Eigen::MatrixXd& a, const Eigen::MatrixXd& s,
                            const Eigen::MatrixXd& q) {
  const Eigen::Index n = a.rows();
  Eigen::MatrixXd h(2 * n, 2 * n);
  h << a, -s, -q, -a.transpose();
  return h;
}

void require_stabilisable(const char* ref, const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                          double rank_tol, double stability_tol) {
  const PbhResult pbh = pbh_controllability(a, b, true, {rank_tol, stability_tol});
  if (!pbh.passed) {
    const PbhMode& mode = pbh.failing.front();
    throw not_stabilisable_error(
        ref, "(A, B) not stabilisable",
        "mode lambda = " + fmt(mode.eigenvalue) + " (not asymptotically stable) has sigma_min([A - lambda I, B]) = " +
            fmt(mode.sigma_min) + " <= PBH threshold " + fmt(pbh.threshold) + "; " +
            std::to_string(pbh.failing.size()) + " such mode(s)");
  }
}

void require_detectable(const char* ref, const Eigen::MatrixXd& a, const Eigen::MatrixXd& q,
                        double rank_tol, double stability_tol) {
  const PbhResult pbh = pbh_observability(a, q, true, {rank_tol, stability_tol});
  if (!pbh.passed) {
    const PbhMode& mode = pbh.failing.front();
    throw not_detectable_error(
        ref, "(A, Q) not detectable",
        "mode lambda = " + fmt(mode.eigenvalue) + " (not asymptotically stable) has sigma_min([A - lambda I; Q]) = " +
            fmt(mode.sigma_min) + " <= PBH threshold " + fmt(pbh.threshold) + "; " +
            std::to_string(pbh.failing.size()) + " such mode(s)");
  }
}

} // namespace detail

namespace {

constexpr const char* ref = "Section 3.3.3 CARE";

// Symplectic diagonal balancing: x = D x~ gives A~ = D^-1 A D, S~ = D^-1 S D^-1, Q~ = D Q D,
// i.e. H~ = T^-1 H T with T = diag(D, D^-1). Powers of two keep the scaling exact.
Eigen::VectorXd symplectic_balance(const Eigen::MatrixXd& a, const Eigen::MatrixXd& s,
                                   const Eigen::MatrixXd& q) {
  const Eigen::Index n = a.rows();
  Eigen::MatrixXd aw = a, sw = s, qw = q;
  Eigen::VectorXd d = Eigen::VectorXd::Ones(n);
  for (int sweep = 0; sweep < 40; ++sweep) {
    bool changed = false;
    for (Eigen::Index i = 0; i < n; ++i) {
      // Entries multiplied by d_i: column i of A, row/column i of Q; divided: row i of A,
      // row/column i of S (1-norms, diagonal of A excluded).
      const double c = aw.col(i).cwiseAbs().sum() - std::abs(aw(i, i)) + qw.col(i).cwiseAbs().sum();
      const double r = aw.row(i).cwiseAbs().sum() - std::abs(aw(i, i)) + sw.col(i).cwiseAbs().sum();
      if (!(c > 0.0) || !(r > 0.0)) continue;
      const double target = std::sqrt(r / c);
      const double f = std::exp2(std::round(std::log2(target)));
      if (f == 1.0 || !std::isfinite(f)) continue;
      // Accept only if it reduces c + r noticeably (as LAPACK's balancing does).
      if (c * f + r / f >= 0.95 * (c + r)) continue;
      aw.col(i) *= f;
      aw.row(i) /= f;
      sw.col(i) /= f;
      sw.row(i) /= f;
      qw.col(i) *= f;
      qw.row(i) *= f;
      d(i) *= f;
      changed = true;
    }
    if (!changed) break;
  }
  return d;
}

bool hurwitz(const Eigen::VectorXcd& poles) { return (poles.real().array() < 0.0).all(); }

} // namespace

Eigen::MatrixXd care_residual(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                              const Eigen::MatrixXd& q, const Eigen::MatrixXd& r,
                              const Eigen::MatrixXd& k) {
  detail::check_care_problem(ref, a, b, q, r);
  detail::require_shape(ref, "K", k, a.rows(), a.rows());
  detail::require_finite(ref, "K", k);
  return detail::residual_s(a, detail::riccati_s(b, r), q, k);
}

double care_relative_residual(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                              const Eigen::MatrixXd& q, const Eigen::MatrixXd& r,
                              const Eigen::MatrixXd& k) {
  detail::check_care_problem(ref, a, b, q, r);
  detail::require_shape(ref, "K", k, a.rows(), a.rows());
  detail::require_finite(ref, "K", k);
  return detail::relative_residual_s(a, detail::riccati_s(b, r), detail::symmetric_part(q), k);
}

CareSolution solve_care(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                        const Eigen::MatrixXd& q_in, const Eigen::MatrixXd& r,
                        const CareOptions& options) {
  detail::check_care_problem(ref, a, b, q_in, r);
  const Eigen::Index n = a.rows();
  const Eigen::MatrixXd q = detail::symmetric_part(q_in);
  const Eigen::MatrixXd s = detail::riccati_s(b, r);
  const Eigen::VectorXd d =
      options.balance ? symplectic_balance(a, s, q) : Eigen::VectorXd::Ones(n);
  const Eigen::MatrixXd ab = d.cwiseInverse().asDiagonal() * a * d.asDiagonal();
  const Eigen::MatrixXd sb = d.cwiseInverse().asDiagonal() * s * d.cwiseInverse().asDiagonal();
  const Eigen::MatrixXd qb = d.asDiagonal() * q * d.asDiagonal();
  // The existence conditions are tested on the balanced data: a diagonal state scaling does
  // not change stabilisability or detectability, but it makes the relative PBH threshold
  // meaningful for badly scaled states.
  detail::require_stabilisable(ref, ab, d.cwiseInverse().asDiagonal() * b, options.pbh.rank,
                               options.pbh.stability);
  if (options.require_detectable)
    detail::require_detectable(ref, ab, qb, options.pbh.rank, options.pbh.stability);
  const Eigen::MatrixXd h = detail::hamiltonian(ab, sb, qb);
  const double hnorm = h.norm();

  const OrderedSchur schur = stable_ordered_schur(h);
  CareSolution out;
  out.hamiltonian_axis_distance = hnorm > 0.0 ? schur.min_abs_real / hnorm : 0.0;
  if (!(schur.min_abs_real > options.axis_tolerance * hnorm) || schur.stable != n)
    throw imaginary_axis_error(
        ref, "Hamiltonian eigenvalues on the imaginary axis",
        "min |Re lambda(H)| = " + detail::fmt(schur.min_abs_real) + " <= " +
            detail::fmt(options.axis_tolerance) + " ||H||_F = " +
            detail::fmt(options.axis_tolerance * hnorm) + " (" + std::to_string(schur.stable) +
            " of " + std::to_string(2 * n) + " eigenvalues in the open left half-plane; need " +
            std::to_string(n) + ")");

  const Eigen::MatrixXd u11 = schur.U.topLeftCorner(n, n);
  const Eigen::MatrixXd u21 = schur.U.bottomLeftCorner(n, n);
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(u11.transpose());
  const double rcond = lu.rcond();
  if (!(rcond > 1e3 * std::numeric_limits<double>::epsilon()))
    throw convergence_error(ref, "stable invariant subspace is not a graph",
                            "U11 has reciprocal condition " + detail::fmt(rcond) +
                                " (no stabilising solution at working precision)");
  const Eigen::MatrixXd kb = detail::symmetric_part(lu.solve(u21.transpose()).transpose());
  Eigen::MatrixXd k = detail::symmetric_part(d.cwiseInverse().asDiagonal() * kb *
                                             d.cwiseInverse().asDiagonal());

  double rel = detail::relative_residual_s(a, s, q, k);
  out.schur_relative_residual = rel;
  const double target = 4.0 * std::numeric_limits<double>::epsilon();
  // The first Newton step is always tried (it can improve K's forward accuracy even when the
  // residual is already at rounding level); later steps while the residual keeps falling.
  for (int step = 0; step < options.max_newton_steps && (step == 0 || rel > target); ++step) {
    Eigen::MatrixXd delta;
    try {
      delta = solve_lyapunov(a - s * k, detail::residual_s(a, s, q, k));
    } catch (const convergence_error&) {
      break;
    }
    const Eigen::MatrixXd k_new = detail::symmetric_part(k + delta);
    const double rel_new = detail::relative_residual_s(a, s, q, k_new);
    if (!(rel_new < rel) && !(step == 0 && rel_new <= std::max(2.0 * rel, target))) break;
    k = k_new;
    rel = rel_new;
    ++out.newton_steps;
  }
  out.K = k;
  out.relative_residual = rel;
  out.closed_loop_poles = linalg::eigenvalues(a - s * k);
  if (!(rel <= options.residual_tolerance))
    throw convergence_error(ref, "CARE residual above tolerance",
                            "relative residual " + detail::fmt(rel) + " > " +
                                detail::fmt(options.residual_tolerance) + " after " +
                                std::to_string(out.newton_steps) + " Newton step(s)");
  if (!hurwitz(out.closed_loop_poles))
    throw convergence_error(ref, "solution not stabilising",
                            "max Re lambda(A - B R^-1 B^T K) = " +
                                detail::fmt(out.closed_loop_poles.real().maxCoeff()) + " >= 0");
  return out;
}

CareSolution solve_care(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                        const Eigen::MatrixXd& q, const Eigen::MatrixXd& r) {
  return solve_care(a, b, q, r, CareOptions{});
}

} // namespace walters::control
