#pragma once
/// \file
/// \brief Exact stability interval of a system matrix that depends affinely on one real
///        parameter, \f$A(p) = A_0 + pA_1\f$ (a closed loop whose plant carries an uncertain
///        stiffness or frequency).
///
/// An eigenvalue of \f$A(p)\f$ can leave the open left half-plane only through the imaginary
/// axis: through \f$s = 0\f$, where \f$\det A(p) = 0\f$, or through a pair \f$\pm j\omega\f$,
/// \f$\omega > 0\f$, where two eigenvalues add up to zero and the bialternate sum
/// \f$2A(p)\odot I\f$ (eigenvalues \f$\lambda_i + \lambda_j\f$, \f$i < j\f$) is singular. Both
/// conditions are real generalized eigenvalue problems in \f$p\f$, linear because \f$A\f$ is:
/// \f$(A_0 + pA_1)v = 0\f$ and \f$(2A_0\odot I + p\,2A_1\odot I)v = 0\f$. Their real
/// eigenvalues are the only parameters at which stability can change; stability is constant
/// between consecutive ones. The interval around the design point ends at the first of them, on
/// either side, at which an eigenvalue of \f$A(p)\f$ is on the axis and beyond which
/// \f$A(p)\f$ is not Hurwitz.
///
/// Beyond the thesis (its Section 6.2 asks for designs robust to modelling errors).
/// Derivation: \ref derivation_robust_control. Tests: tests/control/test_parametric_stability.cpp.
///
/// \see A. T. Fuller, Conditions for a matrix to have only characteristic roots with negative
///      real parts, J. Math. Anal. Appl. 23 (1968) 71–98; W. Govaerts, *Numerical Methods for
///      Bifurcations of Dynamical Equilibria*, SIAM (2000), Sec. 4.4 (the bialternate product).

#include <Eigen/Dense>

#include <limits>
#include <vector>

namespace walters::control {

/// A real parameter at which an eigenvalue of \f$A(p)\f$ lies on the imaginary axis.
struct AxisCrossing {
  double parameter = 0.0; ///< \f$p\f$
  double frequency = 0.0; ///< \f$\omega \ge 0\f$ (rad/s for a time in s) of the eigenvalue
                          ///< \f$\pm j\omega\f$ on the axis there (0: through \f$s = 0\f$)
};

/// Result of affine_stability_interval(): the open interval \f$(\text{lower}, \text{upper})\f$
/// of \f$p\f$ that contains the design point and on which \f$A(p)\f$ is Hurwitz.
struct StabilityInterval {
  double lower = -std::numeric_limits<double>::infinity(); ///< \f$-\infty\f$ when unbounded below
  double upper = std::numeric_limits<double>::infinity();  ///< \f$+\infty\f$ when unbounded above
  /// \f$\omega\f$ of the eigenvalue on the axis at `lower` (NaN when unbounded).
  double lower_frequency = std::numeric_limits<double>::quiet_NaN();
  /// \f$\omega\f$ of the eigenvalue on the axis at `upper` (NaN when unbounded).
  double upper_frequency = std::numeric_limits<double>::quiet_NaN();
  /// The range of \f$p\f$ analysed, \f$p_0 \pm 10^8\|A(p_0)\|_F/\|A_1\|_F\f$ (in the balancing
  /// coordinates): farther out \f$A(p_0)\f$ holds fewer than 8 significant digits of \f$A(p)\f$. An
  /// infinite end means no crossing inside this range.
  double resolved_lower = -std::numeric_limits<double>::infinity();
  double resolved_upper = std::numeric_limits<double>::infinity(); ///< see `resolved_lower`
  /// Every real \f$p\f$ (ascending), inside and outside the interval, at which eigenvalues of
  /// \f$A(p)\f$ cross the axis (the number in the right half-plane changes).
  std::vector<AxisCrossing> crossings;
};

/// The bialternate sum \f$2A\odot I\f$ of an \f$n\times n\f$ matrix: the action
/// \f$u\wedge v \mapsto Au\wedge v + u\wedge Av\f$ on the exterior square, of order
/// \f$n(n-1)/2\f$ in the basis \f$e_p\wedge e_q\f$, \f$p > q\f$ (row and column
/// \f$p(p-1)/2 + q\f$, 0-based). Its eigenvalues are \f$\lambda_i + \lambda_j\f$, \f$i < j\f$.
/// Entry \f$[(p,q),(r,s)] = \delta_{sq}a_{pr} - \delta_{sp}a_{qr} + \delta_{rp}a_{qs} -
/// \delta_{rq}a_{ps}\f$.
///
/// \param a \f$A\f$ (square, \f$n \ge 1\f$, finite; \f$n = 1\f$ gives a 0x0 matrix).
/// \return \f$2A\odot I\f$.
/// \throws dimension_error, non_finite_error.
/// \see W. Govaerts, *Numerical Methods for Bifurcations of Dynamical Equilibria*, SIAM (2000),
///      Sec. 4.4.
[[nodiscard]] Eigen::MatrixXd bialternate_sum(const Eigen::MatrixXd& a);

/// The connected interval of \f$p\f$ around `p0` on which \f$A_0 + pA_1\f$ is Hurwitz, from
/// the real roots of \f$\det(A_0 + pA_1) = 0\f$ and \f$\det(2A_0\odot I + p\,2A_1\odot I) = 0\f$
/// (`dggev`, see the file description), computed in the coordinates that balance \f$A(p_0)\f$.
/// Between consecutive roots the number of eigenvalues with \f$\operatorname{Re}\lambda > 0\f$
/// is constant; it is counted once per segment, and a root across which it changes is an axis
/// crossing. The interval ends at the nearest roots on either side beyond which the count is not
/// zero (a tangency with the axis that leaves both sides stable is not an end); roots beyond the
/// resolved range (StabilityInterval::resolved_lower) are not used. The roots are as
/// accurate as the pencils' eigenvalues (about \f$\varepsilon\f$ times their condition numbers).
///
/// \param a0 \f$A_0\f$ (square, finite). \param a1 \f$A_1\f$ (the shape of \f$A_0\f$, finite;
///        zero gives \f$(-\infty, \infty)\f$).
/// \param p0 the design point (finite, \f$A(p_0)\f$ Hurwitz).
/// \return the interval, the frequencies at its ends and every axis crossing.
/// \throws dimension_error, non_finite_error; walters::domain_error (p0 not finite);
///         unstable_system_error (\f$A(p_0)\f$ not Hurwitz); convergence_error (the count is not
///         zero between \f$p_0\f$ and its nearest roots: a root the pencils missed);
///         linalg::lapack_error.
[[nodiscard]] StabilityInterval affine_stability_interval(const Eigen::MatrixXd& a0,
                                                          const Eigen::MatrixXd& a1, double p0);

} // namespace walters::control
