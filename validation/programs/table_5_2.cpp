// Table 5.2: force and moment of each Magneplane surface at 1 deg, lumped simulation model
// against the individual surfaces (Section 5.1.1).
//
// Inputs: validation/data/table_5_2_inputs.tsv (the text's parameters) and the recomputed
// Table 5.1 surfaces. The primary "thesis" values use this project's corrected Table 5.1
// (areas from the chords, slopes from Eq. (3.1); see E-T5.1-*) and the roll arm
// l2 = (y0/s) s in feet. Each mismatch is tried against the readings listed below.

#include "audit.hpp"
#include "magneplane_surfaces.hpp"
#include "tsv.hpp"

#include "walters/aero/lifting_line.hpp"
#include "walters/aero/rectangular_lifting_line.hpp"
#include "walters/maglev/surface_comparison.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <map>
#include <sstream>
#include <string>

namespace {

struct Candidate {
  std::string label;
  double value;
  std::string erratum; // empty: a reading tried that is not adopted as an explanation
};

std::string fmt(double v) { return walters::audit::format_number(v, 4); }

void examine(walters::audit::Session& audit, const std::string& key, double computed,
             const std::string& function, const std::string& note,
             const std::vector<Candidate>& candidates) {
  auto& record = audit.compare(key, computed, function, note);
  const double printed = walters::audit::printed_value(*record.row.printed);
  // A later candidate that reproduces the print as well is the same explanation again (the same
  // erratum, or the same value because printed and recomputed Table 5.1 entries coincide for
  // this surface): recorded with that reason, so that the row lists one explanation.
  const Candidate* first = nullptr; // the explanation: the first matching erratum candidate, else the first match
  auto matches = [&](const Candidate& c) { return std::abs(c.value - printed) <= record.tolerance.value_or(0.0); };
  for (const auto& c : candidates)
    if (matches(c) && !c.erratum.empty()) { first = &c; break; }
  if (!first)
    for (const auto& c : candidates)
      if (matches(c)) { first = &c; break; }
  for (const auto& c : candidates) {
    if (first && &c != first && matches(c)) {
      audit.tried(key, c.label, c.value,
                  "the same explanation as '" + first->label + "'" +
                      (c.erratum == first->erratum && !c.erratum.empty() ? " (" + c.erratum + "), differing only by its rounding"
                                                                         : ": the two readings coincide for this surface (" +
                                                                               fmt(c.value) + " against " + fmt(first->value) + ")"));
      continue;
    }
    if (c.erratum.empty()) audit.tried(key, c.label, c.value);
    else audit.explain(key, c.erratum, c.label, c.value);
  }
}

} // namespace

