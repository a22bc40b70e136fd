// Eqs. (3.65)-(3.74): non-linear, small-angle and linear towed-vehicle equations, trim, G.
#include <boost/test/unit_test.hpp>

#include "expect_error.hpp"
#include "walters/towed/equations_of_motion.hpp"

#include <cmath>

BOOST_AUTO_TEST_SUITE(test_equations_of_motion)

namespace tw = walters::towed;
namespace tt = boost::test_tools;

namespace {
// Section 5.2.1 mass properties, with non-zero offsets where a test needs them.
tw::MassProperties body(double c1 = 0.0, double c2 = 0.0) { return {50.0, 25.0, 3.2, 1.6, c1, c2, 0.51}; }
const tw::Cable cable{993.8, 1.4};
} // namespace

BOOST_AUTO_TEST_CASE(trim_loads_hold_the_nonlinear_equations_in_equilibrium) {
  // Residual of (3.65)-(3.68) at the trim loads must vanish for any trim attitude.
  for (double th : {0.0, 0.05, -0.1})
    for (double c2 : {0.0, 0.3}) {
      const auto b = body(0.2, c2);
      const auto loads = tw::trim_loads(b, cable, 2742.0, th, 0.01);
      tw::State x;
      x << 100.0, 0.0, th, 0.0, 0.01, 0.0;
      const tw::State r = tw::nonlinear_rates(b, cable, 2742.0, x, loads);
      BOOST_TEST(r.norm() < 1e-12);
    }
}

BOOST_AUTO_TEST_CASE(accelerations_satisfy_both_moment_equations) {
  // Put the solved accelerations back into (3.67) and (3.68) (independent check of the
  // elimination that defines G).
  const auto b = body(0.2, 0.3);
  const double k = 1500.0, g = tw::standard_gravity;
  tw::State x;
  x << 98.0, 1.5, 0.02, 0.1, 0.03, -0.2;
  const tw::Loads l{-150.0, -1400.0, 12.0, -25.0};
  const tw::State r = tw::nonlinear_rates(b, cable, k, x, l);
  const double B1 = b.B_A + b.m_A * b.c1 * b.c3;
  const double res67 = b.B * r(3) - (l.M - b.c2 * cable.F * std::sin(x(2) + cable.gamma) + B1 * r(5));
  const double res68 = b.B_A * (r(3) - r(5)) - (l.M_A + k * x(4) + b.m_A * b.c3 * g);
  BOOST_TEST(std::abs(res67) < 1e-9);
  BOOST_TEST(std::abs(res68) < 1e-9);
  const double res66 = b.m * (r(1) - x(0) * x(3)) -
                       (l.Z + cable.F * std::sin(x(2) + cable.gamma) + b.m * g * std::cos(x(2)) + b.m_A * b.c3 * r(5));
  BOOST_TEST(std::abs(res66) < 1e-9);
}

BOOST_AUTO_TEST_CASE(small_angle_form_agrees_to_second_order) {
  // With c2 = 0 the two forms differ by O(theta^2): halving theta quarters the difference.
  const auto b = body();
  const tw::Loads l{-150.0, -1400.0, 0.0, -125.0};
  auto diff = [&](double th) {
    tw::State x;
    x << 100.0, 0.0, th, 0.0, 0.0, 0.0;
    return (tw::nonlinear_rates(b, cable, 2742.0, x, l) - tw::small_angle_rates(b, cable, 2742.0, x, l)).norm();
  };
  BOOST_TEST(diff(0.02) / diff(0.01) == 4.0, tt::tolerance(0.01));
}

BOOST_AUTO_TEST_CASE(pure_spring_mode_frequency) {
  // No aerodynamics: G = -B k delta / ((B - B1) B_A), so omega^2 = B k / ((B - B1) B_A),
  // = 1.25 k for B = 3.2, B_A = B1 = 1.6 (analytic).
  const double G = tw::deflection_acceleration(body(), 2000.0, 0.0, 0.0, 0.01);
  BOOST_TEST(G == -1.25 * 2000.0 * 0.01, tt::tolerance(1e-14));
  // With M: G = B_A M / ((B - B1) B_A) = M / (B - B1).
  BOOST_TEST(tw::deflection_acceleration(body(), 2000.0, 16.0, 0.0, 0.0) == 10.0, tt::tolerance(1e-14));
}

