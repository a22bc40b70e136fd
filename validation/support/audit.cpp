#include "audit.hpp"
#include "tsv.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#ifndef WALTERS_LEDGER_DIR
#error "WALTERS_LEDGER_DIR must be defined by the build"
#endif
#ifndef WALTERS_CLAIMS_TSV
#error "WALTERS_CLAIMS_TSV must be defined by the build"
#endif

namespace walters::audit {
namespace fs = std::filesystem;

namespace {

std::vector<std::string> split_tabs(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, '\t')) out.push_back(cell);
  if (!line.empty() && line.back() == '\t') out.emplace_back();
  return out;
}

std::string trim(std::string s) {
  const auto first = s.find_first_not_of(" \r\n");
  const auto last = s.find_last_not_of(" \r\n");
  return first == std::string::npos ? std::string() : s.substr(first, last - first + 1);
}

// gnuplot's Symbol-font markup ("{/Symbol a}") becomes UTF-8 Greek ("α"): SVG viewers have
// no Symbol font and would show the Latin letter.
std::string greek_utf8(const std::string& text) {
  static const std::map<char, std::string> greek{
      {'a', "α"}, {'b', "β"}, {'c', "χ"}, {'d', "δ"}, {'e', "ε"}, {'f', "φ"}, {'g', "γ"},
      {'h', "η"}, {'i', "ι"}, {'j', "ϕ"}, {'k', "κ"}, {'l', "λ"}, {'m', "μ"}, {'n', "ν"},
      {'o', "ο"}, {'p', "π"}, {'q', "θ"}, {'r', "ρ"}, {'s', "σ"}, {'t', "τ"}, {'u', "υ"},
      {'v', "ϖ"}, {'w', "ω"}, {'x', "ξ"}, {'y', "ψ"}, {'z', "ζ"}, {'D', "Δ"}, {'F', "Φ"},
      {'G', "Γ"}, {'L', "Λ"}, {'P', "Π"}, {'Q', "Θ"}, {'S', "Σ"}, {'W', "Ω"}, {'X', "Ξ"},
      {'Y', "Ψ"}, {'U', "ϒ"}};
  static const std::string open = "{/Symbol ";
  std::string out;
  std::size_t at = 0;
  while (true) {
    const auto start = text.find(open, at);
    const auto end = start == std::string::npos ? start : text.find('}', start);
    if (end == std::string::npos) break;
    out += text.substr(at, start - at);
    for (const char c : text.substr(start + open.size(), end - start - open.size())) {
      const auto it = greek.find(c);
      out += it == greek.end() ? std::string(1, c) : it->second;
    }
    at = end + 1;
  }
  return out + text.substr(at);
}

nlohmann::ordered_json optional_number(const std::optional<double>& v) {
  if (!v || !std::isfinite(*v)) return nullptr;
  return *v;
}

} // namespace

