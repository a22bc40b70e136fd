#pragma once
// Case files of the `walters` command: a schema per study (every key with its type, unit,
// domain and default) and a reader that checks a TOML file against it.
//
// A key is a dotted path ("flight.speed_m_s"); a '*' segment stands for any table name
// ("surfaces.*.span_ft" matches "surfaces.FVS.span_ft"). Every problem found is reported as
// one line "FILE:LINE: key 'K': RULE, got VALUE" in a CaseError (exit status 1 of the command).

#include <cstdint>
#include <filesystem>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace walters::cli {

/// A bad case file or --set value: syntax, unknown key, missing key, type, non-finite, domain.
class CaseError : public std::runtime_error {
public:
  explicit CaseError(std::vector<std::string> problems);
  [[nodiscard]] const std::vector<std::string>& problems() const noexcept { return problems_; }

private:
  std::vector<std::string> problems_;
};

enum class Type { number, integer, text, number_list };

/// The domain of a number (each element of a list): an interval with open or closed ends.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = true, hi_open = true;
  [[nodiscard]] bool contains(double v) const;
  [[nodiscard]] std::string text() const; ///< "> 0", "in [0, 1)", "any finite number"
};
Range positive();
Range non_negative();
Range any_finite();
Range open_unit();           ///< (0, 1)
Range at_least(double lo);   ///< [lo, inf)

/// A value read from a case file.
struct Value {
  Type type = Type::number;
  double number{};
  std::int64_t integer{};
  std::string text;
  std::vector<double> list;
  int line = 0;            ///< line in the file (0 when from the schema default or --set)
  std::string origin;      ///< "file", "default" or "--set"
  [[nodiscard]] std::string show() const; ///< as written in TOML
};

/// One key of a study's schema.
struct Key {
  std::string name;                  ///< dotted path, '*' = any table name
  Type type = Type::number;
  std::string unit;                  ///< "m", "kg m^2", "-" (dimensionless), "" (text)
  Range range;                       ///< numbers: allowed values
  std::vector<std::string> choices;  ///< text: allowed values (empty: any)
  std::optional<Value> fallback;     ///< default; absent = required
  std::string doc;                   ///< what it is, with the thesis reference
  std::size_t min_items = 1;         ///< number_list: fewest elements
  /// A "KEY=VALUE" override under which the key acts (empty: it always acts), e.g. the panel
  /// counts of a lattice act only under aero.model = "vortex-lattice" (the every-key test sets it).
  std::string acts_with;
  [[nodiscard]] std::string type_name() const;
  [[nodiscard]] std::string rule() const; ///< type and domain in words
};

Key number(std::string name, std::string unit, Range range, std::optional<double> fallback, std::string doc);
Key integer(std::string name, Range range, std::optional<std::int64_t> fallback, std::string doc);
Key text(std::string name, std::vector<std::string> choices, std::optional<std::string> fallback, std::string doc);
Key number_list(std::string name, std::string unit, Range range, std::optional<std::vector<double>> fallback,
                std::string doc);
/// The key `k` acting only under the override `acts_with` ("KEY=VALUE", see Key::acts_with).
Key acting_with(Key k, std::string acts_with);

class Case;

/// One field of a study's result.json.
struct ResultField {
  std::string name, unit, doc;
};

/// A study's schema and the checks that need more than one key.
struct Schema {
  std::string study;     ///< value of the top-level `study` key
  std::string title;
  std::string reference; ///< thesis sections
  std::vector<Key> keys;
  std::vector<ResultField> results;
  /// Cross-key rules; each returns problems as "key 'K': RULE, got VALUE".
  std::function<std::vector<std::string>(const Case&)> cross_check;
  [[nodiscard]] const Key* find(const std::string& concrete) const;
};

/// A checked case: every schema key resolved (file, --set or default).
class Case {
public:
  Case(const Schema& schema, std::filesystem::path file) : schema_(&schema), file_(std::move(file)) {}
  [[nodiscard]] const Schema& schema() const { return *schema_; }
  [[nodiscard]] const std::filesystem::path& file() const { return file_; }
  [[nodiscard]] double num(const std::string& key) const;
  [[nodiscard]] std::int64_t integer(const std::string& key) const;
  [[nodiscard]] const std::string& text(const std::string& key) const;
  [[nodiscard]] const std::vector<double>& list(const std::string& key) const;
  [[nodiscard]] const Value& value(const std::string& key) const;
  /// Names matched by the '*' of `prefix`.* keys, in file order ("surfaces" -> FVS, FPHS, ...).
  [[nodiscard]] std::vector<std::string> instances(const std::string& prefix) const;
  /// Every resolved key in schema order (instances in file order).
  [[nodiscard]] const std::vector<std::pair<std::string, Value>>& values() const { return values_; }
  /// Key and line for a message: "FILE:LINE: key 'K'".
  [[nodiscard]] std::string where(const std::string& key) const;

  std::vector<std::pair<std::string, Value>> values_;
  std::vector<std::pair<std::string, std::vector<std::string>>> instances_;

private:
  const Schema* schema_;
  std::filesystem::path file_;
};

/// Every study's schema, in the order of `walters help`.
const std::vector<Schema>& schemas();
const Schema* find_schema(const std::string& study);

/// An override `KEY=VALUE` of --set (VALUE is one TOML value; a bare word is a string).
struct Override {
  std::string key, value;
};

/// Reads and checks a case file; throws CaseError listing every problem.
Case load_case(const std::filesystem::path& file, const std::vector<Override>& overrides = {});

/// Nearest of `candidates` to `word` (edit distance), for "did you mean".
std::string nearest(const std::string& word, const std::vector<std::string>& candidates);

/// Splits "a=1,2,[3,4]" into key "a" and values "1", "2", "[3,4]" (commas inside brackets kept).
std::pair<std::string, std::vector<std::string>> split_set(const std::string& arg);

/// Markdown reference of every key and result field of one study or of all (docs page, help).
std::string key_reference_markdown(const Schema* only = nullptr);

} // namespace walters::cli
