#include "walters/control/frequency_response.hpp"

#include "hessenberg_response.hpp"

#include "validate.hpp"
#include "walters/error.hpp"


#include <algorithm>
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

  detail::HessenbergResponse response(a, b, c, d);
  const double omega_max = omega.size() ? omega.cwiseAbs().maxCoeff() : 0.0;
  FrequencyResponse out;
  out.omega = omega;
  out.values.reserve(static_cast<std::size_t>(omega.size()));
  constexpr int batch = detail::HessenbergResponse::max_batch;
  Eigen::MatrixXcd g[batch];
  for (Eigen::Index k = 0; k < omega.size(); k += batch) {
    const int count = static_cast<int>(std::min<Eigen::Index>(batch, omega.size() - k));
    response.checked_batch(omega.data() + k, count, omega_max, g);
    for (int b = 0; b < count; ++b) out.values.push_back(std::move(g[b]));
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
  if (count > max_logspace_count)
    throw walters::domain_error(frequency_response_ref, "number of frequencies must be <= " +
                                                            std::to_string(max_logspace_count) + " (8 MB), got " +
                                                            std::to_string(count));
  Eigen::VectorXd w(count);
  const double a = std::log10(lo), b = std::log10(hi);
  for (int k = 0; k < count; ++k) w(k) = std::pow(10.0, a + (b - a) * k / (count - 1));
  w(0) = lo;
  w(count - 1) = hi;
  return w;
}

} // namespace walters::control
