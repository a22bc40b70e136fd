// Trapezoidal-wing monoplane equation, Eqs. (3.11)-(3.12): the collocation matrix B and vector C.
#include <boost/test/unit_test.hpp>

#include "expect_error.hpp"
#include "walters/aero/monoplane.hpp"
#include "walters/aero/rectangular_lifting_line.hpp"

#include <cmath>
#include <numbers>

BOOST_AUTO_TEST_SUITE(test_monoplane)

namespace aero = walters::aero;
namespace tt = boost::test_tools;
constexpr double pi = std::numbers::pi;

BOOST_AUTO_TEST_CASE(untapered_matrix_is_the_rectangular_one_times_sin_phi) {
  // Independent: at lambda = 1, mu = m0/(4 AR) = pi/(2 AR) (m0 = 2 pi), so
  // B_jn = (n pi/(2 AR) + sin phi_j) sin n phi_j = sin phi_j * D_jn of Eq. (3.5).
  for (double ar : {1.0, 1.75, 4.0}) {
    const Eigen::MatrixXd b = aero::monoplane_matrix(ar, 1.0, 4);
    const Eigen::MatrixXd d = aero::rectangular_wing_matrix(ar, 4);
    const auto phi = aero::lifting_line_stations(4);
    BOOST_TEST_REQUIRE(b.rows() == 4);
    BOOST_TEST_REQUIRE(b.cols() == 4);
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 4; ++k)
        BOOST_TEST(b(j, k) == std::sin(phi[static_cast<std::size_t>(j)]) * d(j, k), tt::tolerance(1e-13));
  }
}

BOOST_AUTO_TEST_CASE(tapered_entry_by_hand) {
  // Hand value, AR = 2, lambda = 0.5, N = 4, station phi_2 = pi/4, harmonic n = 3:
  // mu = 2 pi/(2 * 1.5 * 2) [1 - 0.5 cos(pi/4)] = (pi/3)(1 - sqrt(2)/4);
  // B = (3 mu + sin(pi/4)) sin(3 pi/4); C = mu sin(pi/4).
  const double mu = pi / 3.0 * (1.0 - std::sqrt(2.0) / 4.0);
  const double s = std::sqrt(0.5);
  const Eigen::MatrixXd b = aero::monoplane_matrix(2.0, 0.5, 4);
  BOOST_TEST(b(1, 1) == (3.0 * mu + s) * s, tt::tolerance(1e-14));
  const Eigen::VectorXd c = aero::monoplane_vector(2.0, 0.5, 4);
  BOOST_TEST_REQUIRE(c.size() == 4);
  BOOST_TEST(c(1) == mu * s, tt::tolerance(1e-14));
  // At the root station phi = pi/2: mu = pi/3 (cos = 0), C = pi/3.
  BOOST_TEST(c(3) == pi / 3.0, tt::tolerance(1e-14));
}

BOOST_AUTO_TEST_CASE(coefficients_of_eq_3_13_solve_the_system) {
  // The solution of Eq. (3.13) satisfies B A = C alpha (consistency of the three functions).
  const double alpha = 0.05;
  const auto sol = aero::trapezoidal_wing_coefficients(2.0513, 0.7727, alpha, 4);
  const Eigen::MatrixXd b = aero::monoplane_matrix(2.0513, 0.7727, 4);
  const Eigen::VectorXd c = aero::monoplane_vector(2.0513, 0.7727, 4);
  const Eigen::VectorXd residual = b * sol.coefficients - c * alpha;
  BOOST_TEST(residual.norm() < 1e-14);
}

BOOST_AUTO_TEST_CASE(rejects_bad_geometry) {
  WALTERS_CHECK_DOMAIN_ERROR(aero::monoplane_matrix(0.0, 0.5, 4), "Eq. (3.12)", "0");
  WALTERS_CHECK_DOMAIN_ERROR(aero::monoplane_matrix(2.0, 1.5, 4), "Eq. (3.12)", "1.5");
  WALTERS_CHECK_DOMAIN_ERROR(aero::monoplane_vector(2.0, 0.5, 0), "Eq. (3.12)", "0");
}

BOOST_AUTO_TEST_SUITE_END()
