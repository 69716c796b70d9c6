// `fsilab compare CASE [--strategies a,b] [--levels 0,1] [--dt k1,k2] [--set k=v] [-o DIR] [-j N]`
// (or `--sweep FILE.yaml`): one case over a grid of strategies x mesh levels x time steps.
//
// Every point of the grid is resolved and validated first, so that a typo fails at once and not
// after an hour of runs. Each run then goes to DIR/runs/<hash of its resolved settings>: a run
// whose directory already holds a finished summary with the same settings is reused, so a
// rerun, or a larger sweep over the same DIR, pays only for what is new. The runs are child
// `fsilab run` processes, N at a time, each with its output in its own run.log; one that fails
// is recorded in the table, not fatal. Last come the table (compare_table.cpp) and the charts
// (benchmarks/charts/compare_charts.py).
// The sweep file is read in compare_sweep_file.cpp, the children started by child_process.cpp.
#include <fmt/format.h>
#include <mpi.h>
#include <sys/wait.h>

#include <cerrno>
#include <chrono>
#include <fstream>
#include <iostream>
#include <set>
#include <thread>

#include "app/child_process.hpp"
#include "app/commands.hpp"
#include "app/compare.hpp"
#include "core/case_file.hpp"
#include "core/value_text.hpp"

namespace fsilab::app {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

using CompareOptions = compare::Options;

CompareOptions& options() {
  static CompareOptions o;
  return o;
}

using compare::UsageError;

// --- the grid ---------------------------------------------------------------------------------

struct Run {
  std::vector<Override> overrides;  // the user's --set first, then this point's axes
  std::vector<std::string> sets;    // the keys set (the user's, the axes'): the table's variant
  json settings;
  std::string hash, label;
  fs::path dir;
};

// Strategy x level x time step. An axis left out stays at the case's own value (no override),
// so `compare CASE` alone is one run of the case as it stands.
std::vector<Run> expand_grid(const CompareOptions& o, const fs::path& case_file) {
  std::vector<Override> user;
  std::vector<std::string> set_keys;
  for (const std::string& s : o.sets) {
    Override override = parse_override(s);
    if (override.path.rfind("output.directory", 0) == 0)
      throw UsageError(override.origin + ": compare chooses each run's directory (use -o DIR)");
    set_keys.push_back(override.path);
    user.push_back(std::move(override));
  }
  // The time step only means something for a case that has a time window.
  const CaseFile base = load_case(case_file, user);
  if (!o.dts.empty() && !base.settings.contains("time"))
    throw UsageError(
        fmt::format("--dt {}: case '{}' has no time section (a steady problem), so there is no time step to "
                    "vary; leave --dt out",
                    value_text::join(o.dts, ","), o.case_name));

  const auto axis = [](const std::vector<std::string>& values) {
    return values.empty() ? std::vector<std::string>{""} : values;
  };
  std::vector<Run> grid;
  std::set<std::string> hashes;
  for (const std::string& strategy : axis(o.strategies))
    for (const std::string& level : axis(o.levels))
      for (const std::string& dt : axis(o.dts)) {
        Run run;
        run.overrides = user;
        run.sets = set_keys;
        const auto add = [&](const char* key, const std::string& value, const char* option,
                             const std::vector<std::string>& all) {
          if (value.empty()) return;
          run.overrides.push_back(
              {key, value, fmt::format("{} {} (value {})", option, value_text::join(all, ","), value)});
          run.sets.push_back(key);
        };
        add("strategy", strategy, "--strategies", o.strategies);
        add("geometry.level", level, "--levels", o.levels);
        add("time.dt", dt, "--dt", o.dts);
        run.settings = load_case(case_file, run.overrides).settings;
        run.hash = compare::settings_hash(run.settings);
        if (!hashes.insert(run.hash).second) continue;  // the same run named twice
        run.label = run.settings.value("strategy", "?");
        if (run.settings.contains("geometry"))  // the added-mass model has no mesh
          run.label += fmt::format(" level {}", run.settings["geometry"].value("level", 0));
        if (run.settings.contains("time"))
          run.label += run.settings["time"].value("steady", false)
                           ? std::string(" steady")
                           : fmt::format(" dt {}", run.settings["time"]["dt"].dump());
        grid.push_back(std::move(run));
      }
  return grid;
}

// --- running ------------------------------------------------------------------------------

// The run's directory holds the result of exactly these settings, finished: completed, or
// diverged (a diverged run is a result of the testbed, not a reason to run it again).
bool finished_here(const Run& run) {
  std::ifstream in(run.dir / "summary.json");
  if (!in) return false;
  try {
    const json summary = json::parse(in);
    const std::string status = summary.value("status", "");
    return (status == "completed" || status == "diverged") &&
           compare::settings_hash(summary.value("settings", json())) == run.hash;
  } catch (const json::exception&) {
    return false;
  }
}

void write_request(const Run& run, const std::string& case_name, const fs::path& case_file) {
  const json request = {{"case", case_name},
                        {"case_file", case_file.string()},
                        {"settings", run.settings},
                        {"sets", run.sets},
                        {"hash", run.hash}};
  std::ofstream(run.dir / compare::request_file) << request.dump(2) << "\n";
}

// "completed", "diverged: <reason>", ... from the summary the run left.
std::string outcome(const Run& run, int exit_code) {
  std::ifstream in(run.dir / "summary.json");
  try {
    const json summary = json::parse(in);
    const std::string status = summary.value("status", "failed");
    const double wall = summary.contains("cost") ? summary["cost"].value("wall_seconds", 0.0) : 0.0;
    std::string text = fmt::format("{} in {:.3g} s", status, wall);
    if (status != "completed") text += ": " + summary.value("reason", "");
    return text;
  } catch (const json::exception&) {
    return fmt::format("failed: no summary.json (exit code {}, see run.log)", exit_code);
  }
}

// Runs the given points of the grid, `jobs` at a time, and reports each as it ends.
void run_all(const std::vector<const Run*>& todo, int jobs, const CompareOptions& o, const fs::path& case_file,
             const fs::path& self) {
  struct Running {
    const Run* run;
    pid_t pid;
  };
  std::vector<Running> running;
  std::size_t next = 0, done = 0;
  const auto report = [&](const Run& run, const std::string& what) {
    std::cout << fmt::format("fsilab compare: [{}/{}] {}: {} ({})\n", ++done, todo.size(), run.label, what,
                             run.dir.filename().string())
              << std::flush;
  };
  while (next < todo.size() || !running.empty()) {
    while (running.size() < static_cast<std::size_t>(jobs) && next < todo.size()) {
      const Run& run = *todo[next++];
      std::vector<std::string> argv = {self.string(), "run", case_file.string()};
      for (const Override& override : run.overrides) {
        argv.push_back("--set");
        argv.push_back(override.path + "=" + override.value);
      }
      argv.push_back("-o");
      argv.push_back(run.dir.string());
      const fs::path log = run.dir / "run.log";
      std::string command;
      for (const std::string& a : argv) command += (command.empty() ? "" : " ") + shell_word(a);
      std::ofstream(log) << "# " << command << "\n";  // how to repeat this run by hand
      write_request(run, o.case_name, case_file);
      std::string error;
      const pid_t pid = spawn(argv, log, error);
      if (pid < 0) {
        report(run, "failed: " + error);
      } else {
        // A run may take minutes and prints nothing here until it ends: say where it reports.
        std::cout << fmt::format("fsilab compare: started {} (progress in {})\n", run.label, display_path(log))
                  << std::flush;
        running.push_back({&run, pid});
      }
    }
    // Poll rather than block on one run, so that a short run frees its slot at once.
    bool reaped = false;
    for (auto it = running.begin(); it != running.end();) {
      int status = 0;
      const pid_t r = waitpid(it->pid, &status, WNOHANG);
      if (r == 0 || (r < 0 && errno == EINTR)) {
        ++it;
        continue;
      }
      const int code = r < 0 ? -1 : WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      report(*it->run, outcome(*it->run, code));
      it = running.erase(it);
      reaped = true;
    }
    if (!reaped && !running.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

// CLI11's own range check would print the largest double; this says what -j wants.
std::string jobs_check(const std::string& n) {
  const bool digits = !n.empty() && n.size() < 6 && n.find_first_not_of("0123456789") == std::string::npos;
  if (digits && std::stoi(n) >= 1) return "";
  return "expected a whole number of runs at a time, at least 1, found '" + n + "'";
}

// The chart scripts live beside the case files in the source tree (benchmarks/charts/).
fs::path charts_script() {
  if (const char* dir = std::getenv("FSILAB_CHARTS_DIR"); dir != nullptr && *dir != '\0')
    return fs::path(dir) / "compare_charts.py";
  return fs::path(FSILAB_CASES_DIR).parent_path() / "charts" / "compare_charts.py";
}

// The chart scripts on DIR's table; false (reported) when they could not be drawn.
bool draw_charts(const fs::path& dir, const compare::Options& o) {
  std::string error;
  const fs::path log = o.charts_log ? dir / "charts.log" : fs::path();
  if (!log.empty()) fs::remove(log);
  const pid_t pid = spawn({"/usr/bin/python3", charts_script().string(), dir.string()}, log, error);
  const int rc = pid < 0 ? -1 : wait_for(pid);
  if (rc == 0) return true;
  const std::string see = log.empty() ? "" : ", see " + display_path(log);
  report_error(error.empty() ? fmt::format("the charts were not drawn ({} exited with {}{}); the "
                                           "tables are written (--no-charts skips the charts)",
                                           charts_script().string(), rc, see)
                             : error);
  return false;
}

}  // namespace

compare::Sweep compare::run_sweep(Options o) {
  if (!o.sweep_file.empty()) compare::read_sweep_file(o);
  if (o.case_name.empty()) throw UsageError("expected a case (argument or the sweep file's 'case')");
  if (o.jobs == 0) o.jobs = 1;
  const fs::path case_file = fs::absolute(find_case(o.case_name, cases_directory()));
  std::vector<Run> grid = expand_grid(o, case_file);

  const fs::path dir =
      fs::absolute(o.output.empty() ? fs::path("out") / "compare" / fs::path(o.case_name).stem() : fs::path(o.output));
  Sweep sweep{exit_completed, dir, {}};
  std::vector<const Run*> todo;
  for (Run& run : grid) {
    run.dir = dir / "runs" / run.hash;
    std::error_code ec;
    fs::create_directories(run.dir, ec);
    if (ec) throw UsageError(fmt::format("cannot create {}: {}", run.dir.string(), ec.message()));
    if (!finished_here(run)) todo.push_back(&run);
    sweep.runs.push_back(run.dir);
  }
  const std::size_t reused = grid.size() - todo.size();
  const std::string file = case_file.string() == o.case_name ? "" : " (" + display_path(case_file) + ")";
  std::cout << fmt::format("fsilab compare: {}{}, {} run{} in {}: {} to run, {} already done\n", o.case_name, file,
                           grid.size(), grid.size() == 1 ? "" : "s", display_path(dir), todo.size(), reused)
            << std::flush;
  run_all(todo, o.jobs, o, case_file, fs::read_symlink("/proc/self/exe"));

  const std::string table = compare::write_tables(dir);
  if (!o.no_charts && !draw_charts(dir, o)) sweep.code = exit_failed;
  std::cout << fmt::format("fsilab compare: reused {} of {} runs, ran {}; table in {}\n", reused, grid.size(),
                           todo.size(), display_path(dir / "table.md"));
  if (o.print_table) std::cout << "\n" << table;
  std::cout << std::flush;
  return sweep;
}

int compare::tabulate(const fs::path& dir, const Options& o) {
  if (!fs::is_directory(dir / "runs"))
    throw UsageError(
        fmt::format("--tabulate {}: no runs/ directory there (expected the output "
                    "directory of fsilab compare)",
                    display_path(dir)));
  const std::string table = compare::write_tables(dir);
  const bool drawn = o.no_charts || draw_charts(dir, o);
  std::cout << fmt::format("fsilab compare: tabulated {}; table in {}\n", display_path(dir),
                           display_path(dir / "table.md"));
  if (o.print_table) std::cout << "\n" << table;
  std::cout << std::flush;
  return drawn ? exit_completed : exit_failed;
}

CLI::App* add_compare_command(CLI::App& app) {
  CompareOptions& o = options();
  CLI::App* cmd =
      app.add_subcommand("compare", "run a case over strategies x mesh levels x time steps; table and charts");
  cmd->add_option("case", o.case_name, "case file, or built-in case name (see 'fsilab cases')");
  cmd->add_option("--strategies", o.strategies, "strategies, comma-separated (default: the case's)")
      ->delimiter(',')
      ->type_name("NAMES");
  cmd->add_option("--levels", o.levels, "mesh levels (default: the case's)")->delimiter(',')->type_name("LEVELS");
  cmd->add_option("--dt", o.dts, "time steps, for cases with a time window (default: the case's)")
      ->delimiter(',')
      ->type_name("STEPS");
  cmd->add_option("--set", o.sets, "set any key of the case in every run (repeatable)")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);
  cmd->add_option("--sweep", o.sweep_file,
                  "sweep file: YAML with the fields above (case, strategies, levels, "
                  "dt, set, output, jobs)")
      ->type_name("FILE");
  cmd->add_option("-o,--output", o.output, "output directory (default: out/compare/<case>)")->type_name("DIR");
  cmd->add_option("-j,--jobs", o.jobs, "runs at a time (default 1)")->type_name("N")->check(jobs_check);
  cmd->add_flag("--no-charts", o.no_charts, "write the tables only (no Python needed)");
  cmd->add_option("--tabulate", o.tabulate, "run nothing: tabulate and chart the runs already in DIR (recorded runs)")
      ->type_name("DIR");
  return cmd;
}

int run_compare() {
  int size = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  if (size > 1) {
    report_error("run 'fsilab compare' as one process: it starts its runs itself (-j N at a time)");
    return exit_failed;
  }
  try {
    if (!options().tabulate.empty()) {
      if (!options().case_name.empty() || !options().sweep_file.empty())
        throw UsageError("--tabulate takes no case or sweep file: it runs nothing");
      return compare::tabulate(fs::absolute(options().tabulate), options());
    }
    return compare::run_sweep(options()).code;
  } catch (const std::exception& e) {  // bad arguments (UsageError, CaseError), or DIR unwritable
    report_error(e.what());
    return exit_failed;
  }
}

}  // namespace fsilab::app
