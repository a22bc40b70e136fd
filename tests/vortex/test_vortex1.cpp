// Appendix B, program Vortex1: Heun's method as the thesis ran it.
#include <boost/test/unit_test.hpp>

#include "expect_error.hpp"
#include "walters/vortex/half_wing_body.hpp"
#include "walters/vortex/vortex1.hpp"

#include <cmath>

BOOST_AUTO_TEST_SUITE(test_vortex1)

namespace vx = walters::vortex;
namespace tt = boost::test_tools;

namespace {
const vx::Vortex1Input base{5.0, 318.0, 492.0, 7.46, 0.0, 0.0, 102.0, 200};
}

BOOST_AUTO_TEST_CASE(heun_is_second_order_against_the_closed_form) {
  // Closed form of (3.31) (derivations/vortex_paths.md) is the oracle; Heun's global error
  // falls by 4 when n doubles.
  const double nu = vx::nondimensional_strength(318.0, 5.0, 492.0);
  const double exact = vx::half_wing_theta_closed_form(nu, 7.46 / 5.0, 0.0, 0.0, 102.0 / 5.0);
  double previous = 0.0;
  for (int n : {50, 100, 200}) {
    vx::Vortex1Input in = base;
    in.n = n;
    const auto r = vx::run_vortex1(in, vx::Vortex1Arithmetic::double_precision);
    BOOST_TEST(r.computed.size() == std::size_t(n + 1));
    BOOST_TEST(r.computed.back().xbar == 20.4, tt::tolerance(1e-12));
    const double err = std::abs(r.computed.back().theta - exact);
    if (previous > 0.0) BOOST_TEST(previous / err == 4.0, tt::tolerance(0.08));
    previous = err;
  }
}

BOOST_AUTO_TEST_CASE(write_loop_prints_rows_1_to_200_only) {
  const auto r = vx::run_vortex1(base);
  BOOST_TEST(r.printed.size() == 200u);
  BOOST_TEST(r.computed.size() == 201u);
  BOOST_TEST(r.printed.back().xbar == 199 * r.step, tt::tolerance(1e-5)); // x = 101.49 ft
  BOOST_TEST(r.printed.back().abar == 1.492, tt::tolerance(1e-6));       // f1 = 0, (3.30)
  // single and double precision agree to float rounding
  const auto d = vx::run_vortex1(base, vx::Vortex1Arithmetic::double_precision);
  BOOST_TEST(r.computed.back().theta == d.computed.back().theta, tt::tolerance(1e-5));
  vx::Vortex1Input few = base;
  few.n = 10;
  BOOST_TEST(vx::run_vortex1(few).printed.size() == 11u);
}

BOOST_AUTO_TEST_CASE(fortran_e15_5_format) {
  BOOST_TEST(vx::fortran_e15_5(0.152888) == "    0.15289E+00");
  BOOST_TEST(vx::fortran_e15_5(1.492) == "    0.14920E+01");
  BOOST_TEST(vx::fortran_e15_5(0.0) == "    0.00000E+00");
  BOOST_TEST(vx::fortran_e15_5(-0.00042108) == "   -0.42108E-03");
  BOOST_TEST(vx::fortran_e15_5(0.999999) == "    0.10000E+01");
  const std::string text = vx::vortex1_output_text(vx::run_vortex1(base));
  BOOST_TEST(text.find("theta") != std::string::npos);
  BOOST_TEST(text.size() == 9 + 1 + 15 + 1 + 13 + 5 + 2 + 200 * 48u);
}

BOOST_AUTO_TEST_CASE(bad_input_names_appendix_b) {
  vx::Vortex1Input in = base;
  in.a0 = 5.0;
  WALTERS_CHECK_DOMAIN_ERROR(vx::run_vortex1(in), "Appendix B", "abar > 1", "got 5");
  in = base;
  in.r = 0.0;
  WALTERS_CHECK_DOMAIN_ERROR(vx::run_vortex1(in), "Appendix B", "radius r", "got 0");
  in = base;
  in.vinf = -1.0;
  WALTERS_CHECK_DOMAIN_ERROR(vx::run_vortex1(in), "Appendix B", "speed vinf", "got -1");
  in = base;
  in.n = 0;
  WALTERS_CHECK_DOMAIN_ERROR(vx::run_vortex1(in), "Appendix B", "step count n", "0");
  in.n = 300;
  WALTERS_CHECK_DOMAIN_ERROR(vx::run_vortex1(in), "Appendix B", "step count n", "got 300");
  in = base;
  in.xe = 0.0;
  WALTERS_CHECK_DOMAIN_ERROR(vx::run_vortex1(in), "Appendix B", "end station", "got 0");
}

BOOST_AUTO_TEST_SUITE_END()
