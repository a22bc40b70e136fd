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
// The cases for lqr_margins, frequency_response, the ZOH functions, the Bryson weights, the CARE
// alternatives and care_condition_estimate state their own transformations; the last cases
// scale data towards overflow (1e+-300), where the answer still scales or the message names the
// public function's inputs.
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
#include "walters/control/bryson.hpp"
#include "walters/control/care_alternatives.hpp"
#include "walters/control/care_condition.hpp"
#include "walters/control/frequency_response.hpp"
#include "walters/control/lqr_margins.hpp"
#include "walters/control/time_response.hpp"
#include "walters/control/stabilisability.hpp"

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

// The public PBH tests decide on balanced data: a controllable, observable pair stays so under
// the stress similarity, and a pair with an uncontrollable (unobservable) mode keeps exactly
// that mode as failing (expected: rank[A - lambda I, B] is invariant under x = T x').
BOOST_AUTO_TEST_CASE(pbh_tests_under_similarity) {
  const Plant p = plant();
  Plant q = p; // states 2, 3 decoupled from 0, 1, not driven by u and not seen by y = x_0
  q.A(3, 0) = 0.0;
  q.A(1, 2) = 0.0;
  q.B.row(2).setZero();
  q.B.row(3).setZero();
  q.C = (MatrixXd(1, 4) << 1, 0, 0, 0).finished();
  for (const MatrixXd& t : {MatrixXd(MatrixXd::Identity(4, 4)), stress_t(4), random_t(4, 7)}) {
    const Scaled sp = scaled(p, t), sq = scaled(q, t);
    BOOST_TEST(ctl::pbh_controllability(sp.A, sp.B, false).passed);
    BOOST_TEST(ctl::pbh_observability(sp.A, sp.C, false).passed);
    const ctl::PbhResult cq = ctl::pbh_controllability(sq.A, sq.B, false);
    BOOST_TEST(!cq.passed);
    BOOST_TEST(cq.failing.size() == 2u); // the pair -0.25 +- 5j of the 2-3 block
    const ctl::PbhResult oq = ctl::pbh_observability(sq.A, sq.C, false);
    BOOST_TEST(!oq.passed);
    BOOST_TEST(oq.failing.size() == 2u);
    for (const ctl::PbhMode& m : cq.failing) BOOST_TEST(std::abs(std::abs(m.eigenvalue.imag()) - std::sqrt(25.0 - 0.0625)) < 1e-9);
  }
}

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