nlohmann::ordered_json to_json(const Record& r) {
  nlohmann::ordered_json j;
  j["key"] = r.row.key;
  j["source"] = r.row.source;
  j["quantity"] = r.row.quantity;
  j["printed"] = r.row.printed ? nlohmann::ordered_json(*r.row.printed) : nlohmann::ordered_json(nullptr);
  j["unit"] = r.row.unit;
  j["computed"] = optional_number(r.computed);
  j["tolerance"] = optional_number(r.tolerance);
  j["verdict"] = r.verdict;
  j["erratum"] = r.erratum ? nlohmann::ordered_json(*r.erratum) : nlohmann::ordered_json(nullptr);
  j["function"] = r.function;
  j["note"] = r.note;
  j["program"] = r.row.program;
  j["expected_verdict"] = r.row.expect;
  nlohmann::ordered_json variants = nlohmann::ordered_json::array();
  for (const auto& v : r.variants)
    variants.push_back({{"label", v.label},
                        {"computed", optional_number(v.computed)},
                        {"matches_printed", v.matches_printed},
                        {"rejected_because", v.rejected_because.empty()
                                                 ? nlohmann::ordered_json(nullptr)
                                                 : nlohmann::ordered_json(v.rejected_because)}});
  j["variants"] = variants;
  if (r.search || r.search_trace.is_object()) {
    // tried, near and hits count both catalogues; `intermediates` is the traced share.
    std::size_t tried = r.search ? r.search->tried : 0, near = r.search ? r.search->near : 0,
                hits = r.search ? r.search->hits : 0;
    if (r.search_trace.is_object()) {
      const auto& in = r.search_trace.at("intermediates");
      tried += in.at("tried").get<std::size_t>();
      near += in.at("near").get<std::size_t>();
      hits += in.at("hits").get<std::size_t>();
    }
    j["search"] = {{"tried", tried}, {"near", near}, {"hits", hits}};
    if (r.search_trace.is_object())
      for (const auto& [k, v] : r.search_trace.items()) j["search"][k] = v;
  } else {
    j["search"] = nullptr;
  }
  if (!r.trace.is_null()) j["trace"] = r.trace;
  j["tie"] = r.tie;
  j["basis"] = r.basis.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(r.basis);
  if (r.quote_span)
    j["quote_span"] = {{"start", r.quote_span->start},     {"words", r.quote_span->words},
                       {"sha1", r.quote_span->sha1},       {"section", r.quote_span->section},
                       {"paragraph", r.quote_span->paragraph}};
  else
    j["quote_span"] = nullptr;
  return j;
}

std::vector<LedgerRow> read_ledger(const fs::path& folder) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(folder))
    if (entry.path().extension() == ".tsv") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  static const std::vector<std::string> header{"key",  "source",  "quantity", "printed",
                                               "unit", "program", "expect"};
  std::vector<LedgerRow> rows;
  std::set<std::string> keys;
  for (const auto& file : files) {
    std::ifstream in(file);
    std::string line;
    int number = 0;
    bool seen_header = false;
    while (std::getline(in, line)) {
      ++number;
      if (trim(line).empty() || line.front() == '#') continue;
      const auto cells = split_tabs(line);
      const auto where = file.filename().string() + ":" + std::to_string(number);
      if (!seen_header) {
        if (cells != header) throw std::runtime_error(where + ": ledger header must be key..expect");
        seen_header = true;
        continue;
      }
      if (cells.size() != header.size())
        throw std::runtime_error(where + ": expected 7 tab-separated cells, got " +
                                 std::to_string(cells.size()));
      LedgerRow row{cells[0], cells[1], cells[2], std::nullopt, cells[4], cells[5], cells[6]};
      if (!cells[3].empty()) row.printed = cells[3];
      if (!keys.insert(row.key).second) throw std::runtime_error(where + ": duplicate key " + row.key);
      if (std::find(verdicts().begin(), verdicts().end(), row.expect) == verdicts().end())
        throw std::runtime_error(where + ": unknown expected verdict '" + row.expect + "'");
      rows.push_back(std::move(row));
    }
  }
  return rows;
}

std::map<std::string, ClaimLocation> read_claim_locations(const fs::path& file) {
  const data::Table t(file);
  std::map<std::string, ClaimLocation> out;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const std::string key = t.text(i, "key"), basis = t.text(i, "basis");
    const bool has_span = t.text(i, "start") != "-";
    if (has_span == (basis != "-"))
      throw std::runtime_error(file.string() + ": " + key + " needs either a quote span or a basis, not " +
                               (has_span ? "both" : "neither"));
    ClaimLocation loc;
    if (has_span)
      loc.span = QuoteSpan{std::stol(t.text(i, "start")), std::stol(t.text(i, "words")), t.text(i, "sha1"),
                           t.text(i, "section"), std::stol(t.text(i, "paragraph"))};
    else
      loc.basis = basis;
    if (!out.emplace(key, loc).second) throw std::runtime_error(file.string() + ": " + key + " listed twice");
  }
  return out;
}

