#include "lifting_surfaces.hpp"

#include "walters/aero/lift_curve_slope.hpp"
#include "walters/aero/lifting_line.hpp"
#include "walters/aero/monoplane.hpp"
#include "walters/aero/planform.hpp"
#include "walters/aero/vortex_lattice.hpp"
#include "walters/annular/lifting_line.hpp"
#include "walters/annular/vortex_ring_lattice.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <tuple>

namespace walters::cli {

namespace {

std::string show(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

// The ring lattice, cached per process: a sweep over any other key reuses it (a pure function of
// its arguments, so bit for bit the same), at most 256 kept.
annular::RingLatticeSolution cached_ring_lattice(double aspect_ratio, int chordwise, int round) {
  static std::mutex mutex;
  static std::map<std::tuple<double, int, int>, annular::RingLatticeSolution> cache;
  const auto key = std::make_tuple(aspect_ratio, chordwise, round);
  {
    const std::lock_guard lock(mutex);
    if (const auto it = cache.find(key); it != cache.end()) return it->second;
  }
  const auto s = annular::solve_vortex_ring_lattice(aspect_ratio, chordwise, round);
  const std::lock_guard lock(mutex);
  if (cache.size() >= 256) cache.clear();
  cache.emplace(key, s);
  return s;
}

// The planform lattice, cached per process likewise (a sweep or a change of one surface reuses the others).
walters::aero::VortexLatticeResult cached_planform_lattice(const walters::aero::TrapezoidalPlanform& pf, int chordwise, int spanwise) {
  static std::mutex mutex;
  static std::map<std::tuple<double, double, double, double, int, int>, walters::aero::VortexLatticeResult> cache;
  const auto key = std::make_tuple(pf.root_chord, pf.tip_chord, pf.semi_span, pf.tip_leading_edge_offset, chordwise, spanwise);
  {
    const std::lock_guard lock(mutex);
    if (const auto it = cache.find(key); it != cache.end()) return it->second;
  }
  auto r = walters::aero::vortex_lattice(pf, chordwise, spanwise);
  const std::lock_guard lock(mutex);
  if (cache.size() >= 256) cache.clear();
  cache.emplace(key, r);
  return r;
}

} // namespace

const std::vector<std::string>& aero_model_names() {
  static const std::vector<std::string> names{"empirical", "lifting-line", "vortex-lattice"};
  return names;
}

const std::string& aero_model_name(AeroModel m) {
  const auto i = static_cast<int>(m);
  if (i < 0 || i > 2)
    throw std::invalid_argument("aero.model: must be empirical, lifting-line or vortex-lattice, got enum value " + std::to_string(i));
  return aero_model_names()[static_cast<std::size_t>(i)];
}

AeroModel parse_aero_model(const std::string& text) {
  for (AeroModel m : {AeroModel::empirical, AeroModel::lifting_line, AeroModel::vortex_lattice})
    if (text == aero_model_name(m)) return m;
  throw std::invalid_argument("aero.model: must be empirical, lifting-line or vortex-lattice, got '" + text + "'");
}

void validate(const RingPanels& p) {
  if (p.chordwise < 1 || p.chordwise > 24)
    throw std::invalid_argument("aero.ring_lattice.chordwise: must be 1 ... 24, got " + std::to_string(p.chordwise));
  if (p.round < 8 || p.round > 192 || p.round % 4 != 0)
    throw std::invalid_argument("aero.ring_lattice.round: must be 8 ... 192 and a multiple of 4 (symmetric about both "
                                "planes), got " + std::to_string(p.round));
  if (p.chordwise * p.round > 2304)
    throw std::invalid_argument("aero.ring_lattice.round: chordwise x round must be <= 2304 panels (the lattice's "
                                "solve grows as the cube of the count), got " + std::to_string(p.chordwise) + " x " +
                                std::to_string(p.round) + " = " + std::to_string(p.chordwise * p.round));
}

RingPanels coarser(const RingPanels& p) {
  validate(p);
  return {std::max(1, p.chordwise / 2), std::max(8, p.round / 8 * 4)};
}

RingAero ring_aero(double aspect_ratio, AeroModel m, const RingPanels& panels) {
  (void)aero_model_name(m);
  validate(panels);
  RingAero r;
  r.panels = panels;
  r.coarse = coarser(panels);
  if (m != AeroModel::vortex_lattice) {
    r.slope = annular::lifting_line_lift_curve_slope(aspect_ratio);
    r.centre = 0.25; // the lifting line's lift (Sections 3.2.1, 3.2.2)
    r.coarse_slope = r.slope;
    r.coarse_centre = r.centre;
    return r;
  }
  r.lattice = true;
  const auto fine = cached_ring_lattice(aspect_ratio, panels.chordwise, panels.round);
  const auto coarse = cached_ring_lattice(aspect_ratio, r.coarse.chordwise, r.coarse.round);
  r.slope = fine.lift_curve_slope;
  r.centre = fine.chordwise_centre;
  r.coarse_slope = coarse.lift_curve_slope;
  r.coarse_centre = coarse.chordwise_centre;
  return r;
}

TowedModel towed_model(const towed::RingWingGeometry& g, const towed::FlightCondition& f, double dCm_dxi, AeroModel m,
                       const RingPanels& panels, double arm_reference) {
  (void)aero_model_name(m);
  validate(panels);
  if (!(arm_reference >= 0.0 && arm_reference <= 1.0))
    throw std::invalid_argument("aero.model: the point the printed arms l, l_F reach (Section 3.3.1 derivatives) must be "
                                "x/c in [0, 1], got " + show(arm_reference));
  TowedModel t;
  if (m != AeroModel::vortex_lattice) {
    t.aero = towed::stability_derivatives(g, f, dCm_dxi);
    t.aft = ring_aero(t.aero.A, m, panels);
    t.fore = ring_aero(t.aero.A_F, m, panels);
    t.arm_aft = g.l;
    t.arm_fore = g.l_F;
    return t;
  }
  const towed::TowedAerodynamics printed_arms = towed::stability_derivatives(g, f, dCm_dxi); // checks g and f
  t.aft = ring_aero(printed_arms.A, m, panels);
  t.fore = ring_aero(printed_arms.A_F, m, panels);
  t.arm_aft = g.l + (t.aft.centre - arm_reference) * g.c;
  t.arm_fore = g.l_F - (t.fore.centre - arm_reference) * g.c_F;
  if (!(t.arm_aft > 0.0))
    throw std::invalid_argument("aero.model = vortex-lattice: the aft ring's lift arm l + (x_cp/c - x_ref/c) c must be > 0 "
                                "(Section 3.3.1 derivatives), got " + show(t.arm_aft) + " m");
  if (!(t.arm_fore > 0.0))
    throw std::invalid_argument("aero.model = vortex-lattice: the fore ring's lift arm l_F - (x_cp/c_F - x_ref/c_F) c_F must be "
                                "> 0 (Section 3.3.1 derivatives), got " + show(t.arm_fore) + " m");
  const double K = towed::polar_induced_drag_factor(printed_arms.A);
  towed::RingWingGeometry at_cp = g;
  at_cp.l = t.arm_aft;
  at_cp.l_F = t.arm_fore;
  const auto geometric = towed::stability_derivatives(g, f, t.aft.slope, t.fore.slope, dCm_dxi, K);
  t.aero = towed::stability_derivatives(at_cp, f, t.aft.slope, t.fore.slope, dCm_dxi, K);
  t.aero.d.M_eta = geometric.d.M_eta;
  t.aero.d.M_xi = geometric.d.M_xi;
  t.aero.d.M_Axi = geometric.d.M_Axi;
  return t;
}

void validate(const LatticePanels& p) {
  if (p.chordwise < 2 || p.chordwise > 32)
    throw std::invalid_argument("aero.vortex_lattice.chordwise: must be 2 ... 32 (half of it is the coarser lattice of "
                                "the extrapolation), got " + std::to_string(p.chordwise));
  if (p.spanwise < 2 || p.spanwise > 32)
    throw std::invalid_argument("aero.vortex_lattice.spanwise: must be 2 ... 32 (half of it is the coarser lattice of "
                                "the extrapolation), got " + std::to_string(p.spanwise));
}

double PlanformAero::slope(AeroModel m) const {
  switch (m) {
  case AeroModel::empirical: return slope_eq3_1;
  case AeroModel::lifting_line: return slope_lifting_line;
  case AeroModel::vortex_lattice: return slope_lattice;
  }
  (void)aero_model_name(m); // throws: an enum value out of range
  return 0.0;
}

double PlanformAero::y0_over_s(AeroModel m) const {
  (void)aero_model_name(m);
  return m == AeroModel::vortex_lattice ? y_cp_lattice : y0_lifting_line;
}

PlanformAero planform_aero(const Planform& p, const LatticePanels& panels) {
  validate(panels);
  namespace ar = walters::aero;
  if (!(p.tip_chord <= p.root_chord))
    throw std::invalid_argument("aero.surfaces." + p.name + ".tip_chord_ft: must be <= root_chord_ft = " + show(p.root_chord) +
                                " (taper ratio in (0, 1], Eq. (3.12)), got " + show(p.tip_chord));
  PlanformAero a;
  a.area = ar::trapezoid_area(p.root_chord, p.tip_chord, p.span);
  a.aspect_ratio = ar::aspect_ratio(p.span, a.area, p.half ? ar::Mounting::half_wing : ar::Mounting::full_wing);
  a.slope_eq3_1 = ar::lift_curve_slope(a.aspect_ratio);
  const auto ll = ar::trapezoidal_wing_coefficients(a.aspect_ratio, p.tip_chord / p.root_chord, 1.0, 4);
  a.slope_lifting_line = ar::trapezoidal_wing_lift_coefficient(a.aspect_ratio, ll);
  a.y0_lifting_line = p.half ? ar::spanwise_lift_location(ll) : 0.0;
  const auto pf = ar::unswept_quarter_chord_planform(p.root_chord, p.tip_chord, p.half ? p.span : p.span / 2.0);
  const auto coarse = cached_planform_lattice(pf, panels.chordwise / 2, panels.spanwise / 2);
  const auto fine = cached_planform_lattice(pf, panels.chordwise, panels.spanwise);
  a.slope_lattice_fine = fine.lift_slope;
  a.y_cp_lattice_fine = p.half ? fine.spanwise_centre : 0.0;
  a.slope_lattice = 2.0 * fine.lift_slope - coarse.lift_slope;
  a.y_cp_lattice = p.half ? 2.0 * fine.spanwise_centre - coarse.spanwise_centre : 0.0;
  a.x_cp_lattice = 2.0 * fine.chordwise_centre - coarse.chordwise_centre;
  return a;
}

double lumped_slope_scale(const std::vector<PlanformAero>& surfaces, AeroModel m) {
  (void)aero_model_name(m);
  if (surfaces.empty())
    throw std::invalid_argument("aero.model = " + aero_model_name(m) + ": the lumped C_La is scaled by at least one surface "
                                "[aero.surfaces.NAME], got none");
  double model = 0.0, eq31 = 0.0;
  for (const auto& s : surfaces) {
    model += s.area * s.slope(m);
    eq31 += s.area * s.slope_eq3_1;
  }
  return model / eq31;
}

} // namespace walters::cli
