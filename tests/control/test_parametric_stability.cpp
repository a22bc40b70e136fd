// Exact stability interval of A0 + p A1 (walters/control/parametric_stability.hpp): the
// bialternate sum against its defining spectrum, intervals with closed-form ends (Routh-Hurwitz
// for companion matrices, eigenvalues -1 +- p), the answer against dense sampling on random
// families, metamorphic checks (similarity, parameter scale, time unit) and the failure modes.
#include <boost/test/unit_test.hpp>

#include "walters/control/errors.hpp"
#include "walters/control/parametric_stability.hpp"
#include "walters/control/synthesis_errors.hpp"
#include "walters/error.hpp"
#include "walters/linalg/lapack.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <random>
#include <vector>

BOOST_AUTO_TEST_SUITE(test_parametric_stability)

namespace ctl = walters::control;
using Eigen::MatrixXd;
using cd = std::complex<double>;

namespace {
const double inf = std::numeric_limits<double>::infinity();

// Companion matrix of s^3 + c2 s^2 + c1 s + c0 (last row -c0, -c1, -c2).
MatrixXd companion(double c0, double c1, double c2) {
  return (MatrixXd(3, 3) << 0, 1, 0, 0, 0, 1, -c0, -c1, -c2).finished();
}

double abscissa(const MatrixXd& a) { return walters::linalg::eigenvalues(a).real().maxCoeff(); }

} // namespace

BOOST_AUTO_TEST_CASE(bialternate_sum_has_the_pairwise_sums_as_eigenvalues) {
  // Definition (Govaerts 2000, Sec. 4.4): eig(2A (.) I) = {lambda_i + lambda_j, i < j}.
  std::mt19937 gen(3);
  std::normal_distribution<double> nd;
  for (int n : {2, 3, 5, 7}) {
    const MatrixXd a = MatrixXd::NullaryExpr(n, n, [&] { return nd(gen); });
    const Eigen::VectorXcd ev = walters::linalg::eigenvalues(a);
    std::vector<cd> want, got;
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j) want.push_back(ev(i) + ev(j));
    const MatrixXd b = ctl::bialternate_sum(a);
    BOOST_TEST(b.rows() == n * (n - 1) / 2);
    const Eigen::VectorXcd eb = walters::linalg::eigenvalues(b);
    got.assign(eb.data(), eb.data() + eb.size());
    // Match each wanted sum with a distinct computed eigenvalue (nearest first).
    for (cd w : want) {
      auto best = std::min_element(got.begin(), got.end(), [&](cd x, cd y) { return std::abs(x - w) < std::abs(y - w); });
      BOOST_TEST(std::abs(*best - w) <= 1e-10 * (1.0 + std::abs(w)));
      got.erase(best);
    }
  }
  BOOST_TEST(ctl::bialternate_sum(MatrixXd::Constant(1, 1, 2.0)).size() == 0);
}

BOOST_AUTO_TEST_CASE(routh_hurwitz_interval_with_both_ends) {
  // s^3 + 3 s^2 + 3 s + p: Routh-Hurwitz gives 0 < p < 9; at p = 0 a root at s = 0, at p = 9
  // the roots +-j sqrt(3) (s^3 + 3s^2 + 3s + 9 = (s + 3)(s^2 + 3)).
  const MatrixXd a0 = companion(0, 3, 3), a1 = companion(1, 0, 0) - companion(0, 0, 0);
  const auto r = ctl::affine_stability_interval(a0, a1, 1.0);
  BOOST_TEST(std::abs(r.lower) <= 1e-12);
  BOOST_TEST(std::abs(r.upper - 9.0) <= 1e-12 * 9.0);
  BOOST_TEST(std::abs(r.lower_frequency) <= 1e-10);
  BOOST_TEST(std::abs(r.upper_frequency - std::sqrt(3.0)) <= 1e-10);
  BOOST_TEST(r.crossings.size() == 2U);
}

