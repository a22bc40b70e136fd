#pragma once
// Support for the validation programs and the audit runner (not part of the public library).
//
// A validation program recomputes the printed thesis values listed for it in the ledger
// (validation/ledger/*.tsv) and writes one record per ledger row to
// <out>/records/<program>.json. Its exit status is non-zero when a row got no record, when a
// verdict differs from the one the ledger expects, or when an erratum id is not defined in
// docs/errata.md. The record fields are the audit.json contract (see docs/audit-format.md).

#include "reading_search.hpp"
#include "trace_search.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace walters::audit {

/// One row of the ledger: a number as printed in the thesis, and who recomputes it.
struct LedgerRow {
  std::string key;                    ///< unique, stable id, e.g. "T5.1/FVS/AR"
  std::string source;                 ///< where it is printed: "Table 5.1", "Eq. (5.8)", ...
  std::string quantity;               ///< what it is
  std::optional<std::string> printed; ///< text exactly as printed; empty for curves and claims
  std::string unit;                   ///< "-" when dimensionless
  std::string program;                ///< validation program that recomputes it
  std::string expect;                 ///< verdict the ledger expects
};

/// The verdicts of the audit.json contract.
inline const std::vector<std::string>& verdicts() {
  static const std::vector<std::string> v{"reproduced",    "erratum",      "not-reproduced",
                                          "claim-holds",   "claim-fails",  "unstated-input",
                                          "finding-holds", "finding-fails"};
  return v;
}

/// Is `verdict` a finding (a check of something the thesis does not state)?
inline bool is_finding(const std::string& verdict) {
  return verdict == "finding-holds" || verdict == "finding-fails";
}

/// An alternative reading of a printed value (a suspected typo, a swapped entry, another input).
struct Variant {
  std::string label;     ///< what was changed, in words
  double computed{};     ///< the value under that reading
  bool matches_printed{}; ///< within the row's tolerance of the printed value
  /// Why a reading that matches the print is not taken as the explanation; empty when it is
  /// (or when it does not match). A not-reproduced row may hold a matching reading only with a
  /// reason (the runner fails otherwise).
  std::string rejected_because;
};

/// The systematic reading search of one row (see reading_search.hpp).
struct SearchSummary {
  std::size_t tried{}; ///< readings evaluated
  std::size_t near{};  ///< readings within ten tolerances
  std::size_t hits{};  ///< readings within one tolerance (each is also listed as a variant)
};

/// The effect of an erratum's correction on a downstream row or claim.
struct Impact {
  std::string erratum;  ///< the erratum whose correction is carried downstream
  std::string key;      ///< the audit key (or a claim) that is affected
  std::string quantity; ///< what it is, in words
  double as_printed{};  ///< value (claims: 1 holds, 0 fails) with the thesis's erroneous input
  double corrected{};   ///< value with the corrected input
  bool conclusion_changed{}; ///< a verdict, a claim or a design conclusion of the thesis changes
  std::string note;
};

/// Where a claim is stated in the thesis: a span of the normalised thesis text (lowercase, every
/// run of characters other than a-z and 0-9 one space, split on spaces) and, for a reader with
/// the printed thesis, its section and paragraph (scripts/thesis-spans checks both).
struct QuoteSpan {
  long start{};        ///< index of the first word
  long words{};        ///< number of words
  std::string sha1;    ///< first 12 hex digits of the SHA-1 of the words joined by single spaces
  std::string section; ///< thesis section, e.g. "3.2.2 (Lifting-Line Theory)"
  long paragraph{};    ///< prose paragraph of the section holding (or, for an equation, before) it
};

/// The entry of validation/claims.tsv for a claim row: its span, or the basis of a finding.
struct ClaimLocation {
  std::optional<QuoteSpan> span; ///< set for a claim of the thesis
  std::string basis;             ///< set for a finding (the thesis does not state it)
};

/// validation/claims.tsv: key -> span or basis. Throws when a row has both or neither.
std::map<std::string, ClaimLocation> read_claim_locations(const std::filesystem::path& file);

