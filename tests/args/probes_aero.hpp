#pragma once
// Probes and fuzz cases of walters::aero (Section 3.2.1 wings, flaps, vortex lattice).
#include "arg_probes.hpp"

#include "walters/aero/flap.hpp"
#include "walters/aero/lift_curve_slope.hpp"
#include "walters/aero/lifting_line.hpp"
#include "walters/aero/monoplane.hpp"
#include "walters/aero/nonplanar_lattice.hpp"
#include "walters/aero/planform.hpp"
#include "walters/aero/rectangular_lifting_line.hpp"
#include "walters/aero/vortex_lattice.hpp"

namespace walters::args {

inline Table aero_table() {
  namespace ae = walters::aero;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const auto good = [] { return ae::rectangular_wing_coefficients(6.0, 0.1); };
  const auto short_harmonics = [] {
    auto s = ae::rectangular_wing_coefficients(6.0, 0.1);
    s.harmonics.pop_back();
    return s;
  };
  const auto nan_coefficient = [=] {
    auto s = ae::rectangular_wing_coefficients(6.0, 0.1);
    s.coefficients(1) = nan;
    return s;
  };
  Table t{"aero", {}, {}};
  t.probes = {
      {"walters::aero::flap_effectiveness", "Eq. (3.35)", {"lambda_f", "got 0"}, [] { (void)ae::flap_effectiveness(0.0); }},
      {"walters::aero::flap_effectiveness", "Eq. (3.35)", {"lambda_f", "got nan"}, [=] { (void)ae::flap_effectiveness(nan); }},
      {"walters::aero::flap_taper_parameter", "Eq. (3.36)", {"taper ratio lambda", "got 1.5"}, [] { (void)ae::flap_taper_parameter(1.5); }},
      {"walters::aero::strip_flap_effectiveness", "Eq. (3.36)", {"flap chord c_f", "got -1"}, [] { (void)ae::strip_flap_effectiveness(-1.0, 6.0, 1.0); }},
      {"walters::aero::strip_flap_effectiveness", "Eq. (3.36)", {"root chord c_r", "got inf"}, [=] { (void)ae::strip_flap_effectiveness(1.0, inf, 1.0); }},
      {"walters::aero::strip_flap_effectiveness", "Eq. (3.36)", {"taper ratio lambda", "got 0"}, [] { (void)ae::strip_flap_effectiveness(1.0, 6.0, 0.0); }},
      {"walters::aero::flap_integrals", "Eq. (3.36)", {"k1", "got 1"}, [] { (void)ae::flap_integrals(1.0, 0.1); }},
      {"walters::aero::flap_integrals", "Eq. (3.36)", {"k2", "got nan"}, [=] { (void)ae::flap_integrals(0.3, nan); }},
      {"walters::aero::flap_integrals_closed_form", "Eq. (3.36)", {"1 - k2 > k1", "got k1 = 0.5, k2 = 0.6"}, [] { (void)ae::flap_integrals_closed_form(0.5, 0.6); }},
      {"walters::aero::flap_integrals_as_printed", "Eq. (3.36)", {"k2", "got 0"}, [] { (void)ae::flap_integrals_as_printed(0.3, 0.0); }},
      {"walters::aero::flap_integrals_as_printed", "Eq. (3.36)", {"upper limit x1", "k2 = -5"}, [] { (void)ae::flap_integrals_as_printed(0.3, -5.0); }},
      {"walters::aero::flap_effectiveness_from_integrals", "Eq. (3.36)", {"I_2", "got nan"}, [=] { (void)ae::flap_effectiveness_from_integrals({0.3, nan}); }},
      {"walters::aero::lift_curve_slope", "Eq. (3.1)", {"aspect ratio AR", "got -1"}, [] { (void)ae::lift_curve_slope(-1.0); }},
      {"walters::aero::lift_curve_slope", "Eq. (3.1)", {"m0", "got nan"}, [=] { (void)ae::lift_curve_slope(2.0, nan); }},
      {"walters::aero::lift", "Eq. (3.2)", {"density rho", "got 0"}, [] { (void)ae::lift(0.0, 10.0, 1.0, 2.0, 0.1); }},
      {"walters::aero::lift", "Eq. (3.2)", {"speed V", "got -1"}, [] { (void)ae::lift(1.2, -1.0, 1.0, 2.0, 0.1); }},
      {"walters::aero::lift", "Eq. (3.2)", {"alpha", "got inf"}, [=] { (void)ae::lift(1.2, 10.0, 1.0, 2.0, inf); }},
      {"walters::aero::lift", "Eq. (3.2)", {"lift", "overflow"}, [] { (void)ae::lift(1e300, 1e300, 1.0, 2.0, 0.1); }},
      {"walters::aero::lifting_line_stations", "Eq. (3.4)", {"number of stations N", "got 0"}, [] { (void)ae::lifting_line_stations(0); }},
      {"walters::aero::lifting_line_harmonics", "Eq. (3.4)", {"number of stations N", "got -1"}, [] { (void)ae::lifting_line_harmonics(-1); }},
      {"walters::aero::solve_collocation", "Eq. (3.5)", {"collocation matrix", "got 2 x 3"}, [] { (void)ae::solve_collocation(Eigen::MatrixXd::Identity(2, 3), Eigen::VectorXd::Ones(2), {1, 3}); }},
      {"walters::aero::solve_collocation", "Eq. (3.5)", {"collocation matrix(1,0)", "got nan"}, [=] { Eigen::MatrixXd m = Eigen::MatrixXd::Identity(2, 2); m(1, 0) = nan; (void)ae::solve_collocation(m, Eigen::VectorXd::Ones(2), {1, 3}); }},
      {"walters::aero::solve_collocation", "Eq. (3.5)", {"rhs(1)", "got inf"}, [=] { Eigen::VectorXd r = Eigen::VectorXd::Ones(2); r(1) = inf; (void)ae::solve_collocation(Eigen::MatrixXd::Identity(2, 2), r, {1, 3}); }},
      {"walters::aero::lift_moment_integral", "Eq. (3.6)", {"harmonic n", "got 2"}, [] { (void)ae::lift_moment_integral(2); }},
      {"walters::aero::spanwise_lift_location", "Eq. (3.9)", {"solution.harmonics", "got 3"}, [=] { (void)ae::spanwise_lift_location(short_harmonics()); }},
      {"walters::aero::spanwise_lift_location", "Eq. (3.9)", {"solution.coefficients(1)", "got nan"}, [=] { (void)ae::spanwise_lift_location(nan_coefficient()); }},
      {"walters::aero::spanwise_lift_location", "Eq. (3.9)", {"solution.coefficients", "got 0"}, [] { (void)ae::spanwise_lift_location(ae::CollocationSolution{}); }},
      {"walters::aero::trapezoid_chord", "Eq. (3.10)", {"phi", "got 2"}, [] { (void)ae::trapezoid_chord(2.0, 1.0, 0.5); }},
      {"walters::aero::trapezoid_chord", "Eq. (3.10)", {"root chord c_r", "got -1"}, [] { (void)ae::trapezoid_chord(0.5, -1.0, 0.5); }},
      {"walters::aero::trapezoid_semi_span", "Eq. (3.10)", {"aspect ratio AR", "got nan"}, [=] { (void)ae::trapezoid_semi_span(1.0, nan, 0.5); }},
      {"walters::aero::monoplane_mu", "Eq. (3.10)", {"taper ratio lambda", "got 0"}, [] { (void)ae::monoplane_mu(0.5, 4.0, 0.0); }},
      {"walters::aero::monoplane_matrix", "Eq. (3.12)", {"number of stations N", "got 0"}, [] { (void)ae::monoplane_matrix(4.0, 0.5, 0); }},
      {"walters::aero::monoplane_vector", "Eq. (3.12)", {"aspect ratio AR", "got 0"}, [] { (void)ae::monoplane_vector(0.0, 0.5); }},
      {"walters::aero::trapezoidal_wing_coefficients", "Eq. (3.13)", {"alpha", "got nan"}, [=] { (void)ae::trapezoidal_wing_coefficients(4.0, 0.5, nan); }},
      {"walters::aero::trapezoidal_wing_coefficients", "Eq. (3.12)", {"taper ratio lambda", "got 2"}, [] { (void)ae::trapezoidal_wing_coefficients(4.0, 2.0, 0.1); }},
      {"walters::aero::trapezoidal_wing_lift_coefficient", "Eq. (3.14)", {"aspect ratio AR", "got -2"}, [=] { (void)ae::trapezoidal_wing_lift_coefficient(-2.0, good()); }},
      {"walters::aero::trapezoidal_wing_lift_coefficient", "Eq. (3.14)", {"solution.coefficients(1)", "got nan"}, [=] { (void)ae::trapezoidal_wing_lift_coefficient(4.0, nan_coefficient()); }},
      {"walters::aero::trapezoidal_section_lift_coefficient", "Eq. (3.15)", {"solution.harmonics", "got 3"}, [=] { (void)ae::trapezoidal_section_lift_coefficient(0.5, 4.0, 0.5, short_harmonics()); }},
      {"walters::aero::trapezoidal_section_lift_coefficient", "Eq. (3.15)", {"phi", "got -1"}, [=] { (void)ae::trapezoidal_section_lift_coefficient(-1.0, 4.0, 0.5, good()); }},
      {"walters::aero::taper_integral", "Eq. (3.15)", {"harmonic n", "got 0"}, [] { (void)ae::taper_integral(0, 0.5); }},
      {"walters::aero::taper_integral", "Eq. (3.15)", {"taper ratio lambda", "got nan"}, [=] { (void)ae::taper_integral(1, nan); }},
      {"walters::aero::trapezoidal_wing_lift_location_as_printed", "Eq. (3.15)", {"solution.harmonics", "got 3"}, [=] { (void)ae::trapezoidal_wing_lift_location_as_printed(0.5, short_harmonics()); }},
      {"walters::aero::trapezoidal_wing_lift_location_as_printed", "Eq. (3.15)", {"taper ratio lambda", "got -1"}, [=] { (void)ae::trapezoidal_wing_lift_location_as_printed(-1.0, good()); }},
      {"walters::aero::trapezoid_area", "Table 5.1", {"tip chord c_t", "got 0"}, [] { (void)ae::trapezoid_area(1.0, 0.0, 2.0); }},
      {"walters::aero::trapezoid_area", "Table 5.1", {"span", "got nan"}, [=] { (void)ae::trapezoid_area(1.0, 1.0, nan); }},
      {"walters::aero::aspect_ratio", "Table 5.1", {"area S", "got -3"}, [] { (void)ae::aspect_ratio(2.0, -3.0, ae::Mounting::full_wing); }},
      {"walters::aero::rectangular_wing_matrix", "Eq. (3.4)", {"aspect ratio AR", "got 0"}, [] { (void)ae::rectangular_wing_matrix(0.0); }},
      {"walters::aero::rectangular_wing_matrix", "Eq. (3.4)", {"number of stations N", "got 0"}, [] { (void)ae::rectangular_wing_matrix(6.0, 0); }},
      {"walters::aero::rectangular_wing_coefficients", "Eq. (3.5)", {"alpha", "got inf"}, [=] { (void)ae::rectangular_wing_coefficients(6.0, inf); }},
      {"walters::aero::rectangular_wing_lift_coefficient", "Eq. (3.6)", {"solution.coefficients", "got 0"}, [] { (void)ae::rectangular_wing_lift_coefficient(ae::CollocationSolution{}); }},
      {"walters::aero::rectangular_wing_lift_coefficient", "Eq. (3.6)", {"solution.harmonics", "got 3"}, [=] { (void)ae::rectangular_wing_lift_coefficient(short_harmonics()); }},
      {"walters::aero::quarter_chord", "Eq. (3.8)", {"chord c", "got 0"}, [] { (void)ae::quarter_chord(0.0); }},
      {"walters::aero::rectangular_wing_lift_location", "Eq. (3.9)", {"semi-span s", "got nan"}, [=] { (void)ae::rectangular_wing_lift_location(nan, good()); }},
      {"walters::aero::rectangular_wing_lift_location", "Eq. (3.9)", {"solution.coefficients(1)", "got nan"}, [=] { (void)ae::rectangular_wing_lift_location(1.0, nan_coefficient()); }},
      {"walters::aero::unswept_quarter_chord_planform", "VLM", {"tip chord c_t", "got -1"}, [] { (void)ae::unswept_quarter_chord_planform(1.0, -1.0, 2.0); }},
      {"walters::aero::vortex_lattice", "VLM", {"chordwise panel count", "got 0"}, [] { (void)ae::vortex_lattice({1.0, 0.5, 2.0, 0.0}, 0, 4); }},
      {"walters::aero::vortex_lattice", "VLM", {"semi-span s", "got nan"}, [=] { (void)ae::vortex_lattice({1.0, 0.5, nan, 0.0}, 2, 4); }},
      {"walters::aero::vortex_lattice", "VLM", {"tip leading-edge offset", "got inf"}, [=] { (void)ae::vortex_lattice({1.0, 0.5, 2.0, inf}, 2, 4); }},
      {"walters::aero::nonplanar_lattice", "non-planar VLM", {"surfaces[0].tip_chord", "got -1"}, [] { (void)ae::nonplanar_lattice({{Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 1, 0), 1.0, -1.0, 2, 2}}, Eigen::Vector3d(0, 0, 1)); }},
      {"walters::aero::nonplanar_lattice", "non-planar VLM", {"surfaces[0].root_leading_edge", "got nan"}, [=] { (void)ae::nonplanar_lattice({{Eigen::Vector3d(nan, 0, 0), Eigen::Vector3d(0, 1, 0), 1.0, 1.0, 2, 2}}, Eigen::Vector3d(0, 0, 1)); }},
      {"walters::aero::nonplanar_lattice", "non-planar VLM", {"onset", "got inf"}, [=] { (void)ae::nonplanar_lattice({{Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 1, 0), 1.0, 1.0, 2, 2}}, Eigen::Vector3d(0, inf, 1)); }},
  };
  const auto fuzz_solution = [](Fuzz& f) {
    auto s = ae::rectangular_wing_coefficients(6.0, 0.1);
    s.coefficients = f.v(s.coefficients);
    if (f.i(1) != 1) s.harmonics.resize(static_cast<std::size_t>(std::max<Eigen::Index>(0, s.coefficients.size() - 1)), 1);
    return s;
  };
  const auto law = [](Fuzz& f) { return f.choose(2) == 0 ? ae::ChordLaw::corrected : ae::ChordLaw::as_printed; };
  const auto terms = [](Fuzz& f) { return f.choose(2) == 0 ? ae::SeriesTerms::all : ae::SeriesTerms::first_only; };
  t.fuzz = {
      {"walters::aero::flap_effectiveness", [](Fuzz& f, Result& r) { r(ae::flap_effectiveness(f.d(0.3))); }},
      {"walters::aero::flap_taper_parameter", [=](Fuzz& f, Result& r) { r(ae::flap_taper_parameter(f.d(0.6), law(f))); }},
      {"walters::aero::strip_flap_effectiveness", [=](Fuzz& f, Result& r) { r(ae::strip_flap_effectiveness(f.d(1.0), f.d(6.0), f.d(0.8), law(f))); }, 30},
      {"walters::aero::flap_integrals", [](Fuzz& f, Result& r) { const auto i = ae::flap_integrals(f.d(0.2), f.d(0.2)); r(i.i1), r(i.i2); }, 30},
      {"walters::aero::flap_integrals_closed_form", [](Fuzz& f, Result& r) { const auto i = ae::flap_integrals_closed_form(f.d(0.2), f.d(0.2)); r(i.i1), r(i.i2); }},
      {"walters::aero::flap_integrals_as_printed", [](Fuzz& f, Result& r) { const auto i = ae::flap_integrals_as_printed(f.d(0.2), f.d(-0.2)); r(i.i1), r(i.i2); }},
      {"walters::aero::flap_effectiveness_from_integrals", [](Fuzz& f, Result& r) { r(ae::flap_effectiveness_from_integrals({f.d(0.4), f.d(0.4)})); }},
      {"walters::aero::lift_curve_slope", [](Fuzz& f, Result& r) { r(ae::lift_curve_slope(f.d(1.75), f.d(6.28))); }},
      {"walters::aero::lift", [](Fuzz& f, Result& r) { r(ae::lift(f.d(1.2), f.d(30.0), f.d(2.0), f.d(2.4), f.d(0.05))); }},
      {"walters::aero::lifting_line_stations", [](Fuzz& f, Result& r) { r(ae::lifting_line_stations(f.i(4))); }},
      {"walters::aero::lifting_line_harmonics", [](Fuzz& f, Result&) { (void)ae::lifting_line_harmonics(f.i(4)); }},
      {"walters::aero::solve_collocation", [](Fuzz& f, Result& r) {
         const auto m = f.m(ae::rectangular_wing_matrix(6.0));
         const auto s = ae::solve_collocation(m, f.v(Eigen::VectorXd::Constant(4, 0.1)), ae::lifting_line_harmonics(4));
         r(s.coefficients); }},
      {"walters::aero::lift_moment_integral", [](Fuzz& f, Result& r) { r(ae::lift_moment_integral(f.i(3))); }},
      {"walters::aero::spanwise_lift_location", [=](Fuzz& f, Result& r) { r(ae::spanwise_lift_location(fuzz_solution(f), terms(f))); }},
      {"walters::aero::trapezoid_chord", [](Fuzz& f, Result& r) { r(ae::trapezoid_chord(f.d(0.5), f.d(1.0), f.d(0.5))); }},
      {"walters::aero::trapezoid_semi_span", [](Fuzz& f, Result& r) { r(ae::trapezoid_semi_span(f.d(1.0), f.d(4.0), f.d(0.5))); }},
      {"walters::aero::monoplane_mu", [](Fuzz& f, Result& r) { r(ae::monoplane_mu(f.d(0.5), f.d(4.0), f.d(0.5), f.d(6.28))); }},
      {"walters::aero::monoplane_matrix", [](Fuzz& f, Result& r) { r(ae::monoplane_matrix(f.d(4.0), f.d(0.5), f.i(4), f.d(6.28))); }},
      {"walters::aero::monoplane_vector", [](Fuzz& f, Result& r) { r(ae::monoplane_vector(f.d(4.0), f.d(0.5), f.i(4), f.d(6.28))); }},
      {"walters::aero::trapezoidal_wing_coefficients", [](Fuzz& f, Result& r) { r(ae::trapezoidal_wing_coefficients(f.d(4.0), f.d(0.5), f.d(0.1), f.i(4), f.d(6.28)).coefficients); }},
      {"walters::aero::trapezoidal_wing_lift_coefficient", [=](Fuzz& f, Result& r) { r(ae::trapezoidal_wing_lift_coefficient(f.d(4.0), fuzz_solution(f))); }},
      {"walters::aero::trapezoidal_section_lift_coefficient", [=](Fuzz& f, Result& r) { r(ae::trapezoidal_section_lift_coefficient(f.d(0.5), f.d(4.0), f.d(0.5), fuzz_solution(f))); }},
      {"walters::aero::taper_integral", [](Fuzz& f, Result& r) { r(ae::taper_integral(f.i(3), f.d(0.5))); }, 30},
      {"walters::aero::trapezoidal_wing_lift_location_as_printed", [=](Fuzz& f, Result& r) { r(ae::trapezoidal_wing_lift_location_as_printed(f.d(0.5), fuzz_solution(f), terms(f))); }, 20},
      {"walters::aero::trapezoid_area", [](Fuzz& f, Result& r) { r(ae::trapezoid_area(f.d(1.0), f.d(0.5), f.d(2.0))); }},
      {"walters::aero::aspect_ratio", [](Fuzz& f, Result& r) { r(ae::aspect_ratio(f.d(2.0), f.d(3.0), f.choose(2) == 0 ? ae::Mounting::full_wing : ae::Mounting::half_wing)); }},
      {"walters::aero::rectangular_wing_matrix", [](Fuzz& f, Result& r) { r(ae::rectangular_wing_matrix(f.d(6.0), f.i(4))); }},
      {"walters::aero::rectangular_wing_coefficients", [](Fuzz& f, Result& r) { r(ae::rectangular_wing_coefficients(f.d(6.0), f.d(0.1), f.i(4)).coefficients); }},
      {"walters::aero::rectangular_wing_lift_coefficient", [=](Fuzz& f, Result& r) { r(ae::rectangular_wing_lift_coefficient(fuzz_solution(f))); }},
      {"walters::aero::quarter_chord", [](Fuzz& f, Result& r) { r(ae::quarter_chord(f.d(1.0))); }},
      {"walters::aero::rectangular_wing_lift_location", [=](Fuzz& f, Result& r) { r(ae::rectangular_wing_lift_location(f.d(3.0), fuzz_solution(f), terms(f))); }},
      {"walters::aero::unswept_quarter_chord_planform", [](Fuzz& f, Result& r) {
         const auto p = ae::unswept_quarter_chord_planform(f.d(1.0), f.d(0.5), f.d(2.0));
         r(p.root_chord), r(p.tip_chord), r(p.semi_span), r(p.tip_leading_edge_offset); }},
      {"walters::aero::vortex_lattice", [](Fuzz& f, Result& r) {
         const ae::TrapezoidalPlanform p{f.d(1.0), f.d(0.5), f.d(2.0), f.d(0.2)};
         const auto v = ae::vortex_lattice(p, std::min(f.i(2), 3), std::min(f.i(4), 6), f.choose(2) == 0 ? ae::SpanwiseSpacing::cosine : ae::SpanwiseSpacing::uniform);
         r(v.lift_slope), r(v.spanwise_centre), r(v.chordwise_centre), r(v.aspect_ratio), r(v.strip_y), r(v.strip_loading); }, 20},
      {"walters::aero::nonplanar_lattice", [](Fuzz& f, Result& r) {
         const ae::LatticeSurface s{Eigen::Vector3d(f.d(0.0), f.d(0.0), f.d(0.0)), Eigen::Vector3d(f.d(0.2), f.d(2.0), f.d(0.5)), f.d(1.0), f.d(0.5), std::min(f.i(2), 3), std::min(f.i(4), 6)};
         const auto v = ae::nonplanar_lattice({s}, Eigen::Vector3d(f.d(0.0), f.d(0.0), f.d(1.0)));
         r(v.force), r(v.moment), r(v.circulation), r(v.surface_centre); }, 20},
  };
  return t;
}

} // namespace walters::args
