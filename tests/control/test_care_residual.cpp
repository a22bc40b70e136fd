// CARE residual and relative residual (Section 3.3.3), against scalar analytic values.
#include <boost/test/unit_test.hpp>

#include "walters/control/care.hpp"
#include "walters/control/errors.hpp"

#include <cmath>
#include <limits>
#include <random>

BOOST_AUTO_TEST_SUITE(test_care_residual)

namespace ctl = walters::control;
namespace tt = boost::test_tools;

namespace {
Eigen::MatrixXd s(double v) { return Eigen::MatrixXd::Constant(1, 1, v); }

using LMatrix = Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic>;

// ||R(K)||_F / (||Q||_F + 2 ||A||_F ||K||_F + ||S||_F ||K||_F^2) in long double (64-bit
// significand), S = B R^-1 B^T for a diagonal R. The double inputs and K are exact in long
// double, so this is the relative residual of the returned K itself, to about n 2^-64.
long double relative_residual_long_double(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                                          const Eigen::MatrixXd& q, const Eigen::VectorXd& r_diag,
                                          const Eigen::MatrixXd& k) {
  const LMatrix al = a.cast<long double>(), ql = q.cast<long double>(), kl = k.cast<long double>();
  const LMatrix bl = b.cast<long double>();
  const LMatrix sl = bl * r_diag.cast<long double>().cwiseInverse().asDiagonal() * bl.transpose();
  const LMatrix ka = kl * al;
  const LMatrix res = ka + ka.transpose() + ql - kl * sl * kl;
  const long double kn = kl.norm();
  return res.norm() / (ql.norm() + 2.0L * al.norm() * kn + sl.norm() * kn * kn);
}
} // namespace

BOOST_AUTO_TEST_CASE(scalar_residual_by_hand) {
  // a = b = q = r = 1: R(k) = 2k + 1 - k^2; R(1) = 2, R(0) = 1, and R(1 + sqrt 2) = 0 (the
  // stabilising root of k^2 - 2k - 1 = 0).
  BOOST_TEST(ctl::care_residual(s(1), s(1), s(1), s(1), s(1))(0, 0) == 2.0, tt::tolerance(1e-15));
  BOOST_TEST(ctl::care_residual(s(1), s(1), s(1), s(1), s(0))(0, 0) == 1.0, tt::tolerance(1e-15));
  BOOST_TEST(std::abs(ctl::care_residual(s(1), s(1), s(1), s(1), s(1 + std::sqrt(2.0)))(0, 0)) < 1e-14);
  // r = 4 scales the quadratic term: R(k) = 2k + 1 - k^2/4 at k = 2 is 4.
  BOOST_TEST(ctl::care_residual(s(1), s(1), s(1), s(4), s(2))(0, 0) == 4.0, tt::tolerance(1e-15));
}

BOOST_AUTO_TEST_CASE(matrix_residual_is_symmetric_and_zero_at_the_solution) {
  // Double integrator with Q = I, R = 1: K = [[sqrt 3, 1], [1, sqrt 3]] (textbook closed form,
  // e.g. Anderson & Moore, Optimal Control, for xdot = [x2, u]).
  Eigen::MatrixXd a(2, 2), b(2, 1), k(2, 2);
  a << 0, 1, 0, 0;
  b << 0, 1;
  const double r3 = std::sqrt(3.0);
  k << r3, 1, 1, r3;
  const Eigen::MatrixXd q = Eigen::MatrixXd::Identity(2, 2);
  BOOST_TEST(ctl::care_residual(a, b, q, s(1), k).norm() < 1e-14);
  BOOST_TEST(ctl::care_relative_residual(a, b, q, s(1), k) < 1e-15);
  // Off the solution: K = I gives R = A^T + A + I - diag(0, 1) = [[1, 1], [1, 0]].
  const Eigen::MatrixXd res = ctl::care_residual(a, b, q, s(1), Eigen::MatrixXd::Identity(2, 2));
  BOOST_TEST(res(0, 0) == 1.0, tt::tolerance(1e-15));
  BOOST_TEST(res(0, 1) == 1.0, tt::tolerance(1e-15));
  BOOST_TEST(res(1, 0) == 1.0, tt::tolerance(1e-15));
  BOOST_TEST(std::abs(res(1, 1)) < 1e-15);
}

