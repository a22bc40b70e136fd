// Study "wake": the trailing vortex of a body-mounted half wing (the FVS of Section 5.1.2):
// strength by Eq. (5.1), start height pi s/4, and its path round the body by Eq. (3.31).

#include "study.hpp"

#include "walters/vortex/box_wing_downwash.hpp"
#include "walters/vortex/half_wing_body.hpp"

#include <cmath>
#include <numbers>

namespace walters::cli {

Schema wake_schema() {
  Schema s;
  s.study = "wake";
  s.title = "trailing vortex of a half wing on a body: strength and path";
  s.reference = "Sections 3.2.1 (Eqs. (3.21)-(3.31)) and 5.1.2 (Eq. (5.1)), Appendix B";
  s.keys = {
      number("wing.root_chord_ft", "ft", positive(), std::nullopt, "root chord c_r of the half wing"),
      number("wing.tip_chord_ft", "ft", positive(), std::nullopt, "tip chord c_t"),
      number("wing.span_ft", "ft", positive(), std::nullopt, "semi-span s (from the body)"),
      number("wing.lift_slope_per_rad", "1/rad", positive(), std::nullopt, "dC_L/dalpha of the wing in Eq. (5.1)"),
      number("wing.alpha_deg", "deg", any_finite(), std::nullopt, "angle of attack of the wing"),
      number("body.radius_ft", "ft", positive(), std::nullopt, "body radius R"),
      number("flow.speed_ft_s", "ft/s", positive(), std::nullopt, "free-stream speed V"),
      number("vortex.circulation_ft2_s", "ft^2/s", any_finite(), 0.0,
             "circulation used for the path; 0: Gamma_0 of Eq. (5.1)"),
      number("vortex.start_height_ft", "ft", non_negative(), 0.0,
             "distance a0 of the vortex from the body axis; 0: pi s/4 (Section 5.1.2); must exceed R"),
      number("path.x_end_ft", "ft", positive(), std::nullopt, "downstream end of the path (e.g. the box wing)"),
      integer("path.points", at_least(2), 101, "stations along the path"),
  };
  s.results = {
      {"Gamma0_eq5_1_ft2_s", "ft^2/s", "Eq. (5.1), (V/4)(c_r + c_t) dC_L/dalpha alpha"},
      {"a0_pi_s_over_4_ft", "ft", "pi s/4"},
      {"circulation_ft2_s", "ft^2/s", "circulation of the path (input or Eq. (5.1))"},
      {"a0_ft", "ft", "start height of the path (input or pi s/4)"},
      {"nu", "-", "Gamma/(4 pi R V), Eq. (3.31)"},
      {"theta_end_rad", "rad", "angle travelled round the body at x_end, Eq. (3.31) integrated adaptively"},
      {"theta_end_closed_form_rad", "rad", "the same by the closed form"},
      {"arc_travel_end_ft", "ft", "a0 theta_end"},
  };
  s.cross_check = [](const Case& c) {
    std::vector<std::string> p;
    const double R = c.num("body.radius_ft"), a = c.num("vortex.start_height_ft");
    const double a_used = a > 0.0 ? a : std::numbers::pi * c.num("wing.span_ft") / 4.0;
    if (a_used <= R)
      p.push_back((a > 0.0 ? c.where("vortex.start_height_ft") : c.where("wing.span_ft")) +
                  ": the vortex must start outside the body, a0 > body.radius_ft = " + num(R) + " (Eq. (3.22)), got a0 = " +
                  num(a_used) + " ft");
    return p;
  };
  return s;
}

Outcome run_wake(const Case& c) {
  Outcome o;
  const double pi = std::numbers::pi;
  const double cr = c.num("wing.root_chord_ft"), ct = c.num("wing.tip_chord_ft"), s = c.num("wing.span_ft");
  const double V = c.num("flow.speed_ft_s"), R = c.num("body.radius_ft"), xe = c.num("path.x_end_ft");
  const double alpha = c.num("wing.alpha_deg") * pi / 180.0;
  const double gamma_eq = vortex::fvs_vortex_strength(V, cr, ct, c.num("wing.lift_slope_per_rad"), alpha);
  const double a0_eq = pi * s / 4.0;
  const double gamma = c.num("vortex.circulation_ft2_s") != 0.0 ? c.num("vortex.circulation_ft2_s") : gamma_eq;
  const double a0 = c.num("vortex.start_height_ft") > 0.0 ? c.num("vortex.start_height_ft") : a0_eq;
  const double nu = vortex::nondimensional_strength(gamma, R, V);
  const double abar = a0 / R;
  const double th_end = vortex::half_wing_theta_adaptive(nu, abar, 0.0, 0.0, xe / R, 1e-12);
  const double th_closed = vortex::half_wing_theta_closed_form(nu, abar, 0.0, 0.0, xe / R);
  o.result["Gamma0_eq5_1_ft2_s"] = gamma_eq;
  o.result["a0_pi_s_over_4_ft"] = a0_eq;
  o.result["circulation_ft2_s"] = gamma;
  o.result["a0_ft"] = a0;
  o.result["nu"] = nu;
  o.result["theta_end_rad"] = th_end;
  o.result["theta_end_closed_form_rad"] = th_closed;
  o.result["arc_travel_end_ft"] = a0 * th_end;
  Figure f{"vortex_path", "Angle travelled by the trailing vortex round the body, Eq. (3.31)",
           {"x_ft", "theta_rad", "arc_travel_ft"}, {}, 0, {1}, "set xlabel 'x (ft)'\nset ylabel 'theta (rad)'\nset key top left", "l", {}};
  const int n = static_cast<int>(c.integer("path.points"));
  nlohmann::ordered_json path = nlohmann::ordered_json::array();
  for (int i = 0; i < n; ++i) {
    const double x = xe * i / (n - 1);
    const double th = vortex::half_wing_theta_closed_form(nu, abar, 0.0, 0.0, x / R);
    f.rows.push_back({x, th, a0 * th});
  }
  o.figures = {f};
  o.report = "### Vortex strength and path\n\n| quantity | value | unit |\n|---|---|---|\n"
             "| Γ0 by Eq. (5.1) | " + num(gamma_eq) + " | ft²/s |\n| π s/4 | " + num(a0_eq) + " | ft |\n"
             "| Γ used | " + num(gamma) + " | ft²/s |\n| a0 used | " + num(a0) + " | ft |\n| ν = Γ/(4πRV) | " + num(nu) +
             " | - |\n| θ at x = " + num(xe) + " ft (adaptive) | " + num(th_end) + " | rad |\n| θ, closed form | " +
             num(th_closed) + " | rad |\n| a0 θ | " + num(a0 * th_end) + " | ft |\n\nPath: `figures/vortex_path.csv|svg`.\n";
  return o;
}

} // namespace walters::cli
