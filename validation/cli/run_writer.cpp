// result.json, report.md and figures/ of a run or a sweep (see run_writer.hpp).

#include "run_writer.hpp"

#include "audit.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <sstream>
#include <string_view>
#include <utility>

namespace fs = std::filesystem;

namespace walters::cli {

namespace {

nlohmann::ordered_json inputs_json(const Case& c) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const auto& [key, v] : c.values()) {
    const auto* k = c.schema().find(key);
    nlohmann::ordered_json value;
    switch (v.type) {
      case Type::number: value = v.number; break;
      case Type::integer: value = v.integer; break;
      case Type::text: value = v.text; break;
      case Type::number_list: value = v.list; break;
    }
    j[key] = {{"value", value}, {"unit", k && !k->unit.empty() ? k->unit : "-"}, {"from", v.origin}};
  }
  return j;
}

bool swept(const Plan& p, const std::string& key) {
  return std::any_of(p.axes.begin(), p.axes.end(), [&](const Axis& a) { return a.key == key; });
}

std::string inputs_markdown(const Case& c, const Plan& plan) {
  std::string md = "| key | value | unit | from |\n|---|---|---|---|\n";
  for (const auto& [key, v] : c.values()) {
    const auto* k = c.schema().find(key);
    md += "| `" + key + "` | " + (swept(plan, key) ? "swept" : v.show()) + " | " + (k && !k->unit.empty() ? k->unit : "-") +
          " | " + v.origin + " |\n";
  }
  return md;
}

// A swept value as a number for the x axis (a text value: its position on the axis).
double axis_number(const Value& v, std::size_t position) {
  if (v.type == Type::number) return v.number;
  if (v.type == Type::integer) return static_cast<double>(v.integer);
  return static_cast<double>(position);
}

std::string slug(const std::string& s) {
  std::string out;
  for (const char ch : s) out += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
  return out;
}

// Text for a gnuplot single-quoted string (a control character, e.g. a newline in a swept
// file name, would end the command: shown as a space).
std::string gp_quote(const std::string& s) {
  std::string out;
  for (const char ch : s) {
    if (ch == '\'') out += "''";
    else out += std::iscntrl(static_cast<unsigned char>(ch)) ? ' ' : ch;
  }
  return out;
}

// The unit a result name ends with (the part before a '.' of a per-model field): "area_m2" m2,
// "lift_per_rad_N.strip" N/rad, "theta_end_rad" rad; "-" for none.
std::string unit_of_name(const std::string& name) {
  static const std::pair<const char*, const char*> suffixes[] = {
      {"_per_rad_N", "N/rad"}, {"_per_rad", "1/rad"}, {"_ft2_s", "ft2/s"}, {"_ft_s", "ft/s"}, {"_m_s", "m/s"},
      {"_rad_s", "rad/s"},     {"_ft2", "ft2"},       {"_m2", "m2"},       {"_ft", "ft"},     {"_m", "m"},
      {"_rad", "rad"},         {"_deg", "deg"},       {"_hz", "Hz"},       {"_Hz", "Hz"},     {"_N", "N"},
      {"_kg", "kg"},           {"_slug", "slug"},     {"_lbf", "lbf"},     {"_s", "s"}};
  const std::string head = name.substr(0, name.find('.'));
  for (const auto& [suffix, unit] : suffixes) {
    const std::string_view sv(suffix);
    if (head.size() > sv.size() && head.compare(head.size() - sv.size(), sv.size(), sv) == 0) return unit;
  }
  return "-";
}

std::string png_tail(const std::string& name) {
  return "\nset terminal pngcairo size 860,600 font 'sans,11'\nset output '" + name + ".png'\nreplot\nset output\n";
}

std::string plot_single(const Figure& f) {
  std::string body = f.setup + "\nplot ";
  for (std::size_t yi = 0; yi < f.y.size(); ++yi) {
    const int y = f.y[yi];
    const int x = f.y_x.empty() ? f.x : f.y_x[yi];
    body += std::string(yi ? ", " : "") + "data u " + std::to_string(x + 1) + ":" + std::to_string(y + 1) + " w " +
            (x == f.x ? f.style : std::string("p pt 7 ps 1.5")) + " lw 2 t '" +
            gp_quote(f.columns[static_cast<std::size_t>(y)]) + "' noenhanced";
  }
  return body;
}

