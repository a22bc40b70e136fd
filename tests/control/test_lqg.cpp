// LQG, LQG/LTR, loop margins and the state-space helpers (walters/control/lqg.hpp,
// loop_margins.hpp, state_space.hpp): separation principle, Doyle's 1978 example, loop
// transfer recovery, and margins of loops with classical closed-form answers.
#include <boost/test/unit_test.hpp>

#include "walters/control/frequency_response.hpp"
#include "walters/control/lqg.hpp"
#include "walters/control/loop_margins.hpp"
#include "walters/control/lqr.hpp"
#include "walters/control/synthesis_errors.hpp"
#include "walters/error.hpp"

#include "walters/linalg/lapack.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <random>
#include <vector>

BOOST_AUTO_TEST_SUITE(test_lqg)

namespace ctl = walters::control;
using Eigen::MatrixXd;
using cd = std::complex<double>;

namespace {
MatrixXd m1(double v) { return MatrixXd::Constant(1, 1, v); }
std::vector<cd> sorted(const Eigen::VectorXcd& v) {
  std::vector<cd> out(v.data(), v.data() + v.size());
  std::sort(out.begin(), out.end(), [](cd a, cd b) { return a.real() != b.real() ? a.real() < b.real() : a.imag() < b.imag(); });
  return out;
}
// Largest real part of the Doyle loop with input gain m, built directly (independent of
// loop_margins): [A, -m B K; L C, A - B K - L C].
bool doyle_stable(const ctl::LqgResult& r, const MatrixXd& a, const MatrixXd& b, const MatrixXd& c, double m) {
  MatrixXd mm(4, 4);
  mm << a, -m * b * r.K, r.L * c, a - b * r.K - r.L * c;
  return walters::linalg::eigenvalues(mm).real().maxCoeff() < 0.0;
}
} // namespace

BOOST_AUTO_TEST_CASE(separation_principle) {
  // The LQG closed-loop poles are eig(A - BK) with eig(A - LC) (separation principle).
  std::mt19937 gen(7);
  std::normal_distribution<double> nd;
  const auto rnd = [&](int r, int c) { return MatrixXd::NullaryExpr(r, c, [&] { return nd(gen); }); };
  for (int trial = 0; trial < 5; ++trial) {
    const MatrixXd a = rnd(4, 4), b = rnd(4, 2), c = rnd(2, 4), g = rnd(4, 3);
    const MatrixXd q = MatrixXd::Identity(4, 4), r = MatrixXd::Identity(2, 2);
    const auto res = ctl::lqg(a, b, c, q, r, g, MatrixXd::Identity(3, 3), 0.5 * MatrixXd::Identity(2, 2));
    Eigen::VectorXcd both(8);
    both << walters::linalg::eigenvalues(a - b * res.K), walters::linalg::eigenvalues(a - res.L * c);
    const auto x = sorted(res.closed_loop_poles), y = sorted(both);
    for (std::size_t i = 0; i < x.size(); ++i) BOOST_TEST(std::abs(x[i] - y[i]) <= 1e-8 * (1.0 + std::abs(y[i])));
    // close_loop() of plant and controller gives the same poles.
    ctl::StateSpace plant{a, (MatrixXd(4, 5) << g, b).finished(), (MatrixXd(6, 4) << MatrixXd::Identity(4, 4), c).finished(),
                          MatrixXd::Zero(6, 5)};
    const auto cl = ctl::close_loop(plant, res.controller, 3, 4);
    const auto z = sorted(ctl::poles(cl));
    for (std::size_t i = 0; i < z.size(); ++i) BOOST_TEST(std::abs(z[i] - y[i]) <= 1e-8 * (1.0 + std::abs(y[i])));
  }
}

