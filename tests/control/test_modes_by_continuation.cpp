// Open-loop modes named by continuation from uncoupled subsystems (walters::control).
#include <boost/test/unit_test.hpp>

#include "walters/control/modes_by_continuation.hpp"
#include "walters/error.hpp"

#include <cmath>
#include <string>

BOOST_AUTO_TEST_SUITE(test_modes_by_continuation)

namespace ctl = walters::control;
namespace tt = boost::test_tools;

namespace {
// Two oscillators x'' + 2 zeta w x' + w^2 x = 0: (w, zeta) = (2, 0.1) and (10, 0.1), states
// (x1, v1, x2, v2); `c` couples the two velocities.
Eigen::MatrixXd oscillators(double c) {
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(4, 4);
  a(0, 1) = 1;
  a(1, 0) = -4;
  a(1, 1) = -0.4;
  a(2, 3) = 1;
  a(3, 2) = -100;
  a(3, 3) = -2;
  a(1, 3) = c;
  a(3, 1) = c;
  return a;
}
const std::vector<ctl::StateGroup> two_groups{{{0, 1}, {"slow"}}, {{2, 3}, {"fast"}}};

const ctl::NamedMode& find(const std::vector<ctl::NamedMode>& modes, const std::string& name) {
  for (const auto& m : modes)
    if (m.name == name) return m;
  BOOST_FAIL("no mode " + name);
  return modes.front();
}
} // namespace

BOOST_AUTO_TEST_CASE(uncoupled_oscillators_keep_their_names_and_analytic_values) {
  const auto modes = ctl::modes_by_continuation(oscillators(0.0), two_groups);
  BOOST_TEST_REQUIRE(modes.size() == 2u);
  // Expected: omega_n and zeta of each oscillator (analytic); poles -zeta w +- i w sqrt(1 - zeta^2).
  const auto& s = find(modes, "slow");
  BOOST_TEST(s.omega_rad_s == 2.0, tt::tolerance(1e-12));
  BOOST_TEST(s.damping == 0.1, tt::tolerance(1e-12));
  BOOST_TEST(s.poles.size() == 2u);
  BOOST_TEST(s.poles[0].imag() == 2.0 * std::sqrt(0.99), tt::tolerance(1e-12));
  BOOST_TEST(s.stable);
  const auto& f = find(modes, "fast");
  BOOST_TEST(f.omega_rad_s == 10.0, tt::tolerance(1e-12));
  BOOST_TEST(f.damping == 0.1, tt::tolerance(1e-12));
  BOOST_TEST(modes[0].name == "slow"); // ordered by |lambda|
}

BOOST_AUTO_TEST_CASE(weak_coupling_moves_the_poles_little_and_keeps_the_names) {
  const auto modes = ctl::modes_by_continuation(oscillators(0.05), two_groups);
  BOOST_TEST_REQUIRE(modes.size() == 2u);
  // Perturbation of a simple eigenvalue is O(c^2 / (w2^2 - w1^2)) here: far below 1 %.
  BOOST_TEST(find(modes, "slow").omega_rad_s == 2.0, tt::tolerance(1e-2));
  BOOST_TEST(find(modes, "fast").omega_rad_s == 10.0, tt::tolerance(1e-2));
}

BOOST_AUTO_TEST_CASE(two_real_roots_are_two_modes_never_one) {
  // x'' = 9 x: roots +3 and -3 (analytic).
  Eigen::MatrixXd a(2, 2);
  a << 0, 1, 9, 0;
  const auto modes = ctl::modes_by_continuation(a, {{{0, 1}, {"bending"}}});
  BOOST_TEST_REQUIRE(modes.size() == 2u);
  const auto& up = find(modes, "bending_divergence");
  const auto& down = find(modes, "bending_subsidence");
  BOOST_TEST(up.poles.size() == 1u);
  BOOST_TEST(up.poles[0].real() == 3.0, tt::tolerance(1e-12));
  BOOST_TEST(!up.stable);
  BOOST_TEST(up.damping == -1.0, tt::tolerance(1e-12));
  BOOST_TEST(down.poles[0].real() == -3.0, tt::tolerance(1e-12));
  BOOST_TEST(down.stable);
}