std::vector<std::string> read_erratum_ids(const fs::path& errata_md) {
  std::ifstream in(errata_md);
  if (!in) throw std::runtime_error("cannot read " + errata_md.string());
  std::vector<std::string> ids;
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("## ", 0) != 0) continue;
    std::istringstream words(line.substr(3));
    std::string id;
    words >> id;
    if (id.rfind("E-", 0) == 0) {
      if (!id.empty() && id.back() == ':') id.pop_back();
      ids.push_back(id);
    }
  }
  return ids;
}

std::string format_number(double value, int significant_digits) {
  std::ostringstream out;
  out.precision(significant_digits);
  out << value;
  return out.str();
}

double printed_value(const std::string& text) {
  std::size_t used = 0;
  const double v = std::stod(text, &used);
  if (used != text.size()) throw std::invalid_argument("not a plain number: '" + text + "'");
  return v;
}

double half_unit_tolerance(const std::string& text) { return search_detail::half_unit(text); }

Session::Session(std::string program, int argc, char** argv)
    : program_(std::move(program)), out_(WALTERS_DEFAULT_AUDIT_DIR), errata_(WALTERS_ERRATA_MD) {
  fs::path ledger = WALTERS_LEDGER_DIR, claims = WALTERS_CLAIMS_TSV;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--ledger") ledger = argv[i + 1];
    else if (flag == "--claims") claims = argv[i + 1];
    else if (flag == "--out") out_ = argv[i + 1];
    else if (flag == "--errata") errata_ = argv[i + 1];
    else throw std::invalid_argument("unknown option " + flag);
  }
  for (auto& row : read_ledger(ledger))
    if (row.program == program_) rows_.push_back(std::move(row));
  locations_ = read_claim_locations(claims);
  fs::create_directories(out_ / "records");
  fs::create_directories(out_ / "figures");
}

const LedgerRow& Session::row(const std::string& key) const {
  for (const auto& r : rows_)
    if (r.key == key) return r;
  throw std::invalid_argument(program_ + ": no ledger row '" + key + "' for this program");
}

Record& Session::fresh(const std::string& key) {
  if (records_.count(key)) throw std::logic_error(program_ + ": row '" + key + "' recorded twice");
  Record& r = records_[key];
  r.row = row(key);
  return r;
}

namespace {
// Half a unit from the print to the 12 significant digits of the evaluation: a rounding tie.
bool rounding_tie(double value, const std::string& printed) {
  return std::abs(std::abs(value - printed_value(printed)) - half_unit_tolerance(printed)) <=
         1e-12 * std::max(1.0, std::abs(value));
}

// A reading matches the print within the row's tolerance, or as a rounding tie (labelled so).
bool reading_matches(const Record& r, double value, std::string& label) {
  if (!r.row.printed) return false;
  if (std::abs(value - printed_value(*r.row.printed)) <= r.tolerance.value_or(0.0)) return true;
  if (!rounding_tie(value, *r.row.printed)) return false;
  label += " (a rounding tie: exactly half a unit from the print, which is one of its two roundings)";
  return true;
}
} // namespace

