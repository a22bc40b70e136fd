#include "hessenberg_response.hpp"

#include "validate.hpp"
#include "walters/control/errors.hpp"
#include "walters/linalg/lapack.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <type_traits>

namespace walters::control::detail {

namespace {
using cd = std::complex<double>;

// The products and quotients are written out: C's complex multiplication and division
// (__muldc3, __divdc3) are library calls that cost more than the whole O(n^2) solve.
inline cd mul(cd a, cd b) {
  return {a.real() * b.real() - a.imag() * b.imag(), a.real() * b.imag() + a.imag() * b.real()};
}

// a / b by Smith's algorithm (no overflow of |b|^2; b finite and non-zero).
inline cd smith_divide(cd a, cd b) {
  const double br = b.real(), bi = b.imag();
  if (std::abs(br) >= std::abs(bi)) {
    const double r = bi / br, d = br + bi * r;
    return {(a.real() + a.imag() * r) / d, (a.imag() - a.real() * r) / d};
  }
  const double r = br / bi, d = bi + br * r;
  return {(a.real() * r + a.imag()) / d, (a.imag() * r - a.real()) / d};
}

inline double cabs1(cd z) { return std::abs(z.real()) + std::abs(z.imag()); }

// |z| without hypot's library call (scaled: no overflow or underflow of the square).
inline double modulus(cd z) {
  const double x = std::abs(z.real()), y = std::abs(z.imag());
  const double hi = std::max(x, y), lo = std::min(x, y);
  if (hi == 0.0 || !std::isfinite(hi)) return hi;
  const double t = lo / hi;
  return hi * std::sqrt(1.0 + t * t);
}
} // namespace

HessenbergResponse::HessenbergResponse(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                                       const Eigen::MatrixXd& c, const Eigen::MatrixXd& d)
    : n_(a.rows()), m_(b.cols()), p_(c.rows()), a_norm_(a.norm()), d_(d) {
  const linalg::Hessenberg hess = linalg::hessenberg(a);
  const Eigen::MatrixXd bt = hess.Q.transpose() * b, ct = c * hess.Q;
  minus_h_.resize(static_cast<std::size_t>(n_ * n_));
  bt_.resize(static_cast<std::size_t>(n_ * m_));
  ct_.resize(static_cast<std::size_t>(p_ * n_));
  for (Eigen::Index i = 0; i < n_; ++i) {
    for (Eigen::Index j = 0; j < n_; ++j) minus_h_[static_cast<std::size_t>(i * n_ + j)] = -cd(hess.H(i, j), 0.0);
    for (Eigen::Index j = 0; j < m_; ++j) bt_[static_cast<std::size_t>(i * m_ + j)] = bt(i, j);
  }
  for (Eigen::Index i = 0; i < p_; ++i)
    for (Eigen::Index j = 0; j < n_; ++j) ct_[static_cast<std::size_t>(i * n_ + j)] = ct(i, j);
  work_.resize(minus_h_.size() * max_batch);
  x_.resize(bt_.size() * max_batch);
}

double HessenbergResponse::pivot_floor(double omega_max) const {
  return static_cast<double>(n_) * std::numeric_limits<double>::epsilon() *
         std::max(std::max(a_norm_, omega_max), std::numeric_limits<double>::min());
}

namespace {
// Solves (j omega_b I - H) X_b = P^T B for `count` <= max_batch frequencies by elimination with
// partial pivoting between adjacent rows (by |re| + |im|, LAPACK's cabs1), then G_b = (C P) X_b
// + D. Each step runs for every frequency of the batch in turn: the solves are independent, so
// the processor overlaps their chains of divisions. N > 0 fixes the order at compile time; N =
// 0 takes it from `n_dynamic`. Each frequency's arithmetic is that of a solve on its own.
template <int N>
void solve(Eigen::Index n_dynamic, Eigen::Index m, Eigen::Index p, const double* omega, int count, const cd* minus_h,
           const cd* bt, const cd* ct, const Eigen::MatrixXd& d, cd* work, cd* x, double* pivot, Eigen::MatrixXcd* g) {
  const Eigen::Index n = N > 0 ? N : n_dynamic;
  const Eigen::Index nn = n * n, nm = n * m;
  for (int b = 0; b < count; ++b) {
    cd* w = work + b * nn;
    std::copy(minus_h, minus_h + nn, w);
    std::copy(bt, bt + nm, x + b * nm);
    for (Eigen::Index k = 0; k < n; ++k) w[k * n + k] += cd(0.0, omega[b]);
  }
  for (Eigen::Index k = 0; k + 1 < n; ++k)
    for (int b = 0; b < count; ++b) {
      cd* rk = work + b * nn + k * n;
      cd* rk1 = rk + n;
      cd* y = x + b * nm;
      if (cabs1(rk1[k]) > cabs1(rk[k])) {
        std::swap_ranges(rk + k, rk + n, rk1 + k);
        std::swap_ranges(y + k * m, y + (k + 1) * m, y + (k + 1) * m);
      }
      if (rk1[k] == 0.0) continue;
      const cd l = smith_divide(rk1[k], rk[k]);
      for (Eigen::Index i = k + 1; i < n; ++i) rk1[i] -= mul(l, rk[i]);
      rk1[k] = 0.0;
      for (Eigen::Index j = 0; j < m; ++j) y[(k + 1) * m + j] -= mul(l, y[k * m + j]);
    }
  for (int b = 0; b < count; ++b) {
    double smallest = std::numeric_limits<double>::infinity();
    for (Eigen::Index k = 0; k < n; ++k) smallest = std::min(smallest, modulus(work[b * nn + k * n + k]));
    pivot[b] = smallest;
  }
  for (Eigen::Index j = 0; j < m; ++j)
    for (Eigen::Index k = n - 1; k >= 0; --k)
      for (int b = 0; b < count; ++b) {
        if (pivot[b] == 0.0) continue;
        const cd* w = work + b * nn;
        cd* y = x + b * nm;
        double re = y[k * m + j].real(), im = y[k * m + j].imag();
        for (Eigen::Index i = k + 1; i < n; ++i) {
          const cd a = w[k * n + i], xi = y[i * m + j];
          re -= a.real() * xi.real() - a.imag() * xi.imag();
          im -= a.real() * xi.imag() + a.imag() * xi.real();
        }
        y[k * m + j] = smith_divide({re, im}, w[k * n + k]);
      }
  for (int b = 0; b < count; ++b) {
    if (pivot[b] == 0.0) continue;
    const cd* y = x + b * nm;
    g[b].resize(p, m);
    for (Eigen::Index i = 0; i < p; ++i)
      for (Eigen::Index j = 0; j < m; ++j) {
        double re = d(i, j), im = 0.0;
        for (Eigen::Index k = 0; k < n; ++k) {
          const cd c = ct[i * n + k], xk = y[k * m + j];
          re += c.real() * xk.real() - c.imag() * xk.imag();
          im += c.real() * xk.imag() + c.imag() * xk.real();
        }
        g[b](i, j) = {re, im};
      }
  }
}
} // namespace

void HessenbergResponse::at_batch(const double* omega, int count, Eigen::MatrixXcd* g, double* pivot) {
  if (count < 1 || count > max_batch) throw std::logic_error("HessenbergResponse::at_batch: count out of range");
  const auto run = [&](auto order) {
    solve<decltype(order)::value>(n_, m_, p_, omega, count, minus_h_.data(), bt_.data(), ct_.data(), d_,
                                  work_.data(), x_.data(), pivot, g);
  };
  switch (n_) { // the orders of the thesis's models (towed 6, maglev 4 to 8) unrolled
    case 2: return run(std::integral_constant<int, 2>{});
    case 3: return run(std::integral_constant<int, 3>{});
    case 4: return run(std::integral_constant<int, 4>{});
    case 5: return run(std::integral_constant<int, 5>{});
    case 6: return run(std::integral_constant<int, 6>{});
    case 7: return run(std::integral_constant<int, 7>{});
    case 8: return run(std::integral_constant<int, 8>{});
    default: return run(std::integral_constant<int, 0>{});
  }
}

double HessenbergResponse::at(double omega, Eigen::MatrixXcd& g) {
  double pivot = 0.0;
  at_batch(&omega, 1, &g, &pivot);
  return pivot;
}

void HessenbergResponse::checked_batch(const double* omega, int count, double omega_max, Eigen::MatrixXcd* g) {
  double pivot[max_batch];
  at_batch(omega, count, g, pivot);
  for (int b = 0; b < count; ++b)
    if (!(pivot[b] > pivot_floor(omega_max)))
      throw convergence_error("Section 3.3.3 frequency response", "j omega is an eigenvalue of A",
                              "omega = " + fmt(omega[b]) + " rad/s: smallest pivot " + fmt(pivot[b]));
}

void HessenbergResponse::checked_at(double omega, double omega_max, Eigen::MatrixXcd& g) {
  checked_batch(&omega, 1, omega_max, &g);
}

} // namespace walters::control::detail
