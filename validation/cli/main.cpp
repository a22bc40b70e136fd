// The `walters` command: run a study from a case file, check a case file, list the keys.
//
//   walters run CASE [--set KEY=V[,V2,...]]... [--out DIR]
//   walters check CASE [--set KEY=V]...
//   walters help [STUDY] [--markdown]
//
// Exit status: 0 done; 1 bad input (nothing written); 2 usage error; 3 numerical failure.

#include "audit.hpp"
#include "case.hpp"
#include "study.hpp"

#include "walters/control/errors.hpp"
#include "walters/error.hpp"

#include <CLI/CLI.hpp>

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

namespace fs = std::filesystem;
using walters::cli::Case;
using walters::cli::CaseError;
using walters::cli::Outcome;
using walters::cli::Override;

namespace {

constexpr int exit_input = 1, exit_usage = 2, exit_numerical = 3;

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Sweep {
  std::vector<Override> fixed;
  std::string key;                 // empty: a single run
  std::vector<std::string> values;
};

Sweep parse_sets(const std::vector<std::string>& sets) {
  Sweep s;
  for (const auto& arg : sets) {
    auto [key, values] = walters::cli::split_set(arg);
    if (key.empty()) throw UsageError("--set " + arg + ": expected KEY=VALUE[,VALUE...]");
    for (const auto& v : values)
      if (v.empty()) throw UsageError("--set " + arg + ": empty value");
    if (values.size() == 1) {
      s.fixed.push_back({key, values[0]});
    } else {
      if (!s.key.empty()) throw UsageError("--set " + arg + ": only one --set may list several values (already sweeping " + s.key + ")");
      s.key = key;
      s.values = values;
    }
  }
  return s;
}

std::vector<Case> load_all(const fs::path& file, const Sweep& sw) {
  if (!fs::exists(file)) throw UsageError("no case file " + file.string());
  std::vector<Case> cases;
  if (sw.key.empty()) {
    cases.push_back(walters::cli::load_case(file, sw.fixed));
    return cases;
  }
  std::vector<std::string> problems;
  for (const auto& v : sw.values) {
    auto o = sw.fixed;
    o.push_back({sw.key, v});
    try {
      cases.push_back(walters::cli::load_case(file, o));
    } catch (const CaseError& e) {
      for (const auto& p : e.problems())
        if (std::find(problems.begin(), problems.end(), p) == problems.end()) problems.push_back(p);
    }
  }
  if (!problems.empty()) throw CaseError(problems);
  return cases;
}

nlohmann::ordered_json inputs_json(const Case& c) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const auto& [key, v] : c.values()) {
    const auto* k = c.schema().find(key);
    nlohmann::ordered_json value;
    switch (v.type) {
      case walters::cli::Type::number: value = v.number; break;
      case walters::cli::Type::integer: value = v.integer; break;
      case walters::cli::Type::text: value = v.text; break;
      case walters::cli::Type::number_list: value = v.list; break;
    }
    j[key] = {{"value", value}, {"unit", k && !k->unit.empty() ? k->unit : "-"}, {"from", v.origin}};
  }
  return j;
}

std::string inputs_markdown(const Case& c, const std::string& sweep_key) {
  std::string md = "| key | value | unit | from |\n|---|---|---|---|\n";
  for (const auto& [key, v] : c.values()) {
    const auto* k = c.schema().find(key);
    md += "| `" + key + "` | " + (key == sweep_key ? "swept" : v.show()) + " | " +
          (k && !k->unit.empty() ? k->unit : "-") + " | " + v.origin + " |\n";
  }
  return md;
}

