// Table 5.1, columns S, AR and C_La: recomputed from the printed chords and spans.
//
// Inputs: validation/cases/planform.toml (chords, spans, and this project's reading
// of how each surface is mounted). Printed values: validation/ledger/table_5_1.tsv.
// Every mismatch is tried against candidate explanations; see docs/errata.md.

#include "audit.hpp"
#include "magneplane_surfaces.hpp"

#include "walters/aero/lift_curve_slope.hpp"
#include "walters/aero/planform.hpp"

#include <cmath>
#include <map>
#include <numbers>
#include <string>

namespace {
using walters::aero::Mounting;
using Surface = walters::audit::MagneplaneSurface;

Surface evaluate(double c_r, double c_t, double span, Mounting m) {
  return walters::audit::evaluate_surface(0, "", c_r, c_t, span, m);
}
} // namespace

int main(int argc, char** argv) {
  walters::audit::Session audit("table_5_1", argc, argv);

  const std::string f_area = "walters::aero::trapezoid_area";
  const std::string f_ar = "walters::aero::aspect_ratio";
  const std::string f_cla = "walters::aero::lift_curve_slope";

  std::map<std::string, Surface> surfaces;
  for (const auto& s : walters::audit::magneplane_surfaces()) surfaces[s.wing] = s;

  for (const auto& [wing, s] : surfaces) {
    const std::string k = "T5.1/" + wing + "/";
    const bool half = s.mounting == Mounting::half_wing;
    audit.compare(k + "S", s.area, f_area,
                  "S = (c_r + c_t) s / 2 from the printed chords and span (S = cs for a rectangle)");
    audit.compare(k + "AR", s.aspect_ratio, f_ar,
                  half ? "half wing reflected about its root: AR = 2 s^2 / S (= 2s/c for a rectangle)"
                       : "full wing, printed span is the whole span b: AR = b^2 / S");
    audit.compare(k + "CLa", s.lift_slope, f_cla,
                  "Eq. (3.1) with m0 = 2 pi at the AR computed from the geometry");
  }

  // FVS area: 0.5 (10.2 + 8.5) 9.5 = 88.825 ft^2, printed 88.9.
  {
    const auto& s = surfaces.at("FVS");
    const std::string key = "T5.1/FVS/S";
    const double rounded_ar = walters::audit::printed_value(*audit.row("T5.1/FVS/AR").printed);
    audit.explain(key, "E-T5.1-FVS-AREA", "S = 2 s^2 / AR with the printed, rounded AR = 2.03",
                  2.0 * s.span * s.span / rounded_ar);
    audit.tried(key, "c_r one printed unit larger (10.3 ft)", evaluate(10.3, s.c_t, s.span, s.mounting).area);
    audit.tried(key, "c_t one printed unit larger (8.6 ft)", evaluate(s.c_r, 8.6, s.span, s.mounting).area);
    audit.tried(key, "span one printed unit larger (9.6 ft)", evaluate(s.c_r, s.c_t, 9.6, s.mounting).area);
  }

  // C_La of the box wing: the printed values of the sides (1.48) and of the AHS (2.65) are
  // what Eq. (3.1) gives at each other's aspect ratios.
  {
    const auto& side = surfaces.at("APVS");
    const auto& ahs = surfaces.at("AHS");
    for (const std::string wing : {"APVS", "ASVS"})
      audit.explain("T5.1/" + wing + "/CLa", "E-T5.1-CLA-SWAP",
                    "C_La of the AHS row, Eq. (3.1) at AR = 1", ahs.lift_slope);
    audit.explain("T5.1/AHS/CLa", "E-T5.1-CLA-SWAP",
                  "C_La of the APVS/ASVS rows, Eq. (3.1) at AR = 2.05", side.lift_slope);
    audit.tried("T5.1/AHS/CLa", "AHS read as a half wing (AR = 2)",
                walters::aero::lift_curve_slope(2.0));
  }

  // FVS C_La: 2.632 from the geometry, printed 2.64. Nothing consistent with the rest of the
  // row reproduces it; the candidates are recorded.
  {
    const auto& s = surfaces.at("FVS");
    const std::string key = "T5.1/FVS/CLa";
    const double printed_ar = walters::audit::printed_value(*audit.row("T5.1/FVS/AR").printed);
    audit.tried(key, "Eq. (3.1) at the printed, rounded AR = 2.03", walters::aero::lift_curve_slope(printed_ar));
    audit.tried(key, "AR = 2 s^2 / S with the printed S = 88.9",
                walters::aero::lift_curve_slope(
                    2.0 * s.span * s.span /
                    walters::audit::printed_value(*audit.row("T5.1/FVS/S").printed)));
    audit.tried(key, "AR of the APVS row (2.05)", surfaces.at("APVS").lift_slope);
    audit.tried(key, "full-wing reading AR = s^2 / S", walters::aero::lift_curve_slope(s.aspect_ratio / 2.0));
    const std::string area_conflict =
        "contradicts the same row: the shorter chord gives S = 88.35 ft^2, not the printed 88.9, and the "
        "printed chords are used unchanged by Table 5.2 and Section 5.1.2";
    audit.tried(key, "c_r one printed unit smaller (10.1 ft); contradicts the printed S",
                evaluate(10.1, s.c_t, s.span, s.mounting).lift_slope, area_conflict);
    audit.tried(key, "c_t one printed unit smaller (8.4 ft); contradicts the printed S",
                evaluate(s.c_r, 8.4, s.span, s.mounting).lift_slope, area_conflict);
    audit.tried(key, "span one printed unit larger (9.6 ft)", evaluate(s.c_r, s.c_t, 9.6, s.mounting).lift_slope);
    // Systematic search: C_La = Eq. (3.1)(AR), AR = 2 s^2 / S, S = (c_r + c_t) s / 2; S and AR
    // are derived (a reading of them is used as given), m0 = 2 pi is not printed.
    const std::vector<double> base{s.c_r, s.c_t, s.span, s.area, s.aspect_ratio, walters::aero::thin_airfoil_slope};
    audit.search(key,
                 {{"c_r", s.c_r, 1}, {"c_t", s.c_t, 1}, {"s", s.span, 1}, {"S", s.area, 1},
                  {"AR", s.aspect_ratio, 2}, {"m0", walters::aero::thin_airfoil_slope, std::nullopt}},
                 [base, m = s.mounting](const std::vector<double>& x) {
                   auto pick = [&](std::size_t i, double computed) { return x[i] != base[i] ? x[i] : computed; };
                   const double S = pick(3, walters::aero::trapezoid_area(x[0], x[1], x[2]));
                   const double ar = pick(4, walters::aero::aspect_ratio(x[2], S, m));
                   return walters::aero::lift_curve_slope(ar, x[5]);
                 });
    // Reading search over the intermediates of Eq. (3.1) as printed,
    // m0 AR / (AR sqrt(1 + (m0/(pi AR))^2) + m0/pi), with the FVS area and aspect ratio rows.
    const double mount = s.aspect_ratio * s.area / (s.span * s.span); // 2 for a half wing
    const auto pS = audit.row("T5.1/FVS/S").printed, pAR = audit.row("T5.1/FVS/AR").printed;
    const walters::audit::TracedComputation computation = [&s, mount, pS, pAR](walters::audit::Trace& t) {
      using walters::audit::Q;
      const Q cr = t.input("c_r", s.c_r), ct = t.input("c_t", s.c_t), b = t.input("s", s.span),
              m0 = t.input("m0", walters::aero::thin_airfoil_slope);
      const Q S = t.node("S", 0.5 * (cr + ct) * b, {cr, ct, b}, pS);
      const Q AR = t.node("AR", mount * b * b / S, {b, S}, pAR);
      const Q k = t.node("m0/pi", m0 / std::numbers::pi, {m0});
      const Q r = t.node("m0/(pi AR)", k / AR, {k, AR});
      const Q root = t.node("sqrt(1 + (m0/(pi AR))^2)", std::sqrt(1.0 + r * r), {r});
      const Q den = t.node("AR sqrt(...) + m0/pi", AR * root + k, {AR, root, k});
      return std::vector<Q>{S, AR, t.node("C_La", m0 * AR / den, {m0, AR, den})};
    };
    audit.trace_search({"T5.1/FVS/S", "T5.1/FVS/AR", key}, computation);
    audit.recall({"T5.1/FVS/S", "T5.1/FVS/AR", key}, computation, 10, 51);
  }

  // Supplementary figure: Eq. (3.1) over AR with its two limits and the six surfaces.
  std::vector<std::vector<double>> rows;
  const double nan = std::nan("");
  for (int i = 1; i <= 120; ++i) {
    const double ar = 0.05 * i;
    rows.push_back({ar, walters::aero::lift_curve_slope(ar), std::numbers::pi * ar / 2.0,
                    walters::aero::thin_airfoil_slope, nan, nan, nan});
  }
  for (const auto& [wing, s] : surfaces) {
    const double printed = walters::audit::printed_value(*audit.row("T5.1/" + wing + "/CLa").printed);
    rows.push_back({nan, nan, nan, nan, s.aspect_ratio, s.lift_slope, printed});
  }
  audit.figure("eq3-1_lift_curve_slope",
               "Supplementary to Eq. (3.1): lift-curve slope against aspect ratio, Table 5.1 surfaces marked",
               {"AR", "Eq. (3.1) with m0 = 2pi", "slender wing pi AR/2", "2D slope 2pi", "surface AR",
                "Table 5.1 computed", "Table 5.1 printed"},
               rows,
               "set xlabel 'aspect ratio AR'\nset ylabel 'C_{L{/Symbol a}} (1/rad)'\n"
               "set yrange [0:7]\nset key right bottom\n"
               "plot data u 1:2 w l lw 2, '' u 1:3 w l dt 2, '' u 1:4 w l dt 3, "
               "'' u 5:6 w p pt 7 ps 1.2 t 'Table 5.1, computed', '' u 5:7 w p pt 6 ps 1.8 t 'Table 5.1, printed'");

  return audit.finish();
}
