// The exercises of the derivation pages: every answer printed in derivations/*.md (the line
// "\anchor exercise_<id> <b>Answer.</b> ...") recomputed with the library, one case per
// exercise, named by its id; each number must agree to half a unit in its last printed digit.
#include <boost/test/unit_test.hpp>

#include "exercise_answers.hpp"
#include "maglev_magneplane.hpp"
#include "towed_vehicle_5_2_1.hpp"

#include "walters/aero/flap.hpp"
#include "walters/aero/lift_curve_slope.hpp"
#include "walters/aero/lifting_line.hpp"
#include "walters/aero/monoplane.hpp"
#include "walters/aero/planform.hpp"
#include "walters/aero/rectangular_lifting_line.hpp"
#include "walters/aero/nonplanar_lattice.hpp"
#include "walters/aero/vortex_lattice.hpp"
#include "walters/annular/lifting_line.hpp"
#include "walters/control/bryson.hpp"
#include "walters/control/kalman.hpp"
#include "walters/control/lqr.hpp"
#include "walters/control/lqr_margins.hpp"
#include "walters/maglev/maglev_state_space.hpp"
#include "walters/ride/comfort.hpp"
#include "walters/towed/modal_control.hpp"
#include "walters/vortex/box_wing_downwash.hpp"
#include "walters/vortex/half_wing_body.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>
#include <regex>
#include <string>

BOOST_AUTO_TEST_SUITE(exercises)

using walters_exercises::check_answer;
using Eigen::MatrixXd;
namespace aero = walters::aero;
namespace ctl = walters::control;
namespace tw = walters::towed;
namespace vehicle = walters_examples::towed_5_2_1;
constexpr double pi = std::numbers::pi;
constexpr double deg = pi / 180.0;

namespace {
MatrixXd m1(double v) { return MatrixXd::Constant(1, 1, v); }
} // namespace

// ---- derivations/lift_curve_slope.md
BOOST_AUTO_TEST_CASE(lift_curve_slope_ar1) {
  check_answer("lift_curve_slope_ar1", {aero::lift_curve_slope(1.0)});
}
BOOST_AUTO_TEST_CASE(lift_curve_slope_fphs_lift) {
  const double cla = aero::lift_curve_slope(1.75);
  check_answer("lift_curve_slope_fphs_lift", {aero::lift(0.0024, 492.0, 6.0 * 5.25, cla, 3.0 * deg)});
}

// ---- derivations/lifting_line_integrals.md
BOOST_AUTO_TEST_CASE(lifting_line_moment_integral) {
  check_answer("lifting_line_moment_integral", {aero::lift_moment_integral(5), aero::lift_moment_integral(9)});
}

// ---- derivations/lifting_line_stations.md
BOOST_AUTO_TEST_CASE(lifting_line_stations_square) {
  const auto two = aero::rectangular_wing_coefficients(1.0, 1.0, 2);
  const auto eight = aero::rectangular_wing_coefficients(1.0, 1.0, 8);
  check_answer("lifting_line_stations_square",
               {aero::rectangular_wing_lift_coefficient(two), aero::rectangular_wing_lift_coefficient(eight)});
}

// ---- derivations/flap_integrals.md
BOOST_AUTO_TEST_CASE(flap_section_quarter_chord) {
  check_answer("flap_section_quarter_chord", {aero::flap_effectiveness(0.25)});
}
BOOST_AUTO_TEST_CASE(flap_fvs_small_flap) {
  const auto c = aero::flap_integrals(1.5 / 10.2, 1.0 - 8.5 / 10.2);
  check_answer("flap_fvs_small_flap", {c.i1, c.i2, aero::strip_flap_effectiveness(1.5, 10.2, 8.5 / 10.2)});
}

// ---- derivations/vortex_paths.md
BOOST_AUTO_TEST_CASE(vortex_paths_strength) {
  const double nu = walters::vortex::nondimensional_strength(318.0, 5.0, 492.0);
  check_answer("vortex_paths_strength", {nu});
}
BOOST_AUTO_TEST_CASE(vortex_paths_travel) {
  const double nu = walters::vortex::nondimensional_strength(318.0, 5.0, 492.0);
  const double theta = walters::vortex::half_wing_theta_closed_form(nu, 7.46 / 5.0, 0.0, 0.0, 102.0 / 5.0);
  check_answer("vortex_paths_travel", {theta / deg});
}

// ---- derivations/annular_wing.md
BOOST_AUTO_TEST_CASE(annular_wing_slope_a3) {
  check_answer("annular_wing_slope_a3", {walters::annular::lifting_line_lift_curve_slope(3.0)});
}
BOOST_AUTO_TEST_CASE(annular_wing_induced_drag) {
  check_answer("annular_wing_induced_drag", {walters::annular::induced_drag_factor(2.6)});
}