BOOST_AUTO_TEST_CASE(cable_from_lift_and_drag_round_trip) {
  const double m = 50.0, g = tw::standard_gravity;
  const tw::Cable c = tw::cable_from_lift_and_drag(1470.0, 168.0, m, g);
  BOOST_TEST(c.F * std::sin(c.gamma) + m * g == 1470.0, tt::tolerance(1e-13));
  BOOST_TEST(c.F * std::cos(c.gamma) == 168.0, tt::tolerance(1e-13));
}

BOOST_AUTO_TEST_CASE(linear_equations_are_the_perturbation_of_the_small_angle_form) {
  // (3.69)-(3.74) = small-angle equations minus trim, to first order, about theta0 = delta0 = 0.
  const auto b = body();
  const double k = 2742.0, g = tw::standard_gravity;
  const tw::Cable c = tw::cable_from_lift_and_drag(1470.0, 168.0, b.m, g);
  const tw::SteadyFlight f{100.0, 1470.0, 168.0};
  const tw::Loads trim = tw::trim_loads(b, c, k, 0.0, 0.0, g);
  tw::State dx;
  dx << 0.3, -0.2, 0.01, 0.05, 0.002, -0.01;
  const double eps = 1e-4;
  const tw::Loads dl{2.0, -5.0, 1.5, -0.7};
  tw::State x0;
  x0 << 100.0, 0, 0, 0, 0, 0;
  const tw::Loads l{trim.X + eps * dl.X, trim.Z + eps * dl.Z, trim.M + eps * dl.M, trim.M_A + eps * dl.M_A};
  const tw::State nl = (tw::small_angle_rates(b, c, k, x0 + eps * dx, l, g)) / eps;
  const tw::State lin = tw::linear_rates(b, f, k, dx, dl);
  BOOST_TEST((nl - lin).norm() < 1e-6 * lin.norm());
}

BOOST_AUTO_TEST_CASE(bad_input_names_equation_and_value) {
  tw::State x = tw::State::Zero();
  x(0) = 100.0;
  const tw::Loads l{};
  auto b = body();
  b.m = -50.0;
  WALTERS_CHECK_DOMAIN_ERROR(tw::nonlinear_rates(b, cable, 1.0, x, l), "Eq. (3.65)-(3.68)", "vehicle mass m", "-50");
  b = body();
  b.m_A = 0.0;
  WALTERS_CHECK_DOMAIN_ERROR(tw::nonlinear_rates(b, cable, 1.0, x, l), "Eq. (3.65)-(3.68)", "aft body mass m_A", "got 0");
  b = body();
  b.B = 0.0;
  WALTERS_CHECK_DOMAIN_ERROR(tw::small_angle_rates(b, cable, 1.0, x, l), "Eq. (3.65)-(3.68), small angle, c2 = 0", "pitch inertia B", "got 0");
  b = body();
  b.B_A = -1.6;
  WALTERS_CHECK_DOMAIN_ERROR(tw::deflection_acceleration(b, 1.0, 0, 0, 0), "Section 3.3.1 G", "aft body inertia B_A", "-1.6");
  WALTERS_CHECK_DOMAIN_ERROR(tw::nonlinear_rates(body(), cable, 0.0, x, l), "Eq. (3.65)-(3.68)", "spring stiffness k", "got 0");
  WALTERS_CHECK_DOMAIN_ERROR(tw::deflection_acceleration(body(), -5.0, 0, 0, 0), "Section 3.3.1 G", "spring stiffness k", "-5");
  const tw::SteadyFlight f{0.0, 1470.0, 168.0};
  WALTERS_CHECK_DOMAIN_ERROR(tw::linear_rates(body(), f, 1.0, x, l), "Eq. (3.69)-(3.74)", "trim speed u0", "got 0");
  b = body();
  b.B = 1.6; // B - B1 = 0 with c1 = 0
  WALTERS_CHECK_DOMAIN_ERROR(tw::deflection_acceleration(b, 1.0, 0, 0, 0), "Section 3.3.1 G", "B - B1", "B = 1.6", "B1 = 1.6");
  WALTERS_CHECK_DOMAIN_ERROR(tw::linear_rates(b, {100.0, 1470.0, 168.0}, 1.0, x, l), "Eq. (3.69)-(3.74)", "singular");
  WALTERS_CHECK_DOMAIN_ERROR(tw::net_aft_inertia({50, 25, 3.2, 0.0, 0, 0, 0.51}), "Eq. (3.67)", "B_A", "got 0");
  WALTERS_CHECK_DOMAIN_ERROR(tw::cable_from_lift_and_drag(1470.0, 0.0, 50.0), "Section 3.3.1 trim conditions", "steady drag D_v", "got 0");
}

BOOST_AUTO_TEST_SUITE_END()
