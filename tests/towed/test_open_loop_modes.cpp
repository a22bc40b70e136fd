// Open-loop modes of the towed vehicle (3.75) by continuation (walters::towed::open_loop_modes).
#include <boost/test/unit_test.hpp>

#include "walters/towed/open_loop_modes.hpp"
#include "walters/towed/towed_state_space.hpp"
#include "walters/error.hpp"
#include "towed_printed_derivatives.hpp"

#include <cmath>
#include <set>
#include <string>

BOOST_AUTO_TEST_SUITE(test_open_loop_modes)

namespace tw = walters::towed;
namespace tt = boost::test_tools;

namespace {
// The model of Section 5.2.1 with the printed derivatives, k as given.
Eigen::MatrixXd thesis_a(double k) {
  return tw::towed_state_space(towed_printed_body, towed_printed_flight, towed_printed_derivatives(), k).A;
}
} // namespace

BOOST_AUTO_TEST_CASE(modes_cover_the_eigenvalues_with_unique_names) {
  for (const double k : {1000.0, 2742.0, 4000.0}) {
    const Eigen::MatrixXd a = thesis_a(k);
    const auto modes = tw::open_loop_modes(a);
    std::set<std::string> names;
    std::size_t poles = 0;
    const Eigen::VectorXcd ev = a.eigenvalues();
    for (const auto& m : modes) {
      names.insert(m.name);
      BOOST_TEST((m.poles.size() == 1 || m.poles.size() == 2));
      if (m.poles.size() == 1) BOOST_TEST(m.poles[0].imag() == 0.0); // a real root is alone
      for (const auto& z : m.poles) {
        ++poles;
        double best = 1e300;
        for (Eigen::Index i = 0; i < ev.size(); ++i) best = std::min(best, std::abs(ev(i) - z));
        BOOST_TEST(best <= 1e-9 * std::max(1.0, std::abs(z)));
      }
    }
    BOOST_TEST(poles == 6u);
    BOOST_TEST(names.size() == modes.size());
  }
}

BOOST_AUTO_TEST_CASE(names_do_not_depend_on_units) {
  // u, w in ft/s instead of m/s, angles in degrees: D A D^-1.
  const Eigen::MatrixXd a = thesis_a(2742.0);
  Eigen::VectorXd d(6);
  const double ft = 1.0 / 0.3048, deg = 180.0 / 3.141592653589793;
  d << ft, ft, deg, deg, deg, deg;
  const auto ma = tw::open_loop_modes(a);
  const auto mb = tw::open_loop_modes(d.asDiagonal() * a * d.cwiseInverse().asDiagonal());
  BOOST_TEST_REQUIRE(ma.size() == mb.size());
  for (std::size_t i = 0; i < ma.size(); ++i) {
    BOOST_TEST(ma[i].name == mb[i].name);
    BOOST_TEST(ma[i].omega_rad_s == mb[i].omega_rad_s, tt::tolerance(1e-9));
  }
}

BOOST_AUTO_TEST_CASE(a_stiff_spring_gives_a_bending_pair_near_the_spring_frequency) {
  // As k grows the bending subsystem dominates its own block: omega_bending / sqrt(-a65)
  // -> 1 (a65 = g_delta, Eq. (3.75)); at k = 1e6 within 2 %.
  const Eigen::MatrixXd a = thesis_a(1e6);
  const auto modes = tw::open_loop_modes(a);
  bool found = false;
  for (const auto& m : modes)
    if (m.name == "bending") {
      found = true;
      BOOST_TEST(m.omega_rad_s == std::sqrt(-a(5, 4)), tt::tolerance(0.02));
    }
  BOOST_TEST(found);
}

BOOST_AUTO_TEST_CASE(a_matrix_not_6x6_is_refused) {
  BOOST_CHECK_THROW((void)tw::open_loop_modes(Eigen::MatrixXd::Identity(4, 4)), walters::domain_error);
}

BOOST_AUTO_TEST_SUITE_END()
