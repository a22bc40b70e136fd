#pragma once
// The scalar H-infinity synthesis problem of the unit tests, the derivation checks and the
// argument battery: xdot = a x + w1 + u, z = [x; u], y = x + w2. Its DGKF solutions have a
// closed form (X = Y = (a + sqrt(a^2 + s))/s, s = 1 - 1/gamma^2; see tests/control/test_hinf.cpp).
#include "walters/control/hinf.hpp"

#include <Eigen/Dense>

#include <cmath>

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

// Optimal gamma of scalar_hinf_plant(a) from its closed form (DGKF for n = 1):
// X = Y = stabilising root (a + sqrt(a^2 + s))/s of -s X^2 + 2 a X + 1 = 0, s = 1 - 1/g^2
// (X = -1/(2a) at s = 0); attainable iff a^2 + s > 0, X >= 0 and rho(XY) = X^2 < g^2.
inline double scalar_gamma_opt(double a) {
  const auto ok = [a](double g) {
    const double s = 1.0 - 1.0 / (g * g);
    if (a * a + s <= 0.0) return false;
    const double x = std::abs(s) < 1e-15 ? -1.0 / (2.0 * a) : (a + std::sqrt(a * a + s)) / s;
    return x >= 0.0 && x < g;
  };
  double lo = 1e-6, hi = 1e6;
  for (int i = 0; i < 200; ++i) {
    const double mid = std::sqrt(lo * hi);
    (ok(mid) ? hi : lo) = mid;
  }
  return hi;
}
