#pragma once
// Probes and fuzz cases of walters::annular (Section 3.2.2 ring wings).
#include "arg_probes.hpp"

#include "walters/annular/lifting_line.hpp"
#include "walters/annular/principal_value.hpp"
#include "walters/annular/strip_theory.hpp"
#include "walters/annular/trailing_vortex.hpp"
#include "walters/annular/twisted_lifting_line.hpp"
#include "walters/annular/vortex_ring_lattice.hpp"
#include "walters/annular/weissinger.hpp"

namespace walters::args {

inline Table annular_table() {
  namespace an = walters::annular;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const auto flat = [](double) { return 0.0; };
  const auto wing = [=] { return an::solve_twisted_wing(10.0, 1.0, 0.5, 0.1, flat, 3); };
  const an::TwistedWing unsolved{}; // never solved: speed, radius ... 0, no coefficients
  const auto with = [=](auto change) { auto w = wing(); change(w); return w; };
  Table t{"annular", {}, {}};
  t.probes = {
      {"walters::annular::aspect_ratio", "Eq. (3.59)", {"radius r", "got 0"}, [] { (void)an::aspect_ratio(0.0, 1.0); }},
      {"walters::annular::aspect_ratio", "Eq. (3.59)", {"chord c", "got nan"}, [=] { (void)an::aspect_ratio(1.0, nan); }},
      {"walters::annular::circulation_amplitude", "Eq. (3.58)", {"speed V", "got -1"}, [] { (void)an::circulation_amplitude(-1.0, 1.0, 0.5, 0.1); }},
      {"walters::annular::circulation_amplitude", "Eq. (3.58)", {"section slope m0", "got 0"}, [] { (void)an::circulation_amplitude(10.0, 1.0, 0.5, 0.1, 0.0); }},
      {"walters::annular::circulation", "Eq. (3.58)", {"polar angle theta", "got inf"}, [=] { (void)an::circulation(10.0, 1.0, 0.5, 0.1, inf); }},
      {"walters::annular::circulation", "Eq. (3.52)", {"wing.speed", "got 0"}, [=] { (void)an::circulation(unsolved, 0.3); }},
      {"walters::annular::lifting_line_lift_curve_slope", "Eq. (3.59)", {"aspect ratio AR", "got -4"}, [] { (void)an::lifting_line_lift_curve_slope(-4.0); }},
      {"walters::annular::lifting_line_lift_coefficient", "Eq. (3.59)", {"alpha", "got nan"}, [=] { (void)an::lifting_line_lift_coefficient(4.0, nan); }},
      {"walters::annular::lifting_line_induced_drag_coefficient", "Eq. (3.60)", {"section slope m0", "got -1"}, [] { (void)an::lifting_line_induced_drag_coefficient(4.0, 0.1, -1.0); }},
      {"walters::annular::induced_drag_factor", "Eq. (3.60)", {"aspect ratio AR", "got 0"}, [] { (void)an::induced_drag_factor(0.0); }},
      {"walters::annular::cot_kernel_principal_value", "Appendix A", {"singular point phi", "got nan"}, [=] { (void)an::cot_kernel_principal_value([](double x) { return std::cos(x); }, nan); }},
      {"walters::annular::cot_kernel_principal_value", "Appendix A", {"integrand f", "must be finite"}, [=] { (void)an::cot_kernel_principal_value([=](double) { return nan; }, 0.3); }},
      {"walters::annular::cot_kernel_principal_value_subtracted", "Appendix A", {"singular point phi", "got inf"}, [=] { (void)an::cot_kernel_principal_value_subtracted([](double x) { return std::cos(x); }, inf); }},
      {"walters::annular::cosine_cot_integral", "Eq. (3.48)", {"harmonic n", "got -1"}, [] { (void)an::cosine_cot_integral(-1, 0.3); }},
      {"walters::annular::cosine_cot_integral_closed_form", "Eq. (3.49)", {"singular point phi", "got nan"}, [=] { (void)an::cosine_cot_integral_closed_form(1, nan); }},
      {"walters::annular::sine_cot_integral", "Eq. (3.54)", {"harmonic m", "got -2"}, [] { (void)an::sine_cot_integral(-2, 0.3); }},
      {"walters::annular::sine_cot_integral_closed_form", "Eq. (3.54)", {"harmonic m", "got -1"}, [] { (void)an::sine_cot_integral_closed_form(-1, 0.3); }},
      {"walters::annular::strip_virtual_angle", "Eq. (3.37)", {"alpha", "got 2"}, [] { (void)an::strip_virtual_angle(2.0, 0.3); }},
      {"walters::annular::strip_virtual_angle", "Eq. (3.37)", {"strip angle theta", "got inf"}, [=] { (void)an::strip_virtual_angle(0.1, inf); }},
      {"walters::annular::strip_lift", "Eq. (3.37)", {"density rho", "got 0"}, [] { (void)an::strip_lift(0.0, 10.0, 1.0, 0.5, 0.1); }},
      {"walters::annular::strip_lift", "Eq. (3.37)", {"radius r", "got -1"}, [] { (void)an::strip_lift(1.2, 10.0, -1.0, 0.5, 0.1); }},
      {"walters::annular::lift_coefficient", "Eq. (3.38)", {"speed V", "got 0"}, [] { (void)an::lift_coefficient(10.0, 1.2, 0.0, 1.0, 0.5); }},
      {"walters::annular::lift_coefficient", "Eq. (3.59)", {"wing.a", "got 0"}, [=] { (void)an::lift_coefficient(with([](an::TwistedWing& w) { w.a.clear(); w.b.clear(); })); }},
      {"walters::annular::lift_coefficient", "Eq. (3.59)", {"wing.speed", "got 0"}, [=] { (void)an::lift_coefficient(with([](an::TwistedWing& w) { w.speed = 0.0; })); }},
      {"walters::annular::strip_lift_curve_slope", "Eq. (3.39)", {"section slope m0", "got nan"}, [=] { (void)an::strip_lift_curve_slope(nan); }},
      {"walters::annular::strip_lift_coefficient", "Eq. (3.39)", {"alpha", "got inf"}, [=] { (void)an::strip_lift_coefficient(inf); }},
      {"walters::annular::trailing_vortex_strength", "Eq. (3.61)", {"circulation amplitude A0", "got nan"}, [=] { (void)an::trailing_vortex_strength(nan); }},
      {"walters::annular::trailing_vortex_strength_by_quadrature", "Eq. (3.61)", {"wing.radius", "got 0"}, [=] { (void)an::trailing_vortex_strength_by_quadrature(with([](an::TwistedWing& w) { w.radius = 0.0; })); }},
      {"walters::annular::circulation_gradient_y", "Eq. (3.63)", {"lateral position y", "got 1"}, [] { (void)an::circulation_gradient_y(1.0, 1.0, 1.0); }},
      {"walters::annular::circulation_gradient_y", "Eq. (3.63)", {"radius r", "got -1"}, [] { (void)an::circulation_gradient_y(1.0, -1.0, 0.5); }},
      {"walters::annular::trailing_vortex_position_ratio_by_quadrature", "Eq. (3.62)", {"wing.speed", "got 0"}, [=] { (void)an::trailing_vortex_position_ratio_by_quadrature(unsolved); }},
      {"walters::annular::trailing_vortex_position_ratio_by_quadrature", "Eq. (3.62)", {"wing.radius", "got -1"}, [=] { (void)an::trailing_vortex_position_ratio_by_quadrature(with([](an::TwistedWing& w) { w.radius = -1.0; })); }},
      {"walters::annular::check_twist_symmetry", "Eq. (3.52)", {"alpha_T(pi - theta) = alpha_T(theta)", "got alpha_T("}, [] { an::check_twist_symmetry([](double th) { return 0.01 * std::cos(th); }); }},
      {"walters::annular::check_twist_symmetry", "Eq. (3.52)", {"twist alpha_T must be finite", "got alpha_T("}, [=] { an::check_twist_symmetry([=](double) { return nan; }); }},
      {"walters::annular::solve_twisted_wing", "Eq. (3.57)", {"speed V", "got 0"}, [=] { (void)an::solve_twisted_wing(0.0, 1.0, 0.5, 0.1, flat, 3); }},
      {"walters::annular::solve_twisted_wing", "Eq. (3.57)", {"number of terms N", "got 41"}, [=] { (void)an::solve_twisted_wing(10.0, 1.0, 0.5, 0.1, flat, 41); }},
      {"walters::annular::solve_twisted_wing", "Eq. (3.57)", {"alpha", "got nan"}, [=] { (void)an::solve_twisted_wing(10.0, 1.0, 0.5, nan, flat, 3); }},
      {"walters::annular::circulation_derivative", "Eq. (3.53)", {"wing.b", "got 2"}, [=] { (void)an::circulation_derivative(with([](an::TwistedWing& w) { w.b.pop_back(); }), 0.3); }},
      {"walters::annular::circulation_derivative", "Eq. (3.53)", {"polar angle theta", "got nan"}, [=] { (void)an::circulation_derivative(wing(), nan); }},
      {"walters::annular::induced_velocity", "Eq. (3.54)", {"wing.a[1]", "got nan"}, [=] { (void)an::induced_velocity(with([=](an::TwistedWing& w) { w.a[1] = nan; }), 0.3); }},
      {"walters::annular::induced_velocity", "Eq. (3.54)", {"station phi", "got inf"}, [=] { (void)an::induced_velocity(wing(), inf); }},
      {"walters::annular::induced_velocity_by_quadrature", "Eq. (3.42)", {"wing.speed", "got 0"}, [=] { (void)an::induced_velocity_by_quadrature(unsolved, 0.3); }},
      {"walters::annular::lift_coefficient_by_quadrature", "Eq. (3.59)", {"wing.chord", "got 0"}, [=] { (void)an::lift_coefficient_by_quadrature(with([](an::TwistedWing& w) { w.chord = 0.0; })); }},
      {"walters::annular::induced_drag_coefficient", "Eq. (3.60)", {"wing.radius", "got -1"}, [=] { (void)an::induced_drag_coefficient(with([](an::TwistedWing& w) { w.radius = -1.0; })); }},
      {"walters::annular::induced_drag_coefficient_by_quadrature", "Eq. (3.60)", {"wing.speed", "got 0"}, [=] { (void)an::induced_drag_coefficient_by_quadrature(unsolved); }},
      {"walters::annular::section_condition_residual", "Eq. (3.57) section condition", {"alpha", "got nan"}, [=] { (void)an::section_condition_residual(wing(), nan, flat); }},
      {"walters::annular::section_condition_residual", "Eq. (3.57) section condition", {"twist alpha_T must be finite", "got alpha_T("}, [=] { (void)an::section_condition_residual(wing(), 0.1, [=](double) { return nan; }); }},
      {"walters::annular::section_condition_residual", "Eq. (3.57) section condition", {"wing.m0", "got 0"}, [=] { (void)an::section_condition_residual(with([](an::TwistedWing& w) { w.m0 = 0.0; }), 0.1, flat); }},
      {"walters::annular::solve_vortex_ring_lattice", "Section 3.2.2", {"aspect ratio AR", "got nan"}, [=] { (void)an::solve_vortex_ring_lattice(nan, 1, 8); }},
      {"walters::annular::solve_vortex_ring_lattice", "Section 3.2.2", {"circumferential panels", "got 4"}, [] { (void)an::solve_vortex_ring_lattice(2.0, 1, 4); }},
      {"walters::annular::solve_vortex_ring_lattice", "Section 3.2.2", {"circumferential", "got 1 x 10"}, [] { (void)an::solve_vortex_ring_lattice(2.0, 1, 10); }},
      {"walters::annular::equivalent_aspect_ratio", "Section 3.2.2", {"aspect ratio AR", "got 0"}, [] { (void)an::equivalent_aspect_ratio(0.0); }},
      {"walters::annular::elliptic_lift_curve_slope", "Section 3.2.2", {"elliptic aspect ratio AR_n", "got -1"}, [] { (void)an::elliptic_lift_curve_slope(-1.0); }},
      {"walters::annular::alternate_lift_curve_slope", "Section 3.2.2", {"aspect ratio AR", "got inf"}, [=] { (void)an::alternate_lift_curve_slope(inf); }},
      {"walters::annular::alternate_lift_coefficient", "Section 3.2.2", {"alpha", "got nan"}, [=] { (void)an::alternate_lift_coefficient(2.0, nan); }},
  };
  const auto fuzz_wing = [](Fuzz& f) {
    an::TwistedWing w = an::solve_twisted_wing(10.0, 1.0, 0.5, 0.1, [](double) { return 0.0; }, 3);
    w.speed = f.d(w.speed);
    w.radius = f.d(w.radius);
    w.chord = f.d(w.chord);
    w.m0 = f.d(w.m0);
    w.a[static_cast<std::size_t>(f.choose(3))] = f.d(w.a[0]);
    const int cut = f.choose(4);
    if (cut == 1) w.b.pop_back();
    if (cut == 2) w.a.clear();
    return w;
  };
  const auto twist = [](Fuzz& f) {
    const double c = f.d(0.01);
    return std::function<double(double)>([c](double th) { return c * std::cos(2.0 * th); });
  };
  const auto method = [](Fuzz& f) { return static_cast<an::TwistedWingMethod>(f.choose(3)); };
  t.fuzz = {
      {"walters::annular::aspect_ratio", [](Fuzz& f, Result& r) { r(an::aspect_ratio(f.d(1.0), f.d(0.5))); }},
      {"walters::annular::circulation_amplitude", [](Fuzz& f, Result& r) { r(an::circulation_amplitude(f.d(10.0), f.d(1.0), f.d(0.5), f.d(0.1), f.d(6.28))); }},
      {"walters::annular::circulation", [=](Fuzz& f, Result& r) {
         r(an::circulation(f.d(10.0), f.d(1.0), f.d(0.5), f.d(0.1), f.d(0.3), f.d(6.28)));
         r(an::circulation(fuzz_wing(f), f.d(0.3))); }},
      {"walters::annular::lifting_line_lift_curve_slope", [](Fuzz& f, Result& r) { r(an::lifting_line_lift_curve_slope(f.d(4.0), f.d(6.28))); }},
      {"walters::annular::lifting_line_lift_coefficient", [](Fuzz& f, Result& r) { r(an::lifting_line_lift_coefficient(f.d(4.0), f.d(0.1), f.d(6.28))); }},
      {"walters::annular::lifting_line_induced_drag_coefficient", [](Fuzz& f, Result& r) { r(an::lifting_line_induced_drag_coefficient(f.d(4.0), f.d(0.1), f.d(6.28))); }},
      {"walters::annular::induced_drag_factor", [](Fuzz& f, Result& r) { r(an::induced_drag_factor(f.d(4.0))); }},
      {"walters::annular::cot_kernel_principal_value", [](Fuzz& f, Result& r) { const double a = f.d(1.0); r(an::cot_kernel_principal_value([a](double x) { return a * std::cos(x); }, f.d(0.3))); }, 20},
      {"walters::annular::cot_kernel_principal_value_subtracted", [](Fuzz& f, Result& r) { const double a = f.d(1.0); r(an::cot_kernel_principal_value_subtracted([a](double x) { return a * std::cos(x); }, f.d(0.3))); }, 10},
      {"walters::annular::cosine_cot_integral", [](Fuzz& f, Result& r) { r(an::cosine_cot_integral(f.i(3), f.d(0.3))); }, 20},
      {"walters::annular::cosine_cot_integral_closed_form", [](Fuzz& f, Result& r) { r(an::cosine_cot_integral_closed_form(f.i(3), f.d(0.3))); }},
      {"walters::annular::sine_cot_integral", [](Fuzz& f, Result& r) { r(an::sine_cot_integral(f.i(2), f.d(0.3))); }, 20},
      {"walters::annular::sine_cot_integral_closed_form", [](Fuzz& f, Result& r) { r(an::sine_cot_integral_closed_form(f.i(2), f.d(0.3))); }},
      {"walters::annular::strip_virtual_angle", [](Fuzz& f, Result& r) { r(an::strip_virtual_angle(f.d(0.1), f.d(0.3))); }},
      {"walters::annular::strip_lift", [](Fuzz& f, Result& r) { r(an::strip_lift(f.d(1.2), f.d(10.0), f.d(1.0), f.d(0.5), f.d(0.1), f.d(6.28))); }},
      {"walters::annular::lift_coefficient", [=](Fuzz& f, Result& r) {
         r(an::lift_coefficient(f.d(10.0), f.d(1.2), f.d(10.0), f.d(1.0), f.d(0.5)));
         r(an::lift_coefficient(fuzz_wing(f))); }},
      {"walters::annular::strip_lift_curve_slope", [](Fuzz& f, Result& r) { r(an::strip_lift_curve_slope(f.d(6.28))); }},
      {"walters::annular::strip_lift_coefficient", [](Fuzz& f, Result& r) { r(an::strip_lift_coefficient(f.d(0.1), f.d(6.28))); }},
      {"walters::annular::trailing_vortex_strength", [](Fuzz& f, Result& r) { r(an::trailing_vortex_strength(f.d(1.0))); }},
      {"walters::annular::trailing_vortex_strength_by_quadrature", [=](Fuzz& f, Result& r) { r(an::trailing_vortex_strength_by_quadrature(fuzz_wing(f))); }, 20},
      {"walters::annular::circulation_gradient_y", [](Fuzz& f, Result& r) { r(an::circulation_gradient_y(f.d(1.0), f.d(1.0), f.d(0.5))); }},
      {"walters::annular::trailing_vortex_position_ratio_by_quadrature", [=](Fuzz& f, Result& r) { r(an::trailing_vortex_position_ratio_by_quadrature(fuzz_wing(f))); }, 10},
      {"walters::annular::check_twist_symmetry", [=](Fuzz& f, Result&) { an::check_twist_symmetry(twist(f)); }},
      {"walters::annular::solve_twisted_wing", [=](Fuzz& f, Result& r) {
         const auto w = an::solve_twisted_wing(f.d(10.0), f.d(1.0), f.d(0.5), f.d(0.1), twist(f), std::min(f.i(2), 3), method(f), f.d(6.28));
         r(w.a), r(w.b); }, 15},
      {"walters::annular::circulation_derivative", [=](Fuzz& f, Result& r) { r(an::circulation_derivative(fuzz_wing(f), f.d(0.3))); }},
      {"walters::annular::induced_velocity", [=](Fuzz& f, Result& r) { r(an::induced_velocity(fuzz_wing(f), f.d(0.3))); }},
      {"walters::annular::induced_velocity_by_quadrature", [=](Fuzz& f, Result& r) { r(an::induced_velocity_by_quadrature(fuzz_wing(f), f.d(0.3))); }, 15},
      {"walters::annular::lift_coefficient_by_quadrature", [=](Fuzz& f, Result& r) { r(an::lift_coefficient_by_quadrature(fuzz_wing(f))); }, 20},
      {"walters::annular::induced_drag_coefficient", [=](Fuzz& f, Result& r) { r(an::induced_drag_coefficient(fuzz_wing(f))); }},
      {"walters::annular::induced_drag_coefficient_by_quadrature", [=](Fuzz& f, Result& r) { r(an::induced_drag_coefficient_by_quadrature(fuzz_wing(f))); }, 20},
      {"walters::annular::section_condition_residual", [=](Fuzz& f, Result& r) { r(an::section_condition_residual(fuzz_wing(f), f.d(0.1), twist(f))); }, 20},
      {"walters::annular::solve_vortex_ring_lattice", [](Fuzz& f, Result& r) {
         const auto s = an::solve_vortex_ring_lattice(f.d(2.0), std::min(f.i(1), 2), std::min(f.i(8), 12));
         r(s.lift_curve_slope), r(s.side_to_lift_ratio), r(s.induced_drag_factor), r(s.chordwise_centre); }, 10},
      {"walters::annular::equivalent_aspect_ratio", [](Fuzz& f, Result& r) { r(an::equivalent_aspect_ratio(f.d(2.0))); }},
      {"walters::annular::elliptic_lift_curve_slope", [](Fuzz& f, Result& r) { r(an::elliptic_lift_curve_slope(f.d(2.0))); }},
      {"walters::annular::alternate_lift_curve_slope", [](Fuzz& f, Result& r) { r(an::alternate_lift_curve_slope(f.d(2.0))); }},
      {"walters::annular::alternate_lift_coefficient", [](Fuzz& f, Result& r) { r(an::alternate_lift_coefficient(f.d(2.0), f.d(0.1))); }},
  };
  return t;
}

} // namespace walters::args
