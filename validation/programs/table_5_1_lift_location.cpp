// Table 5.1, column y0/s: the spanwise location of the lift of each Magneplane surface.
//
// Which formula applies (derivations/table_5_1_lift_location.md):
//  - FPHS, FSHS: rectangular half wings on the body sides, reflected about their root (AR = 2s/c =
//    1.75): Eq. (3.9) with the four-station D matrix of Eq. (3.4).
//  - FVS, APVS, ASVS: trapezoidal half wings (on the body, or box-wing sides under the AHS),
//    reflected: Eq. (3.15) with A = B^-1 C alpha, Eq. (3.13), at the reflected AR and lambda = c_t/c_r.
//  - AHS: a full wing spanning between the box sides; its loading is symmetric, so the resultant
//    acts on the centre line, y0 = 0 (computed here as the first moment over the whole span).
// Inputs: validation/cases/planform.toml. Printed values: validation/ledger/table_5_1_lift_location.tsv.

#include "audit.hpp"
#include "planform_case.hpp"
#include "tsv.hpp"

#include "walters/aero/monoplane.hpp"
#include "walters/aero/planform.hpp"
#include "walters/aero/rectangular_lifting_line.hpp"
#include "walters/error.hpp"

#include <boost/math/quadrature/gauss_kronrod.hpp>

#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <string>

namespace aero = walters::aero;

namespace {

std::string fixed(double v, int digits = 4) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

// Thesis's Eq. (3.15) with the sign of the I_5 term reversed (the candidate explanation).
double printed_315_with_positive_i5(double taper, const aero::CollocationSolution& sol) {
  double sum = 0.0;
  for (Eigen::Index k = 0; k < sol.coefficients.size(); ++k) {
    const int n = sol.harmonics[static_cast<std::size_t>(k)];
    const double in = aero::taper_integral(n, taper);
    sum += sol.coefficients[k] / sol.coefficients[0] * (n == 5 ? std::abs(in) : in);
  }
  return 2.0 / std::numbers::pi * (1.0 + taper) * sum;
}

// First moment of the full-span loading of a symmetric lifting-line solution, over the whole
// span (theta from 0 to pi), divided by s times the total: the resultant's distance from the centre.
double full_span_moment(const aero::CollocationSolution& sol) {
  const auto gamma = [&sol](double t) {
    double g = 0.0;
    for (Eigen::Index k = 0; k < sol.coefficients.size(); ++k)
      g += sol.coefficients[k] * std::sin(sol.harmonics[static_cast<std::size_t>(k)] * t);
    return g;
  };
  using gk = boost::math::quadrature::gauss_kronrod<double, 61>;
  const double pi = std::numbers::pi;
  const double moment = gk::integrate([&](double t) { return gamma(t) * std::cos(t) * std::sin(t); }, 0.0, pi, 15, 1e-13);
  const double total = gk::integrate([&](double t) { return gamma(t) * std::sin(t); }, 0.0, pi, 15, 1e-13);
  return moment / total;
}

} // namespace