std::string gnuplot_body(const walters::cli::Figure& f, const std::vector<std::string>& labels) {
  std::string body = f.setup + "\nplot ";
  bool first = true;
  if (labels.empty()) {
    for (std::size_t yi = 0; yi < f.y.size(); ++yi) {
      const int y = f.y[yi];
      const int x = f.y_x.empty() ? f.x : f.y_x[yi];
      body += std::string(first ? "" : ", ") + "data u " + std::to_string(x + 1) + ":" + std::to_string(y + 1) +
              " w " + (x == f.x ? f.style : std::string("p pt 7 ps 1.5")) + " lw 2 t columnhead(" + std::to_string(y + 1) + ")";
      first = false;
    }
    return body;
  }
  // Overlay: column 1 is the run number; dash type per column, colour per run.
  for (std::size_t run = 0; run < labels.size(); ++run)
    for (std::size_t yi = 0; yi < f.y.size(); ++yi) {
      const int y = f.y[yi] + 2;
      const int x = (f.y_x.empty() ? f.x : f.y_x[yi]) + 2;
      body += std::string(first ? "" : ", ") + "data u " + std::to_string(x) + ":(($1==" +
              std::to_string(run + 1) + ")?$" + std::to_string(y) + ":NaN) w " + (x == f.x + 2 ? f.style : std::string("p pt 7 ps 1.5")) + " lw 2 lc " +
              std::to_string(run + 1) + " dt " + std::to_string(yi + 1) + " t '" + f.columns[static_cast<std::size_t>(f.y[yi])] +
              ", " + labels[run] + "' noenhanced";
      first = false;
    }
  return body;
}

void write_text(const fs::path& p, const std::string& text) {
  std::ofstream out(p);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + p.string());
}

// Writes into a temporary sibling folder, then renames it to `out`.
void write_outputs(const fs::path& out, const fs::path& case_file, const std::vector<Case>& cases,
                   const std::vector<Outcome>& outcomes, const Sweep& sw) {
  const fs::path target = fs::absolute(out).lexically_normal();
  const fs::path parent = target.has_filename() ? target.parent_path() : target.parent_path().parent_path();
  const fs::path name = target.has_filename() ? target.filename() : target.parent_path().filename();
  const fs::path final_dir = parent / name;
  if (fs::exists(final_dir) && !fs::is_directory(final_dir))
    throw UsageError("--out " + out.string() + " exists and is not a folder");
  if (fs::is_directory(final_dir) && !fs::is_empty(final_dir) && !fs::exists(final_dir / "result.json"))
    throw UsageError("--out " + out.string() + " is a non-empty folder that does not hold a walters result; not overwriting it");
  fs::create_directories(parent);
  const fs::path tmp = parent / ("." + name.string() + ".tmp-" + std::to_string(::getpid()));
  fs::remove_all(tmp);
  try {
    fs::create_directories(tmp / "figures");
    const auto& schema = cases.front().schema();
    std::vector<std::string> labels;
    if (!sw.key.empty())
      for (const auto& c : cases) labels.push_back(sw.key + " = " + c.value(sw.key).show());

    // result.json
    nlohmann::ordered_json result;
    result["study"] = schema.study;
    result["case_file"] = case_file.string();
    if (sw.key.empty()) {
      result["inputs"] = inputs_json(cases[0]);
      for (const auto& [k, v] : outcomes[0].result.items()) result[k] = v;
    } else {
      result["sweep"] = {{"key", sw.key}, {"values", nlohmann::ordered_json::array()}};
      result["runs"] = nlohmann::ordered_json::array();
      for (std::size_t i = 0; i < cases.size(); ++i) {
        nlohmann::ordered_json run;
        run["inputs"] = inputs_json(cases[i]);
        result["sweep"]["values"].push_back(run["inputs"][sw.key]["value"]);
        for (const auto& [k, v] : outcomes[i].result.items()) run[k] = v;
        result["runs"].push_back(run);
      }
    }
    write_text(tmp / "result.json", result.dump(1) + "\n");

    // report.md
    std::string md = "# walters run: " + schema.title + "\n\nStudy `" + schema.study + "` (thesis: " + schema.reference +
                     "), case file `" + case_file.string() + "`.\n\n## Inputs\n\n" + inputs_markdown(cases[0], sw.key);
    if (!sw.key.empty()) {
      md += "\nSwept: `" + sw.key + "` =";
      for (std::size_t i = 0; i < cases.size(); ++i) md += std::string(i ? "," : "") + " " + cases[i].value(sw.key).show();
      md += "\n";
    }
    for (std::size_t i = 0; i < outcomes.size(); ++i) {
      md += "\n## Results" + (sw.key.empty() ? std::string() : ", " + labels[i]) + "\n\n";
      std::string r = outcomes[i].report;
      if (!sw.key.empty()) { // demote headings one level under the run's heading
        std::string demoted;
        std::istringstream in(r);
        for (std::string line; std::getline(in, line);) demoted += (line.rfind("###", 0) == 0 ? "#" + line : line) + "\n";
        r = demoted;
      }
      md += r;
    }
    md += "\nEvery number above is in `result.json` at full precision; figure data in `figures/`.\n";
    write_text(tmp / "report.md", md);

    // figures
    for (std::size_t f = 0; f < outcomes[0].figures.size(); ++f) {
      const auto& fig = outcomes[0].figures[f];
      if (sw.key.empty()) {
        walters::audit::write_figure(tmp / "figures", fig.name, fig.title, fig.columns, fig.rows, gnuplot_body(fig, {}));
        continue;
      }
      std::vector<std::string> cols{"run"};
      cols.insert(cols.end(), fig.columns.begin(), fig.columns.end());
      std::vector<std::vector<double>> rows;
      for (std::size_t i = 0; i < outcomes.size(); ++i)
        for (const auto& row : outcomes[i].figures[f].rows) {
          std::vector<double> r{static_cast<double>(i + 1)};
          r.insert(r.end(), row.begin(), row.end());
          rows.push_back(r);
        }
      walters::audit::write_figure(tmp / "figures", fig.name, fig.title + " (" + sw.key + " swept)", cols, rows,
                                   gnuplot_body(fig, labels));
    }

    // Replace a previous result, then move the new one in place.
    if (fs::exists(final_dir)) {
      const fs::path old = parent / ("." + name.string() + ".old-" + std::to_string(::getpid()));
      fs::rename(final_dir, old);
      fs::rename(tmp, final_dir);
      fs::remove_all(old);
    } else {
      fs::rename(tmp, final_dir);
    }
  } catch (...) {
    fs::remove_all(tmp);
    throw;
  }
}

