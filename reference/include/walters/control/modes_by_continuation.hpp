#pragma once
/// \file
/// \brief Naming the open-loop modes of a model by continuation from its uncoupled
/// subsystems: an answer that no controller weight and no choice of units can change.
///
/// The states are split into groups (for the towed vehicle of Eq. (3.75): the rigid body
/// \f$(u, w, \theta, q)\f$ and the bending deflection \f$(\delta, \nu)\f$). Let \f$A_0\f$ be
/// \f$A\f$ with every block coupling two groups set to zero, and
/// \f$A(s) = A_0 + s\,(A - A_0)\f$, \f$s \in [0, 1]\f$. At \f$s = 0\f$ each eigenvalue belongs to one
/// group and gets that group's name for it; the names follow the eigenvalues continuously to
/// \f$s = 1\f$ (steps shrunk until every eigenvalue's nearest successor is unambiguous).
/// A state scaling \f$D\f$ that is diagonal within the groups commutes with the split, so the
/// names do not depend on units; they do not depend on any weight because none enters.
///
/// A mode at \f$s = 1\f$ is a complex-conjugate pair or one real eigenvalue: two real
/// eigenvalues are never fused into one mode. A pair whose two eigenvalues came from
/// different names is named by both (`"short_period+bending"`); a real eigenvalue of name
/// \f$X\f$ is `X_divergence` (\f$\lambda > 0\f$) or `X_subsidence` (\f$\lambda \le 0\f$),
/// numbered `_1`, `_2` by increasing \f$|\lambda|\f$ when its name would repeat.
/// Derivation: \ref derivation_towed_vehicle. Tests: tests/control/test_modes_by_continuation.cpp.

#include <Eigen/Dense>

#include <complex>
#include <string>
#include <vector>

namespace walters::control {

/// A group of states that is one subsystem of the uncoupled model \f$A_0\f$.
struct StateGroup {
  std::vector<int> states;              ///< indices into the state vector (0-based)
  std::vector<std::string> mode_names;  ///< names of the group's eigenvalues two at a time,
                                        ///< slowest (smallest \f$|\lambda|\f$) first
};

/// One mode of \f$A\f$.
struct NamedMode {
  std::string name;                          ///< see the file description
  std::vector<std::complex<double>> poles;   ///< the pair (upper half plane first) or the real root
  double omega_rad_s{};                      ///< natural frequency \f$|\lambda|\f$, rad/s
  double damping{};                          ///< \f$-\mathrm{Re}\lambda/|\lambda|\f$ (\f$\pm 1\f$ for a real root)
  bool stable{};                             ///< \f$\mathrm{Re}\lambda < 0\f$
};

/// Names the eigenvalues of \f$A\f$ by continuation from the uncoupled subsystems of
/// `groups` (see the file description). Each group of \f$n_g\f$ states needs
/// \f$\lceil n_g/2\rceil\f$ names.
///
/// \thesiseq{3.75}
///
/// \param a \f$A\f$, \f$n\times n\f$, finite. \param groups a partition of \f$0..n-1\f$ into
///        non-empty groups, with non-empty names.
/// \return the modes, ordered by increasing \f$|\lambda|\f$.
/// \throws walters::domain_error naming "open-loop modes" when \f$A\f$ is not square and
///         finite, the groups are not a partition, or a name is missing or empty.
[[nodiscard]] std::vector<NamedMode> modes_by_continuation(const Eigen::MatrixXd& a,
                                                           const std::vector<StateGroup>& groups);

} // namespace walters::control
