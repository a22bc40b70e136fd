// Study "planform": trapezoidal and rectangular surfaces (Section 3.2.1, Table 5.1): S, AR,
// C_La by Eq. (3.1), lifting-line coefficients and y0/s at N stations, flap effectiveness,
// and the vortex lattice beside them.

#include "study.hpp"

#include "walters/aero/flap.hpp"
#include "walters/aero/lift_curve_slope.hpp"
#include "walters/aero/lifting_line.hpp"
#include "walters/aero/monoplane.hpp"
#include "walters/aero/planform.hpp"
#include "walters/aero/rectangular_lifting_line.hpp"
#include "walters/aero/vortex_lattice.hpp"

#include <cmath>
#include <map>
#include <mutex>
#include <numbers>
#include <tuple>

namespace walters::cli {

Schema planform_schema() {
  Schema s;
  s.study = "planform";
  s.title = "lifting surfaces: area, aspect ratio, lift slope, lift location, flaps";
  s.reference = "Section 3.2.1, Eqs. (3.1)-(3.15), (3.35)-(3.36), Table 5.1";
  s.keys = {
      number("surfaces.*.root_chord_ft", "ft", positive(), std::nullopt, "root chord c_r of the surface"),
      number("surfaces.*.tip_chord_ft", "ft", positive(), std::nullopt, "tip chord c_t (<= c_r; = c_r for a rectangle)"),
      number("surfaces.*.span_ft", "ft", positive(), std::nullopt,
             "spanwise length as printed in Table 5.1: the panel's semi-span s (half) or whole span b (full)"),
      text("surfaces.*.mounting", {"half", "full"}, std::nullopt,
           "half: a panel on a wall, reflected about its root (AR = 2 s^2/S); full: a free wing (AR = b^2/S)"),
      number("surfaces.*.flap_chord_ft", "ft", non_negative(), 0.0, "flap chord c_f (0: no flap; < the tip chord)"),
      integer("lifting_line.stations", {1.0, 8.0, false, false}, 4, "collocation stations N of Eqs. (3.3)-(3.13) (Section 3.2.1 uses 4)"),
      integer("vortex_lattice.panels", {1.0, 64.0, false, false}, 12, "chordwise and spanwise panels of the vortex lattice (per half)"),
  };
  s.results = {
      {"surfaces", "-", "one object per surface in file order"},
      {"surfaces[].name", "-", "table name of the surface"},
      {"surfaces[].area_ft2", "ft^2",
       "S = (c_r + c_t) x span_ft / 2: the area of the panel (half: span_ft = semi-span s) or of the whole wing "
       "(full: span_ft = whole span b)"},
      {"surfaces[].aspect_ratio", "-", "AR as mounted"},
      {"surfaces[].CLa_eq3_1_per_rad", "1/rad", "Eq. (3.1)"},
      {"surfaces[].lifting_line", "-",
       "harmonics n, coefficients A_n per rad of incidence, CL_per_rad, y0_over_s (lift centroid), y0_over_s_eq3_15 "
       "(trapezoid, as the thesis evaluates Eq. 3.15). The A_n of the two planforms are normalised as the thesis "
       "normalises each: a rectangle (tip chord = root chord) by Eqs. (3.3)-(3.6), C_L = pi^2 A_1 / 2; a trapezoid "
       "by the monoplane series Gamma = 4 s V sum A_n sin n phi, Eqs. (3.12)-(3.14), C_L = pi AR A_1. Compare "
       "CL_per_rad and y0_over_s across planforms, not A_n"},
      {"surfaces[].flap_effectiveness", "-", "tau (null without a flap)"},
      {"surfaces[].vortex_lattice", "1/rad, -", "CLa_per_rad, y_cp_over_s, chordwise centre"},
  };
  s.cross_check = [](const Case& c) {
    std::vector<std::string> p;
    const auto names = c.instances("surfaces");
    if (names.empty()) p.push_back(c.file().string() + ": missing required table [surfaces.NAME] (at least one surface)");
    for (const auto& n : names) {
      const std::string k = "surfaces." + n + ".";
      const double cr = c.num(k + "root_chord_ft"), ct = c.num(k + "tip_chord_ft"), cf = c.num(k + "flap_chord_ft");
      if (ct > cr)
        p.push_back(c.where(k + "tip_chord_ft") + " must be <= " + k + "root_chord_ft = " + num(cr) +
                    " (taper ratio in (0, 1], Eq. (3.12)), got " + num(ct));
      if (cf >= std::min(cr, ct))
        p.push_back(c.where(k + "flap_chord_ft") + " must be < the tip chord " + num(std::min(cr, ct)) +
                    " ft (a flap narrower than the chord, Eq. (3.35)), got " + num(cf));
    }
    return p;
  };
  return s;
}

namespace {

// The vortex lattice of one surface, remembered per process by its inputs: a sweep of one
// surface's key solves only that surface's lattice again (the same numbers as a new solve).
aero::VortexLatticeResult cached_vortex_lattice(double root_chord, double tip_chord, double semi_span, int panels) {
  static std::mutex lock;
  static std::map<std::tuple<double, double, double, int>, aero::VortexLatticeResult> memo;
  const auto key = std::make_tuple(root_chord, tip_chord, semi_span, panels);
  {
    const std::lock_guard<std::mutex> hold(lock);
    if (const auto hit = memo.find(key); hit != memo.end()) return hit->second;
  }
  auto result = aero::vortex_lattice(aero::unswept_quarter_chord_planform(root_chord, tip_chord, semi_span), panels, panels);
  const std::lock_guard<std::mutex> hold(lock);
  if (memo.size() >= 256) memo.clear(); // bounded
  memo.emplace(key, result);
  return result;
}

} // namespace

Outcome run_planform(const Case& c) {
  Outcome o;
  const int stations = static_cast<int>(c.integer("lifting_line.stations"));
  const int panels = static_cast<int>(c.integer("vortex_lattice.panels"));
  nlohmann::ordered_json surfaces = nlohmann::ordered_json::array();
  std::string md = "### Surfaces (Eq. (3.1), lifting line at " + std::to_string(stations) + " stations, vortex lattice " +
                   std::to_string(panels) + " x " + std::to_string(panels) + ")\n\n"
                   "| surface | S (ft²) | AR | C_Lα Eq. (3.1) (1/rad) | C_Lα lifting line | y0/s lifting line | y0/s Eq. (3.15) | τ flap | C_Lα VLM | y_cp/s VLM |\n"
                   "|---|---|---|---|---|---|---|---|---|---|\n";
  Figure fig{"lift_curve_slope", "Lift-curve slope against aspect ratio, Eq. (3.1), the surfaces marked",
             {"AR", "Eq. (3.1)", "surface AR", "surface Eq. (3.1)", "surface lifting line", "surface VLM"}, {}, 0,
             {1, 3, 4, 5}, "set xlabel 'aspect ratio AR'\nset ylabel 'lift-curve slope (1/rad)'\nset key right bottom", "lp", {}};
  const double nan = std::nan("");
  double ar_max = 0.0;
  for (const auto& n : c.instances("surfaces")) {
    const std::string k = "surfaces." + n + ".";
    const double cr = c.num(k + "root_chord_ft"), ct = c.num(k + "tip_chord_ft"), span = c.num(k + "span_ft");
    const double cf = c.num(k + "flap_chord_ft");
    const bool half = c.text(k + "mounting") == "half";
    const auto m = half ? aero::Mounting::half_wing : aero::Mounting::full_wing;
    const double area = aero::trapezoid_area(cr, ct, span);
    const double ar = aero::aspect_ratio(span, area, m);
    const double cla = aero::lift_curve_slope(ar);
    const double taper = ct / cr;
    const bool rect = ct == cr;
    const aero::CollocationSolution sol = rect ? aero::rectangular_wing_coefficients(ar, 1.0, stations)
                                               : aero::trapezoidal_wing_coefficients(ar, taper, 1.0, stations);
    const double cl = rect ? aero::rectangular_wing_lift_coefficient(sol) : aero::trapezoidal_wing_lift_coefficient(ar, sol);
    const double y0 = aero::spanwise_lift_location(sol);
    const double y0_315 = rect ? y0 : aero::trapezoidal_wing_lift_location_as_printed(taper, sol);
    nlohmann::ordered_json flap;
    if (cf > 0.0) flap = rect ? aero::flap_effectiveness(cf / cr) : aero::strip_flap_effectiveness(cf, cr, taper);
    const double semi = half ? span : span / 2.0;
    const auto vlm = cached_vortex_lattice(cr, ct, semi, panels);
    nlohmann::ordered_json coeff = nlohmann::ordered_json::array();
    for (Eigen::Index i = 0; i < sol.coefficients.size(); ++i) coeff.push_back(sol.coefficients(i));
    surfaces.push_back({{"name", n},
                        {"area_ft2", area},
                        {"aspect_ratio", ar},
                        {"CLa_eq3_1_per_rad", cla},
                        {"lifting_line",
                         {{"harmonics", sol.harmonics},
                          {"coefficients_per_rad", coeff},
                          {"least_squares", sol.least_squares},
                          {"CL_per_rad", cl},
                          {"y0_over_s", y0},
                          {"y0_over_s_eq3_15", y0_315}}},
                        {"flap_effectiveness", flap},
                        {"vortex_lattice",
                         {{"CLa_per_rad", vlm.lift_slope},
                          {"y_cp_over_s", vlm.spanwise_centre},
                          {"x_cp_over_chord", vlm.chordwise_centre}}}});
    md += "| " + n + " | " + num(area) + " | " + num(ar) + " | " + num(cla, 4) + " | " + num(cl, 4) + " | " + num(y0, 4) +
          " | " + num(y0_315, 4) + " | " + (cf > 0.0 ? num(flap.get<double>(), 4) : std::string("-")) + " | " +
          num(vlm.lift_slope, 4) + " | " + num(vlm.spanwise_centre, 4) + " |\n";
    fig.rows.push_back({nan, nan, ar, cla, cl, vlm.lift_slope});
    ar_max = std::max(ar_max, ar);
  }
  const double top = std::max(4.0, 1.5 * ar_max);
  for (int i = 1; i <= 120; ++i) {
    const double ar = top * i / 120.0;
    fig.rows.push_back({ar, aero::lift_curve_slope(ar), nan, nan, nan, nan});
  }
  fig.y = {1, 3, 4, 5};
  fig.y_x = {0, 2, 2, 2}; // the surfaces against their own AR column
  o.result["surfaces"] = surfaces;
  o.report = md + "\nLifting-line coefficients are per radian of incidence (alpha = 1), normalised as the thesis does for "
                  "each planform (rectangle: C_L = π² A_1/2, Eqs. (3.3)-(3.6); trapezoid: Γ = 4sV Σ A_n sin nφ, C_L = π AR A_1, "
                  "Eqs. (3.12)-(3.14)); y0/s is the spanwise lift centroid of one half as a fraction of its semi-span. "
                  "S = (c_r + c_t) × span/2 is the panel's area (half) or the whole wing's (full).\n";
  o.figures = {fig};
  return o;
}

} // namespace walters::cli

