#pragma once
// The runs of one `walters run` or `walters check`: the --set overrides as a plan (fixed keys
// and up to two swept keys, whose Cartesian product is run), and the parallel execution of the
// plan with results handed back in run order.

#include "case.hpp"
#include "study.hpp"

#include <cstddef>
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace walters::cli {

/// A usage error of the command line (exit status 2).
class UsageError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// A numerical failure of a run (exit status 3).
class NumericalError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// One swept key and its values (as TOML text).
struct Axis {
  std::string key;
  std::vector<std::string> values;
};

/// The runs asked for: fixed overrides and 0, 1 or 2 swept keys (first key outer).
struct Plan {
  std::vector<Override> fixed;
  std::vector<Axis> axes;
  [[nodiscard]] std::size_t runs() const;
  /// The overrides of run `i` (fixed, then the value of each swept key).
  [[nodiscard]] std::vector<Override> overrides(std::size_t i) const;
  /// Index of run `i`'s value along each axis.
  [[nodiscard]] std::vector<std::size_t> position(std::size_t i) const;
  /// "spring.k_N_m = 1000" (", " between the keys of a grid), empty for a single run.
  [[nodiscard]] std::string label(std::size_t i, const Case& c) const;
};

/// Most runs of one command (the product of the swept keys' value counts).
inline constexpr std::size_t max_runs = 1000000;

/// Parses the --set arguments; throws UsageError on a malformed argument, a key given twice,
/// more than two swept keys or more than max_runs runs.
Plan parse_plan(const std::vector<std::string>& sets);

/// Checks every value of every swept key on its own against the case file (so that every bad
/// value is reported at once); throws CaseError.
void check_plan_values(const std::filesystem::path& file, const Plan& plan);

/// Runs every case of the plan on `jobs` threads (0: every core) and calls `consume(i, case,
/// outcome)` on the calling thread in run order, keeping at most a few runs in memory. The
/// first failing run (in run order) stops the rest: its CaseError (bad input; a domain error of
/// an equation becomes one), NumericalError or other exception is rethrown.
void run_plan(const std::filesystem::path& file, const Plan& plan, unsigned jobs,
              const std::function<void(std::size_t, const Case&, Outcome&)>& consume);

} // namespace walters::cli
