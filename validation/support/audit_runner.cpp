// The audit runner: merges the records written by every validation program into
// <out>/audit.json and <out>/audit.md, and checks the whole ledger.
//
// usage: walters_audit_runner [--ledger DIR] [--out DIR] [--errata FILE] [--items FILE]
// Exit status 1 when a ledger row has no record, a verdict differs from the one the ledger
// expects, or an erratum id is not defined in docs/errata.md.

#include "audit.hpp"
#include "tsv.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>
#include <string>

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

namespace {

// The thesis section a ledger source belongs to, via the coverage item list.
std::string section_of(const std::string& source, const std::map<std::string, std::string>& items) {
  auto strip = [](std::string s, const std::string& prefix, const std::string& suffix) {
    s = s.substr(prefix.size());
    if (!suffix.empty() && s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0)
      s.resize(s.size() - suffix.size());
    return s;
  };
  std::string number;
  if (source.rfind("Eq. (", 0) == 0) number = strip(source, "Eq. (", ")");
  else if (source.rfind("Table ", 0) == 0) number = strip(source, "Table ", "");
  else if (source.rfind("Figure ", 0) == 0) number = strip(source, "Figure ", "");
  else if (source.rfind("Section ", 0) == 0) return strip(source, "Section ", "");
  else if (source.rfind("Appendix ", 0) == 0) return strip(source, "Appendix ", "");
  const auto it = items.find(number);
  return it == items.end() ? std::string("other") : it->second;
}

// A Doxygen label from an id: letters, digits, '_' and '-' kept, anything else becomes '_'
// ("T5.1/FVS/AR" -> "T5_1_FVS_AR"). scripts/docs-pages uses the same rule for its links.
std::string doxygen_label(std::string id) {
  for (char& c : id)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) c = '_';
  return id;
}

std::string cell(const json& v, int digits = 6) {
  if (v.is_null()) return "—";
  if (v.is_number()) {
    std::ostringstream s;
    s << std::setprecision(digits) << v.get<double>();
    return s.str();
  }
  std::string t = v.get<std::string>();
  std::string out;
  for (char c : t) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

} // namespace

