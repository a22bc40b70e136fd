#include "walters/control/stabilisability.hpp"

#include "validate.hpp"

#include "walters/linalg/lapack.hpp"

#include <limits>

namespace walters::control {
namespace {

constexpr const char* ref = "Section 3.3.3 PBH test";

// sigma_min of [A - lambda I, B] (n x (n+m), complex), exact (divide-and-conquer SVD).
double pbh_sigma_min(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, std::complex<double> lambda) {
  const Eigen::Index n = a.rows(), m = b.cols();
  Eigen::MatrixXcd p(n, n + m);
  p.leftCols(n) = a.cast<std::complex<double>>();
  p.leftCols(n).diagonal().array() -= lambda;
  p.rightCols(m) = b.cast<std::complex<double>>();
  const Eigen::VectorXd sv = linalg::complex_singular_values(p);
  return sv(n - 1);
}

// Upper estimate of the same sigma_min in O(n^2 m) from the Hessenberg form A = U H U^T
// (computed once): with J the flip permutation, the QR factor R of
// [J (H - lambda I)^* J; (U^T B)^* J] has the singular values of [A - lambda I, B]. The
// Hessenberg block is triangularised by n - 1 Givens rotations, the m dense rows are
// annihilated by n rotations each; then a few inverse iterations on R^* R give
// ||R x|| >= sigma_min for the final unit vector x.
double pbh_sigma_min_estimate(const Eigen::MatrixXd& h, const Eigen::MatrixXd& bt,
                              std::complex<double> lambda) {
  using cd = std::complex<double>;
  const Eigen::Index n = h.rows(), m = bt.cols();
  Eigen::MatrixXcd r(n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) {
      const Eigen::Index ii = n - 1 - j, jj = n - 1 - i; // r(i,j) = conj(Hl(n-1-j, n-1-i))
      cd v = (ii <= jj + 1) ? cd(h(ii, jj)) : cd(0.0);
      if (ii == jj) v -= lambda;
      r(i, j) = std::conj(v);
    }
  Eigen::MatrixXcd extra(m, n);
  for (Eigen::Index k = 0; k < m; ++k)
    for (Eigen::Index j = 0; j < n; ++j) extra(k, j) = std::conj(cd(bt(n - 1 - j, k)));
  const auto rotate = [](cd& x, cd& y, double c, cd s) {
    const cd t = c * x + s * y;
    y = -std::conj(s) * x + c * y;
    x = t;
  };
  const auto givens = [](cd f, cd g, double& c, cd& s) {
    // [c s; -conj(s) c] [f; g] = [rho; 0]
    const double af = std::abs(f), ag = std::abs(g);
    if (ag == 0.0) {
      c = 1.0;
      s = 0.0;
      return;
    }
    if (af == 0.0) {
      c = 0.0;
      s = std::conj(g) / ag;
      return;
    }
    const double nrm = std::hypot(af, ag);
    c = af / nrm;
    s = (f / af) * std::conj(g) / nrm;
  };
  for (Eigen::Index i = 0; i + 1 < n; ++i) {
    double c;
    cd s;
    givens(r(i, i), r(i + 1, i), c, s);
    for (Eigen::Index j = i; j < n; ++j) rotate(r(i, j), r(i + 1, j), c, s);
    r(i + 1, i) = 0.0;
  }
  for (Eigen::Index k = 0; k < m; ++k)
    for (Eigen::Index j = 0; j < n; ++j) {
      double c;
      cd s;
      givens(r(j, j), extra(k, j), c, s);
      for (Eigen::Index l = j; l < n; ++l) rotate(r(j, l), extra(k, l), c, s);
      extra(k, j) = 0.0;
    }
  if (r.diagonal().cwiseAbs().minCoeff() == 0.0) return 0.0;
  Eigen::VectorXcd x = Eigen::VectorXcd::Ones(n);
  for (Eigen::Index i = 0; i < n; ++i) x(i) += cd(0.0, 0.3 * static_cast<double>(i % 3)); // generic start
  x.normalize();
  for (int it = 0; it < 4; ++it) {
    const Eigen::VectorXcd y = r.adjoint().triangularView<Eigen::Lower>().solve(x);
    x = r.triangularView<Eigen::Upper>().solve(y);
    x.normalize();
  }
  return (r.triangularView<Eigen::Upper>() * x).norm();
}

} // namespace

namespace {
PbhResult compressed(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, bool only_unstable,
                     const PbhTolerance& tol, double threshold) {
  const Eigen::Index n = a.rows();
  PbhResult result;
  result.threshold = threshold;
  const Eigen::VectorXcd lambdas = linalg::eigenvalues(a);
  const double stable_below = -tol.stability * a.norm();
  const linalg::Hessenberg hess = linalg::hessenberg(a);
  const Eigen::MatrixXd& h = hess.H;
  const Eigen::MatrixXd bt = hess.Q.transpose() * b;
  for (Eigen::Index i = 0; i < n; ++i) {
    const std::complex<double> lambda = lambdas(i);
    // Modes clearly in the open left half-plane need no test for stabilisability.
    if (only_unstable && lambda.real() < stable_below) continue;
    if (b.cols() == 0) {
      result.passed = false;
      result.failing.push_back({lambda, 0.0});
      continue;
    }
    // The O(n^2 m) upper estimate decides clear passes (estimate > 100 x threshold); the
    // exact SVD decides the rest.
    double s = pbh_sigma_min_estimate(h, bt, lambda);
    if (!(s > 100.0 * result.threshold)) s = pbh_sigma_min(a, b, lambda);
    if (s <= result.threshold) {
      result.passed = false;
      result.failing.push_back({lambda, s});
    }
  }
  return result;
}
} // namespace

PbhResult pbh_controllability(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                              bool only_unstable, const PbhTolerance& tol) {
  detail::require_nonempty_square(ref, "A", a);
  if (b.rows() != a.rows())
    throw dimension_error(ref, "mismatched shapes",
                          "B must have " + std::to_string(a.rows()) + " rows, got " +
                              detail::shape(b));
  detail::require_finite(ref, "A", a);
  detail::require_finite(ref, "B", b);
  const Eigen::Index n = a.rows();
  PbhResult result;
  result.threshold = tol.rank * std::sqrt(a.squaredNorm() + b.squaredNorm());
  if (b.cols() > 0) {
    // sigma_min([X, B]) >= sigma_n(B): a B of full row rank well above the threshold passes
    // every mode at once. Otherwise B may be replaced by F = U_r Sigma_r (F F^T = B B^T up to
    // the dropped singular values below eps sigma_1), which leaves the PBH singular values
    // unchanged and makes the per-mode work O(n^2 r).
    const linalg::ThinSvd svd = linalg::thin_svd(b);
    const Eigen::VectorXd& sv = svd.s;
    if (b.cols() >= n && sv(n - 1) > 100.0 * result.threshold) return result;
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
  detail::require_nonempty_square(ref, "A", a);
  if (c.cols() != a.cols())
    throw dimension_error(ref, "mismatched shapes",
                          "C must have " + std::to_string(a.cols()) + " columns, got " +
                              detail::shape(c));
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
