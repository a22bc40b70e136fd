#pragma once
// Induced velocities of unit straight vortex segments (Biot-Savart), shared by the planar and the
// non-planar vortex lattices (not installed). Katz & Plotkin, Low-Speed Aerodynamics, Sec. 10.4.

#include <Eigen/Core>

#include <numbers>

namespace walters::aero::detail {

/// Velocity induced at p by a straight vortex segment a -> b of unit strength; zero on its line.
inline Eigen::Vector3d segment_velocity(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d r1 = p - a, r2 = p - b, r0 = b - a;
  const Eigen::Vector3d cross = r1.cross(r2);
  const double c2 = cross.squaredNorm();
  if (c2 < 1e-20 * r0.squaredNorm() * r0.squaredNorm()) return Eigen::Vector3d::Zero(); // on the line
  return cross / (4.0 * std::numbers::pi * c2) * r0.dot(r1.normalized() - r2.normalized());
}

/// Velocity induced at p by a semi-infinite unit vortex starting at a and running along +x.
inline Eigen::Vector3d trailing_velocity(const Eigen::Vector3d& p, const Eigen::Vector3d& a) {
  const Eigen::Vector3d e(1.0, 0.0, 0.0), r = p - a;
  const Eigen::Vector3d cross = e.cross(r);
  const double c2 = cross.squaredNorm();
  if (c2 < 1e-24 * (1.0 + r.squaredNorm())) return Eigen::Vector3d::Zero();
  return cross / (4.0 * std::numbers::pi * c2) * (1.0 + e.dot(r) / r.norm());
}

/// Horseshoe of unit circulation: from +infinity to a, bound a -> b, b to +infinity.
inline Eigen::Vector3d horseshoe_velocity(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return segment_velocity(p, a, b) + trailing_velocity(p, b) - trailing_velocity(p, a);
}

} // namespace walters::aero::detail
