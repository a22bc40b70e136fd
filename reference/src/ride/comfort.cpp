#include "walters/ride/comfort.hpp"

#include "../input_checks.hpp"

#include <cmath>

namespace walters::ride {

std::string iso2631_comfort_band(double weighted_rms_m_s2) {
  const double a = check::non_negative("ISO 2631-1 Annex C", "weighted rms a_w (m/s^2)", weighted_rms_m_s2);
  struct Band {
    double lo, hi;
    const char* name;
  };
  static constexpr Band bands[] = {{0.0, 0.315, "not uncomfortable"},    {0.315, 0.63, "a little uncomfortable"},
                                   {0.5, 1.0, "fairly uncomfortable"},   {0.8, 1.6, "uncomfortable"},
                                   {1.25, 2.5, "very uncomfortable"},    {2.0, HUGE_VAL, "extremely uncomfortable"}};
  std::string out;
  for (const Band& b : bands)
    if (a >= b.lo && (a < b.hi || (b.hi == HUGE_VAL))) out += (out.empty() ? "" : " / ") + std::string(b.name);
  return out;
}

double iso2631_total_value(double awx, double awy, double awz) {
  constexpr const char* ref = "ISO 2631-1 Clause 8.2";
  check::non_negative(ref, "a_wx", awx);
  check::non_negative(ref, "a_wy", awy);
  check::non_negative(ref, "a_wz", awz);
  return detail::finite_result(ref, "a_v", std::hypot(awx, awy, awz));
}

} // namespace walters::ride
