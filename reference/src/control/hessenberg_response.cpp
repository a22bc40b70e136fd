#include "hessenberg_response.hpp"

#include "validate.hpp"
#include "walters/control/errors.hpp"
#include "walters/linalg/lapack.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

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
  work_.resize(minus_h_.size());
  x_.resize(bt_.size());
}

double HessenbergResponse::pivot_floor(double omega_max) const {
  return static_cast<double>(n_) * std::numeric_limits<double>::epsilon() *
         std::max(std::max(a_norm_, omega_max), std::numeric_limits<double>::min());
}

// Solves (j omega I - H) X = P^T B by elimination with partial pivoting between adjacent rows
// (by |re| + |im|, LAPACK's cabs1), then G = (C P) X + D.
double HessenbergResponse::at(double omega, Eigen::MatrixXcd& g) {
  const Eigen::Index n = n_, m = m_;
  cd* w = work_.data();
  cd* y = x_.data();
  std::copy(minus_h_.begin(), minus_h_.end(), work_.begin());
  std::copy(bt_.begin(), bt_.end(), x_.begin());
  for (Eigen::Index k = 0; k < n; ++k) w[k * n + k] += cd(0.0, omega);
  for (Eigen::Index k = 0; k + 1 < n; ++k) {
    cd* rk = w + k * n;
    cd* rk1 = rk + n;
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
  double smallest = std::numeric_limits<double>::infinity();
  for (Eigen::Index k = 0; k < n; ++k) smallest = std::min(smallest, modulus(w[k * n + k]));
  if (smallest == 0.0) return 0.0;
  for (Eigen::Index j = 0; j < m; ++j)
    for (Eigen::Index k = n - 1; k >= 0; --k) {
      double re = y[k * m + j].real(), im = y[k * m + j].imag();
      for (Eigen::Index i = k + 1; i < n; ++i) {
        const cd a = w[k * n + i], x = y[i * m + j];
        re -= a.real() * x.real() - a.imag() * x.imag();
        im -= a.real() * x.imag() + a.imag() * x.real();
      }
      y[k * m + j] = smith_divide({re, im}, w[k * n + k]);
    }
  g.resize(p_, m);
  for (Eigen::Index i = 0; i < p_; ++i)
    for (Eigen::Index j = 0; j < m; ++j) {
      double re = d_(i, j), im = 0.0;
      for (Eigen::Index k = 0; k < n; ++k) {
        const cd c = ct_[static_cast<std::size_t>(i * n + k)], x = y[k * m + j];
        re += c.real() * x.real() - c.imag() * x.imag();
        im += c.real() * x.imag() + c.imag() * x.real();
      }
      g(i, j) = {re, im};
    }
  return smallest;
}

void HessenbergResponse::checked_at(double omega, double omega_max, Eigen::MatrixXcd& g) {
  const double pivot = at(omega, g);
  if (!(pivot > pivot_floor(omega_max)))
    throw convergence_error("Section 3.3.3 frequency response", "j omega is an eigenvalue of A",
                            "omega = " + fmt(omega) + " rad/s: smallest pivot " + fmt(pivot));
}

} // namespace walters::control::detail