Record& Session::compare(const std::string& key, double computed, const std::string& function,
                         const std::string& note, double extra_tolerance) {
  Record& r = fresh(key);
  if (!r.row.printed) throw std::logic_error(key + ": compare() needs a printed value");
  r.computed = computed;
  const double half = half_unit_tolerance(*r.row.printed), print = printed_value(*r.row.printed);
  r.tolerance = half + extra_tolerance;
  const double off = std::abs(computed - print);
  r.verdict = off <= *r.tolerance ? "reproduced" : "not-reproduced";
  r.function = function;
  r.note = note;
  // A rounding tie: the value lies exactly half a unit from the print (to the 12 significant
  // digits of its evaluation), so the print is one of its two roundings. Recorded with both
  // readings; the half unit is inside the tolerance, so no widening is needed.
  if (extra_tolerance == 0.0 && rounding_tie(computed, *r.row.printed)) {
    r.tie = true;
    r.verdict = "reproduced";
    const double other = print + (computed > print ? 2.0 : -2.0) * half;
    const bool towards_zero = std::abs(print) < std::abs(other);
    r.variants.push_back({std::string("rounding tie: rounded half ") + (towards_zero ? "towards zero (as truncation)" : "away from zero"),
                          print, true, ""});
    r.variants.push_back({std::string("rounding tie: rounded half ") + (towards_zero ? "away from zero" : "towards zero (as truncation)"),
                          other, false, ""});
    r.note += (r.note.empty() ? "" : "; ") + std::string("a rounding tie: the value is exactly half a unit from the print, which is its rounding half ") +
              (towards_zero ? "towards zero (the other rounding prints " : "away from zero (the other rounding prints ") +
              format_number(other, 12) + ")";
  }
  return r;
}

Record& Session::explain(const std::string& key, const std::string& erratum_id,
                         const std::string& label, double variant_value) {
  Record& r = records_.at(key);
  std::string text = label;
  const bool matches = reading_matches(r, variant_value, text);
  r.variants.push_back({text, variant_value, matches, ""});
  if (matches && r.verdict == "not-reproduced") {
    r.verdict = "erratum";
    r.erratum = erratum_id;
  }
  return r;
}

Record& Session::tried(const std::string& key, const std::string& label, double variant_value,
                       const std::string& rejected_because) {
  Record& r = records_.at(key);
  std::string text = label;
  const bool matches = reading_matches(r, variant_value, text);
  r.variants.push_back({text, variant_value, matches, matches ? rejected_because : std::string()});
  return r;
}

std::string chance_statement(const SearchHit& hit, const SearchResult& result) {
  std::ostringstream s;
  s << "a " << (hit.slips == 1 ? "one" : "two") << "-slip reading of the systematic search with no "
    << "independent evidence: " << result.hits.size() << " of " << result.tried
    << " readings reproduce the print, and " << result.near
    << " lie within ten tolerances, so about " << format_number(result.chance(), 2)
    << " hits are expected by chance alone";
  return s.str();
}

Record& Session::search(const std::string& key, const std::vector<SearchInput>& inputs,
                        const std::function<double(const std::vector<double>&)>& f,
                        const std::function<std::string(const SearchHit&, const SearchResult&)>& judge) {
  Record& r = records_.at(key);
  if (!r.row.printed || !r.tolerance) throw std::logic_error(key + ": search() needs a compared row");
  const SearchResult res = search_readings(*r.row.printed, *r.tolerance, inputs, f);
  if (r.computed && std::abs(res.base - *r.computed) > 1e-9 * std::max(1.0, std::abs(*r.computed)))
    throw std::logic_error(key + ": the search's computation gives " + format_number(res.base, 10) +
                           " at the unchanged inputs, the row " + format_number(*r.computed, 10));
  r.search = SearchSummary{res.tried, res.near, res.hits.size()};
  for (const auto& h : res.hits) {
    std::string label = std::string(h.slips == 1 ? "search: 1 slip: " : "search: 2 slips: ") + h.label;
    if (h.target != printed_value(*r.row.printed)) label += " (compared with " + format_number(h.target, 8) + ")";
    std::string why = judge ? judge(h, res) : chance_statement(h, res);
    if (why.empty()) why = chance_statement(h, res);
    r.variants.push_back({label, h.value, true, why});
  }
  return r;
}

