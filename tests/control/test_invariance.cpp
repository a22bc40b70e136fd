// Metamorphic tests of the control toolkit: a change of state coordinates x = T x', a scaling
// of the inputs and outputs, and a change of time unit (t = c t'). Expected transformations
// (each from the defining equation):
//   similarity: A' = T^-1 A T, B' = T^-1 B, C' = C T; CARE K' = T^T K T, gain G' = G T,
//     filter P' = T^-1 P T^-T, L' = T^-1 L; poles, norms, margins and controllers' transfer
//     functions unchanged;
//   input u = S u' (B' = B S, R' = S^T R S): K unchanged, G' = S^-1 G; output y' = s y:
//     norms times |s|;
//   time t = c t' (A' = c A, B' = c B): CARE K' = K / c, G' = G, poles times c, H-infinity norm
//     unchanged, H2 norm times sqrt(c), margin frequencies times c.
// T = diag(1e-4, 1e4)-type scalings (condition 1e8) are the stress: the decisions (PBH,
// Lyapunov singularity, Hamiltonian axis tests) must not change.
#include <boost/test/unit_test.hpp>

#include "walters/control/care.hpp"
#include "walters/control/hinf.hpp"
#include "walters/control/kalman.hpp"
#include "walters/control/loop_margins.hpp"
#include "walters/control/lqg.hpp"
#include "walters/control/lqr.hpp"
#include "walters/control/lyapunov.hpp"
#include "walters/control/state_space.hpp"

#include <cmath>
#include <complex>
#include <random>

BOOST_AUTO_TEST_SUITE(test_invariance)

namespace ctl = walters::control;
using Eigen::MatrixXd;
using Eigen::VectorXd;
using cd = std::complex<double>;

namespace {
double rel(const MatrixXd& x, const MatrixXd& y) { return (x - y).norm() / y.norm(); }

// The 4-state plant of the tests: two lightly damped modes, 2 inputs, 2 outputs.
struct Plant {
  MatrixXd A, B, C;
};
Plant plant() {
  Plant p;
  p.A = (MatrixXd(4, 4) << 0, 1, 0, 0, -4, -0.2, 1, 0, 0, 0, 0, 1, 0.5, 0, -25, -0.5).finished();
  p.B = (MatrixXd(4, 2) << 0, 0, 1, 0, 0, 0, 0.3, 1).finished();
  p.C = (MatrixXd(2, 4) << 1, 0, 0, 0, 0, 0, 1, 0).finished();
  return p;
}

MatrixXd stress_t(Eigen::Index n) {
  VectorXd t(n);
  for (Eigen::Index i = 0; i < n; ++i) t(i) = (i % 2 == 0) ? 1e-4 : 1e4;
  return t.asDiagonal();
}
MatrixXd random_t(Eigen::Index n, unsigned seed) {
  std::mt19937 gen(seed);
  std::normal_distribution<double> nd;
  MatrixXd t = MatrixXd::NullaryExpr(n, n, [&] { return nd(gen); });
  return t + 3.0 * MatrixXd::Identity(n, n);
}

Eigen::MatrixXcd response(const ctl::StateSpace& s, double w) {
  Eigen::MatrixXcd m = -s.A.cast<cd>();
  m.diagonal().array() += cd(0.0, w);
  return s.C.cast<cd>() * m.partialPivLu().solve(s.B.cast<cd>()) + s.D.cast<cd>();
}
double response_difference(const ctl::StateSpace& a, const ctl::StateSpace& b) {
  double worst = 0.0;
  for (double w = 1e-2; w < 1e3; w *= 1.5) worst = std::max(worst, (response(a, w) - response(b, w)).norm() / response(b, w).norm());
  return worst;
}

// A lightly damped stable plant with the stress scaling applied: solved correctly unscaled.
struct Scaled {
  MatrixXd A, B, C, T;
};
Scaled scaled(const Plant& p, const MatrixXd& t) {
  return {t.inverse() * p.A * t, t.inverse() * p.B, p.C * t, t};
}
} // namespace

