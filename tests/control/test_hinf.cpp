// H-infinity norm and synthesis (walters/control/hinf.hpp): closed-form peaks, a scalar
// synthesis problem whose optimal gamma follows from the scalar Riccati equations in closed
// form, the achieved closed-loop norm, and every precondition.
#include <boost/test/unit_test.hpp>

#include "expect_error.hpp"
#include "hinf_test_plant.hpp"
#include "walters/control/hinf.hpp"
#include "walters/control/synthesis_errors.hpp"
#include "walters/error.hpp"

#include <cmath>
#include <random>

BOOST_AUTO_TEST_SUITE(test_hinf)

namespace ctl = walters::control;
using Eigen::MatrixXd;

namespace {
MatrixXd m1(double v) { return MatrixXd::Constant(1, 1, v); }

ctl::StateSpace second_order(double wn, double zeta) {
  return {(MatrixXd(2, 2) << 0, 1, -wn * wn, -2 * zeta * wn).finished(), (MatrixXd(2, 1) << 0, wn * wn).finished(),
          (MatrixXd(1, 2) << 1, 0).finished(), m1(0.0)};
}

ctl::StateSpace as_system(const ctl::GeneralizedPlant& p) {
  ctl::StateSpace s;
  s.A = p.A;
  s.B.resize(p.A.rows(), p.B1.cols() + p.B2.cols());
  s.B << p.B1, p.B2;
  s.C.resize(p.C1.rows() + p.C2.rows(), p.A.rows());
  s.C << p.C1, p.C2;
  s.D.resize(s.C.rows(), s.B.cols());
  s.D << p.D11, p.D12, p.D21, p.D22;
  return s;
}
} // namespace

BOOST_AUTO_TEST_CASE(norms_with_closed_form_peaks) {
  // 1/(s + a): peak 1/a at omega = 0.
  for (double a : {0.1, 1.0, 50.0}) {
    const auto r = ctl::hinf_norm_peak(ctl::StateSpace{m1(-a), m1(1.0), m1(1.0), m1(0.0)});
    BOOST_TEST(r.norm == 1.0 / a, boost::test_tools::tolerance(1e-9));
    BOOST_TEST(r.omega == 0.0);
  }
  // Second order, zeta < 1/sqrt(2): peak 1/(2 zeta sqrt(1 - zeta^2)) at wn sqrt(1 - 2 zeta^2).
  struct Row { double wn, zeta; };
  for (const Row& row : {Row{1.0, 0.3}, Row{10.0, 0.05}, Row{40.0, 1e-3}, Row{0.2, 0.6}}) {
    const auto r = ctl::hinf_norm_peak(second_order(row.wn, row.zeta));
    const double peak = 1.0 / (2 * row.zeta * std::sqrt(1 - row.zeta * row.zeta));
    BOOST_TEST(r.norm == peak, boost::test_tools::tolerance(1e-8));
    BOOST_TEST(r.omega == row.wn * std::sqrt(1 - 2 * row.zeta * row.zeta), boost::test_tools::tolerance(1e-4));
  }
  // zeta >= 1/sqrt(2): no resonance, the peak is the DC gain 1.
  BOOST_TEST(ctl::hinf_norm(second_order(3.0, 0.9).A, second_order(3.0, 0.9).B, second_order(3.0, 0.9).C, m1(0.0)) == 1.0,
             boost::test_tools::tolerance(1e-9));
  // All-pass (s - 1)/(s + 1) = 1 - 2/(s + 1): |G| = 1 at every frequency.
  BOOST_TEST(ctl::hinf_norm(m1(-1.0), m1(1.0), m1(-2.0), m1(1.0)) == 1.0, boost::test_tools::tolerance(1e-9));
  // MIMO diag(1/(s+1), 2/(s+3), 5 w^2/(s^2 + 0.2 w s + w^2)) at w = 4: max(1, 2/3, 5/(2*0.1*sqrt(0.99))).
  MatrixXd a = MatrixXd::Zero(4, 4), b = MatrixXd::Zero(4, 3), c = MatrixXd::Zero(3, 4);
  a(0, 0) = -1, a(1, 1) = -3, a(2, 3) = 1, a(3, 2) = -16, a(3, 3) = -0.8;
  b(0, 0) = 1, b(1, 1) = 2, b(3, 2) = 5 * 16;
  c(0, 0) = 1, c(1, 1) = 1, c(2, 2) = 1;
  BOOST_TEST(ctl::hinf_norm(a, b, c, MatrixXd::Zero(3, 3)) == 5.0 / (0.2 * std::sqrt(0.99)), boost::test_tools::tolerance(1e-8));
}

BOOST_AUTO_TEST_CASE(norm_preconditions) {
  BOOST_CHECK_THROW((void)ctl::hinf_norm(m1(1.0), m1(1.0), m1(1.0), m1(0.0)), ctl::unstable_system_error);
  BOOST_CHECK_THROW((void)ctl::hinf_norm(m1(0.0), m1(1.0), m1(1.0), m1(0.0)), ctl::unstable_system_error);
  BOOST_CHECK_THROW((void)ctl::hinf_norm(m1(-1.0), MatrixXd::Ones(2, 1), m1(1.0), m1(0.0)), ctl::dimension_error);
  BOOST_CHECK_THROW((void)ctl::hinf_norm(m1(-1.0), m1(std::nan("")), m1(1.0), m1(0.0)), ctl::non_finite_error);
}

