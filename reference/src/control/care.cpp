#include "walters/control/care.hpp"
#include "walters/linalg/lapack.hpp"

#include "care_internal.hpp"
#include "validate.hpp"
#include "walters/control/errors.hpp"
#include "walters/error.hpp"
#include "walters/control/lyapunov.hpp"
#include "walters/control/ordered_schur.hpp"


#include <cmath>
#include <limits>
#include <utility>

namespace walters::control {

namespace detail {

Eigen::MatrixXd riccati_factor(const Eigen::MatrixXd& b, const Eigen::MatrixXd& r) {
  const Eigen::LLT<Eigen::MatrixXd> llt(symmetric_part(r));
  return llt.matrixL().solve(b.transpose()); // L^{-1} B^T
}

Eigen::MatrixXd riccati_s(const Eigen::MatrixXd& b, const Eigen::MatrixXd& r) {
  const Eigen::MatrixXd y = riccati_factor(b, r);
  return y.transpose() * y;
}

CareResidual residual_y(const Eigen::MatrixXd& a, const Eigen::MatrixXd& y,
                        const Eigen::MatrixXd& q, const Eigen::MatrixXd& k) {
  CareResidual out;
  const Eigen::MatrixXd ka = k * a;
  out.yk = y * k;
  out.r = ka + ka.transpose() + q;
  out.r.noalias() -= out.yk.transpose() * out.yk;
  const double kn = k.norm();
  const double num = out.r.norm();
  // ||S||_F = ||Y^T Y||_F = ||Y Y^T||_F (m x m).
  const double den = q.norm() + 2.0 * a.norm() * kn + (y * y.transpose()).norm() * kn * kn;
  if (den == 0.0)
    out.relative = num == 0.0 ? 0.0 : std::numeric_limits<double>::infinity();
  else
    out.relative = num / den;
  return out;
}

Eigen::MatrixXd hamiltonian(const Eigen::MatrixXd& a, const Eigen::MatrixXd& s,
                            const Eigen::MatrixXd& q) {
  const Eigen::Index n = a.rows();
  Eigen::MatrixXd h(2 * n, 2 * n);
  h << a, -s, -q, -a.transpose();
  return h;
}

void require_stabilisable(const char* care_ref, const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                          double rank_tol, double stability_tol) {
  const PbhResult pbh = pbh_controllability(a, b, true, {rank_tol, stability_tol});
  if (!pbh.passed) {
    const PbhMode& mode = pbh.failing.front();
    throw not_stabilisable_error(
        care_ref, "(A, B) not stabilisable",
        "mode lambda = " + fmt(mode.eigenvalue) + " (not asymptotically stable) has sigma_min([A - lambda I, B]) = " +
            fmt(mode.sigma_min) + " <= PBH threshold " + fmt(pbh.threshold) + "; " +
            std::to_string(pbh.failing.size()) + " such mode(s)");
  }
}

void require_detectable(const char* care_ref, const Eigen::MatrixXd& a, const Eigen::MatrixXd& q,
                        double rank_tol, double stability_tol) {
  const PbhResult pbh = pbh_observability(a, q, true, {rank_tol, stability_tol});
  if (!pbh.passed) {
    const PbhMode& mode = pbh.failing.front();
    throw not_detectable_error(
        care_ref, "(A, Q) not detectable",
        "mode lambda = " + fmt(mode.eigenvalue) + " (not asymptotically stable) has sigma_min([A - lambda I; Q]) = " +
            fmt(mode.sigma_min) + " <= PBH threshold " + fmt(pbh.threshold) + "; " +
            std::to_string(pbh.failing.size()) + " such mode(s)");
  }
}

} // namespace detail

namespace {

constexpr const char* care_ref = "Section 3.3.3 CARE";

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

// A - S K with S = Y^T Y.
Eigen::MatrixXd closed_loop(const Eigen::MatrixXd& a, const Eigen::MatrixXd& y,
                            const Eigen::MatrixXd& k) {
  Eigen::MatrixXd f = a;
  f.noalias() -= y.transpose() * (y * k);
  return f;
}

// Whether A - SK is certified Hurwitz by Lyapunov's theorem with the candidate itself: K > 0 and
// M = -(F^T K + K F) > 0, F = A - SK, imply Re lambda(F) < 0 (for F v = lambda v,
// 2 Re(lambda) v^* K v = -v^* M v). M needs no further product: M = Q + KSK - R(K) exactly, from
// the residual evaluation `res` of this K. Both are tested by Cholesky factorisations of
// K - tau_K I and M - tau_M I, the shifts bounding the rounding errors of forming R(K) and M
// (gamma_j = j eps / (1 - j eps), |fl(X Y) - X Y| <= gamma_j |X| |Y| for inner dimension j, plus
// one eps per sum) and the backward error of the factorisation (|dM| <= gamma_{n+1} |L| |L^T|,
// so ||dM||_2 <= n gamma_{n+1} ||M + dM||_2). False (no verdict) when a factorisation fails,
// e.g. K only semidefinite, Q + KSK singular (a low-rank Q), or the error bounds too large; the
// caller then falls back to the eigenvalues of A - SK. Costs two Cholesky factorisations
// instead of an eigenvalue computation.
bool lyapunov_certifies_hurwitz(const Eigen::MatrixXd& a, const Eigen::MatrixXd& y,
                                const Eigen::MatrixXd& q, const Eigen::MatrixXd& k,
                                const detail::CareResidual& res) {
  const Eigen::Index n = k.rows(), m = y.rows();
  constexpr double u = std::numeric_limits<double>::epsilon();
  const auto gamma = [](double j) { return j * u / (1.0 - j * u); };
  const double nd = static_cast<double>(n), md = static_cast<double>(m);
  const double kn = k.norm(), an = a.norm(), gn = res.yk.norm(), yf = y.norm();
  Eigen::MatrixXd mm = q - res.r;
  mm.noalias() += res.yk.transpose() * res.yk;
  // ||fl(M) - M_exact||_F: twice the error of fl(R) (K A, the two Gram products of Y K, the
  // rounding of Y K itself, the sums), and the sums forming M.
  const double er = 2.0 * gamma(nd + 3.0) * kn * an + gamma(md + 3.0) * gn * gn +
                    2.0 * gamma(nd + 3.0) * gn * yf * kn + 4.0 * u * q.norm();
  const double em = 2.0 * er + 2.0 * u * mm.norm();
  const auto positive_definite = [&](const Eigen::MatrixXd& x, double err) {
    // x_exact > 0 when x - tau I is factorised, tau = 2 (err + n gamma_{n+1} ||x||_F). A shift
    // at or above the smallest diagonal entry cannot succeed: no factorisation then.
    const double tau = 2.0 * (err + nd * gamma(nd + 1.0) * x.norm());
    if (!std::isfinite(tau) || !(tau < x.diagonal().minCoeff())) return false;
    Eigen::MatrixXd shifted = x;
    shifted.diagonal().array() -= tau;
    const Eigen::LLT<Eigen::MatrixXd> llt(shifted);
    return llt.info() == Eigen::Success && (llt.matrixLLT().diagonal().array() > 0.0).all();
  };
  return positive_definite(k, 0.0) && positive_definite(mm, em);
}

// Newton correction from the Hamiltonian's ordered Schur form instead of a new Schur
// decomposition of A - SK. With H~ [U11; U21] = [U11; U21] T11 (balanced H~, T11 the stable
// quasi-triangular block) and K = D^-1 U21 U11^-1 D^-1, A - SK = V T11 V^-1, V = D U11, up to
// the rounding of the Schur form (amplified by the condition of U11). The Newton equation
// (A - SK)^T Delta + Delta (A - SK) = -R(K) becomes T11^T Y + Y T11 = -V^T R(K) V with
// Delta = V^-T Y V^-1: one quasi-triangular Sylvester solve (dtrsyl) and four O(n^3) products.
// Empty when dtrsyl perturbs or scales (the caller then takes the exact step).
Eigen::MatrixXd schur_newton_delta(const Eigen::MatrixXd& t11, const Eigen::MatrixXd& u11,
                                   const Eigen::PartialPivLU<Eigen::MatrixXd>& lu_u11t,
                                   const Eigen::VectorXd& d, const Eigen::MatrixXd& r) {
  const Eigen::Index n = u11.cols();
  Eigen::MatrixXd c(n, n);
  {
    const Eigen::MatrixXd v = d.asDiagonal() * u11; // V = D U11
    const Eigen::MatrixXd rv = r * v;
    c.noalias() = -(v.transpose() * rv);
  }
  double scale = 1.0;
  Eigen::MatrixXd w;
  try {
    // U11^-T Y, Y the solution of T11^T Y + Y T11 = C.
    w = lu_u11t.solve(linalg::solve_sylvester_quasi_triangular(t11, t11, c, true, false, 1, scale));
  } catch (const linalg::lapack_error&) {
    return {};
  }
  if (!(scale == 1.0)) return {};
  // U11^-T (U11^-T Y)^T = (U11^-T Y U11^-1)^T; the caller symmetrises Delta.
  w.transposeInPlace();
  const Eigen::MatrixXd z = lu_u11t.solve(w);
  return d.cwiseInverse().asDiagonal() * z * d.cwiseInverse().asDiagonal();
}

CareSolution solve_care_from_hamiltonian(const Eigen::MatrixXd& a, const Eigen::MatrixXd& q,
                                         const Eigen::MatrixXd& y, const Eigen::VectorXd& d,
                                         const Eigen::VectorXd& dinv, Eigen::MatrixXd&& h,
                                         const CareOptions& options);

} // namespace

Eigen::MatrixXd care_residual(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                              const Eigen::MatrixXd& q, const Eigen::MatrixXd& r,
                              const Eigen::MatrixXd& k) {
  detail::check_care_problem(care_ref, a, b, q, r);
  detail::require_shape(care_ref, "K", k, a.rows(), a.rows());
  detail::require_finite(care_ref, "K", k);
  return detail::require_finite_result(
      care_ref, "residual R(K)", detail::residual_y(a, detail::riccati_factor(b, r), q, k).r);
}

double care_relative_residual(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                              const Eigen::MatrixXd& q, const Eigen::MatrixXd& r,
                              const Eigen::MatrixXd& k) {
  detail::check_care_problem(care_ref, a, b, q, r);
  detail::require_shape(care_ref, "K", k, a.rows(), a.rows());
  detail::require_finite(care_ref, "K", k);
  return detail::require_finite_result(
      care_ref, "relative residual",
      detail::residual_y(a, detail::riccati_factor(b, r), detail::symmetric_part(q), k).relative);
}

CareSolution solve_care(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                        const Eigen::MatrixXd& q_in, const Eigen::MatrixXd& r,
                        const CareOptions& options) {
  detail::check_care_problem(care_ref, a, b, q_in, r);
  // 0 is a valid (unreachable) target: solve_care() then raises convergence_error.
  check::non_negative(care_ref, "options.residual_tolerance", options.residual_tolerance);
  check::non_negative(care_ref, "options.axis_tolerance", options.axis_tolerance);
  check::at_least(care_ref, "options.max_newton_steps", options.max_newton_steps, 0);
  detail::require_pbh_tolerance(care_ref, "options.pbh", options.pbh.rank, options.pbh.stability);
  const Eigen::Index n = a.rows();
  const Eigen::MatrixXd q = detail::symmetric_part(q_in);
  // S = Y^T Y, Y = L^{-1} B^T: the residual and A - SK use the factor (O(n^2 m)).
  const Eigen::MatrixXd y = detail::riccati_factor(b, r);
  Eigen::VectorXd d, dinv;
  // Not stabilisable is the first cause to report (the thesis's existence condition), tested
  // on the balanced (D^-1 A D, D^-1 B) once d is known.
  const auto require_stabilisable = [&] {
    detail::require_stabilisable(care_ref, dinv.asDiagonal() * a * d.asDiagonal(),
                                 dinv.asDiagonal() * b, options.pbh.rank, options.pbh.stability);
  };
  Eigen::MatrixXd h;
  { // The balanced data, released once H is formed (smaller peak heap: fewer page faults).
    const Eigen::MatrixXd s = y.transpose() * y;
    d = options.balance ? symplectic_balance(a, s, q) : Eigen::VectorXd::Ones(n);
    dinv = d.cwiseInverse();
    const Eigen::MatrixXd ab = dinv.asDiagonal() * a * d.asDiagonal();
    const Eigen::MatrixXd sb = dinv.asDiagonal() * s * dinv.asDiagonal();
    const Eigen::MatrixXd qb = d.asDiagonal() * q * d.asDiagonal();
    // The existence conditions are tested on the balanced data: a diagonal state scaling does
    // not change stabilisability or detectability, but it makes the relative PBH threshold
    // meaningful for badly scaled states. Stabilisability needs no test when the solve
    // succeeds: the returned K is verified stabilising, so G = R^-1 B^T K itself makes A - BG
    // Hurwitz. Its PBH test runs only when the solve fails, to name that cause (below).
    if (options.require_detectable) {
      try {
        detail::require_detectable(care_ref, ab, qb, options.pbh.rank, options.pbh.stability);
      } catch (const not_detectable_error&) {
        require_stabilisable();
        throw;
      }
    }
    // Named here: an overflowing S would otherwise surface as the ordered Schur form's "M".
    detail::require_finite_result(care_ref, "B R^-1 B^T (on balanced states)", sb);
    h = detail::hamiltonian(ab, sb, qb);
  }
  try {
    return solve_care_from_hamiltonian(a, q, y, d, dinv, std::move(h), options);
  } catch (const std::exception&) {
    require_stabilisable();
    throw;
  }
}

namespace {

// The Schur method, the Newton refinement and the verification of solve_care() from the
// balanced Hamiltonian h (D^-1 A D, D^-1 S D^-1, D Q D).
CareSolution solve_care_from_hamiltonian(const Eigen::MatrixXd& a, const Eigen::MatrixXd& q,
                                         const Eigen::MatrixXd& y, const Eigen::VectorXd& d,
                                         const Eigen::VectorXd& dinv, Eigen::MatrixXd&& h,
                                         const CareOptions& options) {
  const Eigen::Index n = a.rows();
  const double hnorm = h.norm();
  OrderedSchur schur = detail::stable_ordered_schur_in_place(std::move(h));

  CareSolution out;
  out.hamiltonian_axis_distance = hnorm > 0.0 ? schur.min_abs_real / hnorm : 0.0;
  if (!(schur.min_abs_real > options.axis_tolerance * hnorm) || schur.stable != n)
    throw imaginary_axis_error(
        care_ref, "Hamiltonian eigenvalues on the imaginary axis",
        "min |Re lambda(H)| = " + detail::fmt(schur.min_abs_real) + " <= " +
            detail::fmt(options.axis_tolerance) + " ||H||_F = " +
            detail::fmt(options.axis_tolerance * hnorm) + " (" + std::to_string(schur.stable) +
            " of " + std::to_string(2 * n) + " eigenvalues in the open left half-plane; need " +
            std::to_string(n) + ")");

  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(schur.U.topLeftCorner(n, n).transpose());
  const double rcond = lu.rcond();
  if (!(rcond > 1e3 * std::numeric_limits<double>::epsilon()))
    throw convergence_error(care_ref, "stable invariant subspace is not a graph",
                            "U11 has reciprocal condition " + detail::fmt(rcond) +
                                " (no stabilising solution at working precision)");
  // K = U21 U11^-1, symmetrised: sym(X^T) = sym(X) exactly, so the transpose of the solve
  // (U11^-T U21^T) is not formed.
  Eigen::MatrixXd k = detail::symmetric_part(
      dinv.asDiagonal() *
      detail::symmetric_part(lu.solve(schur.U.bottomLeftCorner(n, n).transpose())) *
      dinv.asDiagonal());
  const Eigen::MatrixXd u11 = schur.U.topLeftCorner(n, n);
  const Eigen::MatrixXd t11 = schur.T.topLeftCorner(n, n);
  schur.U.resize(0, 0); // the 2n x 2n factors are not needed further
  schur.T.resize(0, 0);

  detail::CareResidual res = detail::residual_y(a, y, q, k);
  out.schur_relative_residual = res.relative;
  const double target = 4.0 * std::numeric_limits<double>::epsilon();
  // The first Newton step is always tried (it can improve K's forward accuracy even when the
  // residual is already at rounding level); later steps while the residual keeps falling.
  // The first step is taken with the Hamiltonian's Schur form (schur_newton_delta()); if that
  // is not accepted, or for later steps, the exact Newton step solves the Lyapunov equation
  // of A - SK by its own Schur form.
  for (int step = 0; step < options.max_newton_steps && (step == 0 || res.relative > target);
       ++step) {
    const auto accept = [&](const Eigen::MatrixXd& delta) {
      if (delta.size() == 0) return false;
      Eigen::MatrixXd k_new = detail::symmetric_part(k + delta);
      detail::CareResidual res_new = detail::residual_y(a, y, q, k_new);
      if (!(res_new.relative < res.relative) &&
          !(step == 0 && res_new.relative <= std::max(2.0 * res.relative, target)))
        return false;
      k = std::move(k_new);
      res = std::move(res_new);
      ++out.newton_steps;
      return true;
    };
    if (step == 0 &&
        accept(schur_newton_delta(t11, u11, lu, d, res.r)))
      continue;
    Eigen::MatrixXd delta;
    try {
      delta = solve_lyapunov(closed_loop(a, y, k), res.r);
    } catch (const convergence_error&) {
      break;
    }
    if (!accept(delta)) break;
  }
  const double rel = res.relative;
  out.relative_residual = rel;
  if (!(rel <= options.residual_tolerance))
    throw convergence_error(care_ref, "CARE residual above tolerance",
                            "relative residual " + detail::fmt(rel) + " > " +
                                detail::fmt(options.residual_tolerance) + " after " +
                                std::to_string(out.newton_steps) + " Newton step(s)");
  // The closed-loop poles are the stable eigenvalues of H (the leading block T11 of its ordered
  // Schur form; the balancing is a similarity). The returned K is verified stabilising: by the
  // Lyapunov certificate, else by the eigenvalues of A - SK itself.
  out.closed_loop_poles = schur.values.head(n);
  if (!lyapunov_certifies_hurwitz(a, y, q, k, res)) {
    const Eigen::VectorXcd poles = linalg::eigenvalues(closed_loop(a, y, k));
    if (!hurwitz(poles))
      throw convergence_error(care_ref, "solution not stabilising",
                              "max Re lambda(A - B R^-1 B^T K) = " +
                                  detail::fmt(poles.real().maxCoeff()) + " >= 0");
  }
  out.K = std::move(k);
  return out;
}

} // namespace

CareSolution solve_care(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                        const Eigen::MatrixXd& q, const Eigen::MatrixXd& r) {
  return solve_care(a, b, q, r, CareOptions{});
}

} // namespace walters::control
