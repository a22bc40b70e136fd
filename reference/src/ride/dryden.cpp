#include "walters/ride/dryden.hpp"

#include "../input_checks.hpp"

#include <cmath>
#include <numbers>

namespace walters::ride {

namespace {
constexpr const char* dryden_ref = "MIL-F-8785C 3.7";

void check_filter_inputs(double sigma, double scale_length, double speed) {
  check::non_negative(dryden_ref, "intensity sigma", sigma);
  check::positive(dryden_ref, "scale length L", scale_length);
  check::positive(dryden_ref, "speed V", speed);
}

// sigma^2 L / (pi V), the level shared by both spectra.
double level(double sigma, double scale_length, double speed) {
  return detail::finite_result(dryden_ref, "spectrum level sigma^2 L/(pi V)",
                               sigma * sigma * (scale_length / (std::numbers::pi * speed)));
}
} // namespace

DrydenTurbulence dryden_low_altitude(double altitude_ft, double wind_20ft_ft_s) {
  check::finite(dryden_ref, "altitude h (ft)", altitude_ft);
  if (altitude_ft < 10.0 || altitude_ft > 1000.0)
    throw domain_error(dryden_ref, "altitude h (ft) must lie in [10, 1000] (low-altitude model), got " +
                                format_value(altitude_ft));
  check::non_negative(dryden_ref, "wind at 20 ft W_20 (ft/s)", wind_20ft_ft_s);
  const double base = 0.177 + 0.000823 * altitude_ft;
  DrydenTurbulence t;
  t.L_w = altitude_ft;
  t.L_u = t.L_v = altitude_ft / std::pow(base, 1.2);
  t.sigma_w = 0.1 * wind_20ft_ft_s;
  t.sigma_u = t.sigma_v = detail::finite_result(dryden_ref, "intensity sigma_u", t.sigma_w / std::pow(base, 0.4));
  return t;
}

double dryden_longitudinal_psd(double sigma, double scale_length, double speed, double omega) {
  check_filter_inputs(sigma, scale_length, speed);
  check::non_negative(dryden_ref, "frequency omega", omega);
  const double x = scale_length * omega / speed;
  const double k = 2.0 * level(sigma, scale_length, speed);
  return x > 1e100 ? k / x / x : k / (1.0 + x * x);
}

double dryden_transverse_psd(double sigma, double scale_length, double speed, double omega) {
  check_filter_inputs(sigma, scale_length, speed);
  check::non_negative(dryden_ref, "frequency omega", omega);
  const double x = scale_length * omega / speed;
  const double k = level(sigma, scale_length, speed);
  if (x > 1e100) return 3.0 * k / x / x;
  const double d = 1.0 + x * x;
  return k * (1.0 + 3.0 * x * x) / (d * d);
}

control::StateSpace dryden_longitudinal_filter(double sigma, double scale_length, double speed) {
  check_filter_inputs(sigma, scale_length, speed);
  const double t = scale_length / speed; // L / V, s
  const double gain = sigma * std::sqrt(2.0 * t);
  control::StateSpace s;
  s.A = Eigen::MatrixXd::Constant(1, 1, -1.0 / t);
  s.B = Eigen::MatrixXd::Constant(1, 1, 1.0);
  s.C = Eigen::MatrixXd::Constant(1, 1, gain / t);
  s.D = Eigen::MatrixXd::Zero(1, 1);
  detail::finite_result_entries(dryden_ref, "filter matrices", s.A);
  detail::finite_result_entries(dryden_ref, "filter matrices", s.C);
  return s;
}

control::StateSpace dryden_transverse_filter(double sigma, double scale_length, double speed) {
  check_filter_inputs(sigma, scale_length, speed);
  const double t = scale_length / speed;
  const double gain = sigma * std::sqrt(t);
  // gain (1 + sqrt3 t s) / (1 + t s)^2 = (gain sqrt3/t s + gain/t^2) / (s^2 + 2/t s + 1/t^2)
  control::StateSpace s;
  s.A = (Eigen::MatrixXd(2, 2) << 0.0, 1.0, -1.0 / (t * t), -2.0 / t).finished();
  s.B = (Eigen::MatrixXd(2, 1) << 0.0, 1.0).finished();
  s.C = (Eigen::MatrixXd(1, 2) << gain / (t * t), gain * std::sqrt(3.0) / t).finished();
  s.D = Eigen::MatrixXd::Zero(1, 1);
  detail::finite_result_entries(dryden_ref, "filter matrices", s.A);
  detail::finite_result_entries(dryden_ref, "filter matrices", s.C);
  return s;
}

} // namespace walters::ride