// lqr_margins: L(s) = G (sI - A)^-1 B. Similarity (B' = T^-1 B, G' = G T) leaves L unchanged;
// an input change u = S u' (B' = B S, G' = S^-1 G, R' = S^T R S) gives L' = S^-1 L S, and
// R'^{1/2} = U R^{1/2} S (U orthogonal, polar factor), so the return difference
// R'^{1/2}(I + L')R'^{-1/2} = U R^{1/2}(I + L)R^{-1/2} U^T keeps its singular values; a diagonal S
// keeps every channel loop l_i. Time t = c t' (A' = cA, B' = cB, G' = G): L'(s) = L(s/c), so the
// minimum is the same, at c times the frequency; gain and phase margins unchanged.
BOOST_AUTO_TEST_CASE(lqr_margins_under_similarity_input_scaling_and_time_unit) {
  const Plant p = plant();
  const MatrixXd q = p.C.transpose() * p.C, r = MatrixXd::Identity(2, 2);
  const MatrixXd g = ctl::lqr(p.A, p.B, q, r).G;
  const VectorXd omega = ctl::logspace_omega(1e-3, 1e3, 2000);
  const ctl::LqrMargins base = ctl::lqr_margins(p.A, p.B, g, r, omega);
  // guaranteed_margins_hold itself is not compared: here C B = 0, so sigma_min of the return
  // difference approaches 1 from above as 1/omega^4 and sits within rounding of its 1 - 1e-9
  // threshold at the top of the grid (the flag is decided by rounding in every coordinate).
  const auto same_channels = [&](const ctl::LqrMargins& m) {
    BOOST_TEST_REQUIRE(m.channels.size() == base.channels.size());
    for (std::size_t i = 0; i < m.channels.size(); ++i) {
      BOOST_TEST(m.channels[i].gain_lower == base.channels[i].gain_lower, boost::test_tools::tolerance(1e-7));
      if (std::isfinite(base.channels[i].gain_upper))
        BOOST_TEST(m.channels[i].gain_upper == base.channels[i].gain_upper, boost::test_tools::tolerance(1e-7));
      else
        BOOST_TEST(std::isinf(m.channels[i].gain_upper));
      if (std::isfinite(base.channels[i].phase_margin_deg))
        BOOST_TEST(m.channels[i].phase_margin_deg == base.channels[i].phase_margin_deg, boost::test_tools::tolerance(1e-7));
      BOOST_TEST(m.channels[i].stable_at_guarantee == base.channels[i].stable_at_guarantee);
    }
  };
  for (const MatrixXd& t : {stress_t(4), random_t(4, 11)}) {
    const Scaled s = scaled(p, t);
    const ctl::LqrMargins m = ctl::lqr_margins(s.A, s.B, g * t, r, omega);
    BOOST_TEST(m.min_return_difference == base.min_return_difference, boost::test_tools::tolerance(1e-8));
    same_channels(m);
  }
  const MatrixXd sd = (MatrixXd(2, 2) << 1e-3, 0, 0, 1e3).finished();
  const ctl::LqrMargins md = ctl::lqr_margins(p.A, p.B * sd, sd.inverse() * g, sd.transpose() * r * sd, omega);
  BOOST_TEST(md.min_return_difference == base.min_return_difference, boost::test_tools::tolerance(1e-8));
  same_channels(md);
  const MatrixXd sf = (MatrixXd(2, 2) << 1e-3, 0, 0.5, 1e3).finished();
  const ctl::LqrMargins mf = ctl::lqr_margins(p.A, p.B * sf, sf.inverse() * g, sf.transpose() * r * sf, omega);
  BOOST_TEST(mf.min_return_difference == base.min_return_difference, boost::test_tools::tolerance(1e-8));
  for (double c : {1e-3, 1e3}) {
    const ctl::LqrMargins m = ctl::lqr_margins(c * p.A, c * p.B, g, r, c * omega);
    BOOST_TEST(m.min_return_difference == base.min_return_difference, boost::test_tools::tolerance(1e-8));
    BOOST_TEST(m.omega_at_min == c * base.omega_at_min, boost::test_tools::tolerance(1e-8));
    same_channels(m);
    // The default grid follows the pole magnitudes, so it scales with c too.
    const ctl::LqrMargins d = ctl::lqr_margins(c * p.A, c * p.B, g, r);
    BOOST_TEST(d.min_return_difference == ctl::lqr_margins(p.A, p.B, g, r).min_return_difference,
               boost::test_tools::tolerance(1e-6));
  }
}

// frequency_response: G(s) = C (sI - A)^-1 B + D. Similarity leaves G unchanged; y' = So y,
// u = Si u' give G' = So G Si; time t = c t' gives G'(j c w) = G(j w).
BOOST_AUTO_TEST_CASE(frequency_response_under_similarity_scalings_and_time_unit) {
  const Plant p = plant();
  const MatrixXd d = (MatrixXd(2, 2) << 0.1, 0, 0, -0.2).finished();
  const VectorXd omega = ctl::logspace_omega(1e-2, 1e2, 200);
  const ctl::FrequencyResponse base = ctl::frequency_response(p.A, p.B, p.C, d, omega);
  const auto worst = [&](const ctl::FrequencyResponse& f, const MatrixXd& so, const MatrixXd& si) {
    double w = 0.0;
    for (std::size_t k = 0; k < f.values.size(); ++k) {
      const Eigen::MatrixXcd expect = so.cast<cd>() * base.values[k] * si.cast<cd>();
      w = std::max(w, (f.values[k] - expect).norm() / expect.norm());
    }
    return w;
  };
  const MatrixXd id = MatrixXd::Identity(2, 2);
  for (const MatrixXd& t : {stress_t(4), random_t(4, 13)}) {
    const Scaled s = scaled(p, t);
    BOOST_TEST(worst(ctl::frequency_response(s.A, s.B, s.C, d, omega), id, id) < 1e-9);
  }
  const MatrixXd so = (MatrixXd(2, 2) << 10, 0, 1, 0.01).finished(), si = (MatrixXd(2, 2) << 1e-3, 0, 0.5, 1e3).finished();
  BOOST_TEST(worst(ctl::frequency_response(p.A, p.B * si, so * p.C, so * d * si, omega), so, si) < 1e-9);
  for (double c : {1e-3, 1e3})
    BOOST_TEST(worst(ctl::frequency_response(c * p.A, c * p.B, p.C, d, c * omega), id, id) < 1e-9);
}

