// The `walters` command: run a study from a case file, check a case file, list the keys.
//
//   walters run CASE --out DIR [--set KEY=V[,V2,...]]... [--no-figures] [--jobs N]
//   walters check CASE [--set KEY=V[,V2,...]]... [--jobs N]
//   walters help [STUDY] [--markdown] [--markdown-page FILE]
//
// Exit status: 0 done; 1 invalid case; 2 usage error; 3 numerical failure; 4 output or I/O
// problem. Nothing is written to --out unless the whole run succeeds.

#include "case.hpp"
#include "output_folder.hpp"
#include "run_writer.hpp"
#include "study.hpp"
#include "sweep.hpp"

#include <CLI/CLI.hpp>

#include <unistd.h>

#include <chrono>
#include <memory>
#include <fstream>
#include <iostream>

namespace fs = std::filesystem;
using namespace walters::cli;

// OpenBLAS's own threads would compete with the runs' threads; set to one when linked.
extern "C" void openblas_set_num_threads(int) __attribute__((weak));

namespace {

constexpr int exit_input = 1, exit_usage = 2, exit_numerical = 3, exit_output = 4;

const char* const exit_text =
    "Exit status: 0 done, 1 invalid case (nothing written), 2 usage error, 3 numerical failure, "
    "4 output or I/O problem (nothing written).";

const char* const sweep_text =
    "A sweep (`--set KEY=V1,V2,...`; two such keys run their Cartesian product, the first key outer) "
    "writes result.json as `{\"study\", \"case_file\", \"runs\": [one object per run: \"inputs\" and the "
    "study's fields], \"sweep\": {\"key\": the first swept key, \"values\": its value in each run; for "
    "two keys also \"keys\": [both], \"run_values\": [[value of each key] per run]}}`. report.md then holds a "
    "summary across runs and the results of at most 8 representative runs; figures/ holds the summary "
    "quantities against the swept key (`sweep_UNIT.svg`, at most 8 curves each, more in `sweep_UNIT_2.svg`, ...; "
    "two keys: a heat map per quantity, `sweep_map_NAME.svg`), every run's summary quantities (`sweep_summary.csv`) "
    "and the curves of the representative runs; each SVG has a PNG beside it. The runs go in parallel on every core "
    "(`--jobs N`: N threads); the throughput measured on the build machine is on the docs page benchmark_sweep "
    "(written by scripts/benchmark-sweep).";

const char* const out_text =
    "`--out` must be a new or empty folder, or one a previous `walters run` wrote (it holds `walters-manifest.txt`, "
    "the list of the files that run wrote). Only those files are replaced or removed; any other file in the "
    "folder is left alone, and a run that would overwrite one is refused (exit 4). The case file may not lie "
    "inside --out.";

int run(const fs::path& case_file, const std::vector<std::string>& sets, const fs::path& out, bool write, bool figures,
        unsigned jobs) {
  try {
    const Plan plan = parse_plan(sets);
    if (!fs::exists(case_file)) throw UsageError("no case file " + case_file.string());
    if (!fs::is_regular_file(case_file)) throw UsageError("case file " + case_file.string() + " is not a file");
    check_plan_values(case_file, plan);
    std::unique_ptr<OutputFolder> folder;
    std::unique_ptr<RunWriter> writer;
    if (write) {
      folder = std::make_unique<OutputFolder>(out, case_file);
      writer = std::make_unique<RunWriter>(*folder, case_file, plan, figures);
    }
    const std::size_t n = plan.runs();
    const bool tty = ::isatty(STDERR_FILENO) != 0;
    const auto start = std::chrono::steady_clock::now();
    std::string study;
    run_plan(case_file, plan, jobs, [&](std::size_t i, const Case& c, Outcome& o) {
      study = c.schema().study;
      if (writer) writer->add(i, c, o);
      if (tty && n > 1 && (i % 64 == 0 || i + 1 == n))
        std::cerr << "\rwalters: run " << (i + 1) << "/" << n << std::flush;
    });
    if (tty && n > 1) std::cerr << "\n";
    if (!write) {
      std::cout << "walters: " << case_file.string() << ": valid case of study \"" << study << "\""
                << (n > 1 ? " (" + std::to_string(n) + " runs)" : std::string()) << '\n';
      return 0;
    }
    for (const auto& w : writer->finish()) std::cerr << "walters: warning: " << w << '\n';
    folder->commit();
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cout << "walters: wrote " << (out / "report.md").string() << ", result.json, figures/ (" << n
              << (n == 1 ? " run, " : " runs, ") << walters::cli::num(s, 3) << " s)\n";
    return 0;
  } catch (const CaseError& e) {
    for (const auto& p : e.problems()) std::cerr << "walters: " << p << '\n';
    std::cerr << "walters: nothing written\n";
    return exit_input;
  } catch (const UsageError& e) {
    std::cerr << "walters: " << e.what() << '\n';
    return exit_usage;
  } catch (const NumericalError& e) {
    std::cerr << "walters: " << e.what() << "\nwalters: nothing written\n";
    return exit_numerical;
  } catch (const OutputError& e) {
    std::cerr << "walters: " << e.what() << '\n';
    return exit_output;
  } catch (const fs::filesystem_error& e) {
    std::cerr << "walters: " << e.code().message() << " (" << e.path1().filename().string() << "); nothing written\n";
    return exit_output;
  } catch (const std::bad_alloc&) {
    std::cerr << "walters: out of memory; nothing written\n";
    return exit_numerical;
  } catch (const std::exception& e) {
    std::cerr << "walters: " << case_file.string() << ": numerical failure: " << e.what() << "\nwalters: nothing written\n";
    return exit_numerical;
  }
}

void usage_lines(std::ostream& o) {
  o << "walters run CASE --out DIR [--set KEY=V[,V2,...]]... [--no-figures] [--jobs N]   run a study\n"
       "walters check CASE [--set KEY=V[,V2,...]]... [--jobs N]                           validate a case (as run does)\n"
       "walters help [STUDY] [--markdown]                                                keys of a study\n";
}

int help(const std::string& study, bool markdown) {
  if (study.empty()) {
    if (markdown) {
      std::cout << key_reference_markdown();
      return 0;
    }
    usage_lines(std::cout);
    std::cout << "\nstudies:\n";
    for (const auto& s : schemas())
      std::cout << "  " << s.study << std::string(12 - std::min<std::size_t>(11, s.study.size()), ' ') << s.title << " ("
                << s.reference << ")\n";
    std::cout << "\n" << out_text << "\n\n" << sweep_text << "\n\n" << units_text() << "\n\n" << exit_text << "\n";
    return 0;
  }
  const auto* s = find_schema(study);
  if (!s) {
    std::vector<std::string> names;
    for (const auto& x : schemas()) names.push_back(x.study);
    std::cerr << "walters help: no study \"" << study << "\" (did you mean \"" << nearest(study, names) << "\"?)\n";
    return exit_usage;
  }
  if (markdown) {
    std::cout << key_reference_markdown(s);
    return 0;
  }
  std::cout << "study \"" << s->study << "\": " << s->title << " (" << s->reference << ")\n\nkeys:\n";
  for (const auto& k : s->keys)
    std::cout << "  " << k.name << "  [" << k.rule() << (k.unit.empty() || k.unit == "-" ? "" : "; " + k.unit) << "; "
              << (k.fallback ? "default " + k.fallback->show() : std::string("required")) << "]\n      " << k.doc << '\n';
  std::cout << "\nresult.json fields:\n";
  for (const auto& f : s->results) std::cout << "  " << f.name << " (" << f.unit << "): " << f.doc << '\n';
  std::cout << "\n" << sweep_text << "\n";
  return 0;
}

} // namespace

