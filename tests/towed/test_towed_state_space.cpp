// Eq. (3.75): A, B, L of the towed vehicle; numerical linearisation; spring stiffness.
#include <boost/test/unit_test.hpp>

#include "expect_error.hpp"
#include "walters/towed/spring_stiffness.hpp"
#include "towed_printed_derivatives.hpp"
#include "walters/towed/towed_state_space.hpp"

#include <cmath>

BOOST_AUTO_TEST_SUITE(test_towed_state_space)

namespace tw = walters::towed;
namespace tt = boost::test_tools;

namespace {
const tw::MassProperties body = towed_printed_body;
const tw::SteadyFlight flight = towed_printed_flight;
tw::StabilityDerivatives printed() { return towed_printed_derivatives(); }
} // namespace

BOOST_AUTO_TEST_CASE(assembly_reproduces_hand_values) {
  // Hand evaluation of the a_ij with Delta = (3.2 - 1.6) 1.6 = 2.56:
  // a62 = (1.6(-61.44) - 3.2(-99.2))/2.56 = 85.6, a22 = -3.6 + 0.255 (85.6) = 18.228,
  // a65 = (1.6 (9920) - 3.2 (9920 + 2742))/2.56 = -9627.5, a45 = -2k/B = -1713.75,
  // b41 = M_eta/(B - B1) = 1352, b62 = (1.6 + 3.2) 1052.8 / 2.56 = 1974.
  const auto s = tw::towed_state_space(body, flight, printed(), 2742.0);
  const auto tol = tt::tolerance(1e-12);
  BOOST_TEST(s.A(5, 1) == 85.6, tol);
  BOOST_TEST(s.A(1, 1) == 18.228, tol);
  BOOST_TEST(s.A(5, 4) == -9627.5, tol);
  BOOST_TEST(s.A(3, 4) == -1713.75, tol);
  BOOST_TEST(std::abs(s.A(3, 5)) < 1e-12);
  BOOST_TEST(s.B(3, 0) == 1352.0, tol);
  BOOST_TEST(s.B(5, 1) == 1974.0, tol);
  BOOST_TEST(s.L(1) == -3.6, tol);
  BOOST_TEST(s.L(3) == -19.2, tol);
}

BOOST_AUTO_TEST_CASE(a_ij_agree_with_the_linear_equations) {
  // Column j of A is linear_rates() at the unit state e_j (with the loads of the derivatives).
  const auto d = printed();
  const auto s = tw::towed_state_space(body, flight, d, 2000.0);
  for (int j = 0; j < 6; ++j) {
    tw::State e = tw::State::Zero();
    e(j) = 1.0;
    const tw::State col = tw::linear_rates(body, flight, 2000.0, e, tw::perturbation_loads(d, e, 0, 0));
    BOOST_TEST((col - s.A.col(j)).norm() <= 1e-10 * (1.0 + col.norm()));
  }
  for (int j = 0; j < 2; ++j) {
    const tw::State col = tw::linear_rates(body, flight, 2000.0, tw::State::Zero(),
                                           tw::perturbation_loads(d, tw::State::Zero(), j == 0, j == 1));
    BOOST_TEST((col - s.B.col(j)).norm() <= 1e-10 * col.norm());
  }
}

BOOST_AUTO_TEST_CASE(numerical_linearisation_matches_the_hand_linearisation) {
  const auto d = printed();
  const double g = tw::standard_gravity;
  const tw::Cable c = tw::cable_from_lift_and_drag(flight.L_v, flight.D_v, body.m, g);
  const auto hand = tw::towed_state_space(body, flight, d, 2742.0);
  const auto num = tw::numerical_linearisation(body, c, 2742.0, d, 100.0, 0.0, 0.0);
  BOOST_TEST((num.A - hand.A).norm() < 1e-6 * hand.A.norm());
  BOOST_TEST((num.B - hand.B).norm() < 1e-6 * hand.B.norm());
  BOOST_TEST((num.L - hand.L).norm() < 1e-6 * hand.L.norm());
  // Relative-wind gust: w_F acts like w on every aerodynamic term, so L equals the w column of
  // A without its kinematic part (column 2 of A has none).
  const auto rel = tw::numerical_linearisation(body, c, 2742.0, d, 100.0, 0.0, 0.0, tw::GustModel::relative_wind);
  BOOST_TEST((rel.L - hand.A.col(1)).norm() < 1e-6 * hand.A.col(1).norm());
}

BOOST_AUTO_TEST_CASE(spring_stiffness_and_short_period) {
  BOOST_TEST(tw::spring_stiffness(41.4, 1.6) == 2742.336, tt::tolerance(1e-14));
  // Block matrix with known eigenvalues -1 +- 3i and -0.5, -2.
  Eigen::Matrix4d A = Eigen::Matrix4d::Zero();
  A(0, 0) = -0.5;
  A(1, 1) = -2.0;
  A(2, 2) = -1.0; A(2, 3) = 3.0; A(3, 2) = -3.0; A(3, 3) = -1.0;
  const auto lam = tw::short_period_eigenvalue(A);
  BOOST_TEST(lam.real() == -1.0, tt::tolerance(1e-12));
  BOOST_TEST(lam.imag() == 3.0, tt::tolerance(1e-12));
  // The rigid-body matrix keeps only the rigid terms.
  const auto R = tw::rigid_body_matrix(body, flight, printed());
  BOOST_TEST(R(1, 1) == -3.6, tt::tolerance(1e-14));
  BOOST_TEST(R(1, 3) == 100.0);
  BOOST_TEST(R(3, 1) == -19.2, tt::tolerance(1e-14));
}

BOOST_AUTO_TEST_CASE(bad_input_names_equation_and_value) {
  WALTERS_CHECK_DOMAIN_ERROR(tw::towed_state_space(body, flight, printed(), 0.0), "Eq. (3.75)", "spring stiffness k", "got 0");
  WALTERS_CHECK_DOMAIN_ERROR(tw::towed_state_space(body, {-1.0, 1470.0, 168.0}, printed(), 1.0), "Eq. (3.75)", "trim speed u0", "-1");
  auto b = body;
  b.B = b.B_A;
  WALTERS_CHECK_DOMAIN_ERROR(tw::towed_state_space(b, flight, printed(), 1.0), "Eq. (3.75)", "B - B1", "singular");
  b = body;
  b.m = 0.0;
  WALTERS_CHECK_DOMAIN_ERROR(tw::towed_state_space(b, flight, printed(), 1.0), "Eq. (3.75)", "vehicle mass m", "got 0");
  WALTERS_CHECK_DOMAIN_ERROR(tw::spring_stiffness(0.0, 1.6), "Section 5.2.1 spring stiffness", "omega_s", "got 0");
  WALTERS_CHECK_DOMAIN_ERROR(tw::spring_stiffness(40.0, -1.6), "Section 5.2.1 spring stiffness", "B_A", "-1.6");
  WALTERS_CHECK_DOMAIN_ERROR(tw::short_period_eigenvalue(Eigen::Matrix4d::Identity()), "Section 5.2.1 spring stiffness", "no oscillatory mode");
}

BOOST_AUTO_TEST_SUITE_END()