BOOST_AUTO_TEST_CASE(doyle_1978_there_are_none) {
  // J. C. Doyle, IEEE Trans. Automat. Control 23 (1978) 756-757: A = [1 1; 0 1], B = [0; 1],
  // C = [1 0], Q = q [1 1]^T[1 1], R = 1, G = [1; 1], W = sigma, V = 1. Closed forms from the
  // paper: K = f [1 1], L = d [1; 1], f = 2 + sqrt(4 + q), d = 2 + sqrt(4 + sigma). The stable
  // range of the input gain shrinks to {1} as q = sigma grows. (Beyond q = 1e4 the regulator
  // pole near -1/(f - 2) is nearer the axis than the CARE tolerance 1e-8 ||H||.)
  const MatrixXd a = (MatrixXd(2, 2) << 1, 1, 0, 1).finished(), b = (MatrixXd(2, 1) << 0, 1).finished();
  const MatrixXd c = (MatrixXd(1, 2) << 1, 0).finished(), g = (MatrixXd(2, 1) << 1, 1).finished();
  double previous_width = 1e300;
  for (double q : {1.0, 1e2, 1e3, 1e4}) {
    const MatrixXd qq = q * (MatrixXd(2, 2) << 1, 1, 1, 1).finished();
    const auto r = ctl::lqg(a, b, c, qq, m1(1.0), g, m1(q), m1(1.0));
    const double f = 2.0 + std::sqrt(4.0 + q);
    BOOST_TEST(r.K(0, 0) == f, boost::test_tools::tolerance(1e-9));
    BOOST_TEST(r.K(0, 1) == f, boost::test_tools::tolerance(1e-9));
    BOOST_TEST(r.L(0, 0) == f, boost::test_tools::tolerance(1e-9));
    BOOST_TEST(r.L(1, 0) == f, boost::test_tools::tolerance(1e-9));
    const ctl::StateSpace plant{a, b, c, MatrixXd::Zero(1, 1)};
    const auto mg = ctl::loop_margins(ctl::plant_input_loop(plant, r.controller));
    const double lo = mg.channels[0].gain_lower, hi = mg.channels[0].gain_upper;
    // Independent: the directly built loop is stable just inside and unstable just outside.
    BOOST_TEST(doyle_stable(r, a, b, c, lo * (1 + 1e-6)));
    BOOST_TEST(!doyle_stable(r, a, b, c, lo * (1 - 1e-6)));
    BOOST_TEST(doyle_stable(r, a, b, c, 1.0 + (hi - 1.0) * (1 - 1e-4)));
    BOOST_TEST(!doyle_stable(r, a, b, c, 1.0 + (hi - 1.0) * (1 + 1e-4)));
    const double width = hi - lo;
    BOOST_TEST(width < previous_width);
    previous_width = width;
    if (q >= 1e4) BOOST_TEST(width < 0.02);
  }
}

BOOST_AUTO_TEST_CASE(margins_of_classical_loops) {
  // L(s) = k0/(s+1)^3: phase crossover at omega = sqrt(3), |L| = k0/8, so gain_upper = 8/k0;
  // gain crossover (1 + w^2)^(3/2) = k0, phase margin 180 - 3 atan(w) degrees (Bode algebra).
  for (double k0 : {2.0, 4.0}) {
    ctl::StateSpace l;
    l.A = (MatrixXd(3, 3) << -1, 1, 0, 0, -1, 1, 0, 0, -1).finished();
    l.B = (MatrixXd(3, 1) << 0, 0, 1).finished();
    l.C = (MatrixXd(1, 3) << k0, 0, 0).finished();
    l.D = MatrixXd::Zero(1, 1);
    const auto mg = ctl::loop_margins(l);
    BOOST_TEST(mg.channels[0].gain_upper == 8.0 / k0, boost::test_tools::tolerance(1e-8));
    BOOST_TEST(mg.channels[0].gain_lower == 0.0);
    const double w = std::sqrt(std::pow(k0, 2.0 / 3.0) - 1.0);
    BOOST_TEST(mg.channels[0].phase_margin_deg == 180.0 - 3.0 * std::atan(w) * 180.0 / std::numbers::pi,
               boost::test_tools::tolerance(1e-7));
  }
  // L(s) = 1/s: infinite gain margin, phase margin 90 degrees; unstable at k = 0 exactly.
  ctl::StateSpace l{m1(0.0), m1(1.0), m1(1.0), m1(0.0)};
  const auto mg = ctl::loop_margins(l);
  BOOST_TEST(std::isinf(mg.channels[0].gain_upper));
  BOOST_TEST(mg.channels[0].phase_margin_deg == 90.0, boost::test_tools::tolerance(1e-8));
  // LQR at the plant input: at least (1/2, inf) and 60 degrees (Safonov-Athans guarantee).
  const MatrixXd a = (MatrixXd(2, 2) << 0, 1, 2, -1).finished(), b = (MatrixXd(2, 1) << 0, 1).finished();
  const auto k = ctl::lqr(a, b, MatrixXd::Identity(2, 2), m1(0.1));
  const auto lm = ctl::loop_margins(ctl::StateSpace{a, b, k.G, m1(0.0)});
  BOOST_TEST(lm.worst_gain_lower <= 0.5);
  BOOST_TEST(std::isinf(lm.worst_gain_upper));
  BOOST_TEST(lm.worst_phase_margin_deg >= 60.0);
  BOOST_CHECK_THROW((void)ctl::loop_margins(ctl::StateSpace{m1(1.0), m1(1.0), m1(0.5), m1(0.0)}), ctl::unstable_system_error);
  BOOST_CHECK_THROW((void)ctl::loop_margins(ctl::StateSpace{m1(-1.0), m1(1.0), m1(0.5), m1(1.0)}), ctl::dimension_error);
}

