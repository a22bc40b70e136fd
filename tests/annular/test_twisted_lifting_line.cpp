// Twisted ring wing, Eqs. (3.52)-(3.57): projection against collocation with the numerical
// kernel, reduction to Eq. (3.58), C_L and C_Di by formula and by quadrature.
#include <boost/test/unit_test.hpp>

#include "expect_error.hpp"
#include "walters/annular/lifting_line.hpp"
#include "walters/annular/twisted_lifting_line.hpp"

#include <cmath>
#include <numbers>

BOOST_AUTO_TEST_SUITE(test_twisted_lifting_line)

namespace an = walters::annular;
namespace tt = boost::test_tools;
using std::numbers::pi;
using M = an::TwistedWingMethod;

namespace {
const double v = 40.0, r = 0.5, c = 0.4, alpha = 0.05;
const double beta = 0.02, gamma_ = -0.015, delta = 0.01;
double twist(double th) { return beta * std::sin(3 * th) + gamma_ * std::cos(2 * th) + delta; }
} // namespace

BOOST_AUTO_TEST_CASE(untwisted_wing_reduces_to_eq_3_58) {
  for (M m : {M::projection, M::collocation}) {
    const auto w = an::solve_twisted_wing(v, r, c, alpha, [](double) { return 0.0; }, 4, m);
    BOOST_TEST(w.a[0] == an::circulation_amplitude(v, r, c, alpha), tt::tolerance(1e-10));
    for (int n = 1; n < 4; ++n) BOOST_TEST(std::abs(w.a[n]) < 1e-10);
    for (int n = 0; n < 4; ++n) BOOST_TEST(std::abs(w.b[n]) < 1e-10);
    BOOST_TEST(an::lift_coefficient(w) == an::lifting_line_lift_coefficient(an::aspect_ratio(r, c), alpha),
               tt::tolerance(1e-10));
  }
}

BOOST_AUTO_TEST_CASE(twisted_wing_coefficients) {
  // Hand solution of the diagonal system: A_1 = g beta/(1+3k), B_1 = g gamma/(1+2k), B_0 = g delta.
  const double g = 0.5 * v * c * 2 * pi, k = 2 * pi * c / (8 * r);
  const auto p = an::solve_twisted_wing(v, r, c, alpha, twist, 5);
  BOOST_TEST(p.a[0] == g * alpha / (1 + k), tt::tolerance(1e-12));
  BOOST_TEST(p.a[1] == g * beta / (1 + 3 * k), tt::tolerance(1e-12));
  BOOST_TEST(p.b[0] == g * delta, tt::tolerance(1e-12));
  BOOST_TEST(p.b[1] == g * gamma_ / (1 + 2 * k), tt::tolerance(1e-12));
  BOOST_TEST(an::section_condition_residual(p, alpha, twist) < 1e-13);
  // Collocation with u_i from the numerical principal value of (3.42): same coefficients.
  const auto q = an::solve_twisted_wing(v, r, c, alpha, twist, 5, M::collocation);
  for (int n = 0; n < 5; ++n) {
    BOOST_TEST(std::abs(q.a[n] - p.a[n]) < 1e-9);
    BOOST_TEST(std::abs(q.b[n] - p.b[n]) < 1e-9);
  }
  // Eq. (3.57) as printed (one common factor) leaves a residual of the section condition.
  const auto bad = an::solve_twisted_wing(v, r, c, alpha, twist, 5, M::as_printed_eq_3_57);
  BOOST_TEST(an::section_condition_residual(bad, alpha, twist) > 1e-3);
}

BOOST_AUTO_TEST_CASE(series_velocity_equals_kernel_quadrature) {
  const auto w = an::solve_twisted_wing(v, r, c, alpha, twist, 4);
  for (double phi : {0.0, 0.4, 1.3, 2.9, 4.2, 5.5})
    BOOST_TEST(std::abs(an::induced_velocity(w, phi) - an::induced_velocity_by_quadrature(w, phi)) < 1e-11);
}

BOOST_AUTO_TEST_CASE(lift_and_drag_by_formula_and_quadrature) {
  const auto w = an::solve_twisted_wing(v, r, c, alpha, twist, 4);
  BOOST_TEST(an::lift_coefficient(w) == an::lift_coefficient_by_quadrature(w), tt::tolerance(1e-12));
  BOOST_TEST(an::induced_drag_coefficient(w) == an::induced_drag_coefficient_by_quadrature(w),
             tt::tolerance(1e-11));
  // Twist adds induced drag without changing the lift (only A_0 lifts).
  const auto flat = an::solve_twisted_wing(v, r, c, alpha, [](double) { return 0.0; }, 4);
  BOOST_TEST(an::lift_coefficient(w) == an::lift_coefficient(flat), tt::tolerance(1e-12));
  BOOST_TEST(an::induced_drag_coefficient(w) > an::induced_drag_coefficient(flat));
  BOOST_TEST(an::induced_drag_coefficient(flat) ==
                 an::lifting_line_induced_drag_coefficient(an::aspect_ratio(r, c), alpha),
             tt::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(non_smooth_twist_converges) {
  // |cos theta| (symmetric) needs the whole cos 2n theta series; the residual falls with N.
  auto wash = [](double th) { return 0.01 * std::abs(std::cos(th)); };
  double previous = 1.0;
  for (int n : {2, 4, 8, 16}) {
    const double res = an::section_condition_residual(an::solve_twisted_wing(v, r, c, alpha, wash, n), alpha, wash);
    BOOST_TEST(res < previous);
    previous = res;
  }
  // The Fourier coefficients of |cos theta| fall as 1/n^2, so the worst residual falls about
  // as 1/N (2.05e-4 rad at N = 16 for a 0.01 rad washout).
  BOOST_TEST(previous < 3e-4);
}

BOOST_AUTO_TEST_CASE(rejects_bad_input) {
  auto zero = [](double) { return 0.0; };
  // sin 2 theta satisfies the printed condition alpha_T(theta - pi) = alpha_T(theta) but not
  // the symmetry of the series.
  WALTERS_CHECK_DOMAIN_ERROR(an::solve_twisted_wing(v, r, c, alpha, [](double t) { return 0.01 * std::sin(2 * t); }, 3),
                             "Eq. (3.52)", "alpha_T(pi - theta) = alpha_T(theta)", "got alpha_T(");
  WALTERS_CHECK_DOMAIN_ERROR(an::solve_twisted_wing(v, r, c, alpha, [](double) { return std::nan(""); }, 3),
                             "Eq. (3.52)", "finite", "nan");
  WALTERS_CHECK_DOMAIN_ERROR(an::solve_twisted_wing(v, 0.0, c, alpha, zero, 3), "Eq. (3.57)", "radius r", "got 0");
  WALTERS_CHECK_DOMAIN_ERROR(an::solve_twisted_wing(v, r, -1.0, alpha, zero, 3), "Eq. (3.57)", "chord c", "got -1");
  WALTERS_CHECK_DOMAIN_ERROR(an::solve_twisted_wing(v, r, c, std::nan(""), zero, 3), "Eq. (3.57)", "alpha", "got nan");
  WALTERS_CHECK_DOMAIN_ERROR(an::solve_twisted_wing(v, r, c, alpha, zero, 0), "Eq. (3.57)", "terms", "got 0");
}

BOOST_AUTO_TEST_SUITE_END()