int main(int argc, char** argv) try {
  fs::path ledger_dir = WALTERS_LEDGER_DIR, out = WALTERS_DEFAULT_AUDIT_DIR,
           errata = WALTERS_ERRATA_MD, items_file = WALTERS_ITEMS_TSV;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--ledger") ledger_dir = argv[i + 1];
    else if (flag == "--out") out = argv[i + 1];
    else if (flag == "--errata") errata = argv[i + 1];
    else if (flag == "--items") items_file = argv[i + 1];
    else throw std::invalid_argument("unknown option " + flag);
  }

  const auto ledger = walters::audit::read_ledger(ledger_dir);
  const auto ids = walters::audit::read_erratum_ids(errata);
  std::map<std::string, std::string> item_section;
  {
    const walters::data::Table items(items_file);
    for (std::size_t i = 0; i < items.size(); ++i)
      item_section[items.text(i, "number")] = items.text(i, "section");
  }

  std::map<std::string, json> records;
  if (fs::exists(out / "records"))
    for (const auto& entry : fs::directory_iterator(out / "records")) {
      if (entry.path().extension() != ".json") continue;
      std::ifstream in(entry.path());
      for (auto& r : json::parse(in)) records[r.at("key").get<std::string>()] = r;
    }

  int problems = 0;
  json all = json::array();
  std::map<std::string, int> counts;
  std::map<std::string, std::vector<json>> by_section;
  for (const auto& row : ledger) {
    json r;
    const auto it = records.find(row.key);
    if (it == records.end()) {
      r = {{"key", row.key}, {"source", row.source}, {"quantity", row.quantity},
           {"printed", row.printed ? json(*row.printed) : json(nullptr)}, {"unit", row.unit},
           {"computed", nullptr}, {"tolerance", nullptr}, {"verdict", nullptr}, {"erratum", nullptr},
           {"function", ""}, {"note", "no record: program " + row.program + " did not report this row"},
           {"program", row.program}, {"expected_verdict", row.expect}, {"variants", json::array()}};
      std::cerr << "audit: FAIL " << row.key << ": no record from program " << row.program << '\n';
      ++problems;
    } else {
      r = it->second;
      const std::string verdict = r.at("verdict").is_string() ? r.at("verdict").get<std::string>() : "";
      if (verdict != row.expect) {
        std::cerr << "audit: FAIL " << row.key << ": verdict '" << verdict << "', ledger expects '"
                  << row.expect << "'\n";
        ++problems;
      }
      if (r.at("erratum").is_string() &&
          std::find(ids.begin(), ids.end(), r.at("erratum").get<std::string>()) == ids.end()) {
        std::cerr << "audit: FAIL " << row.key << ": erratum " << r.at("erratum")
                  << " not defined in docs/errata.md\n";
        ++problems;
      }
    }
    counts[r.at("verdict").is_string() ? r.at("verdict").get<std::string>() : "missing"]++;
    by_section[section_of(row.source, item_section)].push_back(r);
    all.push_back(r);
  }
  for (const auto& [key, r] : records)
    if (std::none_of(ledger.begin(), ledger.end(), [&](const auto& row) { return row.key == key; })) {
      std::cerr << "audit: FAIL record " << key << " has no ledger row\n";
      ++problems;
    }

  fs::create_directories(out);
  std::ofstream(out / "audit.json") << all.dump(2) << '\n';

  std::ofstream md(out / "audit.md");
  md << "# Audit report {#audit}\n\n"
     << "Every number the thesis prints that this project has ledgered, recomputed from the "
        "thesis's equations and stated inputs. Generated by `walters_audit_runner` from "
     << ledger.size() << " ledger rows (validation/ledger/); machine-readable twin: `audit.json`. "
        "Each row has an anchor named after its key; erratum ids link to \\ref errata. Tolerances are half a unit in the last "
        "printed digit unless the note says otherwise.\n\n"
     << "| verdict | rows |\n|---|---|\n";
  for (const auto& v : walters::audit::verdicts()) md << "| " << v << " | " << counts[v] << " |\n";
  if (counts.count("missing")) md << "| (no record) | " << counts["missing"] << " |\n";
  for (const auto& [section, rows] : by_section) {
    // Five columns (readable at laptop width); each row carries a stable anchor named after
    // its key and links its erratum (anchors: see doxygen_label()).
    md << "\n## Section " << section << "\n\n"
       << "| row | printed | computed (± tolerance) | verdict | function and note |\n"
       << "|---|---|---|---|---|\n";
    for (const auto& r : rows) {
      std::string fn = r.at("function").get<std::string>();
      if (!fn.empty()) fn += "(). ";
      std::string note = r.at("note").get<std::string>();
      for (const auto& v : r.at("variants"))
        if (v.at("matches_printed").get<bool>())
          note += (note.empty() || note.back() == '.' ? " " : ". ") + std::string("Reading that matches the print: ") +
                  v.at("label").get<std::string>() + " = " + cell(v.at("computed")) + ".";
      const std::string key = r.at("key").get<std::string>();
      const std::string unit = r.at("unit").is_string() && r.at("unit").get<std::string>() != "-"
                                   ? " " + cell(r.at("unit")) : std::string();
      std::string computed = cell(r.at("computed"));
      if (!r.at("tolerance").is_null()) computed += " ± " + cell(r.at("tolerance"), 3);
      std::string verdict = cell(r.at("verdict"));
      if (r.at("erratum").is_string())
        verdict += "<br>\\ref " + doxygen_label(r.at("erratum").get<std::string>()) + " \"" +
                   cell(r.at("erratum")) + "\"";
      md << "| \\anchor audit-" << doxygen_label(key) << " `" << cell(json(key)) << "`<br>"
         << cell(r.at("source")) << ": " << cell(r.at("quantity")) << " | "
         << cell(r.at("printed")) << (r.at("printed").is_null() ? "" : unit) << " | " << computed
         << (r.at("computed").is_null() ? "" : unit) << " | " << verdict << " | " << fn
         << cell(json(note)) << " |\n";
    }
  }
  // The figures page: every rendered figure with the title its generator gave it.
  {
    std::ofstream page(out / "figures.md");
    page << "# Regenerated figures {#figures}\n\n"
            "Each figure's data are in `figures/<name>.csv` next to the audit report; the SVGs are "
            "rendered by gnuplot from `figures/<name>.gp`. Thesis figures are named `fig_<number>`.\n\n";
    std::vector<fs::path> scripts;
    if (fs::exists(out / "figures"))
      for (const auto& entry : fs::directory_iterator(out / "figures"))
        if (entry.path().extension() == ".gp") scripts.push_back(entry.path());
    std::sort(scripts.begin(), scripts.end());
    for (const auto& gp : scripts) {
      std::ifstream in(gp);
      std::string line, title = gp.stem().string();
      while (std::getline(in, line))
        if (line.rfind("set title \"", 0) == 0) title = line.substr(11, line.find('"', 11) - 11);
      page << "## " << title << "\n\n`" << gp.stem().string() << ".csv`\n\n";
      if (fs::exists(fs::path(gp).replace_extension(".svg")))
        page << "\\image html " << gp.stem().string() << ".svg\n\n";
      else
        page << "(gnuplot was not installed when the audit ran: data only)\n\n";
    }
  }
  std::cout << "audit: " << ledger.size() << " ledger rows -> " << (out / "audit.json").string()
            << ", " << (out / "audit.md").string() << "; " << problems << " problems\n";
  for (const auto& [v, n] : counts) std::cout << "  " << v << ": " << n << '\n';
  return problems == 0 ? 0 : 1;
} catch (const std::exception& e) {
  std::cerr << "audit: error: " << e.what() << '\n';
  return 2;
}