// ---------------------------------------------------------------------------------------------
#include "planform_case.hpp"

namespace walters::cli {

PlanformTable::PlanformTable(const std::filesystem::path& case_file)
    : columns_{"n", "wing", "type", "mounting", "root_chord_ft", "tip_chord_ft", "span_ft"} {
  const Case c = load_case(case_file);
  if (c.schema().study != "planform") throw std::runtime_error(case_file.string() + ": not a planform case");
  int n = 0;
  for (const auto& name : c.instances("surfaces")) {
    const std::string k = "surfaces." + name + ".";
    const double cr = c.num(k + "root_chord_ft"), ct = c.num(k + "tip_chord_ft"), span = c.num(k + "span_ft");
    ++n;
    rows_.push_back({std::to_string(n), name, ct == cr ? "Rect" : "Trap", c.text(k + "mounting"), "", "", ""});
    numbers_.push_back({static_cast<double>(n), 0, 0, 0, cr, ct, span});
  }
}

const std::string& PlanformTable::text(std::size_t row, const std::string& column) const {
  for (std::size_t j = 0; j < columns_.size(); ++j)
    if (columns_[j] == column) return rows_.at(row).at(j);
  throw std::runtime_error("planform case: no column " + column);
}

double PlanformTable::number(std::size_t row, const std::string& column) const {
  for (std::size_t j = 0; j < columns_.size(); ++j)
    if (columns_[j] == column && (j == 0 || j >= 4)) return numbers_.at(row).at(j);
  throw std::runtime_error("planform case: no numeric column " + column);
}

} // namespace walters::cli
