#include "walters/maglev/ride_comfort.hpp"

#include "walters/error.hpp"
#include "walters/ride/covariance.hpp"

#include <cmath>
#include <numbers>

namespace walters::maglev {

namespace {
constexpr double two_pi = 2.0 * std::numbers::pi;
// ISO 2631-1:1997 Table A.1, weighting W_k.
constexpr double f1 = 0.4, f2 = 100.0, f3 = 12.5, f4 = 12.5, q4 = 0.63, f5 = 2.37, q5 = 0.91, f6 = 3.35, q6 = 0.91;
const double q12 = 1.0 / std::sqrt(2.0);

// (b2 s^2 + b1 s + b0) / (s^2 + a1 s + a0) in controllable canonical form.
control::StateSpace biquad(double b2, double b1, double b0, double a1, double a0) {
  control::StateSpace s;
  s.A = (Eigen::MatrixXd(2, 2) << 0.0, 1.0, -a0, -a1).finished();
  s.B = (Eigen::MatrixXd(2, 1) << 0.0, 1.0).finished();
  s.C = (Eigen::MatrixXd(1, 2) << b0 - b2 * a0, b1 - b2 * a1).finished();
  s.D = Eigen::MatrixXd::Constant(1, 1, b2);
  return s;
}

} // namespace

std::complex<double> iso2631_wd(double f_hz) {
  check::non_negative("ISO 2631-1 Annex A", "f_hz", f_hz);
  // ISO 2631-1:1997 Table A.2, weighting W_d: f3 = f4 = 2 Hz, Q4 = 0.63, no upward step.
  const double w1 = two_pi * f1, w2 = two_pi * f2, w3 = two_pi * 2.0, w4 = two_pi * 2.0;
  const double w = two_pi * f_hz;
  if (w <= 1.0) {
    const std::complex<double> s(0.0, w);
    const auto hh = s * s / (s * s + w1 / q12 * s + w1 * w1);
    const auto hl = w2 * w2 / (s * s + w2 / q12 * s + w2 * w2);
    const auto ht = (1.0 + s / w3) / (1.0 + s / (q4 * w4) + s * s / (w4 * w4));
    return hh * hl * ht;
  }
  const std::complex<double> z(0.0, -1.0 / w); // z = 1/s, as for W_k
  const auto hh = 1.0 / (1.0 + w1 / q12 * z + w1 * w1 * z * z);
  const auto hl = w2 * w2 * z * z / (1.0 + w2 / q12 * z + w2 * w2 * z * z);
  const auto ht = (z * z + z / w3) / (z * z + z / (q4 * w4) + 1.0 / (w4 * w4));
  return hh * hl * ht;
}

control::StateSpace iso2631_wd_filter() {
  const double w1 = two_pi * f1, w2 = two_pi * f2, w3 = two_pi * 2.0, w4 = two_pi * 2.0;
  const auto hl = biquad(0.0, 0.0, w2 * w2, w2 / q12, w2 * w2);
  const auto hh = biquad(1.0, 0.0, 0.0, w1 / q12, w1 * w1);
  const auto ht = biquad(0.0, w4 * w4 / w3, w4 * w4, w4 / q4, w4 * w4);
  return ride::cascade(ride::cascade(hl, hh), ht);
}

std::complex<double> iso2631_wk(double f_hz) {
  check::non_negative("ISO 2631-1 Annex A", "f_hz", f_hz);
  const double w1 = two_pi * f1, w2 = two_pi * f2, w3 = two_pi * f3, w4 = two_pi * f4, w5 = two_pi * f5,
               w6 = two_pi * f6;
  const double w = two_pi * f_hz; // inf for f_hz near DBL_MAX: then z = 0 below
  if (w <= 1.0) {
    const std::complex<double> s(0.0, w);
    const auto hh = s * s / (s * s + w1 / q12 * s + w1 * w1);
    const auto hl = w2 * w2 / (s * s + w2 / q12 * s + w2 * w2);
    const auto ht = (1.0 + s / w3) / (1.0 + s / (q4 * w4) + s * s / (w4 * w4));
    const auto hs = (s * s + w5 / q5 * s + w5 * w5) / (s * s + w6 / q6 * s + w6 * w6);
    return hh * hl * ht * hs;
  }
  // The same factors divided through by s^2, in z = 1/s: s^2 overflows above f ~ 1e153 Hz.
  const std::complex<double> z(0.0, -1.0 / w);
  const auto hh = 1.0 / (1.0 + w1 / q12 * z + w1 * w1 * z * z);
  const auto hl = w2 * w2 * z * z / (1.0 + w2 / q12 * z + w2 * w2 * z * z);
  const auto ht = (z * z + z / w3) / (z * z + z / (q4 * w4) + 1.0 / (w4 * w4));
  const auto hs = (1.0 + w5 / q5 * z + w5 * w5 * z * z) / (1.0 + w6 / q6 * z + w6 * w6 * z * z);
  return hh * hl * ht * hs;
}

control::StateSpace iso2631_wk_filter() {
  const double w1 = two_pi * f1, w2 = two_pi * f2, w3 = two_pi * f3, w4 = two_pi * f4, w5 = two_pi * f5,
               w6 = two_pi * f6;
  const auto hl = biquad(0.0, 0.0, w2 * w2, w2 / q12, w2 * w2);
  const auto hh = biquad(1.0, 0.0, 0.0, w1 / q12, w1 * w1);
  const auto ht = biquad(0.0, w4 * w4 / w3, w4 * w4, w4 / q4, w4 * w4);
  const auto hs = biquad(1.0, w5 / q5, w5 * w5, w6 / q6, w6 * w6);
  return ride::cascade(ride::cascade(ride::cascade(hl, hh), ht), hs);
}

} // namespace walters::maglev