// ---- derivations/table_5_1.md
BOOST_AUTO_TEST_CASE(table_5_1_half_wing) {
  const double S = aero::trapezoid_area(8.0, 4.0, 6.0);
  check_answer("table_5_1_half_wing",
               {S, aero::aspect_ratio(6.0, S, aero::Mounting::half_wing), aero::aspect_ratio(6.0, S, aero::Mounting::full_wing)});
}

// ---- derivations/table_5_1_lift_location.md
BOOST_AUTO_TEST_CASE(table_5_1_lift_location_ar2) {
  check_answer("table_5_1_lift_location_ar2",
               {aero::spanwise_lift_location(aero::rectangular_wing_coefficients(2.0, 1.0))});
}

// ---- derivations/vortex_lattice.md
BOOST_AUTO_TEST_CASE(vortex_lattice_fphs) {
  const auto r = aero::vortex_lattice(aero::unswept_quarter_chord_planform(6.0, 6.0, 5.25), 8, 16);
  check_answer("vortex_lattice_fphs", {r.lift_slope, aero::lift_curve_slope(1.75)});
}

// ---- derivations/box_wing_downwash.md
BOOST_AUTO_TEST_CASE(box_wing_downwash_slower) {
  check_answer("box_wing_downwash_slower", {walters::vortex::fvs_vortex_strength(400.0, 10.2, 8.5, 2.64, 3.0 * deg)});
}

// ---- derivations/towed_vehicle.md
BOOST_AUTO_TEST_CASE(towed_spring_mode) {
  // Pure spring mode of the (delta, nu) block without aerodynamics.
  const auto s = tw::towed_state_space(vehicle::body(), {100.0, 0.0, 0.0}, tw::StabilityDerivatives{}, 3000.0);
  const Eigen::Matrix2d blk = s.A.block<2, 2>(4, 4);
  check_answer("towed_spring_mode", {std::sqrt(blk.determinant()), s.A(3, 4)});
}
BOOST_AUTO_TEST_CASE(towed_unstable_root) {
  const Eigen::VectorXcd ev = vehicle::model().A.eigenvalues();
  double worst = -1e300;
  for (const auto& l : ev) worst = std::max(worst, l.real());
  check_answer("towed_unstable_root", {worst});
}

// ---- derivations/lqr.md
BOOST_AUTO_TEST_CASE(lqr_scalar) {
  const auto d = ctl::lqr(m1(1.0), m1(1.0), m1(3.0), m1(1.0));
  check_answer("lqr_scalar", {d.K(0, 0), d.G(0, 0), d.closed_loop_poles(0).real()});
}
BOOST_AUTO_TEST_CASE(lqr_double_integrator) {
  const MatrixXd a = (MatrixXd(2, 2) << 0, 1, 0, 0).finished(), b = (MatrixXd(2, 1) << 0, 1).finished();
  const MatrixXd q = (MatrixXd(2, 2) << 1, 0, 0, 0).finished();
  const auto d = ctl::lqr(a, b, q, m1(1.0));
  const auto p = d.closed_loop_poles(0);
  check_answer("lqr_double_integrator", {d.K(0, 0), d.K(0, 1), d.K(1, 1), p.real(), std::abs(p.imag())});
}
BOOST_AUTO_TEST_CASE(lqr_bryson_theta) {
  const Eigen::VectorXd y_max = Eigen::VectorXd::Constant(1, 1.0 * deg);
  check_answer("lqr_bryson_theta", {ctl::bryson_q(m1(1.0), y_max)(0, 0)});
}
BOOST_AUTO_TEST_CASE(lqr_towed_margins) {
  const tw::StateSpace plant = vehicle::model();
  const tw::BrysonMaxima mx = tw::nominal_bryson_maxima();
  Eigen::VectorXd x_max(6), u_max(1);
  x_max << mx.u, mx.w, mx.theta, mx.q, mx.delta, mx.nu;
  u_max << mx.eta;
  const auto w = ctl::bryson_weights(MatrixXd::Identity(6, 6), x_max, u_max, mx.rho);
  const MatrixXd A = plant.A, B = plant.B.col(0);
  const auto d = ctl::lqr(A, B, w.Q, w.R);
  const auto m = ctl::lqr_margins(A, B, d.G, w.R);
  check_answer("lqr_towed_margins", {m.channels[0].phase_margin_deg});
}

