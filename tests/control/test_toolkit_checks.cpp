// Input checks of the control toolkit that once passed a bad call: empty reference and name
// strings of check_state_space(), a non-stabilising K in care_condition_estimate(), an
// unbounded logspace_omega() count.
#include <boost/test/unit_test.hpp>

#include "expect_error.hpp"
#include "walters/control/care.hpp"
#include "walters/control/care_condition.hpp"
#include "walters/control/errors.hpp"
#include "walters/control/frequency_response.hpp"
#include "walters/control/state_space.hpp"

#include <limits>
#include <string>

BOOST_AUTO_TEST_SUITE(test_toolkit_checks)

namespace ctl = walters::control;
using Eigen::MatrixXd;

BOOST_AUTO_TEST_CASE(check_state_space_refuses_empty_strings) {
  const ctl::StateSpace s{-MatrixXd::Identity(1, 1), MatrixXd::Ones(1, 1), MatrixXd::Ones(1, 1), MatrixXd::Zero(1, 1)};
  WALTERS_CHECK_DOMAIN_ERROR(ctl::check_state_space("", "plant", s), "Section 6.2 state space",
                             "reference must be a non-empty string", "got \"\"");
  WALTERS_CHECK_DOMAIN_ERROR(ctl::check_state_space("Section 6.2 LQG", "", s), "Section 6.2 state space",
                             "name must be a non-empty string", "got \"\"");
  BOOST_CHECK_NO_THROW(ctl::check_state_space("Section 6.2 LQG", "plant", s));
}

BOOST_AUTO_TEST_CASE(care_condition_estimate_refuses_a_non_stabilising_k) {
  // xdot = x + u, Q = R = 1: the CARE 2K + 1 - K^2 = 0 has K = 1 +- sqrt(2); only 1 + sqrt(2)
  // stabilises (A - K = -sqrt(2)); 1 - sqrt(2) gives A - K = +sqrt(2).
  const MatrixXd one = MatrixXd::Ones(1, 1);
  const MatrixXd k_bad = MatrixXd::Constant(1, 1, 1.0 - std::sqrt(2.0));
  const MatrixXd k_good = MatrixXd::Constant(1, 1, 1.0 + std::sqrt(2.0));
  bool thrown = false;
  try {
    (void)ctl::care_condition_estimate(one, one, one, one, k_bad);
  } catch (const ctl::convergence_error& e) {
    thrown = true;
    BOOST_TEST(std::string(e.what()).find("A - B R^-1 B^T K must be Hurwitz") != std::string::npos);
  }
  BOOST_TEST(thrown);
  // Closed form for n = 1: Omega(X) = 2 (A - K) X, ||Omega^-1|| = 1 / (2 sqrt 2); terms
  // |Q| + 2|A||K| + |S| K^2 = 1 + 2K + K^2 = (1 + K)^2; kappa = (1 + K)^2 / (2 sqrt(2) K).
  const double k = k_good(0, 0);
  BOOST_TEST(ctl::care_condition_estimate(one, one, one, one, k_good) == (1 + k) * (1 + k) / (2 * std::sqrt(2.0) * k),
             boost::test_tools::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(logspace_omega_count_is_bounded) {
  WALTERS_CHECK_DOMAIN_ERROR(ctl::logspace_omega(1.0, 10.0, std::numeric_limits<int>::max()), "Section 3.3.3 frequency response",
                             "number of frequencies must be <=", "got 2147483647");
  const Eigen::VectorXd w = ctl::logspace_omega(1.0, 100.0, ctl::max_logspace_count);
  BOOST_TEST(w.size() == ctl::max_logspace_count);
  BOOST_TEST(w(w.size() - 1) == 100.0);
}

BOOST_AUTO_TEST_SUITE_END()
