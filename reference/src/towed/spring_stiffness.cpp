#include "walters/towed/spring_stiffness.hpp"
#include "walters/linalg/lapack.hpp"

#include "towed_checks.hpp"
#include "walters/error.hpp"


namespace walters::towed {

namespace {
constexpr const char* spring_stiffness_eq = "Section 5.2.1 spring stiffness";
}

Eigen::Matrix4d rigid_body_matrix(const MassProperties& body, const SteadyFlight& flight,
                                  const StabilityDerivatives& d) {
  check::positive(spring_stiffness_eq, "vehicle mass m", body.m);
  check::positive(spring_stiffness_eq, "pitch inertia B", body.B);
  check::positive(spring_stiffness_eq, "trim speed u0", flight.u0);
  check::finite(spring_stiffness_eq, "steady lift L_v", flight.L_v);
  check::finite(spring_stiffness_eq, "steady drag D_v", flight.D_v);
  detail::check_derivatives(spring_stiffness_eq, d);
  Eigen::Matrix4d A = Eigen::Matrix4d::Zero();
  A(0, 0) = d.X_u / body.m;
  A(0, 1) = d.X_w / body.m;
  A(0, 2) = -flight.L_v / body.m;
  A(1, 0) = d.Z_u / body.m;
  A(1, 1) = d.Z_w / body.m;
  A(1, 2) = flight.D_v / body.m;
  A(1, 3) = flight.u0;
  A(2, 3) = 1.0;
  A(3, 1) = d.M_w / body.B;
  A(3, 3) = d.M_q / body.B;
  walters::detail::finite_result_entries(spring_stiffness_eq, "entry of the rigid-body matrix", A);
  return A;
}

std::complex<double> short_period_eigenvalue(const Eigen::Matrix4d& A4) {
  walters::detail::finite_entries(spring_stiffness_eq, "rigid-body matrix A4", A4);
  const Eigen::VectorXcd ev = linalg::eigenvalues(Eigen::MatrixXd(A4));
  std::complex<double> best{0.0, 0.0};
  for (int i = 0; i < 4; ++i)
    if (ev(i).imag() > best.imag()) best = ev(i);
  if (!(best.imag() > 0.0))
    throw domain_error(spring_stiffness_eq, "rigid-body matrix has no oscillatory mode (all eigenvalues real)");
  return best;
}

double spring_stiffness(double omega_s, double B_A) {
  check::positive(spring_stiffness_eq, "frequency omega_s", omega_s);
  check::positive(spring_stiffness_eq, "aft body inertia B_A", B_A);
  return walters::detail::finite_result(spring_stiffness_eq, "stiffness k", omega_s * omega_s * B_A);
}

} // namespace walters::towed
