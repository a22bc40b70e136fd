// Section 3.2.1, numbers printed in the text: the first-term lift location of the rectangular
// wing, the lambda = .77 example of the trapezoidal wing, and both flap examples. Also writes the
// station-convergence figure of the lifting-line analyses (derivations/lifting_line_stations.md).
//
// Inputs: validation/data/section_3_2_1_examples.tsv and validation/cases/planform.toml.

#include "audit.hpp"
#include "planform_case.hpp"
#include "tsv.hpp"

#include "walters/aero/flap.hpp"
#include "walters/aero/monoplane.hpp"
#include "walters/aero/planform.hpp"
#include "walters/aero/rectangular_lifting_line.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <string>

namespace aero = walters::aero;

namespace {

std::string fixed(double v, int digits = 4) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

double input(const walters::data::Table& t, const std::string& name) {
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t.text(i, "name") == name) return t.number(i, "value");
  throw std::runtime_error("missing input " + name);
}

// Trapezoidal rule with m intervals for I_1 (one of the candidate thesis quadratures).
double i1_trapezoid_rule(double lam, int m) {
  const auto f = [lam](double p) { return std::sin(p) * std::sin(p) * std::cos(p) / (1 + (lam - 1) * std::cos(p)); };
  const double h = std::numbers::pi / 2 / m;
  double s = 0.5 * (f(0) + f(std::numbers::pi / 2));
  for (int i = 1; i < m; ++i) s += f(i * h);
  return s * h;
}

} // namespace

