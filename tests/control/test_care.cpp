// Section 3.3.3 CARE: analytic solutions, error conditions, and the Schur ordering it rests on.
#include <boost/test/unit_test.hpp>

#include "walters/control/care.hpp"
#include "walters/control/errors.hpp"
#include "walters/linalg/lapack.hpp"

#include "measurements.hpp"

#include <cmath>
#include <limits>
#include <random>
#include <string>

BOOST_AUTO_TEST_SUITE(test_care)

namespace ctl = walters::control;
namespace tt = boost::test_tools;
using Eigen::MatrixXd;

namespace {
constexpr double eps = std::numeric_limits<double>::epsilon();

MatrixXd m1(double v) { return MatrixXd::Constant(1, 1, v); }

template <class E, class F> void expect_error(F&& f, const std::string& condition) {
  bool thrown = false;
  try {
    (void)f();
  } catch (const E& e) {
    thrown = true;
    const std::string what = e.what();
    BOOST_TEST(what.find(condition) != std::string::npos, "message '" << what << "'");
    BOOST_TEST(what.find("Section 3.3.3") != std::string::npos, "message '" << what << "'");
  }
  BOOST_TEST(thrown, "expected exception with '" << condition << "'");
}
} // namespace

BOOST_AUTO_TEST_CASE(scalar_care_matches_closed_form) {
  // Scalar CARE 2ak + q - k^2 b^2/r = 0; stabilising root k = r(a + d)/b^2 = q/(d - a) with
  // d = sqrt(a^2 + b^2 q/r) (analytic; the second form avoids cancellation for a < 0),
  // closed-loop pole -d.
  double worst = 0.0, worst_res = 0.0;
  int cases = 0;
  for (double a : {-3.0, -0.1, 0.0, 0.5, 2.0, 40.0})
    for (double b : {0.3, 1.0, 7.0})
      for (double q : {0.01, 1.0, 100.0})
        for (double r : {0.1, 1.0, 25.0}) {
          const auto sol = ctl::solve_care(m1(a), m1(b), m1(q), m1(r));
          const double disc = std::sqrt(a * a + b * b * q / r);
          const double k = a > 0 ? r * (a + disc) / (b * b) : q / (disc - a);
          worst = std::max(worst, std::abs(sol.K(0, 0) - k) / k);
          BOOST_TEST(sol.K(0, 0) == k, tt::tolerance(8 * eps));
          BOOST_TEST(sol.closed_loop_poles(0).real() == -disc, tt::tolerance(16 * eps));
          BOOST_TEST(sol.relative_residual <= 4 * eps);
          worst_res = std::max(worst_res, sol.relative_residual);
          ++cases;
        }
  BOOST_TEST_MESSAGE("scalar CARE: worst relative error of K " << worst);
  walters::test::record_measurement("care/scalar/cases", cases);
  walters::test::record_measurement("care/scalar/max_error", worst);
  walters::test::record_measurement("care/scalar/max_residual", worst_res);
}

BOOST_AUTO_TEST_CASE(double_integrator_matches_closed_form) {
  // A = [0 1; 0 0], B = [0; 1], Q = diag(q1, q2), R = r: k12 = sqrt(q1 r),
  // k22 = sqrt(r (2 k12 + q2)), k11 = k12 k22 / r (hand solution of the three scalar equations).
  MatrixXd a(2, 2), b(2, 1);
  a << 0, 1, 0, 0;
  b << 0, 1;
  double worst = 0.0, worst_res = 0.0;
  for (double q1 : {1.0, 1e-4, 1e4})
    for (double q2 : {0.0, 1.0, 3.0})
      for (double r : {1.0, 1e-3, 1e3}) {
        const MatrixXd q = Eigen::Vector2d(q1, q2).asDiagonal();
        const auto sol = ctl::solve_care(a, b, q, m1(r));
        const double k12 = std::sqrt(q1 * r), k22 = std::sqrt(r * (2 * k12 + q2));
        const double k11 = k12 * k22 / r;
        // Weight ratios up to 1e7 make K's entries differ by 1e7; 256 eps covers the
        // conditioning seen (worst reported below).
        const MatrixXd exact = (MatrixXd(2, 2) << k11, k12, k12, k22).finished();
        worst = std::max(worst, ((sol.K - exact).array() / exact.array()).abs().maxCoeff());
        BOOST_TEST(sol.K(0, 0) == k11, tt::tolerance(256 * eps));
        BOOST_TEST(sol.K(0, 1) == k12, tt::tolerance(256 * eps));
        BOOST_TEST(sol.K(1, 0) == k12, tt::tolerance(256 * eps));
        BOOST_TEST(sol.K(1, 1) == k22, tt::tolerance(256 * eps));
        BOOST_TEST(sol.relative_residual <= 8 * eps);
        worst_res = std::max(worst_res, sol.relative_residual);
      }
  BOOST_TEST_MESSAGE("double integrator: worst entrywise relative error of K " << worst);
  walters::test::record_measurement("care/double_integrator/max_error", worst);
  walters::test::record_measurement("care/double_integrator/max_residual", worst_res);
}