void Session::trace_search(const std::vector<std::string>& keys, const TracedComputation& f,
                           const std::optional<JointPolicy>& policy) {
  std::vector<TracedRow> rows;
  for (const auto& k : keys) {
    Record& r = records_.at(k);
    if (!r.row.printed || !r.tolerance) throw std::logic_error(k + ": trace_search() needs a compared row");
    rows.push_back({k, *r.row.printed, *r.tolerance});
  }
  const TraceSearchResult res = search_trace(rows, f);
  for (std::size_t i = 0; i < keys.size(); ++i) {
    Record& r = records_.at(keys[i]);
    if (r.computed && std::abs(res.base[i] - *r.computed) > 1e-9 * std::max(1.0, std::abs(*r.computed)))
      throw std::logic_error(keys[i] + ": the traced computation gives " + format_number(res.base[i], 10) +
                             " at the unchanged reading, the row " + format_number(*r.computed, 10));
    nlohmann::ordered_json nodes = nlohmann::ordered_json::array();
    for (int n : res.depends[i]) {
      const auto& node = res.nodes[static_cast<std::size_t>(n)];
      nlohmann::ordered_json inputs = nlohmann::ordered_json::array();
      for (int m : node.inputs) inputs.push_back(res.nodes[static_cast<std::size_t>(m)].label());
      nodes.push_back({{"name", node.label()},
                       {"value", node.value},
                       {"inputs", inputs},
                       {"printed", node.printed ? nlohmann::ordered_json(*node.printed) : nlohmann::ordered_json(nullptr)},
                       {"stated_input", node.primary}});
    }
    r.trace = nodes;
  }
  // The joint readings, and the one accepted under the policy.
  auto not_reproduced = [&](std::size_t i) { return records_.at(keys[i]).verdict == "not-reproduced"; };
  std::vector<std::size_t> open_count(res.joint.size(), 0);
  std::size_t best = 0;
  for (std::size_t k = 0; k < res.joint.size(); ++k) {
    for (std::size_t i : res.joint[k].rows) open_count[k] += not_reproduced(i) ? 1 : 0;
    if (policy && open_count[k] >= policy->min_rows && res.joint[k].chance_decoy <= policy->max_chance)
      best = std::max(best, open_count[k]);
  }
  std::vector<bool> accepted(res.joint.size(), false);
  for (std::size_t k = 0; k < res.joint.size(); ++k)
    accepted[k] = best > 0 && open_count[k] == best && res.joint[k].chance_decoy <= policy->max_chance;
  auto joint_json = [&](std::size_t k) {
    const auto& jr = res.joint[k];
    nlohmann::ordered_json rk = nlohmann::ordered_json::array(), breaks = nlohmann::ordered_json::array();
    for (std::size_t i : jr.rows) rk.push_back(keys[i]);
    for (std::size_t i = 0; i < keys.size(); ++i)
      if (records_.at(keys[i]).verdict == "reproduced" &&
          std::abs(jr.values[i] - printed_value(rows[i].printed)) > rows[i].tolerance)
        breaks.push_back({{"key", keys[i]}, {"value", jr.values[i]}});
    std::string why;
    if (!accepted[k]) {
      if (!policy) why = "no joint explanation is taken for these rows";
      else if (open_count[k] < policy->min_rows) why = "reproduces " + std::to_string(open_count[k]) + " rows not otherwise reproduced (fewer than " + std::to_string(policy->min_rows) + ")";
      else if (jr.chance_decoy > policy->max_chance) why = "decoy chance rate " + format_number(jr.chance_decoy, 2) + " above " + format_number(policy->max_chance, 2);
      else why = "another joint reading reproduces more rows";
    }
    nlohmann::ordered_json kept = nlohmann::ordered_json::array();
    for (std::size_t i = 0; i < keys.size(); ++i)
      if (std::abs(jr.values[i] - printed_value(rows[i].printed)) <= rows[i].tolerance &&
          std::find(jr.rows.begin(), jr.rows.end(), i) == jr.rows.end())
        kept.push_back(keys[i]);
    return nlohmann::ordered_json{{"label", jr.label},
                                  {"same_as", jr.same_as},
                                  {"slips", jr.slips},
                                  {"rows", rk},
                                  {"not_reproduced_rows", open_count[k]},
                                  {"chance_decoy", jr.chance_decoy},
                                  {"chance_independent", jr.chance_independent},
                                  {"accepted", static_cast<bool>(accepted[k])},
                                  {"rejected_because", why.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(why)},
                                  {"also_within_tolerance", kept},
                                  {"breaks", breaks}};
  };
  nlohmann::ordered_json set = nlohmann::ordered_json::array();
  for (const auto& k : keys) set.push_back(k);
  for (std::size_t i = 0; i < keys.size(); ++i) {
    Record& r = records_.at(keys[i]);
    if (r.verdict == "reproduced") continue;
    const auto& rs = res.rows[i];
    nlohmann::ordered_json joint = nlohmann::ordered_json::array();
    std::string accepted_label;
    std::size_t accepted_k = 0;
    for (std::size_t k = 0; k < res.joint.size(); ++k) {
      if (std::find(res.joint[k].rows.begin(), res.joint[k].rows.end(), i) == res.joint[k].rows.end()) continue;
      joint.push_back(joint_json(k));
      if (accepted[k] && accepted_label.empty() && r.verdict == "not-reproduced") {
        accepted_label = res.joint[k].label;
        accepted_k = k;
      }
    }
    r.search_trace = {{"intermediates", {{"tried", rs.tried}, {"near", rs.near}, {"hits", rs.hit_count}}},
                      {"joint", {{"set", set}, {"readings", res.readings}, {"candidates", joint}}}};
    for (const auto& h : rs.hits) {
      std::ostringstream chance;
      chance << "a " << (h.slips == 1 ? "one" : "two") << "-slip reading of the traced search with no "
             << "independent evidence: " << rs.hit_count << " of " << rs.tried << " readings reproduce the print, and "
             << rs.near << " lie within ten tolerances, so about " << format_number(rs.chance(), 2)
             << " hits are expected by chance alone";
      std::string why = h.label == accepted_label
                            ? std::string("the accepted joint reading, listed as 'search (joint): ...'")
                            : chance.str();
      r.variants.push_back({std::string("search (intermediates): ") + (h.slips == 1 ? "1 slip: " : std::to_string(h.slips) + " slips: ") + h.label +
                                (h.target != printed_value(*r.row.printed) ? " (compared with " + format_number(h.target, 8) + ")" : ""),
                            h.value, true, why});
    }
    if (!accepted_label.empty()) {
      const auto& jr = res.joint[accepted_k];
      std::string rows_text;
      for (std::size_t m : jr.rows) rows_text += (rows_text.empty() ? "" : ", ") + keys[m];
      explain(keys[i], policy->erratum,
              "search (joint): " + jr.label + " (reproduces " + std::to_string(jr.rows.size()) + " rows together: " + rows_text +
                  "; decoy chance rate " + format_number(jr.chance_decoy, 2) + ")",
              jr.values[i]);
    }
  }
}

