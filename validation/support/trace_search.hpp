#pragma once
// The reading search over the named intermediates of a traced computation (trace.hpp), row by
// row and across the rows that share intermediates (header-only, for the unit tests).
//
// Catalogue, on every node of the trace (stated inputs, intermediates and the results):
//   - rounded or truncated to 1-4 significant figures or to 0-4 decimals (intermediate rounding,
//     the slip of a hand calculation that writes a number down and carries on with it);
//   - where the thesis prints the node: replaced by its printed value;
//   - times or over 2, pi, g, a unit factor, a sign flipped (the factors of reading_search.hpp),
//     degrees for radians on an angle; dropped (replaced by 1); two adjacent digits of its
//     four-figure form exchanged;
//   - a node evaluated more than once under one name (2A/pi of two rings) also rounded or
//     truncated at every evaluation together (one habit of the hand that computed both);
//   - "printed intermediates carried forward": every intermediate the thesis prints replaced by
//     its printed value at once (a hand calculation continuing from the numbers it wrote down);
//   - each of these alone, with the carried-forward reading, and every rounding or truncation
//     paired with any other slip on another node; a reading alone also paired, row by row, with
//     a factor on the result or a slip of the print (reading_search.hpp's result and print moves).
// Readings that give the same values for every row are one reading (counted once). A row whose
// own value would be replaced by its print is not compared under that reading.
//
// Joint evidence: a reading that reproduces several rows at once, counting only rows that the
// unchanged computation does not reproduce (a row already reproduced stays reproduced under
// most small perturbations, so its agreement is no evidence; it is reported as kept or broken).
// Its chance rate is estimated
// by decoys that keep the correlations between the rows: every printed value of the rows is
// moved by the same number k of its own tolerances away from zero (or towards it), k uniform on
// 2-20 either side, and the chance rate is the expected number of the readings tried that would
// reproduce such a decoy (the sum over readings of the fraction of offsets k at which the
// reading lies within tolerance of every moved value). The product of the per-row near-rates (near / 10 / tried, as if the rows were
// independent) times the number of readings is reported beside it.

#include "reading_search.hpp"
#include "trace.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace walters::audit {

/// One row of a traced search: its printed text and tolerance.
struct TracedRow {
  std::string key;
  std::string printed;
  double tolerance{};
};

/// The search of one row over the trace.
struct RowTraceSearch {
  std::size_t tried{};         ///< readings that change this row
  std::size_t near{};          ///< of those, within ten tolerances of their target
  std::size_t hit_count{};     ///< within one tolerance
  std::vector<SearchHit> hits; ///< the first `max_listed` hits, fewest slips first
  [[nodiscard]] double chance() const { return static_cast<double>(near) / 10.0; }
};

/// A reading that reproduces several rows at once.
struct JointReading {
  std::string label;                 ///< the slips, in words
  std::vector<std::string> same_as;  ///< other labels giving the same values (at most 4)
  int slips{};
  std::vector<std::size_t> rows;     ///< the rows it reproduces that the unchanged computation does not
  std::vector<double> values;        ///< every row's value under it
  double chance_decoy{};             ///< readings expected to reproduce a decoy of `rows` (see above)
  double chance_independent{};       ///< readings x product of the per-row near-rates of `rows`
};

struct TraceSearchResult {
  std::vector<TraceNode> nodes;
  std::vector<int> row_node;              ///< the node of each row
  std::vector<std::vector<int>> depends;  ///< per row: the nodes it depends on (itself included)
  std::vector<double> base;               ///< rows at the unchanged reading
  std::vector<RowTraceSearch> rows;
  std::vector<JointReading> joint;        ///< best first (most rows, fewest slips)
  std::size_t readings{};                 ///< distinct readings evaluated
};

