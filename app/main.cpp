// fsilab: run FSI cases and the verification problems from case files (see `fsilab --help`).
#include "app/commands.hpp"

#include <Tpetra_Core.hpp>

#include <cstring>
#include <functional>
#include <utility>
#include <vector>

namespace {

// Kokkos answers --help with a page of its own options; the user asked for fsilab's.
std::vector<char*> without_help(int argc, char** argv) {
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i)
    if (std::strcmp(argv[i], "--help") != 0 && std::strcmp(argv[i], "-h") != 0) args.push_back(argv[i]);
  args.push_back(nullptr);
  return args;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<char*> mpi_args = without_help(argc, argv);
  int mpi_argc = static_cast<int>(mpi_args.size()) - 1;
  char** mpi_argv = mpi_args.data();
  Tpetra::ScopeGuard mpi(&mpi_argc, &mpi_argv);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  using namespace fsilab::app;

  CLI::App app{"fsilab: monolithic and partitioned fluid-structure interaction, side by side"};
  app.require_subcommand(1);
  RunOptions run_options;
  run_options.program = argv[0];
  CLI::App* run = add_run_command(app, run_options);
  CLI::App* cases = add_cases_command(app);
  CLI::App* keys = add_keys_command(app);
  CLI::App* compare = add_compare_command(app);
  CLI::App* restat = add_restat_command(app);

  if (argc == 1) {
    report_error("expected a command: run, cases or keys (see 'fsilab --help')");
    return exit_failed;
  }
  // CLI11 would call an unknown command a missing one; name it instead.
  const std::function<bool(const CLI::App*)> named = [&](const CLI::App* command) {
    return command->check_name(argv[1]);
  };
  if (argv[1][0] != '-' && std::as_const(app).get_subcommands(named).empty()) {
    report_error(std::string("unknown command '") + argv[1] + "': expected run, cases or keys " +
                 "(see 'fsilab --help')");
    return exit_failed;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success))  // --help
      return rank == 0 ? app.exit(e) : exit_completed;
    report_error(std::string(e.what()) + " (see 'fsilab --help')");
    return exit_failed;
  }
  if (*run) return run_options.case_name.empty() ? run_quick_comparison(run_options) : run_case(run_options);
  if (*cases) return list_builtin_cases();
  if (*keys) return list_case_keys();
  if (*compare) return run_compare();
  if (*restat) return restat_run();
  return exit_failed;
}
