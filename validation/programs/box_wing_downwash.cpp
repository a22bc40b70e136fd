// Section 5.1.2, Eqs. (5.2)-(5.9): induced angles of attack and downwash moments of the FVS
// vortex on the aft box wing (AHS, ASVS, APVS), Figures 5-6 to 5-9, and the conclusion that the
// moments are small enough to ignore, measured.
//
// Inputs: validation/data/section_5_1_2_inputs.tsv, validation/cases/planform.toml. Printed values:
// validation/ledger/box_wing_downwash.tsv. Findings: docs/errata.md (E-VORTEX-*).

#include "audit.hpp"
#include "planform_case.hpp"
#include "tsv.hpp"

#include "walters/aero/lift_curve_slope.hpp"
#include "walters/aero/planform.hpp"
#include "walters/vortex/box_wing_downwash.hpp"
#include "walters/vortex/half_wing_body.hpp"
#include "walters/vortex/vortex1.hpp"

#include <boost/math/quadrature/gauss_kronrod.hpp>

#include <cmath>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

namespace vx = walters::vortex;
using vx::BoxPanel;
using walters::audit::printed_value;

namespace {

struct Surface {
  double c_r, c_t, span, area, cla;
};

std::string num(double v, int digits = 5) { return walters::audit::format_number(v, digits); }

} // namespace

