// Checks of derivations/lifting_line_stations.md: the station-convergence table (values to the
// printed digits) and the conditioning of the collocation matrices.
#include <boost/test/unit_test.hpp>

#include "walters/aero/monoplane.hpp"
#include "walters/aero/rectangular_lifting_line.hpp"

#include <cmath>

BOOST_AUTO_TEST_SUITE(check_lifting_line_stations)

namespace aero = walters::aero;

namespace {
bool near(double got, double quoted, double half_unit) { return std::abs(got - quoted) <= half_unit; }
} // namespace

BOOST_AUTO_TEST_CASE(table_of_the_page) {
  struct Row { int n; double cl_r, y_r, cl_t, y_t, y_t315; };
  const Row rows[] = {{1, 2.6006, 0.42441, 2.9869, 0.42441, 0.43590}, {2, 2.8278, 0.43493, 3.1218, 0.43012, 0.44237},
                      {3, 2.8379, 0.43682, 3.1204, 0.43346, 0.44634}, {4, 2.8394, 0.43699, 3.1175, 0.43397, 0.44694},
                      {8, 2.8400, 0.43706, 3.1137, 0.43433, 0.44735}, {16, 2.8401, 0.43706, 3.1126, 0.43440, 0.44742},
                      {64, 2.8401, 0.43706, 3.1122, 0.43442, 0.44744}};
  const double ar_t = 2.0 * 10.0 * 10.0 / 97.5, lam = 8.5 / 11.0;
  for (const auto& r : rows) {
    const auto rect = aero::rectangular_wing_coefficients(1.75, 1.0, r.n);
    const auto trap = aero::trapezoidal_wing_coefficients(ar_t, lam, 1.0, r.n);
    BOOST_TEST(near(aero::rectangular_wing_lift_coefficient(rect), r.cl_r, 0.5e-4), "N = " << r.n);
    BOOST_TEST(near(aero::spanwise_lift_location(rect), r.y_r, 0.5e-5), "N = " << r.n);
    BOOST_TEST(near(aero::trapezoidal_wing_lift_coefficient(ar_t, trap), r.cl_t, 0.5e-4), "N = " << r.n);
    BOOST_TEST(near(aero::spanwise_lift_location(trap), r.y_t, 0.5e-5), "N = " << r.n);
    BOOST_TEST(near(aero::trapezoidal_wing_lift_location_as_printed(lam, trap), r.y_t315, 0.5e-5), "N = " << r.n);
  }
}

BOOST_AUTO_TEST_CASE(full_rank_for_every_station_count) {
  for (int n = 1; n <= 64; n *= 2) {
    for (double ar : {0.5, 1.0, 1.75, 2.05, 6.0}) {
      BOOST_TEST(!aero::rectangular_wing_coefficients(ar, 1.0, n).least_squares);
      BOOST_TEST(!aero::trapezoidal_wing_coefficients(ar, 0.5, 1.0, n).least_squares);
    }
  }
}

BOOST_AUTO_TEST_SUITE_END()
