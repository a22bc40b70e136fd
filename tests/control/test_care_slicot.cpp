// solve_care and solve_lyapunov against SLICOT (libslicot, Debian), an independent
// implementation: SB02MD (Laub's Schur method with its own scaling) for the CARE and SB03MD
// (Bartels-Stewart) for the Lyapunov equation.
#include <boost/test/unit_test.hpp>

#include "walters/control/care.hpp"
#include "walters/control/lyapunov.hpp"

#include <cmath>
#include <cstddef>
#include <random>
#include <vector>

BOOST_AUTO_TEST_SUITE(test_care_slicot)

extern "C" {
// SLICOT's Fortran 77 interface (gfortran: hidden character lengths at the end).
void sb02md_(const char* dico, const char* hinv, const char* uplo, const char* scal,
             const char* sort, const int* n, double* a, const int* lda, double* g, const int* ldg,
             double* q, const int* ldq, double* rcond, double* wr, double* wi, double* s,
             const int* lds, double* u, const int* ldu, int* iwork, double* dwork,
             const int* ldwork, int* bwork, int* info, std::size_t, std::size_t, std::size_t,
             std::size_t, std::size_t);
void sb03md_(const char* dico, const char* job, const char* fact, const char* trana, const int* n,
             double* a, const int* lda, double* u, const int* ldu, double* c, const int* ldc,
             double* scale, double* sep, double* ferr, double* wr, double* wi, int* iwork,
             double* dwork, const int* ldwork, int* info, std::size_t, std::size_t, std::size_t,
             std::size_t);
}

namespace ctl = walters::control;
using Eigen::MatrixXd;

// X of A^T X + X A - X G X + Q = 0 by SB02MD; info returned.
MatrixXd slicot_care(MatrixXd a, MatrixXd g, MatrixXd q, int& info) {
  const int n = static_cast<int>(a.rows()), n2 = 2 * n, ldwork = 6 * n + 64;
  double rcond = 0.0;
  std::vector<double> wr(n2), wi(n2), s(n2 * n2), u(n2 * n2), dwork(ldwork);
  std::vector<int> iwork(n2), bwork(n2);
  sb02md_("C", "D", "U", "G", "S", &n, a.data(), &n, g.data(), &n, q.data(), &n, &rcond,
          wr.data(), wi.data(), s.data(), &n2, u.data(), &n2, iwork.data(), dwork.data(), &ldwork,
          bwork.data(), &info, 1, 1, 1, 1, 1);
  return q;
}

// X of A^T X + X A = scale C by SB03MD (DICO = 'C', TRANA = 'N').
MatrixXd slicot_lyapunov(MatrixXd a, MatrixXd c, double& scale, int& info) {
  const int n = static_cast<int>(a.rows()), ldwork = std::max(2 * n * n, 3 * n) + 64;
  double sep = 0.0, ferr = 0.0;
  std::vector<double> wr(n), wi(n), u(n * n), dwork(ldwork);
  std::vector<int> iwork(n * n);
  sb03md_("C", "X", "N", "N", &n, a.data(), &n, u.data(), &n, c.data(), &n, &scale, &sep, &ferr,
          wr.data(), wi.data(), iwork.data(), dwork.data(), &ldwork, &info, 1, 1, 1, 1);
  return c;
}

// Seeded random problems in bench_care's family (A = N/sqrt(n) - 0.5 I, Q = C^T C + 0.1 I).
struct Problem {
  MatrixXd A, B, Q, R;
};
Problem random_problem(int n, int m, unsigned seed) {
  std::mt19937 gen(seed);
  std::normal_distribution<double> nd;
  const auto rnd = [&](int r, int c) { return MatrixXd::NullaryExpr(r, c, [&] { return nd(gen); }); };
  Problem p;
  p.A = rnd(n, n) / std::sqrt(static_cast<double>(n)) - 0.5 * MatrixXd::Identity(n, n);
  p.B = rnd(n, m);
  const MatrixXd c = rnd(std::max(1, n / 2), n);
  p.Q = c.transpose() * c + 0.1 * MatrixXd::Identity(n, n);
  MatrixXd r = rnd(m, m);
  p.R = r * r.transpose() + MatrixXd::Identity(m, m);
  return p;
}

BOOST_AUTO_TEST_CASE(care_agrees_with_sb02md) {
  // Both solvers are backward stable; their solutions may differ by about kappa(CARE) eps.
  // For these well-conditioned problems 1e-10 relative is a wide margin that still catches
  // any wrong sign, transpose or ordering (which give O(1) differences). n = 40 and 50 have
  // 2n in 75..150, where solve_care's Schur step takes the double-shift QR (dlahqr) instead of
  // dgees's multishift QR (reference/src/linalg/lapack.cpp); SB02MD uses dgees throughout.
  // (From n = 60 this family's conditioning puts the two solutions 1e-10..5e-10 apart with
  // either QR variant, both residuals at rounding level.)
  int cases = 0;
  for (int n : {1, 2, 4, 6, 10, 20, 40, 50}) {
    for (unsigned seed = 1; seed <= 3; ++seed) {
      const Problem p = random_problem(n, n > 6 ? 4 : 2, 100u * static_cast<unsigned>(n) + seed);
      const MatrixXd g = p.B * p.R.llt().solve(p.B.transpose());
      int info = -1;
      const MatrixXd x = slicot_care(p.A, g, p.Q, info);
      BOOST_TEST_REQUIRE(info == 0);
      const auto sol = ctl::solve_care(p.A, p.B, p.Q, p.R);
      BOOST_TEST((sol.K - x).norm() <= 1e-10 * x.norm(), "n = " << n << ", seed " << seed << ": " << (sol.K - x).norm() / x.norm() << " residual " << sol.relative_residual);
      ++cases;
    }
  }
  BOOST_TEST(cases == 24);
}

BOOST_AUTO_TEST_CASE(lyapunov_agrees_with_sb03md) {
  std::mt19937 gen(7);
  std::normal_distribution<double> nd;
  for (int n : {1, 3, 8, 25}) {
    MatrixXd f = MatrixXd::NullaryExpr(n, n, [&] { return nd(gen); });
    f.diagonal().array() -= 5.0;
    MatrixXd w = MatrixXd::NullaryExpr(n, n, [&] { return nd(gen); });
    w = (w * w.transpose()).eval();
    // walters: F^T X + X F + W = 0; SLICOT: A^T X + X A = scale C with A = F, C = -W.
    double scale = 0.0;
    int info = -1;
    const MatrixXd xs = slicot_lyapunov(f, -w, scale, info);
    BOOST_TEST_REQUIRE(info == 0);
    BOOST_TEST_REQUIRE(scale == 1.0);
    const MatrixXd x = ctl::solve_lyapunov(f, w);
    BOOST_TEST((x - xs).norm() <= 1e-12 * xs.norm(), "n = " << n);
  }
}

BOOST_AUTO_TEST_SUITE_END()
