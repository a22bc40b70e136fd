#include "walters/control/hinf.hpp"

#include "walters/control/ordered_schur.hpp"
#include "walters/control/stabilisability.hpp"
#include "walters/control/synthesis_errors.hpp"
#include "walters/error.hpp"
#include "walters/linalg/lapack.hpp"
#include "balance.hpp"
#include "validate.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <string>
#include <vector>

namespace walters::control {

namespace {
using Eigen::MatrixXcd;
using Eigen::MatrixXd;
using Eigen::VectorXcd;
using cd = std::complex<double>;

// --------------------------------------------------------------------------------- the norm
double sigma_max_at(const MatrixXd& a, const MatrixXd& b, const MatrixXd& c, const MatrixXd& d, double omega) {
  const Eigen::Index n = a.rows();
  MatrixXcd m = -a.cast<cd>();
  m.diagonal().array() += cd(0.0, omega);
  const MatrixXcd g = c.cast<cd>() * m.partialPivLu().solve(b.cast<cd>()) + d.cast<cd>();
  (void)n;
  // An overflowing G(j omega) has no finite norm: +inf, refused by the caller with its names.
  if (!g.allFinite()) return std::numeric_limits<double>::infinity();
  return linalg::complex_singular_values(g)(0);
}

void require_stable(const char* ref, const std::string& name, const MatrixXd& a) {
  const VectorXcd ev = detail::spectrum(a);
  Eigen::Index at = 0;
  const double worst = ev.real().maxCoeff(&at);
  if (!(worst < 0.0))
    throw unstable_system_error(ref, "system not stable",
                                name + " must be Hurwitz (every eigenvalue with real part < 0: the H-infinity norm is "
                                       "defined here for stable systems only), got eigenvalue " + detail::fmt(ev(at)));
}

// `in` prefixes the matrix names as the caller knows them ("" or "sys.").
HinfNorm norm_on_balanced(const MatrixXd& a, const MatrixXd& b, const MatrixXd& c, const MatrixXd& d);

HinfNorm norm_impl(const MatrixXd& a, const MatrixXd& b, const MatrixXd& c, const MatrixXd& d, const std::string& in) {
  constexpr const char* ref = "Section 6.2 H-infinity norm";
  detail::require_nonempty_square(ref, in + "A", a);
  const Eigen::Index n = a.rows();
  if (b.rows() != n || b.cols() == 0)
    throw dimension_error(ref, "mismatched shapes", in + "B must be " + std::to_string(n) + "xm with m >= 1, got " + detail::shape(b));
  if (c.cols() != n || c.rows() == 0)
    throw dimension_error(ref, "mismatched shapes", in + "C must be px" + std::to_string(n) + " with p >= 1, got " + detail::shape(c));
  detail::require_shape(ref, in + "D", d, c.rows(), b.cols());
  detail::require_finite(ref, in + "A", a);
  detail::require_finite(ref, in + "B", b);
  detail::require_finite(ref, in + "C", c);
  detail::require_finite(ref, in + "D", d);
  require_stable(ref, in + "A", a);
  // On balanced state coordinates: the imaginary-axis test below compares with ||H||_F.
  const Eigen::VectorXd sc = detail::state_balance(a, b, c);
  const MatrixXd ab = detail::balance_similarity(a, sc), bb = sc.cwiseInverse().asDiagonal() * b, cb = c * sc.asDiagonal();
  // The norm is scaled to about 1 by a power of two (exact): the Hamiltonian test squares
  // gamma, which overflows from norms near 1e154 on although the norm itself is finite.
  double est = d.size() ? linalg::singular_values(d)(0) : 0.0;
  for (const double w : {0.0, detail::spectrum(ab).cwiseAbs().minCoeff()}) est = std::max(est, sigma_max_at(ab, bb, cb, d, w));
  detail::require_finite_result(ref, "the H-infinity norm of (" + in + "A, " + in + "B, " + in + "C, " + in + "D)", est);
  const double sigma = est > 0.0 ? std::ldexp(1.0, std::ilogb(est)) : 1.0;
  HinfNorm out = norm_on_balanced(ab, bb, cb / sigma, d / sigma);
  out.norm *= sigma;
  return out;
}

HinfNorm norm_on_balanced(const MatrixXd& a, const MatrixXd& b, const MatrixXd& c, const MatrixXd& d) {
  constexpr const char* ref = "Section 6.2 H-infinity norm";
  const Eigen::Index n = a.rows();
  const Eigen::Index m = b.cols(), p = c.rows();
  // Initial lower bound: D, G(0) and G at the pole of the largest |Im/Re|/|lambda|.
  const VectorXcd ev = detail::spectrum(a);
  double omega_p = 0.0, best = -1.0;
  bool complex_pole = false;
  for (const cd& l : ev)
    if (l.imag() != 0.0) {
      const double r = std::abs(l.imag() / l.real()) / std::abs(l);
      if (r > best) best = r, omega_p = std::abs(l), complex_pole = true;
    }
  if (!complex_pole) omega_p = ev.cwiseAbs().minCoeff();
  HinfNorm out;
  const double sd = d.size() ? linalg::singular_values(d)(0) : 0.0;
  out.norm = sd;
  out.omega = std::numeric_limits<double>::infinity();
  const auto consider = [&](double w) {
    const double sv = sigma_max_at(a, b, c, d, w);
    if (sv > out.norm) out.norm = sv, out.omega = w;
    return sv;
  };
  for (const double w : {0.0, omega_p}) consider(w);
  // A logarithmic grid over the poles' range (10 points a decade, at most 200): near-optimal
  // H-infinity loops are nearly all-pass, and on such a flat peak the Hamiltonian test below
  // cannot tell the crossing eigenvalues from the axis; the grid and the local refinement
  // find that peak by evaluation.
  const double lam_lo = std::max(ev.cwiseAbs().minCoeff(), 1e-300), lam_hi = ev.cwiseAbs().maxCoeff();
  const double g_lo = std::log10(lam_lo) - 1.0, g_hi = std::log10(std::max(lam_hi, lam_lo)) + 1.0;
  const int grid = static_cast<int>(std::clamp(10.0 * (g_hi - g_lo), 20.0, 200.0));
  std::vector<double> gw(static_cast<std::size_t>(grid) + 1), gs(gw.size());
  for (int k = 0; k <= grid; ++k) {
    const auto i = static_cast<std::size_t>(k);
    gw[i] = std::pow(10.0, g_lo + (g_hi - g_lo) * k / grid);
    gs[i] = consider(gw[i]);
  }
  if (out.norm == 0.0) return {0.0, 0.0};
  const double step = (g_hi - g_lo) / grid * std::log(10.0);
  constexpr double eps = 1e-10;
  // Golden-section maximisation of sigma_max over log(omega) within one grid step of the
  // best frequency.
  const auto refine_at = [&](double omega) {
    if (!(omega > 0.0) || !std::isfinite(omega)) return;
    constexpr double golden = 0.6180339887498949;
    double lo = std::log(omega) - step, hi = std::log(omega) + step;
    double x1 = hi - golden * (hi - lo), x2 = lo + golden * (hi - lo);
    double f1 = consider(std::exp(x1)), f2 = consider(std::exp(x2));
    for (int i = 0; i < 80 && hi - lo > 1e-13 * std::max(1.0, std::abs(lo)); ++i) {
      if (f1 < f2) lo = x1, x1 = x2, f1 = f2, x2 = lo + golden * (hi - lo), f2 = consider(std::exp(x2));
      else hi = x2, x2 = x1, f2 = f1, x1 = hi - golden * (hi - lo), f1 = consider(std::exp(x1));
    }
  };
  const auto refine = [&] { refine_at(out.omega); };
  // Every local maximum of the grid within 1e-6 of the best (a flat peak has several).
  for (std::size_t i = 1; i + 1 < gw.size(); ++i)
    if (gs[i] >= gs[i - 1] && gs[i] >= gs[i + 1] && gs[i] >= (1.0 - 1e-6) * out.norm) refine_at(gw[i]);
  refine();
  for (int round = 0; round < 4; ++round) {
    for (int iter = 0; iter < 60; ++iter) {
      const double gamma = (1.0 + 2.0 * eps) * out.norm;
      const MatrixXd r = d.transpose() * d - gamma * gamma * MatrixXd::Identity(m, m);
      const MatrixXd s = d * d.transpose() - gamma * gamma * MatrixXd::Identity(p, p);
      const Eigen::LDLT<MatrixXd> rl(r), sl(s);
      MatrixXd h(2 * n, 2 * n);
      h.topLeftCorner(n, n) = a - b * rl.solve(d.transpose() * c);
      h.topRightCorner(n, n) = -gamma * b * rl.solve(b.transpose());
      h.bottomLeftCorner(n, n) = gamma * c.transpose() * sl.solve(c);
      h.bottomRightCorner(n, n) = -a.transpose() + c.transpose() * d * rl.solve(b.transpose());
      const VectorXcd he = detail::spectrum(h);
      const double scale = h.norm();
      std::vector<double> w;
      for (const cd& l : he)
        // Lenient on purpose: near the peak the two crossing eigenvalues nearly coalesce and
        // their computed real parts are of order sqrt(eps) |lambda|; a false candidate only
        // costs one evaluation of sigma_max (the bound is raised by evaluations alone).
        if (l.imag() >= 0.0 && std::abs(l.real()) <= 1e-5 * std::max(std::abs(l), 1e-6 * scale)) w.push_back(l.imag());
      if (w.empty()) break;
      std::sort(w.begin(), w.end());
      std::vector<double> probe = w;
      for (std::size_t i = 0; i + 1 < w.size(); ++i) probe.push_back(0.5 * (w[i] + w[i + 1]));
      const double before = out.norm;
      for (const double x : probe) consider(x);
      if (out.norm <= (1.0 + 2.0 * eps) * before) break; // no progress: converged to tolerance
      if (iter == 59)
        throw convergence_error(ref, "Bruinsma-Steinbuch iteration did not converge",
                                "60 iterations, last lower bound " + detail::fmt(out.norm));
    }
    const double before = out.norm;
    refine();
    if (out.norm <= (1.0 + 2.0 * eps) * before) break;
  }
  if (!std::isfinite(out.omega)) out.omega = 0.0;
  detail::require_finite_result(ref, "the H-infinity norm", out.norm);
  return out;
}

// ------------------------------------------------------------------------------ synthesis
constexpr const char* synth_ref = "Section 6.2 H-infinity synthesis";

// Stabilising solution of A^T X + X A - X S X + Q = 0 from the Hamiltonian
// [A, -S; -Q, -A^T]; throws gamma_not_attainable_error naming `which` when it does not exist.
MatrixXd riccati(const MatrixXd& a, const MatrixXd& s, const MatrixXd& q, const std::string& which, double gamma) {
  const Eigen::Index n = a.rows();
  // X = alpha X~ (alpha a power of two): X~ solves the equation with alpha S and Q / alpha, whose
  // off-diagonal Hamiltonian blocks then have equal norms. stableNorm(): the entries of S grow
  // as 1/gamma^2, and a plain norm() squares them into an overflow (alpha = 0) from ~1e154 on.
  const double sn = s.stableNorm(), qn = q.stableNorm();
  const double alpha = (sn > 0.0 && qn > 0.0) ? std::exp2(std::round(0.5 * std::log2(qn / sn))) : 1.0;
  MatrixXd h(2 * n, 2 * n);
  h << a, -alpha * s, -q / alpha, -a.transpose();
  const OrderedSchur sch = stable_ordered_schur(h);
  const std::string at = " at gamma = " + detail::fmt(gamma);
  const double hn = h.stableNorm();
  if (sch.stable != n || sch.min_abs_real <= 1e-9 * hn)
    throw gamma_not_attainable_error(synth_ref, which + " Hamiltonian has imaginary-axis eigenvalues",
                                     "its eigenvalues must have |Re lambda| > 1e-9 ||H||_F = " + detail::fmt(1e-9 * hn) +
                                         ", got min |Re lambda| = " + detail::fmt(sch.min_abs_real) + at);
  const MatrixXd u11 = sch.U.topLeftCorner(n, n), u21 = sch.U.bottomLeftCorner(n, n);
  const Eigen::VectorXd sv = linalg::singular_values(u11);
  const double rc = sv(n - 1) / sv(0);
  if (!(rc > 1e-12))
    throw gamma_not_attainable_error(synth_ref, which + " stable subspace is not a graph",
                                     "rcond(U11) must be > 1e-12, got " + detail::fmt(rc) + at);
  MatrixXd x = u11.transpose().partialPivLu().solve(u21.transpose()).transpose();
  x = alpha * detail::symmetric_part(x);
  const MatrixXd res = a.transpose() * x + x * a - x * s * x + q;
  // A residual that cannot be evaluated (overflow to inf, NaN) fails the check: it is never
  // passed for want of a number.
  const double xn = x.stableNorm(), rn = res.stableNorm();
  const double den = q.stableNorm() + 2.0 * a.stableNorm() * xn + s.stableNorm() * xn * xn;
  if (!(std::isfinite(rn) && std::isfinite(den)))
    throw gamma_not_attainable_error(synth_ref, which + " Riccati solution not verifiable",
                                     "its residual must be finite, got ||R||_F = " + detail::fmt(rn) +
                                         " against terms of size " + detail::fmt(den) + at);
  if (!(rn <= 1e-8 * den))
    throw gamma_not_attainable_error(synth_ref, which + " Riccati solution inaccurate (gamma too close to optimal)",
                                     "the relative residual must be <= 1e-8, got " + detail::fmt(rn / den) + at);
  return x;
}

// Full orthogonal completion: [null-space part, range part] of a full-column-rank m.
struct Normaliser {
  MatrixXd theta; // orthogonal, theta^T m = [0; r]
  MatrixXd r_inv; // r^{-1} (square)
};
Normaliser column_normaliser(const MatrixXd& m) {
  const Eigen::Index k = m.cols(), p = m.rows();
  const Eigen::JacobiSVD<MatrixXd> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Normaliser out;
  out.theta.resize(p, p);
  out.theta << svd.matrixU().rightCols(p - k), svd.matrixU().leftCols(k);
  // r = S V^T, r^{-1} = V S^{-1}.
  out.r_inv = svd.matrixV() * svd.singularValues().cwiseInverse().asDiagonal();
  return out;
}

void require_full_rank(const MatrixXd& m, bool columns, const char* name) {
  const Eigen::VectorXd sv = linalg::singular_values(m);
  const Eigen::Index need = columns ? m.cols() : m.rows();
  const Eigen::Index have = std::min(m.rows(), m.cols());
  const double hi = have ? sv(0) : 0.0;
  const double lo = have ? sv(have - 1) : 0.0;
  if (have < need || !(lo > 1e-10 * hi) || !(hi > 0.0))
    throw rank_deficient_error(synth_ref, std::string(name) + (columns ? " lacks full column rank" : " lacks full row rank"),
                               std::string(name) + (columns ? " must have full column rank" : " must have full row rank") +
                                   " (smallest singular value > 1e-10 x largest; the regular problem), got " +
                                   detail::shape(m) + " with smallest singular value " + detail::fmt(lo) + " (largest " +
                                   detail::fmt(hi) + ")");
}

// The plant with D12 = [0; I], D21 = [0 I], D22 = 0: z~ = Tz^T z, w = Tw w~, u = tu u~,
// y~ = ty y.
struct Prepared {
  MatrixXd a, b1, b2, c1, c2, d11;
  MatrixXd tu, ty;
  MatrixXd d22;          // original D22 (the loop shift)
  Eigen::VectorXd d;     // state balancing x = diag(d) x~
  StateSpace system;     // the original plant as one system
  Eigen::Index m1 = 0, m2 = 0, p1 = 0, p2 = 0;
  double d11_bound = 0.0; // max(sigma[D1111 D1112], sigma[D1111; D1121])
};

double sigma_max(const MatrixXd& m) { return m.size() ? linalg::singular_values(m)(0) : 0.0; }

void check_plant(const char* ref, const GeneralizedPlant& p) {
  detail::require_nonempty_square(ref, "A", p.A);
  const Eigen::Index n = p.A.rows();
  const Eigen::Index m1 = p.B1.cols(), m2 = p.B2.cols(), p1 = p.C1.rows(), p2 = p.C2.rows();
  if (m1 == 0 || m2 == 0 || p1 == 0 || p2 == 0)
    throw dimension_error(ref, "mismatched shapes", "B1, B2 need >= 1 column and C1, C2 >= 1 row, got B1 " + detail::shape(p.B1) +
                                                        ", B2 " + detail::shape(p.B2) + ", C1 " + detail::shape(p.C1) + ", C2 " +
                                                        detail::shape(p.C2));
  detail::require_shape(ref, "B1", p.B1, n, m1);
  detail::require_shape(ref, "B2", p.B2, n, m2);
  detail::require_shape(ref, "C1", p.C1, p1, n);
  detail::require_shape(ref, "C2", p.C2, p2, n);
  detail::require_shape(ref, "D11", p.D11, p1, m1);
  detail::require_shape(ref, "D12", p.D12, p1, m2);
  detail::require_shape(ref, "D21", p.D21, p2, m1);
  detail::require_shape(ref, "D22", p.D22, p2, m2);
  const std::pair<const char*, const MatrixXd*> all[] = {{"A", &p.A},     {"B1", &p.B1},   {"B2", &p.B2},
                                                         {"C1", &p.C1},   {"C2", &p.C2},   {"D11", &p.D11},
                                                         {"D12", &p.D12}, {"D21", &p.D21}, {"D22", &p.D22}};
  for (const auto& [name, m] : all) detail::require_finite(ref, name, *m);
}

StateSpace as_system(const GeneralizedPlant& p) {
  const Eigen::Index n = p.A.rows();
  StateSpace s;
  s.A = p.A;
  s.B.resize(n, p.B1.cols() + p.B2.cols());
  s.B << p.B1, p.B2;
  s.C.resize(p.C1.rows() + p.C2.rows(), n);
  s.C << p.C1, p.C2;
  s.D.resize(s.C.rows(), s.B.cols());
  s.D << p.D11, p.D12, p.D21, p.D22;
  return s;
}

Prepared prepare(const GeneralizedPlant& p) {
  const char* ref = synth_ref;
  check_plant(ref, p);
  require_full_rank(p.D12, true, "D12");
  require_full_rank(p.D21, false, "D21");
  // Balanced state coordinates x = D x~ for every decision and solve (the answers transform
  // back exactly; the PBH thresholds and Hamiltonian tolerances are then unit-independent).
  Prepared q;
  {
    MatrixXd bb(p.A.rows(), p.B1.cols() + p.B2.cols()), cc(p.C1.rows() + p.C2.rows(), p.A.rows());
    bb << p.B1, p.B2;
    cc << p.C1, p.C2;
    q.d = detail::state_balance(p.A, bb, cc);
  }
  const MatrixXd ab = detail::balance_similarity(p.A, q.d);
  const MatrixXd b1b = q.d.cwiseInverse().asDiagonal() * p.B1, b2b = q.d.cwiseInverse().asDiagonal() * p.B2;
  const MatrixXd c1b = p.C1 * q.d.asDiagonal(), c2b = p.C2 * q.d.asDiagonal();
  const PbhResult st = pbh_controllability(ab, b2b, true);
  if (!st.passed)
    throw not_stabilisable_error(ref, "(A, B2) not stabilisable",
                                 "(A, B2) must be stabilisable, got mode lambda = " + detail::fmt(st.failing.front().eigenvalue) +
                                     " uncontrollable (sigma_min = " + detail::fmt(st.failing.front().sigma_min) +
                                     " in balanced coordinates) and not asymptotically stable");
  const PbhResult de = pbh_observability(ab, c2b, true);
  if (!de.passed)
    throw not_detectable_error(ref, "(A, C2) not detectable",
                               "(A, C2) must be detectable, got mode lambda = " + detail::fmt(de.failing.front().eigenvalue) +
                                   " unobservable (sigma_min = " + detail::fmt(de.failing.front().sigma_min) +
                                   " in balanced coordinates) and not asymptotically stable");
  q.m1 = p.B1.cols(), q.m2 = p.B2.cols(), q.p1 = p.C1.rows(), q.p2 = p.C2.rows();
  const Normaliser nz = column_normaliser(p.D12);
  const Normaliser nw = column_normaliser(p.D21.transpose()); // D21^T = Tw [0; R21^T]
  q.tu = nz.r_inv;
  q.ty = nw.r_inv.transpose();
  q.a = ab;
  q.b1 = b1b * nw.theta;
  q.b2 = b2b * q.tu;
  q.c1 = nz.theta.transpose() * c1b;
  q.c2 = q.ty * c2b;
  q.d11 = nz.theta.transpose() * p.D11 * nw.theta;
  q.d22 = p.D22;
  q.system = as_system(p);
  const Eigen::Index r1 = q.p1 - q.m2, c1 = q.m1 - q.p2;
  q.d11_bound = std::max(sigma_max(q.d11.topRows(r1)), sigma_max(q.d11.leftCols(c1)));
  return q;
}

// (g^2 I - m m^T)^{-1} for sigma(m) < g (SPD), 0x0 for an empty m.
MatrixXd inv_gap(const MatrixXd& m, double g) {
  const Eigen::Index k = m.rows();
  if (k == 0) return MatrixXd(0, 0);
  MatrixXd e = g * g * MatrixXd::Identity(k, k) - m * m.transpose();
  return e.llt().solve(MatrixXd::Identity(k, k));
}

// Lower Cholesky factor of an SPD matrix (a condition fails when it is not SPD).
MatrixXd chol_lower(const MatrixXd& m, const char* what, const std::string& at) {
  if (m.size() == 0) return m;
  const Eigen::LLT<MatrixXd> llt(detail::symmetric_part(m));
  if (llt.info() != Eigen::Success)
    throw gamma_not_attainable_error(synth_ref, std::string(what) + " not positive definite",
                                     std::string(what) + " must be positive definite (gamma above the D11 bound)" + at);
  return llt.matrixL();
}

// Central controller of the normalised plant (D22 = 0) at gamma, then back to the original
// u, y and D22; closed loop verified stable.
HinfResult controller_at(const Prepared& q, double gamma) {
  const Eigen::Index n = q.a.rows(), m1 = q.m1, m2 = q.m2, p1 = q.p1, p2 = q.p2;
  const Eigen::Index m = m1 + m2, p = p1 + p2, r1 = p1 - m2, c1 = m1 - p2;
  const double g2 = gamma * gamma, ig2 = 1.0 / g2;
  const std::string at = " at gamma = " + detail::fmt(gamma);
  if (!(gamma > q.d11_bound * (1.0 + 1e-12)))
    throw gamma_not_attainable_error(synth_ref, "gamma not above the D11 bound",
                                     "gamma must exceed max(sigma[D1111 D1112], sigma[D1111; D1121]) = " +
                                         detail::fmt(q.d11_bound) + " (the part of D11 no controller reaches), got " +
                                         detail::fmt(gamma));
  MatrixXd b(n, m), c(p, n);
  b << q.b1, q.b2;
  c << q.c1, q.c2;
  MatrixXd d1d(p1, m), dd1(p, m1); // [D11 D12], [D11; D21]
  d1d.leftCols(m1) = q.d11;
  d1d.rightCols(m2) << MatrixXd::Zero(r1, m2), MatrixXd::Identity(m2, m2);
  dd1 << q.d11, MatrixXd::Zero(p2, c1), MatrixXd::Identity(p2, p2);
  MatrixXd r = d1d.transpose() * d1d, rt = dd1 * dd1.transpose();
  r.topLeftCorner(m1, m1).diagonal().array() -= g2;
  rt.topLeftCorner(p1, p1).diagonal().array() -= g2;
  const Eigen::FullPivLU<MatrixXd> rl(r), rtl(rt);
  if (!rl.isInvertible() || !rtl.isInvertible())
    throw gamma_not_attainable_error(synth_ref, "gamma not above the D11 bound",
                                     "R and R~ must be invertible" + at);
  // X_inf: Hamiltonian [A 0; -C1^T C1 -A^T] - [B; -C1^T D1.] R^{-1} [D1.^T C1  B^T].
  const MatrixXd rinv_d1c = rl.solve(d1d.transpose() * q.c1), rinv_bt = rl.solve(b.transpose());
  const MatrixXd ax = q.a - b * rinv_d1c;
  const MatrixXd sx = detail::symmetric_part(b * rinv_bt);
  const MatrixXd qx = detail::symmetric_part(q.c1.transpose() * q.c1 - q.c1.transpose() * d1d * rinv_d1c);
  const MatrixXd x = riccati(ax, sx, qx, "X_inf", gamma);
  // Y_inf: the dual, [A^T 0; -B1 B1^T -A] - [C^T; -B1 D.1^T] R~^{-1} [D.1 B1^T  C].
  const MatrixXd rtinv_db = rtl.solve(dd1 * q.b1.transpose()), rtinv_c = rtl.solve(c);
  const MatrixXd ayt = q.a.transpose() - c.transpose() * rtinv_db;
  const MatrixXd sy = detail::symmetric_part(c.transpose() * rtinv_c);
  const MatrixXd qy = detail::symmetric_part(q.b1 * q.b1.transpose() - q.b1 * dd1.transpose() * rtinv_db);
  const MatrixXd y = riccati(ayt, sy, qy, "Y_inf", gamma);
  const auto lam_min = [](const MatrixXd& mm) {
    return linalg::symmetric_eigenvalues(detail::symmetric_part(mm)).minCoeff();
  };
  const double xm = lam_min(x), ym = lam_min(y);
  if (xm < -1e-9 * std::max(1.0, x.norm()))
    throw gamma_not_attainable_error(synth_ref, "X_inf not positive semidefinite",
                                     "lambda_min(X_inf) must be >= -1e-9 max(1, ||X_inf||_F), got " + detail::fmt(xm) + at);
  if (ym < -1e-9 * std::max(1.0, y.norm()))
    throw gamma_not_attainable_error(synth_ref, "Y_inf not positive semidefinite",
                                     "lambda_min(Y_inf) must be >= -1e-9 max(1, ||Y_inf||_F), got " + detail::fmt(ym) + at);
  const VectorXcd xy = detail::spectrum(x * y);
  const double rho = xy.cwiseAbs().maxCoeff();
  if (!(rho < g2 * (1.0 - 1e-9)))
    throw gamma_not_attainable_error(synth_ref, "spectral radius condition fails",
                                     "rho(X_inf Y_inf) must be < gamma^2 = " + detail::fmt(g2) + ", got " + detail::fmt(rho) + at);
  // Central controller, Zhou-Doyle-Glover Theorem 17.1 (Q = 0).
  const MatrixXd f = -rl.solve(d1d.transpose() * q.c1 + b.transpose() * x);                      // m x n
  const MatrixXd l = -rtl.solve(dd1 * q.b1.transpose() + c * y).transpose();                     // n x p
  const MatrixXd f12 = f.middleRows(c1, p2), f2 = f.bottomRows(m2);
  const MatrixXd l12 = l.middleCols(r1, m2), l2 = l.rightCols(p2);
  const MatrixXd zi = MatrixXd::Identity(n, n) - ig2 * y * x;
  const Eigen::PartialPivLU<MatrixXd> zl(zi);
  const MatrixXd d1111 = q.d11.topLeftCorner(r1, c1), d1112 = q.d11.topRightCorner(r1, p2);
  const MatrixXd d1121 = q.d11.bottomLeftCorner(m2, c1), d1122 = q.d11.bottomRightCorner(m2, p2);
  const MatrixXd gap_rows = inv_gap(d1111, gamma);             // (g^2 I - D1111 D1111^T)^{-1}
  const MatrixXd gap_cols = inv_gap(d1111.transpose(), gamma); // (g^2 I - D1111^T D1111)^{-1}
  const MatrixXd dh11 = (r1 && c1 ? MatrixXd(-d1121 * d1111.transpose() * gap_rows * d1112) : MatrixXd::Zero(m2, p2)) - d1122;
  MatrixXd e12 = MatrixXd::Identity(m2, m2), e21 = MatrixXd::Identity(p2, p2);
  if (c1) e12 -= d1121 * gap_cols * d1121.transpose();
  if (r1) e21 -= d1112.transpose() * gap_rows * d1112;
  const MatrixXd dh12 = chol_lower(e12, "I - D1121 (g^2 I - D1111^T D1111)^-1 D1121^T", at);
  const MatrixXd dh21 = chol_lower(e21, "I - D1112^T (g^2 I - D1111 D1111^T)^-1 D1112", at).transpose();
  const MatrixXd bh2 = zl.solve((q.b2 + l12) * dh12);
  const MatrixXd ch2 = -dh21 * (q.c2 + f12);
  const MatrixXd dh12_inv_dh11 = dh12.triangularView<Eigen::Lower>().solve(dh11);
  const MatrixXd dh21_inv_ch2 = dh21.triangularView<Eigen::Upper>().solve(ch2);
  const MatrixXd bh1 = -zl.solve(l2) + bh2 * dh12_inv_dh11;
  const MatrixXd ch1 = f2 + dh11 * dh21_inv_ch2;
  const MatrixXd ah = q.a + b * f + bh1 * dh21_inv_ch2;
  // Back to the original u and y, K0 = tu K~ ty, and to the plant's state coordinates.
  const Eigen::VectorXd& dd = q.d;
  const MatrixXd a0 = dd.asDiagonal() * ah * dd.cwiseInverse().asDiagonal(), b0 = dd.asDiagonal() * bh1 * q.ty;
  const MatrixXd c0 = q.tu * ch1 * dd.cwiseInverse().asDiagonal(), d0 = q.tu * dh11 * q.ty;
  // Loop shift for D22: u = K0 (y - D22 u).
  HinfResult out;
  const Eigen::Index mu = d0.rows();
  const Eigen::FullPivLU<MatrixXd> wl(MatrixXd::Identity(mu, mu) + d0 * q.d22);
  if (!wl.isInvertible() || wl.rcond() < 1e-12)
    throw convergence_error(synth_ref, "ill-posed loop",
                            "I + D_K0 D22 must be invertible (rcond >= 1e-12), got rcond " + detail::fmt(wl.rcond()) + at);
  const MatrixXd mc0 = wl.solve(c0), md0 = wl.solve(d0);
  out.controller.A = a0 - b0 * q.d22 * mc0;
  out.controller.B = b0 * (MatrixXd::Identity(q.d22.rows(), q.d22.rows()) - q.d22 * md0);
  out.controller.C = mc0;
  out.controller.D = md0;
  out.gamma_bound = gamma;
  out.X = dd.cwiseInverse().asDiagonal() * x * dd.cwiseInverse().asDiagonal();
  out.Y = dd.asDiagonal() * y * dd.asDiagonal();
  out.closed_loop = close_loop(q.system, out.controller, m1, p1);
  out.closed_loop_poles = detail::spectrum(out.closed_loop.A);
  const double re = out.closed_loop_poles.real().maxCoeff();
  if (!(re < 0.0))
    throw gamma_not_attainable_error(synth_ref, "central controller does not stabilise",
                                     "the closed-loop poles must have real part < 0, got largest real part " + detail::fmt(re) + at);
  // The reported gamma is the closed loop's own norm (hinf_norm(), relative accuracy 2e-10);
  // the central controller keeps it below the bound in exact arithmetic, and near the optimum
  // by less than that accuracy: a controller whose evaluated norm exceeds the bound is refused.
  out.gamma = norm_impl(out.closed_loop.A, out.closed_loop.B, out.closed_loop.C, out.closed_loop.D, "closed_loop.").norm;
  if (!(out.gamma <= gamma))
    throw gamma_not_attainable_error(synth_ref, "closed-loop norm exceeds gamma (numerically)",
                                     "the closed loop's H-infinity norm must be <= gamma, got " + detail::fmt(out.gamma) + at);
  return out;
}

void require_gamma(const char* name, double gamma) {
  check::positive(synth_ref, name, gamma);
  if (!std::isfinite(1.0 / (gamma * gamma)))
    throw walters::domain_error(synth_ref, std::string(name) +
                                               " must be large enough that 1/gamma^2 is finite (about 1e-154), got " +
                                               walters::format_value(gamma));
}
} // namespace

double hinf_norm(const MatrixXd& a, const MatrixXd& b, const MatrixXd& c, const MatrixXd& d) {
  return norm_impl(a, b, c, d, "").norm;
}

double hinf_norm(const StateSpace& sys) { return norm_impl(sys.A, sys.B, sys.C, sys.D, "sys.").norm; }

HinfNorm hinf_norm_peak(const StateSpace& sys) { return norm_impl(sys.A, sys.B, sys.C, sys.D, "sys."); }

GeneralizedPlant generalized_plant(const StateSpace& sys, Eigen::Index nmeas, Eigen::Index ncon) {
  constexpr const char* ref = "Section 6.2 generalised plant";
  check_state_space(ref, "sys", sys);
  const Eigen::Index n = sys.A.rows(), m = sys.B.cols(), p = sys.C.rows();
  if (nmeas < 1 || nmeas >= p || ncon < 1 || ncon >= m)
    throw dimension_error(ref, "mismatched shapes",
                          "nmeas must be in [1, " + std::to_string(p - 1) + "] and ncon in [1, " + std::to_string(m - 1) +
                              "] (at least one w and one z remain), got " + std::to_string(nmeas) + ", " +
                              std::to_string(ncon) + " for sys.D " + detail::shape(sys.D));
  const Eigen::Index m1 = m - ncon, p1 = p - nmeas;
  GeneralizedPlant g;
  g.A = sys.A;
  g.B1 = sys.B.leftCols(m1);
  g.B2 = sys.B.rightCols(ncon);
  g.C1 = sys.C.topRows(p1);
  g.C2 = sys.C.bottomRows(nmeas);
  g.D11 = sys.D.topLeftCorner(p1, m1);
  g.D12 = sys.D.topRightCorner(p1, ncon);
  g.D21 = sys.D.bottomLeftCorner(nmeas, m1);
  g.D22 = sys.D.bottomRightCorner(nmeas, ncon);
  (void)n;
  return g;
}

StateSpace to_state_space(const GeneralizedPlant& plant) {
  check_plant("Section 6.2 generalised plant", plant);
  return as_system(plant);
}

HinfResult hinf_controller(const GeneralizedPlant& plant, double gamma) {
  require_gamma("gamma", gamma);
  const Prepared q = prepare(plant);
  return controller_at(q, gamma);
}

HinfResult hinf_synthesis(const GeneralizedPlant& plant, const HinfOptions& options) {
  check::in_open(synth_ref, "options.relative_tolerance", options.relative_tolerance, 0.0, 1.0);
  require_gamma("options.gamma_max", options.gamma_max);
  if (!(options.backoff >= 1.0) || !std::isfinite(options.backoff))
    throw walters::domain_error(synth_ref, "options.backoff must be finite and >= 1, got " + walters::format_value(options.backoff));
  check::at_least(synth_ref, "options.max_iterations", options.max_iterations, 1);
  const Prepared q = prepare(plant);
  HinfResult best;
  bool have = false;
  // lo: the largest gamma that failed (the bisection's lower end); proven: the largest that
  // failed an existence condition itself, not a numerical verification of its controller
  // (which near the optimum can fail by rounding): gamma_lower reports that one.
  double proven = q.d11_bound;
  const auto numerical = [](const gamma_not_attainable_error& e) {
    const std::string& c = e.condition();
    return c.find("numerically") != std::string::npos || c.find("does not stabilise") != std::string::npos ||
           c.find("inaccurate") != std::string::npos || c.find("not verifiable") != std::string::npos ||
           c.find("not a graph") != std::string::npos;
  };
  // A gamma counts as attainable when the central controller exists and is verified.
  const auto attainable = [&](double g) {
    try {
      HinfResult r = controller_at(q, g);
      if (!have || r.gamma < best.gamma) best = std::move(r), have = true;
      return true;
    } catch (const gamma_not_attainable_error& e) {
      if (!numerical(e)) proven = std::max(proven, g);
      return false;
    } catch (const convergence_error&) {
      return false;
    }
  };
  const double gmax = options.gamma_max;
  double lo = q.d11_bound;
  if (!(lo < gmax))
    throw gamma_not_attainable_error(synth_ref, "no gamma attainable",
                                     "options.gamma_max must exceed the D11 bound " + detail::fmt(lo) + ", got " +
                                         detail::fmt(gmax));
  double g = std::min(gmax, std::max(1.0, 2.0 * lo));
  const double start = g;
  int iterations = 1;
  if (attainable(g)) {
    // Downwards: halve below the best closed-loop norm until a gamma fails.
    while (iterations < options.max_iterations && best.gamma > 0.0) {
      const double next = 0.5 * best.gamma;
      if (next <= lo || next < 1e-12 * start) break;
      ++iterations;
      if (!attainable(next)) {
        lo = next;
        break;
      }
    }
  } else {
    lo = g;
    while (true) {
      ++iterations;
      if (g >= gmax || iterations > options.max_iterations)
        throw gamma_not_attainable_error(synth_ref, "no gamma attainable",
                                         "options.gamma_max must be at least the optimal gamma, got " + detail::fmt(gmax) +
                                             " (every gamma tried up to it fails the conditions; " +
                                             std::to_string(iterations - 1) + " tried)");
      g = std::min(2.0 * g, gmax);
      if (attainable(g)) break;
      lo = g;
    }
  }
  // Bisection between the largest failing gamma and the best verified closed-loop norm.
  while (best.gamma > 0.0 && best.gamma - lo > options.relative_tolerance * best.gamma &&
         iterations < options.max_iterations) {
    ++iterations;
    const double hi = best.gamma;
    const double mid = lo > 0.0 ? std::sqrt(lo * hi) : 0.5 * hi;
    if (mid < 1e-12 * start) break;
    if (!attainable(mid)) lo = mid;
  }
  HinfResult out = best;
  if (options.backoff > 1.0 && best.gamma > 0.0) {
    const double gb = options.backoff * best.gamma;
    if (!(gb <= gmax))
      throw walters::domain_error(synth_ref, "options.backoff x gamma_opt must be <= options.gamma_max = " +
                                                 walters::format_value(gmax) + ", got " + walters::format_value(options.backoff) +
                                                 " x " + walters::format_value(best.gamma) + " = " + walters::format_value(gb));
    out = controller_at(q, gb);
  }
  out.gamma_lower = std::min(proven, best.gamma);
  out.iterations = iterations;
  return out;
}

HinfResult hinf_synthesis(const GeneralizedPlant& plant) { return hinf_synthesis(plant, HinfOptions{}); }

} // namespace walters::control
