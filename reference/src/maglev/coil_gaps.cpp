#include "walters/maglev/coil_gaps.hpp"

#include "maglev_checks.hpp"
#include "walters/error.hpp"

#include <cmath>

namespace walters::maglev {

namespace {
constexpr const char* gaps_ref = "Section 3.3.2";
}

double levitation_gap(double z, double y, double phi, double theta, double psi, double lever,
                      double cant, double cg_depth, double track_z, double track_y) {
  check::finite(gaps_ref, "z", z);
  check::finite(gaps_ref, "y", y);
  check::finite(gaps_ref, "phi", phi);
  check::finite(gaps_ref, "theta", theta);
  check::finite(gaps_ref, "psi", psi);
  check::finite(gaps_ref, "lever l_xcn", lever);
  check::finite(gaps_ref, "cant theta_cn", cant);
  check::finite(gaps_ref, "cg_depth s", cg_depth);
  check::finite(gaps_ref, "track_z z_Tn", track_z);
  check::finite(gaps_ref, "track_y y_Tn", track_y);
  return walters::detail::finite_result(
      gaps_ref, "levitation gap h_n",
      (z - lever * theta - track_z) * std::cos(cant) -
          (y + lever * psi - phi * cg_depth - track_y) * std::sin(cant));
}

double propulsion_gap(double z, double theta, double lever, double track_z) {
  check::finite(gaps_ref, "z", z);
  check::finite(gaps_ref, "theta", theta);
  check::finite(gaps_ref, "lever l_xpn", lever);
  check::finite(gaps_ref, "track_z z_pn", track_z);
  return walters::detail::finite_result(gaps_ref, "propulsion gap b_n", z - lever * theta - track_z);
}

double propulsion_lateral_deviation(double y, double psi, double phi, double lever,
                                    double magnetic_height, double cg_depth) {
  check::finite(gaps_ref, "y", y);
  check::finite(gaps_ref, "psi", psi);
  check::finite(gaps_ref, "phi", phi);
  check::finite(gaps_ref, "lever l_xpn", lever);
  check::finite(gaps_ref, "magnetic_height R", magnetic_height);
  check::finite(gaps_ref, "cg_depth s", cg_depth);
  return walters::detail::finite_result(gaps_ref, "lateral deviation yb_n",
                                        y + lever * psi + (magnetic_height - cg_depth) * phi);
}

double gap_force_factor(double gap_increase, double nominal_gap, double exponent) {
  constexpr const char* eq = "Eq. (3.76)";
  check::finite(eq, "gap increase h_n", gap_increase);
  check::positive(eq, "nominal gap h0", nominal_gap);
  check::positive(eq, "force-law exponent", exponent);
  if (!(nominal_gap + gap_increase > 0.0))
    throw domain_error(eq, "coil touches the track: h0 + h_n must be > 0, got h_n = " +
                               format_value(gap_increase) + " with h0 = " + format_value(nominal_gap));
  return walters::detail::finite_result(
      eq, "force factor", std::pow(nominal_gap / (nominal_gap + gap_increase), exponent));
}

} // namespace walters::maglev
