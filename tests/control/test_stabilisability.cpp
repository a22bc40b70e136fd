// PBH observability / detectability test of (A, C) (existence conditions of Section 3.3.3).
#include <boost/test/unit_test.hpp>

#include "walters/control/errors.hpp"
#include "walters/control/stabilisability.hpp"

#include <cmath>

BOOST_AUTO_TEST_SUITE(test_stabilisability)

namespace ctl = walters::control;
namespace tt = boost::test_tools;

namespace {
// Modes +1 (unstable) and -2 (stable), decoupled: C = [1 0] sees only the first, [0 1] only the
// second (observability of a diagonal system by inspection).
Eigen::MatrixXd a_diag() {
  Eigen::MatrixXd a(2, 2);
  a << 1, 0, 0, -2;
  return a;
}
Eigen::MatrixXd row(double c1, double c2) {
  Eigen::MatrixXd c(1, 2);
  c << c1, c2;
  return c;
}
} // namespace

BOOST_AUTO_TEST_CASE(observable_pair_passes_both_tests) {
  for (bool only_unstable : {false, true}) {
    const auto res = ctl::pbh_observability(a_diag(), row(1, 1), only_unstable);
    BOOST_TEST(res.passed);
    BOOST_TEST(res.failing.empty());
  }
}

BOOST_AUTO_TEST_CASE(unobservable_stable_mode_is_detectable_not_observable) {
  const auto full = ctl::pbh_observability(a_diag(), row(1, 0), false);
  BOOST_TEST(!full.passed);
  BOOST_TEST_REQUIRE(full.failing.size() == 1u);
  BOOST_TEST(full.failing[0].eigenvalue.real() == -2.0, tt::tolerance(1e-12));
  BOOST_TEST(full.failing[0].sigma_min < full.threshold);
  BOOST_TEST(ctl::pbh_observability(a_diag(), row(1, 0), true).passed);
}

BOOST_AUTO_TEST_CASE(unobservable_unstable_mode_is_not_detectable) {
  const auto det = ctl::pbh_observability(a_diag(), row(0, 1), true);
  BOOST_TEST(!det.passed);
  BOOST_TEST_REQUIRE(det.failing.size() == 1u);
  BOOST_TEST(det.failing[0].eigenvalue.real() == 1.0, tt::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(observability_is_the_dual_of_controllability) {
  // (A, C) observable <=> (A^T, C^T) controllable, for a coupled example too.
  Eigen::MatrixXd a(3, 3);
  a << 0, 1, 0, 0, 0, 1, -1, -2, -3;
  for (const Eigen::MatrixXd& c : {row(1, 0), row(0, 1)}) {
    Eigen::MatrixXd c3 = Eigen::MatrixXd::Zero(1, 3);
    c3.leftCols(2) = c;
    for (bool only_unstable : {false, true})
      BOOST_TEST(ctl::pbh_observability(a, c3, only_unstable).passed ==
                 ctl::pbh_controllability(a.transpose(), c3.transpose(), only_unstable).passed);
  }
}

BOOST_AUTO_TEST_CASE(rejects_bad_shapes_and_values) {
  BOOST_CHECK_THROW((void)ctl::pbh_observability(a_diag(), Eigen::MatrixXd::Zero(1, 3), false), ctl::dimension_error);
  Eigen::MatrixXd bad = a_diag();
  bad(0, 1) = std::nan("");
  BOOST_CHECK_THROW((void)ctl::pbh_observability(bad, row(1, 0), false), ctl::non_finite_error);
}

BOOST_AUTO_TEST_SUITE_END()