int main(int argc, char** argv) {
  walters::audit::Session audit("section_3_2_1", argc, argv);
  const walters::data::Table ex(WALTERS_VALIDATION_DATA_DIR "/section_3_2_1_examples.tsv");
  const walters::cli::PlanformTable geometry(WALTERS_CASES_DIR "/planform.toml");
  const double pi = std::numbers::pi;

  // --- Low aspect ratio of every surface.
  {
    double largest = 0.0;
    for (std::size_t i = 0; i < geometry.size(); ++i) {
      const double cr = geometry.number(i, "root_chord_ft"), ct = geometry.number(i, "tip_chord_ft");
      const double span = geometry.number(i, "span_ft");
      largest = std::max(largest, aero::aspect_ratio(span, aero::trapezoid_area(cr, ct, span),
                                                     geometry.text(i, "mounting") == "half" ? aero::Mounting::half_wing
                                                                                            : aero::Mounting::full_wing));
    }
    audit.claim("S3.2.1/AR-below-3", largest < 3.0, largest, "walters::aero::aspect_ratio",
                "largest aspect ratio of the six Table 5.1 surfaces (APVS/ASVS, reflected) is " + fixed(largest, 3) + " < 3");
  }

  // --- Rectangular wing, first term only: 4/(3 pi).
  {
    const auto sol = aero::rectangular_wing_coefficients(1.75, 1.0);
    audit.compare("S3.2.1/rect/y0s-first-term", aero::spanwise_lift_location(sol, aero::SeriesTerms::first_only),
                  "walters::aero::spanwise_lift_location",
                  "Eq. (3.9) with A_1 only: (4/(pi A_1)) A_1/3 = 4/(3 pi), independent of AR (elliptic loading)");
    const double y = aero::spanwise_lift_location(sol, aero::SeriesTerms::first_only);
    audit.claim("S3.2.1/rect/y0-inboard", y < 0.5, y, "walters::aero::spanwise_lift_location",
                "first-term lift location 4/(3 pi) = " + fixed(y) + " s lies nearer the centre than the tip (< 0.5 s); "
                "all four terms (AR 1.75): " + fixed(aero::spanwise_lift_location(sol)) + " s");
  }

  // --- Trapezoidal wing, lambda = .77.
  {
    const double lam = input(ex, "taper_example_lambda");
    const double i1 = aero::taper_integral(1, lam);
    const std::string k = "S3.2.1/lambda0.77/I1";
    audit.compare(k, i1, "walters::aero::taper_integral", "Gauss-Kronrod quadrature of I_1 at lambda = .77 (relative tolerance 1e-12)");
    audit.tried(k, "I_1 at the APVS taper 8.5/11 = .7727", aero::taper_integral(1, 8.5 / 11.0));
    audit.tried(k, "I_1 at the FVS taper 8.5/10.2 = .8333", aero::taper_integral(1, 8.5 / 10.2));
    for (int m : {4, 8, 12, 13, 14, 16})
      audit.tried(k, "trapezoidal rule, " + std::to_string(m) + " intervals", i1_trapezoid_rule(lam, m));
    audit.tried(k, "denominator 1 - (lambda - 1) cos phi", [&] {
      const auto f = [lam](double p) { return std::sin(p) * std::sin(p) * std::cos(p) / (1 - (lam - 1) * std::cos(p)); };
      double s = 0.0;
      const int m = 2000;
      for (int i = 0; i <= m; ++i) s += (i == 0 || i == m ? 1 : (i % 2 ? 4 : 2)) * f(i * pi / 2 / m);
      return s * pi / 2 / m / 3;
    }());

    audit.search(k, {{"lambda", lam, 2}}, [](const std::vector<double>& x) { return aero::taper_integral(1, x[0]); });

    const std::string ky = "S3.2.1/lambda0.77/y0s";
    audit.compare(ky, 2.0 / pi * (1.0 + lam) * i1, "walters::aero::trapezoidal_wing_lift_location_as_printed",
                  "Eq. (3.15) first term only: (2/pi)(1 + lambda) I_1 at lambda = .77");
    audit.explain(ky, "E-WINGS-I1-077", "(2/pi)(1 + lambda) times the printed I_1 = .3859",
                  2.0 / pi * (1.0 + lam) * walters::audit::printed_value(*audit.row(k).printed));
  }

  // --- Flap, rectangular wing.
  {
    const double c = input(ex, "rect_chord"), cf = input(ex, "rect_flap_chord");
    const double lf = cf / c;
    audit.claim("S3.2.1/flap/rect/lambda_f", std::abs(lf - 1.0 / 3.0) < 1e-12, lf, "walters::aero::flap_effectiveness",
                "c_f/c = 2/6 = 1/3 as printed");
    audit.compare("S3.2.1/flap/rect/tau", aero::strip_flap_effectiveness(cf, c, 1.0), "walters::aero::strip_flap_effectiveness",
                  "Eq. (3.36) for a rectangle equals Eq. (3.35) at lambda_f = 1/3");
  }

  // --- Flap, trapezoidal wing.
  {
    const double ct = input(ex, "trap_tip_chord"), cr = input(ex, "trap_root_chord"), cf = input(ex, "trap_flap_chord");
    const double lam = ct / cr;
    const double k1 = cf / cr;
    const double k2_thesis = aero::flap_taper_parameter(lam, aero::ChordLaw::as_printed); // lambda - 1
    const double k2_correct = aero::flap_taper_parameter(lam, aero::ChordLaw::corrected); // 1 - lambda

    const double tip_printed_law = cr * (1.0 - (lam - 1.0) * 1.0);
    audit.claim("S3.2.1/flap/chord-law", std::abs(tip_printed_law - ct) < 1e-9, tip_printed_law,
                "walters::aero::flap_taper_parameter",
                "c_r[1 - (lambda - 1)] = " + fixed(tip_printed_law, 3) + " ft at the tip instead of c_t = 8.5 ft; "
                "c_r[1 + (lambda - 1) eta] is the trapezoid (E-WINGS-FLAP-CHORD)");

    // The closed forms are expressions of the integrals in k1, k2: compare them at the thesis's
    // own k2 = lambda - 1 (so that the check is independent of the chord-law erratum).
    const auto quad_own = aero::flap_integrals(k1, k2_thesis);
    const auto printed_forms = aero::flap_integrals_as_printed(k1, k2_thesis);
    audit.claim("S3.2.1/flap/closed-form-I1", std::abs(printed_forms.i1 - quad_own.i1) < 1e-6, printed_forms.i1,
                "walters::aero::flap_integrals_as_printed",
                "printed form gives " + fixed(printed_forms.i1) + ", quadrature " + fixed(quad_own.i1) +
                    " (k1 = " + fixed(k1) + ", k2 = lambda - 1 = " + fixed(k2_thesis) + "); corrected closed form " +
                    fixed(aero::flap_integrals_closed_form(k1, k2_thesis).i1, 6));
    audit.claim("S3.2.1/flap/closed-form-I2", std::abs(printed_forms.i2 - quad_own.i2) < 1e-6, printed_forms.i2,
                "walters::aero::flap_integrals_as_printed",
                "printed form gives " + fixed(printed_forms.i2) + ", quadrature " + fixed(quad_own.i2) +
                    " (same k1, k2); corrected closed form " + fixed(aero::flap_integrals_closed_form(k1, k2_thesis).i2, 6));

    audit.claim("S3.2.1/flap/trap/k1", std::abs(k1 - 1.0 / 3.0) < 0.0005, k1, "walters::aero::flap_integrals",
                "k1 = c_f/c_r = 2/10.2 = " + fixed(k1) + ", not the printed 1/3; 1/3 is c_f/c of the rectangular "
                "example (2/6), see E-WINGS-FLAP-EXAMPLE");

    const std::string kk2 = "S3.2.1/flap/trap/k2";
    audit.compare(kk2, k2_thesis, "walters::aero::flap_taper_parameter", "k2 = lambda - 1 = 8.5/10.2 - 1, the thesis's definition");
    audit.explain(kk2, "E-WINGS-FLAP-EXAMPLE", "decimal point shifted: 10 (lambda - 1)", 10.0 * k2_thesis);
    // Other forms equal to -5/3 at lambda = 5/6: the explanation is not unique.
    audit.tried(kk2, "-2 lambda (equal to 10 (lambda - 1) because lambda = 5/6)", -2.0 * lam);
    audit.tried(kk2, "printed k1 - 2 = 1/3 - 2", 1.0 / 3.0 - 2.0);
    audit.tried(kk2, "1 - 1/lambda", 1.0 - 1.0 / lam);
    audit.tried(kk2, "(c_t - c_r)/c_f", (ct - cr) / cf);

    const auto quad = aero::flap_integrals(k1, k2_correct);
    const auto& quad_thesis_law = quad_own;
    const auto quad_printed_inputs = aero::flap_integrals(1.0 / 3.0, -1.667);
    const auto forms_printed_inputs = aero::flap_integrals_as_printed(1.0 / 3.0, -1.667);
    const auto forms_shifted = aero::flap_integrals_as_printed(1.0 / 3.0, -1.667 / 10.0);
    const std::string note_inputs = "strip integral for the example wing (k1 = 2/10.2, corrected chord law k2 = 1 - lambda), Gauss-Kronrod";
    audit.compare("S3.2.1/flap/trap/I1", quad.i1, "walters::aero::flap_integrals", note_inputs);
    audit.tried("S3.2.1/flap/trap/I1", "as-printed chord law (k2 = lambda - 1)", quad_thesis_law.i1);
    audit.tried("S3.2.1/flap/trap/I1", "quadrature at the printed k1 = 1/3, k2 = -1.667", quad_printed_inputs.i1);
    audit.tried("S3.2.1/flap/trap/I1", "printed closed form at k1 = 1/3, k2 = -1.667", forms_printed_inputs.i1);
    audit.tried("S3.2.1/flap/trap/I1", "printed closed form at k1 = 1/3, k2 = -.1667", forms_shifted.i1);
    audit.tried("S3.2.1/flap/trap/I1", "printed closed form at k1 = 2/10.2, k2 = lambda - 1",
                aero::flap_integrals_as_printed(k1, k2_thesis).i1);
    audit.compare("S3.2.1/flap/trap/I2", quad.i2, "walters::aero::flap_integrals", note_inputs);
    audit.tried("S3.2.1/flap/trap/I2", "as-printed chord law (k2 = lambda - 1)", quad_thesis_law.i2);
    audit.tried("S3.2.1/flap/trap/I2", "quadrature at the printed k1 = 1/3, k2 = -1.667", quad_printed_inputs.i2);
    audit.tried("S3.2.1/flap/trap/I2", "printed closed form at k1 = 1/3, k2 = -1.667", forms_printed_inputs.i2);
    audit.tried("S3.2.1/flap/trap/I2", "printed closed form at k1 = 1/3, k2 = -.1667 (same magnitude, opposite sign)",
                forms_shifted.i2);
    audit.tried("S3.2.1/flap/trap/I2", "printed closed form at k1 = 2/10.2, k2 = lambda - 1",
                aero::flap_integrals_as_printed(k1, k2_thesis).i2);

    // Systematic search of I_1, I_2: k1 = c_f/c_r, k2 = 1 - c_t/c_r (derived; a
    // reading of k1 or k2 is used as given; the thesis prints them to three decimals).
    {
      const std::vector<double> base{cf, cr, ct, k1, k2_correct};
      const std::vector<walters::audit::SearchInput> inputs{
          {"c_f", cf, 0}, {"c_r", cr, 1}, {"c_t", ct, 1}, {"k1", k1, 3}, {"k2", k2_correct, 3}};
      for (int which : {1, 2})
        audit.search(which == 1 ? "S3.2.1/flap/trap/I1" : "S3.2.1/flap/trap/I2", inputs,
                     [base, which](const std::vector<double>& x) {
                       const double a = x[3] != base[3] ? x[3] : x[0] / x[1];
                       const double b = x[4] != base[4] ? x[4] : 1.0 - x[2] / x[1];
                       const auto r = aero::flap_integrals(a, b);
                       return which == 1 ? r.i1 : r.i2;
                     });
      // k2 (an erratum row): is the shifted decimal point the only reading of -1.667?
      audit.search(
          kk2, {{"c_r", cr, 1}, {"c_t", ct, 1}, {"c_f", cf, 0}, {"lambda", lam, 3}},
          [base_lam = lam](const std::vector<double>& x) {
            const double l = x[3] != base_lam ? x[3] : x[1] / x[0];
            return l - 1.0;
          },
          [](const walters::audit::SearchHit& h, const walters::audit::SearchResult& r) {
            return h.slips == 1 && h.label.find("decimal point shifted 1") != std::string::npos
                       ? std::string("the accepted explanation itself (10 (lambda - 1)), found again by the search")
                       : walters::audit::chance_statement(h, r);
          });
    }

    const std::string kt = "S3.2.1/flap/trap/tau";
    audit.compare(kt, aero::strip_flap_effectiveness(cf, cr, lam), "walters::aero::strip_flap_effectiveness",
                  "Eq. (3.36) by quadrature of tau(lambda_f(eta)) with the corrected chord law; tau <= 1 always");
    audit.explain(kt, "E-WINGS-FLAP-EXAMPLE", "(2/pi)(I_1 + I_2) with the printed I_1 = 2, I_2 = -.39",
                  2.0 / pi * (walters::audit::printed_value(*audit.row("S3.2.1/flap/trap/I1").printed) +
                              walters::audit::printed_value(*audit.row("S3.2.1/flap/trap/I2").printed)));
    audit.tried(kt, "as-printed chord law", aero::strip_flap_effectiveness(cf, cr, lam, aero::ChordLaw::as_printed));
    audit.impact({"E-WINGS-FLAP-CHORD", kt, "flap effectiveness tau of the example wing",
                  aero::strip_flap_effectiveness(cf, cr, lam, aero::ChordLaw::as_printed),
                  aero::strip_flap_effectiveness(cf, cr, lam), false,
                  "printed chord law against the trapezoid; tau is not used later in the thesis"});
    audit.tried(kt, "quadrature at the printed k1 = 1/3, k2 = -1.667", aero::flap_effectiveness_from_integrals(quad_printed_inputs));
  }

  // --- Supplementary figure: convergence of the lifting-line analyses with the number of stations.
  {
    std::vector<std::vector<double>> rows;
    const double ar_r = 1.75, ar_t = 2.0 * 10.0 * 10.0 / 97.5, lam_t = 8.5 / 11.0;
    for (int n = 1; n <= 32; ++n) {
      const auto r = aero::rectangular_wing_coefficients(ar_r, 1.0, n);
      const auto t = aero::trapezoidal_wing_coefficients(ar_t, lam_t, 1.0, n);
      rows.push_back({static_cast<double>(n), aero::rectangular_wing_lift_coefficient(r), aero::spanwise_lift_location(r),
                      aero::trapezoidal_wing_lift_coefficient(ar_t, t), aero::spanwise_lift_location(t),
                      aero::trapezoidal_wing_lift_location_as_printed(lam_t, t)});
    }
    audit.figure("lifting_line_stations",
                 "Supplementary to Eqs. (3.5)-(3.15): lifting-line C_La and y0/s against the number of stations "
                 "(FPHS rectangle AR 1.75; APVS trapezoid AR 2.05, λ .773); the thesis uses 4",
                 {"stations", "FPHS C_La", "FPHS y0/s", "APVS C_La", "APVS y0/s centroid", "APVS y0/s Eq. (3.15) as printed"},
                 rows,
                 "unset title\nset multiplot layout 1,2 title 'Lifting line: convergence with the number of stations'\nset xlabel 'stations N'\nset logscale x 2\nset key bottom right\n"
                 "set ylabel 'C_{L{/Symbol a}} (1/rad)'\nset arrow from 4, graph 0 to 4, graph 1 nohead dt 3\n"
                 "plot data u 1:2 w lp t 'FPHS (3.6)', '' u 1:4 w lp t 'APVS (3.14)'\n"
                 "set ylabel 'y_0/s'\nset key bottom right\n"
                 "plot data u 1:3 w lp t 'FPHS (3.9)', '' u 1:5 w lp t 'APVS centroid', '' u 1:6 w lp t 'APVS (3.15) as printed'\n"
                 "unset multiplot");
  }
  return audit.finish();
}
