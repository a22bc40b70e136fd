// Section 3.2.2, annular (ring) wings: the strip and lifting-line theories, Eqs. (3.37)-(3.64),
// Appendix A, and the comparison with Fletcher's measurements, Figures 3-12 to 3-21.
//
// Inputs: validation/data/fletcher_1957_cl.tsv and fletcher_1957_cd.tsv (NACA TN 4117,
// digitised by the DUUC project; reading uncertainty +-0.01 in C_L, +-0.005 in C_D).
// Ledger: validation/ledger/annular_wing.tsv. Findings: docs/errata.md (E-ANNULAR-*).
//
// Choices the thesis leaves open (documented in the notes and in derivations/annular_wing.md):
//  - flow separation is placed at the first local maximum of the measured C_L; the comparison
//    ("just below separation") runs to the last measured point before that maximum, and the
//    measured lift-curve slope is a least-squares line (with intercept) through the points
//    from the most negative alpha up to that point; a second fit over alpha <= 9 deg shows the
//    sensitivity;
//  - the zero-lift C_D is the measured C_D interpolated linearly to alpha = 0;
//  - "satisfactory" C_Di means within the combined reading uncertainty of the difference of
//    two C_D readings, 2 x 0.005 = 0.01.

#include "audit.hpp"
#include "tsv.hpp"

#include "walters/annular/lifting_line.hpp"
#include "walters/annular/principal_value.hpp"
#include "walters/annular/strip_theory.hpp"
#include "walters/annular/trailing_vortex.hpp"
#include "walters/annular/twisted_lifting_line.hpp"
#include "walters/annular/vortex_ring_lattice.hpp"
#include "walters/annular/weissinger.hpp"
#include "walters/error.hpp"

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <boost/math/quadrature/tanh_sinh.hpp>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

namespace an = walters::annular;
using std::numbers::pi;

namespace {

constexpr double deg = pi / 180.0;
const double no_value = std::nan("");
using gk = boost::math::quadrature::gauss_kronrod<double, 61>;

std::string fmt(double v, int digits = 4) { return walters::audit::format_number(v, digits); }
std::string pct(double v) { return fmt(100.0 * v, 3) + " %"; }

// The data files print 1/3 and 2/3 rounded to four digits; the theories use the exact values.
double exact_ar(double printed) {
  if (std::abs(printed - 1.0 / 3.0) < 1e-3) return 1.0 / 3.0;
  if (std::abs(printed - 2.0 / 3.0) < 1e-3) return 2.0 / 3.0;
  return printed;
}

struct Series {
  std::vector<double> alpha_deg, value;
};

std::map<double, Series> read_series(const std::string& file, const std::string& column) {
  const walters::data::Table t(file);
  std::map<double, Series> out;
  for (std::size_t i = 0; i < t.size(); ++i) {
    auto& s = out[exact_ar(t.number(i, "aspect_ratio"))];
    s.alpha_deg.push_back(t.number(i, "alpha_deg"));
    s.value.push_back(t.number(i, column));
  }
  for (auto& entry : out) {
    Series& s = entry.second;
    std::vector<std::size_t> idx(s.alpha_deg.size());
    for (std::size_t k = 0; k < idx.size(); ++k) idx[k] = k;
    std::sort(idx.begin(), idx.end(), [&](auto a, auto b) { return s.alpha_deg[a] < s.alpha_deg[b]; });
    Series sorted;
    for (auto k : idx) {
      sorted.alpha_deg.push_back(s.alpha_deg[k]);
      sorted.value.push_back(s.value[k]);
    }
    s = sorted;
  }
  return out;
}

double interpolate(const Series& s, double alpha) {
  for (std::size_t k = 0; k + 1 < s.alpha_deg.size(); ++k)
    if (s.alpha_deg[k] <= alpha && alpha <= s.alpha_deg[k + 1]) {
      const double t = (alpha - s.alpha_deg[k]) / (s.alpha_deg[k + 1] - s.alpha_deg[k]);
      return s.value[k] + t * (s.value[k + 1] - s.value[k]);
    }
  return no_value;
}

// First local maximum of the measured C_L: the onset of separation.
std::size_t peak_index(const Series& cl) {
  for (std::size_t k = 0; k + 1 < cl.value.size(); ++k)
    if (cl.value[k + 1] < cl.value[k]) return k;
  return cl.value.size() - 1;
}

struct Fit {
  double slope{}, intercept{};
  int points{};
};

// Least-squares line C_L = slope * alpha(rad) + intercept through the points alpha <= limit.
Fit fit_slope(const Series& cl, double limit_deg) {
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t k = 0; k < cl.alpha_deg.size(); ++k) {
    if (cl.alpha_deg[k] > limit_deg + 1e-9) continue;
    const double x = cl.alpha_deg[k] * deg, y = cl.value[k];
    n += 1;
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
  }
  const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  return {slope, (sy - slope * sx) / n, static_cast<int>(n)};
}

struct Case {
  double ar{};
  std::string label, fig_cl, fig_cd, ar_text;
  double alpha_max{}, alpha_sep{};
  Fit attached, small;
  double cd0{};
  bool closest{}, closest9{};
};

} // namespace

