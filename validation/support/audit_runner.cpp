// The audit runner: merges the records written by every validation program into
// <out>/audit.json and <out>/audit.md, and checks the whole ledger.
//
// usage: walters_audit_runner [--ledger DIR] [--out DIR] [--errata FILE] [--items FILE]
//                             [--errata-kinds FILE] [--conclusions FILE]
// Exit status 1 when a ledger row has no record, a verdict differs from the one the ledger
// expects, an erratum id is not defined in docs/errata.md, or a verdict rule is broken:
//   R1 a not-reproduced row holds a reading that reproduces the print without a
//      rejected_because reason;
//   R2 a not-reproduced row has not been through the systematic reading search;
//   R3 an erratum row has no accepted reading that reproduces the print;
//   R4 an erratum row has several accepted reproducing readings, but its erratum is not marked
//      `unique = no` in validation/errata.tsv;
//   R5 every erratum of docs/errata.md has exactly one row in validation/errata.tsv with a known
//      kind, inherited ids that exist and a smallest reading.
//   R6 a finding (finding-holds / finding-fails) has a basis: what the project tests and why.
//   R7 a claim (claim-holds / claim-fails) has a quote_span: where the thesis states it.
// It also writes <out>/errata.json (one object per erratum id, see docs/audit-format.md) and
// the errata graph <out>/figures/errata.dot (rendered to errata.svg when Graphviz is installed),
// and <out>/conclusions.json, the register of the thesis's conclusions (validation/conclusions.tsv).

#include "audit.hpp"
#include "tsv.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <functional>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <set>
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

std::string cell(const json& v, int digits = 6);
std::string doxygen_label(std::string id);

std::vector<std::string> split(const std::string& text, char sep) {
  std::vector<std::string> out;
  std::string item;
  std::istringstream in(text);
  while (std::getline(in, item, sep)) {
    const auto a = item.find_first_not_of(' '), b = item.find_last_not_of(' ');
    if (a != std::string::npos) out.push_back(item.substr(a, b - a + 1));
  }
  return out;
}

struct ErrataSummary {
  std::string markdown;     // the root-errata section of audit.md
  std::string register_md;  // the register of conclusions that opens audit.md
};

// A truth value that may be undetermined (a row that depends on an unstated input).
using Truth = std::optional<bool>;

Truth truth_and(Truth a, Truth b) {
  if ((a && !*a) || (b && !*b)) return false;
  if (!a || !b) return std::nullopt;
  return true;
}

std::string truth_text(Truth t) { return !t ? "undetermined" : *t ? "holds" : "**fails**"; }

// How a row bears on a conclusion, as printed and corrected (docs/audit-format.md, conclusions.json):
// claims and findings by their verdict, corrected where an erratum explains a failing check or
// where a recomputed impact changes the row's outcome; printed values by whether they are what
// the equations give (as printed) and whether the errata account for them (corrected).
struct RowBearing {
  Truth printed, corrected;
  bool truth_valued{}; // a claim, a finding or an unstated-input row (else a printed value)
};

RowBearing row_bearing(const json& r, bool impact_changes) {
  const std::string v = r.at("verdict").is_string() ? r.at("verdict").get<std::string>() : "";
  const bool explained = r.at("erratum").is_string();
  RowBearing b;
  if (v == "claim-holds" || v == "finding-holds") b = {true, true, true};
  else if (v == "claim-fails" || v == "finding-fails") b = {false, explained, true};
  else if (v == "unstated-input") b = {std::nullopt, std::nullopt, true};
  else if (v == "reproduced") b = {true, true, false};
  else if (v == "erratum") b = {false, true, false};
  else b = {false, std::nullopt, false}; // not-reproduced, or no record
  if (impact_changes && b.truth_valued && b.printed) b.corrected = !*b.printed;
  return b;
}

// Title of every "## E-..." heading of docs/errata.md.
std::map<std::string, std::string> erratum_titles(const fs::path& errata_md) {
  std::map<std::string, std::string> out;
  std::ifstream in(errata_md);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("## E-", 0) != 0) continue;
    const auto colon = line.find(": ");
    std::string id = line.substr(3, colon == std::string::npos ? std::string::npos : colon - 3);
    out[id] = colon == std::string::npos ? "" : line.substr(colon + 2);
  }
  return out;
}

bool matching_accepted(const json& v) {
  return v.at("matches_printed").get<bool>() && (!v.contains("rejected_because") || v.at("rejected_because").is_null());
}

