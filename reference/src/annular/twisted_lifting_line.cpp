#include "walters/annular/twisted_lifting_line.hpp"

#include "walters/annular/principal_value.hpp"
#include "walters/error.hpp"
#include "wing_checks.hpp"

#include <Eigen/Dense>
#include <boost/math/quadrature/gauss_kronrod.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

namespace walters::annular {

namespace {
using std::numbers::pi;
using gk = boost::math::quadrature::gauss_kronrod<double, 61>;

double integrate_period(const std::function<double(double)>& f) {
  // Split at the quarter points so that the adaptive rule sees smooth pieces.
  double s = 0.0;
  for (int k = 0; k < 4; ++k) s += gk::integrate(f, 0.5 * pi * k, 0.5 * pi * (k + 1), 10, 1e-13);
  return s;
}

// Basis function k of the series: k < N -> sin(2k+1)theta, else cos(2(k-N))theta.
double basis(int k, int n_terms, double th) {
  return k < n_terms ? std::sin((2 * k + 1) * th) : std::cos(2 * (k - n_terms) * th);
}
double basis_derivative(int k, int n_terms, double th) {
  if (k < n_terms) return (2 * k + 1) * std::cos((2 * k + 1) * th);
  const int m = 2 * (k - n_terms);
  return -m * std::sin(m * th);
}
} // namespace

void check_twist_symmetry(const std::function<double(double)>& twist) {
  constexpr const char* eq = "Eq. (3.52)";
  constexpr int stations = 97;
  if (!twist) throw domain_error(eq, "twist alpha_T must be a callable function, got an empty one");
  double scale = 0.0;
  std::vector<double> v(stations), w(stations), th(stations);
  for (int j = 0; j < stations; ++j) {
    th[j] = 2.0 * pi * (j + 0.37) / stations;
    v[j] = twist(th[j]);
    w[j] = twist(pi - th[j]);
    if (!std::isfinite(v[j]) || !std::isfinite(w[j]))
      throw domain_error(eq, "twist alpha_T must be finite, got alpha_T(" + format_value(th[j]) +
                                 ") = " + format_value(v[j]));
    scale = std::max({scale, std::abs(v[j]), std::abs(w[j])});
  }
  for (int j = 0; j < stations; ++j)
    if (std::abs(v[j] - w[j]) > 1e-12 * (1.0 + scale))
      throw domain_error(eq, "twist alpha_T must satisfy alpha_T(pi - theta) = alpha_T(theta) "
                             "(symmetry of the series), got alpha_T(" +
                                 format_value(th[j]) + ") = " + format_value(v[j]) +
                                 " but alpha_T(pi - theta) = " + format_value(w[j]));
}

TwistedWing solve_twisted_wing(double speed, double radius, double chord, double alpha_rad,
                               const std::function<double(double)>& twist, int terms,
                               TwistedWingMethod method, double m0) {
  constexpr const char* eq = "Eq. (3.57)";
  check::positive(eq, "speed V", speed);
  check::positive(eq, "radius r", radius);
  check::positive(eq, "chord c", chord);
  check::finite(eq, "angle of attack alpha", alpha_rad);
  check::positive(eq, "section slope m0", m0);
  check::at_least(eq, "number of terms N", terms, 1);
  if (terms > 40) throw domain_error(eq, "number of terms N must be <= 40, got " + std::to_string(terms));
  check_twist_symmetry(twist);

  TwistedWing wing{speed, radius, chord, m0, std::vector<double>(terms), std::vector<double>(terms)};
  const double g = 0.5 * speed * chord * m0; // Gamma = g (alpha_a - u_i / V)
  const double k = m0 * chord / (8.0 * radius);
  auto alpha_a = [&](double th) { return alpha_rad * std::sin(th) + twist(th); };

  if (method == TwistedWingMethod::collocation) {
    const int size = 2 * terms;
    Eigen::MatrixXd m(size, size);
    Eigen::VectorXd rhs(size);
    for (int j = 0; j < size; ++j) {
      // Stations in (-pi/2, pi/2): the right half of the ring determines the symmetric series.
      const double th = -0.5 * pi + pi * (j + 0.5) / size;
      rhs(j) = g * alpha_a(th);
      for (int col = 0; col < size; ++col) {
        // u_i of one basis function by the numerical principal value of Eq. (3.42).
        const double ui = -cot_kernel_principal_value(
                              [&](double t) { return basis_derivative(col, terms, t); }, th) /
                          (8.0 * pi * radius);
        m(j, col) = basis(col, terms, th) + g * ui / speed;
      }
    }
    const Eigen::VectorXd x = m.colPivHouseholderQr().solve(rhs);
    for (int n = 0; n < terms; ++n) {
      wing.a[n] = x(n);
      wing.b[n] = x(terms + n);
    }
    return detail::check_wing("Eq. (3.57)", wing);
  }

  for (int n = 0; n < terms; ++n) {
    const double an = integrate_period([&](double th) { return alpha_a(th) * std::sin((2 * n + 1) * th); }) / pi;
    const double bn = integrate_period([&](double th) { return alpha_a(th) * std::cos(2 * n * th); }) /
                      (n == 0 ? 2.0 * pi : pi);
    const bool printed = method == TwistedWingMethod::as_printed_eq_3_57;
    wing.a[n] = g * an / (1.0 + (printed ? 1 : 2 * n + 1) * k);
    wing.b[n] = g * bn / (1.0 + (printed ? 1 : 2 * n) * k);
  }
  return detail::check_wing("Eq. (3.57)", wing);
}

double circulation(const TwistedWing& wing, double theta_rad) {
  detail::check_wing("Eq. (3.52)", wing);
  check::finite("Eq. (3.52)", "polar angle theta", theta_rad);
  double s = 0.0;
  for (std::size_t n = 0; n < wing.a.size(); ++n)
    s += wing.a[n] * std::sin((2.0 * n + 1) * theta_rad) + wing.b[n] * std::cos(2.0 * n * theta_rad);
  return walters::detail::finite_result("Eq. (3.52)", "circulation Gamma", s);
}

double circulation_derivative(const TwistedWing& wing, double theta_rad) {
  detail::check_wing("Eq. (3.53)", wing);
  check::finite("Eq. (3.53)", "polar angle theta", theta_rad);
  double s = 0.0;
  for (std::size_t n = 0; n < wing.a.size(); ++n)
    s += (2.0 * n + 1) * wing.a[n] * std::cos((2.0 * n + 1) * theta_rad) -
         2.0 * n * wing.b[n] * std::sin(2.0 * n * theta_rad);
  return walters::detail::finite_result("Eq. (3.53)", "dGamma/dtheta", s);
}

double induced_velocity(const TwistedWing& wing, double phi_rad) {
  detail::check_wing("Eq. (3.54)", wing);
  check::finite("Eq. (3.54)", "station phi", phi_rad);
  double s = 0.0;
  for (std::size_t n = 0; n < wing.a.size(); ++n)
    s += (2.0 * n + 1) * wing.a[n] * std::sin((2.0 * n + 1) * phi_rad) +
         2.0 * n * wing.b[n] * std::cos(2.0 * n * phi_rad);
  return walters::detail::finite_result("Eq. (3.54)", "induced velocity u_i", s / (4.0 * wing.radius));
}

double induced_velocity_by_quadrature(const TwistedWing& wing, double phi_rad) {
  detail::check_wing("Eq. (3.42)", wing);
  check::finite("Eq. (3.42)", "station phi", phi_rad);
  // cot((phi - theta)/2) = -cot((theta - phi)/2).
  return walters::detail::finite_result(
      "Eq. (3.42)", "induced velocity u_i",
      -cot_kernel_principal_value([&](double t) { return circulation_derivative(wing, t); }, phi_rad) /
          (8.0 * pi * wing.radius));
}

double lift_coefficient(const TwistedWing& wing) {
  constexpr const char* eq = "Eq. (3.59)";
  detail::check_wing(eq, wing);
  return walters::detail::finite_result(eq, "lift coefficient C_L",
                                        pi * wing.a[0] / (wing.speed * wing.chord));
}

double lift_coefficient_by_quadrature(const TwistedWing& wing) {
  // L / (rho) = V r int Gamma sin(theta); S = 2 r c; q S / rho = V^2 r c.
  constexpr const char* eq = "Eq. (3.59)";
  detail::check_wing(eq, wing);
  const double l = wing.speed * wing.radius *
                   integrate_period([&](double t) { return circulation(wing, t) * std::sin(t); });
  return walters::detail::finite_result(eq, "lift coefficient C_L",
                                        l / (wing.speed * wing.speed * wing.radius * wing.chord));
}

double induced_drag_coefficient(const TwistedWing& wing) {
  constexpr const char* eq = "Eq. (3.60)";
  detail::check_wing(eq, wing);
  double s = 0.0;
  for (std::size_t n = 0; n < wing.a.size(); ++n)
    s += (2.0 * n + 1) * wing.a[n] * wing.a[n] + 2.0 * n * wing.b[n] * wing.b[n];
  return walters::detail::finite_result(
      eq, "induced-drag coefficient C_Di",
      pi * s / (4.0 * wing.speed * wing.speed * wing.radius * wing.chord));
}

double induced_drag_coefficient_by_quadrature(const TwistedWing& wing) {
  constexpr const char* eq = "Eq. (3.60)";
  detail::check_wing(eq, wing);
  const double d = wing.radius * integrate_period([&](double t) {
                     return induced_velocity(wing, t) * circulation(wing, t);
                   });
  return walters::detail::finite_result(eq, "induced-drag coefficient C_Di",
                                        d / (wing.speed * wing.speed * wing.radius * wing.chord));
}

double section_condition_residual(const TwistedWing& wing, double alpha_rad,
                                  const std::function<double(double)>& twist) {
  constexpr const char* eq = "Eq. (3.57) section condition";
  detail::check_wing(eq, wing);
  check::finite(eq, "angle of attack alpha", alpha_rad);
  if (!twist) throw domain_error(eq, "twist alpha_T must be a callable function, got an empty one");
  const double g = 0.5 * wing.speed * wing.chord * wing.m0;
  double worst = 0.0;
  for (int j = 0; j <= 180; ++j) {
    const double th = 2.0 * pi * j / 180.0;
    const double at = twist(th);
    if (!std::isfinite(at))
      throw domain_error(eq, "twist alpha_T must be finite, got alpha_T(" + format_value(th) +
                                 ") = " + format_value(at));
    const double res = circulation(wing, th) -
                       g * (alpha_rad * std::sin(th) + at - induced_velocity(wing, th) / wing.speed);
    // A NaN residual must not be dropped by the maximum.
    walters::detail::finite_result(eq, "section residual", res);
    worst = std::max(worst, std::abs(res) / g);
  }
  return walters::detail::finite_result(eq, "section residual", worst);
}

} // namespace walters::annular