// ---- derivations/maglev_flexible_mode.md
BOOST_AUTO_TEST_CASE(maglev_rigid_frequencies) {
  const auto rigid = walters::maglev::linearise_longitudinal(walters_examples::magneplane(),
                                                             walters::maglev::MaglevModel::rigid, false);
  check_answer("maglev_rigid_frequencies", {std::sqrt(-rigid.A(1, 0)) / (2 * pi), std::sqrt(-rigid.A(3, 2)) / (2 * pi)});
}

// ---- derivations/robust_control.md
BOOST_AUTO_TEST_CASE(robust_scalar_kalman) {
  const auto f = ctl::kalman(m1(-1.0), m1(1.0), m1(1.0), m1(1.0), m1(1.0));
  check_answer("robust_scalar_kalman", {f.P(0, 0), f.estimator_poles(0).real()});
  BOOST_TEST(std::abs(f.L(0, 0) - f.P(0, 0)) < 1e-12); // L = P C^T V^-1 with C = V = 1
}

// ---- derivations/ride_quality.md
BOOST_AUTO_TEST_CASE(ride_total_value) {
  check_answer("ride_total_value", {walters::ride::iso2631_total_value(0.2, 0.1, 0.4)});
}

// ---- derivations/aero_models.md
BOOST_AUTO_TEST_CASE(aero_models_apvs_ratio) {
  const auto r = aero::vortex_lattice(aero::unswept_quarter_chord_planform(11.0, 8.5, 10.0), 8, 16);
  check_answer("aero_models_apvs_ratio", {r.lift_slope / aero::lift_curve_slope(r.aspect_ratio)});
}

// ---- derivations/nonplanar_lattice.md
BOOST_AUTO_TEST_CASE(nonplanar_lattice_square_end_plates) {
  using Vec = Eigen::Vector3d;
  const auto both = aero::StripSpacing::cosine_at_both_ends;
  std::vector<aero::LatticeSurface> s{{Vec(0, -0.5, 0), Vec(0, 0.5, 0), 1.0, 1.0, 4, 8, both}};
  const double bare = aero::nonplanar_lattice(s, Vec(0, 0, 1)).force.z();
  for (double y : {-0.5, 0.5}) s.push_back({Vec(0, y, -0.5), Vec(0, y, 0.5), 1.0, 1.0, 4, 8, both});
  const double plated = aero::nonplanar_lattice(s, Vec(0, 0, 1)).force.z();
  check_answer("nonplanar_lattice_square_end_plates", {bare, plated});
}

// ---- every derivation page
BOOST_AUTO_TEST_CASE(every_page_has_a_worked_example_and_checked_exercises) {
  // Each derivations/*.md shows a worked example (\snippet of tests/examples/example_NAME.cpp and
  // its output @example-output:NAME@) and at least one exercise; every exercise's answer is
  // checked by a check_answer("ID", ...) of this file.
  std::ifstream self(WALTERS_SOURCE_DIR "/tests/examples/exercises.cpp");
  const std::string checks((std::istreambuf_iterator<char>(self)), std::istreambuf_iterator<char>());
  int pages = 0, exercises = 0;
  for (const auto& entry : std::filesystem::directory_iterator(WALTERS_SOURCE_DIR "/derivations")) {
    if (entry.path().extension() != ".md") continue;
    ++pages;
    std::ifstream in(entry.path());
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::regex snippet(R"(\\snippet example_([a-z0-9_]+)\.cpp ([a-z0-9_]+))");
    std::smatch m;
    BOOST_TEST_REQUIRE(std::regex_search(text, m, snippet), entry.path().filename() << ": no worked example");
    BOOST_TEST(std::filesystem::exists(WALTERS_SOURCE_DIR "/tests/examples/example_" + m[1].str() + ".cpp"));
    BOOST_TEST(text.find("@example-output:" + m[1].str() + "@") != std::string::npos,
               entry.path().filename() << ": the output of example " << m[1] << " is not shown");
    const std::regex anchor(R"(\\anchor exercise_([a-z0-9_]+) )");
    int here = 0;
    for (auto it = std::sregex_iterator(text.begin(), text.end(), anchor); it != std::sregex_iterator(); ++it) {
      ++here;
      BOOST_TEST(checks.find("check_answer(\"" + (*it)[1].str() + "\"") != std::string::npos,
                 "exercise " << (*it)[1] << " has no check");
    }
    BOOST_TEST(here >= 1, entry.path().filename() << ": no exercise");
    exercises += here;
  }
  BOOST_TEST(pages >= 14);
  BOOST_TEST(exercises >= 20);
}

BOOST_AUTO_TEST_SUITE_END()