// The representative runs' curves: colour per run (at most 8: the palette's eight line types),
// dash type per column; column 1 of the data is the run number.
std::string plot_overlay(const std::vector<const Figure*>& figs, const std::vector<std::string>& labels) {
  const Figure& f = *figs.front();
  std::string body = f.setup + "\nset key outside right top font ',9' noenhanced\nplot ";
  bool first = true;
  for (std::size_t run = 0; run < figs.size(); ++run)
    for (std::size_t yi = 0; yi < f.y.size(); ++yi) {
      const int ycol = f.y[yi];
      if (std::find(figs[run]->y.begin(), figs[run]->y.end(), ycol) == figs[run]->y.end()) continue; // not drawn for this run
      const auto& rows = figs[run]->rows;
      if (std::none_of(rows.begin(), rows.end(), [&](const auto& r) {
            return static_cast<std::size_t>(ycol) < r.size() && std::isfinite(r[static_cast<std::size_t>(ycol)]);
          }))
        continue; // no point of this run (e.g. no measured data at its aspect ratio): nothing to draw
      const int y = ycol + 2;
      const int x = (f.y_x.empty() ? f.x : f.y_x[yi]) + 2;
      body += std::string(first ? "" : ", ") + "data u " + std::to_string(x) + ":(($1==" + std::to_string(run + 1) +
              ")?$" + std::to_string(y) + ":NaN) w " + (x == f.x + 2 ? f.style : std::string("p pt 7 ps 1.5")) +
              " lw 2 lc " + std::to_string(run + 1) + " dt " + std::to_string(yi + 1) + " t '" +
              gp_quote(f.columns[static_cast<std::size_t>(ycol)] + ", " + labels[run]) + "' noenhanced";
      first = false;
    }
  if (first) body += "NaN notitle";
  return body;
}

void write_text(const fs::path& p, const std::string& text, const std::string& shown) {
  std::ofstream out(p);
  out << text;
  if (!out) throw OutputError("cannot write " + shown);
}

} // namespace

std::string shown_number(double v, double scale, int digits) {
  if (std::isfinite(v) && std::abs(v) <= 1e-12 * std::abs(scale)) return "0";
  return num(v, digits);
}

std::vector<SummaryValue> summary_of(const Outcome& o) {
  if (!o.summary.empty()) return o.summary;
  std::vector<SummaryValue> s;
  for (const auto& [k, v] : o.result.items()) {
    if (v.is_number()) s.push_back({k, unit_of_name(k), v.get<double>()});
    if (v.is_object())
      for (const auto& [k2, v2] : v.items())
        if (v2.is_number()) s.push_back({k + "." + k2, unit_of_name(k + "." + k2), v2.get<double>()});
  }
  return s;
}

RunWriter::RunWriter(OutputFolder& out, fs::path case_file, const Plan& plan, bool figures)
    : out_(out), case_file_(std::move(case_file)), plan_(plan), figures_(figures), sweep_(!plan.axes.empty()) {
  const std::size_t n = plan.runs();
  const std::size_t r = std::min(n, representative_runs);
  for (std::size_t k = 0; k < r; ++k)
    representative_.insert(r == 1 ? 0 : static_cast<std::size_t>(std::llround(static_cast<double>(k) * static_cast<double>(n - 1) / static_cast<double>(r - 1))));
}

