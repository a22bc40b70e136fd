// Worked example of derivations/towed_vehicle.md: the Section 5.2.1 vehicle from its geometry
// to the state-space model (3.75): derivatives, the entries a45, a46, and the open-loop modes.
#include "example.hpp"
#include "towed_vehicle_5_2_1.hpp"

#include <Eigen/Dense>

#include <cmath>
#include <iomanip>

WALTERS_EXAMPLE(towed_vehicle) {
  using walters_examples::expect;
  namespace tw = walters::towed;
  namespace vehicle = walters_examples::towed_5_2_1;
  //! [towed_vehicle]
  const tw::TowedAerodynamics a = vehicle::aerodynamics();
  const tw::MassProperties b = vehicle::body();
  out << "S = " << a.S << " m^2, A = " << a.A << ", A_F = " << a.A_F << ", C_Lv = " << a.C_Lv
      << ", (dC_L/dalpha)_v = " << a.slope_vehicle << ", C_Dv = " << a.C_Dv << ", D_v = " << a.D_v << " N\n"
      << "Z_w/m = " << a.d.Z_w / b.m << ", M_w/B = " << a.d.M_w / b.B << ", M_q/B = " << a.d.M_q / b.B
      << ", M_delta/B = " << a.d.M_delta / b.B << "\n";
  const tw::StateSpace s = vehicle::model(); // k = 2742 N m
  const auto shown = [](double v) { return std::abs(v) < 1e-9 ? 0.0 : v; }; // rounding noise as 0
  out << "A (x = u, w, theta, q, delta, nu):\n" << std::setprecision(4) << s.A.unaryExpr(shown) << "\n";
  out << "a45 = " << s.A(3, 4) << " = -k/B_A, a46 = " << shown(s.A(3, 5)) << "\nopen-loop eigenvalues: ";
  const Eigen::VectorXcd ev = s.A.eigenvalues();
  for (const auto& l : ev) out << l << ' ';
  out << "\n";
  //! [towed_vehicle]
  expect(std::abs(s.A(3, 4) + vehicle::k_printed / b.B_A) < 1e-9, "a45 = -k/B_A (B_A = B_1 = B/2)");
  expect(std::abs(s.A(3, 5)) < 1e-9, "a46 = 0");
  expect(ev.real().maxCoeff() > 0.0, "open loop unstable");
}
