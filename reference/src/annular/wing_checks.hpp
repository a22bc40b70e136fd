#pragma once
// Internal precondition of every function taking a TwistedWing (not installed): the wing must
// come from solve_twisted_wing(), i.e. positive finite speed, radius, chord and m0 and
// N >= 1 finite coefficients in each series.

#include "../input_checks.hpp"
#include "walters/annular/twisted_lifting_line.hpp"

#include <string>

namespace walters::annular::detail {

inline const TwistedWing& check_wing(const char* eq, const TwistedWing& wing) {
  check::positive(eq, "wing.speed", wing.speed);
  check::positive(eq, "wing.radius", wing.radius);
  check::positive(eq, "wing.chord", wing.chord);
  check::positive(eq, "wing.m0", wing.m0);
  if (wing.a.empty())
    throw domain_error(eq, "wing.a must have >= 1 coefficient (a wing solved by "
                           "solve_twisted_wing()), got 0");
  if (wing.b.size() != wing.a.size())
    throw domain_error(eq, "wing.b must have as many coefficients as wing.a (" +
                               std::to_string(wing.a.size()) + "), got " +
                               std::to_string(wing.b.size()));
  for (std::size_t n = 0; n < wing.a.size(); ++n) {
    if (!std::isfinite(wing.a[n])) check::finite(eq, "wing.a[" + std::to_string(n) + "]", wing.a[n]);
    if (!std::isfinite(wing.b[n])) check::finite(eq, "wing.b[" + std::to_string(n) + "]", wing.b[n]);
  }
  return wing;
}

} // namespace walters::annular::detail
