// The gamma hinf_synthesis() reports: the closed loop's evaluated H-infinity norm, never below
// it, never above the bound the controller was built for; the options that bound the search
// (gamma_max, backoff); and a plant whose optimal gamma is 0.
#include <boost/test/unit_test.hpp>

#include "expect_error.hpp"
#include "hinf_test_plant.hpp"
#include "walters/control/hinf.hpp"
#include "walters/control/synthesis_errors.hpp"

#include <cmath>
#include <complex>
#include <limits>
#include <random>

BOOST_AUTO_TEST_SUITE(test_hinf_gamma)

namespace ctl = walters::control;
using Eigen::MatrixXd;
using cd = std::complex<double>;

namespace {
// Largest singular value on a dense grid: an independent lower bound of the norm. Near the
// optimum the closed loop is nearly all-pass and stiff (a pole ~1e4 times faster than the
// rest): sigma_max(G(j omega)) itself is then evaluated only to about cond(j omega I - A) eps,
// ~1e-8 relative, hence the 1e-7 margins below.
double sampled_peak(const ctl::StateSpace& s) {
  double peak = Eigen::JacobiSVD<MatrixXd>(s.D).singularValues()(0);
  for (double w = 1e-3; w < 1e3; w *= 1.005) {
    Eigen::MatrixXcd m = -s.A.cast<cd>();
    m.diagonal().array() += cd(0.0, w);
    const Eigen::MatrixXcd g = s.C.cast<cd>() * m.partialPivLu().solve(s.B.cast<cd>()) + s.D.cast<cd>();
    peak = std::max(peak, Eigen::JacobiSVD<Eigen::MatrixXcd>(g).singularValues()(0));
  }
  return peak;
}
} // namespace

BOOST_AUTO_TEST_CASE(reported_gamma_is_the_closed_loop_norm_at_tight_tolerance) {
  // relative_tolerance 1e-7: the central controller near the optimum is ill-conditioned, and
  // the bound it was built for is no longer what it achieves; the reported gamma is measured.
  std::mt19937 gen(77);
  std::normal_distribution<double> nd;
  const auto rnd = [&](int r, int c) { return MatrixXd::NullaryExpr(r, c, [&] { return nd(gen); }); };
  for (int trial = 0; trial < 5; ++trial) {
    ctl::GeneralizedPlant p;
    p.A = rnd(4, 4), p.B1 = rnd(4, 2), p.B2 = rnd(4, 1), p.C1 = rnd(2, 4), p.C2 = rnd(1, 4);
    p.D11 = trial % 2 ? MatrixXd(0.3 * rnd(2, 2)) : MatrixXd::Zero(2, 2);
    p.D12 = rnd(2, 1), p.D21 = rnd(1, 2), p.D22 = rnd(1, 1);
    ctl::HinfOptions o;
    o.relative_tolerance = 1e-7;
    const ctl::HinfResult r = ctl::hinf_synthesis(p, o);
    const ctl::StateSpace cl = ctl::close_loop(ctl::to_state_space(p), r.controller, 2, 2);
    BOOST_TEST(ctl::hinf_norm(cl) == r.gamma, boost::test_tools::tolerance(1e-9));
    BOOST_TEST(ctl::hinf_norm(r.closed_loop) == r.gamma, boost::test_tools::tolerance(1e-12));
    BOOST_TEST(sampled_peak(cl) <= r.gamma * (1 + 1e-7));
    BOOST_TEST(r.gamma <= r.gamma_bound);
    BOOST_TEST(r.gamma_lower <= r.gamma);
    // gamma_lower: the largest gamma failing an existence condition (just above the optimum
    // controllers fail only their numerical verification, which does not count; for these
    // random plants with gamma ~ 600 that band is up to 4e-4 wide).
    BOOST_TEST(r.gamma - r.gamma_lower <= 1e-3 * r.gamma, "trial " << trial << ": " << r.gamma << " vs " << r.gamma_lower);
  }
}

BOOST_AUTO_TEST_CASE(gamma_max_is_honoured_below_one) {
  // scalar_hinf_plant(-1): optimum below 1, so gamma = 1 is attainable; a gamma_max between the
  // optimum and 1 must still cap the controller's bound, one below the optimum must fail.
  const auto p = scalar_hinf_plant(-1.0);
  const double g = scalar_gamma_opt(-1.0);
  BOOST_TEST_REQUIRE(g < 0.9);
  ctl::HinfOptions o;
  o.gamma_max = 0.5 * (g + 1.0);
  const ctl::HinfResult r = ctl::hinf_synthesis(p, o);
  BOOST_TEST(r.gamma_bound <= o.gamma_max);
  BOOST_TEST(r.gamma == g, boost::test_tools::tolerance(1e-3));
  o.gamma_max = 0.9 * g;
  BOOST_CHECK_THROW((void)ctl::hinf_synthesis(p, o), ctl::gamma_not_attainable_error);
  // With a backoff, backoff x gamma_opt must stay below gamma_max.
  o.gamma_max = 1.05 * g;
  o.backoff = 1.5;
  WALTERS_CHECK_DOMAIN_ERROR(ctl::hinf_synthesis(p, o), "Section 6.2 H-infinity synthesis",
                             "options.backoff x gamma_opt must be <= options.gamma_max");
}

BOOST_AUTO_TEST_CASE(backoff_builds_a_suboptimal_controller_and_dbl_max_is_refused) {
  const auto p = scalar_hinf_plant(1.0);
  const double g = scalar_gamma_opt(1.0);
  ctl::HinfOptions o;
  o.backoff = 1.5;
  const ctl::HinfResult r = ctl::hinf_synthesis(p, o);
  BOOST_TEST(r.gamma_bound == 1.5 * g, boost::test_tools::tolerance(1e-3));
  BOOST_TEST(r.gamma <= r.gamma_bound);
  BOOST_TEST(r.gamma >= g * (1 - 1e-9)); // no controller beats the optimum
  o.backoff = std::numeric_limits<double>::max();
  WALTERS_CHECK_DOMAIN_ERROR(ctl::hinf_synthesis(p, o), "Section 6.2 H-infinity synthesis",
                             "options.backoff x gamma_opt must be <= options.gamma_max");
}

BOOST_AUTO_TEST_CASE(plant_with_optimal_gamma_zero) {
  // z = [0; u], y = x + w2: u = 0 makes T_zw = 0 exactly, so gamma_opt = 0 and no gamma > 0
  // fails: gamma = 0, gamma_lower = 0.
  auto p = scalar_hinf_plant(-1.0);
  p.C1.setZero();
  const ctl::HinfResult r = ctl::hinf_synthesis(p);
  BOOST_TEST(r.gamma == 0.0);
  BOOST_TEST(r.gamma_lower == 0.0);
  BOOST_TEST(ctl::hinf_norm(r.closed_loop) == 0.0);
  BOOST_TEST(r.closed_loop_poles.real().maxCoeff() < 0.0);
  // The same with an unstable plant: the controller must stabilise, yet z = u can be made
  // small only by small u; gamma_opt > 0 there (closed form > 0), and gamma_lower <= gamma.
  auto q = scalar_hinf_plant(1.0);
  q.C1.setZero();
  const ctl::HinfResult s = ctl::hinf_synthesis(q);
  BOOST_TEST(s.gamma > 0.0);
  BOOST_TEST(s.gamma_lower <= s.gamma);
  BOOST_TEST(s.closed_loop_poles.real().maxCoeff() < 0.0);
}

BOOST_AUTO_TEST_SUITE_END()
