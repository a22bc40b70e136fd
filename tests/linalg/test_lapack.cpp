// The LAPACK kernels of walters::linalg against closed-form spectra and identities.
#include <boost/test/unit_test.hpp>

#include "expect_error.hpp"
#include "walters/linalg/lapack.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

BOOST_AUTO_TEST_SUITE(test_lapack)

namespace la = walters::linalg;
using Eigen::MatrixXd;
using Eigen::VectorXd;
constexpr double pi = std::numbers::pi;
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// Tridiagonal T = tridiag(-1, 2, -1) of order n: lambda_k = 2 - 2 cos(k pi / (n + 1)),
// k = 1..n (the discrete Laplacian; e.g. G. Strang, Linear Algebra and Its Applications).
MatrixXd laplacian(int n) {
  MatrixXd t = MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    t(i, i) = 2.0;
    if (i + 1 < n) t(i, i + 1) = t(i + 1, i) = -1.0;
  }
  return t;
}

BOOST_AUTO_TEST_CASE(symmetric_eigenvalues_of_the_discrete_laplacian) {
  for (int n : {1, 2, 7, 40}) {
    const VectorXd ev = la::symmetric_eigenvalues(laplacian(n));
    for (int k = 1; k <= n; ++k)
      BOOST_TEST(std::abs(ev(k - 1) - (2.0 - 2.0 * std::cos(k * pi / (n + 1)))) <= 4e-15 * n);
  }
}

BOOST_AUTO_TEST_CASE(eigenvalues_of_a_companion_matrix_are_its_roots) {
  // p(s) = (s + 1)(s - 2)(s^2 + 2s + 5): roots -1, 2, -1 +- 2i. Companion matrix of
  // s^4 + a3 s^3 + a2 s^2 + a1 s + a0 with (s+1)(s-2) = s^2 - s - 2.
  // Product: s^4 + s^3 + s^2 - 9 s - 10.
  MatrixXd c = MatrixXd::Zero(4, 4);
  c(0, 1) = c(1, 2) = c(2, 3) = 1.0;
  c.row(3) << 10.0, 9.0, -1.0, -1.0;
  const Eigen::VectorXcd ev = la::eigenvalues(c);
  const std::vector<std::complex<double>> roots{{-1, 0}, {2, 0}, {-1, 2}, {-1, -2}};
  for (const auto& r : roots) {
    double best = 1e9;
    for (Eigen::Index i = 0; i < ev.size(); ++i) best = std::min(best, std::abs(ev(i) - r));
    BOOST_TEST(best <= 1e-12);
  }
  // The eigenvector decomposition satisfies A V = V Lambda with unit columns.
  const la::EigenDecomposition d = la::eigen_decomposition(c);
  const Eigen::MatrixXcd cc = c.cast<std::complex<double>>();
  BOOST_TEST((cc * d.vectors - d.vectors * d.values.asDiagonal()).norm() <= 1e-12 * c.norm());
  for (Eigen::Index j = 0; j < 4; ++j) BOOST_TEST(d.vectors.col(j).norm() == 1.0, boost::test_tools::tolerance(1e-14));
  // Complex input: i times a real matrix has eigenvalues i lambda.
  const Eigen::VectorXcd evi = la::complex_eigenvalues(std::complex<double>(0, 1) * cc);
  for (const auto& r : roots) {
    double best = 1e9;
    for (Eigen::Index i = 0; i < evi.size(); ++i) best = std::min(best, std::abs(evi(i) - std::complex<double>(0, 1) * r));
    BOOST_TEST(best <= 1e-12);
  }
}

BOOST_AUTO_TEST_CASE(singular_values_rank_and_thin_svd) {
  // Rank-one u v^T has the single singular value |u| |v|.
  const VectorXd u = (VectorXd(3) << 1, 2, 2).finished(), v = (VectorXd(2) << 3, 4).finished();
  const VectorXd s = la::singular_values(u * v.transpose());
  BOOST_TEST(s(0) == 15.0, boost::test_tools::tolerance(1e-14));
  BOOST_TEST(s(1) <= 1e-14);
  BOOST_TEST(la::rank(u * v.transpose()) == 1);
  BOOST_TEST(la::rank(MatrixXd::Zero(3, 2)) == 0);
  BOOST_TEST(la::singular_values(MatrixXd(0, 3)).size() == 0);
  // Diagonal with mixed signs: singular values are the sorted absolute values.
  const MatrixXd dg = VectorXd((VectorXd(3) << -3, 1, 2).finished()).asDiagonal();
  const VectorXd sd = la::singular_values(dg);
  BOOST_TEST(sd(0) == 3.0);
  BOOST_TEST(sd(1) == 2.0);
  BOOST_TEST(sd(2) == 1.0);
  const Eigen::MatrixXcd z = std::complex<double>(0, 1) * dg.cast<std::complex<double>>();
  BOOST_TEST(la::complex_singular_values(z)(0) == 3.0, boost::test_tools::tolerance(1e-15));
  std::mt19937 gen(11);
  std::normal_distribution<double> nd;
  const MatrixXd a = MatrixXd::NullaryExpr(7, 4, [&] { return nd(gen); });
  const la::ThinSvd t = la::thin_svd(a);
  BOOST_TEST((t.U * t.s.asDiagonal() * t.V.transpose() - a).norm() <= 1e-14 * a.norm());
  BOOST_TEST((t.U.transpose() * t.U - MatrixXd::Identity(4, 4)).norm() <= 1e-14);
}

