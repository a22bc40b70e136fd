#include "walters/annular/vortex_ring_lattice.hpp"

#include "../input_checks.hpp"
#include "walters/error.hpp"

#include <Eigen/Dense>

#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace walters::annular {

namespace {
using Vec = Eigen::Vector3d;
constexpr double four_pi = 4.0 * std::numbers::pi;

// Velocity induced at p by a straight vortex segment a -> b of unit strength.
Vec segment_velocity(const Vec& p, const Vec& a, const Vec& b) {
  const Vec r1 = p - a, r2 = p - b, r0 = b - a;
  const Vec cr = r1.cross(r2);
  const double cr2 = cr.squaredNorm();
  const double n1 = r1.norm(), n2 = r2.norm();
  if (cr2 < 1e-14 * r0.squaredNorm() || n1 < 1e-12 || n2 < 1e-12) return Vec::Zero();
  return cr * (r0.dot(r1 / n1 - r2 / n2) / (four_pi * cr2));
}

// Unit-strength vortex ring with corners (x0, t0) -> (x0, t1) -> (x1, t1) -> (x1, t0).
struct Ring {
  std::array<Vec, 4> corner;
  Vec velocity(const Vec& p) const {
    Vec v = Vec::Zero();
    for (int k = 0; k < 4; ++k) v += segment_velocity(p, corner[k], corner[(k + 1) % 4]);
    return v;
  }
};
} // namespace

RingLatticeSolution solve_vortex_ring_lattice(double aspect_ratio, int chordwise, int circumferential) {
  constexpr const char* where = "Section 3.2.2";
  check::positive(where, "aspect ratio AR", aspect_ratio);
  check::at_least(where, "chordwise panels", chordwise, 1);
  check::at_least(where, "circumferential panels", circumferential, 8);
  if (chordwise > 32 || circumferential > 256 || circumferential % 4 != 0)
    throw domain_error(where, "panel counts must be chordwise <= 32 and circumferential <= 256 and a "
                              "multiple of 4, got " + std::to_string(chordwise) + " x " +
                                  std::to_string(circumferential));
  const double c = 1.0, r = 0.5 * aspect_ratio * c;
  const int nx = chordwise, nt = circumferential, n = nx * nt;
  const double dx = c / nx, dt = 2.0 * std::numbers::pi / nt;
  auto point = [&](double x, double t) { return Vec(x, r * std::cos(t), r * std::sin(t)); };
  const double far = 200.0 * (c + 2.0 * r);

  std::vector<Ring> rings;          // bound rings, index i * nt + j
  std::vector<Ring> wake;           // one per trailing-edge ring, index j
  rings.reserve(n);
  for (int i = 0; i < nx; ++i) {
    const double xa = (i + 0.25) * dx, xb = xa + dx;
    for (int j = 0; j < nt; ++j) {
      const double t0 = j * dt, t1 = t0 + dt;
      rings.push_back({{point(xa, t0), point(xa, t1), point(xb, t1), point(xb, t0)}});
      if (i == nx - 1) wake.push_back({{point(xb, t0), point(xb, t1), point(far, t1), point(far, t0)}});
    }
  }
  // Collocation at the three-quarter-chord point of each flat facet, normal radially outward.
  Eigen::MatrixXd a(n, n);
  Eigen::VectorXd rhs(n);
  const double facet = r * std::cos(0.5 * dt);
  for (int i = 0; i < nx; ++i) {
    for (int j = 0; j < nt; ++j) {
      const int row = i * nt + j;
      const double tm = (j + 0.5) * dt;
      const Vec p(i * dx + 0.75 * dx, facet * std::cos(tm), facet * std::sin(tm));
      const Vec normal(0.0, std::cos(tm), std::sin(tm));
      for (int ii = 0; ii < nx; ++ii)
        for (int jj = 0; jj < nt; ++jj) {
          Vec v = rings[ii * nt + jj].velocity(p);
          if (ii == nx - 1) v += wake[jj].velocity(p);
          a(row, ii * nt + jj) = v.dot(normal);
        }
      rhs(row) = -normal.z(); // free stream (1, 0, alpha) per unit alpha
    }
  }
  const Eigen::VectorXd gamma = a.partialPivLu().solve(rhs);

  // Kutta-Joukowski on the circumferential bound segments, free stream x (linear theory).
  Vec force = Vec::Zero();
  double moment_le = 0.0; // first moment of the lift about the leading edge, x F_z
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < nt; ++j) {
      const double g = gamma(i * nt + j) - (i > 0 ? gamma((i - 1) * nt + j) : 0.0);
      const Ring& ring = rings[i * nt + j];
      const Vec f = g * Vec::UnitX().cross(ring.corner[1] - ring.corner[0]);
      force += f;
      moment_le += ring.corner[0].x() * f.z();
    }
  // C_L = F_z / (0.5 * 1 * S), rho = V = 1, S = 2 r c.
  const double q_s = 0.5 * 2.0 * r * c;
  const double cla = force.z() / q_s;

  // Trefftz plane: line vortex at node j (angle j dt) of strength G_{j-1} - G_j along +x,
  // G_j the strength of trailing-edge ring j (= the strip's total bound circulation).
  std::vector<double> g(nt), gamma_node(nt);
  for (int j = 0; j < nt; ++j) g[j] = gamma((nx - 1) * nt + j);
  for (int j = 0; j < nt; ++j) gamma_node[j] = g[(j + nt - 1) % nt] - g[j];
  double drag = 0.0;
  for (int j = 0; j < nt; ++j) {
    const Vec a0 = point(0.0, j * dt), a1 = point(0.0, (j + 1) * dt);
    const Vec mid = 0.5 * (a0 + a1), edge = a1 - a0;
    const Vec lift_dir = Vec::UnitX().cross(edge).normalized();
    Vec v = Vec::Zero();
    for (int k = 0; k < nt; ++k) {
      const Vec d = mid - point(0.0, k * dt);
      v += gamma_node[k] / (2.0 * std::numbers::pi) * Vec::UnitX().cross(d) / d.squaredNorm();
    }
    drag -= 0.5 * g[j] * edge.norm() * v.dot(lift_dir);
  }
  const double cdi = drag / q_s;  // per alpha^2
  const RingLatticeSolution out{nx, nt, cla, force.y() / force.z(), cdi / (cla * cla), moment_le / (force.z() * c)};
  for (const double v : {out.lift_curve_slope, out.side_to_lift_ratio, out.induced_drag_factor, out.chordwise_centre})
    walters::detail::finite_result(where, "result (the lattice is singular)", v);
  return out;
}

} // namespace walters::annular
