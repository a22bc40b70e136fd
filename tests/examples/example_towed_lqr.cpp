// Worked example of derivations/lqr.md: the towed-vehicle modal-control design of Section
// 5.2.2, end to end: Bryson weights -> CARE solution K -> gain G -> closed-loop poles ->
// guaranteed margins, with the bending-mode flaps xi and without.
#include "example.hpp"
#include "towed_vehicle_5_2_1.hpp"

#include "walters/control/bryson.hpp"
#include "walters/control/lqr.hpp"
#include "walters/control/lqr_margins.hpp"
#include "walters/towed/modal_control.hpp"

#include <Eigen/Dense>

#include <cmath>
#include <iomanip>
#include <numbers>

WALTERS_EXAMPLE(towed_lqr) {
  using namespace walters;
  using walters_examples::expect;
  //! [towed_lqr]
  const towed::StateSpace plant = walters_examples::towed_5_2_1::model(); // Eq. (3.75), k = 2742
  const towed::BrysonMaxima mx = towed::nominal_bryson_maxima();          // project's choice

  // 1. Weights by Bryson's rule, C = I: Q = diag(1/x_max^2), R = rho diag(1/u_max^2).
  Eigen::VectorXd x_max(6), u_max(2);
  x_max << mx.u, mx.w, mx.theta, mx.q, mx.delta, mx.nu;
  u_max << mx.eta, mx.xi;
  const auto w = control::bryson_weights(Eigen::MatrixXd::Identity(6, 6), x_max, u_max, mx.rho);
  out << "Q diagonal: " << w.Q.diagonal().transpose() << "\nR diagonal: " << w.R.diagonal().transpose() << "\n";

  // 2. The stabilising CARE solution K and the gain G = R^-1 B^T K, u = -Gx.
  const Eigen::MatrixXd A = plant.A, B = plant.B;
  const control::LqrResult d = control::lqr(A, B, w.Q, w.R);
  out << "CARE relative residual: " << std::setprecision(2) << d.relative_residual << std::setprecision(4)
      << "\nG (rows eta, xi; columns u, w, theta, q, delta, nu):\n" << d.G << "\n";

  // 3. Closed-loop poles, eigenvalues of A - BG (open loop for comparison).
  const Eigen::VectorXcd open = Eigen::EigenSolver<Eigen::MatrixXd>(A).eigenvalues();
  out << "open-loop poles:   ";
  for (const auto& p : open) out << p << ' ';
  out << "\nclosed-loop poles: ";
  for (const auto& p : d.closed_loop_poles) out << p << ' ';

  // 4. Margins: Kalman's identity guarantees gain (1/2, inf) and phase >= 60 deg per channel.
  const control::LqrMargins m = control::lqr_margins(A, B, d.G, w.R);
  out << "\nmin return difference: " << m.min_return_difference << " at " << m.omega_at_min << " rad/s\n";
  const char* names[] = {"eta", "xi"};
  for (std::size_t j = 0; j < m.channels.size(); ++j)
    out << names[j] << " channel: gain margin (" << m.channels[j].gain_lower << ", " << m.channels[j].gain_upper
        << "), phase margin " << m.channels[j].phase_margin_deg << " deg\n";

  // 5. The flexible mode with eta only and with eta and xi.
  for (auto set : {towed::ControlSet::eta_only, towed::ControlSet::eta_and_xi}) {
    const towed::ModalDesign md = towed::modal_lqr(plant, mx, set);
    const towed::FlexibleMode f = towed::flexible_mode(md.A_closed, plant.L, mx);
    out << (set == towed::ControlSet::eta_only ? "eta only:    " : "eta and xi:  ") << "flexible mode "
        << f.frequency << " rad/s, damping " << f.damping << ", peak |w/w_F| " << f.peak_gain_db << " dB\n";
  }
  //! [towed_lqr]
  for (const auto& p : d.closed_loop_poles) expect(p.real() < 0.0, "closed loop Hurwitz");
  expect(open.real().maxCoeff() > 0.0, "the open loop is unstable (a_22 > 0)");
  expect((d.K - d.K.transpose()).norm() <= 1e-12 * d.K.norm(), "K symmetric");
  expect(d.relative_residual < 1e-12, "CARE residual");
  // G = R^-1 B^T K recomputed independently of lqr().
  expect((d.G - w.R.inverse() * B.transpose() * d.K).norm() <= 1e-9 * d.G.norm(), "G = R^-1 B^T K");
  expect(m.guaranteed_margins_hold, "Kalman's guaranteed margins");
  for (const auto& c : m.channels) expect(c.phase_margin_deg >= 60.0 && c.gain_lower <= 0.5, "margins per channel");
}
