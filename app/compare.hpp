#pragma once
/// `fsilab compare`: one case over a grid of strategies x mesh levels x time steps (DESIGN §5).
/// compare_command.cpp expands the grid and runs it, one `fsilab run` child per point, each in
/// DIR/runs/<hash of its resolved settings>; compare_table.cpp gathers what the runs left into
/// DIR/table.csv and DIR/table.md, which the chart scripts in benchmarks/charts/ read.
/// `fsilab run` without a case is a sweep too (quick_command.cpp), so the sweep is public here.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace fsilab::app::compare {

/// What a sweep runs: the fields of the command line (or of a sweep file).
struct Options {
  std::string case_name, sweep_file, output;
  std::string tabulate;  ///< a directory of recorded runs to tabulate and chart, running nothing
  std::vector<std::string> strategies, levels, dts, sets;  // as text: the schema checks them
  int jobs = 0;                                            // 0: not given
  bool no_charts = false;
  bool print_table = true;  ///< table.md on stdout at the end (a caller may print its own)
  bool charts_log = false;  ///< the chart scripts' output to DIR/charts.log, not stdout
};

/// Bad arguments: reported, and the command exits 1 before any run starts.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Fills the fields of `options` that the command line left empty from its sweep file
/// (compare_sweep_file.cpp); --set adds to the file's. Throws UsageError naming file and line.
void read_sweep_file(Options& options);

struct Sweep {
  int code = 0;                             ///< the command's exit code: 1 when the charts were not drawn
  std::filesystem::path dir;                ///< the output directory, absolute
  std::vector<std::filesystem::path> runs;  ///< this grid's run directories (DIR may hold more)
};

/// Expands, runs (reusing finished runs), tabulates and charts a sweep. Throws std::exception
/// for bad arguments or an unwritable directory, before any run starts.
Sweep run_sweep(Options options);

/// Tabulates and charts the runs already in `dir` (a sweep's output directory, or runs kept in
/// the repository), running nothing: what regenerates RESULTS.md's tables from recorded runs.
/// Returns the exit code.
int tabulate(const std::filesystem::path& dir, const Options& options);

/// Written by compare beside each run it launches, so that the table can say what was asked
/// for even when the run failed before recording its settings:
///   {"case", "case_file", "settings" (resolved), "sets" (the --set keys), "hash"}.
inline constexpr const char* request_file = "request.json";

/// FNV-1a (64 bit, hex) of the settings as they decide the result: the canonical dump
/// (nlohmann::json keeps object keys sorted) without output.directory and description.
std::string settings_hash(nlohmann::json settings);

/// Writes DIR/table.csv and DIR/table.md, one row for every run under DIR/runs/ (those of
/// earlier sweeps into DIR included), and returns the Markdown. Throws std::runtime_error when
/// a table cannot be written.
std::string write_tables(const std::filesystem::path& dir);

/// A Markdown table narrow enough for a terminal, of the same rows as write_tables: strategy,
/// level, time step, status, steps, iterations per step and wall seconds, then each of
/// `quantities` as "value (relative error)". Reasons of runs that did not complete follow it.
std::string brief_table(const std::filesystem::path& dir, const std::vector<std::string>& quantities);

}  // namespace fsilab::app::compare
