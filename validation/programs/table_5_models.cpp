// Tables 5.1 and 5.2 regenerated under each aerodynamic model (Section 6.2's lifting-surface
// recommendation), beside the printed and corrected values, and the convergence of every lattice
// the vehicle studies use (the Table 5.1 planforms and the towed body's two rings).
//
// Table 5.1: C_La and y0/s of each surface as printed (ledgers table_5_1, table_5_1_lift_location),
// corrected (Eq. (3.1) from the geometry; y0/s as the lifting line's centroid, Eq. (3.9)), by the
// four-station lifting line and by the vortex lattice (slope, spanwise and chordwise centres of
// pressure). Table 5.2: force and moment at 1 deg, simulation (lumped C_La scaled as the model
// scales it) and surface (the model's slope; roll arm at the model's spanwise centre), as printed
// (ledger table_5_2), corrected (table_5_2.cpp's primary reading), lifting line, lattice.
// The box wing (APVS, ASVS, AHS) is modelled member by member, as Table 5.1 does, and beside it
// as one joined lattice (box_wing_lattice.hpp): its slopes against the members', Table 5.2's
// ratios with them, and its convergence.
// Ledger: validation/ledger/table_5_models.tsv. Pages: derivations/aero_models.md.

#include "aero_model.hpp"
#include "audit.hpp"
#include "box_wing_lattice.hpp"
#include "magneplane_surfaces.hpp"
#include "maglev_slope_models.hpp"
#include "towed_inputs.hpp"
#include "tsv.hpp"

#include "walters/aero/lifting_line.hpp"
#include "walters/aero/rectangular_lifting_line.hpp"
#include "walters/aero/vortex_lattice.hpp"
#include "walters/annular/vortex_ring_lattice.hpp"
#include "walters/maglev/surface_comparison.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace {

namespace cli = walters::cli;
namespace mg = walters::maglev;
const double no_value = std::numeric_limits<double>::quiet_NaN(); // an empty cell

std::string fmt(double v, int digits = 4) { return walters::audit::format_number(v, digits); }

// Printed values of another program's ledger, by key (the print, never typed here).
std::map<std::string, double> printed(const std::string& ledger) {
  const walters::data::Table t(std::string(WALTERS_LEDGER_DIR) + "/" + ledger + ".tsv");
  std::map<std::string, double> out;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (!t.text(i, "printed").empty()) out[t.text(i, "key")] = walters::audit::printed_value(t.text(i, "printed"));
  return out;
}

// The planform lattice, raw, and extrapolated to zero panel size from N and N/2 (the studies' rule).
struct Level {
  int n{};
  double slope{}, y_cp{}, x_cp{};
};
Level raw_level(const cli::Planform& p, int n) {
  const auto pf = walters::aero::unswept_quarter_chord_planform(p.root_chord, p.tip_chord, p.half ? p.span : p.span / 2.0);
  const auto r = walters::aero::vortex_lattice(pf, n, n);
  return {n, r.lift_slope, p.half ? r.spanwise_centre : 0.0, r.chordwise_centre};
}
Level extrapolated(const Level& fine, const Level& coarse) {
  return {fine.n, 2.0 * fine.slope - coarse.slope, 2.0 * fine.y_cp - coarse.y_cp, 2.0 * fine.x_cp - coarse.x_cp};
}
double change(double next, double chosen) { return std::abs(next - chosen) / std::max(std::abs(chosen), 1e-300); }

} // namespace

