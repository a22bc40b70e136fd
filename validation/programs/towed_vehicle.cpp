// Section 5.2.1: the towed vehicle's derived geometry, aerodynamic coefficients, stability and
// control derivatives, spring stiffness k and the matrices A, B, L of Eq. (3.75), recomputed
// from the printed geometry, masses and flight condition.
//
// Inputs: validation/cases/towed.toml (+ the flap moment slope, unstated, chosen in
// towed.toml and towed_inputs.hpp). Printed values: validation/ledger/towed_vehicle.tsv. Every mismatch is
// tried against candidate readings; see docs/errata.md (E-TOWED-*).

#include "audit.hpp"
#include "towed_inputs.hpp"

#include "walters/annular/lifting_line.hpp"
#include "walters/error.hpp"
#include "walters/annular/strip_theory.hpp"
#include "walters/annular/weissinger.hpp"
#include "walters/towed/spring_stiffness.hpp"
#include "walters/towed/towed_state_space.hpp"

#include <cmath>
#include <functional>
#include <numbers>
#include <string>

namespace {

using namespace walters::towed;
using walters::annular::lifting_line_lift_curve_slope;

// Derivatives under a reading of the geometry: the aft area S and the two aspect ratios may be
// replaced by their printed, rounded values; the ring slopes may come from another theory.
TowedAerodynamics reading(const towed_inputs::Inputs& in, double S, double A, double A_F,
                          const std::function<double(double)>& slope) {
  RingWingGeometry g = in.geometry;
  g.c = S / (2.0 * g.R);                                          // area S, slope at A
  const double S_F = 2.0 * g.R_F * g.c_F;
  g.c_F = std::sqrt(S_F / A_F);                                   // keeps S_F, sets A_F
  g.R_F = 0.5 * A_F * g.c_F;
  return stability_derivatives(g, in.flight, slope(A), slope(A_F), towed_inputs::dCm_dxi(),
                               polar_induced_drag_factor(A));
}

struct DerivRow {
  const char* key;
  double StabilityDerivatives::*member;
  bool over_m; // divided by m (else by B)
};

double trunc_to(double v, int decimals) {
  const double s = std::pow(10.0, decimals);
  return std::trunc(v * s) / s;
}

} // namespace