void Session::recall(const std::vector<std::string>& keys, const TracedComputation& f, std::size_t per_class,
                     std::uint64_t seed) {
  std::vector<TracedRow> rows;
  std::vector<std::size_t> reproduced;
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const Record& r = records_.at(keys[i]);
    if (!r.row.printed || !r.tolerance) throw std::logic_error(keys[i] + ": recall() needs a compared row");
    rows.push_back({keys[i], *r.row.printed, *r.tolerance});
    if (r.verdict == "reproduced") reproduced.push_back(i);
  }
  for (auto& t : recall_selftest(rows, reproduced, f, per_class, seed)) recall_.push_back(std::move(t));
}

void Session::impact(Impact entry) { impacts_.push_back(std::move(entry)); }

Record& Session::claim(const std::string& key, bool holds, std::optional<double> computed,
                       const std::string& function, const std::string& note) {
  const auto at = locations_.find(key);
  if (at != locations_.end() && !at->second.basis.empty())
    return finding(key, holds, computed, function, note, at->second.basis);
  Record& r = fresh(key);
  r.computed = computed;
  r.verdict = holds ? "claim-holds" : "claim-fails";
  r.function = function;
  r.note = note;
  if (at != locations_.end()) r.quote_span = at->second.span;
  return r;
}

Record& Session::finding(const std::string& key, bool holds, std::optional<double> computed,
                         const std::string& function, const std::string& note, const std::string& basis) {
  if (basis.empty()) throw std::logic_error(key + ": a finding needs a basis (what is tested and why)");
  Record& r = fresh(key);
  r.computed = computed;
  r.verdict = holds ? "finding-holds" : "finding-fails";
  r.function = function;
  r.note = note;
  r.basis = basis;
  return r;
}