void RunWriter::add(std::size_t i, const Case& c, Outcome& o) {
  if (!first_case_) first_case_ = std::make_unique<Case>(c);
  if (!sweep_) {
    single_["study"] = c.schema().study;
    single_["case_file"] = case_file_.string();
    single_["inputs"] = inputs_json(c);
    for (const auto& [k, v] : o.result.items()) single_[k] = v;
    kept_.push_back({i, "", std::move(o)});
    return;
  }
  if (i == 0) {
    json_.open(out_.stage("result.json"));
    json_ << "{\"study\": " << nlohmann::ordered_json(c.schema().study).dump()
          << ",\n \"case_file\": " << nlohmann::ordered_json(case_file_.string()).dump() << ",\n \"runs\": [\n";
  }
  nlohmann::ordered_json run;
  run["inputs"] = inputs_json(c);
  for (const auto& [k, v] : o.result.items()) run[k] = v;
  json_ << (i ? ",\n  " : "  ") << run.dump();
  if (!json_) throw OutputError("cannot write " + out_.shown("result.json"));

  const auto pos = plan_.position(i);
  sweep_values_.push_back(run["inputs"][plan_.axes[0].key]["value"]);
  nlohmann::ordered_json rv = nlohmann::ordered_json::array();
  std::vector<double> row;
  std::vector<std::string> shown;
  for (std::size_t k = 0; k < plan_.axes.size(); ++k) {
    rv.push_back(run["inputs"][plan_.axes[k].key]["value"]);
    row.push_back(axis_number(c.value(plan_.axes[k].key), pos[k]));
    shown.push_back(c.value(plan_.axes[k].key).show());
  }
  if (plan_.axes.size() > 1) run_values_.push_back(rv);
  const auto summary = summary_of(o);
  if (i == 0)
    for (const auto& s : summary) {
      summary_names_.push_back(s.name);
      summary_units_.push_back(s.unit);
    }
  for (std::size_t k = 0; k < summary_names_.size(); ++k) {
    double v = std::numeric_limits<double>::quiet_NaN();
    for (const auto& s : summary)
      if (s.name == summary_names_[k]) v = s.value;
    row.push_back(v);
  }
  summary_rows_.push_back(row);
  axis_shown_.push_back(shown);
  if (representative_.count(i)) kept_.push_back({i, plan_.label(i, c), std::move(o)});
}

std::vector<std::string> RunWriter::finish() {
  std::vector<std::string> warnings;
  const Schema& schema = first_case_->schema();
  if (!sweep_) {
    write_text(out_.stage("result.json"), single_.dump(1) + "\n", out_.shown("result.json"));
  } else {
    nlohmann::ordered_json sw{{"key", plan_.axes[0].key}, {"values", sweep_values_}};
    if (plan_.axes.size() > 1) {
      nlohmann::ordered_json keys = nlohmann::ordered_json::array();
      for (const auto& a : plan_.axes) keys.push_back(a.key);
      sw["keys"] = keys;
      sw["run_values"] = run_values_;
    }
    json_ << "\n ],\n \"sweep\": " << sw.dump() << "\n}\n";
    json_.close();
    if (!json_) throw OutputError("cannot write " + out_.shown("result.json"));
  }

  // report.md
  std::string md = "# walters run: " + schema.title + "\n\nStudy `" + schema.study + "` (thesis: " + schema.reference +
                   "), case file `" + case_file_.string() + "`.\n\n## Inputs\n\n" + inputs_markdown(*first_case_, plan_);
  const std::size_t n = plan_.runs();
  if (sweep_) {
    for (const auto& a : plan_.axes) {
      md += "\nSwept: `" + a.key + "` = ";
      if (a.values.size() <= 20) {
        for (std::size_t k = 0; k < a.values.size(); ++k) md += std::string(k ? ", " : "") + a.values[k];
      } else {
        md += std::to_string(a.values.size()) + " values, " + a.values.front() + " ... " + a.values.back();
      }
      md += "\n";
    }
    if (plan_.axes.size() == 2) md += "\nThe two keys' Cartesian product: " + std::to_string(n) + " runs.\n";
    md += "\n## Summary across the " + std::to_string(n) + " runs\n\n| quantity | unit | smallest | at | largest | at |\n|---|---|---|---|---|---|\n";
    const std::size_t na = plan_.axes.size();
    for (std::size_t k = 0; k < summary_names_.size(); ++k) {
      std::size_t lo = n, hi = n;
      for (std::size_t r = 0; r < summary_rows_.size(); ++r) {
        const double v = summary_rows_[r][na + k];
        if (!std::isfinite(v)) continue;
        if (lo == n || v < summary_rows_[lo][na + k]) lo = r;
        if (hi == n || v > summary_rows_[hi][na + k]) hi = r;
      }
      auto at = [&](std::size_t r) {
        std::string s;
        for (std::size_t a = 0; a < na; ++a) s += (a ? ", " : "") + axis_shown_[r][a];
        return s;
      };
      if (lo == n) {
        md += "| " + summary_names_[k] + " | " + summary_units_[k] + " | - | - | - | - |\n";
        continue;
      }
      md += "| " + summary_names_[k] + " | " + summary_units_[k] + " | " + num(summary_rows_[lo][na + k]) + " | " + at(lo) +
            " | " + num(summary_rows_[hi][na + k]) + " | " + at(hi) + " |\n";
    }
    md += "\nEvery run's summary quantities: `figures/sweep_summary.csv`; every run in full: `result.json` (`runs`).";
    if (n > kept_.size()) md += " The results below are those of " + std::to_string(kept_.size()) + " representative runs.";
    md += "\n";
  }
  for (const auto& k : kept_) {
    md += "\n## Results" + (sweep_ ? ", " + k.label : std::string()) + "\n\n";
    std::string r = k.outcome.report;
    if (sweep_) { // demote headings one level under the run's heading
      std::string demoted;
      std::istringstream in(r);
      for (std::string line; std::getline(in, line);) demoted += (line.rfind("###", 0) == 0 ? "#" + line : line) + "\n";
      r = demoted;
    }
    md += r;
  }
  md += "\nEvery number above is in `result.json` at full precision; figure data in `figures/`.\n";
  write_text(out_.stage("report.md"), md, out_.shown("report.md"));
  write_figures(warnings);
  return warnings;
}

