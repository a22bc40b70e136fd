#include "walters/annular/principal_value.hpp"

#include "../input_checks.hpp"
#include "walters/error.hpp"

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <boost/math/quadrature/tanh_sinh.hpp>

#include <cmath>
#include <numbers>

namespace walters::annular {

namespace {
constexpr double two_pi = 2.0 * std::numbers::pi;

double checked(const std::function<double(double)>& f, double x) {
  const double v = f(x);
  if (!std::isfinite(v))
    throw domain_error("Appendix A", "integrand f must be finite, got f(" + format_value(x) +
                                         ") = " + format_value(v));
  return v;
}
} // namespace

double cot_kernel_principal_value(const std::function<double(double)>& f, double phi_rad) {
  check::finite("Appendix A", "singular point phi", phi_rad);
  auto g = [&](double x) {
    if (x == 0.0) return 0.0; // never sampled by Gauss-Kronrod; bounded limit anyway
    return (checked(f, phi_rad + x) - checked(f, phi_rad - x)) / std::tan(0.5 * x);
  };
  // Boost's adaptive Gauss-Kronrod stops at a tolerance relative to the L1 norm of the
  // integrand; when the principal value is zero by symmetry (e.g. phi = pi for cos n theta)
  // that norm is pure round-off and the bisection never stops. Adding sin x (integral 2)
  // gives the tolerance an absolute floor of about 2e-13.
  auto h = [&](double x) { return g(x) + std::sin(x); };
  return walters::detail::finite_result("Appendix A", "principal value",
                                        boost::math::quadrature::gauss_kronrod<double, 61>::integrate(h, 0.0, std::numbers::pi,
                                                                        15, 1e-13) -
         2.0);
}

double cot_kernel_principal_value_subtracted(const std::function<double(double)>& f,
                                             double phi_rad) {
  check::finite("Appendix A", "singular point phi", phi_rad);
  // Reduce phi into [0, 2 pi); f is periodic, so the integral over [0, 2 pi] is unchanged.
  double p = std::fmod(phi_rad, two_pi);
  if (p < 0) p += two_pi;
  const double fp = checked(f, p);
  auto g = [&](double th) {
    const double d = 0.5 * (th - p);
    const double t = std::tan(d);
    if (t == 0.0 || !std::isfinite(1.0 / t)) return 0.0;
    return (checked(f, th) - fp) / t;
  };
  static boost::math::quadrature::tanh_sinh<double> ts; // costly to build; reused
  double sum = 0.0;
  if (p > 0.0) sum += ts.integrate(g, 0.0, p, 1e-10);
  sum += ts.integrate(g, p, two_pi, 1e-10);
  // + f(phi) * PV int cot((theta - phi)/2) dtheta, which is 0 over a period
  return walters::detail::finite_result("Appendix A", "principal value", sum);
}

double cosine_cot_integral(int n, double phi_rad) {
  check::at_least("Eq. (3.48)", "harmonic n", n, 0);
  check::finite("Eq. (3.48)", "singular point phi", phi_rad);
  return walters::detail::finite_result("Eq. (3.48)", "result of cosine_cot_integral", cot_kernel_principal_value([n](double th) { return std::cos(n * th); }, phi_rad));
}

double cosine_cot_integral_closed_form(int n, double phi_rad) {
  check::at_least("Eq. (3.49)", "harmonic n", n, 0);
  check::finite("Eq. (3.49)", "singular point phi", phi_rad);
  return walters::detail::finite_result("Eq. (3.49)", "result of cosine_cot_integral_closed_form", -two_pi * std::sin(n * phi_rad));
}

double sine_cot_integral(int m, double phi_rad) {
  check::at_least("Eq. (3.54)", "harmonic m", m, 0);
  check::finite("Eq. (3.54)", "singular point phi", phi_rad);
  return walters::detail::finite_result("Eq. (3.54)", "result of sine_cot_integral", cot_kernel_principal_value([m](double th) { return std::sin(m * th); }, phi_rad));
}

double sine_cot_integral_closed_form(int m, double phi_rad) {
  check::at_least("Eq. (3.54)", "harmonic m", m, 0);
  check::finite("Eq. (3.54)", "singular point phi", phi_rad);
  return walters::detail::finite_result("Eq. (3.54)", "result of sine_cot_integral_closed_form", m == 0 ? 0.0 : two_pi * std::cos(m * phi_rad));
}

} // namespace walters::annular
