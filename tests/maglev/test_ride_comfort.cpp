// ISO 2631-1 frequency weighting W_k (walters/maglev/ride_comfort.hpp): the state-space filter
// against the Annex A factors evaluated directly, and both against the one-third-octave values
// of ISO 2631-1:1997 Table 3 (W_k column, factor x 1000, rounded to three digits).
#include <boost/test/unit_test.hpp>

#include "walters/control/frequency_response.hpp"
#include "walters/error.hpp"
#include "walters/maglev/ride_comfort.hpp"

#include <cmath>
#include <limits>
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

BOOST_AUTO_TEST_CASE(high_frequency_asymptote) {
  // Far above the band H_h, H_s -> 1, H_l -> w2^2/s^2 and H_t -> w4^2/(w3 s) (Annex A factors),
  // so W_k -> w2^2 w4^2/(w3 s^3) = +j w2^2 w4^2/(w3 w^3); at 1 MHz the corrections are
  // O(f2/f) = 1e-4 relative.
  const double two_pi = 2.0 * std::numbers::pi, w = two_pi * 1e6, w2 = two_pi * 100.0, w3 = two_pi * 12.5;
  const double asymptote = w2 * w2 * w3 / (w * w * w); // w4 = w3
  const auto wk = mg::iso2631_wk(1e6);
  BOOST_TEST(std::abs(wk) == asymptote, boost::test_tools::tolerance(1e-3));
  BOOST_TEST(std::arg(wk) == std::numbers::pi / 2.0, boost::test_tools::tolerance(1e-3));
  // s^2 overflows above f ~ 1e153 Hz; the weighting there is finite and keeps falling (it
  // was NaN from 1e154 Hz on).
  double previous = std::abs(wk);
  for (double f : {1e100, 1e154, 1e300, std::numeric_limits<double>::max()}) {
    const auto v = mg::iso2631_wk(f);
    BOOST_TEST((std::isfinite(v.real()) && std::isfinite(v.imag())), "f = " << f << " Hz: " << v);
    BOOST_TEST(std::abs(v) <= previous, "f = " << f << " Hz");
    previous = std::abs(v);
  }
}

BOOST_AUTO_TEST_CASE(wd_filter_and_table_3) {
  // W_d (horizontal): the 6-state filter against the Annex A factors, and both against the
  // W_d column of ISO 2631-1:1997 Table 3 (factor x 1000), tolerance 1 % as for W_k.
  const auto f = mg::iso2631_wd_filter();
  BOOST_TEST(f.A.rows() == 6);
  BOOST_TEST(f.D(0, 0) == 0.0);
  Eigen::VectorXd hz = walters::control::logspace_omega(0.05, 200.0, 60);
  const auto fr = walters::control::frequency_response(f.A, f.B, f.C, f.D, 2.0 * std::numbers::pi * hz);
  for (Eigen::Index i = 0; i < hz.size(); ++i)
    BOOST_TEST(std::abs(fr.values[i](0, 0) - mg::iso2631_wd(hz(i))) <= 1e-10 * std::abs(mg::iso2631_wd(hz(i))));
  struct Row { double f, wd1000; };
  const Row rows[] = {{0.5, 853}, {1.0, 1011}, {2.0, 890}, {4.0, 512}, {8.0, 253}, {16.0, 125}, {31.5, 63.2}, {80.0, 21.1}};
  for (const Row& r : rows) {
    const double computed = 1000.0 * std::abs(mg::iso2631_wd(r.f));
    BOOST_TEST(std::abs(computed - r.wd1000) <= 0.01 * r.wd1000, "f = " << r.f << " Hz: " << computed);
  }
  BOOST_TEST(std::isfinite(std::abs(mg::iso2631_wd(1e300))));
  BOOST_CHECK_THROW((void)mg::iso2631_wd(-1.0), walters::domain_error);
}

BOOST_AUTO_TEST_SUITE_END()
