#pragma once
// The scalar H-infinity synthesis problem of the unit tests, the derivation checks and the
// argument battery: xdot = a x + w1 + u, z = [x; u], y = x + w2. Its DGKF solutions have a
// closed form (X = Y = (a + sqrt(a^2 + s))/s, s = 1 - 1/gamma^2; see tests/control/test_hinf.cpp).
#include "walters/control/hinf.hpp"

#include <Eigen/Dense>

inline walters::control::GeneralizedPlant scalar_hinf_plant(double a) {
  using Eigen::MatrixXd;
  walters::control::GeneralizedPlant p;
  p.A = MatrixXd::Constant(1, 1, a);
  p.B1 = (MatrixXd(1, 2) << 1, 0).finished();
  p.B2 = MatrixXd::Constant(1, 1, 1.0);
  p.C1 = (MatrixXd(2, 1) << 1, 0).finished();
  p.C2 = MatrixXd::Constant(1, 1, 1.0);
  p.D11 = MatrixXd::Zero(2, 2);
  p.D12 = (MatrixXd(2, 1) << 0, 1).finished();
  p.D21 = (MatrixXd(1, 2) << 0, 1).finished();
  p.D22 = MatrixXd::Constant(1, 1, 0.0);
  return p;
}
