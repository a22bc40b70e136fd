#include "walters/control/stabilisability.hpp"

#include "balance.hpp"
#include "validate.hpp"

#include "walters/linalg/lapack.hpp"

#include <cmath>
#include <complex>
#include <limits>
#include <type_traits>

namespace walters::control {
namespace {

constexpr const char* stabilisability_ref = "Section 3.3.3 PBH test";

// sigma_min of [A - lambda I, B] (n x (n+m)), exact (divide-and-conquer SVD); real arithmetic
// for a real lambda (the same singular values at a quarter of the work).
double pbh_sigma_min(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, std::complex<double> lambda) {
  const Eigen::Index n = a.rows(), m = b.cols();
  if (lambda.imag() == 0.0) {
    Eigen::MatrixXd p(n, n + m);
    p.leftCols(n) = a;
    p.leftCols(n).diagonal().array() -= lambda.real();
    p.rightCols(m) = b;
    return linalg::singular_values(p)(n - 1);
  }
  Eigen::MatrixXcd p(n, n + m);
  p.leftCols(n) = a.cast<std::complex<double>>();
  p.leftCols(n).diagonal().array() -= lambda;
  p.rightCols(m) = b.cast<std::complex<double>>();
  const Eigen::VectorXd sv = linalg::complex_singular_values(p);
  return sv(n - 1);
}

// Scalar kernels of the estimate for real and complex arithmetic (the complex product written
// out: no NaN-recovery call in the inner loops).
using cd = std::complex<double>;
inline double conj_of(double x) { return x; }
inline cd conj_of(cd x) { return std::conj(x); }
inline double times(double x, double y) { return x * y; }
inline cd times(cd x, cd y) {
  return {x.real() * y.real() - x.imag() * y.imag(), x.real() * y.imag() + x.imag() * y.real()};
}
inline double abs_of(double x) { return std::abs(x); }
inline double abs_of(cd x) { return std::hypot(x.real(), x.imag()); }

// Upper estimate of the same sigma_min in O(n^2 m) from the Hessenberg form A = U H U^T
// (computed once): with J the flip permutation, the QR factor R of
// [J (H - lambda I)^* J; (U^T B)^* J] has the singular values of [A - lambda I, B]. The
// Hessenberg block is triangularised by n - 1 Givens rotations, the m dense rows are
// annihilated by n rotations each; then a few inverse iterations on R^* R give
// ||R x|| >= sigma_min for the final unit vector x. Scalar = double for a real lambda.
template <class Scalar>
double pbh_sigma_min_estimate(const Eigen::MatrixXd& h, const Eigen::MatrixXd& bt,
                              std::complex<double> lambda_c) {
  using Mat = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  using Vec = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  Scalar lambda;
  if constexpr (std::is_same_v<Scalar, double>)
    lambda = lambda_c.real();
  else
    lambda = lambda_c;
  const Eigen::Index n = h.rows(), m = bt.cols();
  Mat r(n, n);
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index i = 0; i < n; ++i) {
      const Eigen::Index ii = n - 1 - j, jj = n - 1 - i; // r(i,j) = conj(Hl(n-1-j, n-1-i))
      Scalar v = (ii <= jj + 1) ? Scalar(h(ii, jj)) : Scalar(0.0);
      if (ii == jj) v -= lambda;
      r(i, j) = conj_of(v);
    }
  // The dense rows, one per column of `extra` (contiguous in the inner loop below).
  Mat extra(n, m);
  for (Eigen::Index k = 0; k < m; ++k)
    for (Eigen::Index j = 0; j < n; ++j) extra(j, k) = Scalar(bt(n - 1 - j, k));
  const auto rotate = [](Scalar& x, Scalar& y, double c, Scalar s) {
    const Scalar t = c * x + times(s, y);
    y = c * y - times(conj_of(s), x);
    x = t;
  };
  const auto givens = [](Scalar f, Scalar g, double& c, Scalar& s) {
    // [c s; -conj(s) c] [f; g] = [rho; 0]
    const double af = abs_of(f), ag = abs_of(g);
    if (ag == 0.0) {
      c = 1.0;
      s = 0.0;
      return;
    }
    if (af == 0.0) {
      c = 0.0;
      s = conj_of(g) / ag;
      return;
    }
    const double nrm = std::hypot(af, ag);
    c = af / nrm;
    s = times(f / af, conj_of(g)) / nrm;
  };
  for (Eigen::Index i = 0; i + 1 < n; ++i) {
    double c;
    Scalar s;
    givens(r(i, i), r(i + 1, i), c, s);
    for (Eigen::Index j = i; j < n; ++j) rotate(r(i, j), r(i + 1, j), c, s);
    r(i + 1, i) = 0.0;
  }
  for (Eigen::Index k = 0; k < m; ++k) {
    Scalar* e = extra.col(k).data();
    for (Eigen::Index j = 0; j < n; ++j) {
      double c;
      Scalar s;
      givens(r(j, j), e[j], c, s);
      for (Eigen::Index l = j; l < n; ++l) rotate(r(j, l), e[l], c, s);
      e[j] = 0.0;
    }
  }
  if (r.diagonal().cwiseAbs().minCoeff() == 0.0) return 0.0;
  Vec x(n);
  for (Eigen::Index i = 0; i < n; ++i) { // generic start
    if constexpr (std::is_same_v<Scalar, double>)
      x(i) = 1.0 + 0.3 * static_cast<double>(i % 3);
    else
      x(i) = cd(1.0, 0.3 * static_cast<double>(i % 3));
  }
  x.normalize();
  for (int it = 0; it < 4; ++it) {
    const Vec y = r.adjoint().template triangularView<Eigen::Lower>().solve(x);
    x = r.template triangularView<Eigen::Upper>().solve(y);
    x.normalize();
  }
  return (r.template triangularView<Eigen::Upper>() * x).norm();
}

PbhResult compressed(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, bool only_unstable,
                     const PbhTolerance& tol, double threshold) {
  const Eigen::Index n = a.rows();
  PbhResult result;
  result.threshold = threshold;
  const Eigen::VectorXcd lambdas = linalg::eigenvalues(a);
  const double stable_below = -tol.stability * a.norm();
  // The Hessenberg form and U^T B, computed when the first mode needs the estimate.
  Eigen::MatrixXd h, bt;
  for (Eigen::Index i = 0; i < n; ++i) {
    const std::complex<double> lambda = lambdas(i);
    // Modes clearly in the open left half-plane need no test for stabilisability.
    if (only_unstable && lambda.real() < stable_below) continue;
    // LAPACK returns a complex pair adjacently, conj(lambda) next; [A - conj(lambda) I, B] is
    // the complex conjugate of [A - lambda I, B] (A, B real): the same singular values.
    const bool pair = lambda.imag() != 0.0 && i + 1 < n && lambdas(i + 1) == std::conj(lambda);
    double s = 0.0;
    if (b.cols() > 0) {
      if (h.size() == 0) {
        linalg::Hessenberg hess = linalg::hessenberg(a);
        bt = hess.Q.transpose() * b;
        h = std::move(hess.H);
      }
      // The O(n^2 m) upper estimate decides clear passes (estimate > 100 x threshold); the
      // exact SVD decides the rest.
      s = lambda.imag() == 0.0 ? pbh_sigma_min_estimate<double>(h, bt, lambda)
                               : pbh_sigma_min_estimate<cd>(h, bt, lambda);
      if (!(s > 100.0 * result.threshold)) s = pbh_sigma_min(a, b, lambda);
    }
    if (b.cols() == 0 || s <= result.threshold) {
      result.passed = false;
      result.failing.push_back({lambda, s});
      if (pair) result.failing.push_back({lambdas(i + 1), s});
    }
    if (pair) ++i;
  }
  return result;
}
} // namespace

