#include "maglev_aero.hpp"
#include "study.hpp"

namespace walters::cli {

namespace {
const std::string lattice_only = "aero.model=\"vortex-lattice\"";
}

std::vector<Key> maglev_aero_keys() {
  return {
      text("aero.model", aero_model_names(), "empirical",
           "the lumped lift-curve slope (Section 5.1.1) under an aerodynamic model (Section 6.2): empirical, "
           "vehicle.lift_slope_per_rad as given; lifting-line or vortex-lattice, that slope times the ratio of the "
           "area-weighted slopes of the [aero.surfaces.NAME] under the model to those of Eq. (3.1)"),
      acting_with(integer("aero.vortex_lattice.chordwise", {2.0, 32.0, false, false}, 24,
                          "chordwise panels of each surface's lattice, per half wing (vortex-lattice: extrapolated to zero "
                          "panel size from this count and half of it)"),
                  lattice_only),
      acting_with(integer("aero.vortex_lattice.spanwise", {2.0, 32.0, false, false}, 24,
                          "spanwise strips of each surface's lattice, per half wing (cosine spacing)"),
                  lattice_only),
      acting_with(number("aero.surfaces.*.root_chord_ft", "ft", positive(), std::nullopt,
                         "root chord c_r of a lifting surface of the vehicle (Table 5.1; used unless aero.model = empirical)"),
                  lattice_only),
      acting_with(number("aero.surfaces.*.tip_chord_ft", "ft", positive(), std::nullopt, "tip chord c_t (<= c_r)"), lattice_only),
      acting_with(number("aero.surfaces.*.span_ft", "ft", positive(), std::nullopt,
                         "spanwise length as in Table 5.1: semi-span s (half) or whole span b (full)"),
                  lattice_only),
      acting_with(text("aero.surfaces.*.mounting", {"half", "full"}, std::nullopt,
                       "half: a panel on a wall (body or box side), reflected about its root; full: a free wing"),
                  lattice_only),
  };
}

std::vector<std::string> maglev_aero_checks(const Case& c) {
  std::vector<std::string> p;
  const auto names = c.instances("aero.surfaces");
  if (c.text("aero.model") != "empirical" && names.empty())
    p.push_back(c.where("aero.model") + " = \"" + c.text("aero.model") +
                "\" needs at least one table [aero.surfaces.NAME] (the surfaces whose slopes scale "
                "vehicle.lift_slope_per_rad), got none");
  for (const auto& n : names) {
    const std::string k = "aero.surfaces." + n + ".";
    if (c.num(k + "tip_chord_ft") > c.num(k + "root_chord_ft"))
      p.push_back(c.where(k + "tip_chord_ft") + " must be <= " + k + "root_chord_ft = " + num(c.num(k + "root_chord_ft")) +
                  " (taper ratio in (0, 1], Eq. (3.12)), got " + num(c.num(k + "tip_chord_ft")));
  }
  return p;
}

MaglevAero maglev_aero(const Case& c, double lumped_slope) {
  MaglevAero a;
  a.model = parse_aero_model(c.text("aero.model"));
  const LatticePanels panels{static_cast<int>(c.integer("aero.vortex_lattice.chordwise")),
                             static_cast<int>(c.integer("aero.vortex_lattice.spanwise"))};
  a.json["model"] = aero_model_name(a.model);
  a.markdown = "### Aerodynamic model: " + aero_model_name(a.model) + "\n\n";
  if (a.model == AeroModel::empirical) {
    a.json["lift_slope_per_rad"] = lumped_slope;
    a.json["scale"] = 1.0;
    a.json["surfaces"] = nlohmann::ordered_json::array();
    a.markdown += "C_Lα = " + num(lumped_slope) + " per rad, as given (vehicle.lift_slope_per_rad).\n\n";
    return a;
  }
  std::vector<PlanformAero> surfaces;
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  std::string rows;
  for (const auto& n : c.instances("aero.surfaces")) {
    const std::string k = "aero.surfaces." + n + ".";
    const Planform pf{n, c.num(k + "root_chord_ft"), c.num(k + "tip_chord_ft"), c.num(k + "span_ft"),
                      c.text(k + "mounting") == "half"};
    const PlanformAero s = planform_aero(pf, panels);
    surfaces.push_back(s);
    list.push_back({{"name", n},
                    {"area_ft2", s.area},
                    {"aspect_ratio", s.aspect_ratio},
                    {"CLa_eq3_1_per_rad", s.slope_eq3_1},
                    {"CLa_lifting_line_per_rad", s.slope_lifting_line},
                    {"y0_over_s_lifting_line", s.y0_lifting_line},
                    {"CLa_vortex_lattice_per_rad", s.slope_lattice},
                    {"y_cp_over_s_vortex_lattice", s.y_cp_lattice},
                    {"x_cp_over_chord_vortex_lattice", s.x_cp_lattice},
                    {"CLa_vortex_lattice_finest_per_rad", s.slope_lattice_fine}});
    rows += "| " + n + " | " + num(s.area, 5) + " | " + num(s.aspect_ratio, 4) + " | " + num(s.slope_eq3_1, 4) + " | " +
            num(s.slope_lifting_line, 4) + " | " + num(s.y0_lifting_line, 3) + " | " + num(s.slope_lattice, 4) + " | " +
            num(s.y_cp_lattice, 3) + " | " + num(s.x_cp_lattice, 3) + " | " +
            num(100.0 * (s.slope_lattice_fine / s.slope_lattice - 1.0), 2) + " |\n";
  }
  a.scale = lumped_slope_scale(surfaces, a.model);
  a.json["lift_slope_per_rad"] = lumped_slope * a.scale;
  a.json["scale"] = a.scale;
  a.json["vortex_lattice_panels"] = {panels.chordwise, panels.spanwise};
  a.json["surfaces"] = list;
  a.markdown += "C_Lα = " + num(lumped_slope) + " × " + num(a.scale) + " = " + num(lumped_slope * a.scale) +
                " per rad: the given slope times the ratio of the area-weighted surface slopes under the model to those of "
                "Eq. (3.1).\n\n| surface | S (ft²) | AR | C_Lα Eq. (3.1) | C_Lα lifting line | y0/s lifting line | C_Lα lattice | "
                "y_cp/s lattice | x_cp/c lattice | lattice at " + std::to_string(panels.chordwise) + " × " +
                std::to_string(panels.spanwise) + " from the extrapolation (%) |\n|---|---|---|---|---|---|---|---|---|---|\n" +
                rows + "\nLattices of " + std::to_string(panels.chordwise) + " × " + std::to_string(panels.spanwise) + " and " +
                std::to_string(panels.chordwise / 2) + " × " + std::to_string(panels.spanwise / 2) +
                " panels per half wing, extrapolated to zero panel size (first order). The lumped model keeps its arms "
                "l_w and l_wr, so the centres of pressure are reported, not used.\n\n";
  return a;
}

} // namespace walters::cli
