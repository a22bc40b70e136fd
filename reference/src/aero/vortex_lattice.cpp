#include "walters/aero/vortex_lattice.hpp"

#include "../input_checks.hpp"
#include "biot_savart.hpp"
#include "walters/error.hpp"

#include <cmath>
#include <numbers>
#include <vector>

namespace walters::aero {

namespace {

constexpr const char* vlm = "VLM";
using Vec = Eigen::Vector3d;

void check_planform(const TrapezoidalPlanform& p) {
  check::positive(vlm, "root chord c_r", p.root_chord);
  check::non_negative(vlm, "tip chord c_t", p.tip_chord);
  check::positive(vlm, "semi-span s", p.semi_span);
  check::finite(vlm, "tip leading-edge offset", p.tip_leading_edge_offset);
}

// Upward velocity of a horseshoe (positive circulation lifts).
double horseshoe_w(const Vec& p, const Vec& a, const Vec& b) { return detail::horseshoe_velocity(p, a, b).z(); }

} // namespace

TrapezoidalPlanform unswept_quarter_chord_planform(double root_chord, double tip_chord, double semi_span) {
  TrapezoidalPlanform p{root_chord, tip_chord, semi_span, 0.0};
  check_planform(p);
  p.tip_leading_edge_offset = (root_chord - tip_chord) / 4.0;
  return p;
}

VortexLatticeResult vortex_lattice(const TrapezoidalPlanform& planform, int chordwise, int spanwise,
                                   SpanwiseSpacing spacing) {
  check_planform(planform);
  check::at_least(vlm, "chordwise panel count", chordwise, 1);
  check::at_least(vlm, "spanwise panel count", spanwise, 1);
  const double s = planform.semi_span;
  const auto x_le = [&](double y) { return planform.tip_leading_edge_offset * y / s; };
  const auto chord = [&](double y) {
    return planform.root_chord + (planform.tip_chord - planform.root_chord) * y / s;
  };

  std::vector<double> edge(static_cast<std::size_t>(spanwise) + 1);
  for (int k = 0; k <= spanwise; ++k)
    edge[static_cast<std::size_t>(k)] =
        spacing == SpanwiseSpacing::uniform ? s * k / spanwise
                                            : s * std::sin(std::numbers::pi * k / (2.0 * spanwise));
  edge.back() = s;

  const int n = chordwise * spanwise;
  std::vector<Vec> a(static_cast<std::size_t>(n)), b(a), cp(a);
  std::vector<double> width(static_cast<std::size_t>(n));
  for (int k = 0; k < spanwise; ++k) {
    const double y0 = edge[static_cast<std::size_t>(k)], y1 = edge[static_cast<std::size_t>(k) + 1];
    const double ym = 0.5 * (y0 + y1);
    for (int i = 0; i < chordwise; ++i) {
      const auto idx = static_cast<std::size_t>(k * chordwise + i);
      const double fb = (i + 0.25) / chordwise, fc = (i + 0.75) / chordwise;
      a[idx] = Vec(x_le(y0) + fb * chord(y0), y0, 0.0);
      b[idx] = Vec(x_le(y1) + fb * chord(y1), y1, 0.0);
      cp[idx] = Vec(x_le(ym) + fc * chord(ym), ym, 0.0);
      width[idx] = y1 - y0;
    }
  }

  Eigen::MatrixXd influence(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const auto ii = static_cast<std::size_t>(i), jj = static_cast<std::size_t>(j);
      // Mirror image about y = 0: the bound vortex keeps its +y direction.
      const Vec ai(b[jj].x(), -b[jj].y(), 0.0), bi(a[jj].x(), -a[jj].y(), 0.0);
      influence(i, j) = horseshoe_w(cp[ii], a[jj], b[jj]) + horseshoe_w(cp[ii], ai, bi);
    }
  // Flow tangency at unit speed and unit angle: induced w = -V alpha.
  const Eigen::VectorXd gamma = influence.partialPivLu().solve(-Eigen::VectorXd::Ones(n));
  if (!gamma.allFinite()) throw domain_error(vlm, "singular influence matrix for the given planform");

  const double area = 0.5 * (planform.root_chord + planform.tip_chord) * s; // half wing
  VortexLatticeResult r;
  r.panels = n;
  r.aspect_ratio = 4.0 * s * s / (2.0 * area);
  r.strip_y.resize(spanwise);
  r.strip_loading.resize(spanwise);
  double lift = 0.0, moment_y = 0.0, moment_x = 0.0;
  for (int k = 0; k < spanwise; ++k) {
    double strip = 0.0, strip_x = 0.0;
    for (int i = 0; i < chordwise; ++i) {
      const auto idx = static_cast<std::size_t>(k * chordwise + i);
      const double g = gamma[k * chordwise + i] * width[idx];
      strip += g;
      strip_x += g * 0.5 * (a[idx].x() + b[idx].x());
    }
    const double ym = cp[static_cast<std::size_t>(k * chordwise)].y();
    lift += strip;
    moment_y += strip * ym;
    moment_x += strip_x;
    r.strip_y[k] = ym / s;
    r.strip_loading[k] = strip / width[static_cast<std::size_t>(k * chordwise)];
  }
  // Lift of the half = rho V sum(Gamma dy); C_L = lift / (q S) with V = alpha = 1.
  r.lift_slope = 2.0 * lift / area;
  r.spanwise_centre = moment_y / lift / s;
  const double y_cp = moment_y / lift;
  r.chordwise_centre = (moment_x / lift - x_le(y_cp)) / chord(y_cp);
  // Span loading c C_l / (c_mean C_L): 2 Gamma' / (c_mean C_L) with c_mean = S/s.
  r.strip_loading *= 2.0 / (area / s * r.lift_slope);
  for (const double v : {r.lift_slope, r.spanwise_centre, r.chordwise_centre, r.aspect_ratio})
    walters::detail::finite_result(vlm, "result (the planform overflows)", v);
  walters::detail::finite_result_entries(vlm, "strip loading", r.strip_loading);
  walters::detail::finite_result_entries(vlm, "strip position", r.strip_y);
  return r;
}

} // namespace walters::aero
