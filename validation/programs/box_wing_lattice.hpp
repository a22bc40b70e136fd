#pragma once
// The Magneplane's aft box wing as one joined lattice (walters::aero::nonplanar_lattice), beside
// its members alone as Table 5.1 treats them (Section 3.2.1 neglects the interactions). Geometry
// of Section 5.1.2 (Figure 5-4): the vertical surfaces APVS and ASVS stand at the AHS's semi-span
// l_y either side of the body's centre plane, and the AHS joins their tips at the fins' span l_z
// above the body's centre; every member has an unswept quarter-chord line (the project's choice
// for all Table 5.1 planforms), so the fins' tip chord meets the AHS's chord edge to edge.
//   heave (pitch) case: onset (0, 0, 1), the box alone (the AHS a free wing in Table 5.1, so no
//                       body); slope = AHS vertical force / (q S_AHS); the fins act as end plates;
//   side case:          onset (0, 1, 0), the body as a reflection plane through the fins' roots
//                       (Table 5.1's half mounting): the image fins and the image AHS are surfaces
//                       of their own; slope per fin = its side force with its image / (q 2 S_fin),
//                       as Table 5.1's half wing reflected about its root; and, as a sensitivity,
//                       the box alone without the body (slope on S_fin).
// Panels: N x N on every member (and every image), strips cosine-spaced at both ends; raw and
// extrapolated to zero panel size from N and N/2 (the studies' first-order rule).

#include "lifting_surfaces.hpp"
#include "maglev_slope_models.hpp"

#include "walters/aero/nonplanar_lattice.hpp"

#include <map>
#include <vector>