int main(int argc, char** argv) {
  walters::audit::Session audit("table_5_models", argc, argv);
  using cli::AeroModel;
  const std::array<AeroModel, 3> all{AeroModel::empirical, AeroModel::lifting_line, AeroModel::vortex_lattice};
  const slope_models::Scales sc = slope_models::maglev_slope_scales();
  const auto p51 = printed("table_5_1"), p51y = printed("table_5_1_lift_location"), p52 = printed("table_5_2");

  // ============================================================ the joined box wing (box_wing_lattice.hpp)
  std::map<int, cli::Planform> planform;
  for (const auto& [n, pf] : slope_models::table_5_1_planforms()) planform[n] = pf;
  const auto box_levels = box_lattice::all_levels(box_lattice::from_table_5_1(planform.at(4), planform.at(6)));
  const box_lattice::Level box = box_lattice::extrapolated(box_levels.at(16), box_levels.at(8)),
                           box_previous = box_lattice::extrapolated(box_levels.at(12), box_levels.at(6));
  // ============================================================ Table 5.1 under each model
  std::vector<std::vector<double>> t51;
  double worst_lattice = 0.0, worst_ll = 0.0;
  std::string worst_note;
  for (const auto& [n, pf] : slope_models::table_5_1_planforms()) {
    const cli::PlanformAero& a = sc.surface.at(n);
    t51.push_back({static_cast<double>(n), a.area, a.aspect_ratio, p51.at("T5.1/" + pf.name + "/CLa"), a.slope_eq3_1,
                   a.slope_lifting_line, a.slope_lattice, p51y.at("T5.1/" + pf.name + "/y0s"), a.y0_lifting_line, a.y_cp_lattice,
                   a.x_cp_lattice, n == 6 ? box.heave : n >= 4 ? box.side : no_value, n == 4 || n == 5 ? box.fin_centre : no_value});
    const double d = a.slope_lattice / a.slope_eq3_1 - 1.0;
    if (std::abs(d) > std::abs(worst_lattice)) worst_lattice = d, worst_note = pf.name;
    worst_ll = std::max(worst_ll, std::abs(a.slope_lifting_line / a.slope_lattice - 1.0));
  }
  audit.figure("table_5_1_models",
               "Table 5.1 under each aerodynamic model: C_La (1/rad) and the spanwise centre of the lift y0/s, printed, "
               "corrected (Eq. (3.1); Eq. (3.9) centroid), lifting line (four stations) and vortex lattice; the box wing (rows 4-6) "
               "also as one joined lattice",
               {"n", "S (ft^2)", "AR", "C_La printed", "C_La Eq. (3.1)", "C_La lifting line", "C_La lattice", "y0/s printed",
                "y0/s lifting line", "y_cp/s lattice", "x_cp/c lattice", "C_La joined box lattice", "y_cp/s joined box lattice"},
               t51,
               "set xlabel 'Table 5.1 row n'\nset ylabel 'C_{L{/Symbol a}} (1/rad)'\nset key bottom right\nset xrange [0.5:6.5]\n"
               "plot data u 1:4 w p pt 6 ps 2 t 'printed', '' u 1:5 w p pt 7 t 'Eq. (3.1)', '' u 1:6 w p pt 5 t 'lifting line', "
               "'' u 1:7 w p pt 9 ps 1.5 t 'vortex lattice'");
  audit.unstated("TM/T5.1/lattice-departure", worst_lattice, "walters::cli::planform_aero",
                 "value: largest relative departure of a lattice slope from Eq. (3.1) over the Table 5.1 surfaces (at " + worst_note +
                     "); the lifting line departs from the lattice by up to " + fmt(100.0 * worst_ll, 3) +
                     " %. Lattices 24x24 and 12x12 per half wing, extrapolated; the box-wing members alone, as Table 5.1 "
                     "treats them");

  // ============================================================ Table 5.2 under each model
  const walters::data::Table in(WALTERS_VALIDATION_DATA_DIR "/table_5_2_inputs.tsv");
  std::map<std::string, double> p;
  for (std::size_t i = 0; i < in.size(); ++i) p[in.text(i, "parameter")] = in.number(i, "value");
  std::map<int, walters::audit::MagneplaneSurface> surface;
  for (const auto& s : walters::audit::magneplane_surfaces()) surface[s.n] = s;
  const double alpha = p.at("alpha"), l1 = p.at("l1");
  // Table 5.1's y0/s of the FPHS/FSHS (Eq. (3.9), four stations), as table_5_2.cpp takes it.
  const double y0_table = walters::aero::spanwise_lift_location(
      walters::aero::rectangular_wing_coefficients(surface.at(2).aspect_ratio, alpha));
  std::vector<std::vector<double>> force_rows, moment_rows;
  double worst_ratio[3][2]{};
  for (int n : {1, 2, 3, 4, 6}) {
    const std::string k = "T5.2/a" + std::to_string(n) + "/";
    const int roll_sign = n == 2 ? 1 : n == 3 ? -1 : 0;
    std::vector<double> f{static_cast<double>(n), p52.at(k + "sim/force"), p52.at(k + "thesis/force")};
    std::vector<double> mo{static_cast<double>(n), p52.at(k + "sim/moment"), p52.at(k + "thesis/moment")};
    for (std::size_t m = 0; m < 3; ++m) {
      const mg::LumpedAeroModel sim{p.at("rho"), p.at("u0"), p.at("S_w"), p.at("l_w"), p.at("l_wr"), p.at("CLa_sim") * sc.scale[m]};
      const double y0 = all[m] == AeroModel::vortex_lattice ? sc.surface.at(n).y_cp_lattice : y0_table;
      const auto lumped = mg::lumped_surface_contribution(sim, n, alpha);
      const auto real = mg::surface_contribution(sim.density, sim.speed, surface.at(n).area, sc.surface.at(n).slope(all[m]), l1,
                                                 y0 * surface.at(n).span, roll_sign, alpha);
      f.insert(f.end(), {lumped.force, real.force});
      mo.insert(mo.end(), {lumped.moment, real.moment});
      worst_ratio[m][0] = std::max(worst_ratio[m][0], std::abs(lumped.force / real.force));
      worst_ratio[m][1] = std::max(worst_ratio[m][1], std::abs(lumped.moment / real.moment));
    }
    // The joined box's surfaces (rows 4 and 6), beside the lattice's members alone.
    if (n == 4 || n == 6) {
      const mg::LumpedAeroModel sim{p.at("rho"), p.at("u0"), p.at("S_w"), p.at("l_w"), p.at("l_wr"), p.at("CLa_sim") * sc.scale[2]};
      const auto real = mg::surface_contribution(sim.density, sim.speed, surface.at(n).area, n == 4 ? box.side : box.heave, l1,
                                                 (n == 4 ? box.fin_centre : 0.0) * surface.at(n).span, roll_sign, alpha);
      f.push_back(real.force);
      mo.push_back(real.moment);
    } else {
      f.push_back(no_value);
      mo.push_back(no_value);
    }
    force_rows.push_back(f);
    moment_rows.push_back(mo);
  }
  const std::vector<std::string> cols52{"n", "simulation printed", "surface printed", "simulation corrected", "surface corrected",
                                        "simulation lifting line", "surface lifting line", "simulation lattice", "surface lattice",
                                        "surface joined box lattice"};
  const std::string plot52 = "set xlabel 'alpha_n'\nset key top left\nset xrange [0.5:6.5]\n"
                             "plot data u 1:3 w p pt 6 ps 2 t 'surface, printed', '' u 1:5 w p pt 7 t 'surface, corrected', "
                             "'' u 1:7 w p pt 5 t 'surface, lifting line', '' u 1:9 w p pt 9 ps 1.5 t 'surface, lattice', "
                             "'' u 1:4 w lp dt 2 t 'simulation, corrected'";
  audit.figure("table_5_2_models_force",
               "Table 5.2 under each aerodynamic model: force (lb) at alpha_n = 1 deg, lumped simulation and surface", cols52,
               force_rows, "set ylabel 'force (lb)'\n" + plot52);
  audit.figure("table_5_2_models_moment",
               "Table 5.2 under each aerodynamic model: moment (lb ft) at alpha_n = 1 deg, lumped simulation and surface", cols52,
               moment_rows, "set ylabel 'moment (lb ft)'\n" + plot52);
  audit.unstated("TM/T5.2/lattice-moment-ratio", worst_ratio[2][1], "walters::maglev::surface_contribution",
                 "value: largest |simulation moment| / |surface moment| over the Table 5.2 rows with the lattice (lumped C_La x " +
                     fmt(sc.scale[2]) + ", surface slopes and spanwise centres of the lattice); force " + fmt(worst_ratio[2][0]) +
                     ". Corrected (Eq. (3.1)): moment " + fmt(worst_ratio[0][1]) + ", force " + fmt(worst_ratio[0][0]) +
                     "; lifting line: moment " + fmt(worst_ratio[1][1]) + ", force " + fmt(worst_ratio[1][0]));

  {
    std::vector<std::vector<double>> rows;
    for (int n : {4, 5, 6}) {
      const bool fin = n != 6;
      const double alone = fin ? box.side_alone : box.heave_alone, joined = fin ? box.side : box.heave;
      rows.push_back({static_cast<double>(n), sc.surface.at(n).slope_eq3_1, sc.surface.at(n).slope_lattice, alone, joined,
                      joined / alone, fin ? box.fin_centre_alone : no_value, fin ? box.fin_centre : no_value});
    }
    audit.figure("table_5_box_lattice",
                 "The aft box wing as one joined lattice beside its members alone (Table 5.1): C_La (1/rad) of the fins "
                 "(APVS, ASVS: side force, the body a reflection plane) and of the AHS (heave, the fins as end plates); "
                 "lattices 16 x 16 per member extrapolated with 8 x 8",
                 {"n", "C_La Eq. (3.1)", "C_La planar lattice (member)", "C_La member alone", "C_La joined box",
                  "box / member alone", "z_cp/s member alone", "z_cp/s joined box"},
                 rows,
                 "set xlabel 'Table 5.1 row n'\nset ylabel 'C_{L{/Symbol a}} (1/rad)'\nset key bottom right\nset xrange [3.5:6.5]\n"
                 "plot data u 1:2 w p pt 7 t 'Eq. (3.1)', '' u 1:4 w p pt 5 t 'member alone', '' u 1:5 w p pt 9 ps 1.5 t 'joined box'");
  }
  {
    std::vector<std::vector<double>> rows;
    for (int lv : box_lattice::levels) {
      const auto& r = box_levels.at(lv);
      const bool ext = lv >= 8;
      const box_lattice::Level e = ext ? box_lattice::extrapolated(r, box_levels.at(lv / 2)) : r;
      rows.push_back({static_cast<double>(lv), static_cast<double>(r.panels_heave), static_cast<double>(r.panels_side), r.heave,
                      r.side, r.fin_centre, ext ? e.heave : no_value, ext ? e.side : no_value, ext ? e.fin_centre : no_value,
                      ext ? e.heave_alone : no_value, ext ? e.side_alone : no_value});
    }
    audit.figure("aero_convergence_box",
                 "Joined box-wing lattice against the panel count N x N per member: raw, and extrapolated from N and N/2 "
                 "(N = 16 used)",
                 {"N", "panels heave", "panels side", "AHS C_La raw", "fin C_La raw", "fin z_cp/s raw", "AHS C_La extrapolated",
                  "fin C_La extrapolated", "fin z_cp/s extrapolated", "AHS alone extrapolated", "fin alone extrapolated"},
                 rows,
                 "set xlabel 'panels per member N x N'\nset ylabel 'C_{L{/Symbol a}} (1/rad)'\nset key bottom right\n"
                 "plot data u 1:4 w lp t 'AHS raw', '' u 1:7 w lp t 'AHS extrapolated', '' u 1:5 w lp t 'fin raw', "
                 "'' u 1:8 w lp t 'fin extrapolated'");
  }
  const double box_change = std::max({change(box_previous.heave, box.heave), change(box_previous.side, box.side),
                                      change(box_previous.fin_centre, box.fin_centre)});
  audit.finding("TM/convergence/box", box_change < 0.01, box_change, "walters::aero::nonplanar_lattice",
                "largest relative change of the joined box's AHS slope, fin slope or fin centre of pressure (extrapolated) "
                "between N = 12 (with 6) and N = 16 (with 8) per member; converged when under 1 %",
                "the thesis has no lattice; the project states the panel count of every lattice it uses and shows it converged");
  audit.unstated("TM/box/heave-ratio", box.heave / box.heave_alone, "walters::aero::nonplanar_lattice",
                 "value: AHS slope in the joined box over the AHS alone (heave; the fins as end plates, no body): " + fmt(box.heave) +
                     " against " + fmt(box.heave_alone) + " per rad (planar lattice of the member " + fmt(sc.surface.at(6).slope_lattice) +
                     ", Eq. (3.1) " + fmt(sc.surface.at(6).slope_eq3_1) + "); " + std::to_string(box.panels_heave) +
                     " panels, 16 x 16 per member extrapolated with 8 x 8");
  audit.unstated("TM/box/side-ratio", box.side / box.side_alone, "walters::aero::nonplanar_lattice",
                 "value: fin (APVS, ASVS) side slope in the joined box over the fin alone (the body a reflection plane, the "
                 "AHS and its image joining the tips): " + fmt(box.side) + " against " + fmt(box.side_alone) +
                     " per rad (planar lattice of the member " + fmt(sc.surface.at(4).slope_lattice) + ", Eq. (3.1) " +
                     fmt(sc.surface.at(4).slope_eq3_1) + "); fin centre of pressure z_cp/s " + fmt(box.fin_centre) + " against " +
                     fmt(box.fin_centre_alone) + "; " + std::to_string(box.panels_side) + " panels");
  // Section 3.2.1: treating the members separately is conservative, each member's lift being
  // underestimated without the end-plate effect. Holds when no member's slope falls in the box.
  const box_lattice::SideParts parts = box_lattice::side_parts(box_lattice::from_table_5_1(planform.at(4), planform.at(6)), 8);
  audit.claim("S3.2.1/claim/box-members-conservative", box.heave >= box.heave_alone && box.side >= box.side_alone,
              std::min(box.heave / box.heave_alone, box.side / box.side_alone), "walters::aero::nonplanar_lattice",
              "value: smallest ratio of a member's slope in the joined box to the member alone: AHS (heave) " +
                  fmt(box.heave / box.heave_alone) + ", fins (side force, the body a reflection plane) " + fmt(box.side / box.side_alone) +
                  "; without the body the fins' ratio is " + fmt(box.side_free / box.side_free_alone) +
                  ". The AHS gains from the fins as end plates; the fins, " + fmt(planform.at(6).span) +
                  " ft apart side by side, lose: the two fins without the AHS give " + fmt(parts.pair_ratio) +
                  ", one fin with the AHS " + fmt(parts.end_plate_ratio) + " (8 x 8 per member, extrapolated with 4 x 4)");
  {
    // Table 5.2 with the joined box's slopes (rows 4 and 6) and the other rows' lattice slopes.
    const mg::LumpedAeroModel sim{p.at("rho"), p.at("u0"), p.at("S_w"), p.at("l_w"), p.at("l_wr"), p.at("CLa_sim") * sc.scale[2]};
    double worst_box[2]{};
    for (int n : {1, 2, 3, 4, 6}) {
      const int roll_sign = n == 2 ? 1 : n == 3 ? -1 : 0;
      const double slope = n == 4 ? box.side : n == 6 ? box.heave : sc.surface.at(n).slope_lattice;
      const double y0 = n == 4 ? box.fin_centre : sc.surface.at(n).y_cp_lattice;
      const auto lumped = mg::lumped_surface_contribution(sim, n, alpha);
      const auto real = mg::surface_contribution(sim.density, sim.speed, surface.at(n).area, slope, l1, y0 * surface.at(n).span,
                                                 roll_sign, alpha);
      worst_box[0] = std::max(worst_box[0], std::abs(lumped.force / real.force));
      worst_box[1] = std::max(worst_box[1], std::abs(lumped.moment / real.moment));
    }
    // The lumped slope's scale were the box's slopes used (aero_models.cpp re-judges the
    // aerodynamic conclusions with it; the vehicle studies keep the members').
    const double box_scale = box_lattice::with_joined_box(sc, box).scale[2];
    audit.unstated("TM/T5.2/box-moment-ratio", worst_box[1], "walters::maglev::surface_contribution",
                   "value: largest |simulation moment| / |surface moment| over the Table 5.2 rows with the lattice, the box wing's "
                   "rows (4: fin, 6: AHS) from the joined box; force " + fmt(worst_box[0]) + "; members alone: moment " +
                       fmt(worst_ratio[2][1]) + ", force " + fmt(worst_ratio[2][0]) +
                       ". The simulation's lumped C_La keeps the members-alone scale " + fmt(sc.scale[2]) +
                       "; with the joined box's slopes it would be " + fmt(box_scale) + " (not used by the vehicle studies)");
  }

  // ============================================================ convergence: planforms
  // Raw lattices N x N per half wing; the value the studies use at N is the extrapolation from
  // N and N/2; chosen N = 24 (slope_models::planform_levels), next refinement N = 32 (from 16).
  std::vector<std::vector<double>> conv_pf, chosen_pf;
  double worst_pf = 0.0;
  for (const auto& [n, pf] : slope_models::table_5_1_planforms()) {
    if (n == 3 || n == 5) continue; // the same planforms as rows 2 and 4
    std::map<int, Level> raw;
    for (int lv : {4, 6, 8, 12, 16, 24, 32}) raw[lv] = raw_level(pf, lv);
    for (int lv : {8, 12, 16, 24, 32}) {
      const Level e = extrapolated(raw.at(lv), raw.at(lv / 2));
      conv_pf.push_back({static_cast<double>(conv_pf.size() + 1), static_cast<double>(n), static_cast<double>(lv), static_cast<double>(lv * lv), raw.at(lv).slope, raw.at(lv).y_cp,
                         raw.at(lv).x_cp, e.slope, e.y_cp, e.x_cp});
    }
    const Level chosen = extrapolated(raw.at(24), raw.at(12)), next = extrapolated(raw.at(32), raw.at(16));
    const double ds = change(next.slope, chosen.slope), dy = pf.half ? change(next.y_cp, chosen.y_cp) : 0.0,
                 dx = change(next.x_cp, chosen.x_cp);
    worst_pf = std::max({worst_pf, ds, dy, dx});
    chosen_pf.push_back({static_cast<double>(n), 24.0, chosen.slope, pf.half ? chosen.y_cp : no_value, chosen.x_cp, 100.0 * ds,
                         pf.half ? 100.0 * dy : no_value, 100.0 * dx});
  }
  audit.figure("aero_convergence_planforms",
               "Planform lattices of the Table 5.1 surfaces against the panel count N x N per half wing: raw, and extrapolated "
               "from N and N/2 (the value used)",
               {"row", "n", "N", "panels", "C_La raw", "y_cp/s raw", "x_cp/c raw", "C_La extrapolated", "y_cp/s extrapolated",
                "x_cp/c extrapolated"},
               conv_pf,
               "set xlabel 'panels per half wing'\nset ylabel 'C_{L{/Symbol a}} (1/rad)'\nset logscale x\nset key bottom right\n"
               "plot data u 4:($2==1?$5:1/0) w lp t 'FVS raw', '' u 4:($2==1?$8:1/0) w lp t 'FVS extrapolated', "
               "'' u 4:($2==6?$5:1/0) w lp t 'AHS raw', '' u 4:($2==6?$8:1/0) w lp t 'AHS extrapolated'");
  audit.figure("aero_convergence_planforms_chosen",
               "Planform lattices used (N = 24, extrapolated with N = 12) and their change at the next refinement (N = 32 with 16), %",
               {"n", "N", "C_La", "y_cp/s", "x_cp/c", "C_La change (%)", "y_cp/s change (%)", "x_cp/c change (%)"}, chosen_pf,
               "set xlabel 'Table 5.1 row n'\nset ylabel 'change at the next refinement (%)'\nset xrange [0.5:6.5]\n"
               "plot data u 1:6 w p pt 7 t 'C_La', '' u 1:7 w p pt 5 t 'y_cp/s', '' u 1:8 w p pt 9 t 'x_cp/c'");
  audit.finding("TM/convergence/planforms", worst_pf < 0.01, worst_pf, "walters::aero::vortex_lattice",
                "largest relative change of a planform lattice's slope or centre of pressure (extrapolated) from N = 24 to the "
                "next refinement N = 32, over the Table 5.1 planforms; converged when under 1 %",
                "the thesis has no lattice; the project states the panel count of every lattice it uses and shows it converged");

  // ============================================================ convergence: rings
  const auto tin = towed_inputs::read();
  const double ar[2] = {2.0 * tin.geometry.R / tin.geometry.c, 2.0 * tin.geometry.R_F / tin.geometry.c_F};
  const aero_model::Options chosen_opt{AeroModel::vortex_lattice};
  const std::array<std::array<int, 2>, 4> ring_levels{{{4, 32}, {8, 64}, {chosen_opt.ring_chordwise, chosen_opt.ring_round}, {16, 128}}};
  std::vector<std::vector<double>> conv_ring, chosen_ring;
  double worst_ring = 0.0;
  for (int r = 0; r < 2; ++r) {
    std::vector<walters::annular::RingLatticeSolution> s;
    for (const auto& lv : ring_levels) {
      s.push_back(walters::annular::solve_vortex_ring_lattice(ar[r], lv[0], lv[1]));
      conv_ring.push_back({static_cast<double>(conv_ring.size() + 1), static_cast<double>(r + 1), static_cast<double>(lv[0]), static_cast<double>(lv[1]),
                           static_cast<double>(lv[0] * lv[1]), s.back().lift_curve_slope, s.back().chordwise_centre});
    }
    const double ds = change(s[3].lift_curve_slope, s[2].lift_curve_slope), dx = change(s[3].chordwise_centre, s[2].chordwise_centre);
    worst_ring = std::max({worst_ring, ds, dx});
    chosen_ring.push_back({static_cast<double>(r + 1), ar[r], static_cast<double>(ring_levels[2][0]), static_cast<double>(ring_levels[2][1]),
                           s[2].lift_curve_slope, s[2].chordwise_centre, 100.0 * ds, 100.0 * dx});
  }
  audit.figure("aero_convergence_rings",
               "Ring lattices of the towed body (ring 1 aft, 2 fore) against the panel count (chordwise x round)",
               {"row", "ring", "chordwise", "round", "panels", "C_La", "x_cp/c"}, conv_ring,
               "set xlabel 'panels'\nset ylabel 'C_{L{/Symbol a}} (1/rad)'\nset logscale x\nset key bottom right\n"
               "plot data u 5:($2==1?$6:1/0) w lp t 'aft ring', '' u 5:($2==2?$6:1/0) w lp t 'fore ring'");
  audit.figure("aero_convergence_rings_chosen",
               "Ring lattices used (12 x 96) and their change at the next refinement (16 x 128), %",
               {"ring", "AR", "chordwise", "round", "C_La", "x_cp/c", "C_La change (%)", "x_cp/c change (%)"}, chosen_ring,
               "set xlabel 'ring'\nset ylabel 'change at the next refinement (%)'\nset xrange [0.5:2.5]\n"
               "plot data u 1:7 w p pt 7 t 'C_La', '' u 1:8 w p pt 5 t 'x_cp/c'");
  audit.finding("TM/convergence/rings", worst_ring < 0.01, worst_ring, "walters::annular::solve_vortex_ring_lattice",
                "largest relative change of a ring lattice's slope or chordwise centre of pressure from 12 x 96 panels to the "
                "next refinement 16 x 128, aft and fore rings; converged when under 1 %",
                "the thesis has no lattice; the project states the panel count of every lattice it uses and shows it converged");

  // The towed body's lift arms at the lattice's centres of pressure (the arms the derivatives use).
  const auto tm = aero_model::towed_model(tin, chosen_opt);
  audit.unstated("TM/towed/aft-lift-arm", tm.arm_aft, "walters::cli::towed_model",
                 "value: aft ring lift arm (m) at the lattice's centre of pressure x_cp/c = " + fmt(tm.aft.centre) +
                     ", l + (x_cp/c - 1/4) c with the printed l = " + fmt(tin.geometry.l) +
                     " m read as reaching the quarter chord, where the thesis's lifting line puts the lift; fore arm " +
                     fmt(tm.arm_fore) + " m (x_cp/c = " + fmt(tm.fore.centre) + ", printed l_F = " + fmt(tin.geometry.l_F) +
                     " m). Reading the printed arms as reaching the rings' mid-chord instead (Section 5.2.1 says centre) "
                     "would give " + fmt(tin.geometry.l + (tm.aft.centre - 0.5) * tin.geometry.c) + " and " +
                     fmt(tin.geometry.l_F - (tm.fore.centre - 0.5) * tin.geometry.c_F) + " m");
  return audit.finish();
}
