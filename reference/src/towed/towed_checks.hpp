#pragma once
// Internal field-by-field checks of the towed-vehicle inputs (not installed).

#include "../input_checks.hpp"
#include "walters/towed/derivatives.hpp"

namespace walters::towed::detail {

using walters::detail::finite_fields;

inline void check_state(const char* eq, const State& x, const char* name = "state x") {
  finite_fields(eq, name,
                {{"u", x(0)}, {"w", x(1)}, {"theta", x(2)}, {"q", x(3)}, {"delta", x(4)}, {"nu", x(5)}});
}

inline void check_loads(const char* eq, const Loads& l, const char* name = "loads") {
  finite_fields(eq, name, {{"X", l.X}, {"Z", l.Z}, {"M", l.M}, {"M_A", l.M_A}});
}

inline void check_derivatives(const char* eq, const StabilityDerivatives& d,
                              const char* name = "derivatives d") {
  finite_fields(eq, name,
                {{"X_u", d.X_u}, {"X_w", d.X_w}, {"Z_u", d.Z_u}, {"Z_w", d.Z_w},
                 {"Z_delta", d.Z_delta}, {"M_w", d.M_w}, {"M_q", d.M_q}, {"M_delta", d.M_delta},
                 {"M_nu", d.M_nu}, {"M_eta", d.M_eta}, {"M_xi", d.M_xi}, {"M_Aw", d.M_Aw},
                 {"M_Aq", d.M_Aq}, {"M_Adelta", d.M_Adelta}, {"M_Anu", d.M_Anu},
                 {"M_Axi", d.M_Axi}});
}

template <class Derived> const Derived& check_rates(const char* eq, const Derived& r) {
  walters::detail::finite_result_entries(eq, "state derivative", r);
  return r;
}

} // namespace walters::towed::detail
