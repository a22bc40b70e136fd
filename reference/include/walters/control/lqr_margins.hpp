#pragma once
/// \file
/// \brief Robustness of an LQR loop beyond the thesis (its Further Work names robustness): the
///        return difference at the plant input and the guaranteed per-channel margins.
///
/// For \f$u = -Gx\f$ with \f$G = R^{-1}B^TK\f$ the loop transfer broken at the plant input is
/// \f$L(s) = G(sI-A)^{-1}B\f$, and the CARE implies Kalman's inequality
/// \f$(I+L(j\omega))^*R\,(I+L(j\omega)) \succeq R\f$, i.e.
/// \f$\sigma_{\min}(R^{1/2}(I+L)R^{-1/2}) \ge 1\f$. With diagonal \f$R\f$ each channel then keeps
/// stability for any gain in \f$(1/2, \infty)\f$ and any phase shift below 60° (Safonov and
/// Athans 1977). lqr_margins() evaluates all of this numerically for a given design.
/// Derivation: \ref derivation_lqr. Tests: tests/control/test_lqr_margins.cpp.

#include <Eigen/Dense>

#include <vector>

namespace walters::control {

/// Classical margins of one input channel, the loop broken there with the others closed.
struct ChannelMargins {
  double gain_lower = 0.0;     ///< Smallest gain factor keeping stability (0 if none below 1).
  double gain_upper = 0.0;     ///< Largest gain factor keeping stability (\f$\infty\f$ if none).
  double phase_margin_deg = 0.0; ///< Distance of \f$l_i(j\omega)\f$ from \f$-1\f$ in phase at
                                 ///< unit-gain crossings, degrees (\f$\infty\f$ if none).
  bool stable_at_guarantee = false; ///< Direct eigenvalue check: closed loop Hurwitz for gain
                                    ///< factors \f$0.5(1+10^{-6})\f$ and \f$10^6\f$ and phase
                                    ///< shifts \f$\pm 60°(1-10^{-6})\f$ in this channel.
};

/// Margins of an LQR design. Section 3.3.3 convention (\ref notation): `G` the gain.
struct LqrMargins {
  double min_return_difference = 0.0; ///< \f$\min_\omega \sigma_{\min}(R^{1/2}(I+L)R^{-1/2})\f$.
  double omega_at_min = 0.0;          ///< Frequency of that minimum (rad/s).
  bool r_diagonal = false;            ///< The per-channel guarantee needs diagonal \f$R\f$.
  std::vector<ChannelMargins> channels; ///< One entry per input.
  bool guaranteed_margins_hold = false; ///< Return difference \f$\ge 1-10^{-9}\f$ and, per
                                        ///< channel, gain margin \f$\supseteq [1/2(1+10^{-6}),
                                        ///< \infty)\f$, phase margin \f$\ge 60°(1-10^{-6})\f$
                                        ///< and stable_at_guarantee.
};

/// Return difference and per-channel margins of the loop \f$u = -Gx\f$ on a frequency grid.
/// Crossings of the negative real axis and of the unit circle by
/// \f$l_i(j\omega) = g_i(j\omega I - A + B_{\neq i}G_{\neq i})^{-1}b_i\f$ are located by sign
/// changes on the grid and refined by bisection; a crossing between two grid points that
/// returns (narrow loop) can be missed, hence the direct eigenvalue checks.
///
/// \thesiseq{3.3.3-care}
///
/// \param a \f$A\f$ (\f$n\times n\f$). \param b \f$B\f$ (\f$n\times m\f$).
/// \param g gain \f$G\f$ (\f$m\times n\f$), \f$A - BG\f$ Hurwitz.
/// \param r control weight \f$R\f$ (\f$m\times m\f$, SPD) the design used.
/// \param omega grid, rad/s, positive and increasing (\f$\ge 2\f$ points; \f$\omega = 0\f$ is
///        added internally).
/// \return the margins.
/// \throws dimension_error, non_finite_error, r_not_positive_definite_error;
///         walters::domain_error for a bad grid; convergence_error when \f$A - BG\f$ is not
///         Hurwitz.
[[nodiscard]] LqrMargins lqr_margins(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                                     const Eigen::MatrixXd& g, const Eigen::MatrixXd& r,
                                     const Eigen::VectorXd& omega);

/// lqr_margins() on a default grid: 4000 logarithmically spaced points from \f$10^{-3}\f$ times
/// the smallest to \f$10^{3}\f$ times the largest non-zero eigenvalue modulus of \f$A\f$ and
/// \f$A-BG\f$.
///
/// \thesiseq{3.3.3-care}
///
/// \param a \f$A\f$. \param b \f$B\f$. \param g \f$G\f$. \param r \f$R\f$ (as above).
/// \return the margins.
/// \throws as lqr_margins(a, b, g, r, omega).
[[nodiscard]] LqrMargins lqr_margins(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                                     const Eigen::MatrixXd& g, const Eigen::MatrixXd& r);

} // namespace walters::control
