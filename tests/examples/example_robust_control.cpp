// Worked example of derivations/robust_control.md: LQG on the towed vehicle of Section 5.2.1
// with the pitch rate q and the deflection delta measured, the gust as process noise. The
// separation principle: the loop's poles are the regulator's and the filter's.
#include "example.hpp"
#include "towed_vehicle_5_2_1.hpp"

#include "walters/control/bryson.hpp"
#include "walters/control/kalman.hpp"
#include "walters/control/lqg.hpp"
#include "walters/control/lqr.hpp"
#include "walters/towed/modal_control.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

WALTERS_EXAMPLE(robust_control) {
  using walters_examples::expect;
  namespace ctl = walters::control;
  namespace tw = walters::towed;
  //! [robust_control]
  const tw::StateSpace plant = walters_examples::towed_5_2_1::model();
  const tw::BrysonMaxima mx = tw::nominal_bryson_maxima();
  Eigen::VectorXd x_max(6), u_max(2);
  x_max << mx.u, mx.w, mx.theta, mx.q, mx.delta, mx.nu;
  u_max << mx.eta, mx.xi;
  const auto w = ctl::bryson_weights(Eigen::MatrixXd::Identity(6, 6), x_max, u_max, mx.rho);
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(3, 6); // sensors: w, q and delta
  C(0, 1) = 1.0; C(1, 3) = 1.0; C(2, 4) = 1.0;
  const Eigen::MatrixXd G = plant.L, W = Eigen::MatrixXd::Constant(1, 1, 1.0);   // gust intensity 1 (m/s)^2 s
  const Eigen::MatrixXd V = Eigen::Vector3d(1e-4, 1e-6, 1e-6).asDiagonal();     // sensor noise (choice)
  const Eigen::MatrixXd A = plant.A, B = plant.B;
  const ctl::LqgResult lqg = ctl::lqg(A, B, C, w.Q, w.R, G, W, V);
  const ctl::KalmanResult kf = ctl::kalman(A, G, C, W, V);
  const ctl::LqrResult reg = ctl::lqr(A, B, w.Q, w.R);
  out << "filter gain L (3 sensors):\n" << lqg.L << "\nestimator poles: ";
  for (const auto& l : kf.estimator_poles) out << l << ' ';
  out << "\nregulator poles: ";
  for (const auto& l : reg.closed_loop_poles) out << l << ' ';
  out << "\nLQG loop (12 poles): ";
  for (const auto& l : lqg.closed_loop_poles) out << l << ' ';
  out << "\n";
  //! [robust_control]
  // Separation: every loop pole is a regulator or an estimator pole.
  for (const auto& l : lqg.closed_loop_poles) {
    double d = 1e300;
    for (const auto& r : reg.closed_loop_poles) d = std::min(d, std::abs(l - r));
    for (const auto& e : kf.estimator_poles) d = std::min(d, std::abs(l - e));
    expect(d < 1e-6 * std::max(1.0, std::abs(l)), "separation principle");
  }
}