namespace trace_search_detail {

enum class MoveClass { precision, printed, factor, dropped, transposed };

struct Move {
  std::vector<int> nodes; // one node, or every evaluation of one name
  NodeSlip slip;
  MoveClass cls;
  std::string label;
};

inline std::string figures_label(const NodeSlip& s) {
  switch (s.kind) {
  case NodeSlip::round_figures: return "rounded to " + std::to_string(s.digits) + " significant figure(s)";
  case NodeSlip::trunc_figures: return "truncated to " + std::to_string(s.digits) + " significant figure(s)";
  case NodeSlip::round_decimals: return "rounded to " + std::to_string(s.digits) + " decimal(s)";
  case NodeSlip::trunc_decimals: return "truncated to " + std::to_string(s.digits) + " decimal(s)";
  default: return "";
  }
}

inline std::vector<NodeSlip> precision_slips() {
  std::vector<NodeSlip> out;
  for (int k = 1; k <= 4; ++k) out.push_back({NodeSlip::round_figures, k, 1.0});
  for (int d = 0; d <= 4; ++d) out.push_back({NodeSlip::round_decimals, d, 1.0});
  for (int k = 1; k <= 4; ++k) out.push_back({NodeSlip::trunc_figures, k, 1.0});
  for (int d = 0; d <= 4; ++d) out.push_back({NodeSlip::trunc_decimals, d, 1.0});
  return out;
}

inline bool same_value(double a, double b) { return std::abs(a - b) <= 1e-12 * std::max(1.0, std::abs(b)); }

// Every move of the catalogue on the recorded nodes, distinct values per node first.
inline std::vector<Move> moves(const std::vector<TraceNode>& nodes, const std::vector<double>& printed) {
  std::vector<Move> out;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const auto& n = nodes[i];
    const int id = static_cast<int>(i);
    std::vector<double> seen{n.value};
    auto add = [&](const NodeSlip& s, MoveClass c, const std::string& what) {
      const double v = apply_slip(s, n.value);
      if (!std::isfinite(v)) return;
      for (double w : seen)
        if (same_value(v, w)) return;
      seen.push_back(v);
      out.push_back({{id}, s, c, n.label() + " " + what});
    };
    for (const auto& s : precision_slips()) add(s, MoveClass::precision, figures_label(s));
    if (std::isfinite(printed[i])) add({NodeSlip::printed, 0, printed[i]}, MoveClass::printed, "carried at its printed value " + *n.printed);
    for (const auto& f : search_detail::factors()) add({NodeSlip::scaled, 0, f.value}, MoveClass::factor, f.label);
    if (n.angle) {
      add({NodeSlip::scaled, 0, 180.0 / std::numbers::pi}, MoveClass::factor, "read in degrees (x 180/pi)");
      add({NodeSlip::scaled, 0, std::numbers::pi / 180.0}, MoveClass::factor, "read as degrees (x pi/180)");
    }
    add({NodeSlip::dropped, 0, 1.0}, MoveClass::dropped, "dropped (a factor of 1)");
    for (int p = 0; p < 3; ++p) add({NodeSlip::transposed, p, 1.0}, MoveClass::transposed, "with digits " + std::to_string(p + 1) + "-" + std::to_string(p + 2) + " of its 4-figure form exchanged");
  }
  // Every evaluation of one name together.
  std::map<std::string, std::vector<int>> by_name;
  for (std::size_t i = 0; i < nodes.size(); ++i) by_name[nodes[i].name].push_back(static_cast<int>(i));
  for (const auto& [name, ids] : by_name) {
    if (ids.size() < 2) continue;
    std::vector<std::vector<double>> seen;
    for (const auto& s : precision_slips()) {
      std::vector<double> v;
      bool changes = false;
      for (int id : ids) {
        v.push_back(apply_slip(s, nodes[static_cast<std::size_t>(id)].value));
        changes = changes || !same_value(v.back(), nodes[static_cast<std::size_t>(id)].value);
      }
      if (!changes) continue;
      bool dup = false;
      for (const auto& w : seen) dup = dup || std::equal(v.begin(), v.end(), w.begin(), same_value);
      if (dup) continue;
      seen.push_back(v);
      out.push_back({ids, s, MoveClass::precision, "every " + name + " (" + std::to_string(ids.size()) + " evaluations) " + figures_label(s)});
    }
  }
  return out;
}

