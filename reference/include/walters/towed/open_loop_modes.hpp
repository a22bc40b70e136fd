#pragma once
/// \file
/// \brief The open-loop modes of the towed vehicle (3.75), named by continuation from the
/// rigid body \f$(u, w, \theta, q)\f$ and the bending deflection \f$(\delta, \nu)\f$
/// (walters::control::modes_by_continuation()).
///
/// The rigid subsystem's four eigenvalues are named two at a time by increasing
/// \f$|\lambda|\f$: `slow_rigid` (the speed and vertical-position motion on the tow line)
/// and `short_period`; the bending subsystem's two are `bending`. Derivation:
/// \ref derivation_towed_vehicle. Tests: tests/towed/test_open_loop_modes.cpp.

#include "walters/control/modes_by_continuation.hpp"

#include <Eigen/Dense>

#include <vector>

namespace walters::towed {

/// The open-loop modes of the towed model.
///
/// \thesiseq{3.75}
///
/// \param A system matrix of Eq. (3.75), 6×6, finite (state order u, w, θ, q, δ, ν).
/// \return the modes, by increasing \f$|\lambda|\f$.
/// \throws walters::domain_error naming "open-loop modes" unless A is 6×6 and finite.
[[nodiscard]] std::vector<control::NamedMode> open_loop_modes(const Eigen::MatrixXd& A);

} // namespace walters::towed
