// Numerical checks of the steps of derivations/towed_vehicle.md.
#include <boost/test/unit_test.hpp>

#include "walters/towed/towed_state_space.hpp"

#include <Eigen/Dense>

#include <cmath>
#include <random>

BOOST_AUTO_TEST_SUITE(check_towed_vehicle)

namespace tw = walters::towed;
namespace tt = boost::test_tools;

BOOST_AUTO_TEST_CASE(elimination_of_the_two_moment_equations) {
  // [B -B1; B_A -B_A] (theta_dd, delta_dd) = (P, Q) solved by LU equals the closed form G.
  const tw::MassProperties b{50.0, 25.0, 3.2, 1.7, 0.3, 0.0, 0.51}; // B1 = 1.7 + 25 (0.3)(0.51)
  const double B1 = tw::net_aft_inertia(b), k = 1234.0, M = 17.0, MA = -9.0, de = 0.02;
  Eigen::Matrix2d S;
  S << b.B, -B1, b.B_A, -b.B_A;
  const Eigen::Vector2d x = S.partialPivLu().solve(Eigen::Vector2d(M, MA + k * de));
  BOOST_TEST(x(1) == tw::deflection_acceleration(b, k, M, MA, de), tt::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(a45_and_a46_for_half_inertias) {
  // B_A = B1 = B/2, M_Adelta = M_delta, M_Anu = M_nu: a45 = -k/B_A and a46 = 0 whatever the
  // aerodynamic derivatives (random draws).
  const tw::MassProperties b{50.0, 25.0, 3.2, 1.6, 0.0, 0.0, 0.51};
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> u(-5000.0, 5000.0);
  for (int n = 0; n < 20; ++n) {
    tw::StabilityDerivatives d;
    d.M_w = u(gen); d.M_q = u(gen); d.M_delta = u(gen); d.M_nu = u(gen); d.M_Aw = u(gen); d.M_Aq = u(gen);
    d.M_Adelta = d.M_delta;
    d.M_Anu = d.M_nu;
    const double k = 1000.0 + std::abs(u(gen));
    const auto s = tw::towed_state_space(b, {100.0, 1470.0, 168.0}, d, k);
    BOOST_TEST(s.A(3, 4) == -k / b.B_A, tt::tolerance(1e-9));
    BOOST_TEST(std::abs(s.A(3, 5)) < 1e-9 * std::abs(d.M_nu) + 1e-12);
  }
}

BOOST_AUTO_TEST_CASE(pure_spring_mode) {
  // No aerodynamics: the (delta, nu) block has omega^2 = B k / ((B - B1) B_A) = 1.25 k.
  const tw::MassProperties b{50.0, 25.0, 3.2, 1.6, 0.0, 0.0, 0.51};
  for (double k : {1000.0, 2000.0, 2742.0, 4000.0}) {
    const auto s = tw::towed_state_space(b, {100.0, 0.0, 0.0}, tw::StabilityDerivatives{}, k);
    const Eigen::Matrix2d blk = s.A.block<2, 2>(4, 4);
    // Eigenvalues of a 2x2 block from its trace and determinant (closed form).
    const double tr = blk.trace(), det = blk.determinant();
    const double im = std::sqrt(std::max(0.0, det - 0.25 * tr * tr));
    BOOST_TEST(im == std::sqrt(1.25 * k), tt::tolerance(1e-12));
  }
}

BOOST_AUTO_TEST_SUITE_END()
