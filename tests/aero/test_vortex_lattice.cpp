// Vortex-lattice lifting-surface model: discrete textbook case, limits, symmetry, bad input.
#include <boost/test/unit_test.hpp>

#include "expect_error.hpp"
#include "walters/aero/rectangular_lifting_line.hpp"
#include "walters/aero/vortex_lattice.hpp"

#include <cmath>
#include <numbers>
#include <vector>

BOOST_AUTO_TEST_SUITE(test_vortex_lattice)

namespace aero = walters::aero;
namespace tt = boost::test_tools;
constexpr double pi = std::numbers::pi;

BOOST_AUTO_TEST_CASE(bertin_smith_swept_wing_four_horseshoes) {
  // Bertin & Smith, Aerodynamics for Engineers, Ch. 7 worked example: untapered wing, AR = 5,
  // 45 deg sweep, four horseshoes on the semi-span, one chordwise: C_L = 0.0601 alpha(deg),
  // i.e. 3.443 per radian. Same discretisation here, so agreement to the printed digits.
  const aero::TrapezoidalPlanform p{1.0, 1.0, 2.5, 2.5};
  const auto r = aero::vortex_lattice(p, 1, 4, aero::SpanwiseSpacing::uniform);
  BOOST_TEST(r.lift_slope * pi / 180.0 == 0.0601, tt::tolerance(0.00005 / 0.0601));
  BOOST_TEST(r.aspect_ratio == 5.0, tt::tolerance(1e-14));
}

BOOST_AUTO_TEST_CASE(approaches_lifting_line_at_high_aspect_ratio) {
  // Prandtl lifting line (converged, 32 stations) is the AR -> infinity limit: the relative
  // gap shrinks roughly like 1/AR (measured 2.2 % at AR 20, 0.4 % at AR 100).
  double previous_gap = 1.0;
  for (double ar : {20.0, 100.0}) {
    const auto vlm = aero::vortex_lattice(aero::unswept_quarter_chord_planform(1, 1, ar / 2), 2, 48);
    const double ll = aero::rectangular_wing_lift_coefficient(aero::rectangular_wing_coefficients(ar, 1.0, 32));
    const double gap = std::abs(vlm.lift_slope - ll) / ll;
    BOOST_TEST(gap < previous_gap / 3.0);
    BOOST_TEST(gap * ar < 0.6);
    previous_gap = gap;
  }
}

BOOST_AUTO_TEST_CASE(slender_delta_wing_limit) {
  // R. T. Jones (1946), NACA Rep. 835: a pointed slender wing has C_La -> pi AR / 2 as AR -> 0.
  // Delta wing with straight trailing edge (tip chord 0, tip leading edge at x = c_r); lattice
  // 8x8 and 16x16 extrapolated to zero panel size. The ratio approaches 1 with a deficit that is
  // linear in AR (measured about 0.18-0.20 AR for AR = 1/8 ... 1).
  double previous = 0.0;
  for (double ar : {1.0, 0.5, 0.25, 0.125}) {
    const aero::TrapezoidalPlanform delta{1.0, 0.0, ar / 4.0, 1.0};
    const auto coarse = aero::vortex_lattice(delta, 8, 8), fine = aero::vortex_lattice(delta, 16, 16);
    BOOST_TEST(fine.aspect_ratio == ar, tt::tolerance(1e-14));
    const double ratio = (2 * fine.lift_slope - coarse.lift_slope) / (pi * ar / 2);
    BOOST_TEST(ratio > previous);
    BOOST_TEST(ratio < 1.0);
    BOOST_TEST((1.0 - ratio) / ar < 0.25);
    previous = ratio;
  }
  BOOST_TEST(previous > 0.97);
}

BOOST_AUTO_TEST_CASE(scale_invariance_and_linear_loading) {
  // C_La and the centres of pressure depend on shape only; the span loading has mean 1.
  const auto a = aero::vortex_lattice(aero::unswept_quarter_chord_planform(11, 8.5, 10), 6, 12);
  const auto b = aero::vortex_lattice(aero::unswept_quarter_chord_planform(1.1, 0.85, 1.0), 6, 12);
  BOOST_TEST(a.lift_slope == b.lift_slope, tt::tolerance(1e-12));
  BOOST_TEST(a.spanwise_centre == b.spanwise_centre, tt::tolerance(1e-12));
  BOOST_TEST(a.chordwise_centre == b.chordwise_centre, tt::tolerance(1e-12));
  BOOST_TEST(a.panels == 72);
  // Span loading c C_l / (c_mean C_L) has width-weighted mean 1 (equal widths: plain mean).
  const auto u = aero::vortex_lattice(aero::unswept_quarter_chord_planform(11, 8.5, 10), 4, 10, aero::SpanwiseSpacing::uniform);
  BOOST_TEST(u.strip_loading.mean() == 1.0, tt::tolerance(1e-12));
  BOOST_TEST(u.strip_y[0] == 0.05, tt::tolerance(1e-12));
  BOOST_TEST(a.spanwise_centre > 0.4);
  BOOST_TEST(a.spanwise_centre < 0.5);
}

