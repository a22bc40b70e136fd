// H-infinity synthesis with D11 != 0 and D22 != 0 against SLICOT (libslicot, Debian), an
// independent implementation of the same Glover-Doyle formulas: SB10FD (the central controller
// at a given gamma) and SB10AD (the gamma iteration). The 6-state plant is the example of
// SB10FD's documentation, which the Octave control package's hinfsyn.m also tests (there
// SB10AD's optimal controller has the closed-loop norm 10.18425843).
#include <boost/test/unit_test.hpp>

#include "walters/control/hinf.hpp"
#include "walters/control/synthesis_errors.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <random>
#include <vector>

BOOST_AUTO_TEST_SUITE(test_hinf_slicot)

extern "C" {
void sb10fd_(const int* n, const int* m, const int* np, const int* ncon, const int* nmeas, const double* gamma,
             double* a, const int* lda, double* b, const int* ldb, double* c, const int* ldc, double* d,
             const int* ldd, double* ak, const int* ldak, double* bk, const int* ldbk, double* ck, const int* ldck,
             double* dk, const int* lddk, double* rcond, const double* tol, int* iwork, double* dwork,
             const int* ldwork, int* bwork, int* info);
void sb10ad_(const int* job, const int* n, const int* m, const int* np, const int* ncon, const int* nmeas,
             double* gamma, double* a, const int* lda, double* b, const int* ldb, double* c, const int* ldc,
             double* d, const int* ldd, double* ak, const int* ldak, double* bk, const int* ldbk, double* ck,
             const int* ldck, double* dk, const int* lddk, double* ac, const int* ldac, double* bc,
             const int* ldbc, double* cc, const int* ldcc, double* dc, const int* lddc, double* rcond,
             const double* gtol, const double* actol, int* iwork, const int* liwork, double* dwork,
             const int* ldwork, int* bwork, const int* lbwork, int* info);
}

namespace ctl = walters::control;
using Eigen::MatrixXd;
using cd = std::complex<double>;

