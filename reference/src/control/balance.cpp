#include "balance.hpp"

#include <cmath>

namespace walters::control::detail {

Eigen::VectorXd state_balance(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, const Eigen::MatrixXd& c) {
  const Eigen::Index n = a.rows();
  Eigen::MatrixXd aw = a, bw = b, cw = c;
  Eigen::VectorXd d = Eigen::VectorXd::Ones(n);
  for (int sweep = 0; sweep < 40; ++sweep) {
    bool changed = false;
    for (Eigen::Index i = 0; i < n; ++i) {
      // Multiplied by f: column i of A and of C; divided: row i of A and of B.
      const double col = aw.col(i).cwiseAbs().sum() - std::abs(aw(i, i)) + cw.col(i).cwiseAbs().sum();
      const double row = aw.row(i).cwiseAbs().sum() - std::abs(aw(i, i)) + bw.row(i).cwiseAbs().sum();
      if (!(col > 0.0) || !(row > 0.0)) continue;
      const double f = std::exp2(std::round(0.5 * std::log2(row / col)));
      if (f == 1.0 || !std::isfinite(f)) continue;
      if (col * f + row / f >= 0.95 * (col + row)) continue;
      aw.col(i) *= f;
      aw.row(i) /= f;
      cw.col(i) *= f;
      bw.row(i) /= f;
      d(i) *= f;
      changed = true;
    }
    if (!changed) break;
  }
  return d;
}

Eigen::MatrixXd balance_similarity(const Eigen::MatrixXd& m, const Eigen::VectorXd& d) {
  return d.cwiseInverse().asDiagonal() * m * d.asDiagonal();
}

} // namespace walters::control::detail
