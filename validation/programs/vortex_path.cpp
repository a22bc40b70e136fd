// Section 3.2.1 (Eqs. (3.16)-(3.34)), Appendix B (program Vortex1) and the vortex station of
// Section 5.1.2: the strength and path of the FVS tip vortex up to the aft box wing, Figure 5-3.
//
// Inputs: validation/data/section_5_1_2_inputs.tsv and validation/cases/planform.toml. Printed values:
// validation/ledger/vortex_path.tsv. Findings: docs/errata.md (E-VORTEX-*).

#include "audit.hpp"
#include "planform_case.hpp"
#include "tsv.hpp"

#include "walters/aero/lift_curve_slope.hpp"
#include "walters/aero/planform.hpp"
#include "walters/vortex/box_wing_downwash.hpp"
#include "walters/vortex/full_wing_body.hpp"
#include "walters/vortex/half_wing_body.hpp"
#include "walters/vortex/line_vortices.hpp"
#include "walters/vortex/vortex1.hpp"
#include "walters/vortex/vortex_pair.hpp"

#include <boost/math/quadrature/tanh_sinh.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

namespace vx = walters::vortex;
using walters::audit::printed_value;

namespace {

std::map<std::string, double> read_inputs() {
  const walters::data::Table t(WALTERS_VALIDATION_DATA_DIR "/section_5_1_2_inputs.tsv");
  std::map<std::string, double> m;
  for (std::size_t i = 0; i < t.size(); ++i) m[t.text(i, "name")] = t.number(i, "value");
  return m;
}

std::string num(double v, int digits = 6) { return walters::audit::format_number(v, digits); }

} // namespace