BOOST_AUTO_TEST_CASE(every_failure_condition_has_its_own_type) {
  MatrixXd a(2, 2), b(2, 1), q = MatrixXd::Identity(2, 2);
  a << 0, 1, 0, 0;
  b << 0, 1;
  const MatrixXd r = m1(1.0);
  expect_error<ctl::dimension_error>([&] { return ctl::solve_care(a, MatrixXd::Ones(3, 1), q, r); },
                                     "mismatched shapes");
  expect_error<ctl::dimension_error>([&] { return ctl::solve_care(a, b, q, MatrixXd::Identity(2, 2)); },
                                     "mismatched shapes");
  MatrixXd an = a;
  an(1, 0) = std::nan("");
  expect_error<ctl::non_finite_error>([&] { return ctl::solve_care(an, b, q, r); }, "non-finite entry");
  expect_error<ctl::r_not_positive_definite_error>([&] { return ctl::solve_care(a, b, q, m1(-1.0)); },
                                                   "R not symmetric positive definite");
  expect_error<ctl::r_not_positive_definite_error>([&] { return ctl::solve_care(a, b, q, m1(0.0)); },
                                                   "R not symmetric positive definite");
  MatrixXd qa = q;
  qa(0, 1) = 0.5;
  expect_error<ctl::q_not_symmetric_error>([&] { return ctl::solve_care(a, b, qa, r); }, "Q not symmetric");
  // Uncontrollable unstable mode: A = diag(1, -1), B = [0; 1].
  MatrixXd au(2, 2), bu(2, 1);
  au << 1, 0, 0, -1;
  bu << 0, 1;
  expect_error<ctl::not_stabilisable_error>([&] { return ctl::solve_care(au, bu, q, r); },
                                            "(A, B) not stabilisable");
  // Unobservable unstable mode: A = diag(1, -1), B = I, Q = diag(0, 1).
  const MatrixXd qd = Eigen::Vector2d(0, 1).asDiagonal();
  expect_error<ctl::not_detectable_error>(
      [&] { return ctl::solve_care(au, MatrixXd::Identity(2, 2), qd, MatrixXd::Identity(2, 2)); },
      "(A, Q) not detectable");
  // Oscillator x'' = -x with Q = 0 and the detectability check off: Hamiltonian eigenvalues
  // +-i (twice), no stabilising solution.
  MatrixXd ao(2, 2);
  ao << 0, 1, -1, 0;
  ctl::CareOptions opt;
  opt.require_detectable = false;
  expect_error<ctl::imaginary_axis_error>([&] { return ctl::solve_care(ao, b, MatrixXd::Zero(2, 2), r, opt); },
                                          "Hamiltonian eigenvalues on the imaginary axis");
  // An unreachable residual target must raise, never return.
  opt = {};
  opt.residual_tolerance = 0.0;
  opt.max_newton_steps = 0;
  MatrixXd ah(3, 3), bh(3, 1);
  ah << 1, 2, 3, -4, 5, 6, 7, 8, -9;
  bh << 1, 2, 3;
  expect_error<ctl::convergence_error>(
      [&] { return ctl::solve_care(ah * 1e3, bh, MatrixXd::Identity(3, 3) * 1e-3, m1(1e4), opt); },
      "CARE residual above tolerance");
}

BOOST_AUTO_TEST_CASE(undetectable_but_stabilisable_problem_when_allowed) {
  // a = 1, b = 1, q = 0, r = 1: CARE 2k - k^2 = 0, roots 0 and 2; the stabilising one is 2
  // (closed-loop pole -1). Detectability fails, so only with require_detectable = false.
  ctl::CareOptions opt;
  opt.require_detectable = false;
  const auto sol = ctl::solve_care(m1(1.0), m1(1.0), m1(0.0), m1(1.0), opt);
  BOOST_TEST(sol.K(0, 0) == 2.0, tt::tolerance(4 * eps));
  BOOST_TEST(sol.closed_loop_poles(0).real() == -1.0, tt::tolerance(4 * eps));
}

BOOST_AUTO_TEST_CASE(closed_loop_poles_are_the_eigenvalues_of_the_closed_loop) {
  // The poles come from the Hamiltonian's Schur form; they must match the eigenvalues of
  // F = A - B R^-1 B^T K computed directly, to within their sensitivity (eps ||F|| times the
  // eigenvalue condition number ||w|| ||v|| / |w^* v|), both when Q > 0 (stability certified by
  // the Lyapunov inequality with K) and when Q = c^T c is singular (certificate inconclusive:
  // the eigenvalues of A - SK decide).
  std::mt19937 gen(7);
  std::normal_distribution<double> nd;
  const auto rnd = [&](int r, int c) { return MatrixXd::NullaryExpr(r, c, [&] { return nd(gen); }).eval(); };
  for (int n : {3, 8, 15}) {
    const MatrixXd a = rnd(n, n), b = rnd(n, 2), c = rnd(1, n);
    for (const MatrixXd& q : {MatrixXd(MatrixXd::Identity(n, n)), MatrixXd(c.transpose() * c)}) {
      const auto sol = ctl::solve_care(a, b, q, MatrixXd::Identity(2, 2));
      const MatrixXd f = a - b * (b.transpose() * sol.K);
      const auto direct = walters::linalg::eigen_decomposition(f);
      const Eigen::MatrixXcd w = direct.vectors.inverse(); // rows: left eigenvectors
      BOOST_TEST_REQUIRE(sol.closed_loop_poles.size() == n);
      BOOST_TEST(sol.closed_loop_poles.real().maxCoeff() < 0.0);
      for (Eigen::Index i = 0; i < n; ++i) {
        Eigen::Index j = 0;
        (sol.closed_loop_poles(i) - direct.values.array()).abs().minCoeff(&j);
        const double kappa = w.row(j).norm() * direct.vectors.col(j).norm();
        BOOST_TEST(std::abs(sol.closed_loop_poles(i) - direct.values(j)) <= 100 * eps * f.norm() * kappa,
                   "pole " << sol.closed_loop_poles(i) << " vs " << direct.values(j) << ", n " << n);
      }
    }
  }
}

BOOST_AUTO_TEST_SUITE_END()