BOOST_AUTO_TEST_CASE(hessenberg_is_an_orthogonal_similarity) {
  std::mt19937 gen(12);
  std::normal_distribution<double> nd;
  const MatrixXd a = MatrixXd::NullaryExpr(9, 9, [&] { return nd(gen); });
  const la::Hessenberg h = la::hessenberg(a);
  BOOST_TEST((h.Q * h.H * h.Q.transpose() - a).norm() <= 1e-13 * a.norm());
  for (int j = 0; j < 9; ++j)
    for (int i = j + 2; i < 9; ++i) BOOST_TEST(h.H(i, j) == 0.0);
}

BOOST_AUTO_TEST_CASE(ordered_schur_and_sylvester) {
  // diag(3, -0.5, 2, -5) rotated: open_left moves -0.5 and -5 to the front, inside_unit -0.5.
  std::mt19937 gen(13);
  std::normal_distribution<double> nd;
  const MatrixXd q = la::thin_svd(MatrixXd::NullaryExpr(4, 4, [&] { return nd(gen); })).U;
  const MatrixXd m = q * VectorXd((VectorXd(4) << 3, -0.5, 2, -5).finished()).asDiagonal() * q.transpose();
  const la::RealSchur s = la::ordered_real_schur(m, la::SchurSelect::open_left);
  BOOST_TEST(s.selected == 2);
  BOOST_TEST(s.values(0).real() < 0.0);
  BOOST_TEST(s.values(1).real() < 0.0);
  BOOST_TEST((s.U * s.T * s.U.transpose() - m).norm() <= 1e-13 * m.norm());
  const la::RealSchur u = la::ordered_real_schur(m, la::SchurSelect::inside_unit);
  BOOST_TEST(u.selected == 1);
  BOOST_TEST(u.values(0).real() == -0.5, boost::test_tools::tolerance(1e-13));
  // T_A X + X T_B = C with T_A = T_B^T = [[1, 2], [0, 3]]: check the residual.
  MatrixXd ta(2, 2);
  ta << 1, 2, 0, 3;
  const MatrixXd c = (MatrixXd(2, 2) << 1, 0, 4, 5).finished();
  double scale = 0.0;
  const MatrixXd x = la::solve_sylvester_quasi_triangular(ta, ta, c, false, true, 1, scale);
  BOOST_TEST(scale == 1.0);
  BOOST_TEST((ta * x + x * ta.transpose() - c).norm() <= 1e-14 * c.norm());
  // Common eigenvalues of T_A and -T_B: singular.
  BOOST_CHECK_THROW((void)la::solve_sylvester_quasi_triangular(ta, -ta, c, false, false, 1, scale),
                    la::lapack_error);
}

