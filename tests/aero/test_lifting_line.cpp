// Lifting-line analyses of Section 3.2.1: rectangular wing (3.3)-(3.9), trapezoidal wing
// (3.10)-(3.15), the collocation solve with its least-squares fall-back.
#include <boost/test/unit_test.hpp>

#include "expect_error.hpp"
#include "walters/aero/monoplane.hpp"
#include "walters/aero/rectangular_lifting_line.hpp"

#include <boost/math/quadrature/gauss_kronrod.hpp>

#include <cmath>
#include <limits>
#include <numbers>

BOOST_AUTO_TEST_SUITE(test_lifting_line)

namespace aero = walters::aero;
namespace tt = boost::test_tools;
constexpr double pi = std::numbers::pi;

BOOST_AUTO_TEST_CASE(stations_and_harmonics_of_the_thesis) {
  // Section 3.2.1: theta = pi/8, pi/4, 3pi/8, pi/2 and n = 1, 3, 5, 7.
  const auto t = aero::lifting_line_stations(4);
  BOOST_TEST_REQUIRE(t.size() == 4u);
  for (int j = 0; j < 4; ++j) BOOST_TEST(t[static_cast<std::size_t>(j)] == (j + 1) * pi / 8, tt::tolerance(1e-15));
  const auto n = aero::lifting_line_harmonics(4);
  BOOST_TEST((n == std::vector<int>{1, 3, 5, 7}));
}

BOOST_AUTO_TEST_CASE(rectangular_matrix_entries) {
  // D_jn = (1 + n pi / (2 AR sin theta_j)) sin(n theta_j); hand value at AR = 2, j = 4
  // (theta = pi/2), n = 3: (1 + 3 pi/4) * sin(3 pi/2) = -(1 + 3 pi / 4).
  const Eigen::MatrixXd d = aero::rectangular_wing_matrix(2.0, 4);
  BOOST_TEST(d(3, 1) == -(1.0 + 3.0 * pi / 4.0), tt::tolerance(1e-14));
  BOOST_TEST(d(0, 0) == (1.0 + pi / (4.0 * std::sin(pi / 8))) * std::sin(pi / 8), tt::tolerance(1e-14));
}

BOOST_AUTO_TEST_CASE(moment_integrals_match_quadrature) {
  // Eq. (3.6) coefficients 1/3, 1/5, -1/21, 1/45, and the general odd n against Gauss-Kronrod.
  BOOST_TEST(aero::lift_moment_integral(1) == 1.0 / 3.0, tt::tolerance(1e-15));
  BOOST_TEST(aero::lift_moment_integral(3) == 1.0 / 5.0, tt::tolerance(1e-15));
  BOOST_TEST(aero::lift_moment_integral(5) == -1.0 / 21.0, tt::tolerance(1e-15));
  BOOST_TEST(aero::lift_moment_integral(7) == 1.0 / 45.0, tt::tolerance(1e-15));
  for (int n = 1; n <= 41; n += 2) {
    const double q = boost::math::quadrature::gauss_kronrod<double, 61>::integrate(
        [n](double t) { return std::sin(n * t) * std::cos(t) * std::sin(t); }, 0.0, pi / 2, 15, 1e-14);
    BOOST_TEST(aero::lift_moment_integral(n) == q, tt::tolerance(1e-10));
  }
}

BOOST_AUTO_TEST_CASE(first_term_location_is_four_over_three_pi) {
  // Elliptic loading: y0/s = 4/(3 pi) = 0.4244 whatever the coefficients (Section 3.2.1).
  const auto sol = aero::rectangular_wing_coefficients(1.75, 0.1);
  BOOST_TEST(aero::spanwise_lift_location(sol, aero::SeriesTerms::first_only) == 4.0 / (3.0 * pi),
             tt::tolerance(1e-14));
  BOOST_TEST(aero::rectangular_wing_lift_location(5.25, sol, aero::SeriesTerms::first_only) ==
                 5.25 * 4.0 / (3.0 * pi), tt::tolerance(1e-14));
  BOOST_TEST(aero::quarter_chord(6.0) == 1.5);
}

