// Worked example of derivations/maglev_flexible_mode.md: modal control of the Magneplane's
// flexible mode (Sections 3.3.2 and 5.1.3). Parameters of validation/cases/maglev.toml (ft,
// slug, s, lbf, rad; most are the project's stated choices, the thesis prints few), bending
// frequency 1.5 Hz; LQR with Bryson weights on the rigid states, with and without the bending
// surface alpha_B; the least-damped closed-loop pole and the bending mode.
#include "example.hpp"
#include "maglev_magneplane.hpp"

#include "walters/control/bryson.hpp"
#include "walters/control/lqr.hpp"
#include "walters/control/lqr_margins.hpp"
#include "walters/maglev/maglev_state_space.hpp"

#include <Eigen/Dense>

#include <cmath>
#include <numbers>
WALTERS_EXAMPLE(maglev_flexible_mode) {
  using walters_examples::expect;
  namespace mg = walters::maglev;
  namespace ctl = walters::control;
  constexpr double two_pi = 2.0 * std::numbers::pi;
  //! [maglev_flexible_mode]
  const mg::MaglevParameters p = walters_examples::magneplane();
  for (bool surface : {false, true}) {
    // Linear 7-DOF model (3.88)-(3.91) about trim: x = (z, w, theta, q, delta, nu).
    const mg::LongitudinalModel lin = mg::linearise_longitudinal(p, mg::MaglevModel::flexible, surface);
    // Bryson weights on z, w, theta, q (0.1 ft, 0.5 ft/s, 0.005 rad, 0.02 rad/s), surfaces 0.1 rad.
    const Eigen::MatrixXd C = Eigen::MatrixXd::Identity(6, 6).topRows(4);
    const Eigen::Vector4d y_max(0.1, 0.5, 0.005, 0.02);
    const auto w = ctl::bryson_weights(C, y_max, Eigen::VectorXd::Constant(lin.B.cols(), 0.1), 1.0);
    const ctl::LqrResult d = ctl::lqr(lin.A, lin.B, w.Q, w.R);
    std::complex<double> least{0.0, 0.0};
    double zeta_min = 2.0;
    for (const auto& l : d.closed_loop_poles)
      if (l.imag() > 0 && -l.real() / std::abs(l) < zeta_min) { zeta_min = -l.real() / std::abs(l); least = l; }
    const ctl::LqrMargins m = ctl::lqr_margins(lin.A, lin.B, d.G, w.R);
    out << (surface ? "with alpha_B:    " : "alpha_z, alpha_p:") << " least-damped pole " << least << " ("
        << std::abs(least) / two_pi << " Hz, damping " << zeta_min << "), guaranteed margins "
        << (m.guaranteed_margins_hold ? "hold" : "fail") << "\n";
    for (const auto& l : d.closed_loop_poles) expect(l.real() < 0.0, "closed loop Hurwitz");
    expect(m.guaranteed_margins_hold, "Kalman's margins");
  }
  const mg::LongitudinalModel rigid = mg::linearise_longitudinal(p, mg::MaglevModel::rigid, false);
  out << "rigid heave " << std::sqrt(-rigid.A(1, 0)) / two_pi << " Hz, rigid pitch "
      << std::sqrt(-rigid.A(3, 2)) / two_pi << " Hz, bending " << p.bending_frequency / two_pi << " Hz\n";
  //! [maglev_flexible_mode]
}