int main(int argc, char** argv) {
  if (openblas_set_num_threads) openblas_set_num_threads(1);
  CLI::App app{"walters: run the studies of Walters (1993) from TOML case files"};
  app.require_subcommand(1);
  std::string case_file, out, study;
  std::vector<std::string> sets;
  bool markdown = false, no_figures = false;
  unsigned jobs = 0;
  auto* run_cmd = app.add_subcommand("run", "run a study: writes DIR/report.md, DIR/result.json, DIR/figures/");
  run_cmd->add_option("case", case_file, "case file (TOML)")->required();
  run_cmd->add_option("--out", out, "output folder (required): new, empty, or written by walters")->required();
  run_cmd->add_option("--set", sets, "override KEY=VALUE; KEY=V1,V2,... sweeps (at most two keys: their product)")->take_all();
  run_cmd->add_flag("--no-figures", no_figures, "write the figures' data and scripts, render no SVG/PNG");
  run_cmd->add_option("--jobs", jobs, "runs in parallel (default: every core)");
  auto* check_cmd = app.add_subcommand("check", "validate a case file as `run` does (runs the study, writes nothing)");
  check_cmd->add_option("case", case_file, "case file (TOML)")->required();
  check_cmd->add_option("--set", sets, "override KEY=VALUE; KEY=V1,V2,... sweeps")->take_all();
  check_cmd->add_option("--jobs", jobs, "runs in parallel (default: every core)");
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
  if (*run_cmd) return run(case_file, sets, out, true, !no_figures, jobs);
  if (*check_cmd) return run(case_file, sets, {}, false, false, jobs);
  if (!page.empty()) {
    std::ofstream o(page);
    o << "# Case files and the walters command {#case_files}\n\n"
         "Generated by `walters help --markdown-page` from the schemas the parser enforces.\n\n```sh\n";
    usage_lines(o);
    o << "```\n\nA run writes `DIR/report.md`, `DIR/result.json` and `DIR/figures/*.csv|gp|svg|png`, and the list of "
         "those files, `DIR/walters-manifest.txt`. "
      << out_text << " `walters check` runs the study as `walters run` does and writes nothing: a case it accepts is "
      << "refused by `run` only for a numerical failure or an output problem.\n\n"
      << sweep_text << "\n\n" << exit_text << "\n\n" << units_text() << "\n\n"
      << "Every result.json starts with `study`, `case_file` and `inputs` (each key: `value`, `unit`, "
         "`from` = file, default or --set). Infinite margins are written as null.\n\n"
         "The shipped cases (`validation/cases/*.toml`) hold the thesis's inputs and are read by the "
         "validation programs too; the ctest tests `cli.case.*.matches_audit` check that a run reproduces "
         "the audit's computed values bit for bit.\n\n"
      << key_reference_markdown();
    return o ? 0 : exit_output;
  }
  return help(study, markdown);
}
