#pragma once
// The planform case (study "planform", validation/cases/planform.toml) as a table with the
// columns the Table 5.1 audit programs read: n, wing, type (Rect/Trap), mounting,
// root_chord_ft, tip_chord_ft, span_ft. One row per surface, in file order.

#include "case.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace walters::cli {

class PlanformTable {
public:
  explicit PlanformTable(const std::filesystem::path& case_file);
  [[nodiscard]] std::size_t size() const { return rows_.size(); }
  [[nodiscard]] const std::string& text(std::size_t row, const std::string& column) const;
  [[nodiscard]] double number(std::size_t row, const std::string& column) const;

private:
  std::vector<std::string> columns_;
  std::vector<std::vector<std::string>> rows_;
  std::vector<std::vector<double>> numbers_;
};

} // namespace walters::cli
