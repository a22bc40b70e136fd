// Numerical checks of the steps of derivations/annular_wing.md.
#include <boost/test/unit_test.hpp>

#include "walters/annular/lifting_line.hpp"
#include "walters/annular/principal_value.hpp"
#include "walters/annular/twisted_lifting_line.hpp"

#include <boost/math/quadrature/gauss_kronrod.hpp>

#include <cmath>
#include <numbers>

BOOST_AUTO_TEST_SUITE(check_annular_wing)

namespace an = walters::annular;
namespace tt = boost::test_tools;
using std::numbers::pi;

BOOST_AUTO_TEST_CASE(fourier_modes_are_eigenfunctions_of_the_kernel) {
  // u_i[sin n theta](phi) = n sin(n phi) / (4 r) and u_i[cos m theta](phi) = m cos(m phi)/(4r)
  // (the -2 n B_n sin term of (3.53) belongs to Gamma = B cos m theta).
  const double r = 0.8;
  for (int n : {1, 2, 3, 6}) {
    for (double phi : {0.3, 2.0, 4.4}) {
      const double u = -an::cot_kernel_principal_value([n](double t) { return n * std::cos(n * t); }, phi) / (8 * pi * r);
      BOOST_TEST(std::abs(u - n * std::sin(n * phi) / (4 * r)) < 1e-12);
      const double w = -an::cot_kernel_principal_value([n](double t) { return -n * std::sin(n * t); }, phi) / (8 * pi * r);
      BOOST_TEST(std::abs(w - n * std::cos(n * phi) / (4 * r)) < 1e-12);
    }
  }
}

BOOST_AUTO_TEST_CASE(untwisted_downwash_is_uniform) {
  // u_i = A0 sin(phi)/(4r) is the normal component (0, cos, sin) . (0, 0, w) of w = A0/(4r).
  const double v = 20, r = 0.5, c = 0.3, alpha = 0.04;
  const auto w = an::solve_twisted_wing(v, r, c, alpha, [](double) { return 0.0; }, 2);
  for (double phi : {0.1, 1.0, 2.0, 4.0})
    BOOST_TEST(an::induced_velocity(w, phi) == w.a[0] / (4 * r) * std::sin(phi), tt::tolerance(1e-13));
}

BOOST_AUTO_TEST_CASE(ring_has_half_the_induced_drag_of_a_planar_elliptic_wing) {
  // Planar elliptic wing of span b = 2r on the same S: C_Di = C_L^2/(pi b^2/S); the ring's is half.
  const double r = 0.6, c = 0.4, s = 2 * r * c, b = 2 * r;
  const double ar = an::aspect_ratio(r, c);
  BOOST_TEST(ar == b * b / s, tt::tolerance(1e-15));
  BOOST_TEST(an::induced_drag_factor(ar) == 0.5 / (pi * b * b / s), tt::tolerance(1e-15));
}

BOOST_AUTO_TEST_CASE(vortex_centroid_in_theta_form) {
  // int_0^{pi/2} cos^2 / int_0^{pi/2} cos = (pi/4)/1.
  using gk = boost::math::quadrature::gauss_kronrod<double, 31>;
  const double num = gk::integrate([](double t) { return std::cos(t) * std::cos(t); }, 0.0, pi / 2);
  const double den = gk::integrate([](double t) { return std::cos(t); }, 0.0, pi / 2);
  BOOST_TEST(num / den == pi / 4, tt::tolerance(1e-14));
}

BOOST_AUTO_TEST_SUITE_END()
