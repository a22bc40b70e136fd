#pragma once
// What `walters run` writes into --out: result.json (a sweep's runs streamed as they finish),
// report.md (a sweep: a summary across runs and the results of at most 8 representative runs)
// and figures/ (CSV, gnuplot script, SVG and PNG; a sweep: the summary quantities against the
// swept key, a heat map per quantity for two keys, and the curves of the representative runs).

#include "case.hpp"
#include "output_folder.hpp"
#include "study.hpp"
#include "sweep.hpp"

#include <cstddef>
#include <filesystem>
#include <fstream>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace walters::cli {

/// Most runs whose curves a sweep's figures and report show in full.
inline constexpr std::size_t representative_runs = 8;

class RunWriter {
public:
  RunWriter(OutputFolder& out, std::filesystem::path case_file, const Plan& plan, bool figures);
  /// Adds run `i` (called in run order).
  void add(std::size_t i, const Case& c, Outcome& o);
  /// Writes the rest and the figures; returns warnings (e.g. figures skipped).
  std::vector<std::string> finish();

private:
  struct Kept {
    std::size_t index;
    std::string label;
    Outcome outcome;
  };
  void write_figures(std::vector<std::string>& warnings);
  OutputFolder& out_;
  std::filesystem::path case_file_;
  const Plan& plan_;
  bool figures_;
  bool sweep_;
  std::set<std::size_t> representative_;
  std::ofstream json_;
  std::vector<Kept> kept_;
  std::unique_ptr<Case> first_case_;
  std::vector<std::string> summary_names_, summary_units_;
  std::vector<std::vector<double>> summary_rows_;   // per run: axis values, then the summary values
  std::vector<std::vector<std::string>> axis_shown_; // per run: the swept values as written
  nlohmann::ordered_json sweep_values_ = nlohmann::ordered_json::array();
  nlohmann::ordered_json run_values_ = nlohmann::ordered_json::array();
  nlohmann::ordered_json single_;                   // the result of a single run
};

/// The summary quantities of a run: Outcome::summary, or else every number of result.json at
/// the top level or one level down.
std::vector<SummaryValue> summary_of(const Outcome& o);

/// `v` as report.md prints it: 0 for |v| <= 1e-12 scale (a rounding zero), else 6 digits.
std::string shown_number(double v, double scale, int digits = 6);

} // namespace walters::cli
