#pragma once
// Reading the project's data tables: tab-separated, '#' comment lines, one header line.
// Used by validation programs (thesis inputs) and unit tests (reference values).

#include <cstddef>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace walters::data {

class Table {
public:
  explicit Table(const std::filesystem::path& file) : file_(file) {
    std::ifstream in(file);
    if (!in) throw std::runtime_error("cannot open data table " + file.string());
    std::string line;
    while (std::getline(in, line)) {
      if (!line.empty() && line.back() == '\r') line.pop_back();
      if (line.empty() || line.front() == '#') continue;
      auto cells = split(line);
      if (columns_.empty()) {
        columns_ = std::move(cells);
      } else {
        if (cells.size() != columns_.size())
          throw std::runtime_error(file.string() + ": row with " + std::to_string(cells.size()) +
                                   " cells, header has " + std::to_string(columns_.size()));
        rows_.push_back(std::move(cells));
      }
    }
  }

  [[nodiscard]] std::size_t size() const { return rows_.size(); }
  [[nodiscard]] const std::string& text(std::size_t row, const std::string& column) const {
    return rows_.at(row).at(index(column));
  }
  [[nodiscard]] double number(std::size_t row, const std::string& column) const {
    const std::string& t = text(row, column);
    std::size_t used = 0;
    const double v = std::stod(t, &used);
    if (used != t.size())
      throw std::runtime_error(file_.string() + ": '" + t + "' in column " + column + " is not a number");
    return v;
  }

private:
  static std::vector<std::string> split(const std::string& line) {
    std::vector<std::string> out;
    std::string cell;
    std::istringstream in(line);
    while (std::getline(in, cell, '\t')) out.push_back(cell);
    return out;
  }
  [[nodiscard]] std::size_t index(const std::string& column) const {
    for (std::size_t i = 0; i < columns_.size(); ++i)
      if (columns_[i] == column) return i;
    throw std::runtime_error(file_.string() + ": no column " + column);
  }

  std::filesystem::path file_;
  std::vector<std::string> columns_;
  std::vector<std::vector<std::string>> rows_;
};

} // namespace walters::data
