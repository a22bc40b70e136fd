#include "walters/control/frequency_response.hpp"
#include "walters/linalg/lapack.hpp"

#include "validate.hpp"
#include "walters/error.hpp"


#include <cmath>
#include <limits>
#include <numbers>

namespace walters::control {

namespace {
constexpr const char* frequency_response_ref = "Section 3.3.3 frequency response";

void check_index(const FrequencyResponse& f, Eigen::Index out, Eigen::Index in) {
  const Eigen::Index p = f.values.empty() ? 0 : f.values.front().rows();
  const Eigen::Index m = f.values.empty() ? 0 : f.values.front().cols();
  if (out < 0 || out >= p || in < 0 || in >= m)
    throw dimension_error(frequency_response_ref, "index out of range",
                          "(out, in) must index a " + std::to_string(p) + "x" + std::to_string(m) +
                              " response, got (" + std::to_string(out) + ", " + std::to_string(in) + ")");
}

// a / b by Smith's algorithm (no overflow of |b|^2; b finite and non-zero).
inline std::complex<double> smith_divide(std::complex<double> a, std::complex<double> b) {
  const double br = b.real(), bi = b.imag();
  if (std::abs(br) >= std::abs(bi)) {
    const double r = bi / br, d = br + bi * r;
    return {(a.real() + a.imag() * r) / d, (a.imag() - a.real() * r) / d};
  }
  const double r = br / bi, d = bi + br * r;
  return {(a.real() * r + a.imag()) / d, (a.imag() * r - a.real()) / d};
}

// Solves (s I - H) X = Y in place for upper Hessenberg H (partial pivoting between adjacent
// rows, by |re| + |im| as LAPACK's cabs1). Returns the smallest |pivot|. The divisions and
// the back substitution are written out: the library calls of C's complex division and
// multiplication (__divdc3, __muldc3) cost more than the whole O(n^2) solve.
double hessenberg_solve(const Eigen::MatrixXd& h, std::complex<double> s, Eigen::MatrixXcd& m,
                        Eigen::MatrixXcd& y) {
  const Eigen::Index n = h.rows();
  m = -h.cast<std::complex<double>>();
  m.diagonal().array() += s;
  auto cabs1 = [](std::complex<double> z) { return std::abs(z.real()) + std::abs(z.imag()); };
  for (Eigen::Index k = 0; k + 1 < n; ++k) {
    if (cabs1(m(k + 1, k)) > cabs1(m(k, k))) {
      m.row(k).tail(n - k).swap(m.row(k + 1).tail(n - k));
      y.row(k).swap(y.row(k + 1));
    }
    if (m(k + 1, k) == 0.0) continue;
    const std::complex<double> l = smith_divide(m(k + 1, k), m(k, k));
    m.row(k + 1).tail(n - k - 1) -= l * m.row(k).tail(n - k - 1);
    m(k + 1, k) = 0.0;
    y.row(k + 1) -= l * y.row(k);
  }
  double smallest = std::numeric_limits<double>::infinity();
  for (Eigen::Index k = 0; k < n; ++k) smallest = std::min(smallest, std::abs(m(k, k)));
  if (smallest == 0.0) return 0.0;
  for (Eigen::Index j = 0; j < y.cols(); ++j)
    for (Eigen::Index k = n - 1; k >= 0; --k) {
      double re = y(k, j).real(), im = y(k, j).imag();
      for (Eigen::Index i = k + 1; i < n; ++i) {
        const std::complex<double> a = m(k, i), x = y(i, j);
        re -= a.real() * x.real() - a.imag() * x.imag();
        im -= a.real() * x.imag() + a.imag() * x.real();
      }
      y(k, j) = smith_divide({re, im}, m(k, k));
    }
  return smallest;
}

} // namespace

FrequencyResponse frequency_response(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                                     const Eigen::MatrixXd& c, const Eigen::MatrixXd& d,
                                     const Eigen::VectorXd& omega) {
  detail::require_nonempty_square(frequency_response_ref, "A", a);
  const Eigen::Index n = a.rows();
  if (b.rows() != n || b.cols() == 0)
    throw dimension_error(frequency_response_ref, "mismatched shapes",
                          "B must have " + std::to_string(n) + " rows and >= 1 column, got " +
                              detail::shape(b));
  if (c.cols() != n || c.rows() == 0)
    throw dimension_error(frequency_response_ref, "mismatched shapes",
                          "C must have " + std::to_string(n) + " columns and >= 1 row, got " +
                              detail::shape(c));
  detail::require_shape(frequency_response_ref, "D", d, c.rows(), b.cols());
  detail::require_finite(frequency_response_ref, "A", a);
  detail::require_finite(frequency_response_ref, "B", b);
  detail::require_finite(frequency_response_ref, "C", c);
  detail::require_finite(frequency_response_ref, "D", d);
  detail::require_finite(frequency_response_ref, "omega", omega);

  const linalg::Hessenberg hess = linalg::hessenberg(a);
  const Eigen::MatrixXd& h = hess.H;
  const Eigen::MatrixXd& p = hess.Q;
  const Eigen::MatrixXcd bt = (p.transpose() * b).cast<std::complex<double>>();
  const Eigen::MatrixXcd ct = (c * p).cast<std::complex<double>>();
  const Eigen::MatrixXcd dc = d.cast<std::complex<double>>();
  const double scale = std::max(a.norm(), omega.size() ? omega.cwiseAbs().maxCoeff() : 0.0);
  const double floor = static_cast<double>(n) * std::numeric_limits<double>::epsilon() *
                       std::max(scale, std::numeric_limits<double>::min());

  FrequencyResponse out;
  out.omega = omega;
  out.values.reserve(static_cast<std::size_t>(omega.size()));
  Eigen::MatrixXcd work(n, n), x(n, b.cols());
  for (Eigen::Index k = 0; k < omega.size(); ++k) {
    x = bt;
    const double pivot = hessenberg_solve(h, {0.0, omega(k)}, work, x);
    if (!(pivot > floor))
      throw convergence_error(frequency_response_ref, "j omega is an eigenvalue of A",
                              "omega = " + detail::fmt(omega(k)) + " rad/s: smallest pivot " +
                                  detail::fmt(pivot));
    out.values.push_back(ct * x + dc);
  }
  return out;
}

Eigen::VectorXd FrequencyResponse::magnitude_db(Eigen::Index out, Eigen::Index in) const {
  check_index(*this, out, in);
  Eigen::VectorXd db(static_cast<Eigen::Index>(values.size()));
  for (std::size_t k = 0; k < values.size(); ++k)
    db(static_cast<Eigen::Index>(k)) = control::magnitude_db(values[k](out, in));
  return db;
}

Eigen::VectorXd FrequencyResponse::phase_deg(Eigen::Index out, Eigen::Index in, bool unwrap) const {
  check_index(*this, out, in);
  Eigen::VectorXd ph(static_cast<Eigen::Index>(values.size()));
  for (std::size_t k = 0; k < values.size(); ++k)
    ph(static_cast<Eigen::Index>(k)) = control::phase_deg(values[k](out, in));
  if (unwrap)
    for (Eigen::Index k = 1; k < ph.size(); ++k) {
      const double jump = ph(k) - ph(k - 1);
      ph(k) -= 360.0 * std::round(jump / 360.0);
    }
  return ph;
}

double magnitude_db(std::complex<double> z) {
  check::finite(frequency_response_ref, "z.real()", z.real());
  check::finite(frequency_response_ref, "z.imag()", z.imag());
  return 20.0 * std::log10(std::abs(z));
}

double phase_deg(std::complex<double> z) {
  check::finite(frequency_response_ref, "z.real()", z.real());
  check::finite(frequency_response_ref, "z.imag()", z.imag());
  return std::arg(z) * 180.0 / std::numbers::pi;
}

Eigen::VectorXd logspace_omega(double lo, double hi, int count) {
  check::positive(frequency_response_ref, "lowest frequency", lo);
  check::positive(frequency_response_ref, "highest frequency", hi);
  if (!(hi > lo))
    throw walters::domain_error(frequency_response_ref, "highest frequency must exceed the lowest, got " +
                                         format_value(hi) + " <= " + format_value(lo));
  check::at_least(frequency_response_ref, "number of frequencies", count, 2);
  Eigen::VectorXd w(count);
  const double a = std::log10(lo), b = std::log10(hi);
  for (int k = 0; k < count; ++k) w(k) = std::pow(10.0, a + (b - a) * k / (count - 1));
  w(0) = lo;
  w(count - 1) = hi;
  return w;
}

} // namespace walters::control