// The joint readings of the traced searches (search.joint of audit.json), one line per reading
// that reproduces at least two rows the unchanged computation does not.
std::string joint_readings_markdown(const json& all) {
  std::ostringstream md;
  std::map<std::string, json> seen; // label + rows -> candidate
  std::vector<std::string> order;
  for (const auto& r : all) {
    if (!r.contains("search") || !r.at("search").is_object() || !r.at("search").contains("joint")) continue;
    for (const auto& c : r.at("search").at("joint").at("candidates")) {
      const std::string id = c.at("label").get<std::string>() + "|" + c.at("rows").dump();
      if (seen.emplace(id, c).second) order.push_back(id);
    }
  }
  if (order.empty()) return "";
  md << "### Joint readings\n\n"
     << "Readings of the traced search (validation/support/trace_search.hpp) that reproduce several rows the "
        "unchanged computation does not. Chance rate: the readings expected to reproduce a decoy of the same rows "
        "(every print moved by the same 2-20 tolerances); beside it the product of the per-row near-rates times "
        "the readings, as if the rows were independent.\n\n"
     << "| reading | slips | rows reproduced | chance (decoys) | chance (independent) | accepted |\n|---|---|---|---|---|---|\n";
  for (const auto& id : order) {
    const auto& c = seen.at(id);
    std::string rows;
    for (const auto& k : c.at("rows")) rows += (rows.empty() ? "" : ", ") + ("`" + k.get<std::string>() + "`");
    std::ostringstream a, b;
    a << std::setprecision(2) << c.at("chance_decoy").get<double>();
    b << std::setprecision(2) << c.at("chance_independent").get<double>();
    md << "| " << cell(c.at("label")) << " | " << c.at("slips").get<int>() << " | " << rows << " | " << a.str() << " | "
       << b.str() << " | "
       << (c.at("accepted").get<bool>() ? std::string("**yes**") : "no: " + cell(c.at("rejected_because"))) << " |\n";
  }
  md << "\n";
  return md.str();
}

// The recall self-test: merges <out>/records/recall/*.json into <out>/search_recall.json (one
// entry per class: injected, recovered) and checks the goal (at least six classes, 500
// injections, 95 % recall in every class). Adds to `problems`.
std::string recall_markdown(const fs::path& out, int& problems) {
  std::map<std::string, std::pair<std::size_t, std::size_t>> by_class; // injected, recovered
  std::map<std::string, std::size_t> any;
  std::vector<std::string> order;
  const fs::path dir = out / "records" / "recall";
  if (!fs::exists(dir)) return ""; // no traced program ran (the verdict-rule fixtures)
  {
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(dir))
      if (e.path().extension() == ".json") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    for (const auto& f : files) {
      std::ifstream in(f);
      for (const auto& t : json::parse(in)) {
        const std::string c = t.at("class").get<std::string>();
        if (!by_class.count(c)) order.push_back(c);
        auto& e = by_class[c];
        ++e.first;
        e.second += t.at("recovered").get<bool>() ? 1 : 0;
        any[c] += t.at("recovered_any").get<bool>() ? 1 : 0;
      }
    }
  }
  json j = json::array();
  std::size_t total = 0;
  std::ostringstream md;
  md << "### Recall of the search\n\n"
     << "Slips injected on purpose into one intermediate of a reproduced row, the row printed at the thesis's "
        "precision under the slip, and the traced search run on that print: recovered when the search lists the "
        "injected slip (the same node at the same value) among the readings that reproduce it. Goal: 95 % in every "
        "class. Machine-readable: `search_recall.json`.\n\n"
     << "| class | injected | recovered | recall | some one-slip reading reproduces it |\n|---|---|---|---|---|\n";
  for (const auto& c : order) {
    const auto [n, k] = by_class.at(c);
    total += n;
    j.push_back({{"class", c}, {"injected", n}, {"recovered", k}, {"recovered_any", any.at(c)}});
    std::ostringstream pct;
    pct << std::fixed << std::setprecision(1) << 100.0 * static_cast<double>(k) / static_cast<double>(n) << " %";
    md << "| " << c << " | " << n << " | " << k << " | " << pct.str() << " | " << any.at(c) << " |\n";
    if (static_cast<double>(k) < 0.95 * static_cast<double>(n)) {
      std::cerr << "audit: FAIL recall of class '" << c << "': " << k << " of " << n << " below 95 %\n";
      ++problems;
    }
  }
  md << "\n" << total << " injections in " << order.size() << " classes.\n\n";
  if (order.size() < 6 || total < 500) {
    std::cerr << "audit: FAIL recall self-test: " << total << " injections in " << order.size()
              << " classes (at least 500 in 6 required)\n";
    ++problems;
  }
  std::ofstream(out / "search_recall.json") << j.dump(2) << '\n';
  return md.str();
}