Record& Session::unstated(const std::string& key, std::optional<double> computed,
                          const std::string& function, const std::string& note) {
  Record& r = fresh(key);
  r.computed = computed;
  if (r.row.printed) r.tolerance = half_unit_tolerance(*r.row.printed);
  r.verdict = "unstated-input";
  r.function = function;
  r.note = note;
  return r;
}

void Session::figure(const std::string& name, const std::string& title,
                     const std::vector<std::string>& columns,
                     const std::vector<std::vector<double>>& rows, const std::string& gnuplot_body) {
  write_figure(out_ / "figures", name, title, columns, rows, gnuplot_body, false);
  figures_.push_back(name);
}

void write_figure(const fs::path& dir, const std::string& name, const std::string& title,
                  const std::vector<std::string>& columns,
                  const std::vector<std::vector<double>>& rows, const std::string& gnuplot_body,
                  bool render) {
  {
    std::ofstream csv(dir / (name + ".csv"));
    for (std::size_t i = 0; i < columns.size(); ++i) {
      std::string name = columns[i]; // a comma would split the header cell
      std::replace(name.begin(), name.end(), ',', ';');
      csv << (i ? "," : "") << name;
    }
    csv << '\n';
    csv.precision(10);
    for (const auto& row : rows) {
      for (std::size_t i = 0; i < row.size(); ++i) {
        csv << (i ? "," : "");
        if (std::isfinite(row[i])) csv << row[i];
      }
      csv << '\n';
    }
  }
  std::ofstream gp(dir / (name + ".gp"));
  // Eight line types that stay apart in grey-scale print and for colour-blind readers:
  // the Okabe-Ito palette (no pale yellow), each with its own dash pattern and point type.
  gp << "set terminal svg size 860,600 dynamic enhanced font 'sans,12'\n"
     << "set encoding utf8\n"
     << "set output '" << name << ".svg'\n"
     << "set datafile separator ','\n"
     << "set key autotitle columnhead\n"
     << "set grid\n"
     << "set linetype 1 lc rgb '#000000' lw 2 dt 1 pt 7\n"
     << "set linetype 2 lc rgb '#D55E00' lw 2 dt 2 pt 5\n"
     << "set linetype 3 lc rgb '#0072B2' lw 2 dt 4 pt 9\n"
     << "set linetype 4 lc rgb '#009E73' lw 2 dt 5 pt 13\n"
     << "set linetype 5 lc rgb '#CC79A7' lw 2 dt 3 pt 4\n"
     << "set linetype 6 lc rgb '#E69F00' lw 2 dt (12,4,2,4,2,4) pt 6\n"
     << "set linetype 7 lc rgb '#56B4E9' lw 2 dt (2,6) pt 8\n"
     << "set linetype 8 lc rgb '#666666' lw 2 dt (16,6) pt 12\n"
     << "set linetype cycle 8\n"
     << "data = '" << name << ".csv'\n"
     << "set title \"" << greek_utf8(title) << "\" noenhanced\n"
     << greek_utf8(gnuplot_body) << '\n';
  gp.close();
  if (render) render_figures(dir, {name});
}