BOOST_AUTO_TEST_CASE(lqr_under_similarity_input_scaling_and_time_unit) {
  const Plant p = plant();
  const MatrixXd q = p.C.transpose() * p.C, r = MatrixXd::Identity(2, 2);
  const ctl::LqrResult base = ctl::lqr(p.A, p.B, q, r);
  for (const MatrixXd& t : {stress_t(4), random_t(4, 3)}) {
    const Scaled s = scaled(p, t);
    const ctl::LqrResult x = ctl::lqr(s.A, s.B, t.transpose() * q * t, r);
    BOOST_TEST(rel(t.transpose().inverse() * x.K * t.inverse(), base.K) < 1e-8);
    BOOST_TEST(rel(x.G * t.inverse(), base.G) < 1e-8);
  }
  const MatrixXd sc = (MatrixXd(2, 2) << 1e-3, 0, 0.5, 1e3).finished();
  const ctl::LqrResult u = ctl::lqr(p.A, p.B * sc, q, sc.transpose() * r * sc);
  BOOST_TEST(rel(u.K, base.K) < 1e-10);
  BOOST_TEST(rel(sc * u.G, base.G) < 1e-10);
  for (double c : {1e-3, 1e3}) {
    const ctl::LqrResult tu = ctl::lqr(c * p.A, c * p.B, q, r);
    BOOST_TEST(rel(c * tu.K, base.K) < 1e-10);
    BOOST_TEST(rel(tu.G, base.G) < 1e-10);
  }
}

BOOST_AUTO_TEST_CASE(kalman_and_lqg_under_similarity_output_scaling_and_time_unit) {
  const Plant p = plant();
  const MatrixXd q = p.C.transpose() * p.C, r = MatrixXd::Identity(2, 2), w = MatrixXd::Identity(2, 2),
                 v = 0.01 * MatrixXd::Identity(2, 2);
  const ctl::KalmanResult base = ctl::kalman(p.A, p.B, p.C, w, v);
  const ctl::LqgResult lbase = ctl::lqg(p.A, p.B, p.C, q, r, p.B, w, v);
  for (const MatrixXd& t : {stress_t(4), random_t(4, 5)}) {
    const Scaled s = scaled(p, t);
    // Before balancing, the stress scaling gave "(A, C) not detectable" here.
    const ctl::KalmanResult k = ctl::kalman(s.A, s.B, s.C, w, v);
    BOOST_TEST(rel(t * k.P * t.transpose(), base.P) < 1e-8);
    BOOST_TEST(rel(t * k.L, base.L) < 1e-8);
    const ctl::LqgResult l = ctl::lqg(s.A, s.B, s.C, t.transpose() * q * t, r, s.B, w, v);
    BOOST_TEST(response_difference(l.controller, lbase.controller) < 1e-7);
    const ctl::LqgResult ltr = ctl::lqg_ltr(s.A, s.B, s.C, t.transpose() * q * t, r, s.B, w, v, 100.0);
    BOOST_TEST(response_difference(ltr.controller, ctl::lqg_ltr(p.A, p.B, p.C, q, r, p.B, w, v, 100.0).controller) < 1e-7);
  }
  const MatrixXd so = (MatrixXd(2, 2) << 10, 0, 1, 0.01).finished();
  const ctl::KalmanResult o = ctl::kalman(p.A, p.B, so * p.C, w, so * v * so.transpose());
  BOOST_TEST(rel(o.P, base.P) < 1e-9);
  BOOST_TEST(rel(o.L * so, base.L) < 1e-9);
  for (double c : {1e-3, 1e3}) {
    const ctl::KalmanResult tk = ctl::kalman(c * p.A, p.B, p.C, c * w, v / c);
    BOOST_TEST(rel(tk.P, base.P) < 1e-9);
    BOOST_TEST(rel(tk.L / c, base.L) < 1e-9);
  }
}