PbhResult pbh_controllability(const Eigen::MatrixXd& a_in, const Eigen::MatrixXd& b_in,
                              bool only_unstable, const PbhTolerance& tol) {
  detail::require_nonempty_square(stabilisability_ref, "A", a_in);
  if (b_in.rows() != a_in.rows())
    throw dimension_error(stabilisability_ref, "mismatched shapes",
                          "B must have " + std::to_string(a_in.rows()) + " rows, got " +
                              detail::shape(b_in));
  detail::require_finite(stabilisability_ref, "A", a_in);
  detail::require_finite(stabilisability_ref, "B", b_in);
  detail::require_pbh_tolerance(stabilisability_ref, "tol", tol.rank, tol.stability);
  // Decided on the balanced pair (D^-1 A D, D^-1 B), D diagonal with powers of two: the rank
  // test then does not depend on the units of the states (issue 22).
  const Eigen::VectorXd d = detail::state_balance(a_in, b_in, Eigen::MatrixXd(0, a_in.rows()));
  const Eigen::MatrixXd a = detail::balance_similarity(a_in, d);
  const Eigen::MatrixXd b = d.cwiseInverse().asDiagonal() * b_in;
  const Eigen::Index n = a.rows();
  PbhResult result;
  result.threshold = detail::require_finite_result(
      stabilisability_ref, "rank threshold tol.rank ||[A B]||_F",
      tol.rank * std::hypot(a.stableNorm(), b.stableNorm()));
  if (b.cols() > 0) {
    // sigma_min([X, B]) >= sigma_n(B): a B of full row rank well above the threshold passes
    // every mode at once. Otherwise B may be replaced by F = U_r Sigma_r (F F^T = B B^T up to
    // the dropped singular values below eps sigma_1), which leaves the PBH singular values
    // unchanged and makes the per-mode work O(n^2 r).
    // The singular values alone first (no vectors: a third of the work for a square B).
    if (b.cols() >= n && linalg::singular_values(b)(n - 1) > 100.0 * result.threshold) return result;
    const linalg::ThinSvd svd = linalg::thin_svd(b);
    const Eigen::VectorXd& sv = svd.s;
    Eigen::Index rank = 0;
    while (rank < sv.size() && sv(rank) > std::numeric_limits<double>::epsilon() * sv(0)) ++rank;
    if (rank < b.cols()) {
      const Eigen::MatrixXd f = svd.U.leftCols(rank) * sv.head(rank).asDiagonal();
      return compressed(a, f, only_unstable, tol, result.threshold);
    }
  }
  return compressed(a, b, only_unstable, tol, result.threshold);
}

