#pragma once
// Systematic search of alternative readings of a printed value (header-only, so the unit tests
// can use it without the audit support library).
//
// A row that is not reproduced is recomputed under every "slip" of a fixed catalogue, alone and
// in pairs, and every reading that lands within the row's tolerance of the printed value is
// reported. The catalogue:
//   - an input rounded, or truncated, to the precision at which the thesis prints it;
//   - an input or the result multiplied or divided by 2, pi, g (9.80665 m/s^2 or 32.174 ft/s^2)
//     or a unit factor (ft-m 0.3048, lbf-N 4.448222, slug-kg 14.593903); halving is division by 2;
//   - an input dropped from the formula (replaced by 1: a dropped factor);
//   - an input or the result with its sign flipped;
//   - an angle (input flagged `angle`, or the result) read in degrees for radians or back;
//   - the printed digits transposed (two adjacent digits exchanged) or the decimal point shifted
//     by one or two places (the value the thesis meant to print differs from the typeset one);
//   - every combination of two of these that act on different things (two inputs, an input and
//     the result, the result and the print, ...).
// `tried` counts the distinct readings evaluated (a change that leaves the value unchanged is
// not a reading). `near` counts the readings within ten
// tolerances of the print; near/10 estimates how many hits chance alone would give.

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstddef>
#include <exception>
#include <functional>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace walters::audit {

/// One input of a search: its value in the computation, and how the thesis prints it.
struct SearchInput {
  std::string name;           ///< as the note calls it, e.g. "C_La"
  double value{};             ///< the value used in the computation
  std::optional<int> decimals; ///< digits after the point at which the thesis prints it (negative: tens, hundreds); none if it is not printed
  bool angle{false};          ///< in radians: also read in degrees and back
};

/// One reading that reproduces the print.
struct SearchHit {
  std::string label; ///< the slips, in words, joined by " + "
  double value{};    ///< the recomputed value under that reading (compared with `target`)
  double target{};   ///< the printed value under that reading (differs from the print for a digit slip)
  int slips{};       ///< 1 or 2
};

struct SearchResult {
  double base{};               ///< f at the unchanged inputs
  std::size_t tried{};         ///< readings evaluated
  std::size_t near{};          ///< readings within ten tolerances of their target
  std::vector<SearchHit> hits; ///< readings within one tolerance
  /// Estimate of the hits expected by chance: a tenth of the readings within ten tolerances.
  [[nodiscard]] double chance() const { return static_cast<double>(near) / 10.0; }
};

namespace search_detail {

struct Factor {
  const char* label;
  double value;
};

inline const std::vector<Factor>& factors() {
  static const std::vector<Factor> f{
      {"x 2", 2.0},
      {"/ 2", 0.5},
      {"x pi", std::numbers::pi},
      {"/ pi", 1.0 / std::numbers::pi},
      {"x g (9.80665)", 9.80665},
      {"/ g (9.80665)", 1.0 / 9.80665},
      {"x g (32.174)", 32.174},
      {"/ g (32.174)", 1.0 / 32.174},
      {"x 0.3048 (ft to m)", 0.3048},
      {"/ 0.3048 (m to ft)", 1.0 / 0.3048},
      {"x 4.448222 (lbf to N)", 4.448222},
      {"/ 4.448222 (N to lbf)", 1.0 / 4.448222},
      {"x 14.593903 (slug to kg)", 14.593903},
      {"/ 14.593903 (kg to slug)", 1.0 / 14.593903},
      {"sign flipped", -1.0},
  };
  return f;
}

inline double round_to(double v, int decimals) {
  const double s = std::pow(10.0, decimals);
  return std::round(v * s) / s;
}
inline double trunc_to(double v, int decimals) {
  const double s = std::pow(10.0, decimals);
  return std::trunc(v * s) / s;
}

// A change of one input: which input, the new value, and the words.
struct InputMove {
  std::size_t input;
  double value;
  std::string label;
};
// A change of the result (a factor) or of the printed text (a new target and tolerance).
struct ValueMove {
  double factor;
  std::string label;
};
struct PrintMove {
  double target;
  double tolerance;
  std::string label;
};

inline std::vector<InputMove> input_moves(const std::vector<SearchInput>& inputs) {
  std::vector<InputMove> out;
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    const auto& in = inputs[i];
    auto add = [&](double v, const std::string& what) {
      if (v != in.value && std::isfinite(v)) out.push_back({i, v, in.name + " " + what});
    };
    if (in.decimals) {
      add(round_to(in.value, *in.decimals), "rounded to the printed precision");
      add(trunc_to(in.value, *in.decimals), "truncated to the printed precision");
    }
    for (const auto& f : factors()) add(in.value * f.value, f.label);
    add(1.0, "dropped (a factor of 1)");
    if (in.angle) {
      add(in.value * 180.0 / std::numbers::pi, "read in degrees (x 180/pi)");
      add(in.value * std::numbers::pi / 180.0, "read as degrees (x pi/180)");
    }
  }
  return out;
}