BOOST_AUTO_TEST_CASE(rectangular_solution_satisfies_the_wing_equation) {
  // Eq. (3.3) holds at every station; A scales with alpha; C_L = pi^2 A1 / 2.
  const double ar = 1.75, alpha = 0.05;
  const auto sol = aero::rectangular_wing_coefficients(ar, alpha);
  BOOST_TEST(!sol.least_squares);
  BOOST_TEST(sol.rank == 4);
  for (double t : aero::lifting_line_stations(4)) {
    double lhs = 0.0;
    for (std::size_t k = 0; k < 4; ++k) {
      const int n = sol.harmonics[k];
      const double a = sol.coefficients[static_cast<Eigen::Index>(k)];
      lhs += a * std::sin(n * t) + 2.0 * pi / (4.0 * ar) * n * a * std::sin(n * t) / std::sin(t);
    }
    BOOST_TEST(lhs == alpha, tt::tolerance(1e-13));
  }
  BOOST_TEST(aero::rectangular_wing_lift_coefficient(sol) == pi * pi / 2 * sol.coefficients[0]);
}

BOOST_AUTO_TEST_CASE(monoplane_at_unit_taper_matches_rectangular_wing) {
  // With lambda = 1, mu = pi/(2 AR) and A_mono = mu A_rect: identical C_L and y0/s
  // (two independent normalisations of the same lifting-line problem).
  for (double ar : {1.0, 1.75, 6.0}) {
    for (int n : {4, 8}) {
      const auto rect = aero::rectangular_wing_coefficients(ar, 1.0, n);
      const auto mono = aero::trapezoidal_wing_coefficients(ar, 1.0, 1.0, n);
      BOOST_TEST(aero::trapezoidal_wing_lift_coefficient(ar, mono) ==
                     aero::rectangular_wing_lift_coefficient(rect), tt::tolerance(1e-12));
      BOOST_TEST(aero::spanwise_lift_location(mono) == aero::spanwise_lift_location(rect), tt::tolerance(1e-12));
      // At lambda = 1 the printed (3.15) reduces to (3.9): I_n(1) = J_n.
      BOOST_TEST(aero::trapezoidal_wing_lift_location_as_printed(1.0, mono) ==
                     aero::spanwise_lift_location(rect), tt::tolerance(1e-10));
    }
  }
}

BOOST_AUTO_TEST_CASE(monoplane_pieces) {
  // mu = m0 c / (8 s) with s = c_r AR (1 + lambda) / 4 and the chord law.
  const double cr = 11.0, lam = 8.5 / 11.0, ar = 2.0 * 10.0 * 10.0 / 97.5;
  const double s = aero::trapezoid_semi_span(cr, ar, lam);
  BOOST_TEST(s == 10.0, tt::tolerance(1e-14));
  BOOST_TEST(aero::trapezoid_chord(0.0, cr, lam) == 8.5, tt::tolerance(1e-14));
  BOOST_TEST(aero::trapezoid_chord(pi / 2, cr, lam) == 11.0, tt::tolerance(1e-14));
  const double phi = 0.7;
  BOOST_TEST(aero::monoplane_mu(phi, ar, lam) == 2 * pi * aero::trapezoid_chord(phi, cr, lam) / (8 * s),
             tt::tolerance(1e-14));
  // Sectional C_l integrates (chord-weighted) to C_L: int_0^1 c C_l deta / c_mean = C_L.
  const auto sol = aero::trapezoidal_wing_coefficients(ar, lam, 1.0, 8);
  const double cl_int = boost::math::quadrature::gauss_kronrod<double, 61>::integrate(
      [&](double p) {
        return aero::trapezoidal_section_lift_coefficient(p, ar, lam, sol) *
               aero::trapezoid_chord(p, cr, lam) * std::sin(p);
      }, 0.0, pi / 2, 15, 1e-12);
  BOOST_TEST(cl_int / (97.5 / 10.0) == aero::trapezoidal_wing_lift_coefficient(ar, sol), tt::tolerance(1e-10));
  // I_n(lambda) against an independent tanh-sinh-free check: composite Simpson, 20000 intervals.
  double simpson = 0.0;
  const int m = 20000;
  const auto f = [lam](double p) { return std::sin(p) * std::sin(3 * p) * std::cos(p) / (1 + (lam - 1) * std::cos(p)); };
  for (int i = 0; i <= m; ++i) simpson += (i == 0 || i == m ? 1 : (i % 2 ? 4 : 2)) * f(i * pi / 2 / m);
  simpson *= pi / 2 / m / 3;
  BOOST_TEST(aero::taper_integral(3, lam) == simpson, tt::tolerance(1e-11));
}