PbhResult pbh_observability(const Eigen::MatrixXd& a, const Eigen::MatrixXd& c,
                            bool only_unstable, const PbhTolerance& tol) {
  detail::require_nonempty_square(stabilisability_ref, "A", a);
  if (c.cols() != a.cols())
    throw dimension_error(stabilisability_ref, "mismatched shapes",
                          "C must have " + std::to_string(a.cols()) + " columns, got " +
                              detail::shape(c));
  // Named here: the transposed call below would report A^T and C^T as "A" and "B".
  detail::require_finite(stabilisability_ref, "A", a);
  detail::require_finite(stabilisability_ref, "C", c);
  // sigma([A - lambda I; C]) = sigma([A^T - conj(lambda) I, C^T]); A^T has the same modes.
  return pbh_controllability(a.transpose(), c.transpose(), only_unstable, tol);
}

bool is_controllable(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, const PbhTolerance& tol) {
  return pbh_controllability(a, b, false, tol).passed;
}
bool is_stabilisable(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, const PbhTolerance& tol) {
  return pbh_controllability(a, b, true, tol).passed;
}
bool is_observable(const Eigen::MatrixXd& a, const Eigen::MatrixXd& c, const PbhTolerance& tol) {
  return pbh_observability(a, c, false, tol).passed;
}
bool is_detectable(const Eigen::MatrixXd& a, const Eigen::MatrixXd& c, const PbhTolerance& tol) {
  return pbh_observability(a, c, true, tol).passed;
}

} // namespace walters::control
