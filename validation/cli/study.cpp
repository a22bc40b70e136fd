// The study registry and helpers shared by the studies.

#include "study.hpp"

#include "audit.hpp"

#include <algorithm>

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

std::string pole_text(std::complex<double> z, int digits) {
  if (std::abs(z.imag()) <= 1e-12 * std::abs(z)) return num(z.real(), digits);
  return num(z.real(), digits) + (z.imag() >= 0 ? " + " : " − ") + num(std::abs(z.imag()), digits) + "i";
}

std::string units_text() {
  return "Units: each study works in the units of the thesis section it reproduces, so that its inputs and "
         "results compare with the printed numbers directly: planform (Table 5.1), wake (Section 5.1.2, Eq. (5.1)) "
         "and maglev (Section 5.1.1) in feet, slugs and seconds, as printed there; towed (Section 5.2.1) and "
         "ring_wing (Section 3.2.2, Figures 3-12 to 3-21) in SI, as printed there. Every dimensional key and "
         "result field names its unit (`_ft`, `_m`, `_slug`, `_kg`, `_rad_s`, ...), and result.json repeats each input's "
         "unit. Angles are in radians except where a key says `_deg`; frequencies in rad/s except where it says `_hz`.";
}

nlohmann::ordered_json modes_json(const std::vector<walters::control::NamedMode>& modes) {
  nlohmann::ordered_json j = nlohmann::ordered_json::array();
  for (const auto& m : modes) {
    nlohmann::ordered_json poles = nlohmann::ordered_json::array();
    for (const auto& z : m.poles) poles.push_back({z.real(), z.imag()});
    j.push_back({{"name", m.name}, {"omega_rad_s", m.omega_rad_s}, {"damping", m.damping}, {"poles", poles}, {"stable", m.stable}});
  }
  return j;
}

std::string open_loop_markdown(const std::vector<walters::control::NamedMode>& modes, const std::string& split,
                               const std::string& unstable_note) {
  std::string md;
  if (std::all_of(modes.begin(), modes.end(), [](const auto& m) { return m.stable; })) {
    md += "The open loop is stable.\n\n";
  } else {
    md += "**The open loop is unstable**:";
    for (const auto& m : modes)
      if (!m.stable) md += " " + m.name + " with pole " + pole_text(m.poles.front()) + " 1/s;";
    md.back() = '.';
    md += unstable_note.empty() ? "\n\n" : " " + unstable_note + "\n\n";
  }
  md += "Modes named by continuation from the uncoupled " + split +
        ", independent of the Bryson weights and of units:\n\n| mode | ω (rad/s) | ζ | poles (1/s) | stable |\n"
        "|---|---|---|---|---|\n";
  for (const auto& m : modes) {
    std::string poles;
    for (const auto& z : m.poles) poles += (poles.empty() ? "" : ", ") + pole_text(z);
    md += "| " + m.name + " | " + num(m.omega_rad_s, 5) + " | " + num(m.damping, 4) + " | " + poles + " | " +
          (m.stable ? "yes" : "**no**") + " |\n";
  }
  return md;
}

std::string markdown_matrix(const Eigen::MatrixXd& m, const std::vector<std::string>& row_names,
                            const std::vector<std::string>& col_names) {
  std::string md = "| |";
  for (const auto& c : col_names) md += " " + c + " |";
  md += "\n|---|";
  for (std::size_t j = 0; j < col_names.size(); ++j) md += "---|";
  md += "\n";
  const double scale = m.size() ? m.cwiseAbs().maxCoeff() : 0.0;
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    md += "| " + row_names[static_cast<std::size_t>(i)] + " |";
    for (Eigen::Index j = 0; j < m.cols(); ++j)
      md += " " + (std::abs(m(i, j)) <= 1e-12 * scale ? std::string("0") : num(m(i, j))) + " |"; // rounding zeros as 0
    md += "\n";
  }
  return md;
}

} // namespace walters::cli