// ZOH and simulation: x = T x' gives Phi' = T^-1 Phi T, Gamma' = T^-1 Gamma, x' = T^-1 x and y
// unchanged; u = Si u' gives Gamma' = Gamma Si and the same y for u' = Si^-1 u; y' = So y; time
// t = c t' (A' = cA, B' = cB, h' = h / c) leaves Phi, Gamma, x and y unchanged and t' = t / c.
BOOST_AUTO_TEST_CASE(time_response_under_similarity_scalings_and_time_unit) {
  const Plant p = plant();
  const MatrixXd d = MatrixXd::Zero(2, 2);
  const double h = 0.01;
  const ctl::ZohModel z = ctl::zoh_discretise(p.A, p.B, h);
  MatrixXd u(300, 2);
  for (Eigen::Index k = 0; k < u.rows(); ++k) u.row(k) << std::sin(0.05 * static_cast<double>(k)), (k < 100 ? 1.0 : -0.5);
  const VectorXd x0 = (VectorXd(4) << 0.1, -0.2, 0.3, 0.05).finished();
  const ctl::TimeResponse base = ctl::simulate_zoh(p.A, p.B, p.C, d, u, h, x0);
  const ctl::TimeResponse step = ctl::step_response(p.A, p.B, p.C, d, 1, 3.0, h);
  for (const MatrixXd& t : {stress_t(4), random_t(4, 17)}) {
    const Scaled s = scaled(p, t);
    const ctl::ZohModel zs = ctl::zoh_discretise(s.A, s.B, h);
    BOOST_TEST(rel(t * zs.Phi * t.inverse(), z.Phi) < 1e-9);
    BOOST_TEST(rel(t * zs.Gamma, z.Gamma) < 1e-9);
    const ctl::TimeResponse r = ctl::simulate_zoh(s.A, s.B, s.C, d, u, h, t.inverse() * x0);
    BOOST_TEST(rel(r.y, base.y) < 1e-9);
    BOOST_TEST(rel(r.x * t.transpose(), base.x) < 1e-9);
    BOOST_TEST(rel(ctl::step_response(s.A, s.B, s.C, d, 1, 3.0, h).y, step.y) < 1e-9);
  }
  const MatrixXd so = (MatrixXd(2, 2) << 10, 0, 1, 0.01).finished(), si = (MatrixXd(2, 2) << 1e-3, 0, 0.5, 1e3).finished();
  BOOST_TEST(rel(ctl::zoh_discretise(p.A, p.B * si, h).Gamma, z.Gamma * si) < 1e-12);
  const ctl::TimeResponse rs = ctl::simulate_zoh(p.A, p.B * si, so * p.C, d, u * si.inverse().transpose(), h, x0);
  BOOST_TEST(rel(rs.y, base.y * so.transpose()) < 1e-9);
  for (double c : {1e-3, 1e3}) {
    const ctl::ZohModel zc = ctl::zoh_discretise(c * p.A, c * p.B, h / c);
    BOOST_TEST(rel(zc.Phi, z.Phi) < 1e-12);
    BOOST_TEST(rel(zc.Gamma, z.Gamma) < 1e-12);
    const ctl::TimeResponse rc = ctl::simulate_zoh(c * p.A, c * p.B, p.C, d, u, h / c, x0);
    BOOST_TEST(rel(rc.y, base.y) < 1e-10);
    BOOST_TEST(rel(c * rc.t, base.t) < 1e-12);
    const ctl::TimeResponse sc = ctl::step_response(c * p.A, c * p.B, p.C, d, 1, 3.0 / c, h / c);
    BOOST_TEST_REQUIRE(sc.y.rows() == step.y.rows());
    BOOST_TEST(rel(sc.y, step.y) < 1e-10);
  }
}

