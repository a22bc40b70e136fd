// Dryden turbulence (walters/ride/dryden.hpp): the low-altitude scale lengths and intensities
// against MIL-F-8785C 3.7.2.3 evaluated by hand, the spectra against their closed-form
// variance sigma^2 (Boost.Math exp-sinh quadrature), and the shaping filters against the
// spectra (|H|^2/pi) and, by the Lyapunov equation, against sigma^2.
#include <boost/math/quadrature/exp_sinh.hpp>
#include <boost/test/unit_test.hpp>

#include "walters/control/frequency_response.hpp"
#include "walters/error.hpp"
#include "walters/ride/covariance.hpp"
#include "walters/ride/dryden.hpp"

#include <cmath>
#include <numbers>

BOOST_AUTO_TEST_SUITE(test_dryden)

namespace rd = walters::ride;

BOOST_AUTO_TEST_CASE(low_altitude_model) {
  // h = 100 ft, W20 = 25.3 ft/s (15 kt, "light"): base = 0.177 + 0.0823 = 0.2593.
  const auto t = rd::dryden_low_altitude(100.0, 25.3);
  const double base = 0.2593;
  BOOST_TEST(t.L_w == 100.0);
  BOOST_TEST(t.L_u == 100.0 / std::pow(base, 1.2), boost::test_tools::tolerance(1e-12));
  BOOST_TEST(t.L_u == 505.3, boost::test_tools::tolerance(2e-3)); // 100 / 0.2593^1.2 by hand: 505.3 ft
  BOOST_TEST(t.sigma_w == 2.53, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(t.sigma_u == 2.53 / std::pow(base, 0.4), boost::test_tools::tolerance(1e-12));
  BOOST_TEST(t.sigma_v == t.sigma_u);
  // At 1000 ft the handbook's low-altitude lengths meet the medium-altitude 1750 ft scale only
  // approximately: L_u = 1000/(0.177 + 0.823)^1.2 = 1000 ft.
  BOOST_TEST(rd::dryden_low_altitude(1000.0, 10.0).L_u == 1000.0, boost::test_tools::tolerance(1e-12));
  BOOST_CHECK_THROW((void)rd::dryden_low_altitude(5.0, 10.0), walters::domain_error);
  BOOST_CHECK_THROW((void)rd::dryden_low_altitude(100.0, -1.0), walters::domain_error);
}

BOOST_AUTO_TEST_CASE(spectra_integrate_to_sigma_squared) {
  boost::math::quadrature::exp_sinh<double> q;
  const double sigma = 1.7, len = 580.0, v = 492.0;
  const double iu = q.integrate([&](double w) { return rd::dryden_longitudinal_psd(sigma, len, v, w); }, 0.0,
                                std::numeric_limits<double>::infinity());
  const double iw = q.integrate([&](double w) { return rd::dryden_transverse_psd(sigma, len, v, w); }, 0.0,
                                std::numeric_limits<double>::infinity());
  BOOST_TEST(iu == sigma * sigma, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(iw == sigma * sigma, boost::test_tools::tolerance(1e-9));
}

BOOST_AUTO_TEST_CASE(filters_match_the_spectra_and_sigma) {
  const double sigma = 2.5, len = 100.0, v = 300.0;
  const auto hu = rd::dryden_longitudinal_filter(sigma, len, v);
  const auto hw = rd::dryden_transverse_filter(sigma, len, v);
  BOOST_TEST(hu.A.rows() == 1);
  BOOST_TEST(hw.A.rows() == 2);
  const Eigen::VectorXd om = walters::control::logspace_omega(0.01, 1000.0, 40);
  const auto fu = walters::control::frequency_response(hu.A, hu.B, hu.C, hu.D, om);
  const auto fw = walters::control::frequency_response(hw.A, hw.B, hw.C, hw.D, om);
  for (Eigen::Index i = 0; i < om.size(); ++i) {
    BOOST_TEST(std::norm(fu.values[i](0, 0)) / std::numbers::pi == rd::dryden_longitudinal_psd(sigma, len, v, om(i)),
               boost::test_tools::tolerance(1e-10));
    BOOST_TEST(std::norm(fw.values[i](0, 0)) / std::numbers::pi == rd::dryden_transverse_psd(sigma, len, v, om(i)),
               boost::test_tools::tolerance(1e-10));
  }
  const Eigen::MatrixXd one = Eigen::MatrixXd::Identity(1, 1);
  BOOST_TEST(rd::covariance_response(hu, one).rms(0) == sigma, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(rd::covariance_response(hw, one).rms(0) == sigma, boost::test_tools::tolerance(1e-12));
  // Metamorphic: intensity and length units. Feet to metres scales sigma and the RMS alike.
  const double ft = 0.3048;
  BOOST_TEST(rd::covariance_response(rd::dryden_transverse_filter(sigma * ft, len * ft, v * ft), one).rms(0) == sigma * ft,
             boost::test_tools::tolerance(1e-12));
  BOOST_CHECK_THROW((void)rd::dryden_transverse_filter(1.0, 0.0, 1.0), walters::domain_error);
  BOOST_CHECK_THROW((void)rd::dryden_longitudinal_psd(1.0, 1.0, 1.0, -1.0), walters::domain_error);
}

BOOST_AUTO_TEST_SUITE_END()
