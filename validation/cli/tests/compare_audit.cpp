// Test: a shipped case run through the `walters` command gives the very numbers the audit
// computed (bit for bit: both are JSON doubles written at full round-trip precision).
//   walters_cli_compare STUDY RESULT_JSON RECORDS_DIR
// STUDY towed: A, B, L entries and the derived geometry/aerodynamics against the records of
// towed_vehicle; planform: S, AR, C_La of every surface against the records of table_5_1;
// wake: Gamma0, a0 and theta at the box wing against vortex_path; ring_wing: the alternate
// lifting-line slope at AR = 1 against annular_wing; maglev (rigid model): the open-loop heave
// and pitch frequencies against maglev_modal_control; towed_lattice and maglev_lattice (run with
// aero.model = "vortex-lattice"): the aft ring's lift arm against table_5_models, the lumped
// slope's scale against aero_models.

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstring>
#include <numbers>
#include <fstream>
#include <iostream>
#include <map>
#include <string>

namespace {

nlohmann::json read(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  return nlohmann::json::parse(in);
}

} // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "usage: walters_cli_compare STUDY RESULT_JSON RECORDS_DIR\n";
    return 2;
  }
  const std::string study = argv[1];
  const auto result = read(argv[2]);
  std::map<std::string, double> audit;
  auto load = [&](const std::string& program) {
    for (const auto& r : read(std::string(argv[3]) + "/" + program + ".json"))
      if (r.contains("computed") && r["computed"].is_number()) audit[r["key"].get<std::string>()] = r["computed"].get<double>();
  };
  int compared = 0, failed = 0;
  auto same = [&](const std::string& key, const nlohmann::json& value) {
    const auto it = audit.find(key);
    if (it == audit.end()) {
      std::cerr << "FAIL no audit record " << key << "\n";
      ++failed;
      return;
    }
    const double v = value.get<double>();
    ++compared;
    if (std::memcmp(&v, &it->second, sizeof v) != 0) {
      std::cerr.precision(17);
      std::cerr << "FAIL " << key << ": walters run " << v << ", audit " << it->second << "\n";
      ++failed;
    }
  };
  if (study == "towed") {
    load("towed_vehicle");
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j < 6; ++j) same("S5.2.1/A/" + std::to_string(i + 1) + std::to_string(j + 1), result["A"][i][j]);
      for (int j = 0; j < 2; ++j) same("S5.2.1/B/" + std::to_string(i + 1) + std::to_string(j + 1), result["B"][i][j]);
      same("S5.2.1/L/" + std::to_string(i + 1), result["L"][i][0]);
    }
    same("S5.2.1/S_F", result["geometry"]["S_F_m2"]);
    same("S5.2.1/A_F", result["geometry"]["A_F"]);
    same("S5.2.1/S", result["geometry"]["S_m2"]);
    same("S5.2.1/A", result["geometry"]["A"]);
    same("S5.2.1/C_Lv", result["aerodynamics"]["C_Lv"]);
    same("S5.2.1/CLa_v", result["aerodynamics"]["CLa_v_per_rad"]);
    same("S5.2.1/C_Dv", result["aerodynamics"]["C_Dv"]);
    same("S5.2.1/D_v", result["aerodynamics"]["D_v_N"]);
    same("S5.2.1/k", result["short_period"]["k_from_short_period_N_m"]);
  } else if (study == "planform") {
    load("table_5_1");
    for (const auto& s : result["surfaces"]) {
      const std::string k = "T5.1/" + s["name"].get<std::string>() + "/";
      same(k + "S", s["area_ft2"]);
      same(k + "AR", s["aspect_ratio"]);
      same(k + "CLa", s["CLa_eq3_1_per_rad"]);
    }
  } else if (study == "wake") {
    load("vortex_path");
    same("S5.1.2/Gamma0", result["Gamma0_eq5_1_ft2_s"]);
    same("S5.1.2/a0", result["a0_pi_s_over_4_ft"]);
    same("S5.1.2/theta", result["theta_end_rad"]);
  } else if (study == "ring_wing") {
    load("annular_wing");
    same("S3.2.2/cmp/closest/AR1", result["CLa_per_rad"]["alternate"]);
  } else if (study == "maglev") { // run with design.model = "rigid"
    load("maglev_modal_control");
    const double two_pi = 2.0 * std::numbers::pi;
    same("S5.1.3/rigid-heave-frequency", std::sqrt(-result["A"][1][0].get<double>()) / two_pi);
    same("S5.1.3/rigid-pitch-frequency", std::sqrt(-result["A"][3][2].get<double>()) / two_pi);
  } else if (study == "towed_lattice") {
    load("table_5_models");
    same("TM/towed/aft-lift-arm", result["aero_model"]["aft_ring"]["lift_arm_m"]);
  } else if (study == "maglev_lattice") {
    load("aero_models");
    same("A/maglev/lift-slope-scale", result["aero_model"]["scale"]);
  } else {
    std::cerr << "unknown study " << study << "\n";
    return 2;
  }
  std::cout << study << ": " << compared << " values compared, " << failed << " differ\n";
  return failed == 0 && compared > 0 ? 0 : 1;
}
