#include "walters/control/ordered_schur.hpp"

#include "validate.hpp"

#include <Eigen/Eigenvalues>

#include <vector>

namespace walters::control {
namespace {

struct Block {
  Eigen::Index size;
  bool stable;
};

// Exchanges the adjacent blocks T(j:j+p, j:j+p) and T(j+p:j+p+q, j+p:j+p+q).
double swap_blocks(Eigen::MatrixXd& t, Eigen::MatrixXd& u, Eigen::Index j, Eigen::Index p,
                   Eigen::Index q) {
  const Eigen::Index n = t.rows(), s = p + q;
  const Eigen::MatrixXd t11 = t.block(j, j, p, p);
  const Eigen::MatrixXd t12 = t.block(j, j + p, p, q);
  const Eigen::MatrixXd t22 = t.block(j + p, j + p, q, q);
  // Sylvester T11 X - X T22 = T12 in Kronecker form (column-major vec):
  // (I_q (x) T11 - T22^T (x) I_p) vec X = vec T12.
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(p * q, p * q);
  for (Eigen::Index c = 0; c < q; ++c)
    for (Eigen::Index i = 0; i < p; ++i)
      for (Eigen::Index l = 0; l < p; ++l) k(c * p + i, c * p + l) += t11(i, l);
  for (Eigen::Index c = 0; c < q; ++c)
    for (Eigen::Index d = 0; d < q; ++d)
      for (Eigen::Index i = 0; i < p; ++i) k(c * p + i, d * p + i) -= t22(d, c);
  const Eigen::VectorXd vec12 = Eigen::Map<const Eigen::VectorXd>(t12.data(), p * q);
  const Eigen::VectorXd vecx = k.fullPivLu().solve(vec12);
  Eigen::MatrixXd z(s, q);
  z.topRows(p) = -Eigen::Map<const Eigen::MatrixXd>(vecx.data(), p, q);
  z.bottomRows(q).setIdentity();
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(z);
  const Eigen::MatrixXd qm = qr.householderQ() * Eigen::MatrixXd::Identity(s, s);
  t.block(j, j, s, n - j) = qm.transpose() * t.block(j, j, s, n - j);
  t.block(0, j, j + s, s) = t.block(0, j, j + s, s) * qm;
  u.middleCols(j, s) = u.middleCols(j, s) * qm;
  const double dropped = t.block(j + q, j, p, q).cwiseAbs().maxCoeff();
  t.block(j + q, j, p, q).setZero();
  return dropped;
}

} // namespace

OrderedSchur stable_ordered_schur(const Eigen::MatrixXd& m) {
  constexpr const char* ref = "Section 3.3.3 ordered Schur form";
  detail::require_nonempty_square(ref, "M", m);
  detail::require_finite(ref, "M", m);
  const Eigen::Index n = m.rows();
  Eigen::RealSchur<Eigen::MatrixXd> schur(m);
  if (schur.info() != Eigen::Success)
    throw convergence_error(ref, "real Schur iteration failed", "Eigen::RealSchur info != Success");
  OrderedSchur out;
  out.U = schur.matrixU();
  out.T = schur.matrixT();
  Eigen::MatrixXd& t = out.T;
  for (Eigen::Index jc = 0; jc < n; ++jc)
    for (Eigen::Index i = jc + 2; i < n; ++i) t(i, jc) = 0.0;

  std::vector<Block> blocks;
  out.min_abs_real = std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < n;) {
    const bool pair = i + 1 < n && t(i + 1, i) != 0.0;
    const double re = pair ? 0.5 * (t(i, i) + t(i + 1, i + 1)) : t(i, i);
    out.min_abs_real = std::min(out.min_abs_real, std::abs(re));
    blocks.push_back({pair ? 2 : 1, re < 0.0});
    i += pair ? 2 : 1;
  }
  // Move each stable block up past the unstable ones before it.
  std::size_t first_free = 0; // index in `blocks` where the next stable block belongs
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    if (!blocks[b].stable) continue;
    for (std::size_t c = b; c > first_free; --c) {
      Eigen::Index start = 0;
      for (std::size_t e = 0; e + 1 < c; ++e) start += blocks[e].size;
      const double dropped = swap_blocks(t, out.U, start, blocks[c - 1].size, blocks[c].size);
      out.max_swap_residual = std::max(out.max_swap_residual, dropped);
      std::swap(blocks[c - 1], blocks[c]);
    }
    ++first_free;
  }
  for (std::size_t b = 0; b < first_free; ++b) out.stable += blocks[b].size;
  detail::require_finite_result(ref, "Schur factor U", out.U);
  detail::require_finite_result(ref, "Schur form T", out.T);
  return out;
}

} // namespace walters::control
