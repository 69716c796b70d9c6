// `fsilab run [CASE] [options]`: load and validate the case, run its problem, record the run
// (without a case: the quick comparison of quick_command.cpp).
// Every way a run can end leaves a summary.json: completed, diverged, or failed with a reason
// (bad input included, so that a sweep over many runs sees every one of them). Where even the
// summary cannot be written (a full disk), the provisional one stays: status "failed".
#include "app/child_process.hpp"
#include "app/commands.hpp"
#include "app/problems.hpp"

#include "core/case_file.hpp"
#include "core/interrupt.hpp"
#include "core/run_record.hpp"

#include <fmt/format.h>
#include <mpi.h>

#include <chrono>
#include <iostream>
#include <memory>
#include <thread>

namespace fsilab::app {

namespace fs = std::filesystem;

namespace {

// The named options are shorthands for --set; they come first so that an explicit --set wins.
std::vector<Override> collect_overrides(const RunOptions& o) {
  std::vector<Override> overrides;
  const auto add = [&](const char* option, const char* key, const std::string& value) {
    if (!value.empty()) overrides.push_back({key, value, fmt::format("{} {}", option, value)});
  };
  add("--strategy", "strategy", o.strategy);
  add("--level", "geometry.level", o.level);
  add("--dt", "time.dt", o.dt);
  add("--end", "time.end", o.end);
  add("-o", "output.directory", o.output);
  for (const std::string& s : o.sets) overrides.push_back(parse_override(s));
  return overrides;
}

// A case that does not load has no output directory of its own: -o if given, else where its
// default would have been (out/<file name>).
int record_bad_input(const RunOptions& o, const std::string& message) {
  report_error(message);
  const fs::path dir = !o.output.empty() ? fs::path(o.output) : fs::path("out") / fs::path(o.case_name).stem();
  try {
    RunRecord record(MPI_COMM_WORLD, dir);
    record.set_case(o.case_name, o.strategy, nullptr);
    record.fail(message);
  } catch (const std::exception& e) {
    report_error(e.what());
  }
  return exit_failed;
}

// After an error, whether every rank has hit one too (the usual case: the same bad input, the
// same exception after a collective). Waits at most `seconds`, on a communicator of its own so
// that it cannot be matched with a collective the other ranks are still in.
bool all_ranks_failed(MPI_Comm failure_comm, double seconds) {
  MPI_Request request;
  MPI_Ibarrier(failure_comm, &request);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  int done = 0;
  while (MPI_Test(&request, &done, MPI_STATUS_IGNORE) == MPI_SUCCESS && !done &&
         std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  return done != 0;
}

// The command that goes on from the checkpoint of an interrupted run: this one's, with the
// restart key set last so that it wins over any earlier --set of it.
std::string resume_command(const RunOptions& o, int ranks, const Interrupted& e) {
  std::string command = ranks > 1 ? fmt::format("mpirun -np {} ", ranks) : "";
  command += shell_word(o.program) + " run " + shell_word(o.case_name);
  const auto add = [&](const char* option, const std::string& value) {
    if (!value.empty()) command += fmt::format(" {} {}", option, shell_word(value));
  };
  add("--strategy", o.strategy);
  add("--level", o.level);
  add("--dt", o.dt);
  add("--end", o.end);
  add("-o", o.output);
  for (const std::string& s : o.sets) add("--set", s);
  add("--set", e.restart_key() + "=" + e.checkpoint());
  return command;
}

// Ends the record of a run that stopped (interrupted, diverged); false when its summary
// cannot be written (a full disk), which is reported: the run then ends as failed.
bool ended(RunRecord& record, RunStatus status, const std::string& reason) {
  try {
    record.finish(status, reason);
    return true;
  } catch (const std::exception& e) {
    report_error(e.what());
    return false;
  }
}

int exit_code(RunStatus status) {
  switch (status) {
    case RunStatus::completed:
      return exit_completed;
    case RunStatus::diverged:
      return exit_diverged;
    case RunStatus::interrupted:  // run_case answers 128 + the signal
    case RunStatus::failed:
      break;
  }
  return exit_failed;
}

}  // namespace

CLI::App* add_run_command(CLI::App& app, RunOptions& o) {
  CLI::App* run =
      app.add_subcommand("run", "run a case (a YAML file or a built-in case name); without one, the quick comparison");
  run->add_option("case", o.case_name,
                  "case file, or built-in case name (see 'fsilab cases'). Left out: the quick "
                  "comparison, Turek-Hron FSI1 on the coarse level-0 mesh under the unified "
                  "solver and Aitken coupling (about a minute on two cores; a table and a chart in "
                  "out/quick-compare). The options below then change it: --strategy a,b, "
                  "--level, --dt, --end (default 12), --set, -o");
  run->add_option("--strategy", o.strategy, "unified, explicit, constant, aitken, iqn-ils or anderson (sets strategy)")
      ->type_name("NAME");
  run->add_option("--level", o.level, "mesh level (sets geometry.level)")->type_name("N");
  run->add_option("--dt", o.dt, "time step (sets time.dt)")->type_name("K");
  run->add_option("--end", o.end, "end time (sets time.end)")->type_name("T");
  run->add_option("--set", o.sets, "set any key of the case, e.g. --set fem.degree=2 (repeatable)")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);  // one value per --set, so a case name after it stays the case
  run->add_option("-o,--output", o.output, "output directory (sets output.directory)")->type_name("DIR");
  return run;
}

int run_case(const RunOptions& o) {
  const MPI_Comm comm = MPI_COMM_WORLD;
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);

