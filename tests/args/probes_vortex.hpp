#pragma once
// Probes and fuzz cases of walters::vortex (Sections 3.2.1, 5.1.2, Appendix B).
#include "arg_probes.hpp"

#include "walters/vortex/box_wing_downwash.hpp"
#include "walters/vortex/full_wing_body.hpp"
#include "walters/vortex/half_wing_body.hpp"
#include "walters/vortex/line_vortices.hpp"
#include "walters/vortex/vortex1.hpp"
#include "walters/vortex/vortex_pair.hpp"

#include <array>

namespace walters::args {

inline Table vortex_table() {
  namespace vx = walters::vortex;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const vx::BoxWingGeometry geometry{2.0, 3.0, 1.0, 1.5, 1.0};
  const vx::VortexAtBoxWing vortex{5.0, 100.0, 2.0, 0.3, 0.5, 20.0};
  const vx::Vortex1Input input{1.0, 10.0, 100.0, 1.5, 0.1, 0.0, 10.0, 50};
  const auto box = [=] { return vx::BoxWingDownwash(geometry, vortex); };
  const auto bad_panel = static_cast<vx::BoxPanel>(7);
  Table t{"vortex", {}, {}};
  t.probes = {
      {"walters::vortex::fvs_vortex_strength", "Eq. (5.1)", {"speed V", "got 0"}, [] { (void)vx::fvs_vortex_strength(0.0, 2.0, 1.0, 3.0, 0.1); }},
      {"walters::vortex::fvs_vortex_strength", "Eq. (5.1)", {"alpha", "got nan"}, [=] { (void)vx::fvs_vortex_strength(100.0, 2.0, 1.0, 3.0, nan); }},
      {"walters::vortex::vortex_at_box_wing", "Section 5.1.2", {"distance x0", "got -1"}, [] { (void)vx::vortex_at_box_wing(5.0, 100.0, 2.0, 0.3, -1.0); }},
      {"walters::vortex::vortex_at_box_wing", "Section 5.1.2", {"angle theta", "got inf"}, [=] { (void)vx::vortex_at_box_wing(5.0, 100.0, 2.0, inf, 1.0); }},
      {"walters::vortex::BoxWingDownwash::BoxWingDownwash", "Section 5.1.2", {"side position l_y", "got 0"}, [=] { auto g = geometry; g.l_y = 0.0; (void)vx::BoxWingDownwash(g, vortex); }},
      {"walters::vortex::BoxWingDownwash::BoxWingDownwash", "Section 5.1.2", {"|y0| < l_y", "got y0 = 3"}, [=] { auto v = vortex; v.y0 = 3.0; (void)vx::BoxWingDownwash(geometry, v); }},
      {"walters::vortex::BoxWingDownwash::BoxWingDownwash", "Section 5.1.2", {"circulation Gamma0", "got nan"}, [=] { auto v = vortex; v.circulation = nan; (void)vx::BoxWingDownwash(geometry, v); }},
      {"walters::vortex::BoxWingDownwash::psi_bounds", "Section 5.1.2", {"panel", "got 7"}, [=] { (void)box().psi_bounds(bad_panel); }},
      {"walters::vortex::BoxWingDownwash::coordinate_at_psi", "Section 5.1.2", {"angle psi", "got nan"}, [=] { (void)box().coordinate_at_psi(vx::BoxPanel::ahs, nan); }},
      {"walters::vortex::BoxWingDownwash::induced_velocity_psi", "Section 5.1.2", {"angle psi", "got inf"}, [=] { (void)box().induced_velocity_psi(vx::BoxPanel::apvs, inf); }},
      {"walters::vortex::BoxWingDownwash::induced_velocity_psi", "Section 5.1.2", {"panel", "got 7"}, [=] { (void)box().induced_velocity_psi(bad_panel, 0.3); }},
      {"walters::vortex::BoxWingDownwash::epsilon", "Eq. (5.5)", {"coordinate s", "got nan"}, [=] { (void)box().epsilon(vx::BoxPanel::asvs, nan); }},
      {"walters::vortex::BoxWingDownwash::chord", "Eq. (5.9)", {"coordinate s", "got inf"}, [=] { (void)box().chord(vx::BoxPanel::asvs, inf); }},
      {"walters::vortex::BoxWingDownwash::lift_per_span", "Eq. (5.6)", {"density rho", "got -1"}, [=] { (void)box().lift_per_span(vx::BoxPanel::ahs, -1.0, 100.0, 3.0, 0.0, 0.5); }},
      {"walters::vortex::BoxWingDownwash::moment_per_span", "Eq. (5.6)", {"lift-curve slope C_La", "got 0"}, [=] { (void)box().moment_per_span(vx::BoxPanel::ahs, 0.002, 100.0, 0.0, 0.0, 0.5); }},
      {"walters::vortex::BoxWingDownwash::moment_integral", "Eq. (5.8)", {"panel", "got 7"}, [=] { (void)box().moment_integral(bad_panel); }},
      {"walters::vortex::BoxWingDownwash::moment", "Eq. (5.8)", {"speed V", "got nan"}, [=] { (void)box().moment(vx::BoxPanel::ahs, 0.002, nan, 3.0); }},
      {"walters::vortex::full_wing_distances", "Eq. (3.32)", {"abar", "got 0.5"}, [] { (void)vx::full_wing_distances(0.5, 0.1); }},
      {"walters::vortex::full_wing_distances", "Eq. (3.32)", {"theta", "got 2"}, [] { (void)vx::full_wing_distances(1.5, 2.0); }},
      {"walters::vortex::full_wing_rates_printed", "Eq. (3.33)", {"strength nu", "got nan"}, [=] { (void)vx::full_wing_rates_printed(nan, 1.5, 0.1, 1.0); }},
      {"walters::vortex::full_wing_rates", "Eq. (3.33)", {"station xbar", "got inf"}, [=] { (void)vx::full_wing_rates(0.1, 1.5, 0.1, inf); }},
      {"walters::vortex::full_wing_path", "Eq. (3.33)", {"tolerance", "got 0"}, [] { (void)vx::full_wing_path(0.1, {1.5, 0.1}, 0.0, 1.0, 0.0); }},
      {"walters::vortex::full_wing_path", "Eq. (3.33)", {"xbar must exceed", "got"}, [] { (void)vx::full_wing_path(0.1, {1.5, 0.1}, 1.0, 0.5); }},
      {"walters::vortex::half_wing_image_speeds", "Eq. (3.22)", {"vortex radius a", "got 0.5"}, [] { (void)vx::half_wing_image_speeds(5.0, 1.0, 0.5, 1.0); }},
      {"walters::vortex::half_wing_image_speeds", "Eq. (3.22)", {"body radius R", "got 0"}, [] { (void)vx::half_wing_image_speeds(5.0, 0.0, 1.5, 1.0); }},
      {"walters::vortex::half_wing_slopes", "Eq. (3.29)", {"speed V", "got -1"}, [] { (void)vx::half_wing_slopes(5.0, 1.0, -1.0, 1.5, 0.1, 1.0); }},
      {"walters::vortex::nondimensional_strength", "Eq. (3.31)", {"body radius R", "got nan"}, [=] { (void)vx::nondimensional_strength(5.0, nan, 100.0); }},
      {"walters::vortex::half_wing_theta_rate", "Eq. (3.31)", {"abar", "got 1"}, [] { (void)vx::half_wing_theta_rate(0.1, 1.0, 0.0); }},
      {"walters::vortex::half_wing_theta_closed_form", "Eq. (3.31)", {"initial angle theta0", "got nan"}, [=] { (void)vx::half_wing_theta_closed_form(0.1, 1.5, nan, 0.0, 1.0); }},
      {"walters::vortex::half_wing_theta_adaptive", "Eq. (3.31)", {"tolerance", "got -1"}, [] { (void)vx::half_wing_theta_adaptive(0.1, 1.5, 0.1, 0.0, 1.0, -1.0); }},
      {"walters::vortex::induced_velocity", "Eq. (3.16)", {"vortices[1].z", "got nan"}, [=] { const std::array<vx::LineVortex, 2> v{{{1.0, 0.0, 1.0}, {0.0, nan, 1.0}}}; (void)vx::induced_velocity(v, 0.5, 0.5, 1.0); }},
      {"walters::vortex::induced_velocity", "Eq. (3.16)", {"off every vortex line", "got distance d = 0"}, [] { const std::array<vx::LineVortex, 1> v{{{1.0, 0.0, 1.0}}}; (void)vx::induced_velocity(v, 1.0, 0.0, 1.0); }},
      {"walters::vortex::circle_images", "Eq. (3.20)", {"real.y", "got nan"}, [=] { (void)vx::circle_images({nan, 1.0, 1.0}, 1.0); }},
      {"walters::vortex::circle_images", "Eq. (3.20)", {"vortex radius a", "got 0.5"}, [] { (void)vx::circle_images({0.5, 0.0, 1.0}, 1.0); }},
      {"walters::vortex::inverse_point_radius", "Eq. (3.20)", {"body radius R", "got -1"}, [] { (void)vx::inverse_point_radius(-1.0, 2.0); }},
      {"walters::vortex::run_vortex1", "Appendix B", {"step count n", "got 300"}, [=] { auto in = input; in.n = 300; (void)vx::run_vortex1(in); }},
      {"walters::vortex::run_vortex1", "Appendix B", {"initial radius a0", "got 0.5"}, [=] { auto in = input; in.a0 = 0.5; (void)vx::run_vortex1(in); }},
      {"walters::vortex::run_vortex1", "Appendix B", {"speed vinf", "got nan"}, [=] { auto in = input; in.vinf = nan; (void)vx::run_vortex1(in); }},
      {"walters::vortex::vortex1_output_text", "Appendix B", {"result.printed[0].theta", "got nan"}, [=] { auto r = vx::run_vortex1(input); r.printed[0].theta = nan; (void)vx::vortex1_output_text(r); }},
      {"walters::vortex::fortran_e15_5", "Appendix B", {"value", "got inf"}, [=] { (void)vx::fortran_e15_5(inf); }},
      {"walters::vortex::fortran_e15_5", "Appendix B", {"exponent", "got 1e+200"}, [] { (void)vx::fortran_e15_5(1e200); }},
      {"walters::vortex::semi_infinite_vortex_speed", "Eq. (3.17)", {"distance d", "got 0"}, [] { (void)vx::semi_infinite_vortex_speed(1.0, 0.0, 1.0); }},
      {"walters::vortex::pair_downwash", "Eq. (3.17)", {"vortex spacing h", "got nan"}, [=] { (void)vx::pair_downwash(1.0, nan, 1.0); }},
      {"walters::vortex::pair_descent_slope", "Eq. (3.18)", {"speed V", "got 0"}, [] { (void)vx::pair_descent_slope(1.0, 2.0, 0.0, 1.0); }},
      {"walters::vortex::pair_descent", "Eq. (3.19)", {"station x", "got inf"}, [=] { (void)vx::pair_descent(1.0, 2.0, 100.0, inf); }},
  };
  const auto panel = [](Fuzz& f) { return static_cast<vx::BoxPanel>(f.choose(3)); };
  const auto fuzz_box = [=](Fuzz& f) {
    vx::BoxWingGeometry g = geometry;
    vx::VortexAtBoxWing v = vortex;
    g.l_y = f.d(g.l_y), g.l_z = f.d(g.l_z), g.side_tip_chord = f.d(g.side_tip_chord);
    v.circulation = f.d(v.circulation), v.y0 = f.d(v.y0), v.x0 = f.d(v.x0), v.z0 = f.d(v.z0);
    return vx::BoxWingDownwash(g, v);
  };
  t.fuzz = {
      {"walters::vortex::fvs_vortex_strength", [](Fuzz& f, Result& r) { r(vx::fvs_vortex_strength(f.d(100.0), f.d(2.0), f.d(1.0), f.d(3.0), f.d(0.1))); }},
      {"walters::vortex::vortex_at_box_wing", [](Fuzz& f, Result& r) { const auto v = vx::vortex_at_box_wing(f.d(5.0), f.d(100.0), f.d(2.0), f.d(0.3), f.d(20.0)); r(v.circulation), r(v.speed), r(v.a0), r(v.y0), r(v.z0), r(v.x0); }},
      {"walters::vortex::BoxWingDownwash::BoxWingDownwash", [=](Fuzz& f, Result& r) { r(fuzz_box(f).ahs_gap()); }},
      {"walters::vortex::BoxWingDownwash::psi_bounds", [=](Fuzz& f, Result& r) { const auto b = fuzz_box(f).psi_bounds(panel(f)); r(b[0]), r(b[1]); }},
      {"walters::vortex::BoxWingDownwash::coordinate_at_psi", [=](Fuzz& f, Result& r) { r(fuzz_box(f).coordinate_at_psi(panel(f), f.d(0.7))); }},
      {"walters::vortex::BoxWingDownwash::induced_velocity_psi", [=](Fuzz& f, Result& r) { r(fuzz_box(f).induced_velocity_psi(panel(f), f.d(0.7), f.b())); }},
      {"walters::vortex::BoxWingDownwash::epsilon", [=](Fuzz& f, Result& r) { r(fuzz_box(f).epsilon(panel(f), f.d(0.5))); }},
      {"walters::vortex::BoxWingDownwash::chord", [=](Fuzz& f, Result& r) { r(fuzz_box(f).chord(panel(f), f.d(0.5))); }},
      {"walters::vortex::BoxWingDownwash::lift_per_span", [=](Fuzz& f, Result& r) { r(fuzz_box(f).lift_per_span(panel(f), f.d(0.002), f.d(100.0), f.d(3.0), f.d(0.0), f.d(0.5))); }},
      {"walters::vortex::BoxWingDownwash::moment_per_span", [=](Fuzz& f, Result& r) { r(fuzz_box(f).moment_per_span(panel(f), f.d(0.002), f.d(100.0), f.d(3.0), f.d(0.0), f.d(0.5))); }},
      {"walters::vortex::BoxWingDownwash::moment_integral", [=](Fuzz& f, Result& r) { r(fuzz_box(f).moment_integral(panel(f))); }, 20},
      {"walters::vortex::BoxWingDownwash::moment", [=](Fuzz& f, Result& r) { r(fuzz_box(f).moment(panel(f), f.d(0.002), f.d(100.0), f.d(3.0))); }, 20},
      {"walters::vortex::full_wing_distances", [](Fuzz& f, Result& r) { const auto d = vx::full_wing_distances(f.d(1.5), f.d(0.1)); r(d.d1), r(d.d2), r(d.d3), r(d.sin_phi), r(d.cos_phi); }},
      {"walters::vortex::full_wing_rates_printed", [](Fuzz& f, Result& r) { const auto p = vx::full_wing_rates_printed(f.d(0.1), f.d(1.5), f.d(0.1), f.d(1.0)); r(p.dabar), r(p.dtheta), r(p.dy), r(p.dz); }},
      {"walters::vortex::full_wing_rates", [](Fuzz& f, Result& r) { const auto p = vx::full_wing_rates(f.d(0.1), f.d(1.5), f.d(0.1), f.d(1.0)); r(p.dabar), r(p.dtheta), r(p.dy), r(p.dz); }},
      {"walters::vortex::full_wing_path", [](Fuzz& f, Result& r) { const auto p = vx::full_wing_path(f.d(0.01), {f.d(1.5), f.d(0.1)}, f.d(0.0), f.d(1.0), f.d(1e-8)); r(p.abar), r(p.theta); }, 15},
      {"walters::vortex::half_wing_image_speeds", [](Fuzz& f, Result& r) { const auto u = vx::half_wing_image_speeds(f.d(5.0), f.d(1.0), f.d(1.5), f.d(1.0)); r(u.u1), r(u.u2); }},
      {"walters::vortex::half_wing_slopes", [](Fuzz& f, Result& r) { const auto s = vx::half_wing_slopes(f.d(5.0), f.d(1.0), f.d(100.0), f.d(1.5), f.d(0.1), f.d(1.0)); r(s.dy_dx), r(s.dz_dx), r(s.da_dx), r(s.dtheta_dx); }},
      {"walters::vortex::nondimensional_strength", [](Fuzz& f, Result& r) { r(vx::nondimensional_strength(f.d(5.0), f.d(1.0), f.d(100.0))); }},
      {"walters::vortex::half_wing_theta_rate", [](Fuzz& f, Result& r) { r(vx::half_wing_theta_rate(f.d(0.1), f.d(1.5), f.d(0.0))); }},
      {"walters::vortex::half_wing_theta_closed_form", [](Fuzz& f, Result& r) { r(vx::half_wing_theta_closed_form(f.d(0.1), f.d(1.5), f.d(0.1), f.d(0.0), f.d(1.0))); }},
      {"walters::vortex::half_wing_theta_adaptive", [](Fuzz& f, Result& r) { r(vx::half_wing_theta_adaptive(f.d(0.1), f.d(1.5), f.d(0.1), f.d(0.0), f.d(1.0), f.d(1e-8))); }, 15},
      {"walters::vortex::induced_velocity", [](Fuzz& f, Result& r) {
         const std::array<vx::LineVortex, 2> v{{{f.d(1.0), f.d(0.0), f.d(1.0)}, {f.d(-1.0), f.d(0.0), f.d(-1.0)}}};
         const auto u = vx::induced_velocity(v, f.d(0.5), f.d(0.5), f.d(1.0)); r(u.v), r(u.w); }},
      {"walters::vortex::circle_images", [](Fuzz& f, Result& r) { const auto im = vx::circle_images({f.d(1.5), f.d(0.5), f.d(1.0)}, f.d(1.0)); for (const auto& v : im) r(v.y), r(v.z), r(v.circulation); }},
      {"walters::vortex::inverse_point_radius", [](Fuzz& f, Result& r) { r(vx::inverse_point_radius(f.d(1.0), f.d(2.0))); }},
      {"walters::vortex::run_vortex1", [=](Fuzz& f, Result& r) {
         vx::Vortex1Input in{f.d(1.0), f.d(10.0), f.d(100.0), f.d(1.5), f.d(0.1), f.d(0.0), f.d(10.0), std::min(f.i(20), 40)};
         const auto out = vx::run_vortex1(in, f.choose(2) == 0 ? vx::Vortex1Arithmetic::single_precision : vx::Vortex1Arithmetic::double_precision);
         for (const auto& row : out.computed) r(row.xbar), r(row.abar), r(row.theta);
         r(out.nu), r(out.step); }, 30},
      {"walters::vortex::vortex1_output_text", [=](Fuzz& f, Result&) {
         auto out = vx::run_vortex1(input);
         out.printed[0].xbar = f.d(out.printed[0].xbar);
         (void)vx::vortex1_output_text(out); }, 20},
      {"walters::vortex::fortran_e15_5", [](Fuzz& f, Result&) { (void)vx::fortran_e15_5(f.d(0.15289)); }},
      {"walters::vortex::semi_infinite_vortex_speed", [](Fuzz& f, Result& r) { r(vx::semi_infinite_vortex_speed(f.d(1.0), f.d(2.0), f.d(1.0))); }},
      {"walters::vortex::pair_downwash", [](Fuzz& f, Result& r) { r(vx::pair_downwash(f.d(1.0), f.d(2.0), f.d(1.0))); }},
      {"walters::vortex::pair_descent_slope", [](Fuzz& f, Result& r) { r(vx::pair_descent_slope(f.d(1.0), f.d(2.0), f.d(100.0), f.d(1.0))); }},
      {"walters::vortex::pair_descent", [](Fuzz& f, Result& r) { r(vx::pair_descent(f.d(1.0), f.d(2.0), f.d(100.0), f.d(1.0))); }},
  };
  return t;
}

} // namespace walters::args
