// Section 3.3.1 stability and control derivatives of the towed vehicle.
#include <boost/test/unit_test.hpp>

#include "expect_error.hpp"
#include "walters/towed/derivatives.hpp"

#include <cmath>
#include <numbers>

BOOST_AUTO_TEST_SUITE(test_derivatives)

namespace tw = walters::towed;
namespace tt = boost::test_tools;

namespace {
const tw::RingWingGeometry geometry{0.32, 0.25, 0.76, 0.52, 0.40, 0.76}; // Section 5.2.1
const tw::FlightCondition flight{1.0, 100.0, 1470.0, 0.02};
} // namespace

BOOST_AUTO_TEST_CASE(section_5_2_1_geometry_by_an_independent_script) {
  // Expected values: an independent Python evaluation of the Section 3.3.1 formulas with the
  // ring slope pi^2 A/(pi/2 + A) of Eq. (3.59) (double precision, not using this library).
  const auto a = tw::stability_derivatives(geometry, flight, -0.6495);
  const double m = 50.0, B = 3.2;
  const auto tol = tt::tolerance(1e-9);
  BOOST_TEST(a.C_Lv == 0.7067307692307693, tol);
  BOOST_TEST(a.slope_vehicle == 8.505051226591096, tol);
  BOOST_TEST(a.C_Dv == 0.08114835509488733, tol);
  BOOST_TEST(a.D_v == 168.78857859736564, tol);
  BOOST_TEST(a.drag_slope == 1.4717624168815002, tol);
  BOOST_TEST(a.d.X_u / m == -0.06751543143894626, tol);
  BOOST_TEST(a.d.X_w / m == -0.3182531654227041, tol);
  BOOST_TEST(a.d.Z_u / m == -0.588, tol);
  BOOST_TEST(a.d.Z_w / m == -3.5718590259813694, tol);
  BOOST_TEST(a.d.Z_delta / m == 255.94546661600154, tol);
  BOOST_TEST(a.d.M_w / B == -18.772095261940358, tol);
  BOOST_TEST(a.d.M_q / B == -31.931364325113613, tol);
  BOOST_TEST(a.d.M_delta / B == 3039.352416065018, tol);
  BOOST_TEST(a.d.M_nu / B == 23.09907836209414, tol);
  BOOST_TEST(a.d.M_Aw / B == -30.393524160650184, tol);
  BOOST_TEST(a.d.M_Aq / B == -23.09907836209414, tol);
  BOOST_TEST(a.d.M_eta / B == 670.2064327658225, tol);
  BOOST_TEST(a.d.M_Adelta == a.d.M_delta);
  BOOST_TEST(a.d.M_Anu == a.d.M_nu);
  BOOST_TEST(a.d.M_Axi == -a.d.M_xi);
  // M_xi = -q S l dCm/dxi = 5000 (0.416)(0.76)(0.6495) (hand).
  BOOST_TEST(a.d.M_xi == 5000.0 * 0.416 * 0.76 * 0.6495, tol);
}

BOOST_AUTO_TEST_CASE(thin_aerofoil_flap_moment_closed_forms) {
  // -(1/2) sin(th)(1 - cos th), cos th = 2E - 1: E = 1/4 -> -3 sqrt(3)/8; E = 1/2 -> -1/2.
  BOOST_TEST(tw::thin_aerofoil_flap_moment_slope(0.25) == -3.0 * std::sqrt(3.0) / 8.0, tt::tolerance(1e-14));
  BOOST_TEST(tw::thin_aerofoil_flap_moment_slope(0.5) == -0.5, tt::tolerance(1e-14));
}

BOOST_AUTO_TEST_CASE(drag_polar_slope_is_its_derivative) {
  // d/dalpha [C_D0 + K C_L^2] = 2 K C_L C_La: compare with a central difference in alpha.
  const double K = tw::polar_induced_drag_factor(2.6), cla = 8.5, cl0 = 0.7, h = 1e-6;
  const double fd = (tw::vehicle_drag_coefficient(0.02, cl0 + cla * h, K) -
                     tw::vehicle_drag_coefficient(0.02, cl0 - cla * h, K)) / (2 * h);
  BOOST_TEST(tw::drag_curve_slope(cl0, cla, K) == fd, tt::tolerance(1e-7));
  BOOST_TEST(tw::control_surface_slope(2.0) == std::numbers::pi, tt::tolerance(1e-14));
}

BOOST_AUTO_TEST_CASE(perturbation_loads_are_linear) {
  tw::StabilityDerivatives d;
  d.X_u = 1; d.X_w = 2; d.Z_u = 3; d.Z_w = 4; d.Z_delta = 5; d.M_w = 6; d.M_q = 7; d.M_delta = 8;
  d.M_nu = 9; d.M_eta = 10; d.M_xi = 11; d.M_Aw = 12; d.M_Aq = 13; d.M_Adelta = 14; d.M_Anu = 15; d.M_Axi = 16;
  tw::State x;
  x << 1, 2, 3, 4, 5, 6;
  const auto l = tw::perturbation_loads(d, x, 7, 8);
  BOOST_TEST(l.X == 1 + 4);
  BOOST_TEST(l.Z == 3 + 8 + 25);
  BOOST_TEST(l.M == 12 + 28 + 40 + 54 + 70 + 88);
  BOOST_TEST(l.M_A == 24 + 52 + 70 + 90 + 128);
}

BOOST_AUTO_TEST_CASE(bad_input_names_section_and_value) {
  const char* eq = "Section 3.3.1 derivatives";
  WALTERS_CHECK_DOMAIN_ERROR(tw::vehicle_lift_coefficient(1470.0, 1.0, 0.0, 0.42), eq, "speed U0", "got 0");
  WALTERS_CHECK_DOMAIN_ERROR(tw::vehicle_lift_coefficient(1470.0, -1.0, 100.0, 0.42), eq, "density rho", "-1");
  auto g = geometry;
  g.c = 0.0;
  WALTERS_CHECK_DOMAIN_ERROR(tw::stability_derivatives(g, flight, -0.65), eq, "aft chord c", "got 0");
  auto f = flight;
  f.u0 = -100.0;
  WALTERS_CHECK_DOMAIN_ERROR(tw::stability_derivatives(geometry, f, -0.65), eq, "speed U0", "-100");
  WALTERS_CHECK_DOMAIN_ERROR(tw::thin_aerofoil_flap_moment_slope(1.0), eq, "flap-chord ratio E", "got 1");
  WALTERS_CHECK_DOMAIN_ERROR(tw::control_surface_slope(0.0), eq, "A_c", "got 0");
}

BOOST_AUTO_TEST_SUITE_END()