BOOST_AUTO_TEST_CASE(routh_hurwitz_interval_unbounded_above) {
  // s^3 + 2 s^2 + p s + 1: stable iff 2p > 1; at p = 1/2 the roots +-j/sqrt(2).
  const MatrixXd a0 = companion(1, 0, 2), a1 = companion(0, 1, 0) - companion(0, 0, 0);
  const auto r = ctl::affine_stability_interval(a0, a1, 3.0);
  BOOST_TEST(std::abs(r.lower - 0.5) <= 1e-12);
  BOOST_TEST(std::abs(r.lower_frequency - std::sqrt(0.5)) <= 1e-10);
  BOOST_TEST(r.upper == inf);
  BOOST_TEST(std::isnan(r.upper_frequency));
}

BOOST_AUTO_TEST_CASE(real_and_never_crossing_families) {
  // [[-1, p], [p, -1]]: eigenvalues -1 +- p, stable for |p| < 1, real crossings at s = 0.
  const MatrixXd a0 = -MatrixXd::Identity(2, 2), sym = (MatrixXd(2, 2) << 0, 1, 1, 0).finished();
  const auto r = ctl::affine_stability_interval(a0, sym, 0.25);
  BOOST_TEST(std::abs(r.lower + 1.0) <= 1e-13);
  BOOST_TEST(std::abs(r.upper - 1.0) <= 1e-13);
  BOOST_TEST(r.lower_frequency == 0.0);
  BOOST_TEST(r.upper_frequency == 0.0);
  // [[-1, p], [-p, -1]]: eigenvalues -1 +- jp, never on the axis; A1 = 0 likewise.
  const MatrixXd skew = (MatrixXd(2, 2) << 0, 1, -1, 0).finished();
  for (const MatrixXd& a1 : {skew, MatrixXd(MatrixXd::Zero(2, 2))}) {
    const auto u = ctl::affine_stability_interval(a0, a1, 5.0);
    BOOST_TEST(u.lower == -inf);
    BOOST_TEST(u.upper == inf);
    BOOST_TEST(u.crossings.empty());
  }
  // Scalar: -1 + p, stable for p < 1.
  const auto s = ctl::affine_stability_interval(MatrixXd::Constant(1, 1, -1.0), MatrixXd::Constant(1, 1, 1.0), -7.0);
  BOOST_TEST(s.lower == -inf);
  BOOST_TEST(std::abs(s.upper - 1.0) <= 1e-15);
}

BOOST_AUTO_TEST_CASE(agrees_with_dense_sampling_on_random_families) {
  // Random stable A0 (shifted), random A1 of rank 1 (one uncertain entry column, as a
  // stiffness) or full: every sample inside the interval is stable, the samples just outside
  // each finite end are not, and every change of sampled stability brackets a listed crossing.
  std::mt19937 gen(11);
  std::normal_distribution<double> nd;
  int finite_ends = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const int n = 2 + trial % 7;
    MatrixXd a0 = MatrixXd::NullaryExpr(n, n, [&] { return nd(gen); });
    a0 -= (abscissa(a0) + 0.5) * MatrixXd::Identity(n, n);
    MatrixXd a1 = MatrixXd::NullaryExpr(n, n, [&] { return nd(gen); });
    if (trial % 2 == 0) a1 = a1.col(0) * MatrixXd::NullaryExpr(1, n, [&] { return nd(gen); });
    const auto r = ctl::affine_stability_interval(a0, a1, 0.0);
    BOOST_TEST(r.lower < 0.0);
    BOOST_TEST(r.upper > 0.0);
    const double lo = std::isfinite(r.lower) ? r.lower : -10.0, hi = std::isfinite(r.upper) ? r.upper : 10.0;
    const double span = hi - lo;
    const int samples = 2000;
    bool previous = false;
    double previous_p = 0.0;
    for (int i = 0; i <= samples; ++i) {
      const double p = lo - 0.5 * span + 2.0 * span * i / samples;
      const bool stable = abscissa(a0 + p * a1) < 0.0;
      const bool inside = p > lo + 1e-9 * span && p < hi - 1e-9 * span;
      if (inside) BOOST_TEST(stable, "trial " << trial << " p = " << p << " in (" << r.lower << ", " << r.upper << ") unstable");
      if (i > 0 && stable != previous) {
        const bool bracketed = std::any_of(r.crossings.begin(), r.crossings.end(), [&](const ctl::AxisCrossing& c) {
          return c.parameter >= previous_p - 1e-9 * span && c.parameter <= p + 1e-9 * span;
        });
        BOOST_TEST(bracketed, "trial " << trial << ": stability changes in [" << previous_p << ", " << p << "] with no crossing listed");
      }
      previous = stable, previous_p = p;
    }
    // (Ends far out, |p| >> ||A0|| / ||A1||, are roots of ill-conditioned pencils: not probed.)
    for (double end : {r.lower, r.upper})
      if (std::isfinite(end) && std::abs(end) <= 100.0) {
        ++finite_ends;
        const double out = end + (end > 0 ? 1e-6 : -1e-6) * std::max(1.0, std::abs(end));
        BOOST_TEST(abscissa(a0 + out * a1) >= 0.0, "trial " << trial << ": stable just beyond the end " << end);
      }
  }
  BOOST_TEST(finite_ends >= 30); // the families do cross the axis
}

