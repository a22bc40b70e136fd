#include "walters/towed/towed_state_space.hpp"

#include "towed_checks.hpp"
#include "walters/error.hpp"

#include <algorithm>
#include <cmath>

namespace walters::towed {

StateSpace towed_state_space(const MassProperties& body, const SteadyFlight& flight,
                             const StabilityDerivatives& d, double k) {
  constexpr const char* eq = "Eq. (3.75)";
  check_mass_properties(body, eq);
  check::positive(eq, "spring stiffness k", k);
  check::positive(eq, "trim speed u0", flight.u0);
  check::finite(eq, "steady lift L_v", flight.L_v);
  check::finite(eq, "steady drag D_v", flight.D_v);
  detail::check_derivatives(eq, d);
  const double m = body.m, B = body.B, BA = body.B_A;
  const double B1 = net_aft_inertia(body);
  const double Delta = (B - B1) * BA;
  const double ca = body.m_A / m * body.c3; // (m_A/m) c3
  const double gw = (BA * d.M_w - B * d.M_Aw) / Delta;
  const double gq = (BA * d.M_q - B * d.M_Aq) / Delta;
  const double gd = (BA * d.M_delta - B * (d.M_Adelta + k)) / Delta;
  const double gn = (BA * d.M_nu - B * d.M_Anu) / Delta;
  const double ge = d.M_eta / (B - B1);
  const double gx = (BA * d.M_xi - B * d.M_Axi) / Delta;

  StateSpace s;
  s.A.setZero();
  s.B.setZero();
  s.L.setZero();
  s.A(0, 0) = d.X_u / m;
  s.A(0, 1) = d.X_w / m;
  s.A(0, 2) = -flight.L_v / m;
  s.A(1, 0) = d.Z_u / m;
  s.A(1, 1) = d.Z_w / m + ca * gw;
  s.A(1, 2) = flight.D_v / m;
  s.A(1, 3) = flight.u0 + ca * gq;
  s.A(1, 4) = d.Z_delta / m + ca * gd;
  s.A(1, 5) = ca * gn;
  s.A(2, 3) = 1.0;
  s.A(3, 1) = d.M_w / B + B1 / B * gw;
  s.A(3, 3) = d.M_q / B + B1 / B * gq;
  s.A(3, 4) = d.M_delta / B + B1 / B * gd;
  s.A(3, 5) = d.M_nu / B + B1 / B * gn;
  s.A(4, 5) = 1.0;
  s.A(5, 1) = gw;
  s.A(5, 3) = gq;
  s.A(5, 4) = gd;
  s.A(5, 5) = gn;
  s.B(1, 0) = ca * ge;
  s.B(3, 0) = ge;
  s.B(5, 0) = ge;
  s.B(1, 1) = ca * gx;
  s.B(3, 1) = d.M_xi / B + B1 / B * gx;
  s.B(5, 1) = gx;
  s.L(1) = d.Z_w / m;
  s.L(3) = d.M_w / B;
  walters::detail::finite_result_entries(eq, "entry of A", s.A);
  walters::detail::finite_result_entries(eq, "entry of B", s.B);
  walters::detail::finite_result_entries(eq, "entry of L", s.L);
  return s;
}

StateSpace numerical_linearisation(const MassProperties& body, const Cable& cable, double k,
                                   const StabilityDerivatives& d, double u0, double theta0,
                                   double delta0, GustModel gust, double g) {
  constexpr const char* eq = "Eq. (3.65)-(3.68) linearisation";
  check_mass_properties(body, eq);
  check::positive(eq, "trim speed u0", u0);
  detail::check_derivatives(eq, d);
  const Loads trim = trim_loads(body, cable, k, theta0, delta0, g);
  State x0;
  x0 << u0, 0.0, theta0, 0.0, delta0, 0.0;
  // Full input vector p = (x, eta, xi, w_F).
  auto rates = [&](const Eigen::Matrix<double, 9, 1>& p) {
    const State x = p.head<6>();
    State dx = x - x0;
    const double wF = p(8);
    if (gust == GustModel::relative_wind) dx(1) += wF;
    Loads l = perturbation_loads(d, dx, p(6), p(7));
    Loads total{trim.X + l.X, trim.Z + l.Z, trim.M + l.M, trim.M_A + l.M_A};
    State r = nonlinear_rates(body, cable, k, x, total, g);
    if (gust == GustModel::thesis) {
      r(1) += d.Z_w * wF / body.m;
      r(3) += d.M_w * wF / body.B;
    }
    return r;
  };
  Eigen::Matrix<double, 9, 1> p0 = Eigen::Matrix<double, 9, 1>::Zero();
  p0.head<6>() = x0;
  Eigen::Matrix<double, 6, 9> J;
  for (int j = 0; j < 9; ++j) {
    const double h = 1e-6 * std::max(1.0, std::abs(p0(j)));
    Eigen::Matrix<double, 9, 1> pp = p0, pm = p0;
    pp(j) += h;
    pm(j) -= h;
    J.col(j) = (rates(pp) - rates(pm)) / (2.0 * h);
  }
  StateSpace s;
  s.A = J.leftCols<6>();
  s.B = J.middleCols<2>(6);
  s.L = J.col(8);
  walters::detail::finite_result_entries(eq, "Jacobian entry", J);
  return s;
}

} // namespace walters::towed