void render_figures(const fs::path& dir, const std::vector<std::string>& names) {
  static const bool have_gnuplot = std::system("command -v gnuplot >/dev/null 2>&1") == 0;
  if (!have_gnuplot || names.empty()) return;
  const std::string cmd = "cd '" + dir.string() + "' && gnuplot";
  FILE* pipe = popen(cmd.c_str(), "w");
  if (pipe == nullptr) throw std::runtime_error("cannot start gnuplot in " + dir.string());
  for (const auto& name : names) {
    const std::string line = "reset\nload '" + name + ".gp'\n";
    std::fputs(line.c_str(), pipe);
  }
  if (pclose(pipe) != 0) {
    std::string list;
    for (const auto& name : names) list += (list.empty() ? "" : ", ") + name + ".gp";
    throw std::runtime_error("gnuplot reported an error in " + dir.string() + " (scripts: " + list +
                             "); its message is above");
  }
}

int Session::finish() {
  render_figures(out_ / "figures", figures_);
  int problems = 0;
  const auto ids = read_erratum_ids(errata_);
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const auto& row : rows_) {
    const auto it = records_.find(row.key);
    if (it == records_.end()) {
      std::cerr << program_ << ": FAIL " << row.key << ": ledger row got no record\n";
      ++problems;
      continue;
    }
    const Record& r = it->second;
    if (r.verdict != row.expect) {
      std::cerr << program_ << ": FAIL " << row.key << ": verdict " << r.verdict
                << ", ledger expects " << row.expect;
      if (r.computed) std::cerr << " (computed " << *r.computed << ")";
      std::cerr << '\n';
      ++problems;
    }
    if ((r.verdict == "reproduced" || r.verdict == "erratum" || r.verdict == "not-reproduced") &&
        !r.computed) {
      std::cerr << program_ << ": FAIL " << row.key << ": no computed value\n";
      ++problems;
    }
    if (r.erratum && std::find(ids.begin(), ids.end(), *r.erratum) == ids.end()) {
      std::cerr << program_ << ": FAIL " << row.key << ": erratum " << *r.erratum
                << " is not defined in " << errata_.string() << '\n';
      ++problems;
    }
    if (r.verdict == "not-reproduced")
      for (const auto& v : r.variants)
        if (v.matches_printed && v.rejected_because.empty()) {
          std::cerr << program_ << ": FAIL " << row.key << ": not reproduced, but the reading '" << v.label
                    << "' reproduces the print and has no rejected_because\n";
          ++problems;
        }
    if (r.verdict == "erratum" && !r.erratum) {
      std::cerr << program_ << ": FAIL " << row.key << ": erratum verdict without an id\n";
      ++problems;
    }
    out.push_back(to_json(r));
  }
  std::ofstream(out_ / "records" / (program_ + ".json")) << out.dump(2) << '\n';
  {
    nlohmann::ordered_json imp = nlohmann::ordered_json::array();
    for (const auto& i : impacts_)
      imp.push_back({{"erratum", i.erratum}, {"key", i.key}, {"quantity", i.quantity},
                     {"as_printed", optional_number(i.as_printed)}, {"corrected", optional_number(i.corrected)},
                     {"conclusion_changed", i.conclusion_changed}, {"note", i.note}});
    fs::create_directories(out_ / "records" / "impact");
    std::ofstream(out_ / "records" / "impact" / (program_ + ".json")) << imp.dump(2) << '\n';
  }
  if (!recall_.empty()) {
    nlohmann::ordered_json rec = nlohmann::ordered_json::array();
    for (const auto& t : recall_)
      rec.push_back({{"class", t.cls}, {"row", t.row}, {"node", t.node}, {"printed", t.printed},
                     {"recovered", t.recovered}, {"recovered_any", t.recovered_any}});
    fs::create_directories(out_ / "records" / "recall");
    std::ofstream(out_ / "records" / "recall" / (program_ + ".json")) << rec.dump(1) << '\n';
  }
  std::cout << program_ << ": " << out.size() << " records, " << problems << " problems\n";
  return problems == 0 ? 0 : 1;
}

} // namespace walters::audit
