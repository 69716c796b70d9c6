// `fsilab run` without a case: the comparison a newcomer watches first (issues 7, 21).
// Turek-Hron FSI1 solved for its steady state (time.steady), the monolithic unified solver
// against the partitioned IQN-ILS coupling, on the case's graded mesh, where both are within
// 1 % of the refined reference in every quantity, in about 17 CPU seconds. It is an `fsilab
// compare` sweep like any other, so its runs land in DIR/runs/<hash>, are reused on a rerun,
// and a finer level run into the same DIR adds to the same table and chart. --dt or --end
// march in time instead (to time.end, 12 s unless given), as the comparison did before.
#include <fmt/format.h>
#include <mpi.h>

#include <algorithm>
#include <fstream>
#include <iostream>

#include "app/commands.hpp"
#include "app/compare.hpp"

namespace fsilab::app {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const char* const quick_case = "turek-hron/fsi1";
const char* const quick_output = "out/quick-compare";

// The comparison marches in time when a step or an end is given; else it solves the steady state.
bool marching(const RunOptions& o) { return !o.dt.empty() || !o.end.empty(); }

// Both strategies with a P1 solid: the unified solver is P1 throughout, so the two then
// discretize the same equations and any difference between them is the coupling's.
compare::Options quick_options(const RunOptions& o) {
  compare::Options c;
  c.case_name = quick_case;
  c.output = o.output.empty() ? quick_output : o.output;
  c.jobs = 1;  // one run at a time, so that each run's wall seconds are its own
  c.print_table = false;
  c.charts_log = true;  // a line per chart drawn would bury the one this command is about
  if (o.strategy.empty()) {
    c.strategies = {"unified", "iqn-ils"};
  } else {
    for (std::size_t at = 0; at <= o.strategy.size();) {
      const std::size_t comma = std::min(o.strategy.find(',', at), o.strategy.size());
      c.strategies.push_back(o.strategy.substr(at, comma - at));
      at = comma + 1;
    }
  }
  c.levels = {o.level.empty() ? "0" : o.level};
  if (marching(o)) {
    c.dts = {o.dt.empty() ? "0.25" : o.dt};
    c.sets = {"fem.degree=1", "time.steady=false", "time.end=" + (o.end.empty() ? std::string("12") : o.end)};
  } else {
    c.sets = {"fem.degree=1", "time.steady=true"};
  }
  c.sets.insert(c.sets.end(), o.sets.begin(), o.sets.end());
  return c;
}

// The same comparison one mesh level up: the user's other options kept.
std::string finer_command(const RunOptions& o, int level) {
  std::string command = o.program + " run --level " + std::to_string(level + 1);
  if (!o.strategy.empty()) command += " --strategy " + o.strategy;
  if (!o.dt.empty()) command += " --dt " + o.dt;
  if (!o.end.empty()) command += " --end " + o.end;
  for (const std::string& s : o.sets) command += " --set " + s;
  if (!o.output.empty()) command += " -o " + o.output;
  return command;
}

std::string run_status(const fs::path& run_dir) {
  std::ifstream in(run_dir / "summary.json");
  try {
    return json::parse(in).value("status", "failed");
  } catch (const json::exception&) {
    return "failed";
  }
}

// A paragraph broken between words into lines of at most `width` characters, for a terminal.
std::string wrapped(const std::string& text, std::size_t width = 92) {
  std::string out, line;
  std::size_t at = 0;
  while (at < text.size()) {
    const std::size_t space = std::min(text.find(' ', at), text.size());
    const std::string word = text.substr(at, space - at);
    if (!line.empty() && line.size() + 1 + word.size() > width) {
      out += line + "\n";
      line.clear();
    }
    line += (line.empty() ? "" : " ") + word;
    at = space + 1;
  }
  return out + line + "\n";
}

// What the comparison runs, before it starts.
std::string introduction(const RunOptions& o, const compare::Options& options, int level) {
  std::string strategies;
  if (o.strategy.empty()) {
    strategies =
        "the monolithic unified solver and the partitioned Dirichlet-Neumann coupling with "
        "IQN-ILS";
  } else {
    for (const std::string& s : options.strategies) strategies += (strategies.empty() ? "the strategies " : ", ") + s;
  }
  const std::string how =
      marching(o) ? fmt::format("marched with dt {} s to t = {} s", options.dts.front(), o.end.empty() ? "12" : o.end)
                  : "solved for its steady state directly";
  return wrapped(
      fmt::format("fsilab run: no case given, so the quick comparison. Turek-Hron FSI1 (steady "
                  "flow past a cylinder with an elastic flag) on the case's graded mesh (h = 0.02 m, "
                  "1 mm on the cylinder and the flag), level {}, {}, under {}, one run at a time. "
                  "('fsilab run CASE' runs a single case; 'fsilab cases' lists them.)",
                  level, how, strategies));
}

}  // namespace

