// Building blocks of the CARE solver: ordered real Schur form, Lyapunov solver, PBH tests,
// ZOH time responses.
#include <boost/test/unit_test.hpp>

#include "walters/control/errors.hpp"
#include "walters/control/lyapunov.hpp"
#include "walters/control/ordered_schur.hpp"
#include "walters/control/stabilisability.hpp"
#include "walters/control/time_response.hpp"

#include <boost/numeric/odeint.hpp>

#include "walters/linalg/lapack.hpp"

#include <cmath>
#include <random>
#include <vector>

BOOST_AUTO_TEST_SUITE(test_numerics)

namespace ctl = walters::control;
namespace tt = boost::test_tools;
using Eigen::MatrixXd;
using Eigen::VectorXd;

BOOST_AUTO_TEST_CASE(ordered_schur_is_a_similarity_with_stable_block_first) {
  std::mt19937 gen(3);
  std::normal_distribution<double> nd;
  for (int n : {1, 2, 5, 9, 24, 40}) {
    const MatrixXd m = MatrixXd::NullaryExpr(n, n, [&] { return nd(gen); });
    const auto os = ctl::stable_ordered_schur(m);
    // U orthogonal, M = U T U^T, T quasi-triangular.
    BOOST_TEST((os.U.transpose() * os.U - MatrixXd::Identity(n, n)).norm() <= 1e-13);
    BOOST_TEST((os.U * os.T * os.U.transpose() - m).norm() <= 1e-13 * m.norm());
    for (int j = 0; j < n; ++j)
      for (int i = j + 2; i < n; ++i) BOOST_TEST(os.T(i, j) == 0.0);
    // Eigenvalues of the leading block are exactly the stable ones of M.
    const auto all = walters::linalg::eigenvalues(m);
    const int stable = static_cast<int>((all.real().array() < 0.0).count());
    BOOST_TEST(os.stable == stable);
    // values lists the diagonal's eigenvalues in order: the stable ones first.
    BOOST_TEST_REQUIRE(os.values.size() == n);
    for (int i = 0; i < n; ++i) BOOST_TEST((os.values(i).real() < 0.0) == (i < stable));
    if (stable > 0 && stable < n) {
      BOOST_TEST(os.T(stable, stable - 1) == 0.0); // no 2x2 block straddles the split
      // Real parts of the leading block's eigenvalues read off its 1x1 and 2x2 diagonal
      // blocks (a 2x2 block's pair has real part trace / 2): independent of LAPACK.
      for (int i = 0; i < stable;) {
        const bool pair = i + 1 < stable && os.T(i + 1, i) != 0.0;
        const double re = pair ? 0.5 * (os.T(i, i) + os.T(i + 1, i + 1)) : os.T(i, i);
        BOOST_TEST(re < 0.0);
        i += pair ? 2 : 1;
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(lyapunov_solution_has_small_residual) {
  // Scalar: 2 f x + w = 0 -> x = -w / (2 f) (analytic).
  BOOST_TEST(ctl::solve_lyapunov(MatrixXd::Constant(1, 1, -2.0), MatrixXd::Constant(1, 1, 3.0))(0, 0) ==
                 0.75,
             tt::tolerance(1e-15));
  std::mt19937 gen(5);
  std::normal_distribution<double> nd;
  for (int n : {2, 7, 30}) {
    MatrixXd f = MatrixXd::NullaryExpr(n, n, [&] { return nd(gen); });
    f.diagonal().array() -= 6.0;
    MatrixXd w = MatrixXd::NullaryExpr(n, n, [&] { return nd(gen); });
    w = (w * w.transpose()).eval();
    const MatrixXd x = ctl::solve_lyapunov(f, w);
    BOOST_TEST((f.transpose() * x + x * f + w).norm() <= 1e-14 * (2 * f.norm() * x.norm() + w.norm()));
    BOOST_TEST((x - x.transpose()).norm() == 0.0);
  }
  // lambda + conj(lambda) = 0 for F = 0: singular.
  BOOST_CHECK_THROW((void)ctl::solve_lyapunov(MatrixXd::Zero(2, 2), MatrixXd::Identity(2, 2)),
                    ctl::convergence_error);
}

BOOST_AUTO_TEST_CASE(pbh_tests_classify_modes) {
  // A = diag(1, -2, 3), B = [1; 0; 0] (hand analysis): mode 1 controllable, modes -2 and 3
  // not; so not controllable and not stabilisable (mode 3). With B = [1; 0; 1] only the
  // stable mode -2 is uncontrollable: stabilisable, not controllable.
  MatrixXd ad = Eigen::Vector3d(1.0, -2.0, 3.0).asDiagonal();
  const MatrixXd b1 = Eigen::Vector3d(1, 0, 0), b2 = Eigen::Vector3d(1, 0, 1);
  BOOST_TEST(!ctl::is_controllable(ad, b1));
  BOOST_TEST(!ctl::is_stabilisable(ad, b1));
  BOOST_TEST(!ctl::is_controllable(ad, b2));
  BOOST_TEST(ctl::is_stabilisable(ad, b2));
  const auto res = ctl::pbh_controllability(ad, b2, false);
  BOOST_TEST_REQUIRE(res.failing.size() == 1u);
  BOOST_TEST(res.failing[0].eigenvalue.real() == -2.0, tt::tolerance(1e-15));
  // Duals.
  BOOST_TEST(!ctl::is_observable(ad, b2.transpose()));
  BOOST_TEST(ctl::is_detectable(ad, b2.transpose()));
  BOOST_TEST(!ctl::is_detectable(ad, b1.transpose()));
  // Double integrator with force input: controllable; position output: observable.
  MatrixXd di(2, 2);
  di << 0, 1, 0, 0;
  BOOST_TEST(ctl::is_controllable(di, Eigen::Vector2d(0, 1)));
  BOOST_TEST(ctl::is_observable(di, Eigen::RowVector2d(1, 0)));
  BOOST_TEST(!ctl::is_observable(di, Eigen::RowVector2d(0, 1))); // velocity alone: position lost
  BOOST_CHECK_THROW((void)ctl::is_controllable(di, MatrixXd::Ones(3, 1)), ctl::dimension_error);
}

BOOST_AUTO_TEST_CASE(pbh_finds_a_hidden_uncontrollable_mode_in_a_larger_system) {
  // 30 states: A = blockdiag(A1 (29x29 random), 0.5), B = [B1; 0], then a random orthogonal
  // similarity V hides the structure. The mode 0.5 is uncontrollable and unstable; all others
  // are controllable (generic). Exercises the fast O(n^2 m) estimate and the SVD fallback.
  std::mt19937 gen(11);
  std::normal_distribution<double> nd;
  const int n = 30;
  MatrixXd a = MatrixXd::Zero(n, n), b = MatrixXd::Zero(n, 2);
  a.topLeftCorner(n - 1, n - 1) = MatrixXd::NullaryExpr(n - 1, n - 1, [&] { return nd(gen); });
  a(n - 1, n - 1) = 0.5;
  b.topRows(n - 1) = MatrixXd::NullaryExpr(n - 1, 2, [&] { return nd(gen); });
  const MatrixXd v = MatrixXd::NullaryExpr(n, n, [&] { return nd(gen); }).householderQr().householderQ();
  const MatrixXd av = v * a * v.transpose(), bv = v * b;
  const auto res = ctl::pbh_controllability(av, bv, true);
  BOOST_TEST(!res.passed);
  BOOST_TEST_REQUIRE(res.failing.size() == 1u);
  BOOST_TEST(res.failing[0].eigenvalue.real() == 0.5, tt::tolerance(1e-12));
  BOOST_TEST(res.failing[0].sigma_min <= 1e-13);
  // Coupling the mode to the input restores controllability.
  MatrixXd b2 = b;
  b2(n - 1, 0) = 1e-3;
  BOOST_TEST(ctl::is_controllable(v * a * v.transpose(), v * b2));
}

BOOST_AUTO_TEST_CASE(zoh_step_response_is_exact) {
  // First-order lag x' = -a x + u, step: x(t) = (1 - e^{-a t}) / a (analytic).
  const double a = 3.0;
  const auto sr = ctl::step_response(MatrixXd::Constant(1, 1, -a), MatrixXd::Ones(1, 1),
                                     MatrixXd::Ones(1, 1), MatrixXd::Zero(1, 1), 0, 2.0, 0.01);
  BOOST_TEST(sr.t.size() == 201);
  for (Eigen::Index k = 0; k < sr.t.size(); ++k)
    BOOST_TEST(sr.y(k, 0) == (1.0 - std::exp(-a * sr.t(k))) / a, tt::tolerance(1e-13));
  // Double integrator, step: position t^2 / 2 (analytic; ZOH exact at samples).
  MatrixXd di(2, 2);
  di << 0, 1, 0, 0;
  const auto s2 = ctl::step_response(di, Eigen::Vector2d(0, 1), Eigen::RowVector2d(1, 0),
                                     MatrixXd::Zero(1, 1), 0, 1.0, 0.1);
  for (Eigen::Index k = 0; k < s2.t.size(); ++k)
    BOOST_TEST(s2.y(k, 0) == 0.5 * s2.t(k) * s2.t(k), tt::tolerance(1e-13));
  BOOST_CHECK_THROW((void)ctl::step_response(di, Eigen::Vector2d(0, 1), Eigen::RowVector2d(1, 0),
                                             MatrixXd::Zero(1, 1), 1, 1.0, 0.1),
                    ctl::dimension_error);
}

BOOST_AUTO_TEST_CASE(zoh_sampled_input_matches_odeint) {
  // Independent method: Boost.Odeint (Runge-Kutta-Dormand-Prince, tight tolerances) with the
  // same piecewise-constant input.
  MatrixXd a(3, 3), b(3, 2), c(1, 3), d(1, 2);
  a << -0.5, 2.0, 0.0, -2.0, -0.5, 1.0, 0.0, 0.0, -1.5;
  b << 1.0, 0.0, 0.0, 1.0, 0.5, 0.5;
  c << 1.0, -1.0, 2.0;
  d << 0.1, 0.0;
  const double h = 0.05;
  const int n = 60;
  MatrixXd u(n, 2);
  for (int k = 0; k < n; ++k) u.row(k) << std::sin(0.3 * k), (k % 7 < 3 ? 1.0 : -0.5);
  const VectorXd x0 = Eigen::Vector3d(0.2, -0.1, 0.4);
  const auto zoh = ctl::simulate_zoh(a, b, c, d, u, h, x0);
  using state = std::vector<double>;
  state x(x0.data(), x0.data() + 3);
  namespace odeint = boost::numeric::odeint;
  auto stepper = odeint::make_controlled(1e-13, 1e-13, odeint::runge_kutta_dopri5<state>());
  double worst = 0.0;
  for (int k = 0; k + 1 < n; ++k) {
    const Eigen::Vector2d uk = u.row(k).transpose();
    auto rhs = [&](const state& xs, state& dx, double) {
      const Eigen::Map<const Eigen::Vector3d> xv(xs.data());
      const Eigen::Vector3d f = a * xv + b * uk;
      dx.assign(f.data(), f.data() + 3);
    };
    odeint::integrate_adaptive(stepper, rhs, x, k * h, (k + 1) * h, h / 10);
    for (int i = 0; i < 3; ++i) worst = std::max(worst, std::abs(x[i] - zoh.x(k + 1, i)));
  }
  BOOST_TEST(worst <= 1e-11);
}

BOOST_AUTO_TEST_SUITE_END()
