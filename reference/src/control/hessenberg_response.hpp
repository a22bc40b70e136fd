#pragma once
// Internal (not installed): G(j omega) = C (j omega I - A)^{-1} B + D at many frequencies from
// one Hessenberg reduction A = P H P^T, with the working storage kept between frequencies. The
// kernel of frequency_response() and lqr_margins(); the callers validate the matrices.

#include <Eigen/Dense>

#include <complex>
#include <vector>

namespace walters::control::detail {

class HessenbergResponse {
public:
  /// Reduces A (n x n, finite) once; B n x m, C p x n, D p x m.
  HessenbergResponse(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, const Eigen::MatrixXd& c,
                     const Eigen::MatrixXd& d);

  /// Most frequencies at_batch() takes at once.
  static constexpr int max_batch = 4;

  /// Writes G(j omega) into `g` (resized to p x m) and returns the smallest pivot modulus of the
  /// elimination of (j omega I - H); 0 (and `g` unchanged) when a pivot vanishes.
  double at(double omega, Eigen::MatrixXcd& g);

  /// at() for omega[0..count) (1 <= count <= max_batch) into g[b], smallest pivots into
  /// pivot[b]; the same numbers as `count` calls of at().
  void at_batch(const double* omega, int count, Eigen::MatrixXcd* g, double* pivot);

  /// The pivot below which j omega counts as an eigenvalue of A: n eps max(||A||_F, omega_max,
  /// the smallest normal number), as frequency_response() uses for a grid whose largest
  /// |omega| is `omega_max`.
  [[nodiscard]] double pivot_floor(double omega_max) const;

  /// As at(), but throws convergence_error (frequency_response()'s) when the smallest pivot is
  /// at or below pivot_floor(omega_max).
  void checked_at(double omega, double omega_max, Eigen::MatrixXcd& g);

  /// checked_at() for omega[0..count) into g[b] (throws for the first failing frequency).
  void checked_batch(const double* omega, int count, double omega_max, Eigen::MatrixXcd* g);

  [[nodiscard]] Eigen::Index order() const { return n_; }

private:
  Eigen::Index n_, m_, p_;
  double a_norm_;
  std::vector<std::complex<double>> minus_h_; // -H, row-major
  std::vector<std::complex<double>> bt_;      // P^T B, row-major (n x m)
  std::vector<std::complex<double>> ct_;      // C P, row-major (p x n)
  Eigen::MatrixXd d_;
  std::vector<std::complex<double>> work_, x_; // elimination storage, row-major
};

} // namespace walters::control::detail
