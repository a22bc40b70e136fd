#include "walters/ride/guideway.hpp"

#include "../input_checks.hpp"

#include <cmath>
#include <numbers>

namespace walters::ride {

namespace {
constexpr const char* iso = "ISO 8608";
constexpr const char* span_ref = "Section 4.1 guideway deflection";

void check_roughness(const GuidewayRoughness& r) {
  check::non_negative(iso, "roughness.reference_psd G_d(n0)", r.reference_psd);
  check::positive(iso, "roughness.reference_wavenumber n0", r.reference_wavenumber);
  check::positive(iso, "roughness.cut_on_wavenumber n_b", r.cut_on_wavenumber);
}

void check_shape(SpanShape shape) {
  if (shape != SpanShape::uniform_load_beam && shape != SpanShape::one_minus_cosine)
    throw domain_error(span_ref, "span shape must be uniform_load_beam or one_minus_cosine, got " +
                                     std::to_string(static_cast<int>(shape)));
}
} // namespace

double roughness_psd(const GuidewayRoughness& r, double n) {
  check_roughness(r);
  check::non_negative(iso, "spatial frequency n", n);
  const double n0 = r.reference_wavenumber, nb = r.cut_on_wavenumber;
  // G n0^2 / (n^2 + nb^2) evaluated as G (n0/s)^2 / ((n/s)^2 + (nb/s)^2), s = max(n, nb):
  // no overflow of the squares.
  const double s = std::max(n, nb);
  const double x = n / s, b = nb / s, k = n0 / s;
  return detail::finite_result(iso, "G_d(n)", r.reference_psd * k * k / (x * x + b * b));
}

double roughness_variance(const GuidewayRoughness& r) {
  check_roughness(r);
  const double ratio = r.reference_wavenumber / r.cut_on_wavenumber;
  return detail::finite_result(iso, "variance", std::numbers::pi / 2.0 * r.reference_psd *
                                                    r.reference_wavenumber * ratio);
}

control::StateSpace roughness_filter(const GuidewayRoughness& r, double speed) {
  check_roughness(r);
  check::positive(iso, "speed V", speed);
  control::StateSpace s;
  s.A = Eigen::MatrixXd::Constant(1, 1, -2.0 * std::numbers::pi * speed * r.cut_on_wavenumber);
  s.B = Eigen::MatrixXd::Constant(
      1, 1, std::numbers::pi * r.reference_wavenumber * std::sqrt(2.0 * r.reference_psd * speed));
  s.C = Eigen::MatrixXd::Constant(1, 1, 1.0);
  s.D = Eigen::MatrixXd::Zero(1, 1);
  detail::finite_result_entries(iso, "filter A", s.A);
  detail::finite_result_entries(iso, "filter B", s.B);
  return s;
}

double span_deflection(SpanShape shape, double xi) {
  check_shape(shape);
  check::finite(span_ref, "position xi (spans)", xi);
  const double x = xi - std::floor(xi); // one span, [0, 1)
  if (shape == SpanShape::one_minus_cosine) return 0.5 * (1.0 - std::cos(2.0 * std::numbers::pi * x));
  return 16.0 / 5.0 * x * (1.0 - 2.0 * x * x + x * x * x);
}

std::vector<double> span_deflection_harmonics(SpanShape shape, int harmonics) {
  check_shape(shape);
  check::at_least(span_ref, "number of harmonics K", harmonics, 1);
  if (harmonics > 100000)
    throw domain_error(span_ref, "number of harmonics K must be <= 100000, got " + std::to_string(harmonics));
  std::vector<double> c(static_cast<std::size_t>(harmonics) + 1, 0.0);
  if (shape == SpanShape::one_minus_cosine) {
    c[0] = 0.5;
    c[1] = -0.5;
    return c;
  }
  c[0] = 16.0 / 25.0;
  for (int k = 1; k <= harmonics; ++k) {
    const double w = 2.0 * std::numbers::pi * k, w2 = w * w;
    c[static_cast<std::size_t>(k)] = -64.0 / 5.0 * (w2 + 12.0) / (w2 * w2);
  }
  return c;
}

} // namespace walters::ride
