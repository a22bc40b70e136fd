#pragma once
// Internal (not installed): a diagonal state scaling that makes the toolkit's decisions
// independent of the state coordinates' units. The PBH rank tests, the Lyapunov solve of
// h2_norm() and the H-infinity Riccati equations run on x = D x~ with D = diag(d), powers of
// two (exact), chosen so that the off-diagonal column and row 1-norms of [A B; C 0] at each
// state agree (the balancing of LAPACK's dgebal extended by the input and output maps).

#include <Eigen/Dense>

namespace walters::control::detail {

/// d with D^-1 A D, D^-1 B, C D balanced. b or c may have zero columns/rows.
[[nodiscard]] Eigen::VectorXd state_balance(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                                            const Eigen::MatrixXd& c);

/// D^-1 M D.
[[nodiscard]] Eigen::MatrixXd balance_similarity(const Eigen::MatrixXd& m, const Eigen::VectorXd& d);

} // namespace walters::control::detail