int main(int argc, char** argv) {
  walters::audit::Session audit("annular_wing", argc, argv);
  const auto cl_data = read_series(WALTERS_VALIDATION_DATA_DIR "/fletcher_1957_cl.tsv", "cl");
  const auto cd_data = read_series(WALTERS_VALIDATION_DATA_DIR "/fletcher_1957_cd.tsv", "cd");

  // ---------------------------------------------------------------- strip theory (3.37)-(3.39)
  {
    const double rho = 1.0, v = 100.0, r = 0.52, c = 0.40, alpha = 0.05;
    auto dn = [&](double th) {
      return 0.5 * rho * v * v * c * r * an::thin_airfoil_slope * alpha * std::sin(th) * std::sin(th);
    };
    const double quad = gk::integrate(dn, 0.0, 2 * pi, 10, 1e-14);
    const double ratio = quad / (rho * v * v * c * r * alpha);
    audit.claim("S3.2.2/strip/L", std::abs(ratio - pi * pi) < 1e-12, ratio,
                "walters::annular::strip_lift",
                "Gauss-Kronrod integral of dN sin(theta) with phi = alpha sin(theta), m0 = 2 pi, divided "
                "by rho V^2 c r alpha: " + fmt(ratio, 12) + " (pi^2 = " + fmt(pi * pi, 12) + ")");
    const double cl = an::lift_coefficient(quad, rho, v, r, c) / alpha;
    audit.claim("S3.2.2/strip/S", std::abs(cl - pi * pi) < 1e-12, cl, "walters::annular::lift_coefficient",
                "C_L/alpha of the integrated lift on S = 2rc: " + fmt(cl, 12));
    const double cs = an::strip_lift_coefficient(alpha) / alpha;
    audit.claim("S3.2.2/strip/CL", std::abs(cs - pi * pi) < 1e-14, cs, "walters::annular::strip_lift_coefficient",
                "C_L/alpha = " + fmt(cs, 8) + " per rad = pi^2; no trailing vortices, hence no induced drag");
    const double far = an::lifting_line_lift_curve_slope(1e6);
    audit.claim("S3.2.2/strip/limit", std::abs(far / (pi * pi) - 1.0) < 1e-5, far,
                "walters::annular::lifting_line_lift_curve_slope",
                "lifting-line slope at AR = 1e6: " + fmt(far, 9) + ", relative gap to pi^2 " +
                    fmt(1 - far / (pi * pi), 3) + " (it closes as pi/(2AR))");
  }

  // -------------------------------------------------------------- kernel and series (3.40)-(3.51)
  {
    // (3.41) -> (3.42): distance s between stations phi and theta on the ring is the chord
    // 2r|sin((phi-theta)/2)|; cos((phi-theta)/2)/s = cot((phi-theta)/2)/(2r).
    double worst = 0.0;
    const double r = 0.7;
    for (double phi : {0.3, 1.2, 2.5})
      for (double th : {0.0, 2.0, 4.0, 5.5}) {
        const double dy = r * (std::cos(phi) - std::cos(th)), dz = r * (std::sin(phi) - std::sin(th));
        const double s = std::hypot(dy, dz);
        const double signed_s = 2 * r * std::sin(0.5 * (phi - th));
        worst = std::max(worst, std::abs(std::abs(signed_s) - s));
        worst = std::max(worst, std::abs(std::cos(0.5 * (phi - th)) / (4 * pi * signed_s) -
                                         1.0 / std::tan(0.5 * (phi - th)) / (8 * pi * r)));
      }
    audit.claim("S3.2.2/ll/kernel", worst < 1e-13, worst, "walters::annular::induced_velocity_by_quadrature",
                "largest difference between the chord length and |2r sin((phi-theta)/2)| and between the "
                "two kernels at 12 station pairs: " + fmt(worst, 3));
  }
  {
    // (3.43) -> (3.44): derivative of sum A_n sin(n theta) against the printed cot form.
    const std::vector<double> a{1.0, 0.0, 0.3, 0.0, -0.2};  // A_1, A_3, A_5 at odd n
    auto gamma = [&](double t) {
      double s = 0;
      for (std::size_t k = 0; k < a.size(); ++k) s += a[k] * std::sin((k + 1) * t);
      return s;
    };
    auto printed = [&](double t) {
      double s = 0;
      for (std::size_t k = 0; k < a.size(); ++k) s += (k + 1) * a[k] / std::tan((k + 1) * t);
      return s;
    };
    auto with_cos = [&](double t) {
      double s = 0;
      for (std::size_t k = 0; k < a.size(); ++k) s += (k + 1) * a[k] * std::cos((k + 1) * t);
      return s;
    };
    double err_printed = 0, err_cos = 0;
    for (double t : {0.2, 0.7, 1.1, 2.0, 2.9}) {
      const double h = 1e-5, fd = (gamma(t + h) - gamma(t - h)) / (2 * h);
      err_printed = std::max(err_printed, std::abs(printed(t) - fd));
      err_cos = std::max(err_cos, std::abs(with_cos(t) - fd));
    }
    audit.claim("S3.2.2/ll/3.44", err_printed < 1e-6, err_printed, "walters::annular::circulation_derivative",
                "A = (1, 0, 0.3, 0, -0.2) at n = 1..5: the printed sum n A_n cot(n theta) misses the central "
                "difference of (3.43) by up to " + fmt(err_printed, 3) + "; with cos(n theta) the gap is " +
                    fmt(err_cos, 2) + ". See E-ANNULAR-344");
    audit.claim("S3.2.2/ll/3.45", err_cos < 1e-6, err_cos, "walters::annular::circulation_derivative",
                "the cos(n theta) integrand of (3.45) matches the central difference of (3.43) to " + fmt(err_cos, 2));
  }
  {
    // (3.46)-(3.47): -u_i with cot((theta-phi)/2) equals u_i with cot((phi-theta)/2).
    double worst = 0;
    for (int n : {1, 3, 5})
      for (double phi : {0.4, 2.2}) {
        const double pv_swapped =
            an::cot_kernel_principal_value([n](double t) { return n * std::cos(n * t); }, phi);
        auto f = [n](double t) { return -n * std::cos(n * t); };  // cot((phi-theta)/2) = -cot((theta-phi)/2)
        worst = std::max(worst, std::abs(an::cot_kernel_principal_value(f, phi) + pv_swapped));
      }
    audit.claim("S3.2.2/ll/3.46", worst < 1e-12, worst, "walters::annular::cot_kernel_principal_value",
                "u_i from (3.45) plus -u_i from (3.46) at n = 1, 3, 5 and two phi: " + fmt(worst, 2));
  }
  {
    double odd = 0, even = 0;
    for (int n = 1; n <= 12; ++n)
      for (double phi : {0.0, 0.3, 1.0, 2.0, pi, 4.1, 5.9}) {
        const double e = std::abs(an::cosine_cot_integral(n, phi) - an::cosine_cot_integral_closed_form(n, phi));
        (n % 2 ? odd : even) = std::max(n % 2 ? odd : even, e);
      }
    audit.claim("S3.2.2/ll/In", odd < 1e-10, odd, "walters::annular::cosine_cot_integral",
                "numerical principal value (symmetric subtraction, Gauss-Kronrod) against -2 pi sin(n phi), "
                "n = 1, 3, ..., 11 at 7 phi: largest error " + fmt(odd, 3));
    audit.claim("S3.2.2/ll/In-even", even > 1e-6, even, "walters::annular::cosine_cot_integral",
                "the closed form also holds for even n = 2, ..., 12 (largest error " + fmt(even, 3) +
                    "): the restriction to odd n comes from the symmetry of Gamma, not from the integral");
    double tsw = 0;
    for (int n : {1, 3, 7})
      for (double phi : {0.5, 2.5, 5.0})
        tsw = std::max(tsw, std::abs(an::cot_kernel_principal_value_subtracted(
                                         [n](double t) { return std::cos(n * t); }, phi) -
                                     an::cosine_cot_integral_closed_form(n, phi)));
    audit.claim("S3.2.2/A/In", odd < 1e-10 && tsw < 1e-8, tsw, "walters::annular::cot_kernel_principal_value_subtracted",
                "second route (subtraction of f(phi), tanh-sinh): largest error " + fmt(tsw, 3));
  }
  {
    // (3.51): u_i from the kernel by quadrature for Gamma = sum A_n sin(n theta), odd n.
    an::TwistedWing w{30.0, 0.6, 0.4, an::thin_airfoil_slope, {2.0, 0.5, -0.3}, {0.0, 0.0, 0.0}};
    double worst = 0;
    for (double phi : {0.1, 0.9, 2.4, 3.7, 5.2}) {
      double series = 0;
      for (int k = 0; k < 3; ++k) series += (2 * k + 1) * w.a[k] * std::sin((2 * k + 1) * phi);
      worst = std::max(worst, std::abs(4 * w.radius * an::induced_velocity_by_quadrature(w, phi) - series));
    }
    audit.claim("S3.2.2/ll/3.51", worst < 1e-10, worst, "walters::annular::induced_velocity_by_quadrature",
                "A_1 = 2, A_3 = 0.5, A_5 = -0.3: 4 r u_i from (3.42) by quadrature against sum n A_n sin(n phi): " +
                    fmt(worst, 3));
  }

  // --------------------------------------------------------------- twisted wing (3.52)-(3.57)
  const double tv = 40.0, tr = 0.5, tc = 0.4, talpha = 0.05;
  auto twist = [](double th) { return 0.02 * std::sin(3 * th) - 0.015 * std::cos(2 * th) + 0.01; };
  {
    // Printed condition alpha_T(theta - pi) = alpha_T(theta) is met by sin 2 theta, which the
    // series cannot represent; sin 3 theta violates it but is representable.
    auto printed_ok = [](double th) { return 0.01 * std::sin(2 * th); };
    double printed_residual = 0, proj = 0;
    for (int j = 0; j < 64; ++j) {
      const double th = 2 * pi * j / 64;
      printed_residual = std::max(printed_residual, std::abs(printed_ok(th - pi) - printed_ok(th)));
    }
    // Projection of sin 2 theta on the series basis: all coefficients vanish.
    for (int n = 0; n < 6; ++n) {
      proj = std::max(proj, std::abs(gk::integrate([&](double t) { return printed_ok(t) * std::sin((2 * n + 1) * t); }, 0, 2 * pi, 10, 1e-14)));
      proj = std::max(proj, std::abs(gk::integrate([&](double t) { return printed_ok(t) * std::cos(2 * n * t); }, 0, 2 * pi, 10, 1e-14)));
    }
    bool rejected = false;
    try {
      an::check_twist_symmetry(printed_ok);
    } catch (const walters::domain_error&) {
      rejected = true;
    }
    audit.claim("S3.2.2/twist/symmetry", proj > 1e-6, proj, "walters::annular::check_twist_symmetry",
                "alpha_T = 0.01 sin(2 theta) meets the printed condition (largest |alpha_T(theta - pi) - "
                "alpha_T(theta)| = " + fmt(printed_residual, 2) + ") yet every projection on sin(2n+1)theta, "
                "cos(2n theta) is zero (largest " + fmt(proj, 2) + "), so the series cannot carry it (" +
                    (rejected ? "rejected" : "accepted") + " by check_twist_symmetry); the condition the series "
                "needs is alpha_T(pi - theta) = alpha_T(theta). See E-ANNULAR-TWIST-SYMMETRY");
  }
  {
    const auto w = an::solve_twisted_wing(tv, tr, tc, talpha, twist, 4);
    double err_printed = 0, err_full = 0;
    for (double t : {0.2, 0.8, 1.4, 2.6}) {
      const double h = 1e-5;
      const double fd = (an::circulation(w, t + h) - an::circulation(w, t - h)) / (2 * h);
      double printed = 0;
      for (std::size_t n = 1; n < w.a.size(); ++n)
        printed += (2.0 * n + 1) * w.a[n] * std::cos((2.0 * n + 1) * t) - 2.0 * n * w.b[n] * std::sin(2.0 * n * t);
      err_printed = std::max(err_printed, std::abs(printed - fd));
      err_full = std::max(err_full, std::abs(an::circulation_derivative(w, t) - fd));
    }
    audit.claim("S3.2.2/twist/3.53", err_printed < 1e-6 * w.a[0], err_printed,
                "walters::annular::circulation_derivative",
                "sum from n = 1 misses the central difference of (3.52) by up to " + fmt(err_printed, 3) +
                    " (the A_0 cos(theta) term, A_0 = " + fmt(w.a[0], 4) + "); from n = 0: " + fmt(err_full, 2) +
                    ". See E-ANNULAR-353");
    double comp = 0;
    for (int n = 1; n <= 4; ++n)
      for (double phi : {0.0, 0.7, 2.0, 4.5})
        comp = std::max(comp, std::abs(an::sine_cot_integral(2 * n, phi) - 2 * pi * std::cos(2 * n * phi)));
    audit.claim("S3.2.2/twist/sin2n", comp < 1e-10, comp, "walters::annular::sine_cot_integral",
                "n = 1..4 at 4 phi, numerical principal value against 2 pi cos(2n phi): " + fmt(comp, 3));
    double uerr = 0;
    for (double phi : {0.1, 1.0, 2.2, 3.3, 4.4, 5.8})
      uerr = std::max(uerr, std::abs(an::induced_velocity(w, phi) - an::induced_velocity_by_quadrature(w, phi)));
    audit.claim("S3.2.2/twist/3.54", uerr < 1e-10, uerr, "walters::annular::induced_velocity",
                "twist 0.02 sin 3theta - 0.015 cos 2theta + 0.01 rad, V = 40, r = 0.5, c = 0.4: series (3.54) "
                "against the kernel by quadrature, largest difference " + fmt(uerr, 3) + " (speed unit)");
    const auto bad = an::solve_twisted_wing(tv, tr, tc, talpha, twist, 4, an::TwistedWingMethod::as_printed_eq_3_57);
    const auto col = an::solve_twisted_wing(tv, tr, tc, talpha, twist, 4, an::TwistedWingMethod::collocation);
    const double res_printed = an::section_condition_residual(bad, talpha, twist);
    const double res_proj = an::section_condition_residual(w, talpha, twist);
    const double res_col = an::section_condition_residual(col, talpha, twist);
    double dcol = 0;
    for (int n = 0; n < 4; ++n) dcol = std::max({dcol, std::abs(col.a[n] - w.a[n]), std::abs(col.b[n] - w.b[n])});
    audit.claim("S3.2.2/twist/3.57", res_printed < 1e-10, res_printed, "walters::annular::solve_twisted_wing",
                "section-condition residual (as an angle): printed common factor " + fmt(res_printed, 3) +
                    " rad; per-term factors 1 + (2n+1) m0 c/8r and 1 + 2n m0 c/8r " + fmt(res_proj, 2) +
                    " rad (projection), " + fmt(res_col, 2) + " rad (collocation with the numerical kernel, "
                    "coefficients within " + fmt(dcol, 2) + "); A_1 printed " + fmt(bad.a[1], 5) + " vs " +
                    fmt(w.a[1], 5) + ", B_1 " + fmt(bad.b[1], 5) + " vs " + fmt(w.b[1], 5) +
                    ". See E-ANNULAR-357");
    const auto flat = an::solve_twisted_wing(tv, tr, tc, talpha, [](double) { return 0.0; }, 6,
                                             an::TwistedWingMethod::collocation);
    double others = 0;
    for (int n = 0; n < 6; ++n) others = std::max({others, n ? std::abs(flat.a[n]) : 0.0, std::abs(flat.b[n])});
    audit.claim("S3.2.2/twist/untwisted", others < 1e-10 * flat.a[0], others, "walters::annular::solve_twisted_wing",
                "collocation (6 + 6 terms, numerical kernel) of the untwisted wing: largest |A_n|, n >= 1, or "
                "|B_n| " + fmt(others, 2) + " against A_0 = " + fmt(flat.a[0], 6));
    const double k = 4 * tr / (pi * tc);
    const double a0_printed = k / (1 + k) * pi * tv * tc * talpha;
    audit.claim("S3.2.2/ll/3.58", std::abs(flat.a[0] / a0_printed - 1) < 1e-10, flat.a[0],
                "walters::annular::circulation_amplitude",
                "A_0 from collocation " + fmt(flat.a[0], 12) + ", printed form " + fmt(a0_printed, 12));
    // Lift from the loading and the printed lift expression.
    const double rho = 1.0;
    const double lift = rho * tv * tr * gk::integrate([&](double t) { return an::circulation(flat, t) * std::sin(t); }, 0, 2 * pi, 10, 1e-14);
    const double lift_printed = k / (1 + k) * rho * tv * tv * pi * pi * tr * tc * talpha;
    audit.claim("S3.2.2/ll/lift", std::abs(lift / lift_printed - 1) < 1e-10, lift, "walters::annular::lift_coefficient_by_quadrature",
                "int rho V Gamma r sin(theta) = " + fmt(lift, 10) + ", printed form " + fmt(lift_printed, 10));
  }
  {
    double worst_cl = 0, worst_cd = 0;
    for (double ar : {1.0 / 3, 2.0 / 3, 1.0, 1.5, 2.6, 3.0}) {
      const double c = 0.4, r = ar * c / 2, v = 50, alpha = 0.06;
      const auto w = an::solve_twisted_wing(v, r, c, alpha, [](double) { return 0.0; }, 3, an::TwistedWingMethod::collocation);
      const double f = 2 * ar / pi;
      worst_cl = std::max(worst_cl, std::abs(an::lift_coefficient_by_quadrature(w) - f / (1 + f) * pi * pi * alpha));
      // D_i with u_i from the kernel (3.42) by quadrature, not from the series.
      const double di = r * gk::integrate([&](double t) { return an::induced_velocity_by_quadrature(w, t) * an::circulation(w, t); },
                                          0, 2 * pi, 6, 1e-12);
      const double cdi = di / (v * v * r * c);
      const double cl = an::lift_coefficient(w);
      worst_cd = std::max({worst_cd, std::abs(cdi - 2 * pi * ar / ((1 + f) * (1 + f)) * alpha * alpha),
                           std::abs(cdi - cl * cl / (2 * pi * ar))});
    }
    audit.claim("S3.2.2/ll/3.59", worst_cl < 1e-12, worst_cl, "walters::annular::lifting_line_lift_coefficient",
                "C_L by quadrature of the loading (collocation solution) against (3.59) at AR = 1/3 ... 3 and "
                "2.6, alpha = 0.06: largest difference " + fmt(worst_cl, 3));
    audit.claim("S3.2.2/ll/3.60", worst_cd < 1e-10, worst_cd, "walters::annular::lifting_line_induced_drag_coefficient",
                "C_Di by quadrature of rho u_i Gamma r with u_i from the kernel against both printed forms: " +
                    fmt(worst_cd, 3));
  }

  // ------------------------------------------------------------------------- Appendix A steps
  {
    double j1 = 0, jrec = 0, k12 = 0, k11 = 0, krec = 0, i2 = 0;
    for (double phi : {0.3, 1.7, 4.0}) {
      // Integrals over (-phi, 2 pi - phi) of a periodic integrand = integrals over one period
      // with the singular point at x = 0, i.e. PV int f(x) cot(x/2) with "phi" = 0.
      auto jn = [&](int n) { return an::cot_kernel_principal_value([n](double x) { return std::sin(n * x); }, 0.0); };
      auto kn = [&](int n) { return an::cot_kernel_principal_value([n](double x) { return std::cos(n * x); }, 0.0); };
      j1 = std::max(j1, std::abs(jn(1) - 2 * pi));
      for (int n = 3; n <= 9; n += 2) {
        jrec = std::max(jrec, std::abs(jn(n) - jn(n - 2)));
        krec = std::max(krec, std::abs(kn(n) - kn(n - 2)));
      }
      k12 = std::max(k12, std::abs(gk::integrate([](double x) { return std::sin(x); }, -phi, 2 * pi - phi, 10, 1e-14)));
      // K_11 = 2 PV int_{-phi/2}^{pi - phi/2} cot y dy: symmetric part (-phi/2, phi/2) is zero,
      // the rest is regular; tanh-sinh on the regular part.
      boost::math::quadrature::tanh_sinh<double> ts;
      const double rest = ts.integrate([](double y) { return 1.0 / std::tan(y); }, 0.5 * phi, pi - 0.5 * phi);
      k11 = std::max(k11, std::abs(2 * rest));
      for (int n : {1, 3, 5})
        i2 = std::max(i2, std::abs(std::sin(n * phi) * jn(n) - 2 * pi * std::sin(n * phi)));
    }
    audit.claim("S3.2.2/A/J1", j1 < 1e-10, j1, "walters::annular::cot_kernel_principal_value", "|J_1 - 2 pi| = " + fmt(j1, 3));
    audit.claim("S3.2.2/A/Jrec", jrec < 1e-10, jrec, "walters::annular::cot_kernel_principal_value",
                "largest |J_n - J_(n-2)|, n = 3..9: " + fmt(jrec, 3));
    audit.claim("S3.2.2/A/I2", i2 < 1e-10, i2, "walters::annular::cot_kernel_principal_value",
                "largest |sin(n phi) J_n - 2 pi sin(n phi)|: " + fmt(i2, 3));
    audit.claim("S3.2.2/A/K12", k12 < 1e-12, k12, "boost::math::quadrature::gauss_kronrod",
                "int sin x over (-phi, 2 pi - phi) at phi = 0.3, 1.7, 4: " + fmt(k12, 3));
    audit.claim("S3.2.2/A/K11", k11 < 1e-10, k11, "boost::math::quadrature::tanh_sinh",
                "2 int cot y over (phi/2, pi - phi/2) = " + fmt(k11, 3) + "; the part over (-phi/2, phi/2) "
                "vanishes only as a principal value (the printed split into two zero integrals is not valid "
                "term by term: each diverges)");
    audit.claim("S3.2.2/A/Krec", krec < 1e-10, krec, "walters::annular::cot_kernel_principal_value",
                "largest |K_n - K_(n-2)| with K_n = PV int cos(nx) cot(x/2), n = 3..9: " + fmt(krec, 3) +
                    " (printed definition writes cos(n-2)x; the values are zero either way)");
  }

  // ----------------------------------------------------------------- trailing vortices (3.61)-(3.64)
  {
    const double v = 100, r = 0.52, c = 0.4, alpha = 0.05;
    const auto w = an::solve_twisted_wing(v, r, c, alpha, [](double) { return 0.0; }, 3);
    const double a0 = w.a[0];
    const double g0 = an::trailing_vortex_strength_by_quadrature(w) / a0;
    audit.claim("S3.2.2/tv/3.61", std::abs(g0 - 2) < 1e-12, g0, "walters::annular::trailing_vortex_strength_by_quadrature",
                "Gamma_0 / A_0 by Gauss-Kronrod quadrature of dGamma/dtheta: " + fmt(g0, 14));
    double fd_err = 0;
    for (double y : {0.0, 0.1, 0.3, 0.45}) {
      const double h = 1e-6;
      auto g = [&](double yy) { return an::circulation(w, std::acos(yy / r)); };
      fd_err = std::max(fd_err, std::abs((g(y + h) - g(y - h)) / (2 * h) - an::circulation_gradient_y(a0, r, y)) / a0);
    }
    audit.claim("S3.2.2/tv/3.63", fd_err < 1e-6, fd_err, "walters::annular::circulation_gradient_y",
                "central difference of Gamma(y) on the upper half against (3.63), relative: " + fmt(fd_err, 3));
    boost::math::quadrature::tanh_sinh<double> ts;
    auto grad = [&](double y, double yc) {
      const double gap = yc > 0 ? yc : r - y;
      return -(y / r) * a0 / std::sqrt(gap * (r + y));
    };
    const double num = ts.integrate([&](double y, double yc) { return y * grad(y, yc); }, 0.0, r);
    const double den = ts.integrate(grad, 0.0, r);
    audit.claim("S3.2.2/tv/num", std::abs(num / (-a0 * r) - pi / 4) < 1e-10, num / (-a0 * r), "boost::math::quadrature::tanh_sinh",
                "int_0^r y dGamma/dy dy / (-A_0 r) = " + fmt(num / (-a0 * r), 12) + " (pi/4 = " + fmt(pi / 4, 12) + ")");
    const double step = -(a0 / r) * ts.integrate([&](double y, double yc) {
      const double gap = yc > 0 ? yc : r - y;
      return 1.0 / std::sqrt(gap * (r + y));
    }, 0.0, r);
    audit.claim("S3.2.2/tv/den-step", std::abs(step / -a0 - 1) < 1e-6, step / -a0, "boost::math::quadrature::tanh_sinh",
                "with the printed integrand dy/sqrt(r^2 - y^2) the step gives -(A_0/r) pi/2, i.e. " + fmt(step / -a0, 6) +
                    " A_0 at r = 0.52 (and not even a circulation in general); the printed antiderivative "
                    "-sqrt(r^2 - y^2) belongs to y dy/sqrt(r^2 - y^2), which gives -A_0. See E-ANNULAR-362");
    audit.claim("S3.2.2/tv/den", std::abs(den / -a0 - 1) < 1e-10, den / -a0, "boost::math::quadrature::tanh_sinh",
                "int_0^r dGamma/dy dy / (-A_0) = " + fmt(den / -a0, 12));
    const double ba = an::trailing_vortex_position_ratio_by_quadrature(w);
    {
      // Spacing of the pair from the centroids of the two half rings (right: y > 0, left: y < 0).
      const auto moment = [&](double t) { return r * std::cos(t) * an::circulation_derivative(w, t); };
      const double right_num = gk::integrate(moment, -0.5 * pi, 0.5 * pi, 10, 1e-14);
      const double right_den = gk::integrate([&](double t) { return an::circulation_derivative(w, t); }, -0.5 * pi, 0.5 * pi, 10, 1e-14);
      const double left_num = gk::integrate(moment, 0.5 * pi, 1.5 * pi, 10, 1e-14);
      const double left_den = gk::integrate([&](double t) { return an::circulation_derivative(w, t); }, 0.5 * pi, 1.5 * pi, 10, 1e-14);
      const double h = right_num / right_den - left_num / left_den;
      audit.claim("S3.2.2/tv/half-h", std::abs(0.5 * h / r - ba) < 1e-10, 0.5 * h / r, "walters::annular::circulation_derivative",
                  "centroids of the vorticity shed by the right and left half rings at y = +-" + fmt(0.5 * h / r, 12) +
                      " r, so h = " + fmt(h / r, 8) + " r and h/2 = b_a. (The nomenclature lists both b_a and h as the "
                      "'distance between downwash vortex pair'; by (3.62) b_a is the distance of each vortex from the axis)");
    }
    audit.claim("S3.2.2/tv/3.64", std::abs(ba - pi / 4) < 1e-10, ba, "walters::annular::trailing_vortex_position_ratio_by_quadrature",
                "b_a / r from (3.62) by tanh-sinh quadrature of the solved wing: " + fmt(ba, 12) + "; pi/4 = " +
                    fmt(an::trailing_vortex_position_ratio(), 12));
  }

  // ------------------------------------------------------------------ comparison with experiment
  std::vector<Case> cases;
  {
    const std::vector<std::tuple<double, std::string, std::string, std::string, std::string>> list{
        {1.0 / 3, "0.333", "3-12", "3-17", "1/3"}, {2.0 / 3, "0.667", "3-13", "3-18", "2/3"},
        {1.0, "1", "3-14", "3-19", "1"},           {1.5, "1.5", "3-15", "3-20", "1.5"},
        {3.0, "3", "3-16", "3-21", "3"}};
    bool all_present = cl_data.size() == 5 && cd_data.size() == 5;
    for (const auto& [ar, label, fcl, fcd, text] : list) {
      all_present = all_present && cl_data.count(ar) && cd_data.count(ar);
      Case k;
      k.ar = ar;
      k.label = label;
      k.fig_cl = fcl;
      k.fig_cd = fcd;
      k.ar_text = text;
      const Series& cl = cl_data.at(ar);
      const std::size_t p = peak_index(cl);
      k.alpha_sep = cl.alpha_deg[p];
      k.alpha_max = cl.alpha_deg[p - 1];
      k.attached = fit_slope(cl, k.alpha_max);
      k.small = fit_slope(cl, 9.0);
      k.cd0 = interpolate(cd_data.at(ar), 0.0);
      cases.push_back(k);
    }
    audit.claim("S3.2.2/cmp/ARs", all_present, 5.0, "validation/data/fletcher_1957_cl.tsv",
                "both data files hold exactly the aspect ratios 1/3, 2/3, 1, 1.5 and 3 (printed to 4 digits)");
    double worst = 0;
    for (double ar : {0.5, 1.0, 3.0}) {
      const double r = ar / 2, c = 1.0;
      worst = std::max(worst, std::abs(8 * r / (pi * c) - an::equivalent_aspect_ratio(an::aspect_ratio(r, c))));
    }
    audit.claim("S3.2.2/cmp/ARn", worst < 1e-15, worst, "walters::annular::equivalent_aspect_ratio",
                "8r/(pi c) = 4AR/pi with AR = 2r/c: largest difference " + fmt(worst, 2));
    bool decreasing = true;
    std::string seps;
    for (std::size_t i = 0; i < cases.size(); ++i) {
      if (i && !(cases[i].alpha_sep < cases[i - 1].alpha_sep)) decreasing = false;
      seps += (i ? ", " : "") + fmt(cases[i].alpha_sep, 4);
    }
    audit.claim("S3.2.2/cmp/separation", decreasing, cases.back().alpha_sep, "validation/data/fletcher_1957_cl.tsv",
                "first maximum of the measured C_L (onset of separation) at AR = 1/3, 2/3, 1, 1.5, 3: " + seps + " deg");
  }

  // Slopes of every method, and the closest theory at each AR.
  std::vector<std::vector<double>> cla_rows;
  double ll_err_at_1 = 0;
  std::vector<double> ll_err, alt_err;
  for (Case& k : cases) {
    const double strip = an::strip_lift_curve_slope();
    const double ll = an::lifting_line_lift_curve_slope(k.ar);
    const double alt = an::alternate_lift_curve_slope(k.ar);
    const double vlm = an::solve_vortex_ring_lattice(k.ar, 6, 48).lift_curve_slope;
    const double meas = k.attached.slope;
    auto err = [&](double x) { return std::abs(x - meas) / meas; };
    auto err9 = [&](double x) { return std::abs(x - k.small.slope) / k.small.slope; };
    const bool closest = err(alt) < err(ll) && err(alt) < err(strip);
    const bool closest9 = err9(alt) < err9(ll) && err9(alt) < err9(strip);
    k.closest = closest;
    k.closest9 = closest9;
    ll_err.push_back((ll - meas) / meas);
    alt_err.push_back((alt - meas) / meas);
    if (k.ar == 1.0) ll_err_at_1 = (ll - meas) / meas;
    audit.claim("S3.2.2/cmp/closest/AR" + k.label, closest, alt, "walters::annular::alternate_lift_curve_slope",
                "measured C_La " + fmt(meas, 4) + "/rad (" + std::to_string(k.attached.points) +
                    " points, alpha <= " + fmt(k.alpha_max, 4) + " deg); errors: alternate " + pct(err(alt)) +
                    ", lifting line " + pct(err(ll)) + ", strip " + pct(err(strip)) + "; fitted over alpha <= 9 deg (" +
                    fmt(k.small.slope, 4) + "/rad) the alternate is " + (closest9 ? "" : "NOT ") + "closest too (" +
                    pct(err9(alt)) + " vs " + pct(err9(ll)) + "); vortex-ring lattice 6 x 48: " + fmt(vlm, 4) +
                    "/rad (" + pct(err(vlm)) + ")");
    // Richardson extrapolation in the facet count (the convergence study shows second order).
    const double v32 = an::solve_vortex_ring_lattice(k.ar, 6, 32).lift_curve_slope;
    const double v64 = an::solve_vortex_ring_lattice(k.ar, 6, 64).lift_curve_slope;
    cla_rows.push_back({k.ar, strip, ll, alt, vlm, meas, k.small.slope, v64 + (v64 - v32) / 3.0});
  }
  {
    bool coincide = true;
    std::string gaps;
    for (std::size_t i = 0; i < cases.size(); ++i) {
      const double ar = cases[i].ar;
      const double ll = an::lifting_line_lift_curve_slope(ar), alt = an::alternate_lift_curve_slope(ar);
      const double gap = (ll - alt) / alt, to_strip = (pi * pi - ll) / (pi * pi);
      if (i) {
        const double ar0 = cases[i - 1].ar;
        const double ll0 = an::lifting_line_lift_curve_slope(ar0), alt0 = an::alternate_lift_curve_slope(ar0);
        if (!(gap < (ll0 - alt0) / alt0 && to_strip < (pi * pi - ll0) / (pi * pi))) coincide = false;
      }
      gaps += (i ? "; " : "") + cases[i].ar_text + ": " + pct(gap) + ", " + pct(to_strip);
    }
    audit.claim("S3.2.2/cmp/coincide", coincide, no_value, "walters::annular::lifting_line_lift_curve_slope",
                "relative gap lifting line vs alternate, and lifting line below strip theory, by AR: " + gaps +
                    (coincide ? " (both shrink monotonically)" : " (not monotonic)"));
    const double r = 0.3, c = 0.2;
    const double ratio = (2 * pi * r / c) / an::aspect_ratio(r, c);
    audit.claim("S3.2.2/cmp/circumference", std::abs(ratio - pi) < 1e-15, ratio, "walters::annular::aspect_ratio",
                "2 pi r/c divided by 2r/c: " + fmt(ratio, 10) + "; the five ARs become " + fmt(pi / 3, 3) + " ... " +
                    fmt(3 * pi, 3));
  }

  // Figures 3-12 .. 3-16 (C_L) and 3-17 .. 3-21 (C_D).
  double worst_small_cd = 0;
  bool worse_everywhere = true;
  std::string worse_note, viscous_note;
  bool measured_below = true;
  double ratio_with_measured_cl_sum = 0;
  int ratio_count = 0;
  for (const Case& k : cases) {
    const Series& cl = cl_data.at(k.ar);
    const Series& cd = cd_data.at(k.ar);
    const auto lattice = an::solve_vortex_ring_lattice(k.ar, 6, 48);
    const double vlm = lattice.lift_curve_slope;
    // Range row: the unstated choice.
    audit.unstated("F" + k.fig_cl + "/range", k.alpha_max, "validation/data/fletcher_1957_cl.tsv",
                   "the thesis's figure ranges are not printed (figures missing); chosen: the last measured point "
                   "before the first C_L maximum (" + fmt(k.alpha_sep, 4) + " deg), i.e. " + fmt(k.alpha_max, 4) +
                       " deg. The measured slope changes by " +
                       pct(std::abs(k.small.slope - k.attached.slope) / k.attached.slope) +
                       " if fitted over alpha <= 9 deg instead; the closest theory is " +
                       (k.closest == k.closest9 ? "the same" : "DIFFERENT") + " under both fits");
    // LL above the measured points.
    bool above = true;
    double min_margin = 1e9;
    for (std::size_t i = 0; i < cl.alpha_deg.size(); ++i) {
      const double a = cl.alpha_deg[i];
      if (a <= 1.0 || a > k.alpha_max) continue;  // alpha ~ 0 points are within the reading error
      const double margin = an::lifting_line_lift_coefficient(k.ar, a * deg) - cl.value[i];
      min_margin = std::min(min_margin, margin);
      if (margin <= 0.01) above = false;
    }
    audit.claim("F" + k.fig_cl + "/ll-above", above, min_margin, "walters::annular::lifting_line_lift_coefficient",
                "smallest excess of the lifting-line C_L over a measured point, 1 deg < alpha <= " +
                    fmt(k.alpha_max, 4) + " deg: " + fmt(min_margin, 3) + " (reading error 0.01)");

    std::vector<std::vector<double>> rows;
    const double a_lo = std::min(-5.0, cl.alpha_deg.front());
    for (double a = a_lo; a <= k.alpha_max + 1e-9; a += 0.25)
      rows.push_back({a, an::strip_lift_coefficient(a * deg), an::lifting_line_lift_coefficient(k.ar, a * deg),
                      an::alternate_lift_coefficient(k.ar, a * deg), vlm * a * deg, no_value, no_value, no_value, no_value});
    for (std::size_t i = 0; i < cl.alpha_deg.size(); ++i) {
      if (cl.alpha_deg[i] <= k.alpha_max) rows.push_back({no_value, no_value, no_value, no_value, no_value, cl.alpha_deg[i], cl.value[i], no_value, no_value});
      else if (cl.alpha_deg[i] <= k.alpha_sep + 5.0) rows.push_back({no_value, no_value, no_value, no_value, no_value, no_value, no_value, cl.alpha_deg[i], cl.value[i]});
    }
    audit.figure("fig_" + k.fig_cl,
                 "Figure " + k.fig_cl + ": ring wing C_L, AR = " + k.ar_text +
                     "; data Fletcher 1957 (NACA TN 4117), digitised by DUUC, +-0.01",
                 {"alpha_deg", "strip (3.39)", "lifting line (3.59)", "alternate (Weissinger)", "vortex-ring lattice 6x48",
                  "alpha_meas_deg", "CL measured", "alpha_sep_deg", "CL measured past the peak"},
                 rows,
                 "set xlabel '{/Symbol a} (deg)'\nset ylabel 'C_L'\nset key left top\nset yrange [*:*]\n"
                 "plot data u 1:2 w l dt 3 lw 2 t 'strip theory', '' u 1:3 w l lw 2 t 'lifting line (thesis)', "
                 "'' u 1:4 w l dt 2 lw 2 t 'alternate (Weissinger, McCormick)', '' u 1:5 w l dt 4 t 'vortex-ring lattice (beyond the thesis)', "
                 "'' u 6:7:(0.01) w yerrorbars pt 7 t 'Fletcher 1957 (digitised)', '' u 8:9 w p pt 6 t 'Fletcher, past C_L peak'");

    // C_D: induced part = measured minus its zero-lift value.
    bool small_ok = true;
    double small_worst = 0, prev_err = -1;
    bool worse = true;
    std::vector<std::vector<double>> drows;
    for (double a = a_lo; a <= k.alpha_max + 1e-9; a += 0.25)
      drows.push_back({a, an::lifting_line_induced_drag_coefficient(k.ar, a * deg), no_value, no_value, no_value,
                       lattice.induced_drag_factor * std::pow(vlm * a * deg, 2)});
    for (std::size_t i = 0; i < cd.alpha_deg.size(); ++i) {
      const double a = cd.alpha_deg[i];
      if (a > k.alpha_max) continue;
      const double dcd = cd.value[i] - k.cd0;
      const double ll = an::lifting_line_induced_drag_coefficient(k.ar, a * deg);
      const double cl_meas = interpolate(cl, a);
      const double with_measured_cl = cl_meas * cl_meas * an::induced_drag_factor(k.ar);
      drows.push_back({no_value, no_value, a, dcd, with_measured_cl, no_value});
      const double e = std::abs(ll - dcd);
      if (std::abs(a) <= 5.5) {
        small_worst = std::max(small_worst, e);
        if (e > 0.01) small_ok = false;
      }
      if (a > 1.0) {
        if (e <= prev_err) worse = false;
        prev_err = e;
        if (!(dcd < ll)) measured_below = false;
        if (a > 8.0 && a <= 14.0 && std::isfinite(with_measured_cl)) {
          ratio_with_measured_cl_sum += std::abs(with_measured_cl - dcd) / std::abs(ll - dcd);
          ++ratio_count;
        }
      }
    }
    worst_small_cd = std::max(worst_small_cd, small_worst);
    worse_everywhere = worse_everywhere && worse;
    worse_note += (worse_note.empty() ? "" : "; ") + k.ar_text + (worse ? " yes" : " no");
    audit.claim("F" + k.fig_cd + "/small-alpha", small_ok, small_worst, "walters::annular::lifting_line_induced_drag_coefficient",
                "largest |C_Di(3.60) - (C_D - C_D(0))| over the measured points with |alpha| <= 5.5 deg (the nearest "
                "to +-4 deg; C_D(0) = " + fmt(k.cd0, 4) + " interpolated): " + fmt(small_worst, 3) +
                    " against the reading uncertainty 0.01 of a difference of two C_D readings");
    audit.figure("fig_" + k.fig_cd,
                 "Figure " + k.fig_cd + ": ring wing C_Di, AR = " + k.ar_text +
                     "; data Fletcher 1957 (NACA TN 4117), digitised by DUUC, C_D - C_D(0), +-0.01",
                 {"alpha_deg", "CDi lifting line (3.60)", "alpha_meas_deg", "CD - CD0 measured", "CL_meas^2/(2 pi AR)",
                  "CDi vortex-ring lattice 6x48"},
                 drows,
                 "set xlabel '{/Symbol a} (deg)'\nset ylabel 'C_{D_i}'\nset key left top\n"
                 "plot data u 1:2 w l lw 2 t 'lifting line (thesis)', "
                 "'' u 3:4:(0.01) w yerrorbars pt 7 t 'Fletcher 1957, C_D - C_D(0)', "
                 "'' u 3:5 w p pt 4 t '{C_{L,meas}}^2/(2{/Symbol p}AR), beyond the thesis', "
                 "'' u 1:6 w l dt 4 t 'vortex-ring lattice (beyond the thesis)'");
  }
  audit.claim("S3.2.2/cd/worse", worse_everywhere, no_value, "walters::annular::lifting_line_induced_drag_coefficient",
              "|C_Di error| grows from point to point with alpha (alpha > 1 deg, attached range) at AR = " + worse_note);
  const double mean_ratio = ratio_count ? ratio_with_measured_cl_sum / ratio_count : no_value;
  audit.claim("S3.2.2/cd/viscous", !measured_below, mean_ratio, "walters::annular::induced_drag_factor",
              std::string("the measured C_D - C_D(0) lies ") + (measured_below ? "BELOW" : "not always below") +
                  " the lifting-line C_Di at every alpha > 1 deg, whereas viscous drag growth would add drag; "
                  "C_L,meas^2/(2 pi AR) leaves on average " + pct(mean_ratio) +
                  " of the lifting-line error at 8-14 deg: the excess comes mostly from the over-predicted lift");

  // Validity range.
  {
    bool attached = true;
    std::string note, cd_note;
    for (const Case& k : cases)
      if (k.ar >= 0.75) {
        attached = attached && k.alpha_max > 8.0;
        note += (note.empty() ? "" : ", ") + k.ar_text + ": " + fmt(k.alpha_max, 4);
        const Series& cd = cd_data.at(k.ar);
        for (std::size_t i = 0; i < cd.alpha_deg.size(); ++i)
          if (cd.alpha_deg[i] > 8.0 && cd.alpha_deg[i] < 11.0)
            cd_note += (cd_note.empty() ? "" : ", ") + fmt(an::lifting_line_induced_drag_coefficient(k.ar, cd.alpha_deg[i] * deg) /
                                                               (cd.value[i] - k.cd0), 3) +
                       " (AR " + k.ar_text + ", " + fmt(cd.alpha_deg[i], 3) + " deg)";
      }
    audit.claim("S3.2.2/validity/alpha", attached, no_value, "validation/data/fletcher_1957_cl.tsv",
                "last attached measured point, deg, at AR " + note +
                    ": all above 8 deg, so alpha <= 8 deg is attached flow; but the lifting-line C_Di is already "
                    "a multiple of the measured induced drag just above 8 deg: ratio " + cd_note);
    // Interpolate the measured slope to AR = 0.75.
    const double s23 = cases[1].attached.slope, s1 = cases[2].attached.slope;
    const double s075 = s23 + (s1 - s23) * (0.75 - 2.0 / 3) / (1.0 - 2.0 / 3);
    const double e075 = an::lifting_line_lift_curve_slope(0.75) / s075 - 1;
    std::string errs;
    for (std::size_t i = 0; i < cases.size(); ++i) errs += (i ? ", " : "") + pct(ll_err[i]);
    std::string alts;
    for (std::size_t i = 0; i < cases.size(); ++i) alts += (i ? ", " : "") + pct(alt_err[i]);
    std::string first25 = "none";
    for (std::size_t i = 0; i < cases.size(); ++i)
      if (std::abs(ll_err[i]) <= 0.25) {
        first25 = cases[i].ar_text;
        break;
      }
    double worst_alt = 0;
    for (double e : alt_err) worst_alt = std::max(worst_alt, std::abs(e));
    bool falling = true;
    for (std::size_t i = 1; i < ll_err.size(); ++i) falling = falling && ll_err[i] < ll_err[i - 1];
    audit.claim("S3.2.2/validity/AR-trend", falling, ll_err.back(), "walters::annular::lifting_line_lift_curve_slope",
                "relative C_La error of the lifting line at AR = 1/3, 2/3, 1, 1.5, 3: " + errs +
                    (falling ? ", strictly falling" : ", not monotonic"));
    audit.unstated("S3.2.2/validity/AR", ll_err_at_1, "walters::annular::lifting_line_lift_curve_slope",
                   "'adequate' is not quantified. Lifting-line C_La error against the measured slope at AR = 1/3, 2/3, "
                   "1, 1.5, 3: " + errs + " (alternate: " + alts + "); about " + pct(e075) +
                       " at AR = 0.75 (measured slope interpolated). An error bound between " + pct(ll_err[2]) +
                       " (AR = 1) and " + pct(ll_err[1]) + " (AR = 2/3) is what puts the printed boundary between "
                       "the measured aspect ratios; with a 25 % bound the smallest adequate measured AR is " + first25 +
                       ", with the alternate theory every measured AR is within " + pct(worst_alt));
  }

  // Beyond the thesis: the C_La table of every method, and the lattice convergence study.
  audit.figure("annular_cla_table",
               "Ring-wing lift-curve slope (per rad, S = 2rc) by method and measured (Fletcher 1957, digitised)",
               {"AR", "strip (3.39)", "lifting line (3.59)", "alternate (Weissinger)", "vortex-ring lattice 6x48",
                "measured attached range", "measured alpha <= 9 deg", "vortex-ring lattice 6x64 extrapolated"},
               cla_rows,
               "set xlabel 'AR = 2r/c'\nset ylabel 'C_{L{/Symbol a}} (1/rad)'\nset key left top\nset logscale x 2\nset xtics (0.25, 0.5, 1, 2, 4)\nset xrange [0.25:4]\nset yrange [0:11]\n"
               "plot data u 1:2 w lp t 'strip', '' u 1:3 w lp t 'lifting line', '' u 1:4 w lp t 'alternate', "
               "'' u 1:5 w lp t 'vortex-ring lattice', '' u 1:6 w p pt 7 ps 1.5 t 'measured (attached)', "
               "'' u 1:7 w p pt 6 ps 1.5 t 'measured (α ≤ 9°)', '' u 1:8 w l dt 2 t 'lattice, extrapolated'");
  {
    std::vector<std::vector<double>> conv;
    for (int nx : {1, 2, 4, 8}) {
      std::vector<double> row{static_cast<double>(nx)};
      for (int nt : {16, 32, 64}) row.push_back(an::solve_vortex_ring_lattice(1.0, nx, nt).lift_curve_slope);
      conv.push_back(row);
    }
    audit.figure("annular_vlm_convergence",
                 "Vortex-ring lattice, AR = 1: C_La (per rad) against chordwise panels for 16, 32, 64 facets",
                 {"chordwise panels", "16 facets", "32 facets", "64 facets"}, conv,
                 "set xlabel 'chordwise panels N_x'\nset ylabel 'C_{L{/Symbol a}} (1/rad)'\nset logscale x 2\n"
                 "set key right bottom\nplot data u 1:2 w lp t '16', '' u 1:3 w lp t '32', '' u 1:4 w lp t '64'");
  }

  return audit.finish();
}
