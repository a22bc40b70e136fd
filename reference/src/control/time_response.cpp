#include "walters/control/time_response.hpp"

#include "balance.hpp"
#include "validate.hpp"
#include "walters/error.hpp"

#include <unsupported/Eigen/MatrixFunctions>

#include <cmath>

namespace walters::control {

namespace {
constexpr const char* time_response_ref = "Section 3.3.3 time response";

void check_ab(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  detail::require_nonempty_square(time_response_ref, "A", a);
  if (b.rows() != a.rows() || b.cols() == 0)
    throw dimension_error(time_response_ref, "mismatched shapes",
                          "B must have " + std::to_string(a.rows()) + " rows and >= 1 column, got " +
                              detail::shape(b));
  detail::require_finite(time_response_ref, "A", a);
  detail::require_finite(time_response_ref, "B", b);
}

void check_cd(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, const Eigen::MatrixXd& c,
              const Eigen::MatrixXd& d) {
  if (c.cols() != a.rows() || c.rows() == 0)
    throw dimension_error(time_response_ref, "mismatched shapes",
                          "C must have " + std::to_string(a.rows()) + " columns and >= 1 row, got " +
                              detail::shape(c));
  detail::require_shape(time_response_ref, "D", d, c.rows(), b.cols());
  detail::require_finite(time_response_ref, "C", c);
  detail::require_finite(time_response_ref, "D", d);
}
} // namespace

ZohModel zoh_discretise(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, double h) {
  check_ab(a, b);
  check::positive(time_response_ref, "sample interval h", h);
  const Eigen::Index n = a.rows(), m = b.cols();
  // On balanced coordinates x = D x~ (Phi = D Phi~ D^-1, Gamma = D Gamma~): the error of the
  // exponential then does not grow with the condition of the state's scaling.
  const Eigen::VectorXd dv = detail::state_balance(a, b, Eigen::MatrixXd(0, n));
  Eigen::MatrixXd big = Eigen::MatrixXd::Zero(n + m, n + m);
  big.topLeftCorner(n, n) = detail::balance_similarity(a, dv) * h;
  big.topRightCorner(n, m) = dv.cwiseInverse().asDiagonal() * b * h;
  const Eigen::MatrixXd e = big.exp();
  if (!e.allFinite())
    throw walters::domain_error(time_response_ref, "exp([A B; 0 0] h) must be finite (A h overflows), got a "
                                     "non-finite entry for h = " + format_value(h));
  return {dv.asDiagonal() * e.topLeftCorner(n, n) * dv.cwiseInverse().asDiagonal(), dv.asDiagonal() * e.topRightCorner(n, m)};
}

TimeResponse simulate_zoh(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                          const Eigen::MatrixXd& c, const Eigen::MatrixXd& d,
                          const Eigen::MatrixXd& u, double h, const Eigen::VectorXd& x0) {
  check_ab(a, b);
  check_cd(a, b, c, d);
  const Eigen::Index n = a.rows(), m = b.cols();
  if (u.cols() != m || u.rows() == 0)
    throw dimension_error(time_response_ref, "mismatched shapes",
                          "u must have " + std::to_string(m) + " columns and >= 1 row, got " +
                              detail::shape(u));
  detail::require_finite(time_response_ref, "u", u);
  if (x0.size() != 0 && x0.size() != n)
    throw dimension_error(time_response_ref, "mismatched shapes",
                          "x0 must have " + std::to_string(n) + " entries, got " +
                              std::to_string(x0.size()));
  detail::require_finite(time_response_ref, "x0", x0);
  const ZohModel zoh = zoh_discretise(a, b, h);
  const Eigen::Index steps = u.rows();
  TimeResponse out;
  out.t = Eigen::VectorXd::LinSpaced(steps, 0.0, h * static_cast<double>(steps - 1));
  out.x.resize(steps, n);
  Eigen::VectorXd x = x0.size() ? x0 : Eigen::VectorXd::Zero(n);
  for (Eigen::Index k = 0; k < steps; ++k) {
    out.t(k) = h * static_cast<double>(k);
    out.x.row(k) = x.transpose();
    if (k + 1 < steps) x = zoh.Phi * x + zoh.Gamma * u.row(k).transpose();
  }
  out.y = out.x * c.transpose() + u * d.transpose();
  if (!out.x.allFinite() || !out.y.allFinite())
    throw walters::domain_error(time_response_ref, "the sampled response must stay finite (it overflows: A is "
                                     "unstable over this horizon), got a non-finite sample");
  return out;
}

TimeResponse step_response(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                           const Eigen::MatrixXd& c, const Eigen::MatrixXd& d, Eigen::Index input,
                           double t_end, double h) {
  check_ab(a, b);
  if (input < 0 || input >= b.cols())
    throw dimension_error(time_response_ref, "index out of range",
                          "input index must be in [0, " + std::to_string(b.cols()) + "), got " +
                              std::to_string(input));
  check::non_negative(time_response_ref, "final time t_end", t_end);
  check::positive(time_response_ref, "sample interval h", h);
  if (!(t_end / h <= 1e7))
    throw walters::domain_error(time_response_ref, "sample count t_end/h must be <= 1e7, got " +
                                         format_value(t_end / h));
  const auto steps = static_cast<Eigen::Index>(std::floor(t_end / h * (1.0 + 1e-12))) + 1;
  Eigen::MatrixXd u = Eigen::MatrixXd::Zero(steps, b.cols());
  u.col(input).setOnes();
  return simulate_zoh(a, b, c, d, u, h);
}

} // namespace walters::control
