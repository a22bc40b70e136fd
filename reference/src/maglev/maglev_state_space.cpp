#include "walters/maglev/maglev_state_space.hpp"

#include "maglev_checks.hpp"
#include "walters/error.hpp"

#include <cmath>

namespace walters::maglev {

namespace {
MaglevState unpack(MaglevModel model, const Eigen::VectorXd& x) {
  MaglevState s;
  s.z = x(0);
  s.w = x(1);
  s.theta = x(2);
  s.q = x(3);
  if (model == MaglevModel::flexible) {
    s.delta = x(4);
    s.nu = x(5);
  }
  return s;
}
Eigen::Index n_states(MaglevModel m) { return m == MaglevModel::flexible ? 6 : 4; }
} // namespace

Eigen::VectorXd longitudinal_rates(const MaglevParameters& p, MaglevModel model,
                                   const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                                   const Eigen::Vector2d& d, const FlexibleReading& reading) {
  constexpr const char* eq = "Eq. (3.77)";
  const Eigen::Index n = n_states(model);
  if (model != MaglevModel::rigid && model != MaglevModel::flexible)
    throw domain_error(eq, "model must be rigid or flexible, got " +
                               std::to_string(static_cast<int>(model)));
  if (x.size() != n)
    throw domain_error(eq, "state vector x must have " + std::to_string(n) + " entries, got " +
                               std::to_string(x.size()));
  if (u.size() != 2 && u.size() != 3)
    throw domain_error(eq, "control vector u must have 2 or 3 entries, got " + std::to_string(u.size()));
  walters::detail::finite_entries(eq, "state vector x", x);
  walters::detail::finite_entries(eq, "control vector u", u);
  walters::detail::finite_entries(eq, "disturbance vector d", d);
  const MaglevState s = unpack(model, x);
  MaglevControls c;
  c.alpha_z = u(0);
  c.alpha_p = u(1);
  if (u.size() == 3) c.alpha_B = u(2);
  MaglevDisturbance dist;
  dist.track_z = d(0);
  dist.w_gust = d(1);
  Eigen::VectorXd r(n);
  if (model == MaglevModel::rigid) {
    const MaglevState rr = rigid_body_rates(p, s, c, dist);
    r << rr.z, rr.w, rr.theta, rr.q;
  } else {
    const MaglevState rr = flexible_rates(p, s, c, dist, reading);
    r << rr.z, rr.w, rr.theta, rr.q, rr.delta, rr.nu;
  }
  return r;
}

Eigen::VectorXd longitudinal_trim(const MaglevParameters& p, MaglevModel model,
                                  const FlexibleReading& reading) {
  constexpr const char* eq = "Eq. (3.77)";
  if (model != MaglevModel::rigid && model != MaglevModel::flexible)
    throw domain_error(eq, "model must be rigid or flexible, got " +
                               std::to_string(static_cast<int>(model)));
  check_parameters(p, eq, model == MaglevModel::flexible);
  const Eigen::Index n = n_states(model);
  const Eigen::Index k = n / 2; // unknown positions z, theta[, delta] at even indices
  const Eigen::VectorXd u0 = Eigen::VectorXd::Zero(2);
  const Eigen::Vector2d d0 = Eigen::Vector2d::Zero();
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  auto residual = [&](const Eigen::VectorXd& xx) {
    const Eigen::VectorXd r = longitudinal_rates(p, model, xx, u0, d0, reading);
    Eigen::VectorXd out(k);
    for (Eigen::Index i = 0; i < k; ++i) out(i) = r(2 * i + 1); // accelerations
    return out;
  };
  const double h = 1e-7;
  for (int it = 0; it < 50; ++it) {
    const Eigen::VectorXd f = residual(x);
    if (f.cwiseAbs().maxCoeff() < 1e-12) return x;
    Eigen::MatrixXd jac(k, k);
    for (Eigen::Index j = 0; j < k; ++j) {
      Eigen::VectorXd xp = x, xm = x;
      xp(2 * j) += h;
      xm(2 * j) -= h;
      jac.col(j) = (residual(xp) - residual(xm)) / (2 * h);
    }
    const Eigen::VectorXd dx = jac.fullPivLu().solve(-f);
    for (Eigen::Index j = 0; j < k; ++j) x(2 * j) += dx(j);
    if (!x.allFinite()) break;
  }
  const Eigen::VectorXd f = residual(x);
  if (x.allFinite() && f.cwiseAbs().maxCoeff() < 1e-9) return x;
  throw domain_error(eq, "trim not found: residual " + format_value(f.cwiseAbs().maxCoeff()));
}

LongitudinalModel linearise_longitudinal(const MaglevParameters& p, MaglevModel model,
                                         bool bending_surface, const FlexibleReading& reading,
                                         double step) {
  constexpr const char* eq = "Eq. (3.77)";
  check::positive(eq, "difference step", step);
  const Eigen::VectorXd x0 = longitudinal_trim(p, model, reading);
  const Eigen::Index n = x0.size();
  const Eigen::Index m = (model == MaglevModel::flexible && bending_surface) ? 3 : 2;
  const Eigen::VectorXd u0 = Eigen::VectorXd::Zero(m);
  const Eigen::Vector2d d0 = Eigen::Vector2d::Zero();
  LongitudinalModel out;
  out.A.resize(n, n);
  out.B.resize(n, m);
  out.G.resize(n, 2);
  for (Eigen::Index j = 0; j < n; ++j) {
    Eigen::VectorXd xp = x0, xm = x0;
    xp(j) += step;
    xm(j) -= step;
    out.A.col(j) = (longitudinal_rates(p, model, xp, u0, d0, reading) -
                    longitudinal_rates(p, model, xm, u0, d0, reading)) / (2 * step);
  }
  for (Eigen::Index j = 0; j < m; ++j) {
    Eigen::VectorXd up = u0, um = u0;
    up(j) += step;
    um(j) -= step;
    out.B.col(j) = (longitudinal_rates(p, model, x0, up, d0, reading) -
                    longitudinal_rates(p, model, x0, um, d0, reading)) / (2 * step);
  }
  for (Eigen::Index j = 0; j < 2; ++j) {
    Eigen::Vector2d dp = d0, dm = d0;
    dp(j) += step;
    dm(j) -= step;
    out.G.col(j) = (longitudinal_rates(p, model, x0, u0, dp, reading) -
                    longitudinal_rates(p, model, x0, u0, dm, reading)) / (2 * step);
  }
  out.trim = unpack(model, x0);
  walters::detail::finite_result_entries(eq, "entry of A", out.A);
  walters::detail::finite_result_entries(eq, "entry of B", out.B);
  walters::detail::finite_result_entries(eq, "entry of G", out.G);
  return out;
}

} // namespace walters::maglev
