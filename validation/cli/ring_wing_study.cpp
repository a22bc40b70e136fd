// Study "ring_wing": an annular wing by the theories of Section 3.2.2 side by side (strip
// theory, lifting line, the alternate (Weissinger) lifting line), with optional measured data.

#include "study.hpp"

#include "tsv.hpp"

#include "walters/annular/lifting_line.hpp"
#include "walters/annular/strip_theory.hpp"
#include "walters/annular/weissinger.hpp"

#include <cmath>
#include <numbers>

namespace walters::cli {

Schema ring_wing_schema() {
  Schema s;
  s.study = "ring_wing";
  s.title = "ring (annular) wing: strip theory, lifting line, alternate lifting line";
  s.reference = "Section 3.2.2, Eqs. (3.39)-(3.60), Figures 3-12 to 3-21";
  s.keys = {
      number("ring.radius_m", "m", positive(), std::nullopt, "ring radius r (diameter d = 2r)"),
      number("ring.chord_m", "m", positive(), std::nullopt, "ring chord c; AR = 2r/c as in the thesis"),
      number("flow.speed_m_s", "m/s", positive(), std::nullopt, "free-stream speed V"),
      number("flow.air_density_kg_m3", "kg/m^3", positive(), std::nullopt, "air density rho"),
      number("sweep.alpha_max_deg", "deg", {0.0, 90.0, true, false}, 10.0, "largest angle of attack of the curves"),
      integer("sweep.points", {2.0, 100000.0, false, false}, 41, "angles from -alpha_max to alpha_max"),
      text("measured.file", {}, "", "optional tab-separated file (columns alpha_deg, cl, optionally aspect_ratio to "
                                    "select this ring; '#' comments) plotted beside the theories; relative to the case "
                                    "file; empty: none"),
  };
  s.results = {
      {"aspect_ratio", "-", "AR = 2r/c"},
      {"area_m2", "m^2", "projected area S = 2rc"},
      {"CLa_per_rad", "1/rad", "strip (Eq. 3.39), lifting_line (Eq. 3.59), alternate (Weissinger)"},
      {"induced_drag_factor", "-", "K of C_Di = K C_L^2, Eq. (3.60)"},
      {"lift_per_rad_N", "N/rad", "dL/dalpha = q S C_La of each theory at the flow of the case"},
      {"measured_points", "-", "number of measured points read (0 without a file)"},
  };
  return s;
}

Outcome run_ring_wing(const Case& c) {
  Outcome o;
  const double r = c.num("ring.radius_m"), ch = c.num("ring.chord_m");
  const double V = c.num("flow.speed_m_s"), rho = c.num("flow.air_density_kg_m3");
  const double ar = annular::aspect_ratio(r, ch);
  const double S = 2.0 * r * ch, q = 0.5 * rho * V * V;
  const double strip = annular::strip_lift_curve_slope();
  const double ll = annular::lifting_line_lift_curve_slope(ar);
  const double alt = annular::alternate_lift_curve_slope(ar);
  const double K = annular::induced_drag_factor(ar);
  o.result["aspect_ratio"] = ar;
  o.result["area_m2"] = S;
  o.result["CLa_per_rad"] = {{"strip", strip}, {"lifting_line", ll}, {"alternate", alt}};
  o.result["induced_drag_factor"] = K;
  o.result["lift_per_rad_N"] = {{"strip", q * S * strip}, {"lifting_line", q * S * ll}, {"alternate", q * S * alt}};

  const double amax = c.num("sweep.alpha_max_deg") * std::numbers::pi / 180.0;
  const int n = static_cast<int>(c.integer("sweep.points"));
  Figure f{"ring_wing_cl", "Ring wing lift coefficient against angle of attack",
           {"alpha_deg", "strip theory", "lifting line", "alternate lifting line", "measured alpha_deg", "measured C_L"},
           {}, 0, {1, 2, 3, 5}, "set xlabel 'angle of attack (deg)'\nset ylabel 'C_L'\nset key top left", "l", {}};
  f.y_x = {0, 0, 0, 4};
  const double nan = std::nan("");
  for (int i = 0; i < n; ++i) {
    const double a = -amax + 2.0 * amax * i / (n - 1);
    f.rows.push_back({a * 180.0 / std::numbers::pi, annular::strip_lift_coefficient(a),
                      annular::lifting_line_lift_coefficient(ar, a), annular::alternate_lift_coefficient(ar, a), nan, nan});
  }
  std::size_t measured = 0;
  bool no_match = false; // a table of other rings only
  const std::string file = c.text("measured.file");
  if (!file.empty()) {
    const std::filesystem::path p = c.file().parent_path() / file;
    if (!std::filesystem::is_regular_file(p))
      throw CaseError({c.where("measured.file") + " must name an existing file (relative to the case file), got \"" +
                       file + "\"" + (std::filesystem::exists(p) ? " (not a regular file)" : "")});
    try {
      const walters::data::Table t(p);
      bool has_ar = true;
      try {
        if (t.size() > 0) (void)t.text(0, "aspect_ratio");
      } catch (const std::runtime_error&) {
        has_ar = false;
      }
      std::size_t rows = 0;
      for (std::size_t i = 0; i < t.size(); ++i) {
        ++rows;
        // A file of several rings (column aspect_ratio, 4 digits): the rows of this ring only.
        if (has_ar && std::abs(t.number(i, "aspect_ratio") - ar) > 5e-4 * std::max(1.0, ar)) continue;
        const double al = t.number(i, "alpha_deg"), cl = t.number(i, "cl");
        if (!std::isfinite(al) || !std::isfinite(cl))
          throw std::runtime_error("row " + std::to_string(i + 1) + ": alpha_deg and cl must be finite");
        f.rows.push_back({nan, nan, nan, nan, al, cl});
        ++measured;
      }
      if (rows == 0) throw std::runtime_error("no data rows (expected a header with alpha_deg and cl, then rows)");
      if (measured == 0) no_match = true;
    } catch (const std::invalid_argument&) {
      throw CaseError({c.where("measured.file") + ": \"" + file + "\" holds a cell that is not a number"});
    } catch (const std::out_of_range&) {
      throw CaseError({c.where("measured.file") + ": \"" + file + "\" holds a number out of range"});
    } catch (const std::runtime_error& e) {
      std::string why = e.what();
      const std::string prefix = p.string() + ": ";
      if (why.rfind(prefix, 0) == 0) why = why.substr(prefix.size());
      throw CaseError({c.where("measured.file") + ": \"" + file + "\" is not a measured-data table: " + why});
    }
  }
  o.result["measured_points"] = measured;
  o.figures = {f};
  o.report = "### Ring wing, AR = 2r/c = " + num(ar) + ", S = 2rc = " + num(S) + " m²\n\n"
             "| theory | C_Lα (1/rad) | dL/dα (N/rad) |\n|---|---|---|\n"
             "| strip theory, Eq. (3.39) | " + num(strip) + " | " + num(q * S * strip) + " |\n"
             "| lifting line, Eq. (3.59) | " + num(ll) + " | " + num(q * S * ll) + " |\n"
             "| alternate lifting line (Weissinger) | " + num(alt) + " | " + num(q * S * alt) + " |\n\n"
             "Induced drag factor K = " + num(K) + " (C_Di = K C_L², Eq. (3.60)). Measured points plotted: " +
             std::to_string(measured) +
             (no_match ? " (`" + file + "` has no row for AR = " + num(ar, 4) + ": its aspect_ratio column lists other rings)" : "") + ".\n";
  return o;
}

} // namespace walters::cli