BOOST_AUTO_TEST_CASE(least_squares_fallback_on_a_singular_matrix) {
  // A rank-1 2 x 2 system with a consistent right-hand side: the minimum-norm solution of
  // [1 1; 1 1] a = [2; 2] is a = [1; 1].
  Eigen::MatrixXd m(2, 2);
  m << 1, 1, 1, 1;
  const auto sol = aero::solve_collocation(m, Eigen::Vector2d(2, 2), {1, 3});
  BOOST_TEST(sol.least_squares);
  BOOST_TEST(sol.rank == 1);
  BOOST_TEST(sol.coefficients[0] == 1.0, tt::tolerance(1e-12));
  BOOST_TEST(sol.coefficients[1] == 1.0, tt::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(rejects_bad_input) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  WALTERS_CHECK_DOMAIN_ERROR(aero::lifting_line_stations(0), "Eq. (3.4)", "stations", "got 0");
  WALTERS_CHECK_DOMAIN_ERROR(aero::rectangular_wing_matrix(-1.0), "Eq. (3.4)", "aspect ratio", "got -1");
  WALTERS_CHECK_DOMAIN_ERROR(aero::rectangular_wing_coefficients(0.0, 0.1), "Eq. (3.4)", "AR", "got 0");
  WALTERS_CHECK_DOMAIN_ERROR(aero::rectangular_wing_coefficients(2.0, nan), "Eq. (3.5)", "alpha", "got nan");
  WALTERS_CHECK_DOMAIN_ERROR(aero::rectangular_wing_coefficients(2.0, 0.1, -2), "Eq. (3.4)", "stations", "got -2");
  WALTERS_CHECK_DOMAIN_ERROR(aero::trapezoidal_wing_coefficients(2.0, 1.5, 0.1), "Eq. (3.12)", "taper", "got 1.5");
  WALTERS_CHECK_DOMAIN_ERROR(aero::trapezoidal_wing_coefficients(2.0, 0.0, 0.1), "Eq. (3.12)", "taper", "got 0");
  WALTERS_CHECK_DOMAIN_ERROR(aero::trapezoidal_wing_coefficients(-2.0, 0.5, 0.1), "Eq. (3.12)", "AR", "got -2");
  WALTERS_CHECK_DOMAIN_ERROR(aero::trapezoidal_wing_coefficients(2.0, 0.5, 0.1, 0), "Eq. (3.12)", "stations", "got 0");
  WALTERS_CHECK_DOMAIN_ERROR(aero::taper_integral(1, -0.2), "Eq. (3.15)", "taper", "got -0.2");
  WALTERS_CHECK_DOMAIN_ERROR(aero::monoplane_mu(2.0, 2.0, 0.5), "Eq. (3.10)", "phi", "got 2");
  WALTERS_CHECK_DOMAIN_ERROR(aero::lift_moment_integral(2), "Eq. (3.6)", "odd", "got 2");
  WALTERS_CHECK_DOMAIN_ERROR(aero::quarter_chord(0.0), "Eq. (3.8)", "chord", "got 0");
  Eigen::MatrixXd m(2, 3);
  m.setOnes();
  WALTERS_CHECK_DOMAIN_ERROR(aero::solve_collocation(m, Eigen::Vector2d(1, 1), {1, 3}), "Eq. (3.5)", "square", "2 x 3");
}

BOOST_AUTO_TEST_SUITE_END()