BOOST_AUTO_TEST_CASE(relative_residual_by_hand) {
  // a = b = q = r = k = 1: |R| = 2, denominator |Q| + 2|A||K| + |S||K|^2 = 1 + 2 + 1 = 4.
  BOOST_TEST(ctl::care_relative_residual(s(1), s(1), s(1), s(1), s(1)) == 0.5, tt::tolerance(1e-15));
  // a = 2, b = 1, q = 3, r = 2, k = 1: R = 4 + 3 - 1/2 = 6.5; denominator 3 + 4 + 0.5 = 7.5.
  BOOST_TEST(ctl::care_relative_residual(s(2), s(1), s(3), s(2), s(1)) == 6.5 / 7.5, tt::tolerance(1e-15));
  // Numerator and denominator both zero (A = 0, Q = 0, K = 0): defined as 0.
  BOOST_TEST(ctl::care_relative_residual(s(0), s(1), s(0), s(1), s(0)) == 0.0);
}

BOOST_AUTO_TEST_CASE(reported_residual_agrees_with_an_extended_precision_recomputation) {
  // The benchmark's family (tests/benchmarks/bench_care.cpp): A = N/sqrt(n) - 0.5 I, Q = C^T C +
  // 0.1 I, here with a diagonal R so that S is formed exactly in long double. solve_care's
  // relative_residual is evaluated in double with S = Y^T Y factored; its rounding error is at
  // most about (n + m) eps of the denominator (Higham, Accuracy and Stability of Numerical
  // Algorithms, 2nd ed., section 3.5, for the products and sums). Two claims are checked against
  // the long-double value of the same K: (1) K is a solution to working precision (relative
  // residual below eps); (2) the reported value differs from it by no more than that rounding
  // error, so a reported value far below eps means "at the rounding level", not more.
  constexpr double eps = std::numeric_limits<double>::epsilon();
  std::mt19937 gen(1993);
  std::normal_distribution<double> nd;
  const auto rnd = [&](int r, int c) {
    return Eigen::MatrixXd::NullaryExpr(r, c, [&] { return nd(gen); });
  };
  for (int n : {6, 50, 200}) {
    const int m = n > 6 ? 4 : 2;
    const Eigen::MatrixXd a =
        rnd(n, n) / std::sqrt(static_cast<double>(n)) - 0.5 * Eigen::MatrixXd::Identity(n, n);
    const Eigen::MatrixXd b = rnd(n, m);
    const Eigen::MatrixXd c = rnd(n / 2, n);
    const Eigen::MatrixXd q = c.transpose() * c + 0.1 * Eigen::MatrixXd::Identity(n, n);
    Eigen::VectorXd r_diag(m);
    for (int i = 0; i < m; ++i) r_diag(i) = 0.5 + i; // 0.5, 1.5, ...: R^-1 is not exact
    const auto sol = ctl::solve_care(a, b, q, Eigen::MatrixXd(r_diag.asDiagonal()));
    const double truth = static_cast<double>(relative_residual_long_double(a, b, q, r_diag, sol.K));
    BOOST_TEST_MESSAGE("n = " << n << ": reported " << sol.relative_residual << ", long double "
                              << truth);
    BOOST_TEST(truth < eps);
    BOOST_TEST(std::abs(sol.relative_residual - truth) <= (n + m) * eps);
    // The independent double evaluation from the unfactored S agrees to the same bound.
    const double plain = ctl::care_relative_residual(a, b, q, Eigen::MatrixXd(r_diag.asDiagonal()), sol.K);
    BOOST_TEST(std::abs(plain - truth) <= (n + m) * eps);
  }
}

BOOST_AUTO_TEST_CASE(rejects_bad_shapes_and_values) {
  BOOST_CHECK_THROW((void)ctl::care_residual(s(1), s(1), s(1), s(1), Eigen::MatrixXd::Zero(2, 2)),
                    ctl::dimension_error);
  BOOST_CHECK_THROW((void)ctl::care_residual(s(1), s(1), s(1), s(-1), s(1)), ctl::r_not_positive_definite_error);
  BOOST_CHECK_THROW((void)ctl::care_relative_residual(s(1), s(1), s(1), s(1), s(std::nan(""))),
                    ctl::non_finite_error);
}

BOOST_AUTO_TEST_SUITE_END()
