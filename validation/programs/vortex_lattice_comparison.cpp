// Beyond the thesis: the lifting-surface check its "Further Work" asks for. For each Table 5.1
// surface, the lift-curve slope and the centres of pressure from the vortex-lattice model
// (walters::aero::vortex_lattice) next to Eq. (3.1) and the four-station lifting line of
// Section 3.2.1, with a panel-convergence study and a validation sweep over aspect ratio.
//
// Planform choice (the thesis's figures are missing): unswept quarter-chord line, the straight
// lifting line of the thesis's own analysis; the sensitivity to an unswept leading edge instead is
// reported in the notes. Half wings are reflected about their root; the AHS is a full wing.
// Inputs: validation/cases/planform.toml.

#include "audit.hpp"
#include "planform_case.hpp"
#include "tsv.hpp"

#include "walters/aero/lift_curve_slope.hpp"
#include "walters/aero/monoplane.hpp"
#include "walters/aero/planform.hpp"
#include "walters/aero/rectangular_lifting_line.hpp"
#include "walters/aero/vortex_lattice.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

namespace aero = walters::aero;

namespace {

std::string fixed(double v, int digits = 3) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

struct Converged {
  double cla, ycp, xcp;    // Richardson-extrapolated (first order in 1/n) from n and 2n
  double cla_fine;         // finest lattice
  std::vector<aero::VortexLatticeResult> levels;
};

const std::vector<int> lattice_levels{4, 6, 8, 12, 16, 24};

Converged converge(const aero::TrapezoidalPlanform& p) {
  Converged c;
  for (int n : lattice_levels) c.levels.push_back(aero::vortex_lattice(p, n, n));
  const auto& fine = c.levels.back();          // 24 x 24
  const auto& half = c.levels[c.levels.size() - 3]; // 12 x 12
  c.cla = 2.0 * fine.lift_slope - half.lift_slope;
  c.ycp = 2.0 * fine.spanwise_centre - half.spanwise_centre;
  c.xcp = 2.0 * fine.chordwise_centre - half.chordwise_centre;
  c.cla_fine = fine.lift_slope;
  return c;
}

struct Surface {
  std::string wing, type;
  bool half;
  double cr, ct, span, ar, lambda;
  double cla_31, cla_ll4, cla_ll32, y_table_method, y_centroid4, printed_y;
  Converged vlm;
  double cla_le_unswept, ycp_le_unswept;
};

} // namespace

