#include "walters/aero/nonplanar_lattice.hpp"

#include "../input_checks.hpp"
#include "biot_savart.hpp"
#include "walters/error.hpp"

#include <cmath>
#include <numbers>
#include <string>

namespace walters::aero {

namespace {

constexpr const char* npvlm = "non-planar VLM";
constexpr int max_panels = 2304;
using Vec = Eigen::Vector3d;

std::string field(std::size_t i, const char* name) { return "surfaces[" + std::to_string(i) + "]." + name; }

void check_surface(std::size_t i, const LatticeSurface& s) {
  walters::detail::finite_entries(npvlm, field(i, "root_leading_edge"), s.root_leading_edge);
  walters::detail::finite_entries(npvlm, field(i, "tip_leading_edge"), s.tip_leading_edge);
  check::positive(npvlm, field(i, "root_chord"), s.root_chord);
  check::non_negative(npvlm, field(i, "tip_chord"), s.tip_chord);
  check::at_least(npvlm, field(i, "chordwise"), s.chordwise, 1);
  check::at_least(npvlm, field(i, "spanwise"), s.spanwise, 1);
  if (s.chordwise > 64) throw domain_error(npvlm, field(i, "chordwise") + " must be at most 64, got " + std::to_string(s.chordwise));
  if (s.spanwise > 256) throw domain_error(npvlm, field(i, "spanwise") + " must be at most 256, got " + std::to_string(s.spanwise));
  const Vec span = s.tip_leading_edge - s.root_leading_edge;
  const double across = std::hypot(span.y(), span.z());
  if (!(across > 1e-12 * (span.norm() + s.root_chord)))
    throw domain_error(npvlm, field(i, "tip_leading_edge") + " - " + field(i, "root_leading_edge") +
                                  " must have a component across the free stream (y or z), got (" + format_value(span.x()) + ", " +
                                  format_value(span.y()) + ", " + format_value(span.z()) + ")");
  const std::string valid_spacing = field(i, "spacing");
  if (s.spacing != StripSpacing::uniform && s.spacing != StripSpacing::cosine_at_tip &&
      s.spacing != StripSpacing::cosine_at_both_ends)
    throw domain_error(npvlm, valid_spacing + " must be uniform, cosine_at_tip or cosine_at_both_ends, got " +
                                  std::to_string(static_cast<int>(s.spacing)));
}

double strip_edge(StripSpacing spacing, int k, int n) {
  if (k == n) return 1.0;
  switch (spacing) {
  case StripSpacing::uniform: return static_cast<double>(k) / n;
  case StripSpacing::cosine_at_tip: return std::sin(std::numbers::pi * k / (2.0 * n));
  case StripSpacing::cosine_at_both_ends: break;
  }
  return 0.5 * (1.0 - std::cos(std::numbers::pi * k / n));
}

struct Panel {
  Vec a, b, control, normal;
  std::size_t surface;
};

} // namespace

NonplanarLatticeResult nonplanar_lattice(const std::vector<LatticeSurface>& surfaces, const Eigen::Vector3d& onset) {
  if (surfaces.empty()) throw domain_error(npvlm, "surfaces must hold at least one surface, got 0");
  walters::detail::finite_entries(npvlm, "onset", onset);
  long total = 0;
  for (std::size_t i = 0; i < surfaces.size(); ++i) {
    check_surface(i, surfaces[i]);
    total += static_cast<long>(surfaces[i].chordwise) * surfaces[i].spanwise;
  }
  if (total > max_panels)
    throw domain_error(npvlm, "panels in all (chordwise x spanwise summed over the surfaces) must be at most " +
                                  std::to_string(max_panels) + ", got " + std::to_string(total));

  const Vec ex(1.0, 0.0, 0.0);
  std::vector<Panel> panel;
  panel.reserve(static_cast<std::size_t>(total));
  for (std::size_t i = 0; i < surfaces.size(); ++i) {
    const LatticeSurface& s = surfaces[i];
    const Vec span = s.tip_leading_edge - s.root_leading_edge;
    const Vec normal = ex.cross(span).normalized();
    const auto le = [&](double t) { return Vec(s.root_leading_edge + t * span); };
    const auto chord = [&](double t) { return s.root_chord + t * (s.tip_chord - s.root_chord); };
    for (int k = 0; k < s.spanwise; ++k) {
      const double t0 = strip_edge(s.spacing, k, s.spanwise), t1 = strip_edge(s.spacing, k + 1, s.spanwise);
      const double tm = 0.5 * (t0 + t1);
      for (int c = 0; c < s.chordwise; ++c) {
        const double fb = (c + 0.25) / s.chordwise, fc = (c + 0.75) / s.chordwise;
        panel.push_back({le(t0) + fb * chord(t0) * ex, le(t1) + fb * chord(t1) * ex, le(tm) + fc * chord(tm) * ex, normal, i});
      }
    }
  }

  const auto n = static_cast<Eigen::Index>(panel.size());
  Eigen::MatrixXd influence(n, n);
  Eigen::VectorXd rhs(n);
  for (Eigen::Index r = 0; r < n; ++r) {
    const Panel& p = panel[static_cast<std::size_t>(r)];
    rhs[r] = -onset.dot(p.normal);
    for (Eigen::Index c = 0; c < n; ++c) {
      const Panel& q = panel[static_cast<std::size_t>(c)];
      influence(r, c) = detail::horseshoe_velocity(p.control, q.a, q.b).dot(p.normal);
    }
  }
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(influence);
  if (!(lu.rcond() > 1e-13))
    throw domain_error(npvlm, "influence matrix must be regular (no two surfaces overlapping), got reciprocal condition " +
                                  format_value(lu.rcond()));
  NonplanarLatticeResult out;
  out.circulation = lu.solve(rhs);
  walters::detail::finite_result_entries(npvlm, "circulation", out.circulation);
  out.panels = static_cast<int>(n);

  std::vector<Vec> force(surfaces.size(), Vec::Zero());
  std::vector<Vec> first(surfaces.size(), Vec::Zero()), centroid(surfaces.size(), Vec::Zero());
  std::vector<Vec> forces(panel.size());
  for (std::size_t j = 0; j < panel.size(); ++j) {
    const Panel& p = panel[j];
    forces[j] = 2.0 * out.circulation[static_cast<Eigen::Index>(j)] * ex.cross(p.b - p.a);
    force[p.surface] += forces[j];
    out.moment += (0.5 * (p.a + p.b)).cross(forces[j]);
  }
  std::vector<double> weight(surfaces.size(), 0.0);
  std::vector<int> count(surfaces.size(), 0);
  for (std::size_t j = 0; j < panel.size(); ++j) {
    const Panel& p = panel[j];
    const Vec mid = 0.5 * (p.a + p.b);
    const double fn = force[p.surface].norm();
    const double w = fn > 0.0 ? forces[j].dot(force[p.surface]) / fn : 0.0;
    first[p.surface] += w * mid;
    weight[p.surface] += w;
    centroid[p.surface] += mid;
    ++count[p.surface];
  }
  for (std::size_t i = 0; i < surfaces.size(); ++i) {
    out.force += force[i];
    out.surface_force.push_back(force[i]);
    const bool loaded = std::abs(weight[i]) > 1e-12 * (1.0 + force[i].norm());
    out.surface_centre.push_back(loaded ? Vec(first[i] / weight[i]) : Vec(centroid[i] / count[i]));
  }
  walters::detail::finite_result_entries(npvlm, "force (the geometry overflows)", out.force);
  walters::detail::finite_result_entries(npvlm, "moment (the geometry overflows)", out.moment);
  for (std::size_t i = 0; i < surfaces.size(); ++i) {
    walters::detail::finite_result_entries(npvlm, "surface force (the geometry overflows)", out.surface_force[i]);
    walters::detail::finite_result_entries(npvlm, "centre of pressure (the geometry overflows)", out.surface_centre[i]);
  }
  return out;
}

} // namespace walters::aero
