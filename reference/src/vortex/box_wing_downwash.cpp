#include "walters/vortex/box_wing_downwash.hpp"

#include "../input_checks.hpp"
#include "walters/error.hpp"

#include <boost/math/quadrature/gauss_kronrod.hpp>

#include <cmath>
#include <numbers>

namespace walters::vortex {

namespace {
constexpr const char* section = "Section 5.1.2";
constexpr double pi = std::numbers::pi;
} // namespace

double fvs_vortex_strength(double speed, double root_chord, double tip_chord, double lift_slope,
                           double alpha_rad) {
  constexpr const char* eq = "Eq. (5.1)";
  check::positive(eq, "speed V", speed);
  check::positive(eq, "root chord c_r", root_chord);
  check::positive(eq, "tip chord c_t", tip_chord);
  check::positive(eq, "lift-curve slope dCL/dalpha", lift_slope);
  check::finite(eq, "angle of attack alpha", alpha_rad);
  return walters::detail::finite_result(eq, "result of fvs_vortex_strength", speed / 4.0 * (root_chord + tip_chord) * lift_slope * alpha_rad);
}

VortexAtBoxWing vortex_at_box_wing(double circulation, double speed, double a0, double theta,
                                   double x0) {
  check::finite(section, "circulation Gamma0", circulation);
  check::positive(section, "speed V", speed);
  check::positive(section, "initial height a0", a0);
  check::finite(section, "angle theta", theta);
  check::non_negative(section, "distance x0", x0);
  return {circulation, speed, a0, a0 * std::sin(theta), a0 * (1.0 - std::cos(theta)), x0};
}

BoxWingDownwash::BoxWingDownwash(const BoxWingGeometry& geometry, const VortexAtBoxWing& vortex)
    : g_(geometry), v_(vortex), h_(0.0) {
  check::positive(section, "side position l_y", g_.l_y);
  check::positive(section, "AHS height l_z", g_.l_z);
  check::positive(section, "AHS chord c", g_.ahs_chord);
  check::positive(section, "side root chord c_r", g_.side_root_chord);
  check::positive(section, "side tip chord c_t", g_.side_tip_chord);
  check::finite(section, "circulation Gamma0", v_.circulation);
  check::positive(section, "speed V", v_.speed);
  check::finite(section, "initial height a0", v_.a0);
  check::finite(section, "lateral travel y0", v_.y0);
  check::finite(section, "drop z0", v_.z0);
  check::non_negative(section, "distance x0", v_.x0);
  h_ = g_.l_z - v_.a0 + v_.z0;
  if (!(h_ > 0.0))
    throw domain_error(section, "vortex must pass below the AHS, gap l_z - a0 + z0 = " +
                                    format_value(h_));
  if (!(std::abs(v_.y0) < g_.l_y))
    throw domain_error(section, "vortex must pass between the sides, |y0| < l_y, got y0 = " +
                                    format_value(v_.y0));
}

namespace {
void check_panel(const char* eq, BoxPanel panel) {
  if (panel != BoxPanel::ahs && panel != BoxPanel::asvs && panel != BoxPanel::apvs)
    throw domain_error(eq, "panel must be ahs, asvs or apvs, got " +
                               std::to_string(static_cast<int>(panel)));
}
} // namespace

std::array<double, 2> BoxWingDownwash::psi_bounds(BoxPanel panel) const {
  check_panel(section, panel);
  const double zv = v_.a0 - v_.z0;
  switch (panel) {
  case BoxPanel::ahs:
    return {std::atan2(h_, g_.l_y - v_.y0), std::atan2(h_, -g_.l_y - v_.y0)};
  case BoxPanel::asvs:
    return {std::atan((g_.l_z - zv) / (g_.l_y - v_.y0)), std::atan((0.0 - zv) / (g_.l_y - v_.y0))};
  case BoxPanel::apvs:
    return {pi - std::atan((g_.l_z - zv) / (g_.l_y + v_.y0)),
            pi - std::atan((0.0 - zv) / (g_.l_y + v_.y0))};
  }
  throw domain_error(section, "unknown panel");
}

double BoxWingDownwash::coordinate_at_psi(BoxPanel panel, double psi) const {
  check_panel(section, panel);
  check::finite(section, "angle psi", psi);
  const double zv = v_.a0 - v_.z0;
  switch (panel) {
  case BoxPanel::ahs:
    return walters::detail::finite_result(section, "result of coordinate_at_psi", v_.y0 + h_ * std::cos(psi) / std::sin(psi));
  case BoxPanel::asvs:
    return walters::detail::finite_result(section, "result of coordinate_at_psi", zv + (g_.l_y - v_.y0) * std::tan(psi));
  case BoxPanel::apvs:
    return walters::detail::finite_result(section, "result of coordinate_at_psi", zv - (g_.l_y + v_.y0) * std::tan(psi));
  }
  throw domain_error(section, "unknown panel");
}

double BoxWingDownwash::induced_velocity_psi(BoxPanel panel, double psi, bool as_printed) const {
  check_panel(section, panel);
  check::finite(section, "angle psi", psi);
  const double k = v_.circulation / (4.0 * pi);
  const double s = std::sin(psi), c = std::cos(psi), x0 = v_.x0;
  switch (panel) {
  case BoxPanel::ahs:
    return walters::detail::finite_result(section, "result of induced_velocity_psi", k / h_ * (1.0 + x0 / std::sqrt(x0 * x0 + h_ * h_ / (s * s))) * s * c);
  case BoxPanel::asvs: {
    const double e = g_.l_y - v_.y0;
    return walters::detail::finite_result(section, "result of induced_velocity_psi", -k / e * (1.0 + x0 / std::sqrt(x0 * x0 + e * e / (c * c))) * s * c);
  }
  case BoxPanel::apvs: {
    const double e = g_.l_y + v_.y0;
    const double r2 = as_printed ? e * e * c * c : e * e / (c * c);
    return walters::detail::finite_result(section, "result of induced_velocity_psi", k / e * (1.0 + x0 / std::sqrt(x0 * x0 + r2)) * s * c);
  }
  }
  throw domain_error(section, "unknown panel");
}

double BoxWingDownwash::epsilon(BoxPanel panel, double s) const {
  check_panel("Eq. (5.5)", panel);
  check::finite("Eq. (5.5)", "coordinate s", s);
  const double k = v_.circulation / (4.0 * pi * v_.speed);
  const double x0 = v_.x0;
  if (panel == BoxPanel::ahs) {
    const double t = s - v_.y0;
    const double r2 = t * t + h_ * h_;
    return walters::detail::finite_result("Eq. (5.5)", "result of epsilon", k * (1.0 + x0 / std::sqrt(x0 * x0 + r2)) * t / r2);
  }
  const double e = panel == BoxPanel::asvs ? g_.l_y - v_.y0 : g_.l_y + v_.y0;
  const double t = s - v_.a0 + v_.z0;
  const double r2 = e * e + t * t;
  return walters::detail::finite_result("Eq. (5.5)", "result of epsilon", -k * (1.0 + x0 / std::sqrt(x0 * x0 + r2)) * t / r2);
}

double BoxWingDownwash::chord(BoxPanel panel, double s) const {
  check_panel("Eq. (5.9)", panel);
  check::finite("Eq. (5.9)", "coordinate s", s);
  if (panel == BoxPanel::ahs) return g_.ahs_chord;
  const double lambda = g_.side_tip_chord / g_.side_root_chord;
  return walters::detail::finite_result("Eq. (5.9)", "result of chord", g_.side_root_chord * (1.0 + (lambda - 1.0) * s / g_.l_z));
}

double BoxWingDownwash::lift_per_span(BoxPanel panel, double density, double speed,
                                      double lift_slope, double alpha, double s) const {
  constexpr const char* eq = "Eq. (5.6)";
  check::positive(eq, "density rho", density);
  check::positive(eq, "speed V", speed);
  check::positive(eq, "lift-curve slope C_La", lift_slope);
  check::finite(eq, "angle of attack alpha", alpha);
  return walters::detail::finite_result(eq, "lift per span", 0.5 * density * speed * speed * chord(panel, s) * lift_slope * (alpha + epsilon(panel, s)));
}

double BoxWingDownwash::moment_per_span(BoxPanel panel, double density, double speed,
                                        double lift_slope, double alpha, double s) const {
  return walters::detail::finite_result("Eq. (5.7)", "moment per span",
                                        s * lift_per_span(panel, density, speed, lift_slope, alpha, s));
}

double BoxWingDownwash::moment_integral(BoxPanel panel) const {
  using boost::math::quadrature::gauss_kronrod;
  check_panel("Eq. (5.8)", panel);
  const double integral =
      panel == BoxPanel::ahs
          ? gauss_kronrod<double, 61>::integrate(
                [this](double y) { return y * epsilon(BoxPanel::ahs, y); }, -g_.l_y, g_.l_y, 15, 1e-13)
          : gauss_kronrod<double, 61>::integrate(
                [this, panel](double z) { return z * chord(panel, z) * epsilon(panel, z); }, 0.0,
                g_.l_z, 15, 1e-13);
  return walters::detail::finite_result("Eq. (5.8)", "moment integral", integral);
}

double BoxWingDownwash::moment(BoxPanel panel, double density, double speed, double lift_slope) const {
  constexpr const char* eq = "Eq. (5.8)";
  check::positive(eq, "density rho", density);
  check::positive(eq, "speed V", speed);
  check::positive(eq, "lift-curve slope C_La", lift_slope);
  check_panel(eq, panel);
  const double q = 0.5 * density * speed * speed;
  const double c = panel == BoxPanel::ahs ? g_.ahs_chord : 1.0;
  return walters::detail::finite_result(eq, "moment", q * c * lift_slope * moment_integral(panel));
}

} // namespace walters::vortex