BOOST_AUTO_TEST_CASE(norms_under_similarity_output_scaling_and_time_unit) {
  const Plant p = plant();
  const ctl::StateSpace sys{p.A, p.B, p.C, MatrixXd::Zero(2, 2)};
  const double h2 = ctl::h2_norm(sys), hinf = ctl::hinf_norm(sys);
  for (const MatrixXd& t : {stress_t(4), random_t(4, 7)}) {
    const Scaled s = scaled(p, t);
    const ctl::StateSpace st{s.A, s.B, s.C, MatrixXd::Zero(2, 2)};
    // Before balancing, h2_norm reported a singular Lyapunov equation here.
    BOOST_TEST(ctl::h2_norm(st) == h2, boost::test_tools::tolerance(1e-9));
    BOOST_TEST(ctl::hinf_norm(st) == hinf, boost::test_tools::tolerance(1e-9));
    BOOST_TEST(ctl::poles(st).cwiseAbs().sum() == ctl::poles(sys).cwiseAbs().sum(), boost::test_tools::tolerance(1e-9));
  }
  const ctl::StateSpace out{p.A, p.B, 1e-5 * p.C, MatrixXd::Zero(2, 2)};
  BOOST_TEST(ctl::h2_norm(out) == 1e-5 * h2, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(ctl::hinf_norm(out) == 1e-5 * hinf, boost::test_tools::tolerance(1e-9));
  for (double c : {1e-3, 1e3}) {
    const ctl::StateSpace ts{c * p.A, c * p.B, p.C, MatrixXd::Zero(2, 2)};
    BOOST_TEST(ctl::h2_norm(ts) == std::sqrt(c) * h2, boost::test_tools::tolerance(1e-10));
    const auto pk = ctl::hinf_norm_peak(ts), pk0 = ctl::hinf_norm_peak(sys);
    BOOST_TEST(pk.norm == pk0.norm, boost::test_tools::tolerance(1e-9));
    BOOST_TEST(pk.omega == c * pk0.omega, boost::test_tools::tolerance(1e-4));
  }
}

BOOST_AUTO_TEST_CASE(lyapunov_and_care_under_similarity) {
  const Plant p = plant();
  const MatrixXd w = p.B * p.B.transpose();
  const MatrixXd x = ctl::solve_lyapunov(p.A.transpose(), w);
  const MatrixXd t = random_t(4, 11);
  // F^T X + X F + W = 0 with F' = T^-1 F T, W' = T^T W T gives X' = T^T X T... for F = A^T the
  // dual: A X + X A^T + B B^T = 0, A' = T^-1 A T, B' = T^-1 B: X' = T^-1 X T^-T.
  const MatrixXd ti = t.inverse();
  const MatrixXd xs = ctl::solve_lyapunov((ti * p.A * t).transpose(), ti * w * ti.transpose());
  BOOST_TEST(rel(t * xs * t.transpose(), x) < 1e-10);
  const MatrixXd q = p.C.transpose() * p.C, r = MatrixXd::Identity(2, 2);
  const ctl::CareSolution k = ctl::solve_care(p.A, p.B, q, r);
  const Scaled s = scaled(p, stress_t(4));
  const ctl::CareSolution ks = ctl::solve_care(s.A, s.B, s.T.transpose() * q * s.T, r);
  BOOST_TEST(rel(s.T.inverse().transpose() * ks.K * s.T.inverse(), k.K) < 1e-8);
}

BOOST_AUTO_TEST_CASE(hinf_synthesis_under_similarity_scalings_and_time_unit) {
  // The 4-state plant with a disturbance at the inputs and noisy measurements:
  // w = [d; n], z = [C x; u], y = C x + 0.1 n.
  const Plant p = plant();
  ctl::GeneralizedPlant g;
  g.A = p.A;
  g.B1 = MatrixXd::Zero(4, 4);
  g.B1.leftCols(2) = p.B;
  g.B2 = p.B;
  g.C1 = MatrixXd::Zero(4, 4);
  g.C1.topRows(2) = p.C;
  g.C2 = p.C;
  g.D11 = MatrixXd::Zero(4, 4);
  g.D12 = MatrixXd::Zero(4, 2);
  g.D12.bottomRows(2) = MatrixXd::Identity(2, 2);
  g.D21 = MatrixXd::Zero(2, 4);
  g.D21.rightCols(2) = 0.1 * MatrixXd::Identity(2, 2);
  g.D22 = MatrixXd::Zero(2, 2);
  ctl::HinfOptions o;
  o.relative_tolerance = 1e-6;
  o.backoff = 1.2;
  const ctl::HinfResult base = ctl::hinf_synthesis(g, o);
  for (const MatrixXd& t : {stress_t(4), random_t(4, 13)}) {
    ctl::GeneralizedPlant gs = g;
    gs.A = t.inverse() * g.A * t;
    gs.B1 = t.inverse() * g.B1;
    gs.B2 = t.inverse() * g.B2;
    gs.C1 = g.C1 * t;
    gs.C2 = g.C2 * t;
    // Before balancing, the stress scaling gave "(A, B2) not stabilisable" here.
    const ctl::HinfResult r = ctl::hinf_synthesis(gs, o);
    BOOST_TEST(r.gamma == base.gamma, boost::test_tools::tolerance(1e-5));
    BOOST_TEST(response_difference(r.controller, base.controller) < 1e-4);
  }
  // Inputs u = S u': the controller's output is scaled back, gamma unchanged.
  const MatrixXd sc = (MatrixXd(2, 2) << 1e3, 0, 0, 1e-3).finished();
  ctl::GeneralizedPlant gu = g;
  gu.B2 = g.B2 * sc;
  gu.D12 = g.D12 * sc;
  const ctl::HinfResult ru = ctl::hinf_synthesis(gu, o);
  BOOST_TEST(ru.gamma == base.gamma, boost::test_tools::tolerance(1e-5));
  ctl::StateSpace ku = ru.controller;
  ku.C = sc * ku.C;
  ku.D = sc * ku.D;
  BOOST_TEST(response_difference(ku, base.controller) < 1e-4);
  // Performance outputs z' = 10 z: gamma times 10.
  ctl::GeneralizedPlant gz = g;
  gz.C1 = 10.0 * g.C1;
  gz.D12 = 10.0 * g.D12;
  BOOST_TEST(ctl::hinf_synthesis(gz, o).gamma == 10.0 * base.gamma, boost::test_tools::tolerance(1e-5));
  // Time unit: A' = c A, B' = c B; gamma unchanged, controller poles times c.
  for (double c : {1e-2, 1e2}) {
    ctl::GeneralizedPlant gt = g;
    gt.A = c * g.A;
    gt.B1 = c * g.B1;
    gt.B2 = c * g.B2;
    const ctl::HinfResult rt = ctl::hinf_synthesis(gt, o);
    BOOST_TEST(rt.gamma == base.gamma, boost::test_tools::tolerance(1e-5));
  }
}

BOOST_AUTO_TEST_CASE(loop_margins_under_similarity_and_time_unit) {
  // The LQG loop at the plant input (finite margins, unlike the LQR loop's).
  const Plant p = plant();
  const ctl::LqgResult k = ctl::lqg(p.A, p.B, p.C, p.C.transpose() * p.C, MatrixXd::Identity(2, 2), p.B,
                                    MatrixXd::Identity(2, 2), 0.01 * MatrixXd::Identity(2, 2));
  const ctl::StateSpace loop = ctl::plant_input_loop(ctl::StateSpace{p.A, p.B, p.C, MatrixXd::Zero(2, 2)}, k.controller);
  const ctl::LoopMargins base = ctl::loop_margins(loop);
  const MatrixXd t = stress_t(loop.A.rows());
  const ctl::LoopMargins s = ctl::loop_margins(ctl::StateSpace{t.inverse() * loop.A * t, t.inverse() * loop.B, loop.C * t, loop.D});
  const double c = 100.0;
  const ctl::LoopMargins tu = ctl::loop_margins(ctl::StateSpace{c * loop.A, c * loop.B, loop.C, loop.D});
  const auto same = [](double x, double y, double tol) { return std::isinf(y) ? x == y : std::abs(x - y) <= tol * std::abs(y); };
  int finite = 0;
  for (std::size_t i = 0; i < base.channels.size(); ++i) {
    const auto &b0 = base.channels[i], &b1 = s.channels[i], &b2 = tu.channels[i];
    BOOST_TEST(same(b1.gain_lower, b0.gain_lower, 1e-6));
    BOOST_TEST(same(b1.gain_upper, b0.gain_upper, 1e-6));
    BOOST_TEST(same(b1.phase_margin_deg, b0.phase_margin_deg, 1e-6));
    BOOST_TEST(same(b2.gain_upper, b0.gain_upper, 1e-6));
    BOOST_TEST(same(b2.phase_margin_deg, b0.phase_margin_deg, 1e-6));
    BOOST_TEST(same(b1.phase_margin_frequency, b0.phase_margin_frequency, 1e-5));
    BOOST_TEST(same(b2.phase_margin_frequency, c * b0.phase_margin_frequency, 1e-5));
    BOOST_TEST(same(b2.gain_upper_frequency, c * b0.gain_upper_frequency, 1e-5),
               b2.gain_upper_frequency << " vs " << c * b0.gain_upper_frequency << " (gain " << b0.gain_upper << ", " << b2.gain_upper << ")");
    finite += std::isfinite(b0.phase_margin_frequency) + std::isfinite(b0.gain_upper_frequency);
  }
  BOOST_TEST(finite >= 2); // the LQG loop has finite margins to compare
}

BOOST_AUTO_TEST_SUITE_END()
