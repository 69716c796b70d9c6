#pragma once
/// The subcommands of the fsilab command line, each in its own file: it declares its options
/// on the CLI11 app, and runs when chosen, returning the process exit code.

#include <CLI/CLI.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace fsilab::app {

/// Exit codes: a diverged run is a result, told apart from bad input or a failure.
enum ExitCode : int { exit_completed = 0, exit_failed = 1, exit_diverged = 2 };

/// The built-in cases: $FSILAB_CASES_DIR if set, else the source tree's benchmarks/cases.
std::filesystem::path cases_directory();

/// "fsilab: error: <message>" on stderr, from rank 0 only (every rank hits the same bad input).
void report_error(const std::string& message);

/// A path as the user would type it: relative to the working directory when inside it.
std::string display_path(const std::filesystem::path& path);

struct RunOptions {
  std::string case_name;                         // empty: the quick comparison
  std::string strategy, level, dt, end, output;  // kept as text: the schema checks them
  std::vector<std::string> sets;
  std::string program = "fsilab";  // argv[0], to print commands the user can paste
};
CLI::App* add_run_command(CLI::App& app, RunOptions& options);
int run_case(const RunOptions& options);

/// `fsilab run` without a case: FSI1 on the coarse mesh under the unified solver and Aitken
/// coupling, through `fsilab compare`, with a short table and the accuracy-cost chart. The run
/// options, where given, replace its strategies (a comma list), level, time step, end time and
/// output directory, and --set adds to its settings.
int run_quick_comparison(const RunOptions& options);

CLI::App* add_cases_command(CLI::App& app);
int list_builtin_cases();

CLI::App* add_keys_command(CLI::App& app);
int list_case_keys();

/// `fsilab compare`: a case over a grid of runs, then a table and charts (app/compare.hpp).
CLI::App* add_compare_command(CLI::App& app);
int run_compare();

/// `fsilab restat RUN_DIR`: a run's quantities recomputed from its history.csv.
CLI::App* add_restat_command(CLI::App& app);
int restat_run();

}  // namespace fsilab::app
