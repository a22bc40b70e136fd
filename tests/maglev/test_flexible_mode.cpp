// Eqs. (3.88)-(3.91): the bending degree of freedom and the separation of theta-ddot, delta-ddot.
#include <boost/test/unit_test.hpp>

#include "expect_error.hpp"
#include "maglev_test_parameters.hpp"
#include "walters/maglev/flexible_mode.hpp"

#include <cmath>

BOOST_AUTO_TEST_SUITE(test_flexible_mode)

namespace mg = walters::maglev;
namespace tt = boost::test_tools;

BOOST_AUTO_TEST_CASE(printed_separation_solves_the_balance_with_aft_pitch_theta_minus_delta) {
  // Independent method: 2x2 solve of (3.89) with (3.90) read as B_A (theta'' - delta'') = M_aft.
  const double b = 2.0e6;
  for (const auto& [body, aft, q0] : {std::tuple{1.0e5, -3.0e4, 0.1}, std::tuple{-2.0e4, 7.0e4, -0.3}}) {
    const auto printed = mg::separate_printed(b, body, aft, q0);
    const auto solved = mg::solve_pitch_bending(b, b / 2.0, body, aft, q0, -1.0);
    BOOST_TEST(printed.delta_ddot == solved.delta_ddot, tt::tolerance(1e-12));
    BOOST_TEST(printed.theta_ddot == solved.theta_ddot, tt::tolerance(1e-12));
    // With (3.90) as printed (theta'' + delta'') the solution is -1/3 of the printed delta''.
    const auto as_printed = mg::solve_pitch_bending(b, b / 2.0, body, aft, q0, 1.0);
    BOOST_TEST(as_printed.delta_ddot == -printed.delta_ddot / 3.0, tt::tolerance(1e-12));
  }
}

BOOST_AUTO_TEST_CASE(spring_alone_oscillates_at_omega_b) {
  // delta'' = -(4/B) k delta with k = omega_B^2 B / 4  =>  delta'' = -omega_B^2 delta (analytic).
  const auto p = maglev_test_parameters();
  const double delta = 1e-3;
  const auto r = mg::separate_printed(p.pitch_inertia, 0.0, mg::spring_moment(p, delta));
  BOOST_TEST(r.delta_ddot == -p.bending_frequency * p.bending_frequency * delta, tt::tolerance(1e-13));
}

BOOST_AUTO_TEST_CASE(zero_state_is_trim_without_drag) {
  // Symmetric coils and the aft-half weight balancing the aft coils (aft_weight_arm = coil_arm).
  auto p = maglev_test_parameters();
  p.drag_area = 0.0;
  p.magnetic_drag_ratio = 0.0;
  const auto r = mg::flexible_rates(p, {}, {}, {});
  for (double v : {r.w, r.q, r.nu, r.u, r.v, r.p, r.r}) BOOST_TEST(std::abs(v) < 1e-10);
  // Printed M_M_aft (coils 2..4, share mg/(n_L/2)) against the aft coils' own moment (3, 4, share
  // mg/n_L), by hand at the nominal gap:
  mg::FlexibleReading printed;
  printed.aft_magnetic_consistent = false;
  const auto gaps = mg::coil_gaps(p, {}, {}, true);
  // consistent: -(mg/(4 cos c)) * 2 * (-l) cos c = mg l / 2; printed: -(mg/(2 cos c)) * (l - 2 l) cos c = mg l / 2
  // (the doubled share and the extra forward coil cancel at the nominal gap only).
  BOOST_TEST(mg::aft_magnetic_moment(p, gaps) == p.mass * p.gravity * p.coil_arm / 2.0, tt::tolerance(1e-13));
  BOOST_TEST(mg::aft_magnetic_moment(p, gaps, printed) == p.mass * p.gravity * p.coil_arm / 2.0,
             tt::tolerance(1e-13));
}

BOOST_AUTO_TEST_CASE(bending_surface_moment_and_aero_terms) {
  const auto p = maglev_test_parameters();
  mg::MaglevControls c;
  c.alpha_B = 0.01;
  const double expected = 0.5 * p.density * p.wing_area * p.wing_arm * p.lift_slope * p.speed * p.speed * 0.01;
  BOOST_TEST(mg::bending_control_moment(p, {}, c) == expected, tt::tolerance(1e-13));
  // M_A_aft at alpha_p = delta: half the whole-surface moment of Eq. (3.78) at alpha_p.
  mg::MaglevState x;
  x.delta = 0.004;
  BOOST_TEST(mg::aft_aero_moment(p, x, {}, {}) == 0.5 * 0.5 * p.density * p.wing_area * p.wing_arm *
                                                       p.lift_slope * p.speed * p.speed * 0.004,
             tt::tolerance(1e-13));
}

BOOST_AUTO_TEST_CASE(bad_input) {
  auto p = maglev_test_parameters();
  p.bending_frequency = 0.0;
  WALTERS_CHECK_DOMAIN_ERROR(mg::spring_moment(p, 0.001), "Eq. (3.91)", "omega_B", "got 0");
  WALTERS_CHECK_DOMAIN_ERROR(mg::flexible_rates(p, {}, {}, {}), "Eq. (3.88)", "omega_B", "got 0");
  p = maglev_test_parameters();
  p.bending_frequency = -3.0;
  WALTERS_CHECK_DOMAIN_ERROR(mg::spring_moment(p, 0.001), "Eq. (3.91)", "omega_B", "got -3");
  WALTERS_CHECK_DOMAIN_ERROR(mg::separate_printed(0.0, 1.0, 1.0), "Eq. (3.91)", "pitch inertia B", "got 0");
  WALTERS_CHECK_DOMAIN_ERROR(mg::solve_pitch_bending(1.0, -1.0, 1.0, 1.0, 0.0, -1.0), "Eq. (3.90)",
                             "aft inertia B_A", "got -1");
  p = maglev_test_parameters();
  p.mass = 0.0;
  WALTERS_CHECK_DOMAIN_ERROR(mg::flexible_rates(p, {}, {}, {}), "Eq. (3.88)", "mass m", "got 0");
}

BOOST_AUTO_TEST_SUITE_END()