// The verdict rules R1-R5, errata.json and the errata graph. Adds to `problems`.
ErrataSummary errata_and_rules(json& all, const fs::path& errata_md, const fs::path& kinds_file,
                               const fs::path& conclusions_file, const fs::path& out, int& problems) {
  static const std::vector<std::string> kinds{"equation-typo", "arithmetic",          "transcription", "program",
                                              "units",         "inconsistent-inputs", "other"};
  const auto titles = erratum_titles(errata_md);
  struct Meta {
    std::string kind, smallest, transcription, note;
    std::vector<std::string> inherits;
    bool unique{true};
    std::vector<std::string> claims;
  };
  std::map<std::string, Meta> meta;
  std::vector<std::string> order;
  {
    const walters::data::Table t(kinds_file);
    for (std::size_t i = 0; i < t.size(); ++i) {
      const std::string id = t.text(i, "id");
      Meta m{t.text(i, "kind"), t.text(i, "smallest_reading"), t.text(i, "transcription"), t.text(i, "note"),
             t.text(i, "inherits") == "-" ? std::vector<std::string>{} : split(t.text(i, "inherits"), ','),
             t.text(i, "unique") != "no",
             t.text(i, "claims") == "-" ? std::vector<std::string>{} : split(t.text(i, "claims"), ',')};
      if (meta.count(id)) {
        std::cerr << "audit: FAIL R5 " << id << " listed twice in " << kinds_file.string() << '\n';
        ++problems;
      }
      if (std::find(kinds.begin(), kinds.end(), m.kind) == kinds.end()) {
        std::cerr << "audit: FAIL R5 " << id << ": unknown kind '" << m.kind << "'\n";
        ++problems;
      }
      if (m.smallest.empty() || m.smallest == "-") {
        std::cerr << "audit: FAIL R5 " << id << ": no smallest reading\n";
        ++problems;
      }
      meta[id] = m;
      order.push_back(id);
    }
  }
  for (const auto& [id, title] : titles)
    if (!meta.count(id)) {
      std::cerr << "audit: FAIL R5 " << id << " (docs/errata.md) has no row in " << kinds_file.string() << '\n';
      ++problems;
    }
  for (const auto& [id, m] : meta) {
    if (!titles.count(id)) {
      std::cerr << "audit: FAIL R5 " << id << " (" << kinds_file.string() << ") is not defined in docs/errata.md\n";
      ++problems;
    }
    for (const auto& parent : m.inherits)
      if (!meta.count(parent)) {
        std::cerr << "audit: FAIL R5 " << id << " inherits unknown " << parent << '\n';
        ++problems;
      }
  }

  // Claim rows that check an erratum cite it (a claim's verdict stays its own).
  for (const auto& [id, m] : meta)
    for (const auto& key : m.claims) {
      auto it = std::find_if(all.begin(), all.end(), [&](const json& r) { return r.at("key") == key; });
      if (it == all.end()) {
        std::cerr << "audit: FAIL R5 " << id << ": claim row " << key << " is not in the ledger\n";
        ++problems;
        continue;
      }
      const std::string v = it->at("verdict").is_string() ? it->at("verdict").get<std::string>() : "";
      if (v != "claim-holds" && v != "claim-fails") {
        std::cerr << "audit: FAIL R5 " << id << ": row " << key << " is not a claim (" << v << ")\n";
        ++problems;
      } else if (it->at("erratum").is_null()) {
        (*it)["erratum"] = id;
      }
    }

  // Rules on the records.
  std::map<std::string, std::vector<std::string>> rows_of;
  for (const auto& r : all) {
    if (!r.at("verdict").is_string()) continue;
    const std::string key = r.at("key").get<std::string>(), verdict = r.at("verdict").get<std::string>();
    std::size_t accepted = 0;
    for (const auto& v : r.at("variants")) accepted += matching_accepted(v) ? 1 : 0;
    if (walters::audit::is_finding(verdict) &&
        (!r.contains("basis") || !r.at("basis").is_string() || r.at("basis").get<std::string>().empty())) {
      std::cerr << "audit: FAIL R6 " << key << ": a finding without a basis\n";
      ++problems;
    }
    if ((verdict == "claim-holds" || verdict == "claim-fails") &&
        (!r.contains("quote_span") || !r.at("quote_span").is_object())) {
      std::cerr << "audit: FAIL R7 " << key << ": a claim without a quote_span (located in the thesis, or a finding)\n";
      ++problems;
    }
    if (verdict == "not-reproduced") {
      for (const auto& v : r.at("variants"))
        if (matching_accepted(v)) {
          std::cerr << "audit: FAIL R1 " << key << ": reading '" << v.at("label").get<std::string>()
                    << "' reproduces the print but has no rejected_because\n";
          ++problems;
        }
      if (!r.contains("search") || r.at("search").is_null() || r.at("search").at("tried").get<std::size_t>() == 0) {
        std::cerr << "audit: FAIL R2 " << key << ": not reproduced and not searched\n";
        ++problems;
      }
    }
    if (r.at("erratum").is_string()) {
      const std::string id = r.at("erratum").get<std::string>();
      rows_of[id].push_back(key);
      if (verdict == "erratum" && accepted == 0) {
        std::cerr << "audit: FAIL R3 " << key << ": erratum without an accepted reproducing reading\n";
        ++problems;
      }
      if (verdict == "erratum" && accepted > 1 && meta.count(id) && meta.at(id).unique) {
        std::cerr << "audit: FAIL R4 " << key << ": " << accepted << " readings reproduce the print; mark "
                  << id << " unique = no\n";
        ++problems;
      }
    }
  }

  // Impact entries written by the programs.
  std::map<std::string, json> impact_of;
  if (fs::exists(out / "records" / "impact"))
    for (const auto& entry : fs::directory_iterator(out / "records" / "impact")) {
      if (entry.path().extension() != ".json") continue;
      std::ifstream in(entry.path());
      for (auto& i : json::parse(in)) {
        const std::string id = i.at("erratum").get<std::string>();
        if (!meta.count(id)) {
          std::cerr << "audit: FAIL impact of unknown erratum " << id << '\n';
          ++problems;
          continue;
        }
        if (!impact_of.count(id)) impact_of[id] = json::array();
        impact_of[id].push_back(i);
      }
    }

  // Children of each erratum (those that inherit from it).
  std::map<std::string, std::vector<std::string>> children;
  for (const auto& id : order)
    for (const auto& parent : meta.at(id).inherits) children[parent].push_back(id);
  std::function<void(const std::string&, std::vector<std::string>&)> downstream =
      [&](const std::string& id, std::vector<std::string>& acc) {
        for (const auto& c : children[id]) {
          for (const auto& k : rows_of[c]) acc.push_back(k);
          if (impact_of.count(c))
            for (const auto& i : impact_of.at(c)) acc.push_back(i.at("key").get<std::string>());
          downstream(c, acc);
        }
      };

  // The register of conclusions (validation/conclusions.tsv -> conclusions.json).
  struct Conclusion {
    std::string id, section, statement;
    long paragraph{}, start{}, words{};
    std::string sha1;
    std::vector<std::string> rows; // a leading '!': the row's failure supports the conclusion
    Truth printed, corrected;
    Truth lattice; // the finding A/lattice/<id> of aero_models: the conclusion with vortex-lattice slopes
  };
  std::vector<Conclusion> conclusions;
  {
    std::map<std::string, const json*> by_key;
    for (const auto& r : all) by_key[r.at("key").get<std::string>()] = &r;
    std::set<std::string> changed_by_impact;
    for (const auto& [id, list] : impact_of)
      for (const auto& i : list)
        if (i.at("conclusion_changed").get<bool>()) changed_by_impact.insert(i.at("key").get<std::string>());
    const walters::data::Table t(conclusions_file);
    for (std::size_t i = 0; i < t.size(); ++i) {
      Conclusion c{t.text(i, "id"), t.text(i, "section"), t.text(i, "statement"), std::stol(t.text(i, "paragraph")),
                   std::stol(t.text(i, "start")), std::stol(t.text(i, "words")), t.text(i, "sha1"),
                   split(t.text(i, "rows"), ','), std::nullopt, std::nullopt, std::nullopt};
      if (const auto lt = by_key.find("A/lattice/" + c.id); lt != by_key.end() && lt->second->at("verdict").is_string()) {
        const std::string v = lt->second->at("verdict").get<std::string>();
        if (v == "finding-holds" || v == "finding-fails") c.lattice = v == "finding-holds";
      }
      Truth p_claims = true, c_claims = true, p_values = true, c_values = true;
      bool any_claim = false;
      for (const auto& entry : c.rows) {
        const bool negated = !entry.empty() && entry.front() == '!';
        const std::string key = negated ? entry.substr(1) : entry;
        const auto it = by_key.find(key);
        if (it == by_key.end()) {
          std::cerr << "audit: FAIL conclusion " << c.id << " rests on " << key << ", which is not in the ledger\n";
          ++problems;
          continue;
        }
        RowBearing b = row_bearing(*it->second, changed_by_impact.count(key) > 0);
        if (negated) {
          if (b.printed) b.printed = !*b.printed;
          if (b.corrected) b.corrected = !*b.corrected;
        }
        if (b.truth_valued) {
          any_claim = true;
          p_claims = truth_and(p_claims, b.printed);
          c_claims = truth_and(c_claims, b.corrected);
        } else {
          p_values = truth_and(p_values, b.printed);
          c_values = truth_and(c_values, b.corrected);
        }
      }
      c.printed = any_claim ? p_claims : p_values;
      c.corrected = any_claim ? c_claims : c_values;
      conclusions.push_back(std::move(c));
    }
  }
  auto rests_on = [](const Conclusion& c, const std::string& key) {
    return std::any_of(c.rows.begin(), c.rows.end(), [&](const std::string& e) {
      return e == key || (!e.empty() && e.front() == '!' && e.substr(1) == key);
    });
  };
  std::map<std::string, std::vector<std::string>> conclusions_of; // erratum -> conclusion ids reached
  std::map<std::string, std::vector<std::string>> errata_reaching; // conclusion -> errata

  json ej = json::array();
  std::ostringstream md, dot;
  md << "\n## Root errata\n\n"
     << "Each independent error of the thesis (an erratum that inherits from no other), its kind, the "
        "rows it explains directly, the rows and claims it propagates to (through the errata that "
        "inherit from it and through the recomputed impact) and whether a conclusion of the thesis "
        "changes when the corrected value is carried downstream. Machine-readable: `errata.json`; "
        "evidence: docs/errata.md.\n\n"
     << "| root erratum | kind | rows explained | propagates to | conclusions reached | conclusion changed | smallest reading |\n"
     << "|---|---|---|---|---|---|---|\n";
  dot << "digraph errata {\n  rankdir=LR;\n  node [fontsize=10, fontname=\"sans\"];\n";
  std::size_t roots = 0, changed = 0;
  for (const auto& id : order) {
    const Meta& m = meta.at(id);
    json impact = impact_of.count(id) ? impact_of.at(id) : json::array();
    bool conclusion = false;
    for (const auto& i : impact) conclusion = conclusion || i.at("conclusion_changed").get<bool>();
    // A conclusion changed by an erratum that inherits from this one counts for this one too.
    std::function<bool(const std::string&)> child_changed = [&](const std::string& e) {
      for (const auto& c : children[e]) {
        if (impact_of.count(c))
          for (const auto& i : impact_of.at(c))
            if (i.at("conclusion_changed").get<bool>()) return true;
        if (child_changed(c)) return true;
      }
      return false;
    };
    const bool via_children = child_changed(id);
    std::vector<std::string> prop;
    downstream(id, prop);
    for (const auto& i : impact) prop.push_back(i.at("key").get<std::string>());
    std::sort(prop.begin(), prop.end());
    prop.erase(std::unique(prop.begin(), prop.end()), prop.end());
    std::vector<std::string> checked;
    for (const auto& c : conclusions) {
      const bool reached =
          std::any_of(rows_of[id].begin(), rows_of[id].end(), [&](const std::string& k) { return rests_on(c, k); }) ||
          std::any_of(prop.begin(), prop.end(), [&](const std::string& k) { return rests_on(c, k); });
      if (!reached) continue;
      checked.push_back(c.id);
      errata_reaching[c.id].push_back(id);
    }
    conclusions_of[id] = checked;
    ej.push_back({{"id", id},
                  {"kind", m.kind},
                  {"inherits", m.inherits},
                  {"rows", rows_of[id]},
                  {"impact", impact},
                  {"conclusion_changed", conclusion},
                  {"note", m.note},
                  {"title", titles.count(id) ? titles.at(id) : ""},
                  {"unique", m.unique},
                  {"smallest_reading", m.smallest},
                  {"transcription", m.transcription},
                  {"propagates_to", prop},
                  {"downstream_conclusion_changed", conclusion || via_children},
                  {"conclusions_checked", checked}});
    const bool root = m.inherits.empty();
    dot << "  \"" << id << "\" [shape=box, style=" << (root ? "\"filled,bold\"" : "filled")
        << ", fillcolor=\"" << (conclusion ? "#f4a582" : root ? "#fddbc7" : "#f7f7f7") << "\"];\n";
    for (const auto& p : m.inherits) dot << "  \"" << p << "\" -> \"" << id << "\" [style=dashed];\n";
    for (const auto& k : rows_of[id]) dot << "  \"" << id << "\" -> \"" << k << "\";\n";
    for (const auto& i : impact)
      dot << "  \"" << i.at("key").get<std::string>() << "\" [shape=" << (i.at("conclusion_changed").get<bool>() ? "doubleoctagon" : "diamond")
          << "];\n  \"" << id << "\" -> \"" << i.at("key").get<std::string>() << "\" [color=\"#b2182b\"];\n";
    if (!root) continue;
    ++roots;
    changed += conclusion || via_children ? 1 : 0;
    std::string direct, down;
    for (const auto& k : rows_of[id]) direct += (direct.empty() ? "" : ", ") + ("`" + k + "`");
    for (const auto& k : prop) down += (down.empty() ? "" : ", ") + ("`" + k + "`");
    std::string reached;
    for (const auto& c : checked) reached += (reached.empty() ? "" : ", ") + ("`" + c + "`");
    md << "| " << id << " | " << m.kind << " | " << (direct.empty() ? "— (no row cites it)" : direct) << " | "
       << (down.empty() ? "—" : down) << " | " << (reached.empty() ? "— (none rests on its rows)" : reached) << " | "
       << (conclusion ? "**yes**" : via_children ? "**yes** (through an inheriting erratum)" : "no") << " | "
       << cell(json(m.smallest)) << " |\n";
  }
  dot << "}\n";
  md << "\n" << roots << " root errata of " << order.size() << " erratum ids; " << changed
     << " change a conclusion when corrected. Graph (boxes: errata, bold = root, dark = conclusion "
        "changed; dashed: inherits; ellipses: rows citing the erratum; diamonds: recomputed impact, "
        "double octagon where a conclusion changes): `figures/errata.dot`.\n\n";
  std::ostringstream search_md;
  // The systematic reading search, row by row.
  search_md << "## Reading search\n\n"
     << "Every row searched with the catalogue of slips of `validation/support/reading_search.hpp` (alone "
        "and in pairs) and, for traced rows, over their intermediates (`trace_search.hpp`): the readings tried (both "
        "catalogues), those of the input catalogue that reproduce the print (one slip / two slips), those of the traced "
        "search, the number chance alone would give (a tenth of the readings within ten tolerances) and the verdict.\n\n"
     << "| key | readings tried | hits (1 slip / 2 slips) | hits over the trace | expected by chance | verdict |\n|---|---|---|---|---|---|\n";
  std::size_t searched = 0, total_tried = 0;
  for (const auto& r : all) {
    if (!r.contains("search") || !r.at("search").is_object()) continue;
    ++searched;
    std::size_t one = 0, two = 0;
    for (const auto& v : r.at("variants")) {
      const std::string l = v.at("label").get<std::string>();
      if (l.rfind("search: 1 slip", 0) == 0) ++one;
      if (l.rfind("search: 2 slips", 0) == 0) ++two;
    }
    const auto& se = r.at("search");
    total_tried += se.at("tried").get<std::size_t>();
    std::ostringstream chance;
    chance << std::setprecision(3) << se.at("near").get<double>() / 10.0;
    const std::string traced = se.contains("intermediates") ? std::to_string(se.at("intermediates").at("hits").get<std::size_t>()) : "—";
    search_md << "| `" << r.at("key").get<std::string>() << "` | " << se.at("tried").get<std::size_t>() << " | " << one
       << " / " << two << " | " << traced << " | " << chance.str() << " | " << cell(r.at("verdict")) << " |\n";
  }
  search_md << "\n" << searched << " rows searched, " << total_tried << " readings in all.\n\n";
  search_md << joint_readings_markdown(all);
  search_md << recall_markdown(out, problems);
  fs::create_directories(out / "figures");
  std::ofstream(out / "figures" / "errata.dot") << dot.str();
  std::ofstream(out / "errata.json") << ej.dump(2) << '\n';
  static const bool have_dot = std::system("command -v dot >/dev/null 2>&1") == 0;
  if (have_dot) {
    const std::string cmd = "dot -Tsvg '" + (out / "figures" / "errata.dot").string() + "' -o '" +
                            (out / "figures" / "errata.svg").string() + "'";
    if (std::system(cmd.c_str()) == 0) md << "\\image html errata.svg\n\n";
  }
  // conclusions.json and the register that opens audit.md.
  json cj = json::array();
  std::ostringstream reg;
  reg << "## The thesis's conclusions\n\n"
         "Every conclusion of Chapters 5 and 6, in the project's words, with where the thesis states it, the rows "
         "it rests on and whether it holds as printed and once every erratum is corrected (computed from those "
         "rows' verdicts and the errata's recomputed impact; undetermined where a row depends on an input the "
         "thesis does not state), and whether it holds with the thesis's lift-curve slopes replaced by the "
         "vortex lattice's (the project's findings A/lattice/..., Section 6.2). Machine-readable: `conclusions.json`.\n\n"
         "| conclusion | stated in | rests on | holds as printed | holds corrected | holds with the vortex lattice | errata reaching it |\n"
         "|---|---|---|---|---|---|---|\n";
  std::size_t same = 0;
  for (const auto& c : conclusions) {
    auto as_json = [](Truth t) { return t ? json(*t) : json(nullptr); };
    cj.push_back({{"id", c.id},
                  {"section", c.section},
                  {"paragraph", c.paragraph},
                  {"quote_span", {{"start", c.start}, {"words", c.words}, {"sha1", c.sha1}}},
                  {"statement", c.statement},
                  {"rows", c.rows},
                  {"holds_as_printed", as_json(c.printed)},
                  {"holds_corrected", as_json(c.corrected)},
                  {"holds_vortex_lattice", as_json(c.lattice)},
                  {"errata", errata_reaching[c.id]}});
    same += c.printed == c.corrected ? 1 : 0;
    std::string rows, errata;
    for (const auto& k : c.rows) {
      const std::string key = !k.empty() && k.front() == '!' ? k.substr(1) : k;
      rows += (rows.empty() ? "" : ", ") + std::string(key == k ? "" : "not ") + "\\ref audit-" + doxygen_label(key) +
              " \"" + key + "\"";
    }
    for (const auto& e : errata_reaching[c.id]) errata += (errata.empty() ? "" : ", ") + e;
    reg << "| `" << c.id << "`: " << cell(json(c.statement)) << " | Section " << c.section << ", paragraph "
        << c.paragraph << " | " << rows << " | " << truth_text(c.printed) << " | " << truth_text(c.corrected)
        << " | " << truth_text(c.lattice) << " | " << (errata.empty() ? "—" : errata) << " |\n";
  }
  reg << "\n" << conclusions.size() << " conclusions; " << same << " have the same outcome as printed and corrected.\n";
  std::ofstream(out / "conclusions.json") << cj.dump(2) << '\n';
  return {md.str() + search_md.str(), reg.str()};
}