int main(int argc, char** argv) {
  walters::audit::Session audit("vortex_lattice_comparison", argc, argv);
  const walters::cli::PlanformTable geometry(WALTERS_CASES_DIR "/planform.toml");
  // The printed y0/s of Table 5.1 are read only to place them next to the computed values.
  const walters::data::Table printed_y(WALTERS_LEDGER_DIR "/table_5_1_lift_location.tsv");
  const auto printed_of = [&](const std::string& wing) {
    for (std::size_t i = 0; i < printed_y.size(); ++i)
      if (printed_y.text(i, "key") == "T5.1/" + wing + "/y0s") return walters::audit::printed_value(printed_y.text(i, "printed"));
    return std::nan("");
  };

  std::vector<Surface> surfaces;
  for (std::size_t i = 0; i < geometry.size(); ++i) {
    Surface s;
    s.wing = geometry.text(i, "wing");
    s.type = geometry.text(i, "type");
    s.half = geometry.text(i, "mounting") == "half";
    s.cr = geometry.number(i, "root_chord_ft");
    s.ct = geometry.number(i, "tip_chord_ft");
    s.span = geometry.number(i, "span_ft");
    s.ar = aero::aspect_ratio(s.span, aero::trapezoid_area(s.cr, s.ct, s.span),
                              s.half ? aero::Mounting::half_wing : aero::Mounting::full_wing);
    s.lambda = s.ct / s.cr;
    s.cla_31 = aero::lift_curve_slope(s.ar);
    const auto ll4 = aero::trapezoidal_wing_coefficients(s.ar, s.lambda, 1.0, 4);
    const auto ll32 = aero::trapezoidal_wing_coefficients(s.ar, s.lambda, 1.0, 32);
    s.cla_ll4 = aero::trapezoidal_wing_lift_coefficient(s.ar, ll4);
    s.cla_ll32 = aero::trapezoidal_wing_lift_coefficient(s.ar, ll32);
    s.y_centroid4 = aero::spanwise_lift_location(ll4);
    s.y_table_method = s.type == "Rect" ? s.y_centroid4 : aero::trapezoidal_wing_lift_location_as_printed(s.lambda, ll4);
    s.printed_y = printed_of(s.wing);
    const double semi = s.half ? s.span : s.span / 2.0; // the AHS printed span is the whole span
    // Identical geometries (FPHS/FSHS, APVS/ASVS) reuse the solution.
    const auto same = std::find_if(surfaces.begin(), surfaces.end(), [&](const Surface& o) {
      return o.cr == s.cr && o.ct == s.ct && o.span == s.span && o.half == s.half;
    });
    if (same != surfaces.end()) {
      s.vlm = same->vlm;
      s.cla_le_unswept = same->cla_le_unswept;
      s.ycp_le_unswept = same->ycp_le_unswept;
    } else {
      s.vlm = converge(aero::unswept_quarter_chord_planform(s.cr, s.ct, semi));
      if (s.ct == s.cr) { // a rectangle: the same planform
        s.cla_le_unswept = s.vlm.cla;
        s.ycp_le_unswept = s.vlm.ycp;
      } else {
        const auto le = converge(aero::TrapezoidalPlanform{s.cr, s.ct, semi, 0.0});
        s.cla_le_unswept = le.cla;
        s.ycp_le_unswept = le.ycp;
      }
    }
    surfaces.push_back(s);
  }

  // --- Claims.
  const std::string f_vlm = "walters::aero::vortex_lattice";
  {
    bool ok = true;
    double worst = 0.0;
    std::string detail;
    for (const auto& s : surfaces) {
      const double rel = (s.cla_31 - s.vlm.cla) / s.vlm.cla;
      worst = std::max(worst, std::abs(rel));
      ok = ok && std::abs(rel) <= 0.05;
      detail += s.wing + " " + fixed(s.cla_31) + " vs " + fixed(s.vlm.cla) + " (" + fixed(100 * rel, 1) + " %); ";
    }
    audit.claim("S3.2.1/eq3.1-adequate", ok, worst, f_vlm,
                "largest |Eq. (3.1) - VLM| / VLM = " + fixed(100 * worst, 1) + " % (criterion 5 %): " + detail +
                    "VLM extrapolated from 12x12 and 24x24 panels, unswept quarter-chord line; with an unswept leading edge "
                    "instead the trapezoids' VLM slopes change by " + [&] {
                      double m = 0.0;
                      for (const auto& s : surfaces) m = std::max(m, std::abs(s.cla_le_unswept - s.vlm.cla) / s.vlm.cla);
                      return fixed(100 * m, 2);
                    }() + " % at most (planform unstated; see derivations/vortex_lattice.md)");
  }
  {
    bool ok = true;
    double worst = 0.0;
    std::string detail;
    for (const auto& s : surfaces) {
      if (s.type != "Rect") continue;
      const double rel = (s.cla_ll4 - s.vlm.cla) / s.vlm.cla;
      worst = std::max(worst, std::abs(rel));
      ok = ok && std::abs(rel) <= 0.05;
      detail += s.wing + " AR " + fixed(s.ar, 2) + ": lifting line " + fixed(s.cla_ll4) + " vs VLM " + fixed(s.vlm.cla) +
                " (+" + fixed(100 * rel, 1) + " %); ";
    }
    audit.claim("S3.2.1/lifting-line-CL", ok, worst, "walters::aero::rectangular_wing_lift_coefficient",
                "four-station C_La = pi^2 A_1 / 2 per radian against the lifting surface (criterion 5 %): " + detail +
                    "the thesis itself uses Eq. (3.1), not lifting line, for the lift magnitude");
  }
  {
    bool ok = true;
    double worst = 0.0;
    std::string detail;
    for (const auto& s : surfaces) {
      worst = std::max(worst, std::abs(s.vlm.xcp - 0.25));
      ok = ok && std::abs(s.vlm.xcp - 0.25) <= 0.02;
      detail += s.wing + " " + fixed(s.vlm.xcp) + "; ";
    }
    audit.claim("S3.2.1/x0-quarter-chord", ok, worst, f_vlm,
                "chordwise centre of pressure / local chord from the VLM (criterion |x/c - 0.25| <= 0.02): " + detail +
                    "low-aspect-ratio plates carry their lift further forward than c/4");
  }
  {
    bool ok = true, ok_table = true;
    double worst = 0.0, worst_table = 0.0;
    std::string detail, detail_table;
    for (const auto& s : surfaces) {
      if (!s.half) continue;
      worst = std::max(worst, std::abs(s.y_centroid4 - s.vlm.ycp));
      ok = ok && std::abs(s.y_centroid4 - s.vlm.ycp) <= 0.01;
      detail += s.wing + " " + fixed(s.y_centroid4) + " vs " + fixed(s.vlm.ycp) + "; ";
      worst_table = std::max(worst_table, std::abs(s.printed_y - s.vlm.ycp));
      ok_table = ok_table && std::abs(s.printed_y - s.vlm.ycp) <= 0.01;
      detail_table += s.wing + " printed " + fixed(s.printed_y) + " vs " + fixed(s.vlm.ycp) + "; ";
    }
    audit.claim("S3.2.1/y0-lifting-line", ok, worst, "walters::aero::spanwise_lift_location",
                "centroid of the four-station lifting-line loading against the VLM spanwise centre of pressure "
                "(criterion 0.01 s), largest difference " + fixed(worst, 4) + ": " + detail);
    audit.claim("T5.1/y0s-vs-lifting-surface", ok_table, worst_table, f_vlm,
                "printed Table 5.1 y0/s against the VLM spanwise centre of pressure (criterion 0.01 s), largest difference " +
                    fixed(worst_table, 4) + ": " + detail_table +
                    "the trapezoid values carry the errors of E-WINGS-315-CHORD and E-WINGS-I5-SIGN");
  }

  // --- Comparison table (CSV + figure) and a Markdown copy.
  {
    std::vector<std::vector<double>> rows;
    std::ofstream md(audit.out() / "figures" / "vlm_table_5_1_comparison.md");
    md << "| n | wing | AR | lambda | C_La Eq. (3.1) | C_La lifting line, 4 st. | C_La lifting line, 32 st. | C_La VLM | "
          "y0/s printed | y0/s thesis method | y0/s lifting-line centroid | y_cp/s VLM | x_cp/c VLM | C_La VLM, LE unswept |\n"
          "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (std::size_t i = 0; i < surfaces.size(); ++i) {
      const auto& s = surfaces[i];
      const double yvlm = s.half ? s.vlm.ycp : 0.0; // full wing: resultant on the centre line
      rows.push_back({static_cast<double>(i + 1), s.ar, s.lambda, s.cla_31, s.cla_ll4, s.cla_ll32, s.vlm.cla,
                      s.printed_y, s.half ? s.y_table_method : 0.0, s.half ? s.y_centroid4 : 0.0, yvlm, s.vlm.xcp,
                      s.cla_le_unswept, s.half ? s.vlm.ycp : s.vlm.ycp});
      md << "| " << i + 1 << " | " << s.wing << " | " << fixed(s.ar) << " | " << fixed(s.lambda) << " | " << fixed(s.cla_31)
         << " | " << fixed(s.cla_ll4) << " | " << fixed(s.cla_ll32) << " | " << fixed(s.vlm.cla) << " | " << fixed(s.printed_y)
         << " | " << fixed(s.half ? s.y_table_method : 0.0, 4) << " | " << fixed(s.half ? s.y_centroid4 : 0.0, 4) << " | "
         << fixed(yvlm, 4) << (s.half ? "" : " (half: " + fixed(s.vlm.ycp, 4) + ")") << " | " << fixed(s.vlm.xcp) << " | "
         << fixed(s.cla_le_unswept) << " |\n";
    }
    audit.figure("vlm_table_5_1_comparison",
                 "Beyond the thesis: lift-curve slope and spanwise lift location of the Table 5.1 surfaces from Eq. (3.1), "
                 "the four-station lifting line and the vortex-lattice lifting surface (1 FVS, 2 FPHS, 3 FSHS, 4 APVS, 5 ASVS, 6 AHS)",
                 {"surface", "AR", "lambda", "CLa Eq. (3.1)", "CLa lifting line 4", "CLa lifting line 32", "CLa VLM",
                  "y0/s printed", "y0/s thesis method", "y0/s lifting-line centroid", "ycp/s VLM", "xcp/c VLM",
                  "CLa VLM LE unswept", "ycp/s VLM half"},
                 rows,
                 "unset title\nset multiplot layout 1,2 title 'Table 5.1 surfaces: Eq. (3.1), lifting line, vortex lattice'\nset xlabel 'surface (1 FVS, 2 FPHS, 3 FSHS, 4 APVS, 5 ASVS, 6 AHS)'\n"
                 "set xrange [0.5:6.5]\nset xtics 1\nset key bottom left\nset ylabel 'C_{L{/Symbol a}} (1/rad)'\n"
                 "plot data u 1:4 w p pt 7 t 'Eq. (3.1)', '' u 1:5 w p pt 5 t 'lifting line, 4 stations', "
                 "'' u 1:7 w p pt 9 ps 1.5 t 'VLM'\n"
                 "set ylabel 'y_0/s'\nset yrange [0.41:0.46]\nset key top left\n"
                 "plot data u 1:8 w p pt 6 ps 1.5 t 'Table 5.1 printed', '' u 1:9 w p pt 7 t 'thesis method', "
                 "'' u 1:10 w p pt 5 t 'lifting-line centroid', '' u 1:14 w p pt 9 ps 1.5 t 'VLM (half span)'\n"
                 "unset multiplot");
  }

  // --- Panel convergence.
  {
    std::vector<std::vector<double>> rows;
    const std::vector<std::size_t> unique{0, 1, 3, 5}; // FVS, FPHS, APVS, AHS
    for (std::size_t l = 0; l < lattice_levels.size(); ++l) {
      std::vector<double> row{1.0 / lattice_levels[l]};
      for (std::size_t u : unique) row.push_back(surfaces[u].vlm.levels[l].lift_slope);
      for (std::size_t u : unique) row.push_back(surfaces[u].vlm.levels[l].spanwise_centre);
      rows.push_back(row);
    }
    std::vector<double> extrap{0.0}; // 1/n = 0: the extrapolated value
    for (std::size_t u : unique) extrap.push_back(surfaces[u].vlm.cla);
    for (std::size_t u : unique) extrap.push_back(surfaces[u].vlm.ycp);
    rows.push_back(extrap);
    audit.figure("vlm_panel_convergence",
                 "Beyond the thesis: vortex-lattice C_La and spanwise centre of pressure against the panel count n "
                 "(n chordwise x n spanwise on the half) against 1/n; the row 1/n = 0 is the Richardson extrapolation from n = 12, 24",
                 {"1/n", "FVS CLa", "FPHS CLa", "APVS CLa", "AHS CLa", "FVS ycp/s", "FPHS ycp/s", "APVS ycp/s", "AHS ycp/s"},
                 rows,
                 "unset title\nset multiplot layout 1,2 title 'Vortex-lattice panel convergence (n x n panels on the half)'\n"
                 "set xlabel '1/n (0 = extrapolated)'\nset xrange [-0.01:0.26]\n"
                 "set ylabel 'C_{L{/Symbol a}} (1/rad)'\nset key top right\n"
                 "plot for [i=2:5] data u 1:i w lp t columnheader(i)\n"
                 "set ylabel 'y_{cp}/s'\n"
                 "plot for [i=6:9] data u 1:i w lp t columnheader(i)\nunset multiplot");
  }

  // --- Validation sweep: rectangle and delta against the limits and Eq. (3.1).
  {
    std::vector<std::vector<double>> rows;
    const double pi = std::numbers::pi;
    for (double ar : {0.125, 0.25, 0.5, 1.0, 2.0, 4.0, 8.0, 16.0, 32.0}) {
      const auto rect_c = aero::vortex_lattice(aero::unswept_quarter_chord_planform(1, 1, ar / 2), 6, 12);
      const auto rect_f = aero::vortex_lattice(aero::unswept_quarter_chord_planform(1, 1, ar / 2), 12, 24);
      const double rect = 2 * rect_f.lift_slope - rect_c.lift_slope;
      double delta = std::nan("");
      if (ar <= 2.0) {
        const aero::TrapezoidalPlanform d{1.0, 0.0, ar / 4.0, 1.0};
        const auto dc = aero::vortex_lattice(d, 8, 8), df = aero::vortex_lattice(d, 16, 16);
        delta = 2 * df.lift_slope - dc.lift_slope;
      }
      const double ll = aero::rectangular_wing_lift_coefficient(aero::rectangular_wing_coefficients(ar, 1.0, 32));
      rows.push_back({ar, rect, delta, aero::lift_curve_slope(ar), ll, pi * ar / 2, 2 * pi});
    }
    audit.figure("vlm_validation",
                 "Beyond the thesis: vortex-lattice lift-curve slope of flat rectangular and delta wings against aspect ratio, "
                 "with the slender-wing limit πAR/2 (Jones 1946), lifting line (32 stations) and Eq. (3.1)",
                 {"AR", "VLM rectangle", "VLM delta", "Eq. (3.1)", "lifting line rectangle", "slender wing pi AR/2", "2pi"},
                 rows,
                 "set title 'Flat-plate lift-curve slope: vortex lattice, limits and Eq. (3.1)' noenhanced\nset logscale x 2\nset xlabel 'aspect ratio AR'\nset ylabel 'C_{L{/Symbol a}} (1/rad)'\nset yrange [0:7]\n"
                 "set key top left\nplot data u 1:2 w lp pt 7 t 'VLM rectangle', '' u 1:3 w lp pt 9 t 'VLM delta', "
                 "'' u 1:4 w l lw 2 t 'Eq. (3.1)', '' u 1:5 w l dt 2 t 'lifting line (rectangle)', "
                 "'' u 1:6 w l dt 3 t 'πAR/2', '' u 1:7 w l dt 4 t '2π'");
  }
  return audit.finish();
}
