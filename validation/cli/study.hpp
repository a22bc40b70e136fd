#pragma once
// What a study run produces: the result.json fields, the results part of report.md and the
// figures (written by the audit's figure code, walters::audit::write_figure).

#include "case.hpp"

#include "walters/control/modes_by_continuation.hpp"

#include <nlohmann/json.hpp>

#include <Eigen/Dense>

#include <complex>
#include <string>
#include <vector>

namespace walters::cli {

/// A figure: a table of columns, plotted as y columns against column x.
struct Figure {
  std::string name, title;
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  int x = 0;                 ///< column of the abscissa
  std::vector<int> y;        ///< columns plotted
  std::string setup;         ///< gnuplot `set` lines (axes, labels, scales)
  std::string style = "l";   ///< gnuplot style: "l" lines, "lp", "p"
  std::vector<int> y_x;      ///< abscissa column of each y (empty: x for all)
};

/// A quantity a sweep summarises across its runs (NaN: not defined for this run).
struct SummaryValue {
  std::string name, unit;
  double value{};
};

/// The outcome of one run.
struct Outcome {
  nlohmann::ordered_json result = nlohmann::ordered_json::object();
  std::string report;  ///< Markdown, results only (the inputs are echoed by the caller)
  std::vector<Figure> figures;
  std::vector<SummaryValue> summary; ///< empty: every number of `result` near its top
};

/// Runs the study of `c`. Throws walters::domain_error for inputs outside an equation's
/// domain, walters::control::control_error (and std::runtime_error) for numerical failures.
Outcome run_study(const Case& c);

Outcome run_towed(const Case& c);
Outcome run_planform(const Case& c);
Outcome run_ring_wing(const Case& c);
Outcome run_wake(const Case& c);
Outcome run_maglev(const Case& c);

// Helpers for the studies.
nlohmann::ordered_json rows_json(const Eigen::MatrixXd& m);
nlohmann::ordered_json complex_json(const Eigen::VectorXcd& v);
std::string markdown_matrix(const Eigen::MatrixXd& m, const std::vector<std::string>& row_names,
                            const std::vector<std::string>& col_names);
std::string num(double v, int digits = 6);
/// A pole for report.md, "-1.5 + 2i"; an imaginary part below 1e-12 |z| (a rounding zero) is
/// left out.
std::string pole_text(std::complex<double> z, int digits = 5);
/// The units of the studies and why they differ (walters help, the docs page).
std::string units_text();
/// result.json's open_loop_modes: [{name, omega_rad_s, damping, poles, stable}].
nlohmann::ordered_json modes_json(const std::vector<walters::control::NamedMode>& modes);
/// report.md's open-loop section body: stable or not (with the unstable poles), then the modes
/// table; `split` names the uncoupled subsystems the names come from.
std::string open_loop_markdown(const std::vector<walters::control::NamedMode>& modes, const std::string& split,
                               const std::string& unstable_note);

} // namespace walters::cli

namespace walters::cli {
Schema towed_schema();
Schema planform_schema();
Schema ring_wing_schema();
Schema wake_schema();
Schema maglev_schema();
} // namespace walters::cli