BOOST_AUTO_TEST_CASE(metamorphic_similarity_parameter_scale_and_time_unit) {
  // A similarity T A T^-1 (badly scaled T) leaves the interval unchanged; A1 -> A1 / c scales
  // the parameter by c; A -> alpha A (time unit) keeps the interval and scales the frequencies
  // by alpha.
  const MatrixXd a0 = companion(0, 3, 3), a1 = companion(1, 0, 0) - companion(0, 0, 0);
  const auto base = ctl::affine_stability_interval(a0, a1, 1.0);
  const Eigen::Vector3d d(1e-4, 1.0, 1e4);
  const MatrixXd t = d.asDiagonal() * (MatrixXd(3, 3) << 1, 2, 0, 0, 1, -1, 1, 0, 1).finished();
  const MatrixXd ti = t.inverse();
  const auto sim = ctl::affine_stability_interval(t * a0 * ti, t * a1 * ti, 1.0);
  BOOST_TEST(std::abs(sim.lower - base.lower) <= 1e-10);
  BOOST_TEST(std::abs(sim.upper - base.upper) <= 1e-10 * base.upper);
  const double c = 2742.0;
  const auto scaled = ctl::affine_stability_interval(a0, a1 / c, c);
  BOOST_TEST(std::abs(scaled.upper - c * base.upper) <= 1e-11 * c * base.upper);
  const double alpha = 1e3;
  const auto fast = ctl::affine_stability_interval(alpha * a0, alpha * a1, 1.0);
  BOOST_TEST(std::abs(fast.upper - base.upper) <= 1e-11 * base.upper);
  BOOST_TEST(std::abs(fast.upper_frequency - alpha * base.upper_frequency) <= 1e-9 * alpha * base.upper_frequency);
}

BOOST_AUTO_TEST_CASE(failure_modes) {
  const MatrixXd a0 = -MatrixXd::Identity(2, 2), a1 = (MatrixXd(2, 2) << 0, 1, 1, 0).finished();
  BOOST_CHECK_THROW((void)ctl::affine_stability_interval(a0, a1, 2.0), ctl::unstable_system_error);
  BOOST_CHECK_THROW((void)ctl::affine_stability_interval(a0, MatrixXd::Ones(2, 3), 0.0), ctl::dimension_error);
  BOOST_CHECK_THROW((void)ctl::affine_stability_interval(MatrixXd(0, 0), MatrixXd(0, 0), 0.0), ctl::dimension_error);
  MatrixXd bad = a1;
  bad(0, 1) = std::numeric_limits<double>::quiet_NaN();
  BOOST_CHECK_THROW((void)ctl::affine_stability_interval(a0, bad, 0.0), ctl::non_finite_error);
  BOOST_CHECK_THROW((void)ctl::affine_stability_interval(a0, a1, inf), walters::domain_error);
  BOOST_CHECK_THROW((void)ctl::bialternate_sum(MatrixXd::Ones(2, 3)), ctl::dimension_error);
}

BOOST_AUTO_TEST_SUITE_END()
