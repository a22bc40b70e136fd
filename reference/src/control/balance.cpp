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
      // An empty B or C adds nothing; Eigen forms a block of an empty matrix from a null pointer
      // plus an offset, which UBSan reports, so it is not formed.
      const double c_col = cw.rows() > 0 ? cw.col(i).cwiseAbs().sum() : 0.0;
      const double b_row = bw.cols() > 0 ? bw.row(i).cwiseAbs().sum() : 0.0;
      const double col = aw.col(i).cwiseAbs().sum() - std::abs(aw(i, i)) + c_col;
      const double row = aw.row(i).cwiseAbs().sum() - std::abs(aw(i, i)) + b_row;
      if (!(col > 0.0) || !(row > 0.0)) continue;
      const double f = std::exp2(std::round(0.5 * std::log2(row / col)));
      if (f == 1.0 || !std::isfinite(f)) continue;
      if (col * f + row / f >= 0.95 * (col + row)) continue;
      aw.col(i) *= f;
      aw.row(i) /= f;
      if (cw.rows() > 0) cw.col(i) *= f;
      if (bw.cols() > 0) bw.row(i) /= f;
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