int main(int argc, char** argv) {
  walters::audit::Session audit("box_wing_downwash", argc, argv);
  std::map<std::string, double> in;
  {
    const walters::data::Table t(WALTERS_VALIDATION_DATA_DIR "/section_5_1_2_inputs.tsv");
    for (std::size_t i = 0; i < t.size(); ++i) in[t.text(i, "name")] = t.number(i, "value");
  }
  std::map<std::string, Surface> surf;
  {
    const walters::cli::PlanformTable t(WALTERS_CASES_DIR "/planform.toml");
    for (std::size_t i = 0; i < t.size(); ++i) {
      const auto m = t.text(i, "mounting") == "half" ? walters::aero::Mounting::half_wing
                                                     : walters::aero::Mounting::full_wing;
      Surface s{t.number(i, "root_chord_ft"), t.number(i, "tip_chord_ft"), t.number(i, "span_ft"), 0, 0};
      s.area = walters::aero::trapezoid_area(s.c_r, s.c_t, s.span);
      s.cla = walters::aero::lift_curve_slope(walters::aero::aspect_ratio(s.span, s.area, m));
      surf[t.text(i, "wing")] = s;
    }
  }
  const double pi = std::numbers::pi;
  const double V = in["speed"], V1 = in["speed_section_5_1_1"], rho = in["density"];
  const double alpha = in["alpha_deg"] * pi / 180.0;
  const Surface& fvs = surf.at("FVS");
  const Surface& side = surf.at("ASVS");
  const Surface& ahs = surf.at("AHS");
  const double gamma = vx::fvs_vortex_strength(V, fvs.c_r, fvs.c_t, in["fvs_lift_slope"], alpha);
  const vx::BoxWingGeometry box{in["l_y"], in["l_z"], ahs.c_r, side.c_r, side.c_t};

  // Station: the stated inputs y0, z0 of Section 5.1.2 (primary); recomputed ones as a variant.
  const vx::VortexAtBoxWing stated{gamma, V, in["vortex1_a0"], in["station_y0"], in["station_z0"], in["x_box_wing"]};
  const vx::Vortex1Result run = vx::run_vortex1({in["body_radius"], in["vortex1_gamma"], V, in["vortex1_a0"],
                                                 in["theta0"], in["x_start"], in["x_box_wing"],
                                                 static_cast<int>(in["steps"])});
  const vx::VortexAtBoxWing as_run =
      vx::vortex_at_box_wing(gamma, V, in["vortex1_a0"], run.printed.back().theta, in["x_box_wing"]);
  const double nu = vx::nondimensional_strength(gamma, in["body_radius"], V);
  const double theta_102 = vx::half_wing_theta_closed_form(nu, in["vortex1_a0"] / in["body_radius"], 0, 0,
                                                           in["x_box_wing"] / in["body_radius"]);
  const vx::VortexAtBoxWing at_102 = vx::vortex_at_box_wing(gamma, V, in["vortex1_a0"], theta_102, in["x_box_wing"]);
  const vx::BoxWingDownwash dw(box, stated);
  const vx::BoxWingDownwash dw_run(box, as_run);
  const vx::BoxWingDownwash dw_102(box, at_102);

  // ---- psi bounds -------------------------------------------------------------------------------
  const double deg = 180.0 / pi;
  const std::string fpsi = "walters::vortex::BoxWingDownwash::psi_bounds";
  const std::string spsi = "with the stated l_y = 4.25, l_z = 10, a0 = 7.46, y0 = 1.1365, z0 = .0875 ft";
  auto psi = [&](const std::string& key, BoxPanel p, int end, const std::string& what) {
    audit.compare(key, dw.psi_bounds(p)[end] * deg, fpsi, what + ", " + spsi);
    audit.tried(key, "recomputed station (Vortex1 theta, y0 = " + num(as_run.y0) + ", z0 = " + num(as_run.z0) + ")",
                dw_run.psi_bounds(p)[end] * deg);
  };
  psi("S5.1.2/psi/AHS/y=ly", BoxPanel::ahs, 0, "tan psi = h/(y - y0) at y = l_y");
  psi("S5.1.2/psi/AHS/y=-ly", BoxPanel::ahs, 1, "tan psi = h/(y - y0) at y = -l_y");
  psi("S5.1.2/psi/ASVS/z=lz", BoxPanel::asvs, 0, "tan psi = (z - a0 + z0)/(l_y - y0) at z = l_z");
  psi("S5.1.2/psi/ASVS/z=0", BoxPanel::asvs, 1, "tan psi = (z - a0 + z0)/(l_y - y0) at z = 0");
  psi("S5.1.2/psi/APVS/z=lz", BoxPanel::apvs, 0, "tan(pi - psi) = (z - a0 + z0)/(l_y + y0) at z = l_z");
  psi("S5.1.2/psi/APVS/z=0", BoxPanel::apvs, 1, "tan(pi - psi) = (z - a0 + z0)/(l_y + y0) at z = 0");

  // ---- moment integrals (5.8), (5.9) and the APVS one ------------------------------------------
  const std::string fint = "walters::vortex::BoxWingDownwash::moment_integral";
  auto variant_box = [&](vx::VortexAtBoxWing v, vx::BoxWingGeometry g) { return vx::BoxWingDownwash(g, v); };
  vx::BoxWingGeometry flipped = box;
  std::swap(flipped.side_root_chord, flipped.side_tip_chord);
  vx::VortexAtBoxWing far = stated, z0neg = stated, y0neg = stated;
  far.x0 = 1e9;
  z0neg.z0 = -stated.z0;
  y0neg.y0 = -stated.y0;
  struct IntegralRow {
    std::string key;
    BoxPanel panel;
    std::string what;
  };
  const std::vector<IntegralRow> integral_rows{
      {"S5.1.2/Eq5.8/integral", BoxPanel::ahs, "AHS: integral of y eps(y) over [-l_y, l_y]"},
      {"S5.1.2/Eq5.9/integral", BoxPanel::asvs, "ASVS: integral of z c(z) eps(z) over [0, l_z]"},
      {"S5.1.2/APVS/integral", BoxPanel::apvs, "APVS: integral of z c(z) eps(z) over [0, l_z]"}};
  std::map<BoxPanel, double> integral;
  for (const auto& r : integral_rows) {
    integral[r.panel] = dw.moment_integral(r.panel);
    audit.compare(r.key, integral[r.panel], fint,
                  r.what + " (Gauss-Kronrod 61, Gamma0 = " + num(gamma, 6) + " ft^2/s from Eq. (5.1), V = 492 ft/s, " +
                      spsi + ", x0 = 102 ft)");
    audit.tried(r.key, "recomputed station (Vortex1 theta)", dw_run.moment_integral(r.panel));
    audit.tried(r.key, "station at theta(102 ft)", dw_102.moment_integral(r.panel));
    audit.tried(r.key, "infinite vortex (x0 -> infinity)", variant_box(far, box).moment_integral(r.panel));
    audit.tried(r.key, "z0 with the opposite sign (vortex 0.0875 ft higher)", variant_box(z0neg, box).moment_integral(r.panel));
    audit.tried(r.key, "y0 with the opposite sign (vortex on the port side)", variant_box(y0neg, box).moment_integral(r.panel));
    if (r.panel != BoxPanel::ahs) {
      audit.tried(r.key, "side chord law reversed (root chord at the AHS)",
                  variant_box(stated, flipped).moment_integral(r.panel));
      audit.tried(r.key, "constant chord c_r", [&] {
        vx::BoxWingGeometry g = box;
        g.side_tip_chord = g.side_root_chord;
        return variant_box(stated, g).moment_integral(r.panel);
      }());
    }
    if (r.panel == BoxPanel::ahs)
      audit.tried(r.key, "integrand (y - y0) eps(y)", boost::math::quadrature::gauss_kronrod<double, 61>::integrate(
          [&](double y) { return (y - stated.y0) * dw.epsilon(BoxPanel::ahs, y); }, -box.l_y, box.l_y));
  }
  {
    // APVS with Eq. (5.4) as printed (cos^2 psi), integrated over psi: z = zv - e tan psi.
    const double e = box.l_y + stated.y0;
    const auto b = dw.psi_bounds(BoxPanel::apvs);
    const double val = boost::math::quadrature::gauss_kronrod<double, 61>::integrate(
        [&](double p) {
          const double z = dw.coordinate_at_psi(BoxPanel::apvs, p);
          const double dz = -e / (std::cos(p) * std::cos(p));
          return z * dw.chord(BoxPanel::apvs, z) * dw.induced_velocity_psi(BoxPanel::apvs, p, true) / V * dz;
        },
        b[1], b[0]);
    audit.tried("S5.1.2/APVS/integral", "Eq. (5.4) as printed (cos^2), integrated over psi", -val);
    // Eq. (5.4) as printed against the same velocity with d = (l_y + y0)/cos(psi), the form (5.3)
    // has for the ASVS, over the APVS's psi range.
    double worst = 0.0;
    for (int i = 0; i <= 20; ++i) {
      const double p = b[1] + (b[0] - b[1]) * i / 20.0;
      const double as_printed = dw.induced_velocity_psi(BoxPanel::apvs, p, true);
      const double derived = dw.induced_velocity_psi(BoxPanel::apvs, p, false);
      worst = std::max(worst, std::abs(as_printed / derived - 1.0));
    }
    audit.claim("S5.1.2/Eq5.4/root", worst < 1e-12, worst, "walters::vortex::BoxWingDownwash::induced_velocity_psi",
                "largest relative difference of the printed (5.4) from the velocity with d = (l_y + y0)/cos(psi), "
                "over the APVS's psi range (21 points): " + walters::audit::format_number(worst, 3) +
                    "; the APVS integral changes by " + walters::audit::format_number(std::abs(std::abs(val) / std::abs(dw.moment_integral(BoxPanel::apvs)) - 1.0), 3));
  }

  // ---- systematic reading search of the integrals (issue 13) -------------------------------------
  // Inputs as stated in Section 5.1.2 and Table 5.1, with the precision at which they are printed.
  {
    using walters::audit::SearchInput;
    const std::vector<SearchInput> inputs{
        {"Gamma0", stated.circulation, 0},   {"V", stated.speed, 0},  {"a0", stated.a0, 2},
        {"y0", stated.y0, 4},          {"z0", stated.z0, 4},    {"x0", stated.x0, 0},
        {"l_y", box.l_y, 2},           {"l_z", box.l_z, 0},     {"side root chord", box.side_root_chord, 0},
        {"side tip chord", box.side_tip_chord, 1}};
    for (const auto& r : integral_rows)
      audit.search(r.key, inputs, [&, panel = r.panel](const std::vector<double>& x) {
        const vx::VortexAtBoxWing v{x[0], x[1], x[2], x[3], x[4], x[5]};
        const vx::BoxWingGeometry g{x[6], x[7], box.ahs_chord, x[8], x[9]};
        return vx::BoxWingDownwash(g, v).moment_integral(panel);
      });
  }

  // ---- moments ------------------------------------------------------------------------------------
  const double cla_ahs_printed = printed_value("2.65"), cla_side_printed = printed_value("1.48"); // Table 5.1 as printed
  struct MomentRow {
    std::string key, integral_key;
    BoxPanel panel;
    double chord, corrected, printed_slope, other_printed;
  };
  const std::vector<MomentRow> moment_rows{
      {"S5.1.2/Eq5.8/moment", "S5.1.2/Eq5.8/integral", BoxPanel::ahs, ahs.c_r, ahs.cla, cla_ahs_printed, cla_side_printed},
      {"S5.1.2/Eq5.9/moment", "S5.1.2/Eq5.9/integral", BoxPanel::asvs, 1.0, side.cla, cla_side_printed, cla_ahs_printed},
      {"S5.1.2/APVS/moment", "S5.1.2/APVS/integral", BoxPanel::apvs, 1.0, side.cla, cla_side_printed, cla_ahs_printed}};
  std::map<BoxPanel, double> moment;
  for (const auto& m : moment_rows) {
    moment[m.panel] = dw.moment(m.panel, rho, V1, m.corrected);
    const double pi_int = printed_value(*audit.row(m.integral_key).printed);
    const double pm = printed_value(*audit.row(m.key).printed);
    auto from_printed = [&](double speed, double cla) { return 0.5 * rho * speed * speed * m.chord * cla * pi_int; };
    const double qcla = pm / (m.chord * pi_int);
    audit.compare(m.key, moment[m.panel], "walters::vortex::BoxWingDownwash::moment",
                  "1/2 rho u0^2 " + std::string(m.panel == BoxPanel::ahs ? "c " : "") +
                      "C_La x (computed integral), rho = 0.0024, u0 = 492.2 ft/s (Section 5.1.1), corrected C_La = " +
                      num(m.corrected, 4) + " (E-T5.1-CLA-SWAP). The printed integral and moment imply "
                      "q C_La = " + num(qcla, 5) + " lbf/ft^2: C_La = " + num(qcla / (0.5 * rho * V * V), 4) +
                      " at 492 ft/s, " + num(qcla / (0.5 * rho * V1 * V1), 4) + " at 492.2 ft/s; or V = " +
                      num(std::sqrt(qcla / (0.5 * rho * m.printed_slope)), 5) + " ft/s with the printed slope " +
                      num(m.printed_slope, 3) + ", " + num(std::sqrt(qcla / (0.5 * rho * m.other_printed)), 5) +
                      " ft/s with " + num(m.other_printed, 3));
    audit.tried(m.key, "computed integral, 492.2 ft/s, printed Table 5.1 slope", dw.moment(m.panel, rho, V1, m.printed_slope));
    for (double speed : {V, V1}) {
      const std::string sp = speed == V ? "492 ft/s" : "492.2 ft/s";
      audit.tried(m.key, "printed integral, " + sp + ", corrected slope " + num(m.corrected, 4), from_printed(speed, m.corrected));
      audit.tried(m.key, "printed integral, " + sp + ", printed Table 5.1 slope " + num(m.printed_slope, 3),
                  from_printed(speed, m.printed_slope));
      audit.tried(m.key, "printed integral, " + sp + ", the other box-wing printed slope " + num(m.other_printed, 3),
                  from_printed(speed, m.other_printed));
      audit.tried(m.key, "printed integral, " + sp + ", the FVS slope 2.64", from_printed(speed, in["fvs_lift_slope"]),
                  "the same reading misses the ASVS moment (840.2 against 839), and every slope near 2.65 puts "
                  "the APVS moment within 1051-1056, so one hit at the print's precision is no evidence");
    }
    // Systematic search: M = 1/2 rho u0^2 c C_La I with the computed integral I (printed to the
    // precision of the integral row) and the corrected slope (Table 5.1 prints slopes to 0.01).
    const int idec = m.panel == BoxPanel::apvs ? 3 : 4;
    audit.search(m.key,
                 {{"rho", rho, 4}, {"u0", V1, 1}, {"chord", m.chord, 1}, {"C_La", m.corrected, 2},
                  {"integral", integral[m.panel], idec}},
                 [](const std::vector<double>& x) { return 0.5 * x[0] * x[1] * x[1] * x[2] * x[3] * x[4]; });
  }

  // ---- the conclusion, measured -------------------------------------------------------------------
  {
    const double q1 = 0.5 * rho * V1 * V1, l1 = in["moment_arm_l1"], a_n = in["control_angle"];
    const double threshold = 0.10;
    struct Claim {
      std::string name;
      BoxPanel panel;
      const Surface* s;
      std::string printed_moment_key;
      double table_5_2_printed_slope;
    };
    const std::vector<Claim> claims{{"AHS", BoxPanel::ahs, &ahs, "S5.1.2/Eq5.8/moment", cla_ahs_printed},
                                    {"ASVS", BoxPanel::asvs, &side, "S5.1.2/Eq5.9/moment", cla_side_printed},
                                    {"APVS", BoxPanel::apvs, &side, "S5.1.2/APVS/moment", cla_side_printed}};
    const double side_roll_arm = boost::math::quadrature::gauss_kronrod<double, 61>::integrate(
        [&](double z) { return z * dw.chord(BoxPanel::asvs, z); }, 0.0, box.l_z);
    const double net = q1 * (box.ahs_chord * ahs.cla * integral[BoxPanel::ahs] -
                              side.cla * (integral[BoxPanel::asvs] + integral[BoxPanel::apvs]));
    for (const auto& c : claims) {
      // Section 5.1.1's surface moment, 1/2 rho u0^2 S l1 C_La alpha_n (Table 5.2 "Thesis" column).
      const double surface = walters::aero::lift(rho, V1, c.s->area, c.s->cla, a_n) * l1;
      const double surface_as_printed = walters::aero::lift(rho, V1, c.s->area, c.table_5_2_printed_slope, a_n) * l1;
      const double ratio = moment[c.panel] / surface;
      const double ratio_printed = printed_value(*audit.row(c.printed_moment_key).printed) / surface_as_printed;
      audit.claim("S5.1.2/claim/small/" + c.name, std::abs(ratio) < threshold, ratio,
                  "walters::vortex::BoxWingDownwash::moment",
                  "downwash moment " + num(moment[c.panel]) + " lbf ft (FVS at 3 deg) over the surface moment "
                  "1/2 rho u0^2 S l1 C_La alpha of Section 5.1.1 (S = " + num(c.s->area, 4) + " ft^2, l1 = 50 ft, alpha = "
                  ".017 rad, C_La = " + num(c.s->cla, 4) + "): " + num(surface, 5) + " lbf ft; ratio " + num(ratio, 3) +
                  " (threshold chosen here: 10 %). With the thesis's printed moment and printed slope " +
                  num(c.table_5_2_printed_slope, 3) + ": " + num(ratio_printed, 3) + ". Per degree of FVS incidence: " +
                  num(ratio / 3.0, 3));
      // Impact (issue 13): the conclusion "small enough to ignore" with the thesis's printed
      // slopes and moments against the corrected ones, and with the station at 102 ft.
      audit.impact({"E-T5.1-CLA-SWAP", "S5.1.2/claim/small/" + c.name,
                    "downwash moment / surface moment, " + c.name, ratio_printed, ratio,
                    (std::abs(ratio_printed) < threshold) != (std::abs(ratio) < threshold),
                    "as printed: the printed moment over the surface moment with the printed Table 5.1 slope " +
                        num(c.table_5_2_printed_slope, 3) + "; corrected: computed moment and slope " + num(c.s->cla, 4) +
                        "; threshold 10 %"});
      const double ratio_102 = dw_102.moment(c.panel, rho, V1, c.panel == BoxPanel::ahs ? ahs.cla : side.cla) / surface;
      audit.impact({"E-VORTEX-VORTEX1-ROW200", "S5.1.2/claim/small/" + c.name,
                    "downwash moment / surface moment, " + c.name, ratio, ratio_102,
                    (std::abs(ratio) < threshold) != (std::abs(ratio_102) < threshold),
                    "as printed: the thesis's station (theta of Vortex1's row 200); corrected: the vortex at 102 ft"});
      // Like for like: the rolling moment the same panel makes about the body axis at alpha_n.
      const double roll_arm = c.panel == BoxPanel::ahs ? box.l_y * box.l_y : side_roll_arm;
      const double equivalent = integral[c.panel] / roll_arm; // rad
      audit.claim("S5.1.2/claim/roll/" + c.name, std::abs(equivalent) < threshold * a_n, equivalent,
                  "walters::vortex::BoxWingDownwash::moment_integral",
                  "downwash rolling moment as an equivalent panel incidence: integral / " +
                      std::string(c.panel == BoxPanel::ahs ? "l_y^2 (antisymmetric AHS incidence)" : "int z c(z) dz") +
                      " = " + num(equivalent, 4) + " rad = " + num(equivalent * deg, 3) +
                      " deg, i.e. " + num(equivalent / a_n, 3) + " of the 1 deg control angle of Section 5.1.1 (threshold 10 %). Net rolling moment of the three panels "
                      "about the body axis (sum of y dF_z - z dF_y, u0 = 492.2 ft/s, corrected slopes): " + num(net, 4) +
                      " lbf ft; the thesis reports the panels separately");
    }
  }

  // ---- figures --------------------------------------------------------------------------------------
  const double nan = std::nan("");
  auto eps_figure = [&](const std::string& name, const std::string& title, BoxPanel p, double lo, double hi,
                        const std::string& label) {
    std::vector<std::vector<double>> rows;
    for (int i = 0; i <= 200; ++i) {
      const double s = lo + (hi - lo) * i / 200.0;
      rows.push_back({s, dw.epsilon(p, s), dw_run.epsilon(p, s), dw_102.epsilon(p, s)});
    }
    audit.figure(name, title, {label, "eps (stated y0 and z0)", "eps (Vortex1 station)", "eps (station at 102 ft)"}, rows,
                 "set xlabel '" + label + " (ft)'\nset ylabel 'induced angle of attack {/Symbol e} (rad)'\n"
                 "plot data u 1:2 w l lw 2, '' u 1:3 w l dt 2, '' u 1:4 w l dt 3");
  };
  eps_figure("fig_5-6", "Figure 5-6: induced angle of attack along the AHS, Eq. (5.5)", BoxPanel::ahs, -box.l_y, box.l_y, "y");
  eps_figure("fig_5-7", "Figure 5-7: induced angle of attack along the ASVS, Eq. (5.5)", BoxPanel::asvs, 0, box.l_z, "z");
  eps_figure("fig_5-8", "Figure 5-8: induced angle of attack along the APVS, Eq. (5.5)", BoxPanel::apvs, 0, box.l_z, "z");
  {
    std::vector<std::vector<double>> rows;
    for (int i = 0; i <= 200; ++i) {
      const double y = -box.l_y + 2 * box.l_y * i / 200.0, z = box.l_z * i / 200.0;
      rows.push_back({y, dw.lift_per_span(BoxPanel::ahs, rho, V1, ahs.cla, 0, y),
                      dw.moment_per_span(BoxPanel::ahs, rho, V1, ahs.cla, 0, y), z,
                      dw.lift_per_span(BoxPanel::asvs, rho, V1, side.cla, 0, z),
                      dw.moment_per_span(BoxPanel::asvs, rho, V1, side.cla, 0, z),
                      dw.lift_per_span(BoxPanel::apvs, rho, V1, side.cla, 0, z),
                      dw.moment_per_span(BoxPanel::apvs, rho, V1, side.cla, 0, z)});
    }
    (void)nan;
    audit.figure("fig_5-9",
                 "Figure 5-9: lift and moment per unit span due to the induced angle, Eqs. (5.6)-(5.7), u0 = 492.2 ft/s",
                 {"y (AHS)", "AHS dL/dy", "AHS dM/dy", "z (sides)", "ASVS dL/dz", "ASVS dM/dz", "APVS dL/dz", "APVS dM/dz"},
                 rows,
                 "set multiplot layout 2,1\nset xlabel 'y or z (ft)'\nset ylabel 'lbf/ft'\n"
                 "plot data u 1:2 w l lw 2, '' u 4:5 w l lw 2, '' u 4:7 w l lw 2\n"
                 "set ylabel 'lbf ft/ft'\nplot data u 1:3 w l lw 2, '' u 4:6 w l lw 2, '' u 4:8 w l lw 2\n"
                 "unset multiplot");
  }
  return audit.finish();
}
