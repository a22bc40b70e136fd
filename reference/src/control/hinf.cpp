#include "walters/control/hinf.hpp"

#include "walters/control/ordered_schur.hpp"
#include "walters/control/stabilisability.hpp"
#include "walters/control/synthesis_errors.hpp"
#include "walters/error.hpp"
#include "walters/linalg/lapack.hpp"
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
  for (const double w : {0.0, omega_p}) {
    const double s = sigma_max_at(a, b, c, d, w);
    if (s > out.norm) out.norm = s, out.omega = w;
  }
  if (out.norm == 0.0) return {0.0, 0.0};
  constexpr double eps = 1e-10;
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
      if (l.imag() >= 0.0 && std::abs(l.real()) <= 1e-7 * std::max(std::abs(l), 1e-6 * scale)) w.push_back(l.imag());
    if (w.empty()) break;
    std::sort(w.begin(), w.end());
    std::vector<double> probe = w;
    for (std::size_t i = 0; i + 1 < w.size(); ++i) probe.push_back(0.5 * (w[i] + w[i + 1]));
    const double before = out.norm;
    for (const double x : probe) {
      const double sv = sigma_max_at(a, b, c, d, x);
      if (sv > out.norm) out.norm = sv, out.omega = x;
    }
    if (out.norm <= (1.0 + 2.0 * eps) * before) break; // no progress: converged to tolerance
    if (iter == 59)
      throw convergence_error(ref, "Bruinsma-Steinbuch iteration did not converge",
                              "60 iterations, last lower bound " + detail::fmt(out.norm));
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

MatrixXd inv_sqrt(const MatrixXd& m) {
  // m is symmetric positive definite (checked by the caller), so its SVD is U S U^T.
  const linalg::ThinSvd sv = linalg::thin_svd(detail::symmetric_part(m));
  return sv.U * sv.s.cwiseSqrt().cwiseInverse().asDiagonal() * sv.U.transpose();
}

struct Prepared {
  MatrixXd a, b1, b2, c1, c2, d12, d21; // scaled: D12^T D12 = I, D21 D21^T = I
  MatrixXd s1, s2;                      // u = s1 u_scaled, y_scaled = s2 y
  MatrixXd d22;                         // original D22
};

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

Prepared prepare(const GeneralizedPlant& p) {
  const char* ref = synth_ref;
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
  if (p.D11.cwiseAbs().maxCoeff() != 0.0)
    throw walters::domain_error(ref, "D11 must be zero (a direct w-to-z term is not supported), got max |D11_ij| = " +
                                         walters::format_value(p.D11.cwiseAbs().maxCoeff()));
  require_full_rank(p.D12, true, "D12");
  require_full_rank(p.D21, false, "D21");
  const PbhResult st = pbh_controllability(p.A, p.B2, true);
  if (!st.passed)
    throw not_stabilisable_error(ref, "(A, B2) not stabilisable",
                                 "(A, B2) must be stabilisable, got mode lambda = " + detail::fmt(st.failing.front().eigenvalue) +
                                     " uncontrollable (sigma_min = " + detail::fmt(st.failing.front().sigma_min) +
                                     ") and not asymptotically stable");
  const PbhResult de = pbh_observability(p.A, p.C2, true);
  if (!de.passed)
    throw not_detectable_error(ref, "(A, C2) not detectable",
                               "(A, C2) must be detectable, got mode lambda = " + detail::fmt(de.failing.front().eigenvalue) +
                                   " unobservable (sigma_min = " + detail::fmt(de.failing.front().sigma_min) +
                                   ") and not asymptotically stable");
  Prepared q;
  q.s1 = inv_sqrt(p.D12.transpose() * p.D12);
  q.s2 = inv_sqrt(p.D21 * p.D21.transpose());
  q.a = p.A;
  q.b1 = p.B1;
  q.c1 = p.C1;
  q.b2 = p.B2 * q.s1;
  q.d12 = p.D12 * q.s1;
  q.c2 = q.s2 * p.C2;
  q.d21 = q.s2 * p.D21;
  q.d22 = p.D22;
  return q;
}

