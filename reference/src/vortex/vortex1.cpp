#include "walters/vortex/vortex1.hpp"

#include "../input_checks.hpp"
#include "walters/error.hpp"

#include <boost/numeric/odeint.hpp>

#include <array>
#include <cmath>
#include <cstdio>
#include <string>

namespace walters::vortex {

namespace {

constexpr const char* appendix = "Appendix B";

// Functions f1 and f2 of the program, in the program's arithmetic.
template <class Real> struct Vortex1System {
  Real r, g, vinf, pi;
  void operator()(const std::array<Real, 2>& s, std::array<Real, 2>& ds, Real xbar) const {
    const Real abar = s[0];
    const Real d1bar = (abar * abar - Real(1)) / abar;
    const Real d2bar = abar;
    const Real nu = g / (Real(4) * pi * r * vinf);
    const Real u1bar = nu * (Real(1) + xbar / std::sqrt(xbar * xbar + d1bar * d1bar)) / d1bar;
    const Real u2bar = nu * (Real(1) + xbar / std::sqrt(xbar * xbar + d2bar * d2bar)) / d2bar;
    ds[0] = Real(0);               // f1
    ds[1] = (u1bar - u2bar) / abar; // f2
  }
};

template <class Real> Vortex1Result run(const Vortex1Input& in) {
  namespace odeint = boost::numeric::odeint;
  using state = std::array<Real, 2>;
  using heun_stepper = odeint::explicit_generic_rk<2, 2, state, Real, state, Real>;
  const boost::array<Real, 1> a1{{Real(1)}};
  const typename heun_stepper::coef_a_type a(a1);
  const typename heun_stepper::coef_b_type b{{Real(0.5), Real(0.5)}};
  const typename heun_stepper::coef_c_type c{{Real(0), Real(1)}};
  heun_stepper stepper(a, b, c);

  const Real r = Real(in.r);
  const Vortex1System<Real> system{r, Real(in.g), Real(in.vinf), std::acos(Real(-1))};
  const Real dx = (Real(in.xe) - Real(in.x0)) / (Real(in.n) * r);
  Real xbar = Real(in.x0) / r;
  state s{Real(in.a0) / r, Real(in.th0)};

  Vortex1Result out;
  out.nu = double(system.g / (Real(4) * system.pi * system.r * system.vinf));
  out.step = double(dx);
  out.computed.push_back({double(xbar), double(s[0]), double(s[1])});
  for (int i = 0; i < in.n; ++i) {
    stepper.do_step(system, s, xbar, dx);
    xbar = xbar + dx;
    out.computed.push_back({double(xbar), double(s[0]), double(s[1])});
  }
  const std::size_t printed_rows = std::min<std::size_t>(200, out.computed.size());
  out.printed.assign(out.computed.begin(), out.computed.begin() + static_cast<long>(printed_rows));
  return out;
}

} // namespace

Vortex1Result run_vortex1(const Vortex1Input& in, Vortex1Arithmetic arithmetic) {
  check::positive(appendix, "body radius r", in.r);
  check::finite(appendix, "vortex strength g", in.g);
  check::positive(appendix, "speed vinf", in.vinf);
  check::finite(appendix, "initial radius a0", in.a0);
  check::finite(appendix, "initial angle th0", in.th0);
  check::finite(appendix, "start x0", in.x0);
  check::finite(appendix, "end xe", in.xe);
  if (!(in.a0 > in.r))
    throw domain_error(appendix, "initial radius a0 must exceed the body radius r = " +
                                     format_value(in.r) + " (abar > 1), got " + format_value(in.a0));
  if (!(in.xe > in.x0))
    throw domain_error(appendix, "end station xe must exceed x0 = " + format_value(in.x0) +
                                     ", got " + format_value(in.xe));
  check::at_least(appendix, "step count n", in.n, 1);
  if (in.n > 299)
    throw domain_error(appendix, "step count n must be at most 299 (arrays of 300), got " +
                                     std::to_string(in.n));
  const Vortex1Result out =
      arithmetic == Vortex1Arithmetic::single_precision ? run<float>(in) : run<double>(in);
  walters::detail::finite_result(appendix, "nu (the inputs overflow it)", out.nu);
  walters::detail::finite_result(appendix, "step (the inputs overflow it)", out.step);
  for (const Vortex1Row& row : out.computed)
    for (const double v : {row.xbar, row.abar, row.theta})
      walters::detail::finite_result(appendix, "table entry (the run overflows)", v);
  return out;
}

std::string fortran_e15_5(double value) {
  check::finite(appendix, "value", value);
  int exponent = 0;
  double mantissa = 0.0;
  if (value != 0.0) {
    exponent = static_cast<int>(std::floor(std::log10(std::abs(value)))) + 1;
    mantissa = std::abs(value) / std::pow(10.0, exponent);
    // Rounding to five digits may carry into a sixth: 0.999996 -> 1.00000 -> 0.10000E+01.
    if (std::round(mantissa * 1e5) >= 1e5) {
      ++exponent;
      mantissa /= 10.0;
    } else if (std::round(mantissa * 1e5) < 1e4) {
      --exponent;
      mantissa *= 10.0;
    }
  }
  if (exponent > 99 || exponent < -99)
    throw domain_error(appendix, "value must have a decimal exponent within +-99 for E15.5, got " +
                                     format_value(value));
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%s0.%05.0fE%c%02d", value < 0.0 ? "-" : "",
                std::round(mantissa * 1e5), exponent < 0 ? '-' : '+', std::abs(exponent));
  std::string text(buffer);
  return std::string(text.size() < 15 ? 15 - text.size() : 0, ' ') + text;
}

std::string vortex1_output_text(const Vortex1Result& result) {
  std::string text = std::string(9, ' ') + "x" + std::string(15, ' ') + "a" + std::string(13, ' ') +
                     "theta\n\n";
  for (std::size_t i = 0; i < result.printed.size(); ++i) {
    const Vortex1Row& row = result.printed[i];
    const std::string at = "result.printed[" + std::to_string(i) + "]";
    check::finite(appendix, at + ".xbar", row.xbar);
    check::finite(appendix, at + ".abar", row.abar);
    check::finite(appendix, at + ".theta", row.theta);
  }
  for (const Vortex1Row& row : result.printed)
    text += fortran_e15_5(row.xbar) + " " + fortran_e15_5(row.abar) + " " +
            fortran_e15_5(row.theta) + "\n";
  return text;
}

} // namespace walters::vortex