  CaseFile case_file;
  try {
    const std::vector<Override> overrides = collect_overrides(o);
    case_file = load_case(find_case(o.case_name, cases_directory()), overrides);
  } catch (const CaseError& e) {
    return record_bad_input(o, e.what());
  }
  const nlohmann::json& settings = case_file.settings;
  const std::string name = settings.at("name");
  const fs::path output = settings.at("output").at("directory").get<std::string>();

  // Only rank 0 creates the directory, so all ranks must hear whether it could.
  std::unique_ptr<RunRecord> record;
  std::string error;
  try {
    record = std::make_unique<RunRecord>(comm, output);
  } catch (const std::exception& e) {
    error = e.what();
  }
  int ok = error.empty() ? 1 : 0, all_ok = 0;
  MPI_Allreduce(&ok, &all_ok, 1, MPI_INT, MPI_MIN, comm);
  if (!all_ok) {
    report_error(error);
    return exit_failed;
  }
  record->set_case(name, settings.at("strategy"), settings);
  MPI_Comm failure_comm;
  MPI_Comm_dup(comm, &failure_comm);

  try {
    const std::string problem = settings.at("problem");
    const auto& registry = problems();
    const auto solver = registry.find(problem);
    if (solver == registry.end()) throw std::runtime_error("problem '" + problem + "' has no solver in this build");
    if (rank == 0)
      std::cout << fmt::format("fsilab: {} ({}) on {} rank{}, output in {}\n", name, case_file.file.string(), size,
                               size == 1 ? "" : "s", output.string())
                << std::flush;
    solver->second(case_file, *record);
    record->finish(RunStatus::completed);  // unless the problem ended the record itself
  } catch (const Interrupted& e) {
    MPI_Comm_free(&failure_comm);
    const std::string command = resume_command(o, size, e);
    record->set_resume(e.checkpoint(), command);
    if (!ended(*record, RunStatus::interrupted, e.what())) return exit_failed;
    if (rank == 0)
      std::cerr << "fsilab: interrupted: " << e.what() << "\nfsilab: resume with: " << command << std::endl;
    return 128 + e.signal();
  } catch (const Diverged& e) {
    MPI_Comm_free(&failure_comm);
    if (!ended(*record, RunStatus::diverged, e.what())) return exit_failed;
    if (rank == 0) std::cerr << "fsilab: diverged: " << e.what() << std::endl;
    return exit_diverged;
  } catch (const std::exception& e) {
    if (rank == 0) std::cerr << "fsilab: error: " << e.what() << std::endl;
    try {
      record->fail(e.what());
    } catch (const std::exception& summary) {  // a full disk: the summary there before stays
      std::cerr << "fsilab: error: " << summary.what() << std::endl;
    }
    if (size > 1 && !all_ranks_failed(failure_comm, 10.0)) {
      // The other ranks wait in a collective this rank will never join: end them all.
      if (rank != 0) std::cerr << fmt::format("fsilab: error (rank {}): {}", rank, e.what()) << std::endl;
      MPI_Abort(comm, exit_failed);
    }
    MPI_Comm_free(&failure_comm);
    return exit_failed;
  }
  MPI_Comm_free(&failure_comm);
  if (rank == 0)
    std::cout << fmt::format("fsilab: {}; summary in {}\n", to_string(record->status()),
                             (output / "summary.json").string());
  return exit_code(record->status());
}

}  // namespace fsilab::app