BOOST_AUTO_TEST_CASE(a_pair_formed_by_two_groups_is_named_by_both) {
  // [[-1, c], [-c, -1.2]]: eigenvalues -1.1 +- sqrt(0.01 - c^2) (analytic); c = 0.5 gives the
  // pair -1.1 +- i sqrt(0.24) out of the real roots -1 (x) and -1.2 (y) of the uncoupled model.
  Eigen::MatrixXd a(2, 2);
  a << -1, 0.5, -0.5, -1.2;
  const auto modes = ctl::modes_by_continuation(a, {{{0}, {"x"}}, {{1}, {"y"}}});
  BOOST_TEST_REQUIRE(modes.size() == 1u);
  BOOST_TEST(modes[0].name == "x+y");
  BOOST_TEST(modes[0].poles[0].real() == -1.1, tt::tolerance(1e-12));
  BOOST_TEST(modes[0].poles[0].imag() == std::sqrt(0.24), tt::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(names_do_not_depend_on_units) {
  // D A D^-1 for a diagonal D (a change of units of each state) has the same eigenvalues and,
  // the split being kept, the same names.
  const Eigen::MatrixXd a = oscillators(3.0);
  Eigen::VectorXd d(4);
  d << 1.0, 1e3, 0.3048, 1e-3;
  const Eigen::MatrixXd b = d.asDiagonal() * a * d.cwiseInverse().asDiagonal();
  const auto ma = ctl::modes_by_continuation(a, two_groups);
  const auto mb = ctl::modes_by_continuation(b, two_groups);
  BOOST_TEST_REQUIRE(ma.size() == mb.size());
  for (std::size_t i = 0; i < ma.size(); ++i) {
    BOOST_TEST(ma[i].name == mb[i].name);
    BOOST_TEST(ma[i].omega_rad_s == mb[i].omega_rad_s, tt::tolerance(1e-9));
  }
}

BOOST_AUTO_TEST_CASE(every_pole_of_a_is_in_exactly_one_mode) {
  const Eigen::MatrixXd a = oscillators(20.0);
  const auto modes = ctl::modes_by_continuation(a, two_groups);
  std::size_t count = 0;
  const Eigen::VectorXcd ev = a.eigenvalues();
  for (const auto& m : modes)
    for (const auto& z : m.poles) {
      ++count;
      double best = 1e300;
      for (Eigen::Index i = 0; i < ev.size(); ++i) best = std::min(best, std::abs(ev(i) - z));
      BOOST_TEST(best < 1e-9);
    }
  BOOST_TEST(count == 4u);
}

BOOST_AUTO_TEST_CASE(bad_inputs_are_refused_with_the_rule) {
  auto message = [](auto f) {
    try {
      f();
    } catch (const walters::domain_error& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  Eigen::MatrixXd nan_a = oscillators(0.0);
  nan_a(1, 2) = std::nan("");
  BOOST_TEST(message([&] { (void)ctl::modes_by_continuation(nan_a, two_groups); }).find("A(1,2) must be finite, got nan") != std::string::npos);
  BOOST_TEST(message([] { (void)ctl::modes_by_continuation(Eigen::MatrixXd::Zero(2, 3), {{{0, 1}, {"x"}}}); }).find("square") != std::string::npos);
  BOOST_TEST(message([] { (void)ctl::modes_by_continuation(oscillators(0.0), {{{0, 1}, {"a"}}, {{1, 2, 3}, {"b", "c"}}}); }).find("one group only") != std::string::npos);
  BOOST_TEST(message([] { (void)ctl::modes_by_continuation(oscillators(0.0), {{{0, 1}, {"a"}}}); }).find("cover every state") != std::string::npos);
  BOOST_TEST(message([] { (void)ctl::modes_by_continuation(oscillators(0.0), {{{0, 1, 2, 3}, {"a"}}}); }).find("at least 2 names") != std::string::npos);
  BOOST_TEST(message([] { (void)ctl::modes_by_continuation(oscillators(0.0), {{{0, 1}, {""}}, {{2, 3}, {"b"}}}); }).find("non-empty") != std::string::npos);
  BOOST_TEST(message([] { (void)ctl::modes_by_continuation(oscillators(0.0), {{{0, 7}, {"a"}}, {{1, 2, 3}, {"b", "c"}}}); }).find("in [0, 3]") != std::string::npos);
}

BOOST_AUTO_TEST_SUITE_END()