int report_case_error(const CaseError& e) {
  for (const auto& p : e.problems()) std::cerr << "walters: " << p << '\n';
  std::cerr << "walters: nothing written\n";
  return exit_input;
}

int run(const fs::path& case_file, const std::vector<std::string>& sets, const fs::path& out, bool write) {
  try {
    const Sweep sw = parse_sets(sets);
    const std::vector<Case> cases = load_all(case_file, sw);
    if (!write) {
      std::cout << "walters: " << case_file.string() << ": valid case of study \"" << cases[0].schema().study << "\""
                << (cases.size() > 1 ? " (" + std::to_string(cases.size()) + " sweep values)" : std::string()) << '\n';
      return 0;
    }
    const bool tty = ::isatty(STDERR_FILENO) != 0;
    std::vector<Outcome> outcomes;
    for (std::size_t i = 0; i < cases.size(); ++i) {
      if (tty && cases.size() > 1)
        std::cerr << "\rwalters: run " << (i + 1) << "/" << cases.size() << ", " << sw.key << " = "
                  << cases[i].value(sw.key).show() << "        " << std::flush;
      try {
        outcomes.push_back(walters::cli::run_study(cases[i]));
      } catch (const walters::domain_error& e) {
        throw CaseError({case_file.string() + (sw.key.empty() ? "" : " (" + sw.key + " = " + cases[i].value(sw.key).show() + ")") +
                         ": the inputs are outside the domain of " + e.equation() + ": " + e.what()});
      } catch (const walters::control::control_error& e) {
        std::cerr << (tty ? "\n" : "") << "walters: " << case_file.string()
                  << (sw.key.empty() ? "" : " (" + sw.key + " = " + cases[i].value(sw.key).show() + ")")
                  << ": numerical failure: " << e.what()
                  << "\nwalters: nothing written\n";
        return exit_numerical;
      }
    }
    if (tty && cases.size() > 1) std::cerr << "\n";
    write_outputs(out, case_file, cases, outcomes, sw);
    std::cout << "walters: wrote " << (out / "report.md").string() << ", result.json, figures/\n";
    return 0;
  } catch (const CaseError& e) {
    return report_case_error(e);
  } catch (const UsageError& e) {
    std::cerr << "walters: " << e.what() << '\n';
    return exit_usage;
  } catch (const std::exception& e) {
    std::cerr << "walters: " << case_file.string() << ": numerical failure: " << e.what() << "\nwalters: nothing written\n";
    return exit_numerical;
  }
}

