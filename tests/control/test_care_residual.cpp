// CARE residual and relative residual (Section 3.3.3), against scalar analytic values.
#include <boost/test/unit_test.hpp>

#include "walters/control/care.hpp"
#include "walters/control/errors.hpp"

#include <cmath>

BOOST_AUTO_TEST_SUITE(test_care_residual)

namespace ctl = walters::control;
namespace tt = boost::test_tools;

namespace {
Eigen::MatrixXd s(double v) { return Eigen::MatrixXd::Constant(1, 1, v); }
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

BOOST_AUTO_TEST_CASE(rejects_bad_shapes_and_values) {
  BOOST_CHECK_THROW((void)ctl::care_residual(s(1), s(1), s(1), s(1), Eigen::MatrixXd::Zero(2, 2)),
                    ctl::dimension_error);
  BOOST_CHECK_THROW((void)ctl::care_residual(s(1), s(1), s(1), s(-1), s(1)), ctl::r_not_positive_definite_error);
  BOOST_CHECK_THROW((void)ctl::care_relative_residual(s(1), s(1), s(1), s(1), s(std::nan(""))),
                    ctl::non_finite_error);
}

BOOST_AUTO_TEST_SUITE_END()
