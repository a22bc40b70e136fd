#pragma once
/// \file
/// \brief Controllability, stabilisability, observability and detectability by the
///        Popov–Belevitch–Hautus (PBH) rank test — the existence conditions of the LQR design
///        stated in Section 3.3.3.
///
/// A mode \f$\lambda\f$ of \f$A\f$ is *uncontrollable* when
/// \f$\sigma_{\min}([A-\lambda I,\;B]) \le \tau_r\,\|[A\;B]\|_F\f$ and *unobservable* when
/// \f$\sigma_{\min}([A-\lambda I;\;C]) \le \tau_r\,\|[A;C]\|_F\f$. It counts as *not
/// asymptotically stable* when \f$\operatorname{Re}\lambda \ge -\tau_s\,\|A\|_F\f$.
/// Defaults \f$\tau_r = \tau_s = 10^{-8}\f$ (about \f$\sqrt{\varepsilon}\f$: a defective
/// eigenvalue is computed only to that relative accuracy). Tests:
/// tests/control/test_stabilisability.cpp.

#include <Eigen/Dense>

#include <complex>
#include <vector>

namespace walters::control {

/// Tolerances of the PBH test (see the file description).
struct PbhTolerance {
  double rank = 1e-8;      ///< \f$\tau_r\f$, relative rank threshold.
  double stability = 1e-8; ///< \f$\tau_s\f$, relative margin below which a mode is not stable.
};

/// One mode that failed a PBH test.
struct PbhMode {
  std::complex<double> eigenvalue; ///< \f$\lambda\f$ of \f$A\f$.
  double sigma_min;                ///< \f$\sigma_{\min}\f$ of the PBH matrix at \f$\lambda\f$.
};

/// Outcome of a PBH test.
struct PbhResult {
  bool passed = true;           ///< No tested mode failed.
  double threshold = 0.0;       ///< Absolute rank threshold \f$\tau_r\|\cdot\|_F\f$ used.
  std::vector<PbhMode> failing; ///< The modes that failed (empty when passed).
};

/// PBH test of \f$(A, B)\f$: every mode (all modes, or only the not asymptotically stable
/// ones when `only_unstable`) must satisfy \f$\operatorname{rank}[A-\lambda I,\;B] = n\f$.
/// The test runs on the balanced pair \f$(D^{-1}AD,\;D^{-1}B)\f$, \f$D\f$ diagonal with
/// powers of two, so its verdict does not depend on the units of the states; `threshold` and
/// each mode's `sigma_min` are those of the balanced pair.
///
/// \thesiseq{3.3.3-care}
///
/// \param a \f$A\f$, \f$n\times n\f$, finite.
/// \param b \f$B\f$, \f$n\times m\f$, finite.
/// \param only_unstable test only modes with \f$\operatorname{Re}\lambda \ge -\tau_s\|A\|_F\f$
///        (stabilisability) instead of all modes (controllability).
/// \param tol tolerances.
/// \return the modes that failed and the threshold used.
/// \throws dimension_error on mismatched shapes, non_finite_error on NaN/Inf entries,
///         walters::domain_error when `tol.rank` or `tol.stability` is not finite and >= 0.
[[nodiscard]] PbhResult pbh_controllability(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                                            bool only_unstable, const PbhTolerance& tol = {});

/// PBH test of \f$(A, C)\f$, the dual of pbh_controllability():
/// \f$\operatorname{rank}[A-\lambda I;\;C] = n\f$ for every (or every not stable) mode.
///
/// \thesiseq{3.3.3-care}
///
/// \param a \f$A\f$, \f$n\times n\f$, finite.
/// \param c \f$C\f$, \f$p\times n\f$, finite (for detectability of \f$(A, Q)\f$ pass \f$Q\f$).
/// \param only_unstable test only the not asymptotically stable modes (detectability).
/// \param tol tolerances.
/// \return the modes that failed and the threshold used.
/// \throws dimension_error, non_finite_error.
[[nodiscard]] PbhResult pbh_observability(const Eigen::MatrixXd& a, const Eigen::MatrixXd& c,
                                          bool only_unstable, const PbhTolerance& tol = {});

/// Whether \f$(A, B)\f$ is controllable (PBH test on every mode).
///
/// \thesiseq{3.3.3-care}
///
/// \param a \f$A\f$, \f$n\times n\f$. \param b \f$B\f$, \f$n\times m\f$. \param tol tolerances.
/// \return true when no mode is uncontrollable.
/// \throws dimension_error, non_finite_error.
[[nodiscard]] bool is_controllable(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                                   const PbhTolerance& tol = {});

/// Whether \f$(A, B)\f$ is stabilisable: every uncontrollable mode is asymptotically stable.
///
/// \thesiseq{3.3.3-care}
///
/// \param a \f$A\f$, \f$n\times n\f$. \param b \f$B\f$, \f$n\times m\f$. \param tol tolerances.
/// \return true when every not-stable mode passes the PBH test.
/// \throws dimension_error, non_finite_error.
[[nodiscard]] bool is_stabilisable(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                                   const PbhTolerance& tol = {});

/// Whether \f$(A, C)\f$ is observable (PBH test on every mode).
///
/// \thesiseq{3.3.3-care}
///
/// \param a \f$A\f$, \f$n\times n\f$. \param c \f$C\f$, \f$p\times n\f$. \param tol tolerances.
/// \return true when no mode is unobservable.
/// \throws dimension_error, non_finite_error.
[[nodiscard]] bool is_observable(const Eigen::MatrixXd& a, const Eigen::MatrixXd& c,
                                 const PbhTolerance& tol = {});

/// Whether \f$(A, C)\f$ is detectable: every unobservable mode is asymptotically stable.
///
/// \thesiseq{3.3.3-care}
///
/// \param a \f$A\f$, \f$n\times n\f$. \param c \f$C\f$, \f$p\times n\f$. \param tol tolerances.
/// \return true when every not-stable mode passes the PBH test.
/// \throws dimension_error, non_finite_error.
[[nodiscard]] bool is_detectable(const Eigen::MatrixXd& a, const Eigen::MatrixXd& c,
                                 const PbhTolerance& tol = {});

} // namespace walters::control