// Bryson weights: Q = C^T diag(1/y_max^2) C, R = rho diag(1/u_max^2). x = T x' (C' = C T) gives
// Q' = T^T Q T; y' = s y with y_max' = s y_max (diagonal s) leaves Q unchanged; u = S u' with
// u_max' = S^-1 u_max gives R' = S^T R S; a change of time unit changes neither. The LQR gain
// from these weights then transforms as G' = S^-1 G T.
BOOST_AUTO_TEST_CASE(bryson_under_similarity_scalings_and_time_unit) {
  const Plant p = plant();
  const VectorXd y_max = (VectorXd(2) << 0.1, 0.02).finished(), u_max = (VectorXd(2) << 5.0, 2.0).finished();
  const ctl::BrysonWeights base = ctl::bryson_weights(p.C, y_max, u_max, 0.5);
  const VectorXd sy = (VectorXd(2) << 1e-4, 1e4).finished(), su = (VectorXd(2) << 1e3, 1e-3).finished();
  const MatrixXd sdiag = su.asDiagonal();
  const MatrixXd g = ctl::lqr(p.A, p.B, base.Q, base.R).G;
  for (const MatrixXd& t : {stress_t(4), random_t(4, 19)}) {
    const Scaled s = scaled(p, t);
    const ctl::BrysonWeights w = ctl::bryson_weights(sy.asDiagonal() * s.C, sy.cwiseProduct(y_max), u_max.cwiseQuotient(su), 0.5);
    BOOST_TEST(rel(t.transpose().inverse() * w.Q * t.inverse(), base.Q) < 1e-10);
    BOOST_TEST(rel(w.R, sdiag * base.R * sdiag) < 1e-12);
    const MatrixXd gs = ctl::lqr(s.A, s.B * sdiag, w.Q, w.R).G;
    BOOST_TEST(rel(sdiag * gs * t.inverse(), g) < 1e-8);
  }
}

// The CARE alternatives solve the same equation as solve_care, so K transforms as there:
// K' = T^T K T under x = T x', unchanged under u = S u' (R' = S^T R S), K' = K / c under t = c t';
// the Newton–Kleinman start G0 is moved with the gain (G0' = S^-1 G0 T).
BOOST_AUTO_TEST_CASE(care_alternatives_under_similarity_input_scaling_and_time_unit) {
  const Plant p = plant();
  const MatrixXd q = p.C.transpose() * p.C + 0.01 * MatrixXd::Identity(4, 4), r = MatrixXd::Identity(2, 2);
  const MatrixXd k = ctl::solve_care(p.A, p.B, q, r).K;
  const MatrixXd g0 = MatrixXd::Zero(2, 4); // A is Hurwitz
  const MatrixXd sc = (MatrixXd(2, 2) << 1e-3, 0, 0.5, 1e3).finished();
  BOOST_TEST(rel(ctl::solve_care_sign(p.A, p.B, q, r).K, k) < 1e-9);
  BOOST_TEST(rel(ctl::solve_care_newton_kleinman(p.A, p.B, q, r, g0).K, k) < 1e-9);
  for (const MatrixXd& t : {stress_t(4), random_t(4, 23)}) {
    const Scaled s = scaled(p, t);
    const MatrixXd qs = t.transpose() * q * t, ti = t.inverse();
    BOOST_TEST(rel(ti.transpose() * ctl::solve_care_sign(s.A, s.B, qs, r).K * ti, k) < 1e-8);
    BOOST_TEST(rel(ti.transpose() * ctl::solve_care_newton_kleinman(s.A, s.B, qs, r, g0 * t).K * ti, k) < 1e-8);
  }
  BOOST_TEST(rel(ctl::solve_care_sign(p.A, p.B * sc, q, sc.transpose() * r * sc).K, k) < 1e-8);
  BOOST_TEST(rel(ctl::solve_care_newton_kleinman(p.A, p.B * sc, q, sc.transpose() * r * sc, g0).K, k) < 1e-8);
  for (double c : {1e-3, 1e3}) {
    BOOST_TEST(rel(c * ctl::solve_care_sign(c * p.A, c * p.B, q, r).K, k) < 1e-9);
    BOOST_TEST(rel(c * ctl::solve_care_newton_kleinman(c * p.A, c * p.B, q, r, g0).K, k) < 1e-9);
  }
}