namespace {
// The SB10FD documentation example: n = 6, 5 inputs (ncon = 2), 5 outputs (nmeas = 2).
ctl::StateSpace sb10fd_example() {
  ctl::StateSpace p;
  p.A = (MatrixXd(6, 6) << -1, 0, 4, 5, -3, -2, -2, 4, -7, -2, 0, 3, -6, 9, -5, 0, 2, -1, -8, 4, 7, -1, -3, 0, 2, 5,
         8, -9, 1, -4, 3, -5, 8, 0, 2, -6)
            .finished();
  p.B = (MatrixXd(6, 5) << -3, -4, -2, 1, 0, 2, 0, 1, -5, 2, -5, -7, 0, 7, -2, 4, -6, 1, 1, -2, -3, 9, -8, 0, 5, 1,
         -2, 3, -6, -2)
            .finished();
  p.C = (MatrixXd(5, 6) << 1, -1, 2, -4, 0, -3, -3, 0, 5, -1, 1, 1, -7, 5, 0, -8, 2, -2, 9, -3, 4, 0, 3, 7, 0, 1, -2,
         1, -6, -2)
            .finished();
  p.D = (MatrixXd(5, 5) << 1, -2, -3, 0, 0, 0, 4, 0, 1, 0, 5, -3, -4, 0, 1, 0, 1, 0, 1, -3, 0, 0, 1, 7, 1).finished();
  return p;
}

struct Slicot {
  ctl::StateSpace controller;
  double gamma = 0.0;
  int info = -1;
};

// SB10FD's central controller at gamma.
Slicot sb10fd(ctl::StateSpace p, int ncon, int nmeas, double gamma) {
  const int n = static_cast<int>(p.A.rows()), m = static_cast<int>(p.B.cols()), np = static_cast<int>(p.C.rows());
  Slicot out;
  out.controller = {MatrixXd::Zero(n, n), MatrixXd::Zero(n, nmeas), MatrixXd::Zero(ncon, n), MatrixXd::Zero(ncon, nmeas)};
  const int ldwork = 100000, mx = std::max({n, m, np, 1});
  std::vector<double> dwork(ldwork), rcond(4);
  std::vector<int> iwork(std::max(2 * mx, n * n) + 16), bwork(2 * n + 2);
  const double tol = 0.0;
  const int ldk = std::max(1, ncon), ldn = std::max(1, n), ldp = std::max(1, np);
  sb10fd_(&n, &m, &np, &ncon, &nmeas, &gamma, p.A.data(), &ldn, p.B.data(), &ldn, p.C.data(), &ldp, p.D.data(), &ldp,
          out.controller.A.data(), &ldn, out.controller.B.data(), &ldn, out.controller.C.data(), &ldk,
          out.controller.D.data(), &ldk, rcond.data(), &tol, iwork.data(), dwork.data(), &ldwork, bwork.data(), &out.info);
  out.gamma = gamma;
  return out;
}

// SB10AD's gamma iteration (JOB = 1, bisection) from gamma_start.
Slicot sb10ad(ctl::StateSpace p, int ncon, int nmeas, double gamma_start, double gtol) {
  const int n = static_cast<int>(p.A.rows()), m = static_cast<int>(p.B.cols()), np = static_cast<int>(p.C.rows());
  const int m1 = m - ncon, np1 = np - nmeas;
  Slicot out;
  out.controller = {MatrixXd::Zero(n, n), MatrixXd::Zero(n, nmeas), MatrixXd::Zero(ncon, n), MatrixXd::Zero(ncon, nmeas)};
  MatrixXd ac = MatrixXd::Zero(2 * n, 2 * n), bc = MatrixXd::Zero(2 * n, m1), cc = MatrixXd::Zero(np1, 2 * n),
           dc = MatrixXd::Zero(np1, m1);
  const int job = 1, ldwork = 200000, liwork = 4 * (n * n + m + np + 16), lbwork = 2 * n + 2;
  std::vector<double> dwork(ldwork), rcond(4);
  std::vector<int> iwork(liwork), bwork(lbwork);
  const double actol = 0.0;
  const int ldk = std::max(1, ncon), ldn = std::max(1, n), ldp = std::max(1, np), ld2 = std::max(1, 2 * n),
            ldp1 = std::max(1, np1);
  double gamma = gamma_start;
  sb10ad_(&job, &n, &m, &np, &ncon, &nmeas, &gamma, p.A.data(), &ldn, p.B.data(), &ldn, p.C.data(), &ldp, p.D.data(),
          &ldp, out.controller.A.data(), &ldn, out.controller.B.data(), &ldn, out.controller.C.data(), &ldk,
          out.controller.D.data(), &ldk, ac.data(), &ld2, bc.data(), &ld2, cc.data(), &ldp1, dc.data(), &ldp1,
          rcond.data(), &gtol, &actol, iwork.data(), &liwork, dwork.data(), &ldwork, bwork.data(), &lbwork, &out.info);
  out.gamma = gamma;
  return out;
}

MatrixXd rnd(std::mt19937& gen, Eigen::Index r, Eigen::Index c) {
  std::normal_distribution<double> nd;
  return MatrixXd::NullaryExpr(r, c, [&] { return nd(gen); });
}

Eigen::MatrixXcd frequency_response(const ctl::StateSpace& s, double omega) {
  Eigen::MatrixXcd m = -s.A.cast<cd>();
  m.diagonal().array() += cd(0.0, omega);
  return s.C.cast<cd>() * m.partialPivLu().solve(s.B.cast<cd>()) + s.D.cast<cd>();
}

// max over omega of ||K1(j omega) - K2(j omega)|| / ||K2(j omega)|| on a grid, with omega = inf (D).
double relative_response_difference(const ctl::StateSpace& k1, const ctl::StateSpace& k2) {
  double worst = (k1.D - k2.D).norm() / std::max(k2.D.norm(), 1e-300);
  if (k2.D.norm() == 0.0) worst = (k1.D - k2.D).norm();
  for (double w = 1e-3; w < 1e4; w *= 1.3) {
    const Eigen::MatrixXcd g1 = frequency_response(k1, w), g2 = frequency_response(k2, w);
    worst = std::max(worst, (g1 - g2).norm() / g2.norm());
  }
  return worst;
}

// Largest singular value of the closed loop on a dense grid: an independent lower bound of
// its H-infinity norm (evaluated to about 1e-8 relative for these stiff near-optimal loops,
// hence the 1e-7 margins).
double sampled_peak(const ctl::StateSpace& s) {
  double peak = Eigen::JacobiSVD<MatrixXd>(s.D).singularValues()(0);
  for (double w = 1e-3; w < 1e4; w *= 1.01)
    peak = std::max(peak, Eigen::JacobiSVD<Eigen::MatrixXcd>(frequency_response(s, w)).singularValues()(0));
  return peak;
}
} // namespace