int main(int argc, char** argv) {
  walters::audit::Session audit("towed_vehicle", argc, argv);
  const auto in = towed_inputs::read();
  const auto& body = in.body;
  const double m = body.m, B = body.B;
  auto printed = [&](const std::string& key) {
    return walters::audit::printed_value(*audit.row(key).printed);
  };

  const TowedAerodynamics a = stability_derivatives(in.geometry, in.flight, towed_inputs::dCm_dxi());
  const std::string f_der = "walters::towed::stability_derivatives";

  // --- Derived geometry ---------------------------------------------------------------
  audit.compare("S5.2.1/S_F", a.S_F, f_der, "S_F = 2 R_F c_F = 2 (0.32)(0.25)");
  audit.compare("S5.2.1/A_F", a.A_F, f_der, "A_F = 2 R_F / c_F = 2.56");
  audit.compare("S5.2.1/S", a.S, f_der, "S = 2 R c = 0.416 (printed rounded to 0.42)");
  audit.compare("S5.2.1/A", a.A, f_der, "A = 2 R / c = 2.6");

  // --- Aerodynamic coefficients ---------------------------------------------------------
  const double S_p = printed("S5.2.1/S"), A_p = printed("S5.2.1/A"), AF_p = printed("S5.2.1/A_F");
  const TowedAerodynamics r42 = reading(in, S_p, a.A, a.A_F, [](double x) { return lifting_line_lift_curve_slope(x); });
  const TowedAerodynamics r26 = reading(in, a.S, A_p, AF_p, [](double x) { return lifting_line_lift_curve_slope(x); });
  const TowedAerodynamics rboth = reading(in, S_p, A_p, AF_p, [](double x) { return lifting_line_lift_curve_slope(x); });
  const TowedAerodynamics rstrip = reading(in, a.S, a.A, a.A_F, [](double) { return walters::annular::strip_lift_curve_slope(); });
  const TowedAerodynamics rweis = reading(in, a.S, a.A, a.A_F, [](double x) { return walters::annular::alternate_lift_curve_slope(x); });
  const std::string lab42 = "S = 0.42 (printed, rounded) instead of 2Rc = 0.416";
  const std::string lab26 = "A = A_F = 2.6 (printed, rounded) in the ring slopes and A_c";
  const std::string labboth = "S = 0.42 and A = A_F = 2.6";
  const std::string labstrip = "strip-theory ring slopes pi^2, Eq. (3.39)";
  const std::string labweis = "alternate lifting-line ring slopes (Weissinger)";

  audit.compare("S5.2.1/C_Lv", a.C_Lv, "walters::towed::vehicle_lift_coefficient",
                "L_v / (rho U0^2 S / 2) with S = 2Rc = 0.416");
  audit.explain("S5.2.1/C_Lv", "E-TOWED-S-ROUNDED", lab42, r42.C_Lv);
  audit.compare("S5.2.1/CLa_v", a.slope_vehicle, "walters::towed::vehicle_lift_curve_slope",
                "Eq. (3.59) ring slopes 6.1525 (A = 2.6) + (S_F/S) 6.1165 (A_F = 2.56)");
  audit.unstated("S5.2.1/C_D0", in.flight.C_D0, "validation/cases/towed.toml",
                 "C_D0 = 0.02 is listed among the computed quantities but no formula or source is "
                 "given; it is used as an input as printed");
  audit.compare("S5.2.1/C_Dv", a.C_Dv, "walters::towed::vehicle_drag_coefficient",
                "C_D0 + C_Lv^2 / (pi A) with C_Lv = 0.7067");
  audit.explain("S5.2.1/C_Dv", "E-TOWED-S-ROUNDED", lab42 + " (C_Lv = 0.700)", r42.C_Dv);
  audit.tried("S5.2.1/C_Dv", "ring-wing induced drag C_Lv^2 / (2 pi A), Eq. (3.60)",
              in.flight.C_D0 + walters::annular::induced_drag_factor(a.A) * a.C_Lv * a.C_Lv);
  audit.compare("S5.2.1/D_v", a.D_v, "walters::towed::stability_derivatives",
                "rho U0^2 S C_Dv / 2 with S = 0.416, C_Dv = 0.08115");
  audit.explain("S5.2.1/D_v", "E-TOWED-S-ROUNDED", lab42, r42.D_v);

  // --- Derivatives over m or B ----------------------------------------------------------
  const DerivRow rows[] = {
      {"Xu_m", &StabilityDerivatives::X_u, true},      {"Xw_m", &StabilityDerivatives::X_w, true},
      {"Zu_m", &StabilityDerivatives::Z_u, true},      {"Zw_m", &StabilityDerivatives::Z_w, true},
      {"Zd_m", &StabilityDerivatives::Z_delta, true},  {"Mw_B", &StabilityDerivatives::M_w, false},
      {"Mq_B", &StabilityDerivatives::M_q, false},     {"Md_B", &StabilityDerivatives::M_delta, false},
      {"Mn_B", &StabilityDerivatives::M_nu, false},    {"MAw_B", &StabilityDerivatives::M_Aw, false},
      {"MAq_B", &StabilityDerivatives::M_Aq, false},   {"MAd_B", &StabilityDerivatives::M_Adelta, false},
      {"MAn_B", &StabilityDerivatives::M_Anu, false},  {"Me_B", &StabilityDerivatives::M_eta, false},
  };
  for (const auto& row : rows) {
    const std::string key = std::string("S5.2.1/") + row.key;
    const double scale = row.over_m ? 1.0 / m : 1.0 / B;
    const double v = a.d.*row.member * scale;
    audit.compare(key, v, f_der, "Section 3.3.1 formula, exact geometry (S = 0.416, A = 2.6, A_F = 2.56), "
                                 "lifting-line ring slopes; divided by " + std::string(row.over_m ? "m = 50 kg" : "B = 3.2 kg m^2"));
    // Only M_delta/B and M_Adelta/B, printed "3100" (known to +-50), can match under these readings.
    const std::string coarse =
        "matches only because the print '3100' is known to +-50 (trailing zeros are placeholders); under "
        "the same reading the ring-slope derivatives printed to three figures (M_w/B, M_q/B, M_nu/B, "
        "M_Aw/B, M_Aq/B) stay 0.6-1.2 % below their prints, so it does not explain the family";
    audit.tried(key, lab42, r42.d.*row.member * scale, coarse);
    audit.tried(key, lab26, r26.d.*row.member * scale, coarse);
    audit.tried(key, labboth, rboth.d.*row.member * scale, coarse);
    audit.tried(key, labstrip, rstrip.d.*row.member * scale);
    audit.tried(key, labweis, rweis.d.*row.member * scale);
  }
  // Implied aft ring slope of the printed M_Adelta/B, for the erratum note.
  audit.tried("S5.2.1/MAd_B", "aft ring slope 6.2155 /rad (what the printed value implies with S = 0.42; not a theory)",
              0.5 * in.flight.rho * in.flight.u0 * in.flight.u0 * S_p * in.geometry.l * 6.2155 / B,
              "not a reading: 6.2155 is the slope back-solved from this printed value, so it matches by "
              "construction; no theory or stated input gives it");
  {
    const std::string key = "S5.2.1/Xu_m";
    const double rUS = in.flight.rho * in.flight.u0 * S_p;
    // One slip on top of the rounded area the same page uses (E-TOWED-S-ROUNDED): the factor
    // C_Dv dropped. The two-slip readings below also reproduce the print: not unique.
    audit.explain(key, "E-TOWED-XU-CD-DROPPED", "-rho U0 S / m with S = 0.42: the factor C_Dv dropped", -rUS / m);
    audit.tried(key, "-rho U0 S C_D0 with S = 0.42, not divided by m (two slips)", -rUS * in.flight.C_D0);
    audit.tried(key, "-rho U0 S C_Dv / 4 with S = 0.42 (= -D_v / 2U0; a factor 1/4 for 1/m)", -rUS * r42.C_Dv / 4.0);
    audit.tried(key, "-rho U0 S C_Dv / m with S = 0.42", -rUS * r42.C_Dv / m);
    audit.tried(key, "-rho U0 S C_Dv, not divided by m", -rUS * r42.C_Dv);
    audit.tried(key, "-rho U0 S C_D0 / m", -rUS * in.flight.C_D0 / m);
  }
  audit.explain("S5.2.1/Zu_m", "E-TOWED-TRUNCATED", "-2 L_v / (m U0) = -0.588 truncated to two decimals",
                trunc_to(a.d.Z_u / m, 2));
  audit.tried("S5.2.1/Zu_m", "-rho U0 S C_Lv / m with S = 0.416 and the rounded C_Lv = .70",
              -in.flight.rho * in.flight.u0 * a.S * printed("S5.2.1/C_Lv") / m);
  audit.tried("S5.2.1/Me_B", "A_c = 2.6 (printed, rounded)", r26.d.M_eta / B);
  audit.tried("S5.2.1/Me_B", "S_F / S with S = 0.42 and M_eta = q S l (l_F/l)(S_F/S) dC_L/deta at S = 0.416",
              a.d.M_eta * S_p / a.S / B);
  audit.tried("S5.2.1/Me_B", "control slope replaced by the ring slope of Eq. (3.59) at A_F",
              a.d.M_eta / a.control_slope * lifting_line_lift_curve_slope(a.A_F) / B);

  // --- Systematic reading search of the rows not reproduced ------------------
  // Each row recomputed by its Section 3.3.1 formula from named inputs; a derived input (S, S_F,
  // the aspect ratios, C_Lv, C_Dv, the ring and flap slopes) replaced by a reading is used as
  // given, otherwise it is recomputed from the primaries. Decimals: as printed in Section 5.2.1.
  {
    using walters::audit::SearchInput;
    const auto& fl = in.flight;
    const auto& g = in.geometry;
    enum { RHO, U0, S, SF, L, LF, A, AF, SLA, SLF, CL, CD, CS, CD0, MASS, INERTIA, LV, N };
    const std::vector<SearchInput> inputs{
        {"rho", fl.rho, 0},          {"U0", fl.u0, 0},        {"S", a.S, 2},
        {"S_F", a.S_F, 2},           {"l", g.l, 2},           {"l_F", g.l_F, 2},
        {"A", a.A, 1},               {"A_F", a.A_F, 1},       {"aft ring slope", a.slope_aft, std::nullopt},
        {"fore ring slope", a.slope_fore, std::nullopt},       {"C_Lv", a.C_Lv, 2},
        {"C_Dv", a.C_Dv, 3},         {"dC_L/deta", a.control_slope, std::nullopt},
        {"C_D0", fl.C_D0, 2},        {"m", m, 0},             {"B", B, 1},
        {"L_v", fl.L_v, 0}};
    std::vector<double> base;
    for (const auto& i : inputs) base.push_back(i.value);
    // The derived quantities under a reading x (an input that differs from its base is used as given).
    struct Derived {
      double rho, u0, S, S_F, l, l_F, A, A_F, sa, sf, CL, CD, cs, m, B;
    };
    auto derive = [&, base](const std::vector<double>& x) {
      auto pick = [&](int i, double computed) { return x[i] != base[i] ? x[i] : computed; };
      Derived d{};
      d.rho = x[RHO];
      d.u0 = x[U0];
      d.S = x[S];
      d.S_F = x[SF];
      d.l = x[L];
      d.l_F = x[LF];
      d.A = x[A];
      d.A_F = x[AF];
      d.sa = pick(SLA, lifting_line_lift_curve_slope(d.A));
      d.sf = pick(SLF, lifting_line_lift_curve_slope(d.A_F));
      d.CL = pick(CL, walters::towed::vehicle_lift_coefficient(x[LV], d.rho, d.u0, d.S));
      d.CD = pick(CD, walters::towed::vehicle_drag_coefficient(x[CD0], d.CL, polar_induced_drag_factor(d.A)));
      d.cs = pick(CS, walters::towed::control_surface_slope(d.A_F));
      d.m = x[MASS];
      d.B = x[INERTIA];
      return d;
    };
    using Formula = std::function<double(const Derived&)>;
    auto h = [](const Derived& d) { return 0.5 * d.rho * d.u0; };
    auto q = [](const Derived& d) { return 0.5 * d.rho * d.u0 * d.u0; };
    auto rF = [](const Derived& d) { return d.l_F / d.l; };
    auto sF = [](const Derived& d) { return d.S_F / d.S; };
    const std::vector<std::pair<std::string, Formula>> formulas{
        {"S5.2.1/Xu_m", [](const Derived& d) { return -d.rho * d.u0 * d.S * d.CD / d.m; }},
        {"S5.2.1/Mw_B", [&](const Derived& d) { return -h(d) * d.S * d.l * (d.sa - rF(d) * sF(d) * d.sf) / d.B; }},
        {"S5.2.1/Mq_B", [&](const Derived& d) { return -h(d) * d.S * d.l * d.l * (d.sa + rF(d) * rF(d) * sF(d) * d.sf) / d.B; }},
        {"S5.2.1/Md_B", [&](const Derived& d) { return q(d) * d.S * d.l * d.sa / d.B; }},
        {"S5.2.1/Mn_B", [&](const Derived& d) { return h(d) * d.S * d.l * d.l * d.sa / d.B; }},
        {"S5.2.1/MAw_B", [&](const Derived& d) { return -h(d) * d.S * d.l * d.sa / d.B; }},
        {"S5.2.1/MAq_B", [&](const Derived& d) { return -h(d) * d.S * d.l * d.l * d.sa / d.B; }},
        {"S5.2.1/MAd_B", [&](const Derived& d) { return q(d) * d.S * d.l * d.sa / d.B; }},
        {"S5.2.1/MAn_B", [&](const Derived& d) { return h(d) * d.S * d.l * d.l * d.sa / d.B; }},
        {"S5.2.1/Me_B", [&](const Derived& d) { return q(d) * d.S * d.l * rF(d) * sF(d) * d.cs / d.B; }}};
    for (const auto& entry : formulas) {
      const auto& key = entry.first;
      const auto& formula = entry.second;
      const bool coarse_print = key == "S5.2.1/Md_B" || key == "S5.2.1/MAd_B";
      const bool xu = key == "S5.2.1/Xu_m";
      audit.search(
          key, inputs, [&](const std::vector<double>& x) { return formula(derive(x)); },
          [&](const walters::audit::SearchHit& h, const walters::audit::SearchResult& r) {
            if (xu && h.label.find("C_Dv dropped") != std::string::npos && h.label.find("S rounded") != std::string::npos)
              return std::string("the accepted explanation (E-TOWED-XU-CD-DROPPED), found again by the search");
            return (coarse_print ? std::string("the print '3100' is known to +-50 only, and the readings that "
                                               "match it leave the three-figure siblings unexplained; ")
                                 : std::string()) +
                   walters::audit::chance_statement(h, r);
          });
    }
  }

  // --- Reading search over the intermediates, the rows together ------------------------
  // The Section 3.3.1 computation as a hand calculation writes it down: the printed geometry,
  // 2A/pi and the ring slope of Eq. (3.59) for each ring, the dynamic pressure, the vehicle
  // coefficients and every derivative; the thesis prints S, S_F, A, A_F, C_Lv and C_Dv.
  {
    using walters::audit::Q;
    using walters::audit::Trace;
    const auto& fl = in.flight;
    const auto& g = in.geometry;
    const double pi = std::numbers::pi;
    // The printed texts, looked up once (the computation runs for every reading).
    const auto pS = audit.row("S5.2.1/S").printed, pSF = audit.row("S5.2.1/S_F").printed,
               pA = audit.row("S5.2.1/A").printed, pAF = audit.row("S5.2.1/A_F").printed,
               pCL = audit.row("S5.2.1/C_Lv").printed, pCD = audit.row("S5.2.1/C_Dv").printed;
    const walters::audit::TracedComputation computation = [&](Trace& t) {
      const Q rho = t.input("rho", fl.rho), U0 = t.input("U0", fl.u0), Lv = t.input("L_v", fl.L_v),
              CD0 = t.input("C_D0", fl.C_D0), R = t.input("R", g.R), c = t.input("c", g.c),
              RF = t.input("R_F", g.R_F), cF = t.input("c_F", g.c_F), l = t.input("l", g.l),
              lF = t.input("l_F", g.l_F), mm = t.input("m", m), BB = t.input("B", B);
      const Q S = t.node("S", 2.0 * R * c, {R, c}, pS);
      const Q SF = t.node("S_F", 2.0 * RF * cF, {RF, cF}, pSF);
      const Q A = t.node("A", 2.0 * R / c, {R, c}, pA);
      const Q AF = t.node("A_F", 2.0 * RF / cF, {RF, cF}, pAF);
      const Q k = t.node("2A/pi", 2.0 * A / pi, {A}, std::nullopt, "aft ring");
      const Q sa = t.node("C_La (3.59)", pi * pi * k / (1.0 + k), {k}, std::nullopt, "aft ring");
      const Q kF = t.node("2A/pi", 2.0 * AF / pi, {AF}, std::nullopt, "fore ring");
      const Q sf = t.node("C_La (3.59)", pi * pi * kF / (1.0 + kF), {kF}, std::nullopt, "fore ring");
      const Q q = t.node("q = rho U0^2/2", 0.5 * rho * U0 * U0, {rho, U0});
      const Q h = t.node("rho U0/2", 0.5 * rho * U0, {rho, U0});
      const Q sF = t.node("S_F/S", SF / S, {SF, S});
      const Q rF = t.node("l_F/l", lF / l, {lF, l});
      const Q CL = t.node("C_Lv", Lv / (q * S), {Lv, q, S}, pCL);
      const Q CLa = t.node("CLa_v", sa + sF * sf, {sa, sF, sf});
      const Q K = t.node("1/(pi A)", 1.0 / (pi * A), {A});
      const Q CD = t.node("C_Dv", CD0 + K * CL * CL, {CD0, K, CL}, pCD);
      const Q dCD = t.node("dC_D/dalpha", 2.0 * K * CL * CLa, {K, CL, CLa});
      const Q Dv = t.node("D_v", q * S * CD, {q, S, CD});
      const Q cs = t.node("dC_L/deta", 2.0 * pi * AF / (2.0 + AF), {AF});
      const Q hS = t.node("rho U0 S/2", h * S, {h, S});
      const Q hSl = t.node("rho U0 S l/2", hS * l, {hS, l});
      const Q hSll = t.node("rho U0 S l^2/2", hSl * l, {hSl, l});
      const Q qSl = t.node("q S l", q * S * l, {q, S, l});
      return std::vector<Q>{
          SF, AF, S, A, CL, CLa, CD, Dv,
          t.node("X_u/m", -2.0 * hS * CD / mm, {hS, CD, mm}),
          t.node("X_w/m", hS * (CL - dCD) / mm, {hS, CL, dCD, mm}),
          t.node("Z_u/m", -2.0 * hS * CL / mm, {hS, CL, mm}),
          t.node("Z_w/m", -hS * (CLa + CD) / mm, {hS, CLa, CD, mm}),
          t.node("Z_delta/m", q * S * sa / mm, {q, S, sa, mm}),
          t.node("M_w/B", -hSl * (sa - rF * sF * sf) / BB, {hSl, sa, rF, sF, sf, BB}),
          t.node("M_q/B", -hSll * (sa + rF * rF * sF * sf) / BB, {hSll, sa, rF, sF, sf, BB}),
          t.node("M_delta/B", qSl * sa / BB, {qSl, sa, BB}),
          t.node("M_nu/B", hSll * sa / BB, {hSll, sa, BB}),
          t.node("M_Aw/B", -hSl * sa / BB, {hSl, sa, BB}),
          t.node("M_Aq/B", -hSll * sa / BB, {hSll, sa, BB}),
          t.node("M_Adelta/B", qSl * sa / BB, {qSl, sa, BB}),
          t.node("M_Anu/B", hSll * sa / BB, {hSll, sa, BB}),
          t.node("M_eta/B", qSl * rF * sF * cs / BB, {qSl, rF, sF, cs, BB})};
    };
    std::vector<std::string> keys;
    for (const char* k : {"S_F", "A_F", "S", "A", "C_Lv", "CLa_v", "C_Dv", "D_v"}) keys.push_back(std::string("S5.2.1/") + k);
    for (const auto& row : rows) keys.push_back(std::string("S5.2.1/") + row.key);
    audit.trace_search(keys, computation, walters::audit::JointPolicy{"E-TOWED-RING-SLOPE-ROUNDED"});
    audit.recall(keys, computation, 45, 20261);
  }

  const double Mxi_B = a.d.M_xi / B;
  audit.unstated("S5.2.1/Mx_B", Mxi_B, f_der,
                 "dC_M/dxi is not stated; thin-aerofoil plain flap, E = 0.25: dC_M/dxi = -0.6495 /rad, "
                 "M_xi = -q S l dC_M/dxi. The printed 329 would need dC_M/dxi = -0.666 (S = 0.416) or "
                 "-0.660 (S = 0.42), a flap of about 26 % chord");
  audit.unstated("S5.2.1/MAx_B", a.d.M_Axi / B, f_der, "M_Axi = -M_xi; same unstated dC_M/dxi");

  // --- Spring stiffness ----------------------------------------------------------------
  const SteadyFlight sf{in.flight.u0, in.flight.L_v, a.D_v};
  {
    const std::string key = "S5.2.1/k";
    const auto lam = short_period_eigenvalue(rigid_body_matrix(body, sf, a.d));
    // The thesis says the procedure behind k is not detailed: a reconstruction of an unstated
    // procedure, so the row is unstated-input (the reconstruction is the matching variant).
    audit.unstated(key, spring_stiffness(lam.imag(), body.B_A), "walters::towed::spring_stiffness",
                   "procedure not stated; reconstructed as k = omega_d^2 B_A, omega_d = " +
                       walters::format_value(lam.imag()) +
                       " rad/s the damped short-period frequency of the rigid (u, w, theta, q) model "
                       "from the computed derivatives");
    // The same procedure on the printed derivatives.
    StabilityDerivatives p;
    p.X_u = printed("S5.2.1/Xu_m") * m;
    p.X_w = printed("S5.2.1/Xw_m") * m;
    p.Z_u = printed("S5.2.1/Zu_m") * m;
    p.Z_w = printed("S5.2.1/Zw_m") * m;
    p.M_w = printed("S5.2.1/Mw_B") * B;
    p.M_q = printed("S5.2.1/Mq_B") * B;
    const SteadyFlight pf{in.flight.u0, in.flight.L_v, printed("S5.2.1/D_v")};
    const auto lp = short_period_eigenvalue(rigid_body_matrix(body, pf, p));
    const double wd_rounded = std::round(lp.imag() * 10.0) / 10.0; // three significant figures
    audit.tried(key, "reconstruction: printed derivatives, omega_d = " + walters::format_value(lp.imag()) +
                         " rounded to 41.4 rad/s before squaring",
                spring_stiffness(wd_rounded, body.B_A));
    audit.tried(key, "printed derivatives, omega_d unrounded", spring_stiffness(lp.imag(), body.B_A));
    audit.tried(key, "printed derivatives, undamped omega_n = |lambda|", spring_stiffness(std::abs(lp), body.B_A));
    audit.tried(key, "computed derivatives, undamped omega_n = |lambda|", spring_stiffness(std::abs(lam), body.B_A));
    // Two-state short-period approximation on the printed derivatives.
    const double zw = p.Z_w / m, mq = p.M_q / B, mw = p.M_w / B;
    const double wn2 = zw * mq - in.flight.u0 * mw, sig = 0.5 * (zw + mq);
    audit.tried(key, "printed derivatives, two-state short period, omega_d", (wn2 - sig * sig) * body.B_A);
    audit.tried(key, "printed derivatives, two-state short period, omega_n", wn2 * body.B_A);
  }

  // --- A, B, L entry by entry ----------------------------------------------------------
  const double k = in.k_nominal;
  const StateSpace s = towed_state_space(body, sf, a.d, k);
  StabilityDerivatives p;
  for (const auto& row : rows) {
    const double v = printed(std::string("S5.2.1/") + row.key);
    p.*row.member = v * (row.over_m ? m : B);
  }
  p.M_xi = printed("S5.2.1/Mx_B") * B;
  p.M_Axi = printed("S5.2.1/MAx_B") * B;
  const SteadyFlight pf{in.flight.u0, in.flight.L_v, printed("S5.2.1/D_v")};
  const StateSpace ps = towed_state_space(body, pf, p, k);
  const std::string f_ss = "walters::towed::towed_state_space";
  const std::string from_printed = "Eq. (3.75) assembled from the printed derivatives, D_v = 168, k = 2742";
  const std::string note = "Eq. (3.75) from the computed derivatives (exact geometry), k = 2742 N m";
  auto guard = [](const std::string&) { return 0.0; }; // ties are recorded as ties (Session::compare)
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      const std::string key = "S5.2.1/A/" + std::to_string(i + 1) + std::to_string(j + 1);
      audit.compare(key, s.A(i, j), f_ss, note, guard(key));
      if (i == 5) {
        const double shifted = j < 5 ? ps.A(5, j + 1) : 0.0;
        if (j == 0)
          audit.explain(key, "E-TOWED-A-ROW6-SHIFT", "row 6 printed one column left, a62 = " +
                                                         walters::format_value(ps.A(5, 1)) + " with the decimal point moved two places",
                        shifted / 100.0);
        audit.explain(key, "E-TOWED-A-ROW6-SHIFT", "row 6 printed one column left: entry holds a6," +
                                                       std::to_string(j + 2) + " from the printed derivatives",
                      shifted);
      }
      audit.explain(key, "E-TOWED-FROM-PRINTED", from_printed, ps.A(i, j));
      if (i == 5 && j == 4)
        audit.tried(key, "printed a65 formula without k, from the printed derivatives",
                    ps.A(5, 4) + B * k / ((B - net_aft_inertia(body)) * body.B_A));
    }
  for (int i = 0; i < 6; ++i) {
    const std::string k1 = "S5.2.1/B/" + std::to_string(i + 1) + "1";
    audit.compare(k1, s.B(i, 0), f_ss, note, guard(k1));
    audit.explain(k1, "E-TOWED-FROM-PRINTED", from_printed, ps.B(i, 0));
    const std::string k2 = "S5.2.1/B/" + std::to_string(i + 1) + "2";
    if (s.B(i, 1) == 0.0) {
      audit.compare(k2, s.B(i, 1), f_ss, note, guard(k2));
    } else {
      audit.unstated(k2, s.B(i, 1), f_ss,
                     "depends on the unstated dC_M/dxi (chosen -0.6495 /rad, thin-aerofoil flap E = 0.25)");
      audit.tried(k2, "from the printed derivatives (M_xi/B = +329, M_Axi/B = -329)", ps.B(i, 1));
      audit.tried(k2, "from the printed derivatives with the sign of xi reversed", -ps.B(i, 1));
    }
  }
  {
    // Sign of the printed xi column against Eq. (3.75) from the printed M_xi/B and M_Axi/B. Both
    // senses of xi were weighed: reversing xi reverses the column and both derivatives together,
    // so no sense makes the printed column agree with the printed derivatives.
    int agree = 0, nonzero = 0;
    for (int i = 0; i < 6; ++i) {
      const double from_printed = ps.B(i, 1);
      if (from_printed == 0.0) continue;
      ++nonzero;
      agree += (printed("S5.2.1/B/" + std::to_string(i + 1) + "2") > 0) == (from_printed > 0) ? 1 : 0;
    }
    audit.claim("S5.2.1/B/xi-sign", agree == nonzero, agree, f_ss,
                std::to_string(agree) + " of the " + std::to_string(nonzero) +
                    " non-zero entries of the printed xi column have the sign Eq. (3.75) gives from the printed "
                    "M_xi/B = +329, M_Axi/B = -329; reversing the sense of xi reverses the column and both "
                    "derivatives together, so neither sense reconciles them");
  }
  for (int i = 0; i < 6; ++i) {
    const std::string key = "S5.2.1/L/" + std::to_string(i + 1);
    audit.compare(key, s.L(i), f_ss, "l2 = Z_w/m, l4 = M_w/B from the computed derivatives", guard(key));
    audit.explain(key, "E-TOWED-FROM-PRINTED", from_printed, ps.L(i));
  }
  return audit.finish();
}