inline bool disjoint(const std::vector<int>& a, const std::vector<int>& b) {
  for (int x : a)
    if (std::find(b.begin(), b.end(), x) != b.end()) return false;
  return true;
}

// A reading: the moves it applies and whether printed intermediates are carried forward.
struct Reading {
  const Move* a{};
  const Move* b{};
  bool carry{};
  [[nodiscard]] int slips() const { return (a ? 1 : 0) + (b ? 1 : 0) + (carry ? 1 : 0); }
  [[nodiscard]] std::string label() const {
    std::string l = carry ? "printed intermediates carried forward" : "";
    for (const Move* m : {a, b})
      if (m) l += (l.empty() ? "" : " + ") + m->label;
    return l;
  }
  [[nodiscard]] bool replaces_by_print(int node) const {
    for (const Move* m : {a, b})
      if (m && m->slip.kind == NodeSlip::printed && std::find(m->nodes.begin(), m->nodes.end(), node) != m->nodes.end())
        return true;
    return false;
  }
};

// Calls visit(reading, values) for every reading of the catalogue (the unchanged one first
// when `with_base`); visit returns false to stop. `singles_only`: no pairs.
inline void enumerate(Trace& t, const TracedComputation& f, const std::vector<Move>& mv, bool has_printed,
                      bool with_base, bool singles_only,
                      const std::function<bool(const Reading&, const std::vector<double>&)>& visit) {
  std::vector<double> values;
  auto run = [&](const Reading& r) {
    std::vector<int> ids;
    std::vector<NodeSlip> slips;
    for (const Move* m : {r.a, r.b})
      if (m)
        for (int id : m->nodes) { ids.push_back(id); slips.push_back(m->slip); }
    t.set_reading(ids, slips, r.carry);
    values.clear();
    try {
      t.begin();
      for (const Q& q : f(t)) values.push_back(q.v);
      t.end();
    } catch (const std::logic_error&) {
      throw;
    } catch (const std::exception&) { // a reading outside the domain of a reference function
      values.clear();
    }
    if (values.empty()) return true;
    return visit(r, values);
  };
  if (with_base && !run({})) return;
  if (has_printed && !run({nullptr, nullptr, true})) return;
  for (const auto& m : mv)
    if (!run({&m, nullptr, false})) return;
  if (has_printed)
    for (const auto& m : mv)
      if (!run({&m, nullptr, true})) return;
  if (singles_only) return;
  for (std::size_t i = 0; i < mv.size(); ++i)
    for (std::size_t j = i + 1; j < mv.size(); ++j) {
      if (mv[i].cls != MoveClass::precision && mv[j].cls != MoveClass::precision) continue;
      if (!disjoint(mv[i].nodes, mv[j].nodes)) continue;
      if (!run({&mv[i], &mv[j], false})) return;
    }
  t.set_reading({}, {}, false);
}

inline std::uint64_t hash_values(const std::vector<double>& v) {
  std::uint64_t h = 1469598103934665603ull;
  for (double x : v) {
    if (!std::isfinite(x)) { // every non-finite reading is one reading (no integer conversion of NaN or inf)
      h = (h ^ 0x7ff8000000000000ull) * 1099511628211ull;
      continue;
    }
    // Quantised to about 12 significant figures, so that readings equal up to rounding of the
    // arithmetic are one reading.
    const double q = x == 0.0 ? 0.0 : std::round(x / std::pow(10.0, std::floor(std::log10(std::abs(x))) - 11));
    const auto bits = static_cast<std::uint64_t>(static_cast<std::int64_t>(q)) ^
                      (static_cast<std::uint64_t>(x == 0.0 ? 0 : static_cast<int>(std::floor(std::log10(std::abs(x))))) << 48);
    h = (h ^ bits) * 1099511628211ull;
  }
  return h;
}

} // namespace trace_search_detail