/// One audit.json record.
struct Record {
  LedgerRow row;
  std::optional<double> computed;
  std::optional<double> tolerance;
  std::string verdict;
  std::optional<std::string> erratum;
  std::string function;
  std::string note;
  std::vector<Variant> variants;
  std::optional<SearchSummary> search;
  /// The traced search of the row (trace_search.hpp): `search.intermediates` and `search.joint`
  /// of audit.json; null when the row was not searched over a trace.
  nlohmann::ordered_json search_trace;
  /// The nodes the row's value is computed from (audit.json `trace`); null when not traced.
  nlohmann::ordered_json trace;
  /// Findings only: what the project tests and why (the thesis does not state it).
  std::string basis;
  /// Claims only: where the thesis states what the row tests.
  std::optional<QuoteSpan> quote_span;
  /// The computed value lies exactly half a unit from the print: a rounding tie, recorded
  /// with both roundings as variants.
  bool tie{};
};

/// When a joint reading of a traced search is taken as the explanation of the rows it
/// reproduces (docs/audit-format.md, "Joint readings").
struct JointPolicy {
  std::string erratum;     ///< the id given to the rows it explains
  std::size_t min_rows{3}; ///< it reproduces at least this many not-reproduced rows
  double max_chance{0.01}; ///< and its decoy chance rate is at most this
};

nlohmann::ordered_json to_json(const Record& record);

/// All rows of every *.tsv file of a ledger folder, in file then row order.
std::vector<LedgerRow> read_ledger(const std::filesystem::path& folder);

/// Ids defined in docs/errata.md: headings of the form "## E-... " (first word after ##).
std::vector<std::string> read_erratum_ids(const std::filesystem::path& errata_md);

/// A number for a note: `significant_digits` significant digits, shortest form.
std::string format_number(double value, int significant_digits);

/// Numeric value of a printed number: "2.03", ".445", "-17454", "1.5e3".
double printed_value(const std::string& text);

/// Half a unit in the last printed digit: "2.64" -> 0.005, ".445" -> 0.0005, "0" -> 0.5,
/// "34908" -> 0.5, "1.2e3" -> 50. An integer's trailing zeros are taken as placeholders, not
/// significant digits: "58000" -> 500, "100" -> 50 (a printed "100.0" or "1.00e2" is exact to
/// its last digit).
double half_unit_tolerance(const std::string& text);

/// Writes `dir`/<name>.csv and <name>.gp and, if `render` and gnuplot is installed, renders
/// <name>.svg (the figure code of Session::figure, shared with the `walters` command).
void write_figure(const std::filesystem::path& dir, const std::string& name, const std::string& title,
                  const std::vector<std::string>& columns,
                  const std::vector<std::vector<double>>& rows, const std::string& gnuplot_body,
                  bool render = true);

/// Renders `dir`/<name>.gp to <name>.svg for every name in one gnuplot process (a gnuplot start
/// costs about as much CPU as plotting ten figures); no-op without gnuplot. Throws
/// std::runtime_error if gnuplot reports an error in any of the scripts.
void render_figures(const std::filesystem::path& dir, const std::vector<std::string>& names);

/// The record-keeping of one validation program.
class Session {
public:
  /// Reads `--ledger DIR`, `--out DIR`, `--errata FILE` and `--claims FILE` from the command line; the
  /// defaults are compiled in (the source tree and the configured audit folder).
  Session(std::string program, int argc, char** argv);

  /// The ledger row `key`, which must belong to this program.
  [[nodiscard]] const LedgerRow& row(const std::string& key) const;

  /// Compares `computed` with the printed value: `reproduced` within half a unit of the last
  /// printed digit plus `extra_tolerance` (the propagated rounding of printed inputs; say so in
  /// `note`), else `not-reproduced`. A value exactly half a unit away is a rounding tie
  /// (Record::tie), recorded with both roundings.
  Record& compare(const std::string& key, double computed, const std::string& function,
                  const std::string& note, double extra_tolerance = 0.0);

  /// Adds an alternative reading to a compared row. If the row did not reproduce and the
  /// variant does, the verdict becomes `erratum` with id `erratum_id`.
  Record& explain(const std::string& key, const std::string& erratum_id, const std::string& label,
                  double variant_value);