int run_quick_comparison(const RunOptions& o) {
  int size = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  if (size > 1) {
    report_error(
        "run 'fsilab run' without a case as one process: it starts its runs itself (or name a "
        "case to run it on several ranks)");
    return exit_failed;
  }
  // The level also names the finer run to suggest, so it is checked here, under its own name.
  int level = 0;
  if (!o.level.empty()) {
    if (o.level.size() > 3 || o.level.find_first_not_of("0123456789") != std::string::npos) {
      report_error("--level " + o.level + ": expected a mesh level, a whole number >= 0");
      return exit_failed;
    }
    level = std::stoi(o.level);
  }
  const compare::Options options = quick_options(o);
  std::cout << introduction(o, options, level) << "\n";

  compare::Sweep sweep;
  try {
    sweep = compare::run_sweep(options);
  } catch (const std::exception& e) {
    report_error(e.what());
    return exit_failed;
  }
  const fs::path dir = sweep.dir;
  std::string table;
  try {
    table = compare::brief_table(dir, {"ux_A", "uy_A", "drag", "lift"});
  } catch (const std::exception& e) {
    report_error(e.what());
    return exit_failed;
  }
  std::cout << "\n" << table << "\n";
  std::cout << wrapped(
      "ux_A, uy_A: the flag tip's displacement [m]; drag, lift: the force on cylinder and flag "
      "[N/m]; in brackets, the error against the refined FSI1 reference (featflow level 7+0). "
      "Iterations are means per step (the steady solve is one): Newton iterations on the whole "
      "system (unified), or the fluid's and solid's summed over the coupling iterations "
      "(partitioned). Both strategies solve the same discrete equations with a P1 solid, so they "
      "agree with each other far better than with the reference. uy_A, the flag's bend of less "
      "than a millimetre, comes from the flow's small asymmetry about the cylinder and is the "
      "hardest quantity to get: with 8 mm cells on the body (the old first run) the flag bends the "
      "wrong way (benchmarks/RESULTS.md, issue 21).");
  std::cout << fmt::format(
      "For a finer run (adds level {} to this table and chart; the runs above are reused):\n"
      "  {}\n",
      level + 1, finer_command(o, level));
  const fs::path chart = dir / "accuracy_vs_cost.png";
  if (sweep.code == exit_completed && fs::exists(chart))
    std::cout << fmt::format("Chart (error against cost): {}\n", display_path(chart));
  std::cout << fmt::format("Every column: {}\n", display_path(dir / "table.md")) << std::flush;

  if (sweep.code != exit_completed) return sweep.code;
  bool diverged = false;
  for (const fs::path& run : sweep.runs) {
    const std::string status = run_status(run);
    if (status == "failed") return exit_failed;
    diverged = diverged || status == "diverged";
  }
  return diverged ? exit_diverged : exit_completed;
}

}  // namespace fsilab::app
