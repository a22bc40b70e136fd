#pragma once
// Named intermediate quantities of a ledgered value's computation (header-only, so the unit
// tests can use it without the audit support library).
//
// A traced computation is a function of a Trace that records every quantity a hand calculation
// would write down (an area, 2A/pi, a ring slope, a dynamic pressure, a force share) as a node:
// its name, the scope of the evaluation (which ring, which surface), its value, the nodes it is
// computed from and, where the thesis prints it, the printed text. The function returns the
// ledgered values, each a node of the same trace. Re-running it with a node perturbed recomputes
// everything downstream of that node: that is how validation/support/trace_search.hpp searches
// readings that round, truncate or otherwise slip an intermediate.
//
// The computation must record the same nodes in the same order on every run (no branch on a
// value); Trace checks that and throws std::logic_error otherwise.

#include "reading_search.hpp"

#include <cmath>
#include <cstddef>
#include <cstdio>
#include <functional>
#include <initializer_list>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace walters::audit {

/// Numeric value of a printed text ("0.42", ".70", "-17454"); throws std::invalid_argument
/// for anything else.
inline double printed_value_of_text(const std::string& text) {
  std::size_t used = 0;
  const double v = std::stod(text, &used);
  if (used != text.size()) throw std::invalid_argument("trace: not a plain number: '" + text + "'");
  return v;
}

/// A traced quantity: its value under the active reading and the node that recorded it.
struct Q {
  double v{};
  int id{-1};
  operator double() const { return v; } // NOLINT: a traced quantity is used as its value
};

/// One named quantity of a computation.
struct TraceNode {
  std::string name;                   ///< as a hand calculation names it, e.g. "2A/pi"
  std::string scope;                  ///< which evaluation, e.g. "aft ring"; empty if evaluated once
  double value{};                     ///< at the unchanged reading
  std::vector<int> inputs;            ///< ids of the nodes it is computed from
  std::optional<std::string> printed; ///< the text the thesis prints for it, if it prints it
  bool primary{};                     ///< a stated input (no inputs of its own)
  bool angle{};                       ///< in radians: also read in degrees and back
  /// "name [scope]" or "name".
  [[nodiscard]] std::string label() const { return scope.empty() ? name : name + " [" + scope + "]"; }
};

/// How a slip changes one node's value (applied to the value it has under the reading, so that
/// a slip upstream is rounded along with it).
struct NodeSlip {
  enum Kind {
    round_figures,   ///< rounded to `digits` significant figures
    trunc_figures,   ///< truncated to `digits` significant figures
    round_decimals,  ///< rounded to `digits` decimals
    trunc_decimals,  ///< truncated to `digits` decimals
    printed,         ///< replaced by its printed value `factor`
    scaled,          ///< multiplied by `factor` (2, pi, g, a unit, -1 for a sign)
    dropped,         ///< replaced by 1 (a factor dropped)
    transposed       ///< two adjacent digits (`digits` = position) of its 4-figure form exchanged
  };
  Kind kind{scaled};
  int digits{};
  double factor{1.0};
};

namespace trace_detail {

inline double round_figures(double v, int figures, bool truncate) {
  if (v == 0.0 || !std::isfinite(v)) return v;
  const int e = static_cast<int>(std::floor(std::log10(std::abs(v))));
  const double s = std::pow(10.0, figures - 1 - e);
  return (truncate ? std::trunc(v * s) : std::round(v * s)) / s;
}

// The value with digits `pos` and `pos + 1` of its four-significant-figure form exchanged;
// NaN when they are equal (no slip).
inline double transpose_digits(double v, int pos) {
  if (v == 0.0 || !std::isfinite(v) || pos < 0 || pos > 2) return std::numeric_limits<double>::quiet_NaN();
  const int e = static_cast<int>(std::floor(std::log10(std::abs(v))));
  long m = std::lround(std::abs(v) * std::pow(10.0, 3 - e)); // 4 digits
  if (m >= 10000) return std::numeric_limits<double>::quiet_NaN(); // 9.9995 rounds up: skip
  int d[4];
  for (int i = 3; i >= 0; --i) { d[i] = static_cast<int>(m % 10); m /= 10; }
  if (d[pos] == d[pos + 1] || (pos == 0 && d[1] == 0)) return std::numeric_limits<double>::quiet_NaN();
  std::swap(d[pos], d[pos + 1]);
  const double t = ((d[0] * 10 + d[1]) * 10 + d[2]) * 10 + d[3];
  return std::copysign(t * std::pow(10.0, e - 3), v);
}

} // namespace trace_detail