// A Doxygen label from an id: letters, digits, '_' and '-' kept, anything else becomes '_'
// ("T5.1/FVS/AR" -> "T5_1_FVS_AR"). scripts/docs-pages uses the same rule for its links.
std::string doxygen_label(std::string id) {
  for (char& c : id)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) c = '_';
  return id;
}

std::string cell(const json& v, int digits) {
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

std::string verdict_of(const json& r) { return r.at("verdict").is_string() ? r.at("verdict").get<std::string>() : "missing"; }

// The headline counts: the thesis's rows by verdict and by whether an erratum explains them,
// then the findings apart (never counted among the thesis's failures).
std::string verdict_counts(const json& all) {
  std::map<std::string, std::pair<int, int>> n; // verdict -> {with an erratum id, without}
  for (const auto& r : all) (r.at("erratum").is_string() ? n[verdict_of(r)].first : n[verdict_of(r)].second)++;
  std::ostringstream md;
  int thesis = 0, not_as_printed = 0, explained = 0, findings = 0;
  md << "Rows that test the thesis (a printed value or a statement located in its text), by verdict and by "
        "whether an erratum of \\ref errata explains them:\n\n"
     << "| verdict | rows | with an erratum | without an erratum |\n|---|---|---|---|\n";
  for (const auto& v : walters::audit::verdicts()) {
    if (walters::audit::is_finding(v)) continue;
    const auto [with, without] = n[v];
    md << "| " << v << " | " << with + without << " | " << with << " | " << without << " |\n";
    thesis += with + without;
    if (v == "erratum" || v == "not-reproduced" || v == "claim-fails") {
      not_as_printed += with + without;
      explained += with;
    }
  }
  if (n.count("missing")) md << "| (no record) | " << n["missing"].first + n["missing"].second << " | | |\n";
  for (const auto& v : {"finding-holds", "finding-fails"}) findings += n[v].first + n[v].second;
  std::string ties;
  for (const auto& r : all)
    if (r.contains("tie") && r.at("tie").is_boolean() && r.at("tie").get<bool>())
      ties += (ties.empty() ? "" : ", ") + ("`" + r.at("key").get<std::string>() + "`");
  md << "\n" << thesis << " rows test the thesis; " << not_as_printed
     << " of them do not hold as printed (erratum, not-reproduced, claim-fails), " << explained
     << " of those with an erratum that explains or checks them. " << findings
     << " further rows are the project's own findings (finding-holds " << n["finding-holds"].first + n["finding-holds"].second
     << ", finding-fails " << n["finding-fails"].first + n["finding-fails"].second
     << "): checks of things the thesis does not state, listed apart under Findings and never counted "
        "among the thesis's failures.\n";
  if (!ties.empty())
    md << "\nRounding ties (the value lies exactly half a unit from the print, which is one of its two "
          "roundings; both are recorded as variants): " << ties << ".\n";
  return md.str();
}

// The findings: what the project checks beyond the thesis's statements, each with its basis.
std::string findings_table(const json& all) {
  std::ostringstream md;
  md << "\n## Findings\n\n"
        "Checks of things the thesis does not state: the project's own findings, with the basis of each "
        "(what is tested and why). They are not claims of the thesis, and a failing finding is not an "
        "error of the thesis.\n\n"
     << "| row | what is tested | computed | verdict | basis and note |\n|---|---|---|---|---|\n";
  std::size_t count = 0;
  for (const auto& r : all) {
    if (!walters::audit::is_finding(verdict_of(r))) continue;
    ++count;
    const std::string key = r.at("key").get<std::string>();
    std::string basis = r.contains("basis") && r.at("basis").is_string() ? r.at("basis").get<std::string>() : "";
    std::string fn = r.at("function").get<std::string>();
    if (!fn.empty()) fn += "(). ";
    std::string verdict = cell(r.at("verdict"));
    if (r.at("erratum").is_string())
      verdict += "<br>\\ref " + doxygen_label(r.at("erratum").get<std::string>()) + " \"" + cell(r.at("erratum")) + "\"";
    md << "| \\anchor audit-" << doxygen_label(key) << " `" << cell(json(key)) << "`<br>" << cell(r.at("source"))
       << " | " << cell(r.at("quantity")) << " | " << cell(r.at("computed")) << " | " << verdict << " | **Basis:** "
       << cell(json(basis)) << " " << fn << cell(r.at("note")) << " |\n";
  }
  if (count == 0) md << "| — | no findings | | | |\n";
  return md.str();
}

} // namespace