/// Records the trace of `f` (one run, unchanged), with the row nodes and their dependencies.
inline TraceSearchResult record_trace(Trace& t, const TracedComputation& f, std::size_t rows) {
  TraceSearchResult r;
  t.begin();
  std::vector<Q> out = f(t);
  t.end();
  if (out.size() != rows)
    throw std::invalid_argument("trace search: the computation returns " + std::to_string(out.size()) +
                                " values for " + std::to_string(rows) + " rows");
  r.nodes = t.nodes();
  for (const Q& q : out) {
    if (q.id < 0) throw std::invalid_argument("trace search: a row's value is not a node of the trace");
    r.row_node.push_back(q.id);
    r.base.push_back(q.v);
    std::vector<char> mark(r.nodes.size(), 0);
    std::vector<int> stack{q.id};
    while (!stack.empty()) {
      const int n = stack.back();
      stack.pop_back();
      if (mark[static_cast<std::size_t>(n)]) continue;
      mark[static_cast<std::size_t>(n)] = 1;
      for (int m : r.nodes[static_cast<std::size_t>(n)].inputs) stack.push_back(m);
    }
    std::vector<int> dep;
    for (std::size_t i = 0; i < mark.size(); ++i)
      if (mark[i]) dep.push_back(static_cast<int>(i));
    r.depends.push_back(dep);
  }
  return r;
}