namespace box_lattice {

using Vec = Eigen::Vector3d;

/// Slopes per rad (the box and its members alone, the same panelling) and the fins' spanwise
/// centre of pressure z_cp / l_z from the root.
struct Level {
  int n{};
  int panels_heave{}, panels_side{};
  double heave{}, side{}, fin_centre{};                   // joined box
  double heave_alone{}, side_alone{}, fin_centre_alone{}; // members alone
  double side_free{}, side_free_alone{};                  // side case without the body (sensitivity)
};

/// Fins (root chord c_r, tip chord c_t, span l_z) and AHS (chord c, span 2 l_y) of Table 5.1.
struct Geometry {
  double fin_root_chord, fin_tip_chord, fin_span, ahs_chord, ahs_span;
};

inline Geometry from_table_5_1(const walters::cli::Planform& fin, const walters::cli::Planform& ahs) {
  return {fin.root_chord, fin.tip_chord, fin.span, ahs.root_chord, ahs.span};
}

/// The members at N x N panels: a fin at y from its root on the body's centre line (z = 0) to
/// height h (negative: its image), the AHS at height z.
struct Members {
  Geometry g;
  int n;
  [[nodiscard]] double x_tip() const { return (g.fin_root_chord - g.fin_tip_chord) / 4.0; }
  [[nodiscard]] walters::aero::LatticeSurface fin(double y, double h) const {
    return {Vec(0, y, 0), Vec(x_tip(), y, h), g.fin_root_chord, g.fin_tip_chord, n, n, walters::aero::StripSpacing::cosine_at_both_ends};
  }
  [[nodiscard]] walters::aero::LatticeSurface ahs(double z) const {
    const double x = x_tip() + (g.fin_tip_chord - g.ahs_chord) / 4.0; // quarter chords aligned
    return {Vec(x, -g.ahs_span / 2.0, z), Vec(x, g.ahs_span / 2.0, z), g.ahs_chord, g.ahs_chord, n, n,
            walters::aero::StripSpacing::cosine_at_both_ends};
  }
};

inline Level level(const Geometry& g, int n) {
  namespace ae = walters::aero;
  const Members m{g, n};
  const auto fin = [&](double y, double h) { return m.fin(y, h); };
  const auto ahs = [&](double z) { return m.ahs(z); };
  const double ly = g.ahs_span / 2.0, lz = g.fin_span;
  const double s_ahs = g.ahs_chord * g.ahs_span, s_fin = 0.5 * (g.fin_root_chord + g.fin_tip_chord) * g.fin_span;
  Level out;
  out.n = n;
  const auto heave = ae::nonplanar_lattice({ahs(lz), fin(-ly, lz), fin(ly, lz)}, Vec(0, 0, 1));
  out.panels_heave = heave.panels;
  out.heave = heave.surface_force[0].z() / s_ahs;
  out.heave_alone = ae::nonplanar_lattice({ahs(lz)}, Vec(0, 0, 1)).force.z() / s_ahs;
  const auto side = ae::nonplanar_lattice({fin(ly, lz), fin(ly, -lz), fin(-ly, lz), fin(-ly, -lz), ahs(lz), ahs(-lz)}, Vec(0, 1, 0));
  out.panels_side = side.panels;
  out.side = (side.surface_force[0].y() + side.surface_force[1].y()) / (2.0 * s_fin);
  out.fin_centre = side.surface_centre[0].z() / lz;
  const auto alone = ae::nonplanar_lattice({fin(ly, lz), fin(ly, -lz)}, Vec(0, 1, 0));
  out.side_alone = alone.force.y() / (2.0 * s_fin);
  out.fin_centre_alone = alone.surface_centre[0].z() / lz;
  // Sensitivity: no body, the fins' roots free edges (the box alone, as in heave).
  out.side_free = ae::nonplanar_lattice({fin(ly, lz), fin(-ly, lz), ahs(lz)}, Vec(0, 1, 0)).surface_force[0].y() / s_fin;
  out.side_free_alone = ae::nonplanar_lattice({fin(ly, lz)}, Vec(0, 1, 0)).force.y() / s_fin;
  return out;
}

/// The side case taken apart (fin slope over the fin alone, with the body as a wall): the two
/// fins without the AHS, and one fin with the AHS; extrapolated from N and N/2.
struct SideParts {
  double pair_ratio{}, end_plate_ratio{};
};
inline SideParts side_parts(const Geometry& g, int n) {
  namespace ae = walters::aero;
  const double ly = g.ahs_span / 2.0, lz = g.fin_span;
  const auto ratios = [&](int count) {
    const Members m{g, count};
    const auto fin = [&](double y, double h) { return m.fin(y, h); };
    const auto ahs = [&](double z) { return m.ahs(z); };
    const auto first = [](const ae::NonplanarLatticeResult& r) { return r.surface_force[0].y() + r.surface_force[1].y(); };
    const double alone = first(ae::nonplanar_lattice({fin(ly, lz), fin(ly, -lz)}, Vec(0, 1, 0)));
    return SideParts{first(ae::nonplanar_lattice({fin(ly, lz), fin(ly, -lz), fin(-ly, lz), fin(-ly, -lz)}, Vec(0, 1, 0))) / alone,
                     first(ae::nonplanar_lattice({fin(ly, lz), fin(ly, -lz), ahs(lz), ahs(-lz)}, Vec(0, 1, 0))) / alone};
  };
  const SideParts fine = ratios(n), coarse = ratios(n / 2);
  return {2.0 * fine.pair_ratio - coarse.pair_ratio, 2.0 * fine.end_plate_ratio - coarse.end_plate_ratio};
}

inline Level extrapolated(const Level& fine, const Level& coarse) {
  const auto e = [](double f, double c) { return 2.0 * f - c; };
  Level out = fine;
  out.heave = e(fine.heave, coarse.heave);
  out.side = e(fine.side, coarse.side);
  out.fin_centre = e(fine.fin_centre, coarse.fin_centre);
  out.heave_alone = e(fine.heave_alone, coarse.heave_alone);
  out.side_alone = e(fine.side_alone, coarse.side_alone);
  out.fin_centre_alone = e(fine.fin_centre_alone, coarse.fin_centre_alone);
  out.side_free = e(fine.side_free, coarse.side_free);
  out.side_free_alone = e(fine.side_free_alone, coarse.side_free_alone);
  return out;
}

/// The levels N = 4, 6, 8, 12, 16 (raw); the value used is N = 16 extrapolated with N = 8.
inline const std::vector<int> levels{4, 6, 8, 12, 16};
inline std::map<int, Level> all_levels(const Geometry& g) {
  std::map<int, Level> out;
  for (int n : levels) out[n] = level(g, n);
  return out;
}

/// The value used: N = 16 extrapolated with N = 8, for the Table 5.1 box (rows 4 and 6).
inline Level chosen() {
  std::map<int, walters::cli::Planform> pf;
  for (const auto& [n, p] : slope_models::table_5_1_planforms()) pf[n] = p;
  const Geometry g = from_table_5_1(pf.at(4), pf.at(6));
  return extrapolated(level(g, 16), level(g, 8));
}

/// The lattice's Scales with the box wing's members (Table 5.1 rows 4, 5, 6) from the joined box:
/// slopes, the fins' spanwise centre, and the lumped slope's scale recomputed from them.
inline slope_models::Scales with_joined_box(const slope_models::Scales& sc, const Level& box) {
  slope_models::Scales out = sc;
  std::vector<walters::cli::PlanformAero> all;
  for (auto& [n, a] : out.surface) {
    if (n >= 4) {
      a.slope_lattice = n == 6 ? box.heave : box.side;
      if (n < 6) a.y_cp_lattice = box.fin_centre;
    }
    out.surface_slope[n][2] = a.slope_lattice;
    all.push_back(a);
  }
  out.scale[2] = walters::cli::lumped_slope_scale(all, walters::cli::AeroModel::vortex_lattice);
  return out;
}

} // namespace box_lattice