inline std::vector<ValueMove> result_moves() {
  std::vector<ValueMove> out;
  for (const auto& f : factors()) out.push_back({f.value, std::string("result ") + f.label});
  out.push_back({180.0 / std::numbers::pi, "result in degrees (x 180/pi)"});
  out.push_back({std::numbers::pi / 180.0, "result as degrees (x pi/180)"});
  return out;
}

/// Half a unit in the last printed digit, the audit's tolerance rule (see docs/audit-format.md):
/// "2.64" -> 0.005, "0" -> 0.5; an integer's trailing zeros are placeholders ("58000" -> 500).
inline double half_unit(const std::string& text) {
  std::size_t used = 0;
  (void)std::stod(text, &used);
  if (used != text.size()) throw std::invalid_argument("not a plain number: '" + text + "'");
  const auto e = text.find_first_of("eE");
  const std::string mantissa = text.substr(0, e);
  const int exponent = e == std::string::npos ? 0 : std::stoi(text.substr(e + 1));
  const auto dot = mantissa.find('.');
  int decimals = dot == std::string::npos ? 0 : static_cast<int>(mantissa.size() - dot - 1);
  if (dot == std::string::npos) {
    const auto last = mantissa.find_last_not_of('0');
    if (last != std::string::npos && last + 1 < mantissa.size() &&
        std::isdigit(static_cast<unsigned char>(mantissa[last])))
      decimals = -static_cast<int>(mantissa.size() - last - 1);
  }
  return 0.5 * std::pow(10.0, exponent - decimals);
}

// The printed text with two adjacent digits exchanged (tolerance of the exchanged text), or
// the decimal point moved (tolerance scaled with it).
inline std::vector<PrintMove> print_moves(const std::string& printed, double tolerance) {
  std::vector<PrintMove> out;
  const double p = std::stod(printed);
  for (std::size_t i = 0; i + 1 < printed.size(); ++i) {
    if (!std::isdigit(static_cast<unsigned char>(printed[i])) ||
        !std::isdigit(static_cast<unsigned char>(printed[i + 1])) || printed[i] == printed[i + 1])
      continue;
    std::string t = printed;
    std::swap(t[i], t[i + 1]);
    out.push_back({std::stod(t), tolerance * half_unit(t) / half_unit(printed), "printed digits " + printed.substr(i, 2) + " transposed (" + t + " meant)"});
  }
  for (int shift : {-2, -1, 1, 2}) {
    const double s = std::pow(10.0, shift);
    out.push_back({p * s, tolerance * s,
                   "printed decimal point shifted " + std::to_string(std::abs(shift)) +
                       (shift > 0 ? " place(s) left (value x " : " place(s) right (value / ") +
                       std::to_string(static_cast<int>(std::pow(10.0, std::abs(shift)))) + " meant)"});
  }
  return out;
}

} // namespace search_detail

