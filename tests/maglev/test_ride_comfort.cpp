// ISO 2631-1 frequency weighting W_k (walters/maglev/ride_comfort.hpp): the state-space filter
// against the Annex A factors evaluated directly, and both against the one-third-octave values
// of ISO 2631-1:1997 Table 3 (W_k column, factor x 1000, rounded to three digits).
#include <boost/test/unit_test.hpp>

#include "walters/control/frequency_response.hpp"
#include "walters/error.hpp"
#include "walters/maglev/ride_comfort.hpp"

#include <cmath>
#include <numbers>

BOOST_AUTO_TEST_SUITE(test_ride_comfort)

namespace mg = walters::maglev;

BOOST_AUTO_TEST_CASE(filter_matches_the_annex_a_factors) {
  const auto f = mg::iso2631_wk_filter();
  BOOST_TEST(f.A.rows() == 8);
  BOOST_TEST(f.D(0, 0) == 0.0);
  Eigen::VectorXd hz = walters::control::logspace_omega(0.05, 200.0, 60);
  const auto fr = walters::control::frequency_response(f.A, f.B, f.C, f.D, 2.0 * std::numbers::pi * hz);
  for (Eigen::Index i = 0; i < hz.size(); ++i)
    BOOST_TEST(std::abs(fr.values[i](0, 0) - mg::iso2631_wk(hz(i))) <= 1e-10 * std::abs(mg::iso2631_wk(hz(i))));
}

BOOST_AUTO_TEST_CASE(table_3_values) {
  // ISO 2631-1:1997 Table 3, W_k, one-third-octave centre frequencies (Hz) and factor x 1000.
  struct Row { double f, wk1000; };
  const Row rows[] = {{0.5, 418}, {1.0, 482}, {2.0, 531}, {4.0, 967}, {5.0, 1039}, {8.0, 1036},
                      {10.0, 988}, {16.0, 768}, {31.5, 405}, {80.0, 132}};
  for (const Row& r : rows) {
    const double computed = 1000.0 * std::abs(mg::iso2631_wk(r.f));
    // Table values are rounded and the band centres are nominal (e.g. 31.5 for 10^1.5 = 31.62):
    // tolerance 1 % of the value.
    BOOST_TEST(std::abs(computed - r.wk1000) <= 0.01 * r.wk1000, "f = " << r.f << " Hz: " << computed);
  }
  BOOST_CHECK_THROW((void)mg::iso2631_wk(-1.0), walters::domain_error);
}

BOOST_AUTO_TEST_SUITE_END()
