#include "walters/maglev/surface_comparison.hpp"

#include "../input_checks.hpp"
#include "walters/error.hpp"
#include "walters/maglev/control_mixing.hpp"

namespace walters::maglev {
namespace {
constexpr const char* where = "Section 5.1.1";

double dynamic_pressure(double density, double speed) {
  check::positive(where, "density rho", density);
  check::non_negative(where, "speed u0", speed);
  return walters::detail::finite_result(where, "result of dynamic_pressure", 0.5 * density * speed * speed);
}
} // namespace

ForceMoment lumped_surface_contribution(const LumpedAeroModel& m, int surface, double alpha_rad) {
  if (surface < 1 || surface > 6)
    throw domain_error(where, "surface number must be 1..6 (Table 5.1), got " + std::to_string(surface));
  const double q = dynamic_pressure(m.density, m.speed);
  check::positive(where, "area S_w", m.area);
  check::non_negative(where, "lever l_w", m.lever);
  check::non_negative(where, "roll lever l_wr", m.roll_lever);
  check::positive(where, "lift-curve slope C_La", m.lift_slope);
  check::finite(where, "angle alpha", alpha_rad);

  const auto n = control_from_surface_matrix();
  const int col = surface - 1;
  const bool horizontal = surface == 2 || surface == 3 || surface == 6;
  const double force_share = horizontal ? n(alpha_z, col) : n(alpha_y, col);
  const double moment_share = horizontal ? n(alpha_p, col) : n(alpha_ya, col);
  const double k = q * m.area * m.lift_slope * alpha_rad;
  return {walters::detail::finite_result(where, "force", k * force_share),
          walters::detail::finite_result(where, "moment", k * (m.lever * moment_share + m.roll_lever * n(alpha_ro, col)))};
}

ForceMoment surface_contribution(double density, double speed, double area, double lift_slope,
                                 double pitch_lever, double roll_lever, int roll_sign,
                                 double alpha_rad) {
  const double q = dynamic_pressure(density, speed);
  check::positive(where, "area S", area);
  check::positive(where, "lift-curve slope C_La", lift_slope);
  check::non_negative(where, "pitch lever l1", pitch_lever);
  check::non_negative(where, "roll lever l2", roll_lever);
  check::finite(where, "angle alpha", alpha_rad);
  if (roll_sign < -1 || roll_sign > 1)
    throw domain_error(where, "roll_sign must be -1, 0 or 1, got " + std::to_string(roll_sign));
  const double force = q * area * lift_slope * alpha_rad;
  const double moment =
      roll_sign == 0 ? force * pitch_lever : 0.5 * force * (pitch_lever + roll_sign * roll_lever);
  return {walters::detail::finite_result(where, "force", force), walters::detail::finite_result(where, "moment", moment)};
}

} // namespace walters::maglev