/// Searches the catalogue above on `f` against `rows` (searched together). Lists at most
/// `max_listed` hits per row and `max_joint` joint readings. Throws std::invalid_argument for a
/// non-positive tolerance, an unparsable print or a computation that returns the wrong count.
inline TraceSearchResult search_trace(const std::vector<TracedRow>& rows, const TracedComputation& f,
                                      std::size_t max_listed = 12, std::size_t max_joint = 12) {
  using namespace trace_search_detail;
  for (const auto& row : rows)
    if (!(row.tolerance > 0.0)) throw std::invalid_argument("trace search: " + row.key + ": tolerance must be > 0");
  Trace t;
  TraceSearchResult res = record_trace(t, f, rows.size());
  const auto mv = moves(res.nodes, t.printed_values());
  bool has_printed = false;
  for (std::size_t i = 0; i < res.nodes.size(); ++i)
    has_printed = has_printed || (!res.nodes[i].primary && std::isfinite(t.printed_values()[i]));
  std::vector<double> target;
  for (const auto& row : rows) target.push_back(printed_value_of_text(row.printed));
  std::vector<std::vector<search_detail::PrintMove>> pm;
  for (const auto& row : rows) pm.push_back(search_detail::print_moves(row.printed, row.tolerance));
  const auto vm = search_detail::result_moves();
  res.rows.resize(rows.size());
  // Joint evidence counts the rows the unchanged computation does not reproduce: a reproduced
  // row is reproduced by most small perturbations, so its agreement is no evidence.
  std::vector<char> base_reproduced;
  for (std::size_t i = 0; i < rows.size(); ++i)
    base_reproduced.push_back(std::abs(res.base[i] - target[i]) <= rows[i].tolerance ? 1 : 0);

  std::vector<JointReading> joint;
  std::unordered_map<std::uint64_t, std::size_t> joint_at;
  std::unordered_map<std::uint64_t, char> seen;
  std::vector<std::vector<SearchHit>> all_hits(rows.size());
  std::vector<std::size_t> hit_rows;
  // For the decoys: each reading's deviations, in tolerances, on the rows not reproduced
  // unchanged, kept when at least two are within reach of a decoy (|u| <= 21).
  std::vector<std::size_t> open;
  for (std::size_t i = 0; i < rows.size(); ++i)
    if (!base_reproduced[i]) open.push_back(i);
  std::vector<float> deviations; // open.size() per kept reading
  auto keep_deviations = [&](const std::vector<double>& v) {
    std::size_t within = 0;
    for (std::size_t i : open) {
      const double u = (v[i] - target[i]) * (target[i] < 0.0 ? -1.0 : 1.0) / rows[i].tolerance;
      within += std::isfinite(u) && std::abs(u) <= 21.0 ? 1 : 0;
    }
    if (within < 2) return;
    for (std::size_t i : open) {
      const double u = (v[i] - target[i]) * (target[i] < 0.0 ? -1.0 : 1.0) / rows[i].tolerance;
      deviations.push_back(std::isfinite(u) && std::abs(u) <= 1e6 ? static_cast<float>(u) : 1e6f);
    }
  };
  keep_deviations(res.base);
  enumerate(t, f, mv, has_printed, false, false, [&](const Reading& r, const std::vector<double>& v) {
    const std::uint64_t h = hash_values(v);
    if (!seen.emplace(h, 1).second) {
      if (const auto it = joint_at.find(h); it != joint_at.end() && joint[it->second].same_as.size() < 4)
        joint[it->second].same_as.push_back(r.label());
      return true;
    }
    ++res.readings;
    keep_deviations(v);
    hit_rows.clear();
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const double x = v[i];
      if (!std::isfinite(x) || same_value(x, res.base[i])) continue;
      const int own = res.row_node[i];
      if (r.replaces_by_print(own) || (r.carry && std::isfinite(t.printed_values()[static_cast<std::size_t>(own)]))) continue;
      auto& rs = res.rows[i];
      auto check = [&](double value, double tgt, double tol, int slips, auto&& label) {
        ++rs.tried;
        const double d = std::abs(value - tgt);
        if (d <= 10.0 * tol) ++rs.near;
        if (d <= tol) {
          ++rs.hit_count;
          if (all_hits[i].size() < 4 * max_listed) all_hits[i].push_back({label(), value, tgt, slips});
          return true;
        }
        return false;
      };
      if (check(x, target[i], rows[i].tolerance, r.slips(), [&] { return r.label(); }) && !base_reproduced[i])
        hit_rows.push_back(i);
      if (r.slips() == 1) {
        for (const auto& m : vm) check(x * m.factor, target[i], rows[i].tolerance, 2, [&] { return r.label() + " + " + m.label; });
        for (const auto& p : pm[i]) check(x, p.target, p.tolerance, 2, [&] { return r.label() + " + " + p.label; });
      }
    }
    if (hit_rows.size() >= 2) {
      joint_at[h] = joint.size();
      joint.push_back({r.label(), {}, r.slips(), hit_rows, v, 0.0, 0.0});
    }
    return true;
  });
  for (std::size_t i = 0; i < rows.size(); ++i) {
    auto& hits = all_hits[i];
    std::stable_sort(hits.begin(), hits.end(), [](const SearchHit& a, const SearchHit& b) { return a.slips < b.slips; });
    if (hits.size() > max_listed) hits.resize(max_listed);
    res.rows[i].hits = hits;
  }
  std::stable_sort(joint.begin(), joint.end(), [](const JointReading& a, const JointReading& b) {
    return a.rows.size() != b.rows.size() ? a.rows.size() > b.rows.size() : a.slips < b.slips;
  });
  if (joint.size() > max_joint) joint.resize(max_joint);
  // Chance rates of the joint readings kept.
  for (auto& j : joint) {
    std::vector<std::size_t> at; // positions of j.rows within `open`
    for (std::size_t i : j.rows) at.push_back(static_cast<std::size_t>(std::find(open.begin(), open.end(), i) - open.begin()));
    double sum = 0.0;
    for (std::size_t k = 0; k + open.size() <= deviations.size(); k += open.size()) {
      double lo = -20.0, hi = 20.0;
      for (std::size_t p : at) {
        const double u = deviations[k + p];
        lo = std::max(lo, u - 1.0);
        hi = std::min(hi, u + 1.0);
        if (lo >= hi) break;
      }
      if (lo >= hi) continue;
      auto measure = [&](double a, double b) { return std::max(0.0, std::min(hi, b) - std::max(lo, a)); };
      sum += (measure(-20.0, -2.0) + measure(2.0, 20.0)) / 36.0;
    }
    j.chance_decoy = sum;
    double p = static_cast<double>(res.readings);
    for (std::size_t i : j.rows)
      p *= res.rows[i].tried ? static_cast<double>(res.rows[i].near) / 10.0 / static_cast<double>(res.rows[i].tried) : 1.0;
    j.chance_independent = p;
  }
  res.joint = std::move(joint);
  return res;
}