BOOST_AUTO_TEST_CASE(generalized_eigenvalues_of_a_pencil) {
  // B invertible: the eigenvalues of B^-1 A. B singular of rank n - 1: one infinite eigenvalue
  // (beta = 0) and the finite ones of det(A - lambda B) = 0, here A = diag(1, 2, 3), B = diag(1, 1, 0).
  const MatrixXd a = (MatrixXd(3, 3) << 2, 1, 0, -1, 3, 1, 0.5, 0, 1).finished();
  const MatrixXd b = (MatrixXd(3, 3) << 1, 0.2, 0, 0, 2, 0.1, 0, 0, 0.5).finished();
  const auto g = la::generalized_eigenvalues(a, b);
  const Eigen::VectorXcd want = la::eigenvalues(b.triangularView<Eigen::Upper>().solve(a)); // B upper triangular
  for (Eigen::Index i = 0; i < 3; ++i) {
    const std::complex<double> l = g.alpha(i) / g.beta(i);
    double best = 1e300;
    for (Eigen::Index j = 0; j < 3; ++j) best = std::min(best, std::abs(l - want(j)));
    BOOST_TEST(best <= 1e-13 * std::abs(l));
  }
  const auto s = la::generalized_eigenvalues(Eigen::Vector3d(1, 2, 3).asDiagonal(), Eigen::Vector3d(1, 1, 0).asDiagonal());
  std::vector<double> finite;
  int infinite = 0;
  for (Eigen::Index i = 0; i < 3; ++i) {
    if (s.beta(i) == 0.0) ++infinite;
    else finite.push_back(s.alpha(i).real() / s.beta(i));
  }
  std::sort(finite.begin(), finite.end());
  BOOST_TEST(infinite == 1);
  BOOST_TEST(finite.size() == 2U);
  BOOST_TEST(std::abs(finite[0] - 1.0) <= 1e-15);
  BOOST_TEST(std::abs(finite[1] - 2.0) <= 1e-15);
  WALTERS_CHECK_DOMAIN_ERROR(la::generalized_eigenvalues(a, MatrixXd::Identity(2, 2)), "linalg::generalized_eigenvalues",
                             "B must have the order of A", "2x2");
}

BOOST_AUTO_TEST_CASE(balance_is_an_exact_diagonal_similarity) {
  // D^-1 A D with D = diag(scale), powers of 2: reproduced exactly; a badly scaled similarity
  // of a well-scaled matrix comes back to comparable row and column norms.
  const MatrixXd a0 = (MatrixXd(3, 3) << 1, 2, 0, -1, 3, 1, 0.5, 0, 1).finished();
  const Eigen::Vector3d t(1e-6, 1.0, 1e6);
  const MatrixXd a = t.asDiagonal() * a0 * t.cwiseInverse().asDiagonal();
  const auto b = la::balance(a);
  BOOST_TEST((b.scale.cwiseInverse().asDiagonal() * a * b.scale.asDiagonal() - b.A).norm() == 0.0);
  for (Eigen::Index i = 0; i < 3; ++i) BOOST_TEST(std::exp2(std::round(std::log2(b.scale(i)))) == b.scale(i));
  BOOST_TEST(b.A.cwiseAbs().maxCoeff() <= 100.0 * a0.cwiseAbs().maxCoeff());
}

BOOST_AUTO_TEST_CASE(bad_input_names_the_function_the_argument_and_the_value) {
  MatrixXd bad = MatrixXd::Identity(2, 2);
  bad(1, 0) = nan;
  WALTERS_CHECK_DOMAIN_ERROR(la::eigenvalues(bad), "linalg::eigenvalues", "A must be finite", "nan");
  WALTERS_CHECK_DOMAIN_ERROR(la::eigenvalues(MatrixXd(2, 3)), "linalg::eigenvalues", "square", "2x3");
  WALTERS_CHECK_DOMAIN_ERROR(la::symmetric_eigenvalues(MatrixXd(0, 0)), "linalg::symmetric_eigenvalues",
                             "non-empty", "0x0");
  WALTERS_CHECK_DOMAIN_ERROR(la::singular_values(bad), "linalg::singular_values", "A must be finite", "nan");
  WALTERS_CHECK_DOMAIN_ERROR(la::thin_svd(MatrixXd(0, 2)), "linalg::thin_svd", "non-empty", "0x2");
  WALTERS_CHECK_DOMAIN_ERROR(la::rank(MatrixXd::Identity(2, 2), nan), "linalg::rank", "tol", "nan");
  WALTERS_CHECK_DOMAIN_ERROR(la::hessenberg(bad), "linalg::hessenberg", "A must be finite", "nan");
  WALTERS_CHECK_DOMAIN_ERROR(la::ordered_real_schur(bad), "linalg::ordered_real_schur", "M must be finite", "nan");
  double scale = 0.0;
  WALTERS_CHECK_DOMAIN_ERROR(la::solve_sylvester_quasi_triangular(MatrixXd::Identity(2, 2), MatrixXd::Identity(3, 3),
                                                                  MatrixXd::Zero(3, 3), false, false, 1, scale),
                             "linalg::solve_sylvester_quasi_triangular", "C must be 2x3", "3x3");
  WALTERS_CHECK_DOMAIN_ERROR(la::solve_sylvester_quasi_triangular(MatrixXd::Identity(2, 2), MatrixXd::Identity(2, 2),
                                                                  MatrixXd::Zero(2, 2), false, false, 0, scale),
                             "linalg::solve_sylvester_quasi_triangular", "sign must be +1 or -1", "0");
}

BOOST_AUTO_TEST_SUITE_END()