HinfResult controller_at(const GeneralizedPlant& plant, const Prepared& q, double gamma) {
  const Eigen::Index n = q.a.rows();
  const double g2 = 1.0 / (gamma * gamma);
  const MatrixXd i1 = MatrixXd::Identity(q.c1.rows(), q.c1.rows());
  const MatrixXd iw = MatrixXd::Identity(q.b1.cols(), q.b1.cols());
  // X_inf: (A - B2 D12^T C1)^T X + X (.) - X (B2 B2^T - g2 B1 B1^T) X + C1^T (I - D12 D12^T) C1 = 0.
  const MatrixXd ax = q.a - q.b2 * q.d12.transpose() * q.c1;
  const MatrixXd x = riccati(ax, q.b2 * q.b2.transpose() - g2 * q.b1 * q.b1.transpose(),
                             q.c1.transpose() * (i1 - q.d12 * q.d12.transpose()) * q.c1, "X_inf", gamma);
  // Y_inf: the dual, with (A - B1 D21^T C2)^T.
  const MatrixXd ay = q.a - q.b1 * q.d21.transpose() * q.c2;
  const MatrixXd y = riccati(ay.transpose(), q.c2.transpose() * q.c2 - g2 * q.c1.transpose() * q.c1,
                             q.b1 * (iw - q.d21.transpose() * q.d21) * q.b1.transpose(), "Y_inf", gamma);
  const std::string at = " at gamma = " + detail::fmt(gamma);
  const auto lam_min = [](const MatrixXd& m) {
    return linalg::symmetric_eigenvalues(detail::symmetric_part(m)).minCoeff();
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
  if (!(rho < gamma * gamma * (1.0 - 1e-9)))
    throw gamma_not_attainable_error(synth_ref, "spectral radius condition fails",
                                     "rho(X_inf Y_inf) must be < gamma^2 = " + detail::fmt(gamma * gamma) + ", got " +
                                         detail::fmt(rho) + at);
  // Central controller (scaled coordinates).
  const MatrixXd f = -(q.b2.transpose() * x + q.d12.transpose() * q.c1);
  const MatrixXd l = -(y * q.c2.transpose() + q.b1 * q.d21.transpose());
  const MatrixXd z = (MatrixXd::Identity(n, n) - g2 * y * x).partialPivLu().inverse();
  const MatrixXd ak = q.a + g2 * q.b1 * q.b1.transpose() * x + q.b2 * f + z * l * (q.c2 + g2 * q.d21 * q.b1.transpose() * x);
  HinfResult out;
  out.gamma = gamma;
  out.X = x;
  out.Y = y;
  // Back to the original u and y; then the loop shift for D22.
  const MatrixXd bk = -z * l * q.s2;
  const MatrixXd ck = q.s1 * f;
  out.controller.A = ak - bk * q.d22 * ck;
  out.controller.B = bk;
  out.controller.C = ck;
  out.controller.D = MatrixXd::Zero(ck.rows(), bk.cols());
  StateSpace p;
  p.A = plant.A;
  p.B.resize(n, plant.B1.cols() + plant.B2.cols());
  p.B << plant.B1, plant.B2;
  p.C.resize(plant.C1.rows() + plant.C2.rows(), n);
  p.C << plant.C1, plant.C2;
  p.D.resize(p.C.rows(), p.B.cols());
  p.D << plant.D11, plant.D12, plant.D21, plant.D22;
  const StateSpace cl = close_loop(p, out.controller, plant.B1.cols(), plant.C1.rows());
  out.closed_loop_poles = detail::spectrum(cl.A);
  const double re = out.closed_loop_poles.real().maxCoeff();
  if (!(re < 0.0))
    throw gamma_not_attainable_error(synth_ref, "central controller does not stabilise",
                                     "the closed-loop poles must have real part < 0, got largest real part " + detail::fmt(re) + at);
  return out;
}
} // namespace

double hinf_norm(const MatrixXd& a, const MatrixXd& b, const MatrixXd& c, const MatrixXd& d) {
  return norm_impl(a, b, c, d, "").norm;
}

HinfNorm hinf_norm_peak(const StateSpace& sys) { return norm_impl(sys.A, sys.B, sys.C, sys.D, "sys."); }

HinfResult hinf_controller(const GeneralizedPlant& plant, double gamma) {
  check::positive(synth_ref, "gamma", gamma);
  if (!std::isfinite(1.0 / (gamma * gamma)))
    throw walters::domain_error(synth_ref, "gamma must be large enough that 1/gamma^2 is finite (about 1e-154), got " +
                                               walters::format_value(gamma));
  const Prepared q = prepare(plant);
  return controller_at(plant, q, gamma);
}

HinfResult hinf_synthesis(const GeneralizedPlant& plant, const HinfOptions& options) {
  check::in_open(synth_ref, "options.relative_tolerance", options.relative_tolerance, 0.0, 1.0);
  check::positive(synth_ref, "options.gamma_max", options.gamma_max);
  if (!(options.backoff >= 1.0) || !std::isfinite(options.backoff))
    throw walters::domain_error(synth_ref, "options.backoff must be finite and >= 1, got " + walters::format_value(options.backoff));
  check::at_least(synth_ref, "options.max_iterations", options.max_iterations, 1);
  const Prepared q = prepare(plant);
  const auto attainable = [&](double g) {
    try {
      (void)controller_at(plant, q, g);
      return true;
    } catch (const gamma_not_attainable_error&) {
      return false;
    }
  };
  double hi = 1.0, lo = 0.0;
  int iterations = 0;
  if (attainable(hi)) {
    while (iterations < options.max_iterations) {
      ++iterations;
      const double g = hi / 2.0;
      if (g < 1e-12) break;
      if (attainable(g)) hi = g;
      else {
        lo = g;
        break;
      }
    }
  } else {
    lo = hi;
    while (true) {
      ++iterations;
      hi *= 2.0;
      if (hi > options.gamma_max)
        throw gamma_not_attainable_error(synth_ref, "no gamma attainable",
                                         "options.gamma_max must be at least the optimal gamma, got " +
                                             detail::fmt(options.gamma_max) + " (every gamma up to it fails the DGKF conditions)");
      if (attainable(hi)) break;
      lo = hi;
    }
  }
  while (hi - lo > options.relative_tolerance * hi && iterations < options.max_iterations) {
    ++iterations;
    const double mid = lo > 0.0 ? std::sqrt(lo * hi) : 0.5 * hi;
    (attainable(mid) ? hi : lo) = mid;
  }
  HinfResult out = controller_at(plant, q, hi * options.backoff);
  out.gamma_lower = lo;
  out.iterations = iterations;
  return out;
}

HinfResult hinf_synthesis(const GeneralizedPlant& plant) { return hinf_synthesis(plant, HinfOptions{}); }

} // namespace walters::control