int help(const std::string& study, bool markdown) {
  if (study.empty()) {
    if (markdown) {
      std::cout << walters::cli::key_reference_markdown();
      return 0;
    }
    std::cout << "walters run CASE [--set KEY=V[,V2,...]]... [--out DIR]   run a study\n"
                 "walters check CASE [--set KEY=V]...                      validate a case file\n"
                 "walters help [STUDY] [--markdown]                       keys of a study\n\nstudies:\n";
    for (const auto& s : walters::cli::schemas())
      std::cout << "  " << s.study << std::string(12 - std::min<std::size_t>(11, s.study.size()), ' ') << s.title
                << " (" << s.reference << ")\n";
    std::cout << "\nExit status: 0 done, 1 bad input (nothing written), 2 usage error, 3 numerical failure.\n";
    return 0;
  }
  const auto* s = walters::cli::find_schema(study);
  if (!s) {
    std::vector<std::string> names;
    for (const auto& x : walters::cli::schemas()) names.push_back(x.study);
    std::cerr << "walters help: no study \"" << study << "\" (did you mean \"" << walters::cli::nearest(study, names)
              << "\"?)\n";
    return exit_usage;
  }
  if (markdown) {
    std::cout << walters::cli::key_reference_markdown(s);
    return 0;
  }
  std::cout << "study \"" << s->study << "\": " << s->title << " (" << s->reference << ")\n\nkeys:\n";
  for (const auto& k : s->keys)
    std::cout << "  " << k.name << "  [" << k.rule() << (k.unit.empty() || k.unit == "-" ? "" : "; " + k.unit) << "; "
              << (k.fallback ? "default " + k.fallback->show() : std::string("required")) << "]\n      " << k.doc << '\n';
  std::cout << "\nresult.json fields:\n";
  for (const auto& f : s->results) std::cout << "  " << f.name << " (" << f.unit << "): " << f.doc << '\n';
  return 0;
}

} // namespace

int main(int argc, char** argv) {
  CLI::App app{"walters: run the studies of Walters (1993) from TOML case files"};
  app.require_subcommand(1);
  std::string case_file, out, study;
  std::vector<std::string> sets;
  bool markdown = false;
  auto* run_cmd = app.add_subcommand("run", "run a study: writes DIR/report.md, DIR/result.json, DIR/figures/");
  run_cmd->add_option("case", case_file, "case file (TOML)")->required();
  run_cmd->add_option("--set", sets, "override KEY=VALUE; KEY=V1,V2,... sweeps (one key)")->take_all();
  run_cmd->add_option("--out", out, "output folder (created; a previous result there is replaced)")->required();
  auto* check_cmd = app.add_subcommand("check", "validate a case file without running it");
  check_cmd->add_option("case", case_file, "case file (TOML)")->required();
  check_cmd->add_option("--set", sets, "override KEY=VALUE")->take_all();
  auto* help_cmd = app.add_subcommand("help", "list the studies, or the keys of one");
  help_cmd->add_option("study", study, "study name");
  help_cmd->add_flag("--markdown", markdown, "Markdown (the docs page)");
  std::string page;
  help_cmd->add_option("--markdown-page", page, "write the docs page of every study to this file");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return exit_usage;
  }
  if (*run_cmd) return run(case_file, sets, out, true);
  if (*check_cmd) return run(case_file, sets, {}, false);
  if (!page.empty()) {
    std::ofstream out(page);
    out << "# Case files and the walters command {#case_files}\n\n"
           "Generated by `walters help --markdown-page` from the schemas the parser enforces.\n\n"
           "```sh\nwalters run CASE [--set KEY=V[,V2,...]]... --out DIR\nwalters check CASE\nwalters help [STUDY]\n```\n\n"
           "A run writes `DIR/report.md`, `DIR/result.json` and `DIR/figures/*.csv|svg` into a temporary folder "
           "renamed to DIR at the end. A sweep (`--set KEY=v1,v2,...`) stores the runs under `runs` in "
           "result.json, each with its `inputs`, and overlays them in the figures (CSV column `run`). "
           "Exit status: 0 done, 1 bad input (nothing written), 2 usage error, 3 numerical failure.\n\n"
           "Every result.json starts with `study`, `case_file` and `inputs` (each key: `value`, `unit`, "
           "`from` = file, default or --set). Infinite margins are written as null.\n\n"
           "The shipped cases (`validation/cases/*.toml`) hold the thesis's inputs and are read by the "
           "validation programs too; the ctest tests `cli.case.*.matches_audit` check that a run reproduces "
           "the audit's computed values bit for bit. \n\n"
        << walters::cli::key_reference_markdown();
    return out ? 0 : exit_usage;
  }
  return help(study, markdown);
}