/// Runs the catalogue on `f` (the row's computation as a function of the inputs' values) against
/// the printed text `printed` with absolute `tolerance`. Throws std::invalid_argument for a
/// non-positive tolerance or an empty input list.
inline SearchResult search_readings(const std::string& printed, double tolerance,
                                    const std::vector<SearchInput>& inputs,
                                    const std::function<double(const std::vector<double>&)>& f) {
  using namespace search_detail;
  if (!(tolerance > 0.0)) throw std::invalid_argument("search_readings: tolerance must be > 0");
  if (inputs.empty()) throw std::invalid_argument("search_readings: no inputs");
  const double print = std::stod(printed);
  std::vector<double> base;
  for (const auto& in : inputs) base.push_back(in.value);

  SearchResult r;
  auto check = [&](double value, double target, double tol, const std::string& label, int slips) {
    if (!std::isfinite(value)) return;
    ++r.tried;
    const double d = std::abs(value - target);
    if (d <= 10.0 * tol) ++r.near;
    if (d <= tol) r.hits.push_back({label, value, target, slips});
  };

  const auto im = input_moves(inputs);
  const auto vm = result_moves();
  const auto pm = print_moves(printed, tolerance);
  const double v0 = f(base);
  r.base = v0;
  // A reading outside the domain of a reference function (it throws) is not a reading.
  auto eval = [&](const std::vector<double>& x) {
    try {
      return f(x);
    } catch (const std::exception&) {
      return std::numeric_limits<double>::quiet_NaN();
    }
  };

  // Evaluations under one or two input moves, each then combined with at most one more slip.
  auto after_inputs = [&](double v, const std::string& label, int slips) {
    check(v, print, tolerance, label, slips);
    if (slips == 2) return;
    for (const auto& m : vm) check(v * m.factor, print, tolerance, label + " + " + m.label, 2);
    for (const auto& m : pm) check(v, m.target, m.tolerance, label + " + " + m.label, 2);
  };
  // A change that leaves the value as it was (an input the row does not depend on, the sign of
  // a squared input) is no reading and is not counted; nor is a pair one of whose changes does
  // nothing.
  auto same = [](double a, double b) { return std::abs(a - b) <= 1e-12 * std::max(1.0, std::abs(b)); };
  std::vector<double> single(im.size(), std::numeric_limits<double>::quiet_NaN());
  for (std::size_t i = 0; i < im.size(); ++i) {
    auto x = base;
    x[im[i].input] = im[i].value;
    single[i] = eval(x);
    if (same(single[i], v0)) continue;
    after_inputs(single[i], im[i].label, 1);
  }
  for (std::size_t a = 0; a < im.size(); ++a)
    for (std::size_t b = a + 1; b < im.size(); ++b) {
      if (im[a].input == im[b].input || same(single[a], v0) || same(single[b], v0)) continue;
      auto x = base;
      x[im[a].input] = im[a].value;
      x[im[b].input] = im[b].value;
      const double v = eval(x);
      if (same(v, single[a]) || same(v, single[b])) continue;
      after_inputs(v, im[a].label + " + " + im[b].label, 2);
    }
  // The result and the print alone, and in pairs.
  for (std::size_t a = 0; a < vm.size(); ++a) {
    check(v0 * vm[a].factor, print, tolerance, vm[a].label, 1);
    for (std::size_t b = a + 1; b < vm.size(); ++b) {
      const double both = vm[a].factor * vm[b].factor;
      if (std::abs(both - 1.0) < 1e-12) continue; // a slip and its undoing
      check(v0 * both, print, tolerance, vm[a].label + " + " + vm[b].label, 2);
    }
    for (const auto& p : pm) check(v0 * vm[a].factor, p.target, p.tolerance, vm[a].label + " + " + p.label, 2);
  }
  for (const auto& p : pm) check(v0, p.target, p.tolerance, p.label, 1);
  return r;
}

} // namespace walters::audit