BOOST_AUTO_TEST_CASE(two_dimensional_limit_of_chordwise_centre) {
  // Thin-aerofoil theory: the lift of a flat plate acts at the quarter chord. Each strip of a
  // very long wing reproduces it (uniform chordwise panels place it exactly).
  const auto r = aero::vortex_lattice(aero::unswept_quarter_chord_planform(1, 1, 500), 4, 24);
  BOOST_TEST(r.chordwise_centre == 0.25, tt::tolerance(0.01));
}

namespace {
// Independent planar horseshoe formula (Bertin & Smith, Ch. 7): downwash at (x, y) of a unit
// horseshoe with bound vortex from (x1, y1) to (x2, y2) and legs to +infinity.
double planar_horseshoe_w(double x, double y, double x1, double y1, double x2, double y2) {
  const double r1 = std::hypot(x - x1, y - y1), r2 = std::hypot(x - x2, y - y2);
  const double ab = ((x2 - x1) * (x - x1) + (y2 - y1) * (y - y1)) / r1 - ((x2 - x1) * (x - x2) + (y2 - y1) * (y - y2)) / r2;
  const double bound = ab / ((x - x1) * (y - y2) - (x - x2) * (y - y1));
  const double left = (1.0 + (x - x1) / r1) / (y1 - y);
  const double right = -(1.0 + (x - x2) / r2) / (y2 - y);
  return (bound + left + right) / (4.0 * pi);
}
} // namespace

BOOST_AUTO_TEST_CASE(image_half_wing_equals_explicit_full_wing) {
  // A tapered, swept wing lattice built over the whole span without symmetry (independent
  // kernel, 2 x 8 per half, uniform) against the library's half wing with its image.
  const double cr = 2.0, ct = 1.0, s = 3.0, off = 0.7;
  const int nc = 2, ns = 8;
  std::vector<double> x1, y1, x2, y2, xc, yc, dy;
  for (int k = -ns; k < ns; ++k) {
    const double ya = s * k / ns, yb = s * (k + 1) / ns, ym = 0.5 * (ya + yb);
    const auto le = [&](double y) { return off * std::abs(y) / s; };
    const auto ch = [&](double y) { return cr + (ct - cr) * std::abs(y) / s; };
    for (int i = 0; i < nc; ++i) {
      x1.push_back(le(ya) + (i + 0.25) / nc * ch(ya)); y1.push_back(ya);
      x2.push_back(le(yb) + (i + 0.25) / nc * ch(yb)); y2.push_back(yb);
      xc.push_back(le(ym) + (i + 0.75) / nc * ch(ym)); yc.push_back(ym);
      dy.push_back(yb - ya);
    }
  }
  const auto n = static_cast<Eigen::Index>(x1.size());
  Eigen::MatrixXd a(n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) {
      const auto ii = static_cast<std::size_t>(i), jj = static_cast<std::size_t>(j);
      a(i, j) = planar_horseshoe_w(xc[ii], yc[ii], x1[jj], y1[jj], x2[jj], y2[jj]);
    }
  const Eigen::VectorXd g = a.partialPivLu().solve(-Eigen::VectorXd::Ones(n));
  double lift = 0.0;
  for (Eigen::Index j = 0; j < n; ++j) lift += g[j] * dy[static_cast<std::size_t>(j)];
  const double full_area = (cr + ct) * s;
  const auto lib = aero::vortex_lattice(aero::TrapezoidalPlanform{cr, ct, s, off}, nc, ns, aero::SpanwiseSpacing::uniform);
  BOOST_TEST(lib.lift_slope == 2.0 * lift / full_area, tt::tolerance(1e-10));
}

BOOST_AUTO_TEST_CASE(rejects_bad_input) {
  const auto p = aero::unswept_quarter_chord_planform(1, 1, 1);
  WALTERS_CHECK_DOMAIN_ERROR(aero::vortex_lattice(p, 0, 4), "VLM", "chordwise", "got 0");
  WALTERS_CHECK_DOMAIN_ERROR(aero::vortex_lattice(p, 4, -1), "VLM", "spanwise", "got -1");
  WALTERS_CHECK_DOMAIN_ERROR(aero::unswept_quarter_chord_planform(0, 1, 1), "VLM", "root chord", "got 0");
  WALTERS_CHECK_DOMAIN_ERROR(aero::unswept_quarter_chord_planform(1, -1, 1), "VLM", "tip chord", "got -1");
  WALTERS_CHECK_DOMAIN_ERROR(aero::vortex_lattice(aero::TrapezoidalPlanform{1, 1, -2, 0}, 2, 2), "VLM", "semi-span", "got -2");
}

BOOST_AUTO_TEST_SUITE_END()