BOOST_AUTO_TEST_CASE(scalar_synthesis_known_gamma) {
  for (double a : {-1.0, 0.0, 1.0, 3.0}) {
    const auto p = scalar_hinf_plant(a);
    ctl::HinfOptions o;
    o.relative_tolerance = 1e-8;
    const auto r = ctl::hinf_synthesis(p, o);
    const double g = scalar_gamma_opt(a);
    BOOST_TEST(r.gamma == g, boost::test_tools::tolerance(1e-6));
    BOOST_TEST(r.gamma_lower <= g * (1 + 1e-6)); // near the optimum the conditions are decided to ~1e-9
    // The achieved closed-loop norm is at most gamma (and no controller beats gamma_opt).
    const auto cl = ctl::close_loop(as_system(p), r.controller, 2, 2);
    const double achieved = ctl::hinf_norm(cl.A, cl.B, cl.C, cl.D);
    BOOST_TEST(achieved <= r.gamma * (1 + 1e-9));
    BOOST_TEST(achieved >= g * (1 - 1e-4));
    BOOST_CHECK_THROW((void)ctl::hinf_controller(p, 0.99 * g), ctl::gamma_not_attainable_error);
  }
}

BOOST_AUTO_TEST_CASE(general_plant_with_cross_terms_and_d22) {
  // Random plant with non-normalised D12, D21, cross terms D12^T C1 != 0, B1 D21^T != 0 and
  // D22 != 0: the central controller at 1.2 gamma_opt keeps the closed-loop norm below its gamma.
  std::mt19937 gen(2024);
  std::normal_distribution<double> nd;
  const auto rnd = [&](int r, int c) { return MatrixXd::NullaryExpr(r, c, [&] { return nd(gen); }); };
  for (int trial = 0; trial < 4; ++trial) {
    ctl::GeneralizedPlant p;
    p.A = rnd(4, 4);
    p.B1 = rnd(4, 2);
    p.B2 = rnd(4, 2);
    p.C1 = rnd(3, 4);
    p.C2 = rnd(2, 4);
    p.D11 = MatrixXd::Zero(3, 2);
    p.D12 = rnd(3, 2);
    p.D21 = rnd(2, 2);
    p.D22 = 0.3 * rnd(2, 2);
    ctl::HinfOptions o;
    o.backoff = 1.2;
    const auto r = ctl::hinf_synthesis(p, o);
    const auto cl = ctl::close_loop(as_system(p), r.controller, 2, 3);
    BOOST_TEST(ctl::poles(cl).real().maxCoeff() < 0.0);
    const double achieved = ctl::hinf_norm(cl.A, cl.B, cl.C, cl.D);
    BOOST_TEST(achieved <= r.gamma * (1 + 1e-9));
    BOOST_TEST(achieved >= r.gamma_lower * (1 - 1e-9));
  }
}

BOOST_AUTO_TEST_CASE(synthesis_preconditions) {
  auto p = scalar_hinf_plant(1.0);
  auto bad = p;
  bad.D12 = MatrixXd::Zero(2, 1);
  BOOST_CHECK_THROW((void)ctl::hinf_synthesis(bad), ctl::rank_deficient_error);
  bad = p;
  bad.D21 = MatrixXd::Zero(1, 2);
  BOOST_CHECK_THROW((void)ctl::hinf_synthesis(bad), ctl::rank_deficient_error);
  bad = p;
  bad.B2 = m1(0.0);
  BOOST_CHECK_THROW((void)ctl::hinf_synthesis(bad), ctl::not_stabilisable_error);
  bad = p;
  bad.C2 = m1(0.0);
  BOOST_CHECK_THROW((void)ctl::hinf_synthesis(bad), ctl::not_detectable_error);
  bad = p;
  bad.D11(0, 0) = 10.0; // gamma must exceed the part of D11 no controller reaches (here 10)
  BOOST_CHECK_THROW((void)ctl::hinf_controller(bad, 5.0), ctl::gamma_not_attainable_error);
  BOOST_CHECK_THROW((void)ctl::hinf_controller(p, 1.0), ctl::gamma_not_attainable_error);
  BOOST_CHECK_THROW((void)ctl::hinf_controller(p, -1.0), walters::domain_error);
  ctl::HinfOptions o;
  o.gamma_max = 1.5;
  BOOST_CHECK_THROW((void)ctl::hinf_synthesis(p, o), ctl::gamma_not_attainable_error);
  o = {};
  o.backoff = 0.5;
  BOOST_CHECK_THROW((void)ctl::hinf_synthesis(p, o), walters::domain_error);
  try {
    (void)ctl::hinf_controller(bad, 5.0);
  } catch (const ctl::gamma_not_attainable_error& e) {
    BOOST_TEST(std::string(e.what()).find("D11 bound") != std::string::npos);
  }
}

BOOST_AUTO_TEST_CASE(gamma_whose_inverse_square_overflows) {
  // 1/gamma^2 enters the DGKF Riccati equations and overflows below gamma ~ 1e-154: such a
  // gamma is rejected as an argument (it reached the Schur solver as an inf entry before).
  WALTERS_CHECK_DOMAIN_ERROR(ctl::hinf_controller(scalar_hinf_plant(1.0), 1e-300), "Section 6.2 H-infinity synthesis",
                             "gamma must be", "got 1e-300");
  // Above that 1/gamma^2 is finite and gamma is simply not attainable (the closed form puts the
  // optimum above 2). From gamma ~ 1e-77 on, the Hamiltonian scaling squared the 1/gamma^2
  // entries into an overflow and failed with a non-finite Schur input instead.
  for (double g : {1e-150, 1e-80})
    BOOST_CHECK_THROW((void)ctl::hinf_controller(scalar_hinf_plant(1.0), g), ctl::gamma_not_attainable_error);
}

BOOST_AUTO_TEST_SUITE_END()