int main(int argc, char** argv) {
  walters::audit::Session audit("table_5_2", argc, argv);
  const walters::data::Table in(WALTERS_VALIDATION_DATA_DIR "/table_5_2_inputs.tsv");
  std::map<std::string, double> p;
  for (std::size_t i = 0; i < in.size(); ++i) p[in.text(i, "parameter")] = in.number(i, "value");

  std::map<int, walters::audit::MagneplaneSurface> surface;
  for (const auto& s : walters::audit::magneplane_surfaces()) surface[s.n] = s;

  // Table 5.1 as printed, for the readings that test whether the thesis used it.
  const std::map<int, double> printed_area{{1, 88.9}, {2, 31.5}, {3, 31.5}, {4, 97.5}, {6, 72.25}};
  const std::map<int, double> printed_slope{{1, 2.64}, {2, 2.36}, {3, 2.36}, {4, 1.48}, {6, 2.65}};

  const walters::maglev::LumpedAeroModel sim{p.at("rho"), p.at("u0"),  p.at("S_w"),
                                             p.at("l_w"), p.at("l_wr"), p.at("CLa_sim")};
  const double alpha = p.at("alpha");
  const double l1 = p.at("l1");
  // y0/s of the FPHS/FSHS: Eq. (3.9) with four stations at the reflected AR (Table 5.1
  // prints .437); the printed value itself enters only the unit-slip reading below.
  const double y0_over_s = walters::aero::spanwise_lift_location(
      walters::aero::rectangular_wing_coefficients(surface.at(2).aspect_ratio, alpha));
  const double y0_over_s_printed = p.at("fphs_y0_over_s");
  const std::string f_sim = "walters::maglev::lumped_surface_contribution";
  const std::string f_real = "walters::maglev::surface_contribution";
  auto truncated = [](double v) { return std::trunc(v); };

  for (int n : {1, 2, 3, 4, 6}) {
    const std::string k = "T5.2/a" + std::to_string(n) + "/";
    const auto& s = surface.at(n);
    const int roll_sign = n == 2 ? 1 : n == 3 ? -1 : 0;
    const double l2 = y0_over_s * s.span; // ft, from the wing root

    // Simulation model.
    const auto lumped = walters::maglev::lumped_surface_contribution(sim, n, alpha);
    std::vector<Candidate> sim_force_candidates{
        {"value truncated to the printed digits instead of rounded", truncated(lumped.force * 10) / 10, ""},
        {"value truncated to an integer", truncated(lumped.force), "E-T5.2-TRUNCATION"}};
    if (n == 4)
      sim_force_candidates.push_back(
          {"digit 6 of 106.4 misprinted as 9 (the alpha_4 share is 1/4, as for alpha_2)",
           lumped.force + 3.0, "E-T5.2-A4-SIM-FORCE"});
    if (n == 6) {
      const auto half = walters::maglev::lumped_surface_contribution(sim, 2, alpha);
      sim_force_candidates.push_back(
          {"alpha_6 share 1/4 (as for alpha_2) instead of the 1/2 of alpha_z = (a2 + a3 + 2 a6)/4",
           half.force, "E-T5.2-A6-SIM-FORCE"});
    }
    examine(audit, k + "sim/force", lumped.force, f_sim,
            "q S_w C_La alpha times the alpha_n share of alpha_z or alpha_y in the printed inverse mixing",
            sim_force_candidates);
    std::vector<Candidate> sim_moment_candidates{
        {"value truncated to the printed digits", truncated(lumped.moment), "E-T5.2-TRUNCATION"}};
    if (n == 2 || n == 3) {
      const auto pitch_only = walters::maglev::lumped_surface_contribution(
          {sim.density, sim.speed, sim.area, sim.lever, 0.0, sim.lift_slope}, n, alpha);
      const double roll_part = lumped.moment - pitch_only.moment;
      sim_moment_candidates.push_back({"pitch part truncated plus roll part", truncated(pitch_only.moment) + roll_part, ""});
      sim_moment_candidates.push_back({"l_wr = 1 m = 3.2808 ft", pitch_only.moment + roll_part * 3.2808 / sim.roll_lever, ""});
      sim_moment_candidates.push_back({"alpha = 1 deg exactly (0.017453 rad)", lumped.moment * (std::numbers::pi / 180.0) / alpha, ""});
    }
    examine(audit, k + "sim/moment", lumped.moment, f_sim,
            "q S_w C_La alpha (l_w x share of alpha_p or alpha_ya + l_wr x share of alpha_ro)",
            sim_moment_candidates);
    if (n == 2) {
      // Systematic search: moment = F_p l_w + F_r l_wr with the pitch-share force
      // F_p = k/4 (printed 106.4 lb) and the roll-share force F_r = k/2 (printed 212 lb),
      // k = q S_w C_La alpha; a reading of F_p or F_r is used as given.
      const double kq = 0.5 * sim.density * sim.speed * sim.speed * sim.area * sim.lift_slope * alpha;
      const std::vector<double> base{sim.density, sim.speed, sim.area, sim.lift_slope, alpha,
                                     sim.lever,   sim.roll_lever, kq / 4.0, kq / 2.0};
      audit.search(k + "sim/moment",
                   {{"rho", sim.density, 4}, {"u0", sim.speed, 1}, {"S_w", sim.area, 2}, {"C_La", sim.lift_slope, 0},
                    {"alpha", alpha, 3, true}, {"l_w", sim.lever, 2}, {"l_wr", sim.roll_lever, 2},
                    {"F_p = k/4", kq / 4.0, 1}, {"F_r = k/2", kq / 2.0, 0}},
                   [base](const std::vector<double>& x) {
                     const double kk = 0.5 * x[0] * x[1] * x[1] * x[2] * x[3] * x[4];
                     const double fp = x[7] != base[7] ? x[7] : kk / 4.0;
                     const double fr = x[8] != base[8] ? x[8] : kk / 2.0;
                     return fp * x[5] + fr * x[6];
                   });
    }

    // Individual surfaces. Primary: corrected Table 5.1, l2 in feet.
    auto real = [&](double area, double slope, double roll_lever) {
      return walters::maglev::surface_contribution(sim.density, sim.speed, area, slope, l1,
                                                   roll_lever, roll_sign, alpha);
    };
    const auto corrected = real(s.area, s.lift_slope, l2);
    const auto as_printed = real(printed_area.at(n), printed_slope.at(n), l2);
    const auto printed_slope_true_area = real(s.area, printed_slope.at(n), l2);
    std::vector<Candidate> force_candidates{
        {"Table 5.1 as printed (S and C_La)", as_printed.force,
         n == 4 ? "E-T5.1-CLA-SWAP" : ""},
        {"printed C_La with the area from the chords, truncated",
         truncated(printed_slope_true_area.force), n == 1 ? "E-T5.2-TRUNCATION" : ""},
        {"printed C_La with the area from the chords", printed_slope_true_area.force, ""}};
    if (n == 6) {
      force_candidates.push_back({"C_La rounded to 1.4833 before multiplying", real(s.area, 1.4833, l2).force, "E-T5.2-INTERMEDIATE-ROUNDING"});
      force_candidates.push_back({"alpha = 1 deg exactly (0.017453 rad)", corrected.force * (std::numbers::pi / 180.0) / alpha, ""});
      force_candidates.push_back({"dynamic pressure rounded to 290.7", corrected.force * 290.7 / (0.5 * sim.density * sim.speed * sim.speed), ""});
    }
    examine(audit, k + "thesis/force", corrected.force, f_real,
            "q S C_La alpha with S and C_La of the corrected Table 5.1 (S = " +
                fmt(s.area) + " ft^2, C_La = " + fmt(s.lift_slope) + ")",
            force_candidates);

    std::vector<Candidate> moment_candidates{
        {"Table 5.1 as printed (S and C_La)", as_printed.moment, ""}};
    if (roll_sign != 0) {
      const auto slip = real(printed_area.at(n), printed_slope.at(n), y0_over_s_printed);
      moment_candidates.push_back({"roll arm l2 = y0/s = 0.437 used as a length in ft (Table 5.1 as printed)",
                                   slip.moment, roll_sign > 0 ? "E-T5.2-L2-UNITS" : ""});
      moment_candidates.push_back({"the same, truncated", truncated(slip.moment), "E-T5.2-L2-UNITS"});
    }
    if (n == 6)
      moment_candidates.push_back({"force with the printed AHS slope 2.65 (not the 1.483 of its force row) times l1",
                                   real(s.area, printed_slope.at(n), l2).moment, "E-T5.2-A6-MOMENT-SLOPE"});
    if (n == 4)
      moment_candidates.push_back({"force with the printed C_La = 1.48, rounded to 0.1 lb as printed, times l1",
                                   std::round(as_printed.force * 10.0) / 10.0 * l1, "E-T5.1-CLA-SWAP"});
    examine(audit, k + "thesis/moment", corrected.moment, f_real,
            roll_sign == 0 ? "force times l1 = 50 ft"
                           : "half the force at l1 = 50 ft, half at the roll arm l2 = (y0/s) s = " +
                                 fmt(l2) + " ft",
            moment_candidates);
  }
  // Reading search over the intermediates of the simulation model, the ten rows together: the
  // dynamic pressure, k = q S_w C_La alpha, each surface's force share (k/4 or k/2), its pitch
  // part (force x l_w) and roll part (k/2 x l_wr), as a hand calculation writes them down.
  {
    using walters::audit::Q;
    using walters::audit::Trace;
    struct Shares {
      int n;
      double force, pitch, roll; // shares of k: the printed inverse mixing of Section 5.1.1
    };
    std::vector<Shares> shares;
    std::vector<std::string> scopes, keys;
    for (int n : {1, 2, 3, 4, 6}) {
      const auto one = walters::maglev::lumped_surface_contribution({1.0, 1.0, 1.0, 1.0, 0.0, 1.0}, n, 2.0);
      const auto roll = walters::maglev::lumped_surface_contribution({1.0, 1.0, 1.0, 0.0, 1.0, 1.0}, n, 2.0);
      shares.push_back({n, one.force, one.moment, roll.moment}); // q = 1/2, k = 1 at these inputs
      scopes.push_back("alpha_" + std::to_string(n));
      keys.push_back("T5.2/a" + std::to_string(n) + "/sim/force");
      keys.push_back("T5.2/a" + std::to_string(n) + "/sim/moment");
    }
    const walters::audit::TracedComputation computation = [&](Trace& t) {
      const Q rho = t.input("rho", sim.density), u0 = t.input("u0", sim.speed), Sw = t.input("S_w", sim.area),
              CLa = t.input("C_La", sim.lift_slope), al = t.input("alpha", alpha, std::nullopt, true),
              lw = t.input("l_w", sim.lever), lwr = t.input("l_wr", sim.roll_lever);
      const Q q = t.node("q = rho u0^2/2", 0.5 * rho * u0 * u0, {rho, u0});
      const Q k = t.node("k = q S_w C_La alpha", q * Sw * CLa * al, {q, Sw, CLa, al});
      std::vector<Q> out;
      for (std::size_t i = 0; i < shares.size(); ++i) {
        const auto& s = shares[i];
        const char* scope = scopes[i].c_str();
        const Q F = t.node(std::abs(s.force) == 0.25 ? "force k/4" : "force k/2", k * s.force, {k}, std::nullopt, scope);
        const Q Mp = t.node("pitch part", (s.pitch / s.force) * F * lw, {F, lw}, std::nullopt, scope);
        const Q Fr = t.node("roll-share force k/2", k * s.roll, {k}, std::nullopt, scope);
        const Q Mr = t.node("roll part", Fr * lwr, {Fr, lwr}, std::nullopt, scope);
        out.push_back(F);
        out.push_back(t.node("moment", Mp + Mr, {Mp, Mr}, std::nullopt, scope));
      }
      return out;
    };
    audit.trace_search(keys, computation);
    audit.recall(keys, computation, 45, 52);
  }

  // The conclusion of Section 5.1.1: the simulation's lumped aerodynamics are conservative,
  // i.e. they credit every surface with no more force and moment than it really gives.
  {
    double worst_force = 0.0, worst_moment = 0.0;
    int worst_moment_surface = 0;
    for (int n : {1, 2, 3, 4, 6}) {
      const auto& s = surface.at(n);
      const int roll_sign = n == 2 ? 1 : n == 3 ? -1 : 0;
      const auto lumped = walters::maglev::lumped_surface_contribution(sim, n, alpha);
      const auto real = walters::maglev::surface_contribution(sim.density, sim.speed, s.area, s.lift_slope,
                                                              l1, y0_over_s * s.span, roll_sign, alpha);
      worst_force = std::max(worst_force, std::abs(lumped.force) / std::abs(real.force));
      const double ratio = std::abs(lumped.moment) / std::abs(real.moment);
      if (ratio > worst_moment) { worst_moment = ratio; worst_moment_surface = n; }
    }
    // Impact: the same two claims with Table 5.1 as printed (exchanged slopes,
    // E-T5.1-CLA-SWAP; the FVS area from the rounded AR, E-T5.1-FVS-AREA).
    double worst_force_p = 0.0, worst_moment_p = 0.0;
    for (int n : {1, 2, 3, 4, 6}) {
      const auto& s = surface.at(n);
      const int roll_sign = n == 2 ? 1 : n == 3 ? -1 : 0;
      const auto lumped = walters::maglev::lumped_surface_contribution(sim, n, alpha);
      const auto real = walters::maglev::surface_contribution(sim.density, sim.speed, printed_area.at(n),
                                                              printed_slope.at(n), l1, y0_over_s * s.span,
                                                              roll_sign, alpha);
      worst_force_p = std::max(worst_force_p, std::abs(lumped.force) / std::abs(real.force));
      worst_moment_p = std::max(worst_moment_p, std::abs(lumped.moment) / std::abs(real.moment));
    }
    audit.impact({"E-T5.1-CLA-SWAP", "T5.2/claim/forces-conservative", "largest |simulation force| / |surface force|",
                  worst_force_p, worst_force, (worst_force_p <= 1.0) != (worst_force <= 1.0),
                  "as printed: Table 5.1 slopes and areas as printed; corrected: recomputed Table 5.1"});
    audit.impact({"E-T5.1-CLA-SWAP", "T5.2/claim/moments-conservative", "largest |simulation moment| / |surface moment|",
                  worst_moment_p, worst_moment, (worst_moment_p <= 1.0) != (worst_moment <= 1.0),
                  "as printed: Table 5.1 slopes and areas as printed; corrected: recomputed Table 5.1"});
    {
      const auto& s4 = surface.at(4);
      const auto f = [&](double slope) {
        return walters::maglev::surface_contribution(sim.density, sim.speed, s4.area, slope, l1, 0.0, 0, alpha).force;
      };
      audit.impact({"E-T5.1-CLA-SWAP", "T5.2/a4/thesis/force", "APVS force at 1 deg (lb)", f(printed_slope.at(4)),
                    f(s4.lift_slope), false, "printed slope 1.48 against the corrected 2.649: the force is 1.79 times larger"});
      const auto& s1 = surface.at(1);
      const auto g = [&](double area) {
        return walters::maglev::surface_contribution(sim.density, sim.speed, area, s1.lift_slope, l1, 0.0, 0, alpha).force;
      };
      audit.impact({"E-T5.1-FVS-AREA", "T5.2/a1/thesis/force", "FVS force at 1 deg (lb)", g(printed_area.at(1)),
                    g(s1.area), false, "printed area 88.9 against 88.825 ft^2"});
    }
    audit.claim("T5.2/claim/forces-conservative", worst_force <= 1.0, worst_force,
                "walters::maglev::lumped_surface_contribution",
                "largest ratio |simulation force| / |surface force| over the five rows (corrected Table 5.1): " + fmt(worst_force));
    audit.claim("T5.2/claim/moments-conservative", worst_moment <= 1.0, worst_moment,
                "walters::maglev::lumped_surface_contribution",
                "largest ratio |simulation moment| / |surface moment| = " + fmt(worst_moment) + " at alpha_" +
                    std::to_string(worst_moment_surface) +
                    ": the lumped arm l_w = 164 ft against l1 = 50 ft overstates the moments of the fore horizontal pair");
  }
  return audit.finish();
}