BOOST_AUTO_TEST_CASE(ltr_recovers_the_lqr_loop) {
  // Minimum-phase plant P(s) = (s + 2)/((s - 1)(s + 3)): as q grows the LQG loop at the plant
  // input tends to the LQR loop K(sI - A)^{-1}B (Doyle and Stein 1979) at every frequency.
  const MatrixXd a = (MatrixXd(2, 2) << 0, 1, 3, -2).finished(), b = (MatrixXd(2, 1) << 0, 1).finished();
  const MatrixXd c = (MatrixXd(1, 2) << 2, 1).finished();
  const MatrixXd q = MatrixXd::Identity(2, 2), r = m1(1.0);
  const auto k = ctl::lqr(a, b, q, r);
  const Eigen::VectorXd omega = ctl::logspace_omega(1e-2, 1e2, 200);
  const auto lqr_fr = ctl::frequency_response(a, b, k.G, m1(0.0), omega);
  const double lqr_pm = ctl::loop_margins(ctl::StateSpace{a, b, k.G, m1(0.0)}).worst_phase_margin_deg;
  double previous = 1e300;
  const ctl::StateSpace plant{a, b, c, m1(0.0)};
  for (double qq : {1.0, 1e2, 1e4, 1e6, 1e8}) {
    const auto res = ctl::lqg_ltr(a, b, c, q, r, b, m1(1.0), m1(1.0), qq);
    const auto loop = ctl::plant_input_loop(plant, res.controller);
    const auto fr = ctl::frequency_response(loop.A, loop.B, loop.C, loop.D, omega);
    double err = 0.0;
    for (Eigen::Index i = 0; i < omega.size(); ++i)
      err = std::max(err, std::abs(fr.values[i](0, 0) - lqr_fr.values[i](0, 0)) / std::abs(1.0 + lqr_fr.values[i](0, 0)));
    BOOST_TEST(err < previous);
    previous = err;
    if (qq >= 1e8) {
      BOOST_TEST(err < 0.01);
      BOOST_TEST(ctl::loop_margins(loop).worst_phase_margin_deg >= 0.9 * lqr_pm);
    }
  }
  BOOST_CHECK_THROW((void)ctl::lqg_ltr(a, b, c, q, r, b, m1(1.0), m1(1.0), -1.0), walters::domain_error);
}

BOOST_AUTO_TEST_CASE(lqg_preconditions) {
  const MatrixXd a = (MatrixXd(2, 2) << 1, 0, 0, -1).finished();
  const MatrixXd b = (MatrixXd(2, 1) << 1, 0).finished(), c = (MatrixXd(1, 2) << 1, 0).finished();
  const MatrixXd q = MatrixXd::Identity(2, 2), g = MatrixXd::Identity(2, 2), w = MatrixXd::Identity(2, 2);
  BOOST_CHECK_THROW((void)ctl::lqg(a, b, c, q, m1(0.0), g, w, m1(1.0)), ctl::r_not_positive_definite_error);
  BOOST_CHECK_THROW((void)ctl::lqg(a, b, c, q, m1(1.0), g, w, m1(0.0)), ctl::covariance_error);
  const MatrixXd b_bad = (MatrixXd(2, 1) << 0, 1).finished(); // lambda = 1 uncontrollable
  BOOST_CHECK_THROW((void)ctl::lqg(a, b_bad, c, q, m1(1.0), g, w, m1(1.0)), ctl::not_stabilisable_error);
  const MatrixXd c_bad = (MatrixXd(1, 2) << 0, 1).finished(); // lambda = 1 unobservable
  BOOST_CHECK_THROW((void)ctl::lqg(a, b, c_bad, q, m1(1.0), g, w, m1(1.0)), ctl::not_detectable_error);
  BOOST_CHECK_THROW((void)ctl::lqg(a, b, MatrixXd::Ones(1, 3), q, m1(1.0), g, w, m1(1.0)), ctl::dimension_error);
}

