// Guideway inputs (walters/ride/guideway.hpp): the ISO 8608 spectrum against its closed-form
// variance (exp-sinh quadrature), the roughness filter against the spectrum in time
// (G_d(f/V)/V) and its Lyapunov variance; the span shapes against their Fourier series
// (coefficients by tanh-sinh quadrature and the closed forms; Parseval).
#include <boost/math/quadrature/exp_sinh.hpp>
#include <boost/math/quadrature/tanh_sinh.hpp>
#include <boost/test/unit_test.hpp>

#include "walters/control/frequency_response.hpp"
#include "walters/error.hpp"
#include "walters/ride/covariance.hpp"
#include "walters/ride/guideway.hpp"

#include <cmath>
#include <numbers>

BOOST_AUTO_TEST_SUITE(test_guideway)

namespace rd = walters::ride;
constexpr double pi = std::numbers::pi;

BOOST_AUTO_TEST_CASE(roughness_variance_and_filter) {
  const rd::GuidewayRoughness r{16e-6, 0.1, 0.01}; // ISO 8608 class A centre, m^3, cycle/m
  boost::math::quadrature::exp_sinh<double> q;
  const double var = q.integrate([&](double n) { return rd::roughness_psd(r, n); }, 0.0,
                                 std::numeric_limits<double>::infinity());
  BOOST_TEST(var == rd::roughness_variance(r), boost::test_tools::tolerance(1e-9));
  BOOST_TEST(rd::roughness_variance(r) == pi * 16e-6 * 0.01 / 0.02, boost::test_tools::tolerance(1e-14));
  // Above the cut-on, G_d(n) = G_d(n0) (n/n0)^-2 (ISO 8608 with w = 2).
  BOOST_TEST(rd::roughness_psd(r, 1.0) == 16e-6 * 0.01 / (1.0 + 1e-4), boost::test_tools::tolerance(1e-14));
  const double v = 150.0;
  const auto f = rd::roughness_filter(r, v);
  const Eigen::MatrixXd one = Eigen::MatrixXd::Identity(1, 1);
  BOOST_TEST(rd::covariance_response(f, one).output(0, 0) == rd::roughness_variance(r), boost::test_tools::tolerance(1e-12));
  // One-sided spectrum in Hz of the filter output: 2 |H(j 2 pi f)|^2 (unit two-sided intensity).
  const Eigen::VectorXd hz = walters::control::logspace_omega(0.01, 100.0, 20);
  const auto fr = walters::control::frequency_response(f.A, f.B, f.C, f.D, 2.0 * pi * hz);
  for (Eigen::Index i = 0; i < hz.size(); ++i)
    BOOST_TEST(2.0 * std::norm(fr.values[i](0, 0)) == rd::roughness_psd(r, hz(i) / v) / v, boost::test_tools::tolerance(1e-10));
  BOOST_CHECK_THROW((void)rd::roughness_filter(rd::GuidewayRoughness{1e-6, 0.1, 0.0}, v), walters::domain_error);
  BOOST_CHECK_THROW((void)rd::roughness_psd(r, -1.0), walters::domain_error);
}

BOOST_AUTO_TEST_CASE(span_shapes_and_harmonics) {
  for (auto shape : {rd::SpanShape::uniform_load_beam, rd::SpanShape::one_minus_cosine}) {
    BOOST_TEST(rd::span_deflection(shape, 0.0) == 0.0);
    BOOST_TEST(rd::span_deflection(shape, 0.5) == 1.0, boost::test_tools::tolerance(1e-15));
    BOOST_TEST(rd::span_deflection(shape, 3.25) == rd::span_deflection(shape, 0.25), boost::test_tools::tolerance(1e-13));
    const auto c = rd::span_deflection_harmonics(shape, 12);
    boost::math::quadrature::tanh_sinh<double> q;
    for (int k = 0; k <= 12; ++k) {
      const double ck = (k == 0 ? 1.0 : 2.0) *
                        q.integrate([&](double x) { return rd::span_deflection(shape, x) * std::cos(2.0 * pi * k * x); }, 0.0, 1.0);
      BOOST_TEST(std::abs(c[static_cast<std::size_t>(k)] - ck) <= 1e-12, "k = " << k);
    }
  }
  // Parseval: mean square of the beam shape, (256/25) int (x - 2x^3 + x^4)^2 dx = (256/25)(31/630),
  // equals c0^2 + sum c_k^2 / 2; the series converges as k^-4 (4000 terms: below 1e-13).
  const auto c = rd::span_deflection_harmonics(rd::SpanShape::uniform_load_beam, 4000);
  double ms = c[0] * c[0];
  for (std::size_t k = 1; k < c.size(); ++k) ms += c[k] * c[k] / 2.0;
  BOOST_TEST(ms == 256.0 / 25.0 * 31.0 / 630.0, boost::test_tools::tolerance(1e-12));
  // f(0) = c0 + sum c_k = 0: the partial sum to K leaves minus the tail, which for
  // c_k ~ -(16/5)/(pi^2 k^2) is 16/(5 pi^2 K) to relative O(1/K).
  double f0 = 0.0;
  for (double ck : c) f0 += ck;
  BOOST_TEST(f0 == 16.0 / (5.0 * pi * pi * 4000.0), boost::test_tools::tolerance(1e-3));
  BOOST_CHECK_THROW((void)rd::span_deflection_harmonics(rd::SpanShape::uniform_load_beam, 0), walters::domain_error);
  BOOST_CHECK_THROW((void)rd::span_deflection(static_cast<rd::SpanShape>(7), 0.1), walters::domain_error);
}

BOOST_AUTO_TEST_SUITE_END()
