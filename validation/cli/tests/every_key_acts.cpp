// Test: every key of every study acts. Each key of each shipped case (validation/cases) is
// perturbed alone (a number by +-5 % or +-0.01, an integer by +-1 or a factor 2, a choice to each other
// choice, a list element by 5 %, a file name to a one-row table in WORK_DIR); the result.json,
// report and figure data must differ from the unperturbed run's. Keys the case leaves at their
// default are perturbed too (every key of the schema is resolved in the case). A key that acts
// only under another choice (Key::acts_with, e.g. a lattice's panel count under
// aero.model = "vortex-lattice") is perturbed under that choice, against the run under it.
//   walters_cli_every_key CASES_DIR WORK_DIR

#include "case.hpp"
#include "study.hpp"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

namespace fs = std::filesystem;
using namespace walters::cli;

namespace {

std::string fingerprint(const Outcome& o) {
  std::ostringstream s;
  s.precision(17);
  s << o.result.dump() << o.report;
  for (const auto& f : o.figures)
    for (const auto& r : f.rows)
      for (const double v : r) s << v << ',';
  return s.str();
}

std::string text(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  std::string t = s.str();
  if (t.find_first_of(".eEn") == std::string::npos) t += ".0";
  return t;
}

std::vector<std::string> candidates(const Key& k, const Value& v, const fs::path& table) {
  std::vector<std::string> c;
  switch (v.type) {
    case Type::number:
      if (v.number != 0.0) {
        c = {text(v.number * 1.05), text(v.number * 0.95)};
      } else {
        c = {"0.01", "-0.01"};
      }
      break;
    case Type::integer: // +-1, then doubled and halved (a count that must stay a multiple of 4)
      c = {std::to_string(v.integer + 1), std::to_string(v.integer - 1), std::to_string(2 * v.integer), std::to_string(v.integer / 2)};
      break;
    case Type::text:
      for (const auto& ch : k.choices)
        if (ch != v.text) c.push_back("\"" + ch + "\"");
      if (k.choices.empty()) c.push_back("\"" + table.string() + "\"");
      break;
    case Type::number_list: {
      std::string s = "[";
      for (std::size_t i = 0; i < v.list.size(); ++i) s += (i ? ", " : "") + text(v.list[i] * (i == 0 ? 1.05 : 1.0));
      c.push_back(s + "]");
      break;
    }
  }
  return c;
}

} // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: walters_cli_every_key CASES_DIR WORK_DIR\n";
    return 2;
  }
  const fs::path cases = argv[1], work = argv[2];
  fs::create_directories(work);
  int failed = 0, checked = 0;
  for (const auto& schema : schemas()) {
    const fs::path file = cases / (schema.study + ".toml");
    const fs::path table = fs::absolute(work / "measured.tsv"); // for a file-name key
    std::ofstream(table) << "alpha_deg\tcl\n2\t0.1\n";
    const Case base = load_case(file);
    std::map<std::string, std::string> base_fp{{"", fingerprint(run_study(base))}}; // by Key::acts_with
    for (const auto& [key, value] : base.values()) {
      const Key* k = schema.find(key);
      std::vector<Override> with;
      if (const auto eq = k->acts_with.find('='); eq != std::string::npos)
        with.push_back({k->acts_with.substr(0, eq), k->acts_with.substr(eq + 1)});
      if (!base_fp.count(k->acts_with)) base_fp[k->acts_with] = fingerprint(run_study(load_case(file, with)));
      bool acts = false;
      std::string tried = k->acts_with.empty() ? "" : " (under " + k->acts_with + ")";
      for (const auto& cand : candidates(*k, value, table)) {
        tried += " " + cand;
        try {
          std::vector<Override> set = with;
          set.push_back({key, cand});
          const Case c = load_case(file, set);
          if (fingerprint(run_study(c)) != base_fp.at(k->acts_with)) {
            acts = true;
            break;
          }
        } catch (const std::exception& e) {
          tried += " (refused: " + std::string(e.what()).substr(0, 80) + ")";
        }
      }
      ++checked;
      if (!acts) {
        ++failed;
        std::cerr << "FAIL " << schema.study << ": key '" << key << "' changes no result (tried" << tried << ")\n";
      }
    }
  }
  std::cout << checked << " keys perturbed, " << failed << " change nothing\n";
  return failed == 0 ? 0 : 1;
}
