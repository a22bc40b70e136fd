// Eqs. (3.76)-(3.87): trim, symmetry and derivatives of the rigid-body force and moment terms.
#include <boost/test/unit_test.hpp>

#include "expect_error.hpp"
#include "maglev_test_parameters.hpp"
#include "walters/maglev/rigid_body_equations.hpp"

#include <cmath>

BOOST_AUTO_TEST_SUITE(test_rigid_body_equations)

namespace mg = walters::maglev;
namespace tt = boost::test_tools;

namespace {
mg::MaglevParameters no_drag() {
  auto p = maglev_test_parameters();
  p.drag_area = 0.0;
  p.magnetic_drag_ratio = 0.0;
  return p;
}
} // namespace

BOOST_AUTO_TEST_CASE(trim_at_nominal_gap_without_drag) {
  // With no drag, every coil at its nominal gap carries mg/n_L (Z_M = mg) and the symmetric
  // layout gives zero moments: the zero state is an exact equilibrium of all six equations.
  const auto p = no_drag();
  const auto r = mg::rigid_body_rates(p, {}, {}, {});
  for (double v : {r.u, r.v, r.w, r.p, r.q, r.r}) BOOST_TEST(std::abs(v) < 1e-12);
  const auto l = mg::maglev_loads(p, {}, {}, {});
  BOOST_TEST(l.Z_M == p.mass * p.gravity, tt::tolerance(1e-14));
}

BOOST_AUTO_TEST_CASE(thrust_balances_drag_at_nominal_gap) {
  // T0 is defined by T = D_A + D_M at trim (Eq. 3.76 with T restored).
  const auto p = maglev_test_parameters();
  const auto l = mg::maglev_loads(p, {}, {}, {});
  BOOST_TEST(l.T == l.D_A + l.D_M, tt::tolerance(1e-13));
  BOOST_TEST(mg::rigid_body_rates(p, {}, {}, {}).u == 0.0, tt::tolerance(1e-12));
  // As printed (no T) the vehicle decelerates at (D_A + D_M)/m.
  BOOST_TEST(mg::rigid_body_rates(p, {}, {}, {}, false).u == -(l.D_A + l.D_M) / p.mass,
             tt::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(longitudinal_perturbation_gives_no_lateral_load) {
  const auto p = maglev_test_parameters();
  mg::MaglevState x;
  x.z = 0.05;
  x.theta = 0.003;
  x.w = 0.2;
  x.q = 0.01;
  x.u = 3.0;
  mg::MaglevControls c;
  c.alpha_z = 0.02;
  c.alpha_p = -0.01;
  mg::MaglevDisturbance d;
  d.track_z = 0.03;
  d.w_gust = 2.0;
  const auto l = mg::maglev_loads(p, x, c, d);
  // Mirror-symmetric coil pairs: the lateral components cancel (to rounding of mg ~ 6e4 lbf).
  BOOST_TEST(std::abs(l.Y_M) < 1e-9);
  BOOST_TEST(std::abs(l.N_M) < 1e-7);
  BOOST_TEST(std::abs(l.L_M) < 1e-9);
  BOOST_TEST(l.Y_A == 0.0);
  BOOST_TEST(l.N_A == 0.0);
  BOOST_TEST(l.L_A == 0.0);
}

BOOST_AUTO_TEST_CASE(hand_derivatives_match_central_differences) {
  const auto p = no_drag();
  const double h = 1e-6;
  const double mg_ = p.mass * p.gravity, cc = std::cos(p.coil_cant);
  auto loads_at = [&](double z, double theta, double q) {
    mg::MaglevState x;
    x.z = z;
    x.theta = theta;
    x.q = q;
    return mg::maglev_loads(p, x, {}, {});
  };
  // dZ_M/dz = -mg eps_L cos(theta_c) / h0 (differentiate the printed sum at h_n = 0).
  const double dzm = (loads_at(h, 0, 0).Z_M - loads_at(-h, 0, 0).Z_M) / (2 * h);
  BOOST_TEST(dzm == -mg_ * p.levitation_exponent * cc / p.nominal_gap, tt::tolerance(1e-7));
  // dM_M/dtheta = -mg eps_L l_xc^2 cos(theta_c) / h0.
  const double dmm = (loads_at(0, h, 0).M_M - loads_at(0, -h, 0).M_M) / (2 * h);
  BOOST_TEST(dmm == -mg_ * p.levitation_exponent * p.coil_arm * p.coil_arm * cc / p.nominal_gap,
             tt::tolerance(1e-7));
  // dM_A/dq = -1/2 rho S_w l_w^2 C_La u0 (pitch damping term of Eq. 3.78).
  const double dma = (loads_at(0, 0, h).M_A - loads_at(0, 0, -h).M_A) / (2 * h);
  BOOST_TEST(dma == -0.5 * p.density * p.wing_area * p.wing_arm * p.wing_arm * p.lift_slope * p.speed,
             tt::tolerance(1e-7));
}

BOOST_AUTO_TEST_CASE(bad_input) {
  auto p = maglev_test_parameters();
  p.mass = -1.0;
  WALTERS_CHECK_DOMAIN_ERROR(mg::maglev_loads(p, {}, {}, {}), "Eq. (3.76)", "mass m", "got -1");
  p = maglev_test_parameters();
  p.pitch_inertia = 0.0;
  WALTERS_CHECK_DOMAIN_ERROR(mg::rigid_body_rates(p, {}, {}, {}), "Eq. (3.76)", "pitch inertia B", "got 0");
  p = maglev_test_parameters();
  p.speed = 0.0;
  WALTERS_CHECK_DOMAIN_ERROR(mg::trim_thrust_per_coil(p), "Eq. (3.76)", "speed u0", "got 0");
  p = maglev_test_parameters();
  mg::MaglevState x;
  x.z = -0.6; // all gaps closed beyond the track
  WALTERS_CHECK_DOMAIN_ERROR(mg::maglev_loads(p, x, {}, {}), "Eq. (3.76)", "touches");
}

BOOST_AUTO_TEST_SUITE_END()