/// One injected slip of the recall self-test and what the search made of it.
struct RecallTrial {
  std::string cls;       ///< intermediate rounding, ... (see recall_classes())
  std::string row;       ///< the row
  std::string node;      ///< the node slipped
  std::string printed;   ///< the value printed at the row's precision under the slip
  bool recovered{};      ///< the search finds the injected slip (same node, same value) among its hits
  bool recovered_any{};  ///< some one-slip reading reproduces the injected print
};

/// The six classes of injected slips.
inline const std::vector<std::string>& recall_classes() {
  static const std::vector<std::string> c{"intermediate rounding", "intermediate truncation", "dropped factor",
                                          "unit slip",             "sign flip",               "transposed digits"};
  return c;
}

/// The text of `v` at the precision of `printed` (its decimals; placeholder zeros of an integer
/// kept as zeros).
inline std::string print_like(double v, const std::string& printed) {
  const double hu = search_detail::half_unit(printed);
  const int decimals = static_cast<int>(std::lround(-std::log10(2.0 * hu)));
  char buf[64];
  if (decimals >= 0) {
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  } else {
    const double unit = std::pow(10.0, -decimals);
    std::snprintf(buf, sizeof buf, "%.0f", std::round(v / unit) * unit);
  }
  std::string s = buf;
  if (s == "-0") s = "0";
  // A print without a leading zero (".70") keeps that form, so the digit slips see the same digits.
  if (printed.size() > 1 && printed[0] == '.' && s.rfind("0.", 0) == 0) s = s.substr(1);
  return s;
}