BOOST_AUTO_TEST_CASE(h2_norm_closed_form) {
  // ||1/(s + a)||_2 = 1/sqrt(2a); ||w^2/(s^2 + 2 z w s + w^2)||_2^2 = w/(4 z) (residue calculus).
  BOOST_TEST(ctl::h2_norm(ctl::StateSpace{m1(-2.0), m1(1.0), m1(1.0), m1(0.0)}) == 0.5, boost::test_tools::tolerance(1e-12));
  const double w = 3.0, z = 0.2;
  const ctl::StateSpace s{(MatrixXd(2, 2) << 0, 1, -w * w, -2 * z * w).finished(), (MatrixXd(2, 1) << 0, w * w).finished(),
                          (MatrixXd(1, 2) << 1, 0).finished(), m1(0.0)};
  BOOST_TEST(ctl::h2_norm(s) == std::sqrt(w / (4 * z)), boost::test_tools::tolerance(1e-10));
  BOOST_CHECK_THROW((void)ctl::h2_norm(ctl::StateSpace{m1(1.0), m1(1.0), m1(1.0), m1(0.0)}), ctl::unstable_system_error);
  BOOST_CHECK_THROW((void)ctl::h2_norm(ctl::StateSpace{m1(-1.0), m1(1.0), m1(1.0), m1(1.0)}), ctl::dimension_error);
}

BOOST_AUTO_TEST_CASE(static_controller_shapes) {
  // A static gain u = -2 y (no controller state: A 0x0) on xdot = x + u, y = x closes to
  // xdot = (1 - 2) x (algebra).
  const ctl::StateSpace plant{m1(1.0), m1(1.0), m1(1.0), m1(0.0)};
  const ctl::StateSpace gain{MatrixXd(0, 0), MatrixXd(0, 1), MatrixXd(1, 0), m1(-2.0)};
  const auto cl = ctl::close_loop(plant, gain, 0, 0);
  BOOST_TEST(cl.A.rows() == 1);
  BOOST_TEST(cl.A(0, 0) == -1.0);
  BOOST_TEST(ctl::plant_input_loop(plant, gain).C(0, 0) == 2.0); // -D_K C = 2
  // An empty A that is not 0x0 is no static gain (state_space.hpp: A is n x n). It was accepted
  // (and failed an Eigen size assertion in a debug build).
  const ctl::StateSpace bad{MatrixXd(0, 3), MatrixXd(0, 1), MatrixXd(1, 0), m1(-2.0)};
  BOOST_CHECK_THROW((void)ctl::close_loop(plant, bad, 0, 0), ctl::dimension_error);
  BOOST_CHECK_THROW((void)ctl::plant_input_loop(plant, bad), ctl::dimension_error);
}

BOOST_AUTO_TEST_CASE(h2_norm_at_extreme_scales) {
  // ||c b/(s + 1)||_2 = |c b|/sqrt(2) (residue calculus), also where b^2 or c^2 overflows: the
  // norm was returned as inf for c = 1e200, and b = 1e200 was rejected as a non-finite B B^T.
  const auto h2 = [](double b, double c) { return ctl::h2_norm(ctl::StateSpace{m1(-1.0), m1(b), m1(c), m1(0.0)}); };
  BOOST_TEST(h2(1.0, 1e200) == 1e200 / std::sqrt(2.0), boost::test_tools::tolerance(1e-12));
  BOOST_TEST(h2(1e200, 1e-200) == 1.0 / std::sqrt(2.0), boost::test_tools::tolerance(1e-12));
  BOOST_TEST(h2(0.0, 1.0) == 0.0);
  // A norm beyond the double range is an error, not an infinity.
  BOOST_CHECK_THROW((void)h2(1e200, 1e200), walters::domain_error);
}

BOOST_AUTO_TEST_SUITE_END()