int main(int argc, char** argv) {
  walters::audit::Session audit("table_5_1_lift_location", argc, argv);
  const walters::cli::PlanformTable geometry(WALTERS_CASES_DIR "/planform.toml");
  const double alpha = 1.0; // the lift location does not depend on alpha (linear theory)
  const int stations = 4;   // Section 3.2.1

  for (std::size_t i = 0; i < geometry.size(); ++i) {
    const std::string wing = geometry.text(i, "wing");
    const std::string type = geometry.text(i, "type");
    const bool half = geometry.text(i, "mounting") == "half";
    const double cr = geometry.number(i, "root_chord_ft"), ct = geometry.number(i, "tip_chord_ft");
    const double span = geometry.number(i, "span_ft");
    const double ar = aero::aspect_ratio(span, aero::trapezoid_area(cr, ct, span),
                                         half ? aero::Mounting::half_wing : aero::Mounting::full_wing);
    const std::string key = "T5.1/" + wing + "/y0s";

    if (!half) {
      // Full wing (AHS): symmetric loading, resultant on the centre line.
      const auto sol = aero::rectangular_wing_coefficients(ar, alpha, stations);
      audit.compare(key, full_span_moment(sol), "walters::aero::rectangular_wing_coefficients",
                    "full wing of span 8.5 ft (AR = 1): first moment of the four-station Eq. (3.3) "
                    "loading over the whole span is zero by symmetry, so the lift acts at the centre line");
      continue;
    }
    if (type == "Rect") {
      const auto sol = aero::rectangular_wing_coefficients(ar, alpha, stations);
      audit.compare(key, aero::spanwise_lift_location(sol), "walters::aero::rectangular_wing_lift_location",
                    "rectangular half wing reflected about its root, AR = 2s/c = " + fixed(ar) +
                        "; Eq. (3.9) with A = D^-1 alpha at the four stations of Eq. (3.4), all four terms (D rank " +
                        std::to_string(sol.rank) + (sol.least_squares ? ", least-squares fall-back)" : ", direct solve)"));
      audit.tried(key, "first term only, 4/(3 pi)", aero::spanwise_lift_location(sol, aero::SeriesTerms::first_only));
      audit.tried(key, "A_5 term with + sign (+A_5/21)", [&] {
        auto s2 = sol;
        s2.coefficients[2] = -s2.coefficients[2];
        return aero::spanwise_lift_location(s2);
      }());
      continue;
    }
    // Trapezoidal half wing.
    const double lam = ct / cr;
    const auto sol = aero::trapezoidal_wing_coefficients(ar, lam, alpha, stations);
    const double as_printed = aero::trapezoidal_wing_lift_location_as_printed(lam, sol);
    audit.compare(key, as_printed, "walters::aero::trapezoidal_wing_lift_location_as_printed",
                  "trapezoidal half wing reflected about its root, AR = " + fixed(ar) +
                      ", lambda = " + fixed(lam) +
                      "; Eq. (3.15) as printed, A = B^-1 C alpha (Eq. 3.13), four terms, I_n by Gauss-Kronrod (B rank " +
                      std::to_string(sol.rank) + (sol.least_squares ? ", least-squares fall-back)" : ", direct solve)"));
    audit.explain(key, "E-WINGS-I5-SIGN", "Eq. (3.15) with the I_5 term taken positive (|I_5|)",
                  printed_315_with_positive_i5(lam, sol));
    audit.tried(key, "first term only", aero::trapezoidal_wing_lift_location_as_printed(lam, sol, aero::SeriesTerms::first_only));
    audit.tried(key, "centre of the lift, Eq. (3.9) form", aero::spanwise_lift_location(sol));
    audit.tried(key, "A_n of the rectangular D matrix at the same AR",
                aero::trapezoidal_wing_lift_location_as_printed(lam, aero::rectangular_wing_coefficients(ar, alpha, stations)));
    audit.tried(key, "full-wing reading of the span (AR halved)",
                aero::trapezoidal_wing_lift_location_as_printed(lam, aero::trapezoidal_wing_coefficients(ar / 2, lam, alpha, stations)));
    audit.tried(key, "printed, rounded AR", aero::trapezoidal_wing_lift_location_as_printed(
                    lam, aero::trapezoidal_wing_coefficients(std::round(ar * 100) / 100, lam, alpha, stations)));
    audit.tried(key, "16 stations instead of 4",
                aero::trapezoidal_wing_lift_location_as_printed(lam, aero::trapezoidal_wing_coefficients(ar, lam, alpha, 16)));

    const double printed = walters::audit::printed_value(*audit.row(key).printed);
    const double centroid = aero::spanwise_lift_location(sol);
    audit.claim(key + "/centroid", std::abs(printed - centroid) <= 0.0005, centroid,
                "walters::aero::spanwise_lift_location",
                "centre of the lift of the same four-station solution, (4/(pi A_1)) sum A_n J_n = " +
                    fixed(centroid) + " against the printed " +
                    *audit.row(key).printed + " (difference " +
                    fixed(printed - centroid) +
                    "); Eq. (3.15) weights the sectional coefficient C_l instead of the section lift c C_l");
  }
  return audit.finish();
}
