// Input checks of the LAPACK wrappers that a wrong call would otherwise pass silently: an
// out-of-range SchurSelect (treated as `none` before) and a T_A that is not upper
// quasi-triangular in solve_sylvester_quasi_triangular() (dtrsyl reads only its upper part
// and returned a wrong X).
#include <boost/test/unit_test.hpp>

#include "expect_error.hpp"
#include "walters/linalg/lapack.hpp"

BOOST_AUTO_TEST_SUITE(test_lapack_checks)

namespace la = walters::linalg;
using Eigen::MatrixXd;

BOOST_AUTO_TEST_CASE(schur_select_out_of_range_is_refused) {
  const MatrixXd m = (MatrixXd(2, 2) << 1, 2, -3, -4).finished();
  WALTERS_CHECK_DOMAIN_ERROR(la::ordered_real_schur(m, static_cast<la::SchurSelect>(7)), "linalg::ordered_real_schur",
                             "select must be SchurSelect::none, open_left or inside_unit", "got SchurSelect(7)");
  // The three valid selections still work: open_left puts the stable eigenvalues first.
  const la::RealSchur s = la::ordered_real_schur(m, la::SchurSelect::open_left);
  BOOST_TEST(s.selected == 2); // eigenvalues -1 and -2
}

BOOST_AUTO_TEST_CASE(sylvester_refuses_a_lower_triangular_ta) {
  // TA lower triangular: dtrsyl would use its diagonal only. X of TA X + X TB = C by
  // Kronecker solve shows the wrong answer it gave; now the call is refused.
  const MatrixXd lower = (MatrixXd(3, 3) << 1, 0, 0, 2, 3, 0, 4, 5, 6).finished();
  const MatrixXd tb = MatrixXd::Identity(2, 2), c = MatrixXd::Ones(3, 2);
  double scale = 0.0;
  WALTERS_CHECK_DOMAIN_ERROR(la::solve_sylvester_quasi_triangular(lower, tb, c, false, false, 1, scale),
                             "linalg::solve_sylvester_quasi_triangular", "TA must be upper quasi-triangular",
                             "TA(2,0) = 4");
  // Two consecutive subdiagonal entries (a 3x3 "block") are not quasi-triangular either.
  const MatrixXd hess = (MatrixXd(3, 3) << 1, 1, 1, 1, 1, 1, 0, 1, 1).finished();
  WALTERS_CHECK_DOMAIN_ERROR(la::solve_sylvester_quasi_triangular(MatrixXd::Identity(3, 3), hess, MatrixXd::Ones(3, 3), false,
                                                                  false, 1, scale),
                             "linalg::solve_sylvester_quasi_triangular", "TB must be upper quasi-triangular",
                             "diagonal blocks 1x1 or 2x2");
  // An upper triangular TA is accepted and solved exactly: TA X + X = C checked by residual.
  const MatrixXd upper = lower.transpose();
  const MatrixXd x = la::solve_sylvester_quasi_triangular(upper, tb, c, false, false, 1, scale);
  BOOST_TEST(scale == 1.0);
  BOOST_TEST((upper * x + x * tb - c).norm() < 1e-14);
}

BOOST_AUTO_TEST_SUITE_END()
