#pragma once
/// \file
/// \brief Failure conditions of the observer-based and robust designs (Kalman filter, LQG,
///        LQG/LTR, \f$H_\infty\f$), in the style of errors.hpp: each derives from
///        control_error, the message reads `<item>: <condition>: <detail>`.

#include "walters/control/errors.hpp"

namespace walters::control {

/// A noise intensity is not admissible: \f$V\f$ not symmetric positive definite, or \f$W\f$
/// not symmetric positive semidefinite.
class covariance_error : public control_error {
public:
  using control_error::control_error;
};

/// \f$D_{12}\f$ lacks full column rank or \f$D_{21}\f$ full row rank (\f$H_\infty\f$ synthesis).
class rank_deficient_error : public control_error {
public:
  using control_error::control_error;
};

/// The requested \f$\gamma\f$ (or any \f$\gamma\f$ below the search ceiling) is not attainable:
/// a DGKF condition fails.
class gamma_not_attainable_error : public control_error {
public:
  using control_error::control_error;
};

/// A system that must be stable is not (hinf_norm(), h2_norm(), loop_margins()).
class unstable_system_error : public control_error {
public:
  using control_error::control_error;
};

} // namespace walters::control