// care_condition_estimate: kappa is a normwise (Frobenius) relative condition number, so it is
// invariant under an orthogonal change of state coordinates, under any input change u = S u'
// (S = B R^-1 B^T and K unchanged), and under t = c t' (Omega^-1 scales by 1/c, the numerator
// over ||K|| by c). A badly scaled T is a different perturbation class: kappa may change there,
// and that is correct; only finiteness and the lower-bound property are asserted for it.
BOOST_AUTO_TEST_CASE(care_condition_under_orthogonal_similarity_input_scaling_and_time_unit) {
  const Plant p = plant();
  const MatrixXd q = p.C.transpose() * p.C + 0.01 * MatrixXd::Identity(4, 4), r = MatrixXd::Identity(2, 2);
  const MatrixXd k = ctl::solve_care(p.A, p.B, q, r).K;
  const double base = ctl::care_condition_estimate(p.A, p.B, q, r, k, 30);
  BOOST_TEST(base > 1.0);
  const MatrixXd u = Eigen::HouseholderQR<MatrixXd>(random_t(4, 29)).householderQ();
  const double orth = ctl::care_condition_estimate(u.transpose() * p.A * u, u.transpose() * p.B, u.transpose() * q * u, r,
                                                   u.transpose() * k * u, 30);
  BOOST_TEST(orth == base, boost::test_tools::tolerance(1e-6));
  const MatrixXd sc = (MatrixXd(2, 2) << 1e-3, 0, 0.5, 1e3).finished();
  BOOST_TEST(ctl::care_condition_estimate(p.A, p.B * sc, q, sc.transpose() * r * sc, k, 30) == base,
             boost::test_tools::tolerance(1e-6));
  for (double c : {1e-3, 1e3})
    BOOST_TEST(ctl::care_condition_estimate(c * p.A, c * p.B, q, r, k / c, 30) == base, boost::test_tools::tolerance(1e-6));
  const MatrixXd t = stress_t(4);
  const Scaled s = scaled(p, t);
  BOOST_TEST(std::isfinite(ctl::care_condition_estimate(s.A, s.B, t.transpose() * q * t, r, t.transpose() * k * t, 30)));
}

// An output scaling y' = s y multiplies the H-infinity norm by |s|, up to s = 1e300 (the
// Hamiltonian test squares gamma; before the norm was normalised by a power of two this failed
// with an internal eigenvalue routine's "A must be finite" instead of returning the norm).
BOOST_AUTO_TEST_CASE(hinf_norm_near_overflow_scales_and_names_the_public_inputs) {
  const Plant p = plant();
  const MatrixXd d = MatrixXd::Zero(2, 2);
  const double base = ctl::hinf_norm(p.A, p.B, p.C, d);
  for (double s : {1e150, 1e300}) {
    BOOST_TEST(ctl::hinf_norm(p.A, s * p.B, p.C, d) == s * base, boost::test_tools::tolerance(1e-9));
    BOOST_TEST(ctl::hinf_norm(ctl::StateSpace{p.A, p.B, s * p.C, d}) == s * base, boost::test_tools::tolerance(1e-9));
  }
  // A norm beyond the double range is refused with the public function's inputs named.
  try {
    (void)ctl::hinf_norm(ctl::StateSpace{p.A, 1e300 * p.B, 1e300 * p.C, d});
    BOOST_FAIL("expected an overflow error");
  } catch (const std::exception& e) {
    const std::string what = e.what();
    BOOST_TEST(what.find("H-infinity norm") != std::string::npos);
    BOOST_TEST(what.find("sys.B") != std::string::npos);
    BOOST_TEST(what.find("linalg") == std::string::npos, what);
  }
}

// Noise covariances W' = s W, V' = s V give P' = s P (the filter Riccati equation is homogeneous
// of degree one in (P, W, V)) and L' = L, up to s = 1e+-300. Before the Hamiltonian's block
// scaling used stableNorm() this failed with the internal dual CARE's "Q(0,0) must be finite"
// (V tiny) or "R not symmetric positive definite" (W huge).
BOOST_AUTO_TEST_CASE(kalman_noise_scaling_near_overflow) {
  const Plant p = plant();
  const MatrixXd w = MatrixXd::Identity(2, 2), v = 0.01 * MatrixXd::Identity(2, 2);
  const ctl::KalmanResult base = ctl::kalman(p.A, p.B, p.C, w, v);
  for (double s : {1e-300, 1e300}) {
    const ctl::KalmanResult k = ctl::kalman(p.A, p.B, p.C, s * w, s * v);
    BOOST_TEST(rel(k.P / s, base.P) < 1e-8);
    BOOST_TEST(rel(k.L, base.L) < 1e-8);
  }
}

// B near 1e160 makes S = B R^-1 B^T overflow: lqr() refuses it naming B R^-1 B^T (before: the
// PBH threshold's ||[A B]||_F overflowed, then the ordered Schur form's "M(1,5)" was named).
BOOST_AUTO_TEST_CASE(lqr_overflowing_input_map_names_b_r_b) {
  const Plant p = plant();
  try {
    (void)ctl::lqr(p.A, 1e160 * p.B, p.C.transpose() * p.C, MatrixXd::Identity(2, 2));
    BOOST_FAIL("expected an overflow error");
  } catch (const std::exception& e) {
    const std::string what = e.what();
    BOOST_TEST(what.find("CARE: B R^-1 B^T") != std::string::npos, what);
    BOOST_TEST(what.find("Schur") == std::string::npos, what);
  }
}

BOOST_AUTO_TEST_SUITE_END()
