#include "app/child_process.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>
#include <cstring>

extern char** environ;

namespace fsilab::app {

namespace fs = std::filesystem;

namespace {

// This process is an MPI singleton, and Open MPI put its runtime's address and this process's
// name (PMIX_NAMESPACE, PMIX_RANK, ...) in the environment; a child that inherited them would
// present itself to this job's runtime as this very process. Without them each run is a
// singleton of its own, as when started from a shell. What the user set for Open MPI
// (OMPI_MCA_btl..., say) is kept.
std::vector<std::string> child_environment() {
  const auto starts = [](const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; };
  std::vector<std::string> env;
  for (char** e = environ; *e != nullptr; ++e) {
    const std::string var = *e;
    if (starts(var, "PMIX_") || starts(var, "ORTE_") || starts(var, "OPAL_") ||
        (starts(var, "OMPI_") && (!starts(var, "OMPI_MCA_") || starts(var, "OMPI_MCA_ess=") ||
                                  starts(var, "OMPI_MCA_pmix=") || starts(var, "OMPI_MCA_orte_"))))
      continue;
    env.push_back(var);
  }
  return env;
}

}  // namespace

pid_t spawn(const std::vector<std::string>& argv, const fs::path& log, std::string& error) {
  static const std::vector<std::string> env_text = child_environment();
  std::vector<char*> args, env;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  for (const std::string& e : env_text) env.push_back(const_cast<char*>(e.c_str()));
  env.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (!log.empty()) {
    posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
  }
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, args[0], &actions, nullptr, args.data(), env.data());
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    error = fmt::format("cannot start {}: {}", argv[0], std::strerror(rc));
    return -1;
  }
  return pid;
}

// Waits for one pid (not any child: Open MPI's own helper process is a child of this one too).
int wait_for(pid_t pid) {
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

std::string shell_word(const std::string& a) {
  if (!a.empty() && a.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                        "0123456789_-+=.,/:@%") == std::string::npos)
    return a;
  std::string quoted = "'";
  for (const char c : a) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

}  // namespace fsilab::app
