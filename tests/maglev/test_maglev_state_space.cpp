// Central-difference linearisation, trim and LQR of the longitudinal maglev model.
#include <boost/test/unit_test.hpp>

#include "expect_error.hpp"
#include "maglev_test_parameters.hpp"
#include "walters/control/lqr.hpp"
#include "walters/maglev/maglev_state_space.hpp"

#include <cmath>

BOOST_AUTO_TEST_SUITE(test_maglev_state_space)

namespace mg = walters::maglev;
namespace tt = boost::test_tools;

BOOST_AUTO_TEST_CASE(rigid_matrix_entries_match_hand_derivatives) {
  auto p = maglev_test_parameters();
  p.drag_area = 0.0;
  p.magnetic_drag_ratio = 0.0;
  const auto lin = mg::linearise_longitudinal(p, mg::MaglevModel::rigid, false);
  const double cc = std::cos(p.coil_cant);
  // Hand derivatives of (3.77)-(3.78) at the nominal gap (see test_rigid_body_equations.cpp).
  BOOST_TEST(lin.A(0, 1) == 1.0, tt::tolerance(1e-8));
  BOOST_TEST(lin.A(1, 0) == -p.gravity * p.levitation_exponent * cc / p.nominal_gap, tt::tolerance(1e-6));
  BOOST_TEST(lin.A(1, 3) == p.speed, tt::tolerance(1e-8));
  BOOST_TEST(lin.A(3, 2) == -p.mass * p.gravity * p.levitation_exponent * p.coil_arm * p.coil_arm * cc /
                                (p.nominal_gap * p.pitch_inertia),
             tt::tolerance(1e-6));
  // B: dw'/d alpha_z = (1/2) rho S_w C_La u0^2 / m.
  BOOST_TEST(lin.B(1, 0) == 0.5 * p.density * p.wing_area * p.lift_slope * p.speed * p.speed / p.mass,
             tt::tolerance(1e-7));
  // G: dw'/d z_T = -dw'/dz (the track rise closes every gap equally).
  BOOST_TEST(lin.G(1, 0) == -lin.A(1, 0), tt::tolerance(1e-6));
}

BOOST_AUTO_TEST_CASE(trim_residual_vanishes_with_drag) {
  const auto p = maglev_test_parameters();
  for (auto model : {mg::MaglevModel::rigid, mg::MaglevModel::flexible}) {
    const Eigen::VectorXd x = mg::longitudinal_trim(p, model);
    const Eigen::VectorXd r = mg::longitudinal_rates(p, model, x, Eigen::VectorXd::Zero(2), Eigen::Vector2d::Zero());
    BOOST_TEST(r.cwiseAbs().maxCoeff() < 1e-9);
    BOOST_TEST(std::abs(x(0)) < 0.05 * p.nominal_gap); // trim stays near the nominal gap
  }
}

BOOST_AUTO_TEST_CASE(stiff_spring_recovers_rigid_eigenvalues) {
  // Chapter 4 limit: as omega_B grows the 7-DOF rigid-body poles approach the 6-DOF ones.
  auto p = maglev_test_parameters();
  const auto rigid = mg::linearise_longitudinal(p, mg::MaglevModel::rigid, false);
  p.bending_frequency = 2.0 * 3.141592653589793 * 60.0;
  const auto flex = mg::linearise_longitudinal(p, mg::MaglevModel::flexible, false, {}, 1e-7);
  const Eigen::VectorXcd er = rigid.A.eigenvalues();
  const Eigen::VectorXcd ef = flex.A.eigenvalues();
  for (Eigen::Index i = 0; i < er.size(); ++i) {
    double best = 1e300;
    for (Eigen::Index j = 0; j < ef.size(); ++j) best = std::min(best, std::abs(er(i) - ef(j)));
    BOOST_TEST(best < 0.05 * std::abs(er(i)), "rigid pole " << er(i) << " not matched, gap " << best);
  }
}

BOOST_AUTO_TEST_CASE(lqr_with_bending_surface_is_stable) {
  const auto p = maglev_test_parameters();
  const auto lin = mg::linearise_longitudinal(p, mg::MaglevModel::flexible, true);
  const Eigen::MatrixXd q = Eigen::MatrixXd::Identity(6, 6);
  const Eigen::MatrixXd r = Eigen::MatrixXd::Identity(3, 3) * 100.0;
  const auto res = walters::control::lqr(lin.A, lin.B, q, r);
  BOOST_TEST(res.closed_loop_poles.real().maxCoeff() < 0.0);
  BOOST_TEST(lin.B.cols() == 3);
}

BOOST_AUTO_TEST_CASE(bad_input) {
  auto p = maglev_test_parameters();
  p.bending_frequency = 0.0;
  WALTERS_CHECK_DOMAIN_ERROR(mg::longitudinal_trim(p, mg::MaglevModel::flexible), "Eq. (3.77)", "omega_B", "got 0");
  p = maglev_test_parameters();
  WALTERS_CHECK_DOMAIN_ERROR(mg::linearise_longitudinal(p, mg::MaglevModel::rigid, false, {}, -1.0), "Eq. (3.77)",
                             "difference step", "got -1");
  WALTERS_CHECK_DOMAIN_ERROR(mg::longitudinal_rates(p, mg::MaglevModel::rigid, Eigen::VectorXd::Zero(3),
                                                    Eigen::VectorXd::Zero(2), Eigen::Vector2d::Zero()),
                             "Eq. (3.77)", "state vector", "got 3");
}

BOOST_AUTO_TEST_SUITE_END()
