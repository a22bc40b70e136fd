#pragma once
// Internal field-by-field checks of the Magneplane inputs (not installed).

#include "../input_checks.hpp"
#include "walters/maglev/rigid_body_equations.hpp"

#include <string>

namespace walters::maglev::detail {

using walters::detail::finite_fields;

inline void check_state(const char* eq, const MaglevState& x, const char* name = "state x") {
  finite_fields(eq, name,
                {{"x", x.x}, {"y", x.y}, {"z", x.z}, {"phi", x.phi}, {"theta", x.theta},
                 {"psi", x.psi}, {"u", x.u}, {"v", x.v}, {"w", x.w}, {"p", x.p}, {"q", x.q},
                 {"r", x.r}, {"delta", x.delta}, {"nu", x.nu}});
}

inline void check_controls(const char* eq, const MaglevControls& c, const char* name = "controls c") {
  finite_fields(eq, name,
                {{"alpha_z", c.alpha_z}, {"alpha_p", c.alpha_p}, {"alpha_y", c.alpha_y},
                 {"alpha_ya", c.alpha_ya}, {"alpha_ro", c.alpha_ro}, {"alpha_B", c.alpha_B}});
}

inline void check_disturbance(const char* eq, const MaglevDisturbance& d,
                              const char* name = "disturbance d") {
  finite_fields(eq, name,
                {{"track_z", d.track_z}, {"track_y", d.track_y}, {"u_gust", d.u_gust},
                 {"w_gust", d.w_gust}, {"v_gust", d.v_gust}});
}

inline void check_gaps(const char* eq, const CoilGapSet& g, const char* name = "gaps") {
  for (std::size_t n = 0; n < g.h.size(); ++n)
    if (!std::isfinite(g.h[n])) check::finite(eq, std::string(name) + ".h[" + std::to_string(n) + "]", g.h[n]);
  for (std::size_t n = 0; n < g.b.size(); ++n)
    if (!std::isfinite(g.b[n])) check::finite(eq, std::string(name) + ".b[" + std::to_string(n) + "]", g.b[n]);
  for (std::size_t n = 0; n < g.yb.size(); ++n)
    if (!std::isfinite(g.yb[n])) check::finite(eq, std::string(name) + ".yb[" + std::to_string(n) + "]", g.yb[n]);
}

inline const MaglevState& check_rates(const char* eq, const MaglevState& r) {
  for (const double v : {r.x, r.y, r.z, r.phi, r.theta, r.psi, r.u, r.v, r.w, r.p, r.q, r.r,
                         r.delta, r.nu})
    walters::detail::finite_result(eq, "state derivative", v);
  return r;
}

inline const MaglevLoads& check_loads_result(const char* eq, const MaglevLoads& l) {
  for (const double v : {l.D_A, l.D_M, l.T, l.Z_A, l.Z_M, l.M_A, l.M_M, l.Y_A, l.Y_M, l.N_A,
                         l.N_M, l.L_A, l.L_M})
    walters::detail::finite_result(eq, "load", v);
  return l;
}

} // namespace walters::maglev::detail
