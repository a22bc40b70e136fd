#pragma once
/// \file
/// \brief Bryson's rule for the LQR weights (Section 3.3.3): normalise each output and each
///        control by the largest excursion one tolerates.
///
/// With \f$|y_k| \le y_{k\max}\f$ and \f$|u_j| \le u_{j\max}\f$ the cost
/// \f$J = \int_0^\infty \sum_k (y_k/y_{k\max})^2 + \rho\sum_j (u_j/u_{j\max})^2\,dt\f$ is (3.92)
/// with the weights below. Derivation: \ref derivation_lqr. Tests:
/// tests/control/test_lqr.cpp.

#include <Eigen/Dense>

namespace walters::control {

/// The weighting matrices \f$Q\f$ and \f$R\f$ of Bryson's rule.
struct BrysonWeights {
  Eigen::MatrixXd Q; ///< \f$n\times n\f$ state weight.
  Eigen::MatrixXd R; ///< \f$m\times m\f$ control weight.
};

/// State weight \f$Q = C^T\operatorname{diag}(1/y_{k\max}^2)\,C\f$.
///
/// \thesiseq{3.3.3-bryson}
///
/// \param c output matrix \f$C\f$ (\f$p\times n\f$), finite.
/// \param y_max largest tolerated output excursions \f$y_{k\max} > 0\f$ (\f$p\f$ entries, units
///        of the outputs).
/// \return \f$Q\f$ (symmetric positive semidefinite; definite only when
///         \f$\operatorname{rank} C = n\f$, and diagonal only when the rows of \f$C\f$ have
///         disjoint supports).
/// \throws dimension_error when `y_max` has not \f$p\f$ entries; non_finite_error; walters::domain_error
///         naming Section 3.3.3 when some \f$y_{k\max} \le 0\f$.
[[nodiscard]] Eigen::MatrixXd bryson_q(const Eigen::MatrixXd& c, const Eigen::VectorXd& y_max);

/// Control weight \f$R = \rho\operatorname{diag}(1/u_{j\max}^2)\f$.
///
/// \thesiseq{3.3.3-bryson}
///
/// \param u_max largest tolerated control excursions \f$u_{j\max} > 0\f$ (\f$m \ge 1\f$
///        entries, units of the controls, e.g. rad for a flap).
/// \param rho relative weight of control effort, \f$\rho > 0\f$ (dimensionless).
/// \return \f$R\f$ (diagonal, positive definite).
/// \throws walters::domain_error naming Section 3.3.3 when \f$\rho \le 0\f$ or some
///         \f$u_{j\max} \le 0\f$ (or none given); non_finite_error.
[[nodiscard]] Eigen::MatrixXd bryson_r(const Eigen::VectorXd& u_max, double rho);

/// Both weights of Bryson's rule, bryson_q() and bryson_r().
///
/// \thesiseq{3.3.3-bryson}
///
/// \param c \f$C\f$ (\f$p\times n\f$). \param y_max \f$y_{k\max}\f$ (\f$p\f$ entries, \f$>0\f$).
/// \param u_max \f$u_{j\max}\f$ (\f$m\f$ entries, \f$>0\f$). \param rho \f$\rho > 0\f$.
/// \return \f$Q\f$ and \f$R\f$.
/// \throws as bryson_q() and bryson_r().
[[nodiscard]] BrysonWeights bryson_weights(const Eigen::MatrixXd& c, const Eigen::VectorXd& y_max,
                                           const Eigen::VectorXd& u_max, double rho);

} // namespace walters::control