int main(int argc, char** argv) try {
  fs::path ledger_dir = WALTERS_LEDGER_DIR, out = WALTERS_DEFAULT_AUDIT_DIR,
           errata = WALTERS_ERRATA_MD, items_file = WALTERS_ITEMS_TSV,
           kinds_file = WALTERS_ERRATA_TSV, conclusions_file = WALTERS_CONCLUSIONS_TSV;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--ledger") ledger_dir = argv[i + 1];
    else if (flag == "--out") out = argv[i + 1];
    else if (flag == "--errata") errata = argv[i + 1];
    else if (flag == "--items") items_file = argv[i + 1];
    else if (flag == "--errata-kinds") kinds_file = argv[i + 1];
    else if (flag == "--conclusions") conclusions_file = argv[i + 1];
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
  for (const auto& entry : records) {
    const auto& key = entry.first;
    if (std::none_of(ledger.begin(), ledger.end(), [&](const auto& row) { return row.key == key; })) {
      std::cerr << "audit: FAIL record " << key << " has no ledger row\n";
      ++problems;
    }
  }

  fs::create_directories(out);
  const ErrataSummary errata_summary = errata_and_rules(all, errata, kinds_file, conclusions_file, out, problems);
  by_section.clear(); // again, with the claim citations added by errata_and_rules
  for (std::size_t i = 0; i < ledger.size(); ++i)
    by_section[section_of(ledger[i].source, item_section)].push_back(all[i]);
  std::ofstream(out / "audit.json") << all.dump(2) << '\n';

  std::ofstream md(out / "audit.md");
  md << "# Audit report {#audit}\n\n"
     << "Every number the thesis prints that this project has ledgered, recomputed from the "
        "thesis's equations and stated inputs. Generated by `walters_audit_runner` from "
     << ledger.size() << " ledger rows (validation/ledger/); machine-readable twin: `audit.json`. "
        "Each row has an anchor named after its key; erratum ids link to \\ref errata. Tolerances are half a unit in the last "
        "printed digit unless the note says otherwise.\n\n"
     << errata_summary.register_md << "\n## Rows by verdict\n\n" << verdict_counts(all) << errata_summary.markdown
     << findings_table(all);
  for (const auto& [section, rows] : by_section) {
    // Five columns (readable at laptop width); each row carries a stable anchor named after
    // its key and links its erratum (anchors: see doxygen_label()).
    md << "\n## Section " << section << "\n\n"
       << "| row | printed | computed (± tolerance) | verdict | function and note |\n"
       << "|---|---|---|---|---|\n";
    for (const auto& r : rows) {
      if (r.at("verdict").is_string() && walters::audit::is_finding(r.at("verdict").get<std::string>()))
        continue; // in the findings table
      std::string fn = r.at("function").get<std::string>();
      if (!fn.empty()) fn += "(). ";
      std::string note = r.at("note").get<std::string>();
      for (const auto& v : r.at("variants")) {
        if (!v.at("matches_printed").get<bool>()) continue;
        const std::string label = v.at("label").get<std::string>();
        const bool rejected = v.contains("rejected_because") && v.at("rejected_because").is_string();
        if (rejected && label.rfind("search", 0) == 0) continue; // "search: ...", "search (intermediates): ...": summarised below
        note += (note.empty() || note.back() == '.' ? " " : ". ") +
                std::string(rejected ? "Reading that matches the print, rejected: " : "Reading that matches the print: ") +
                label + " = " + cell(v.at("computed")) +
                (rejected ? " (" + v.at("rejected_because").get<std::string>() + ")" : std::string()) + ".";
      }
      if (r.contains("quote_span") && r.at("quote_span").is_object()) {
        const auto& q = r.at("quote_span");
        note += (note.empty() || note.back() == '.' ? " " : ". ") + std::string("Stated in Section ") +
                q.at("section").get<std::string>() + ", paragraph " + std::to_string(q.at("paragraph").get<long>()) +
                " (thesis words " + std::to_string(q.at("start").get<long>()) + "-" +
                std::to_string(q.at("start").get<long>() + q.at("words").get<long>() - 1) + ").";
      }
      if (r.contains("search") && r.at("search").is_object())
        note += (note.empty() || note.back() == '.' ? " " : ". ") + std::string("Reading search: ") +
                std::to_string(r.at("search").at("tried").get<std::size_t>()) + " readings tried, " +
                std::to_string(r.at("search").at("hits").get<std::size_t>()) +
                " reproduce the print (listed in audit.json).";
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