/// The value `v` after `s`.
inline double apply_slip(const NodeSlip& s, double v) {
  switch (s.kind) {
  case NodeSlip::round_figures: return trace_detail::round_figures(v, s.digits, false);
  case NodeSlip::trunc_figures: return trace_detail::round_figures(v, s.digits, true);
  case NodeSlip::round_decimals: return search_detail::round_to(v, s.digits);
  case NodeSlip::trunc_decimals: return search_detail::trunc_to(v, s.digits);
  case NodeSlip::printed: return s.factor;
  case NodeSlip::scaled: return v * s.factor;
  case NodeSlip::dropped: return 1.0;
  case NodeSlip::transposed: return trace_detail::transpose_digits(v, s.digits);
  }
  return v;
}

/// The record of a traced computation, and the reading it is re-run under.
class Trace {
public:
  /// A stated input of the computation; `printed` as the thesis prints it, if it does.
  Q input(const char* name, double value, std::optional<std::string> printed = std::nullopt, bool angle = false) {
    return record(name, "", value, {}, std::move(printed), true, angle);
  }
  /// A named intermediate (or a ledgered result) computed from `inputs`.
  Q node(const char* name, double value, std::initializer_list<Q> inputs,
         std::optional<std::string> printed = std::nullopt, const char* scope = "") {
    return record(name, scope, value, inputs, std::move(printed), false, false);
  }

  [[nodiscard]] const std::vector<TraceNode>& nodes() const { return nodes_; }

  /// Starts a run: the first run records the nodes, every later run replays them under the
  /// reading set with set_reading().
  void begin() { next_ = 0; }
  /// Ends a run; throws std::logic_error if the run recorded other nodes than the first.
  void end() {
    if (!recording_ && next_ != nodes_.size())
      throw std::logic_error("trace: a run recorded " + std::to_string(next_) + " nodes, the first " +
                             std::to_string(nodes_.size()));
    recording_ = false;
  }
  /// The reading of the next runs: slip `slips[i]` on node `nodes[i]`, and with `carry`, every
  /// printed intermediate replaced by its printed value (a hand calculation carrying on with the
  /// numbers it has written down).
  void set_reading(const std::vector<int>& nodes, const std::vector<NodeSlip>& slips, bool carry) {
    for (int i : active_) slot_[static_cast<std::size_t>(i)] = -1;
    active_ = nodes;
    slips_ = slips;
    for (std::size_t k = 0; k < nodes.size(); ++k) slot_[static_cast<std::size_t>(nodes[k])] = static_cast<int>(k);
    carry_ = carry;
  }
  /// The printed value of each node (NaN where the thesis prints none).
  [[nodiscard]] const std::vector<double>& printed_values() const { return printed_value_; }

private:
  Q record(const char* name, const char* scope, double value, std::initializer_list<Q> inputs,
           std::optional<std::string> printed, bool primary, bool angle) {
    const std::size_t i = next_++;
    if (recording_) {
      TraceNode n{name, scope, value, {}, std::move(printed), primary, angle};
      for (const Q& q : inputs) {
        if (q.id < 0 || static_cast<std::size_t>(q.id) >= i)
          throw std::logic_error(std::string("trace: node '") + name + "' depends on an unrecorded quantity");
        n.inputs.push_back(q.id);
      }
      printed_value_.push_back(n.printed ? printed_value_of_text(*n.printed) : std::numeric_limits<double>::quiet_NaN());
      nodes_.push_back(std::move(n));
      slot_.push_back(-1);
      return {value, static_cast<int>(i)};
    }
    if (i >= nodes_.size()) throw std::logic_error("trace: a run recorded more nodes than the first");
    double v = value;
    if (carry_ && !primary && std::isfinite(printed_value_[i])) v = printed_value_[i];
    if (const int s = slot_[i]; s >= 0) v = apply_slip(slips_[static_cast<std::size_t>(s)], v);
    return {v, static_cast<int>(i)};
  }

  bool recording_{true};
  bool carry_{false};
  std::size_t next_{0};
  std::vector<TraceNode> nodes_;
  std::vector<double> printed_value_;
  std::vector<int> slot_;
  std::vector<int> active_;
  std::vector<NodeSlip> slips_;
};

/// A traced computation: records its nodes on `t` and returns the ledgered values, in the order
/// of the rows it is searched with.
using TracedComputation = std::function<std::vector<Q>(Trace& t)>;

} // namespace walters::audit
