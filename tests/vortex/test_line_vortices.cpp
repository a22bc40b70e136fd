// Direct Biot-Savart sum and the circle images of Eq. (3.20).
#include <boost/test/unit_test.hpp>

#include "expect_error.hpp"
#include "walters/vortex/line_vortices.hpp"

#include <array>
#include <cmath>
#include <numbers>

BOOST_AUTO_TEST_SUITE(test_line_vortices)

namespace vx = walters::vortex;
namespace tt = boost::test_tools;

BOOST_AUTO_TEST_CASE(images_make_the_body_a_streamline_far_downstream) {
  // Circle theorem (Milne-Thomson): real vortex + image -Gamma at R^2/a + image +Gamma at the
  // centre give zero normal velocity on |r| = R in two dimensions (x -> infinity here).
  const double R = 5.0;
  const vx::LineVortex real{2.0, 6.5, 318.0};
  const auto images = vx::circle_images(real, R);
  const std::array<vx::LineVortex, 3> all{real, images[0], images[1]};
  double worst = 0.0;
  for (int i = 0; i < 72; ++i) {
    const double t = 2 * std::numbers::pi * i / 72.0;
    const auto u = vx::induced_velocity(all, R * std::cos(t), R * std::sin(t), 1e12);
    worst = std::max(worst, std::abs(u.v * std::cos(t) + u.w * std::sin(t)));
  }
  BOOST_TEST(worst < 1e-10);
  const double a = std::hypot(real.y, real.z);
  BOOST_TEST(std::hypot(images[0].y, images[0].z) * a == R * R, tt::tolerance(1e-14)); // (3.20)
  BOOST_TEST(vx::inverse_point_radius(R, 7.46) == 25.0 / 7.46, tt::tolerance(1e-15));
}

BOOST_AUTO_TEST_CASE(single_vortex_speed_and_direction) {
  // Counter-clockwise vortex at the origin: at (d, 0) the velocity is +z with (3.17)'s speed.
  const std::array<vx::LineVortex, 1> one{{{0.0, 0.0, 4 * std::numbers::pi}}};
  const auto u = vx::induced_velocity(one, 2.0, 0.0, 0.0);
  BOOST_TEST(u.v == 0.0, tt::tolerance(1e-15));
  BOOST_TEST(u.w == 0.5, tt::tolerance(1e-15)); // Gamma/(4 pi d) with Gamma = 4 pi, d = 2
}

BOOST_AUTO_TEST_CASE(bad_input_names_the_equation) {
  const std::array<vx::LineVortex, 1> one{{{1.0, 1.0, 1.0}}};
  WALTERS_CHECK_DOMAIN_ERROR(vx::induced_velocity(one, 1.0, 1.0, 0.0), "Eq. (3.16)", "vortex line", "d = 0");
  WALTERS_CHECK_DOMAIN_ERROR(vx::inverse_point_radius(5.0, 4.0), "Eq. (3.20)", "outside the body", "got 4");
  WALTERS_CHECK_DOMAIN_ERROR(vx::inverse_point_radius(-1.0, 4.0), "Eq. (3.20)", "radius R", "got -1");
}

BOOST_AUTO_TEST_SUITE_END()
