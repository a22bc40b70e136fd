// Section 5.1.1: control-angle mixing of the Magneplane surfaces and the surface comparison.
#include <boost/test/unit_test.hpp>

#include "expect_error.hpp"
#include "walters/maglev/control_mixing.hpp"
#include "walters/maglev/surface_comparison.hpp"

#include <Eigen/QR>

#include <limits>

BOOST_AUTO_TEST_SUITE(test_control_mixing)

namespace mg = walters::maglev;
namespace tt = boost::test_tools;

BOOST_AUTO_TEST_CASE(printed_inverse_is_the_least_squares_left_inverse) {
  const auto m = mg::surface_from_control_matrix();
  const auto n = mg::control_from_surface_matrix();
  // Left inverse: N M = I (exact in binary, all entries are multiples of 1/4).
  BOOST_TEST((n * m - Eigen::Matrix<double, 5, 5>::Identity()).cwiseAbs().maxCoeff() == 0.0);
  // Independent method: Moore-Penrose pseudo-inverse by complete orthogonal decomposition.
  const Eigen::MatrixXd pinv = Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd>(m).pseudoInverse();
  BOOST_TEST((pinv - n).cwiseAbs().maxCoeff() < 1e-15);
}

BOOST_AUTO_TEST_CASE(round_trip_and_named_angles) {
  Eigen::Matrix<double, 5, 1> c;
  c << 0.01, -0.02, 0.03, 0.004, -0.005;
  const auto a = mg::surface_angles(c);
  // alpha_1 = alpha_y + alpha_ya; alpha_6 = alpha_z - alpha_p (Section 5.1.1).
  BOOST_TEST(a(0) == c(mg::alpha_y) + c(mg::alpha_ya), tt::tolerance(1e-15));
  BOOST_TEST(a(5) == c(mg::alpha_z) - c(mg::alpha_p), tt::tolerance(1e-15));
  BOOST_TEST((mg::control_angles(a) - c).cwiseAbs().maxCoeff() < 1e-17);
}

BOOST_AUTO_TEST_CASE(lumped_and_surface_contributions_by_hand) {
  // q = 0.5 * 2 * 1^2 = 1, S_w = C_La = alpha = 1: contributions equal the mixing shares.
  const mg::LumpedAeroModel unit{2.0, 1.0, 1.0, 10.0, 3.0, 1.0};
  const auto fphs = mg::lumped_surface_contribution(unit, 2, 1.0);
  BOOST_TEST(fphs.force == 0.25);                  // alpha_z share of alpha_2
  BOOST_TEST(fphs.moment == 10.0 * 0.25 + 3.0 * 0.5); // pitch share 1/4, roll share 1/2
  const auto ahs = mg::lumped_surface_contribution(unit, 6, 1.0);
  BOOST_TEST(ahs.force == 0.5);
  BOOST_TEST(ahs.moment == -10.0 * 0.5);
  const auto apvs = mg::lumped_surface_contribution(unit, 4, 1.0);
  BOOST_TEST(apvs.force == 0.25);   // Y share of alpha_4
  BOOST_TEST(apvs.moment == -2.5);  // yaw share -1/4
  // Real surface: F = q S C_La alpha = 1 * 2 * 3 * 0.5 = 3; FSHS moment 0.5 F (l1 - l2).
  const auto real = mg::surface_contribution(2.0, 1.0, 2.0, 3.0, 50.0, 2.0, -1, 0.5);
  BOOST_TEST(real.force == 3.0);
  BOOST_TEST(real.moment == 0.5 * 3.0 * 48.0);
  BOOST_TEST(mg::surface_contribution(2.0, 1.0, 2.0, 3.0, 50.0, 2.0, 0, 0.5).moment == 150.0);
}

BOOST_AUTO_TEST_CASE(rejects_bad_input) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Eigen::Matrix<double, 5, 1> c = Eigen::Matrix<double, 5, 1>::Zero();
  c(2) = nan;
  WALTERS_CHECK_DOMAIN_ERROR(mg::surface_angles(c), "Section 5.1.1", "control angle", "got nan");
  const mg::LumpedAeroModel ok{0.0024, 492.2, 21.53, 164.04, 3.28, 4.0};
  WALTERS_CHECK_DOMAIN_ERROR(mg::lumped_surface_contribution(ok, 7, 0.017), "Section 5.1.1", "surface number", "got 7");
  WALTERS_CHECK_DOMAIN_ERROR(mg::lumped_surface_contribution({-1.0, 1, 1, 1, 1, 1}, 1, 0.017), "Section 5.1.1", "density", "got -1");
  WALTERS_CHECK_DOMAIN_ERROR(mg::surface_contribution(1, 1, 0.0, 1, 1, 1, 0, 0.1), "Section 5.1.1", "area S", "got 0");
  WALTERS_CHECK_DOMAIN_ERROR(mg::surface_contribution(1, 1, 1, 1, 1, 1, 2, 0.1), "Section 5.1.1", "roll_sign", "got 2");
}

BOOST_AUTO_TEST_SUITE_END()
