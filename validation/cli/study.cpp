// The study registry and helpers shared by the studies.

#include "study.hpp"

#include "audit.hpp"

namespace walters::cli {

const std::vector<Schema>& schemas() {
  static const std::vector<Schema> all{planform_schema(), ring_wing_schema(), wake_schema(), towed_schema(),
                                       maglev_schema()};
  return all;
}

Outcome run_study(const Case& c) {
  const std::string& s = c.schema().study;
  if (s == "towed") return run_towed(c);
  if (s == "planform") return run_planform(c);
  if (s == "ring_wing") return run_ring_wing(c);
  if (s == "wake") return run_wake(c);
  if (s == "maglev") return run_maglev(c);
  throw std::logic_error("no runner for study " + s);
}

nlohmann::ordered_json rows_json(const Eigen::MatrixXd& m) {
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    nlohmann::ordered_json row = nlohmann::ordered_json::array();
    for (Eigen::Index j = 0; j < m.cols(); ++j) row.push_back(m(i, j));
    rows.push_back(row);
  }
  return rows;
}

nlohmann::ordered_json complex_json(const Eigen::VectorXcd& v) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) out.push_back({v(i).real(), v(i).imag()});
  return out;
}

std::string num(double v, int digits) { return walters::audit::format_number(v, digits); }

std::string markdown_matrix(const Eigen::MatrixXd& m, const std::vector<std::string>& row_names,
                            const std::vector<std::string>& col_names) {
  std::string md = "| |";
  for (const auto& c : col_names) md += " " + c + " |";
  md += "\n|---|";
  for (std::size_t j = 0; j < col_names.size(); ++j) md += "---|";
  md += "\n";
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    md += "| " + row_names[static_cast<std::size_t>(i)] + " |";
    for (Eigen::Index j = 0; j < m.cols(); ++j) md += " " + num(m(i, j)) + " |";
    md += "\n";
  }
  return md;
}

} // namespace walters::cli