void RunWriter::write_figures(std::vector<std::string>& warnings) {
  struct Pending {
    std::string name, title, body;
    std::vector<std::string> columns;
    std::vector<std::vector<double>> rows;
  };
  std::vector<Pending> figs;
  const auto& first = kept_.front().outcome.figures;
  if (!sweep_) {
    for (const auto& f : first) figs.push_back({f.name, f.title, plot_single(f), f.columns, f.rows});
  } else {
    std::vector<std::string> labels;
    for (const auto& k : kept_) labels.push_back(k.label);
    for (std::size_t fi = 0; fi < first.size(); ++fi) {
      const Figure& f = first[fi];
      std::vector<const Figure*> per_run;
      Pending p{f.name, f.title + ", " + std::to_string(kept_.size()) + " runs", "", {"run"}, {}};
      p.columns.insert(p.columns.end(), f.columns.begin(), f.columns.end());
      for (std::size_t r = 0; r < kept_.size(); ++r) {
        if (kept_[r].outcome.figures.size() <= fi || kept_[r].outcome.figures[fi].columns != f.columns) {
          per_run.push_back(&f); // another layout (e.g. a swept model choice): curves of the first run's kind only
          continue;
        }
        const Figure& fr = kept_[r].outcome.figures[fi];
        per_run.push_back(&fr);
        for (const auto& row : fr.rows) {
          std::vector<double> x{static_cast<double>(r + 1)};
          x.insert(x.end(), row.begin(), row.end());
          p.rows.push_back(std::move(x));
        }
      }
      p.body = plot_overlay(per_run, labels);
      figs.push_back(std::move(p));
    }
    // The summary quantities of every run.
    const std::size_t na = plan_.axes.size();
    std::vector<std::string> cols;
    for (const auto& a : plan_.axes) cols.push_back(a.key);
    cols.insert(cols.end(), summary_names_.begin(), summary_names_.end());
    const std::string xlabel = plan_.axes[0].key;
    if (na == 1) {
      std::vector<std::string> units;
      for (const auto& u : summary_units_)
        if (std::find(units.begin(), units.end(), u) == units.end()) units.push_back(u);
      // Rows sorted by the swept value so that lines join neighbours.
      std::vector<std::vector<double>> rows = summary_rows_;
      std::stable_sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) { return a[0] < b[0]; });
      figs.push_back({"sweep_summary", "Summary quantities of every run against " + xlabel, "", cols, rows});
      figs.back().body = "set xlabel '" + gp_quote(xlabel) + "' noenhanced\nplot NaN notitle";
      // One figure per unit, at most 8 curves each (the palette's eight line types, so no two
      // curves look alike): sweep_UNIT, then sweep_UNIT_2, ... Markers only where they stay apart.
      const std::string style = rows.size() <= 200 ? "lp pt 7 ps 0.4" : "l";
      for (const auto& u : units) {
        std::vector<std::size_t> drawn;
        for (std::size_t k = 0; k < summary_names_.size(); ++k)
          if (summary_units_[k] == u &&
              std::any_of(rows.begin(), rows.end(), [&](const auto& row) { return std::isfinite(row[na + k]); }))
            drawn.push_back(k); // not those undefined in every run (e.g. the peak of an unstable open loop)
        const std::size_t parts = (drawn.size() + representative_runs - 1) / representative_runs;
        for (std::size_t part = 0; part < parts; ++part) {
          const std::string unit_name = u == "-" ? "dimensionless" : u;
          Pending p{"sweep_" + slug(unit_name) + (part ? "_" + std::to_string(part + 1) : ""), "", "", cols, rows};
          p.title = "Against " + xlabel + " (" + unit_name + (parts > 1 ? ", " + std::to_string(part + 1) + " of " + std::to_string(parts) : "") + ")";
          p.body = "set xlabel '" + gp_quote(xlabel) + "' noenhanced\nset ylabel '" + gp_quote(u) +
                   "' noenhanced\nset key outside right top font ',9' noenhanced\nplot ";
          for (std::size_t c = part * representative_runs; c < std::min(drawn.size(), (part + 1) * representative_runs); ++c) {
            const std::size_t k = drawn[c];
            p.body += std::string(c > part * representative_runs ? ", " : "") + "data u 1:" + std::to_string(na + k + 1) +
                      " w " + style + " lw 1.5 lt " + std::to_string(c - part * representative_runs + 1) + " t '" +
                      gp_quote(summary_names_[k]) + "' noenhanced";
          }
          figs.push_back(std::move(p));
        }
      }
    } else {
      // Heat maps over the grid (first key outer: one block per value of the first key).
      const std::size_t n2 = plan_.axes[1].values.size();
      for (std::size_t k = 0; k < summary_names_.size() && k < 12; ++k) {
        Pending p{"sweep_map_" + slug(summary_names_[k]), summary_names_[k] + " (" + summary_units_[k] + ") over " +
                                                              plan_.axes[0].key + " and " + plan_.axes[1].key,
                  "", {plan_.axes[0].key, plan_.axes[1].key, summary_names_[k]}, {}};
        for (std::size_t r = 0; r < summary_rows_.size(); ++r) {
          p.rows.push_back({summary_rows_[r][0], summary_rows_[r][1], summary_rows_[r][na + k]});
          if ((r + 1) % n2 == 0 && r + 1 < summary_rows_.size()) p.rows.push_back({});
        }
        p.body = "set view map\nset xlabel '" + gp_quote(plan_.axes[0].key) + "' noenhanced\nset ylabel '" +
                 gp_quote(plan_.axes[1].key) + "' noenhanced\nset cblabel '" + gp_quote(summary_units_[k]) +
                 "' noenhanced\nset palette defined (0 '#440154', 1 '#3b528b', 2 '#21918c', 3 '#5ec962', 4 '#fde725')\nsplot data u 1:2:3 w pm3d notitle";
        figs.push_back(std::move(p));
      }
      figs.push_back({"sweep_summary", "Summary quantities of every run", "set xlabel '" + gp_quote(xlabel) +
                                                                               "' noenhanced\nplot NaN notitle",
                      cols, summary_rows_});
    }
  }
  const fs::path dir = out_.staging() / "figures";
  std::vector<std::string> names;
  for (const auto& f : figs) {
    (void)out_.stage("figures/" + f.name + ".csv");
    (void)out_.stage("figures/" + f.name + ".gp");
    walters::audit::write_figure(dir, f.name, f.title, f.columns, f.rows,
                                 figures_ ? f.body + png_tail(f.name) : f.body, false);
    if (figures_ && f.name != "sweep_summary") names.push_back(f.name);
  }
  if (!figures_) return;
  try {
    walters::audit::render_figures(dir, names);
  } catch (const std::exception&) {
    warnings.push_back("gnuplot failed (its message is above); figures skipped, the results are written");
  }
  if (!warnings.empty()) return; // a failed render may leave partial SVGs: none is kept
  bool missing = false;
  for (const auto& name : names)
    for (const char* ext : {".svg", ".png"}) {
      if (fs::exists(dir / (name + ext))) {
        (void)out_.stage("figures/" + name + ext);
      } else {
        missing = true;
      }
    }
  if (missing && warnings.empty())
    warnings.push_back("some figures were not rendered (is gnuplot with the svg and pngcairo terminals installed?); "
                       "their data and scripts are in figures/");
}

} // namespace walters::cli
