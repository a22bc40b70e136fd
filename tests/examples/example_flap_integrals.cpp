// Worked example of derivations/flap_integrals.md: the strip-theory flap effectiveness of the
// FVS trapezoid (c_r = 10.2 ft, c_t = 8.5 ft) with a 2 ft flap: the integrals I1, I2 in closed
// form and by quadrature, tau with the corrected and with the printed chord law.
#include "example.hpp"

#include "walters/aero/flap.hpp"

#include <boost/math/quadrature/tanh_sinh.hpp>

#include <cmath>

WALTERS_EXAMPLE(flap_integrals) {
  using walters_examples::expect;
  namespace aero = walters::aero;
  //! [flap_integrals]
  const double cr = 10.2, ct = 8.5, cf = 2.0;
  const double k1 = cf / cr, k2 = 1.0 - ct / cr; // lambda_f(eta) = k1 / (1 - k2 eta)
  const aero::FlapIntegrals closed = aero::flap_integrals_closed_form(k1, k2);
  const aero::FlapIntegrals printed = aero::flap_integrals_as_printed(k1, k2);
  out << "k1 = " << k1 << ", k2 = " << k2 << "\n"
      << "I1 = " << closed.i1 << ", I2 = " << closed.i2 << " (closed forms)\n"
      << "I1 = " << printed.i1 << ", I2 = " << printed.i2 << " (closed forms as printed)\n"
      << "tau of the 2 ft flap on the whole span: " << aero::flap_effectiveness_from_integrals(closed) << "\n"
      << "tau with the corrected chord law:       " << aero::strip_flap_effectiveness(cf, cr, ct / cr) << "\n"
      << "tau with the printed chord law:         "
      << aero::strip_flap_effectiveness(cf, cr, ct / cr, aero::ChordLaw::as_printed) << "\n"
      << "2-D section value at c_f/c = 1/3 (3.35): " << aero::flap_effectiveness(1.0 / 3.0) << "\n";
  //! [flap_integrals]
  // Independent: tanh-sinh quadrature of the two integrands.
  boost::math::quadrature::tanh_sinh<double> ts;
  const double i1 = ts.integrate([=](double e) { const double u = 1 - k2 * e; return std::sqrt(k1 * (u - k1)) / u; }, 0.0, 1.0);
  const double i2 = ts.integrate([=](double e) { return std::asin(std::sqrt(k1 / (1 - k2 * e))); }, 0.0, 1.0);
  expect(std::abs(closed.i1 - i1) < 1e-9 && std::abs(closed.i2 - i2) < 1e-9, "closed forms = quadrature");
}