  /// Records a variant that was tried and does not explain the printed value. If it matches the
  /// print anyway, `rejected_because` must say why it is not the explanation.
  Record& tried(const std::string& key, const std::string& label, double variant_value,
                const std::string& rejected_because = "");

  /// Runs the systematic reading search (reading_search.hpp) on a compared row: `inputs` and
  /// `f` recompute the row; every reading that reproduces the print is added as a variant
  /// labelled "search: ...", rejected with `judge(hit)` (default: the chance statement).
  Record& search(const std::string& key, const std::vector<SearchInput>& inputs,
                 const std::function<double(const std::vector<double>&)>& f,
                 const std::function<std::string(const SearchHit&, const SearchResult&)>& judge = {});

  /// Runs the reading search over the intermediates of the traced computation `f` on the compared
  /// rows `keys` (f returns their values in that order), the rows together: each row gets its
  /// `trace`; a row not reproduced gets the per-row hits (rejected with the chance statement)
  /// and the joint readings that include it. With `policy`, the joint reading that reproduces
  /// the most not-reproduced rows (at least policy.min_rows) with a decoy chance rate at most
  /// policy.max_chance is accepted for those rows, which become `erratum` policy.erratum.
  /// Throws std::logic_error if f's unchanged values differ from the compared ones.
  void trace_search(const std::vector<std::string>& keys, const TracedComputation& f,
                    const std::optional<JointPolicy>& policy = std::nullopt);

  /// The recall self-test (trace_search.hpp, recall_selftest) on the rows of `keys` whose
  /// verdict is `reproduced`: `per_class` injections per class, seeded by `seed`; the trials are
  /// written to <out>/records/recall/<program>.json by finish().
  void recall(const std::vector<std::string>& keys, const TracedComputation& f, std::size_t per_class,
              std::uint64_t seed);

  /// Records the effect of an erratum's correction downstream (collected into errata.json).
  void impact(Impact entry);

  /// A qualitative claim checked with a number: `claim-holds` or `claim-fails`, located in the
  /// thesis by its span in validation/claims.tsv. A row that the table lists with a basis
  /// instead (the thesis does not state it) becomes `finding-holds` or `finding-fails`.
  Record& claim(const std::string& key, bool holds, std::optional<double> computed,
                const std::string& function, const std::string& note);

  /// A check of something the thesis does not state (the project's own finding):
  /// `finding-holds` or `finding-fails`. `basis` says what is tested and why; it must not be
  /// empty. A finding is never counted among the thesis's failures.
  Record& finding(const std::string& key, bool holds, std::optional<double> computed,
                  const std::string& function, const std::string& note, const std::string& basis);

  /// A value that depends on an input the thesis does not state; `note` says what was chosen.
  Record& unstated(const std::string& key, std::optional<double> computed,
                   const std::string& function, const std::string& note);

  /// Writes a figure's data as <out>/figures/<name>.csv and its script <name>.gp; finish()
  /// renders every figure of the run to <name>.svg in one gnuplot process, if gnuplot is
  /// installed. The plot commands refer to the CSV as `data`.
  /// Commas in column names become semicolons; NaN cells are written empty (gnuplot skips them).
  void figure(const std::string& name, const std::string& title,
              const std::vector<std::string>& columns,
              const std::vector<std::vector<double>>& rows, const std::string& gnuplot_body);

  /// Output folder of this run.
  [[nodiscard]] const std::filesystem::path& out() const { return out_; }

  /// Writes the records and checks them against the ledger; returns the exit status.
  int finish();

private:
  Record& fresh(const std::string& key);

  std::string program_;
  std::filesystem::path out_;
  std::filesystem::path errata_;
  std::map<std::string, ClaimLocation> locations_;
  std::vector<LedgerRow> rows_;
  std::map<std::string, Record> records_;
  std::vector<Impact> impacts_;
  std::vector<std::string> figures_;
  std::vector<RecallTrial> recall_;
};

/// The default reason a search hit is not taken as an explanation.
std::string chance_statement(const SearchHit& hit, const SearchResult& result);

} // namespace walters::audit
