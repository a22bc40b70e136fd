// Numerical checks of the lateral set of derivations/maglev_flexible_mode.md ("Lateral set"):
// the Magneplane's Eqs. (3.79)-(3.81) with (3.83), (3.85), (3.87):
// the numerical Jacobian of rigid_body_rates() about trim against a hand linearisation, and the
// decoupling of the lateral from the longitudinal set at zero roll, yaw and side motion.
//
// Hand linearisation (trim: every gap zero, force factor f = (h0/(h0 + h))^eps with
// df/dh = -eps/h0; lev = m g / (n_L cos theta_c); keel Y_mk = -k_Y yb; levers +-l_xc, +-l_xp;
// cant +-theta_c; h_n and yb_n as in coil_gaps.hpp):
//   dY/dy   = -n_L lev (eps/h0) sin^2 theta_c - n_P k_Y
//   dY/dphi = +n_L lev (eps/h0) s sin^2 theta_c - n_P k_Y (R - s)
//   dN/dpsi = -n_L lev (eps/h0) l_xc^2 sin^2 theta_c - n_P k_Y l_xp^2
//   dL/dphi = -n_L lev (eps/h0) s^2 sin^2 theta_c - n_P k_Y (R - s)^2
//   dL/dy   = dY/dphi (the same two terms)
//   dY/dpsi = dN/dy = 0 (fore and aft levers cancel)
// and v-dot = u0 r + Y/m, r-dot = N/C, p-dot = L/A; the control derivatives are
// (1/2) rho u0^2 S_w C_La times 1, l_w, l_wr for alpha_y, alpha_ya, alpha_ro.
#include <boost/test/unit_test.hpp>

#include "maglev_test_parameters.hpp" // tests/support: the round-number set (identities hold for any)
#include "walters/maglev/flexible_mode.hpp"
#include "walters/maglev/rigid_body_equations.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>

BOOST_AUTO_TEST_SUITE(check_maglev_lateral)

namespace mg = walters::maglev;
namespace tt = boost::test_tools;

namespace {

using Field = double mg::MaglevState::*;
// State order: longitudinal x, z, theta, u, w, q; lateral y, phi, psi, v, p, r.
const std::array<Field, 6> longitudinal{&mg::MaglevState::x, &mg::MaglevState::z, &mg::MaglevState::theta,
                                        &mg::MaglevState::u, &mg::MaglevState::w, &mg::MaglevState::q};
const std::array<Field, 6> lateral{&mg::MaglevState::y, &mg::MaglevState::phi, &mg::MaglevState::psi,
                                   &mg::MaglevState::v, &mg::MaglevState::p, &mg::MaglevState::r};

using Rates = std::function<mg::MaglevState(const mg::MaglevState&)>;

// Central difference of rate `out` with respect to state `in` about x0.
double partial(const Rates& f, const mg::MaglevState& x0, Field out, Field in, double h = 1e-6) {
  mg::MaglevState a = x0, b = x0;
  a.*in += h;
  b.*in -= h;
  return (f(a).*out - f(b).*out) / (2.0 * h);
}

struct Hand {
  double dY_dy, dY_dphi, dN_dpsi, dL_dphi;
};

Hand hand(const mg::MaglevParameters& p) {
  const double lev = p.mass * p.gravity / (4.0 * std::cos(p.coil_cant));
  const double k = lev * p.levitation_exponent / p.nominal_gap * std::pow(std::sin(p.coil_cant), 2);
  const double arm = p.magnetic_height - p.cg_depth;
  return {-4.0 * k - 2.0 * p.lateral_stiffness, 4.0 * k * p.cg_depth - 2.0 * p.lateral_stiffness * arm,
          -4.0 * k * p.coil_arm * p.coil_arm - 2.0 * p.lateral_stiffness * p.propulsion_arm * p.propulsion_arm,
          -4.0 * k * p.cg_depth * p.cg_depth - 2.0 * p.lateral_stiffness * arm * arm};
}

} // namespace