BOOST_AUTO_TEST_CASE(octave_hinfsyn_test1_central_controller_agrees_with_sb10fd) {
  // hinfsyn.m's first test: the suboptimal controller at gmax = 15. The same central controller
  // (its feedthrough entry by entry, its transfer function at every frequency).
  const ctl::StateSpace p = sb10fd_example();
  const Slicot s = sb10fd(p, 2, 2, 15.0);
  BOOST_TEST_REQUIRE(s.info == 0);
  const ctl::HinfResult r = ctl::hinf_controller(ctl::generalized_plant(p, 2, 2), 15.0);
  BOOST_TEST(r.gamma_bound == 15.0);
  const auto rel = [](const MatrixXd& x, const MatrixXd& y) { return (x - y).norm() / y.norm(); };
  BOOST_TEST(rel(r.controller.D, s.controller.D) < 1e-9);
  BOOST_TEST(relative_response_difference(r.controller, s.controller) < 1e-8);
  BOOST_TEST(r.controller.D.norm() > 0.1); // D11 != 0 gives a controller with feedthrough
  // The reported gamma is the closed loop's norm: below the bound, and no frequency exceeds it.
  BOOST_TEST(r.gamma < 15.0);
  BOOST_TEST(ctl::hinf_norm(r.closed_loop) == r.gamma, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(sampled_peak(r.closed_loop) <= r.gamma * (1 + 1e-7));
  BOOST_TEST(r.closed_loop_poles.real().maxCoeff() < 0.0);
}

BOOST_AUTO_TEST_CASE(octave_hinfsyn_test1_optimal_gamma) {
  // Acceptance: gamma <= 10.185 (Octave's SB10AD controller reaches 10.18425843), with the
  // closed-loop norm verified; SB10AD called here from the same start agrees to its tolerance.
  const ctl::StateSpace p = sb10fd_example();
  ctl::HinfOptions o;
  o.relative_tolerance = 1e-6;
  const ctl::HinfResult r = ctl::hinf_synthesis(ctl::generalized_plant(p, 2, 2), o);
  BOOST_TEST(r.gamma <= 10.185);
  BOOST_TEST(r.gamma >= r.gamma_lower);
  // gamma_lower is the largest gamma that failed an existence condition; just above the
  // optimum the central controllers fail only their verification (by rounding), so the
  // bracket is wider than the bisection's tolerance.
  BOOST_TEST(r.gamma - r.gamma_lower <= 1e-5 * r.gamma);
  BOOST_TEST(ctl::hinf_norm(r.closed_loop) == r.gamma, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(sampled_peak(r.closed_loop) <= r.gamma * (1 + 1e-7));
  // The closed loop is the loop of the returned controller (rebuilt through close_loop()).
  const ctl::StateSpace cl = ctl::close_loop(p, r.controller, 3, 3);
  BOOST_TEST(ctl::hinf_norm(cl) == r.gamma, boost::test_tools::tolerance(1e-9));
  const Slicot s = sb10ad(p, 2, 2, 15.0, 1e-6);
  BOOST_TEST_REQUIRE(s.info == 0);
  const double slicot_norm = ctl::hinf_norm(ctl::close_loop(p, s.controller, 3, 3));
  BOOST_TEST_MESSAGE("walters gamma " << r.gamma << " (lower " << r.gamma_lower << "), SB10AD gamma " << s.gamma
                                      << ", its closed-loop norm " << slicot_norm);
  BOOST_TEST(r.gamma <= slicot_norm * (1 + 1e-4));
  BOOST_TEST(r.gamma_lower <= slicot_norm);
}

BOOST_AUTO_TEST_CASE(random_plants_with_d11_and_d22_agree_with_sb10fd) {
  // Random plants (n = 3..6) with D11, D22, cross terms and non-normalised D12, D21: at
  // 1.5 gamma_opt the two central controllers have the same transfer function, and each
  // closed loop stays below its bound.
  std::mt19937 gen(1234);
  int cases = 0;
  for (int trial = 0; trial < 6; ++trial) {
    const int n = 3 + trial % 4, m1 = 2 + trial % 2, m2 = 1 + trial % 2, p1 = 2 + trial % 3, p2 = 1 + (trial + 1) % 2;
    ctl::GeneralizedPlant g;
    g.A = rnd(gen, n, n);
    g.B1 = rnd(gen, n, m1);
    g.B2 = rnd(gen, n, m2);
    g.C1 = rnd(gen, p1, n);
    g.C2 = rnd(gen, p2, n);
    g.D11 = 0.5 * rnd(gen, p1, m1);
    g.D12 = rnd(gen, p1, m2);
    g.D21 = rnd(gen, p2, m1);
    g.D22 = 0.3 * rnd(gen, p2, m2);
    const ctl::HinfResult opt = ctl::hinf_synthesis(g);
    const double gamma = 1.5 * opt.gamma;
    const ctl::HinfResult r = ctl::hinf_controller(g, gamma);
    const ctl::StateSpace p = ctl::to_state_space(g);
    const Slicot s = sb10fd(p, m2, p2, gamma);
    BOOST_TEST_REQUIRE(s.info == 0, "trial " << trial << ": SB10FD info " << s.info);
    // Random D12, D21 are far from orthonormal (condition numbers up to ~1e2 here), and the two
    // codes normalise them differently: agreement to 1e-5 (a wrong formula gives O(1)).
    BOOST_TEST(relative_response_difference(r.controller, s.controller) < 1e-5,
               "trial " << trial << ": " << relative_response_difference(r.controller, s.controller) << " at gamma " << gamma
                        << " (optimum " << opt.gamma << ")");
    BOOST_TEST(r.gamma <= gamma);
    BOOST_TEST(ctl::hinf_norm(ctl::close_loop(p, s.controller, m1, p1)) <= gamma * (1 + 1e-9));
    BOOST_TEST(sampled_peak(opt.closed_loop) <= opt.gamma * (1 + 1e-7));
    // SB10FD refuses well below the optimum as walters does.
    if (opt.gamma_lower > 0.0)
      BOOST_CHECK_THROW((void)ctl::hinf_controller(g, 0.9 * opt.gamma_lower), ctl::gamma_not_attainable_error);
    ++cases;
  }
  BOOST_TEST(cases == 6);
}

BOOST_AUTO_TEST_SUITE_END()