int main(int argc, char** argv) {
  walters::audit::Session audit("vortex_path", argc, argv);
  auto in = read_inputs();
  const walters::cli::PlanformTable geometry(WALTERS_CASES_DIR "/planform.toml");
  double cr = 0, ct = 0, s = 0;
  for (std::size_t i = 0; i < geometry.size(); ++i)
    if (geometry.text(i, "wing") == "FVS") {
      cr = geometry.number(i, "root_chord_ft");
      ct = geometry.number(i, "tip_chord_ft");
      s = geometry.number(i, "span_ft");
    }
  const double pi = std::numbers::pi;
  const double V = in["speed"], R = in["body_radius"], xe = in["x_box_wing"];
  const double alpha = in["alpha_deg"] * pi / 180.0;

  // ---- Eq. (5.1): vortex strength -------------------------------------------------------------
  const double gamma = vx::fvs_vortex_strength(V, cr, ct, in["fvs_lift_slope"], alpha);
  {
    const std::string key = "S5.1.2/Gamma0";
    audit.compare(key, gamma, "walters::vortex::fvs_vortex_strength",
                  "Eq. (5.1) with V = 492 ft/s, c_r + c_t = 18.7 ft, the Table 5.1 FVS slope 2.64 that the text "
                  "names, alpha = 3 deg exactly (0.0523599 rad)");
    const double ar = walters::aero::aspect_ratio(s, walters::aero::trapezoid_area(cr, ct, s),
                                                  walters::aero::Mounting::half_wing);
    audit.tried(key, "FVS slope from Eq. (3.1) at the table geometry (2.632)",
                vx::fvs_vortex_strength(V, cr, ct, walters::aero::lift_curve_slope(ar), alpha));
    audit.tried(key, "alpha = .052 rad as printed (rounded)",
                vx::fvs_vortex_strength(V, cr, ct, in["fvs_lift_slope"], 0.052));
    audit.tried(key, "V = 492.2 ft/s of Section 5.1.1",
                vx::fvs_vortex_strength(in["speed_section_5_1_1"], cr, ct, in["fvs_lift_slope"], alpha));
  }
  audit.compare("S5.1.2/alpha_rad", alpha, "(conversion)", "3 deg = pi/60 rad");

  // ---- vortex start, Section 5.1.2 -------------------------------------------------------------
  const double a0_exact = pi * s / 4.0;
  audit.compare("S5.1.2/a0", a0_exact, "(pi s / 4)", "pi * 9.5 / 4 with the FVS span of Table 5.1");
  const double a0 = in["vortex1_a0"]; // as read by Vortex1 (f5.2)
  {
    const std::string key = "S5.1.2/abar";
    audit.compare(key, a0 / R, "walters::vortex::run_vortex1",
                  "abar = a0/R = 7.46/5, constant along the path (Eq. (3.30), f1 = 0 in Vortex1)");
    // The printed 1.92 is 1.492 with its second digit dropped.
    std::string text = num(a0 / R, 4); // "1.492"
    text.erase(2, 1);
    audit.explain(key, "E-VORTEX-ABAR-DIGIT", "1.492 with the digit 4 dropped in typesetting", std::stod(text));
    audit.tried(key, "a0 = R + pi s/4 (span measured from the body surface), over R", (R + a0_exact) / R);
  }

  // ---- Appendix B: Vortex1 as run ----------------------------------------------------------------
  const vx::Vortex1Input run_in{R, in["vortex1_gamma"], V, a0, in["theta0"], in["x_start"], xe,
                                static_cast<int>(in["steps"])};
  const vx::Vortex1Result run = vx::run_vortex1(run_in);
  const vx::Vortex1Result run_double = vx::run_vortex1(run_in, vx::Vortex1Arithmetic::double_precision);
  const double theta_printed_row = run.printed.back().theta;
  const double theta_last_computed = run.computed.back().theta;
  const double nu = vx::nondimensional_strength(in["vortex1_gamma"], R, V);
  const double abar = a0 / R;
  const double theta_exact_end = vx::half_wing_theta_adaptive(nu, abar, 0.0, 0.0, xe / R, 1e-12);
  const double theta_closed_end = vx::half_wing_theta_closed_form(nu, abar, 0.0, 0.0, xe / R);
  const double theta_closed_row = vx::half_wing_theta_closed_form(nu, abar, 0.0, 0.0, run.printed.back().xbar);
  // theta is proportional to Gamma0 at fixed abar: rounding of the printed 318 (+-0.5) propagates.
  const double gamma_rounding = 0.5 / in["vortex1_gamma"];
  {
    const std::string key = "AppB/Vortex1/theta";
    audit.compare(key, theta_printed_row, "walters::vortex::run_vortex1",
                  "last row written by Vortex1 (i = 200 of 201, xbar = " + num(run.printed.back().xbar) +
                      ", x = " + num(run.printed.back().xbar * R) + " ft), single precision, inputs r = 5, g = 318, "
                      "vinf = 492, a0 = 7.46, xe = 102, n = 200; tolerance widened by the rounding of the printed "
                      "Gamma0 = 318 (+-0.5 ft^2/s, theta proportional to Gamma0): +-" +
                      num(theta_printed_row * gamma_rounding, 3) + " rad. Heun vs closed form at that row: " +
                      num(theta_printed_row - theta_closed_row, 3) + " rad; single vs double precision: " +
                      num(theta_printed_row - run_double.printed.back().theta, 3),
                  theta_printed_row * gamma_rounding);
    audit.tried(key, "double precision", run_double.printed.back().theta);
    audit.tried(key, "g = 317.943 (Eq. (5.1) unrounded)",
                theta_printed_row * gamma / in["vortex1_gamma"]);
    audit.tried(key, "row 201 (computed at xe, never written)", theta_last_computed);
  }
  {
    const std::string key = "S5.1.2/theta";
    audit.compare(key, theta_exact_end, "walters::vortex::half_wing_theta_adaptive",
                  "theta at the box wing, x = 102 ft (xbar = 20.4): Eq. (3.31) integrated by odeint dopri5 "
                  "(tol 1e-12) = closed form " + num(theta_closed_end, 10) + "; Heun n = 200 there: " +
                      num(run_double.computed.back().theta, 10) + "; tolerance widened by the Gamma0 rounding",
                  theta_exact_end * gamma_rounding);
    audit.explain(key, "E-VORTEX-VORTEX1-ROW200",
                  "the last row Vortex1 writes (i = 200, x = 101.49 ft), not the state at 102 ft", theta_printed_row);
    audit.tried(key, "Gamma0 = 317.943 from Eq. (5.1), at 102 ft", theta_exact_end * gamma / in["vortex1_gamma"]);
    audit.tried(key, "abar = 1.92 as printed, at 102 ft",
                vx::half_wing_theta_closed_form(nu, 1.92, 0.0, 0.0, xe / R));
    audit.tried(key, "a0 = pi s / 4 unrounded, at 102 ft",
                vx::half_wing_theta_closed_form(nu, a0_exact / R, 0.0, 0.0, xe / R));
  }

  // The reproduced vort.out, and a supplementary figure: Heun rows against the closed form.
  {
    std::filesystem::create_directories(audit.out() / "vortex1");
    std::ofstream(audit.out() / "vortex1" / "vort.out") << vx::vortex1_output_text(run);
    std::vector<std::vector<double>> rows;
    for (std::size_t i = 0; i < run.computed.size(); ++i) {
      const auto& r = run.computed[i];
      const double exact = vx::half_wing_theta_closed_form(nu, abar, 0.0, 0.0, r.xbar);
      rows.push_back({r.xbar, r.theta, exact, i < run.printed.size() ? r.theta : std::nan(""),
                      (run_double.computed[i].theta - exact) * 1e6});
    }
    audit.figure("appendix-B_vortex1_theta",
                 "Appendix B: Vortex1 (Heun, n = 200) against the closed form of Eq. (3.31); the last state is not printed",
                 {"xbar", "Heun theta (single)", "closed form", "rows written to vort.out", "Heun error x 1e6 (double)"},
                 rows,
                 "set xlabel 'x̄ = x/R'\nset ylabel 'θ (rad)'\nset y2label 'Heun error (1e-6 rad)'\n"
                 "set y2tics\nset key left top\n"
                 "plot data u 1:3 w l lw 2, '' u 1:4 every 10 w p pt 6, '' u 1:5 axes x1y2 w l dt 2");
  }

  // ---- vortex station at the box wing ----------------------------------------------------------
  const vx::VortexAtBoxWing station = vx::vortex_at_box_wing(gamma, V, a0, theta_printed_row, xe);
  {
    const std::string key = "S5.1.2/y0";
    const double tol = a0 * std::cos(theta_printed_row) * theta_printed_row * gamma_rounding;
    audit.compare(key, station.y0, "walters::vortex::vortex_at_box_wing",
                  "y0 = a0 sin(theta) with a0 = 7.46 and the Vortex1 theta; tolerance widened by the Gamma0 "
                  "rounding through theta (+-" + num(tol, 3) + " ft)",
                  tol);
    audit.tried(key, "a0 = pi s/4 unrounded with the printed theta .15291",
                a0_exact * std::sin(printed_value(*audit.row("S5.1.2/theta").printed)));
    audit.tried(key, "theta at 102 ft (closed form)", a0 * std::sin(theta_exact_end));
  }
  {
    const std::string key = "S5.1.2/z0";
    const double tol = a0 * std::sin(theta_printed_row) * theta_printed_row * gamma_rounding;
    audit.compare(key, station.z0, "walters::vortex::vortex_at_box_wing",
                  "z0 = a0 (1 - cos theta) with a0 = 7.46 and the Vortex1 theta; tolerance widened by the Gamma0 "
                  "rounding through theta (+-" + num(tol, 3) + " ft)",
                  tol);
    const std::string widened =
        "inside the band widened for the Gamma0 rounding only, like the computed value itself; several "
        "readings fall in that band, so none is singled out";
    const std::string a0_conflict =
        "the same text's y0 = 1.1365 needs the unrounded a0 (7.46 ft gives 1.1363 with the printed "
        "theta), so a0 = 7.5 ft in z0 alone would be an inconsistent input with no other support";
    audit.tried(key, "a0 rounded to 7.5 ft in z0 = a0 (1 - cos theta)", 7.5 * (1.0 - std::cos(theta_printed_row)),
                a0_conflict);
    audit.tried(key, "a0 rounded to 7.5 ft with the printed theta .15291",
                7.5 * (1.0 - std::cos(printed_value(*audit.row("S5.1.2/theta").printed))), a0_conflict);
    audit.tried(key, "small-angle a0 theta^2 / 2", a0 * theta_printed_row * theta_printed_row / 2.0, widened);
    audit.tried(key, "theta at 102 ft", a0 * (1.0 - std::cos(theta_exact_end)), widened);
    audit.tried(key, "a0 = pi s/4 unrounded", a0_exact * (1.0 - std::cos(theta_printed_row)), widened);
    audit.tried(key, "y0 tan(theta) / 2 with the printed y0",
                printed_value(*audit.row("S5.1.2/y0").printed) * std::tan(theta_printed_row) / 2.0, widened);
    // Systematic search: z0 = a0 (1 - cos theta) with a0 and theta as printed (7.46 ft, .15291 rad).
    audit.search(key,
                 {{"a0", a0, 2}, {"theta", theta_printed_row, 5, true}},
                 [](const std::vector<double>& x) { return x[0] * (1.0 - std::cos(x[1])); });
  }

  // ---- Section 3.2.1: the printed equations against first principles ---------------------------
  {
    // (3.17) against a direct quadrature of the Biot-Savart integral (3.16).
    boost::math::quadrature::tanh_sinh<double> ts;
    double worst = 0.0;
    for (double h : {1.0, 7.46, 14.92})
      for (double x0 : {0.0, 10.0, 102.0}) {
        // s from the field point back to the vortex start: beta in (-pi/2, atan(x0/h)); (3.16)
        // rewritten with r = h sec(beta), ds = h sec^2(beta) dbeta: integrand cos(beta)/h.
        const double b1 = std::atan(x0 / h);
        const double q = ts.integrate([&](double b) { return std::cos(b) / h; }, -pi / 2, b1);
        const double closed = -vx::pair_downwash(4 * pi, h, x0); // Gamma = 4 pi
        worst = std::max(worst, std::abs(q - closed) / closed);
      }
    audit.claim("S3.2.1/Eq3.17/closed-form", worst < 1e-12, worst, "walters::vortex::pair_downwash",
                "largest relative difference between (3.17) and a tanh-sinh quadrature of (3.16): " + num(worst, 3) +
                    " (unit test: also a 3-D Biot-Savart quadrature along the line)");
    const double g = 318.0, h = 7.46;
    const double at0 = vx::pair_downwash(g, h, 0.0) / (-g / (4 * pi * h));
    const double atinf = vx::pair_downwash(g, h, 1e12) / (-g / (2 * pi * h));
    audit.claim("S3.2.1/Eq3.17/limits", std::abs(at0 - 1) < 1e-14 && std::abs(atinf - 1) < 1e-10, atinf,
                "walters::vortex::pair_downwash",
                "w(0) / (-Gamma/(4 pi h)) = " + num(at0, 15) + ", w(1e12 h) / (-Gamma/(2 pi h)) = " + num(atinf, 15));
  }
  {
    // (3.22) as printed: sqrt(x^2 + (a^2 - R^2)/a^2) instead of sqrt(x^2 + d1^2).
    const double a = a0, x = 20.0;
    const auto u = vx::half_wing_image_speeds(gamma, R, a, x);
    const double printed_u1 = a * gamma / (4 * pi * (a * a - R * R)) *
                              (1 + x / std::sqrt(x * x + (a * a - R * R) / (a * a)));
    const double rel = (printed_u1 - u.u1) / u.u1;
    audit.claim("S3.2.1/Eq3.22", std::abs(rel) < 1e-12, rel, "walters::vortex::half_wing_image_speeds",
                "u1 of (3.22) as printed vs (3.21) with d1 = (a^2-R^2)/a at a = 7.46 ft, R = 5 ft, x = 20 ft: relative "
                "difference " + num(rel, 3) + "; the printed term under the root is not a squared length "
                "(equal only at x = 0); (3.31) has d1^2 correctly");
  }
  {
    // (3.29) as printed lacks 1/a; (3.31) and the direct image sum have it.
    const double a = a0, th = 0.1, x = 20.0;
    const vx::LineVortex real{a * std::sin(th), a * std::cos(th), gamma};
    const auto img = vx::circle_images(real, R);
    const auto u = vx::induced_velocity(img, real.y, real.z, x);
    const double direct = (u.v * std::cos(th) - u.w * std::sin(th)) / (a * V);
    const auto iu = vx::half_wing_image_speeds(gamma, R, a, x);
    const double printed = (iu.u1 - iu.u2) / V;
    audit.claim("S3.2.1/Eq3.29", std::abs(printed / direct - 1) < 1e-9, printed / direct,
                "walters::vortex::half_wing_slopes",
                "printed (3.29) (u1-u2)/V over the direct-sum d(theta)/dx: ratio " + num(printed / direct) +
                    " = a in ft (dimensionally a rate of y, not of theta)");
    const double radial = (u.v * std::sin(th) + u.w * std::cos(th)) / V;
    audit.claim("S3.2.1/Eq3.30", std::abs(radial) < 1e-15, radial, "walters::vortex::induced_velocity",
                "radial velocity of the real vortex from the direct image sum over V: " + num(radial, 3) +
                    " -> abar constant, the vortex circles the body");
    const double rate31 = vx::half_wing_theta_rate(vx::nondimensional_strength(gamma, R, V), a / R, x / R);
    audit.claim("S3.2.1/Eq3.31", std::abs(rate31 / (R * direct) - 1) < 1e-12, rate31 / (R * direct),
                "walters::vortex::half_wing_theta_rate",
                "(3.31) over R times the direct-sum d(theta)/dx: " + num(rate31 / (R * direct), 15));
  }
  {
    // Full wing-body: printed Cartesian and polar forms against a direct Biot-Savart sum, under
    // both senses of theta that the printed geometry allows (d3 = 2a cos(theta) puts theta at the
    // +y axis; the text does not say which way it turns). Counter-clockwise: starboard vortex at
    // y = a cos(theta), z = a sin(theta). Clockwise, the sense of the half-wing theta (from +z
    // towards +y): y = a cos(theta), z = -a sin(theta). The pair descends in both (same strengths).
    struct Worst {
      double dz = 0, dy = 0, dabar = 0, dtheta = 0, v_first = 0;
    };
    auto compare = [&](bool clockwise) {
      Worst w;
      for (double ab : {1.2, 1.5, 3.0})
        for (double th : {-0.6, 0.1, 0.5, 1.0})
          for (double x : {0.0, 5.0, 50.0}) {
            const double nu = 0.01, gamma = 4.0 * std::numbers::pi * nu;
            const double c = std::cos(th), sn = clockwise ? -std::sin(th) : std::sin(th);
            const vx::LineVortex starboard{ab * c, ab * sn, gamma}, port{-ab * c, ab * sn, -gamma};
            const auto own = vx::circle_images(starboard, 1.0), other = vx::circle_images(port, 1.0);
            const std::array<vx::LineVortex, 5> inducing{port, own[0], own[1], other[0], other[1]};
            const auto u = vx::induced_velocity(inducing, starboard.y, starboard.z, x);
            // Rates of the polar coordinates in the chosen sense: d(position)/d(theta) = (-a sin, a cos) or (-a sin, -a cos).
            const double s = std::sin(th);
            const double dabar = u.v * c + u.w * sn; // (v y + w z)/a
            const double dtheta = clockwise ? (-u.v * s - u.w * c) / ab : (-u.v * s + u.w * c) / ab;
            const auto p = vx::full_wing_rates_printed(nu, ab, th, x);
            const auto geo = vx::full_wing_distances(ab, th);
            auto ub = [&](double dd) { return nu / dd * (1 + x / std::hypot(x, dd)); };
            const double v_first_form = ub(geo.d1) * std::sin(th) + ub(geo.d2) * geo.sin_phi;
            auto rel = [](double printed, double direct) { return std::abs(printed - direct) / std::abs(direct); };
            w.dz = std::max(w.dz, rel(p.dz, u.w));
            w.dy = std::max(w.dy, rel(p.dy, u.v));
            w.dabar = std::max(w.dabar, rel(p.dabar, dabar));
            w.dtheta = std::max(w.dtheta, rel(p.dtheta, dtheta));
            w.v_first = std::max(w.v_first, rel(v_first_form, u.v));
          }
      return w;
    };
    const Worst ccw = compare(false), cw = compare(true);
    constexpr double agree = 1e-10;
    auto agreeing = [&](const Worst& w) {
      return (w.dz < agree) + (w.dy < agree) + (w.dabar < agree) + (w.dtheta < agree) + (w.v_first < agree);
    };
    // The convention under which the printed set agrees best decides; the other is reported.
    const bool use_cw = agreeing(cw) >= agreeing(ccw);
    const Worst& w = use_cw ? cw : ccw;
    const std::string grid = " over abar in {1.2, 1.5, 3}, theta in {-0.6, 0.1, 0.5, 1} rad, xbar in {0, 5, 50}";
    const std::string sense = use_cw ? "theta measured clockwise (from +y towards -z, the sense of the half-wing theta)"
                                     : "theta measured counter-clockwise (from +y towards +z)";
    auto other = [&](double v_ccw, double v_cw) {
      return "; with theta measured " + std::string(use_cw ? "counter-clockwise" : "clockwise") +
             " the largest relative difference is " + num(use_cw ? v_ccw : v_cw, 3);
    };
    audit.claim("S3.2.1/full/dz", w.dz < agree, w.dz, "walters::vortex::full_wing_rates_printed",
                "printed dz/dx = -u1 cos(theta) + u2 cos(phi) - u3 vs a direct Biot-Savart sum, " + sense +
                    ": largest relative difference " + num(w.dz, 3) + grid + other(ccw.dz, cw.dz));
    audit.claim("S3.2.1/full/dy", w.dy < agree, w.dy, "walters::vortex::full_wing_rates_printed",
                "printed dy/dx = nu[-(..) sin(theta)/d1 + (..) sin(phi)/d2] vs the direct sum, " + sense +
                    ": largest relative difference " + num(w.dy, 3) + grid + other(ccw.dy, cw.dy));
    audit.claim("S3.2.1/full/v-first-form", w.v_first < agree, w.v_first, "walters::vortex::full_wing_rates_printed",
                "first printed form v = u1 sin(theta) + u2 sin(phi) vs the direct sum, " + sense +
                    ": largest relative difference " + num(w.v_first, 3) + grid + other(ccw.v_first, cw.v_first) +
                    " (the second printed form, the dy/dx line, has -u1 sin(theta): the first form's u1 sign is the one slip)");
    audit.claim("S3.2.1/Eq3.33", w.dabar < agree, w.dabar, "walters::vortex::full_wing_rates_printed",
                "printed (3.33) vs the direct-sum d(abar)/dx, " + sense + ": largest relative difference " +
                    num(w.dabar, 3) + grid + other(ccw.dabar, cw.dabar));
    audit.claim("S3.2.1/Eq3.34", w.dtheta < agree, w.dtheta, "walters::vortex::full_wing_rates_printed",
                "printed (3.34) vs the direct-sum d(theta)/dx, " + sense + ": largest relative difference " +
                    num(w.dtheta, 3) + grid + other(ccw.dtheta, cw.dtheta));
  }

  // ---- Figure 5-3: vortex path in the y-z plane with body and aft surfaces ---------------------
  {
    const double nan = std::nan("");
    std::vector<std::vector<double>> rows;
    // columns: y, z of: body, path, start, end, AHS, ASVS, APVS, FVS
    auto row = [&](int series, double y, double z) {
      std::vector<double> r(16, nan);
      r[2 * series] = y;
      r[2 * series + 1] = z;
      rows.push_back(r);
    };
    for (int i = 0; i <= 180; ++i) row(0, R * std::cos(2 * pi * i / 180.0), R * std::sin(2 * pi * i / 180.0));
    for (int i = 0; i <= 102; ++i) {
      const double th = vx::half_wing_theta_closed_form(nu, abar, 0.0, 0.0, i / R);
      row(1, a0 * std::sin(th), a0 * std::cos(th));
    }
    row(2, 0.0, a0);
    row(3, station.y0, a0 - station.z0);
    const double ly = in["l_y"], lz = in["l_z"];
    row(4, -ly, lz);
    row(4, ly, lz);
    row(5, ly, 0.0);
    row(5, ly, lz);
    row(6, -ly, 0.0);
    row(6, -ly, lz);
    row(7, 0.0, R);
    row(7, 0.0, s);
    audit.figure("fig_5-3",
                 "Figure 5-3: path of the FVS vortex in the y-z plane (x = 0 to 102 ft), body and box wing to scale",
                 {"body y", "body z", "vortex path y", "vortex path z", "start y", "start z", "at box wing y",
                  "at box wing z", "AHS y", "AHS z", "ASVS y", "ASVS z", "APVS y", "APVS z", "FVS y", "FVS z"},
                 rows,
                 "set size ratio -1\nset xlabel 'y (ft)'\nset ylabel 'z (ft)'\nset xrange [-8:8]\nset yrange [-6:11]\n"
                 "set key outside below\n"
                 "plot data u 1:2 w l lw 2 t 'body, R = 5 ft', '' u 3:4 w l lw 3 t 'vortex path (Eq. 3.31)', "
                 "'' u 5:6 w p pt 7 t 'at FVS, a0 = 7.46 ft', '' u 7:8 w p pt 5 t 'at box wing, x = 102 ft', "
                 "'' u 9:10 w l lw 3 t 'AHS', '' u 11:12 w l lw 3 t 'ASVS', '' u 13:14 w l lw 3 t 'APVS', "
                 "'' u 15:16 w l dt 2 t 'FVS (tip at 9.5 ft from the axis)'");
    const double clear_ahs = lz - (a0 - station.z0), clear_side = ly - station.y0;
    audit.claim("Fig5-3/inside-box", clear_ahs > 0 && clear_side > 0 && a0 > R, std::min(clear_ahs, clear_side),
                "walters::vortex::vortex_at_box_wing",
                "at x = 102 ft the vortex is at y = " + num(station.y0, 5) + " ft, z = " + num(a0 - station.z0, 5) +
                    " ft: " + num(clear_ahs, 4) + " ft below the AHS, " + num(clear_side, 4) + " ft from the ASVS, " +
                    num(ly + station.y0, 4) + " ft from the APVS, " + num(a0 - R, 4) +
                    " ft outside the body; it turned by " + num(theta_printed_row * 180 / pi, 4) + " deg");
  }
  return audit.finish();
}