/// Recall self-test on `f`: for each row of `rows` listed in `reproduced`, slips of every class
/// injected into its intermediates (nodes that are neither stated inputs nor the row itself),
/// `per_class` in all per class, with a deterministic generator seeded by `seed`; each injected
/// value is printed at the row's precision and searched. An injection whose print equals the
/// row's own print (the slip is invisible at that precision) is drawn again.
inline std::vector<RecallTrial> recall_selftest(const std::vector<TracedRow>& rows, const std::vector<std::size_t>& reproduced,
                                                const TracedComputation& f, std::size_t per_class, std::uint64_t seed) {
  using namespace trace_search_detail;
  for (std::size_t r : reproduced)
    if (r >= rows.size())
      throw std::invalid_argument("recall self-test: reproduced row index " + std::to_string(r) + " of " +
                                  std::to_string(rows.size()) + " rows");
  std::vector<RecallTrial> out;
  Trace t;
  const TraceSearchResult rec = record_trace(t, f, rows.size());
  const auto mv = moves(rec.nodes, t.printed_values());
  bool has_printed = false;
  for (std::size_t i = 0; i < rec.nodes.size(); ++i)
    has_printed = has_printed || (!rec.nodes[i].primary && std::isfinite(t.printed_values()[i]));
  std::uint64_t state = seed * 6364136223846793005ull + 1442695040888963407ull;
  auto next = [&](std::uint64_t n) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<std::size_t>((state >> 33) % n);
  };
  // Candidate (row, node) pairs.
  std::vector<std::pair<std::size_t, int>> sites;
  for (std::size_t r : reproduced)
    for (int n : rec.depends[r])
      if (!rec.nodes[static_cast<std::size_t>(n)].primary && n != rec.row_node[r] && rec.nodes[static_cast<std::size_t>(n)].value != 0.0)
        sites.emplace_back(r, n);
  if (sites.empty()) return out;
  const std::vector<double> units{0.3048, 1.0 / 0.3048, 4.448222, 1.0 / 4.448222, 14.593903, 1.0 / 14.593903,
                                  9.80665, 1.0 / 9.80665, 32.174, 1.0 / 32.174};
  for (const auto& cls : recall_classes()) {
    std::size_t made = 0, attempts = 0;
    while (made < per_class && attempts < 50 * per_class) {
      ++attempts;
      const auto& site = sites[next(sites.size())];
      const std::size_t r = site.first; // not a structured binding: the search lambda captures it
      const int n = site.second;
      NodeSlip s;
      if (cls == "intermediate rounding" || cls == "intermediate truncation") {
        const bool trunc = cls == "intermediate truncation";
        const std::size_t p = next(9);
        s = p < 4 ? NodeSlip{trunc ? NodeSlip::trunc_figures : NodeSlip::round_figures, static_cast<int>(p + 1), 1.0}
                  : NodeSlip{trunc ? NodeSlip::trunc_decimals : NodeSlip::round_decimals, static_cast<int>(p - 4), 1.0};
      } else if (cls == "dropped factor") {
        s = {NodeSlip::dropped, 0, 1.0};
      } else if (cls == "unit slip") {
        s = {NodeSlip::scaled, 0, units[next(units.size())]};
      } else if (cls == "sign flip") {
        s = {NodeSlip::scaled, 0, -1.0};
      } else {
        s = {NodeSlip::transposed, static_cast<int>(next(3)), 1.0};
      }
      const double node_value = apply_slip(s, rec.nodes[static_cast<std::size_t>(n)].value);
      if (!std::isfinite(node_value) || same_value(node_value, rec.nodes[static_cast<std::size_t>(n)].value)) continue;
      // The row under the injected slip.
      t.set_reading({n}, {s}, false);
      double v = std::numeric_limits<double>::quiet_NaN();
      try {
        t.begin();
        v = f(t)[r].v;
        t.end();
      } catch (const std::logic_error&) {
        throw;
      } catch (const std::exception&) {
        continue;
      }
      t.set_reading({}, {}, false);
      if (!std::isfinite(v)) continue;
      const std::string printed = print_like(v, rows[r].printed);
      if (printed == rows[r].printed || printed_value_of_text(printed) == printed_value_of_text(rows[r].printed)) continue;
      const double target = printed_value_of_text(printed);
      const double tol = search_detail::half_unit(printed);
      RecallTrial trial{cls, rows[r].key, rec.nodes[static_cast<std::size_t>(n)].label(), printed, false, false};
      enumerate(t, f, mv, has_printed, false, true, [&](const Reading& rd, const std::vector<double>& vals) {
        const double x = vals[r];
        if (!std::isfinite(x) || same_value(x, rec.base[r]) || rd.slips() != 1) return true;
        if (std::abs(x - target) <= tol) {
          trial.recovered_any = true;
          const Move* m = rd.a;
          if (m && std::find(m->nodes.begin(), m->nodes.end(), n) != m->nodes.end() &&
              same_value(apply_slip(m->slip, rec.nodes[static_cast<std::size_t>(n)].value), node_value)) {
            trial.recovered = true;
            return false;
          }
        }
        return true;
      });
      out.push_back(trial);
      ++made;
    }
  }
  return out;
}

} // namespace walters::audit