BOOST_AUTO_TEST_CASE(lateral_stiffness_matches_the_hand_linearisation) {
  const auto p = maglev_test_parameters();
  const Rates f = [&](const mg::MaglevState& x) { return mg::rigid_body_rates(p, x, {}, {}); };
  const mg::MaglevState trim{};
  const Hand h = hand(p);
  using S = mg::MaglevState;
  BOOST_TEST(partial(f, trim, &S::v, &S::y) == h.dY_dy / p.mass, tt::tolerance(1e-6));
  BOOST_TEST(partial(f, trim, &S::v, &S::phi) == h.dY_dphi / p.mass, tt::tolerance(1e-6));
  BOOST_TEST(partial(f, trim, &S::r, &S::psi) == h.dN_dpsi / p.yaw_inertia, tt::tolerance(1e-6));
  BOOST_TEST(partial(f, trim, &S::p, &S::phi) == h.dL_dphi / p.roll_inertia, tt::tolerance(1e-6));
  BOOST_TEST(partial(f, trim, &S::p, &S::y) == h.dY_dphi / p.roll_inertia, tt::tolerance(1e-6));
  // Fore and aft levers cancel: no side force from yaw, no yaw moment from side motion.
  BOOST_TEST(std::abs(partial(f, trim, &S::v, &S::psi)) < 1e-6 * std::abs(h.dY_dy / p.mass));
  BOOST_TEST(std::abs(partial(f, trim, &S::r, &S::y)) < 1e-6 * std::abs(h.dN_dpsi / p.yaw_inertia));
  // Kinematics (3.83), (3.85), (3.87) and the u0 r term of (3.79).
  BOOST_TEST(partial(f, trim, &S::y, &S::v) == 1.0, tt::tolerance(1e-9));
  BOOST_TEST(partial(f, trim, &S::phi, &S::p) == 1.0, tt::tolerance(1e-9));
  BOOST_TEST(partial(f, trim, &S::psi, &S::r) == 1.0, tt::tolerance(1e-9));
  BOOST_TEST(partial(f, trim, &S::v, &S::r) == p.speed, tt::tolerance(1e-9));
}

BOOST_AUTO_TEST_CASE(lateral_control_derivatives_match_the_hand_linearisation) {
  const auto p = maglev_test_parameters();
  const double qa = 0.5 * p.density * p.speed * p.speed * p.wing_area * p.lift_slope;
  const double h = 1e-6;
  auto rates = [&](double ay, double aya, double aro) {
    mg::MaglevControls c;
    c.alpha_y = ay;
    c.alpha_ya = aya;
    c.alpha_ro = aro;
    return mg::rigid_body_rates(p, {}, c, {});
  };
  BOOST_TEST((rates(h, 0, 0).v - rates(-h, 0, 0).v) / (2 * h) == qa / p.mass, tt::tolerance(1e-7));
  BOOST_TEST((rates(0, h, 0).r - rates(0, -h, 0).r) / (2 * h) == qa * p.wing_arm / p.yaw_inertia, tt::tolerance(1e-7));
  BOOST_TEST((rates(0, 0, h).p - rates(0, 0, -h).p) / (2 * h) == qa * p.roll_arm / p.roll_inertia, tt::tolerance(1e-7));
}

BOOST_AUTO_TEST_CASE(lateral_and_longitudinal_sets_decouple_at_zero_roll_and_yaw) {
  // About trim, and about a perturbed longitudinal state (heave, pitch, speed): no lateral rate
  // depends on a longitudinal state and no longitudinal rate on a lateral state, to first order.
  const auto p = maglev_test_parameters();
  const Rates f = [&](const mg::MaglevState& x) { return mg::rigid_body_rates(p, x, {}, {}); };
  mg::MaglevState perturbed{};
  perturbed.z = 0.02;
  perturbed.theta = 0.001;
  perturbed.u = 3.0;
  perturbed.w = 0.5;
  perturbed.q = 0.002;
  for (const auto& x0 : {mg::MaglevState{}, perturbed}) {
    double scale = 0.0, cross = 0.0;
    for (Field out : lateral)
      for (Field in : lateral) scale = std::max(scale, std::abs(partial(f, x0, out, in)));
    for (Field out : longitudinal)
      for (Field in : longitudinal) scale = std::max(scale, std::abs(partial(f, x0, out, in)));
    for (Field out : lateral)
      for (Field in : longitudinal) cross = std::max(cross, std::abs(partial(f, x0, out, in)));
    for (Field out : longitudinal)
      for (Field in : lateral) cross = std::max(cross, std::abs(partial(f, x0, out, in)));
    BOOST_TEST(scale > 1.0);
    BOOST_TEST(cross < 1e-7 * scale);
  }
}

BOOST_AUTO_TEST_CASE(bending_does_not_enter_the_lateral_set) {
  // "Laterally rigid": with the bending states delta, nu of the 7-DOF model, the lateral rates
  // are unchanged to first order at zero side motion.
  const auto p = maglev_test_parameters();
  const Rates f = [&](const mg::MaglevState& x) { return mg::flexible_rates(p, x, {}, {}); };
  const mg::MaglevState trim{};
  double cross = 0.0;
  for (Field out : lateral)
    for (Field in : {&mg::MaglevState::delta, &mg::MaglevState::nu}) cross = std::max(cross, std::abs(partial(f, trim, out, in)));
  const double own = std::abs(partial(f, trim, &mg::MaglevState::nu, &mg::MaglevState::delta));
  BOOST_TEST(own > 1.0);
  BOOST_TEST(cross < 1e-7 * own);
}

BOOST_AUTO_TEST_SUITE_END()
