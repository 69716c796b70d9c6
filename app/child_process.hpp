#pragma once
/// Child processes of the command line: `fsilab compare` starts its runs and the chart
/// scripts as children, with this process's MPI identity removed from their environment.

#include <sys/types.h>

#include <filesystem>
#include <string>
#include <vector>

namespace fsilab::app {

/// Starts `argv` with stdout and stderr appended to `log` (nothing redirected when log is
/// empty). Returns the child's pid, or -1 with the reason in `error`.
pid_t spawn(const std::vector<std::string>& argv, const std::filesystem::path& log, std::string& error);

/// Waits for one pid; its exit code, 128 + the signal that ended it, or -1.
int wait_for(pid_t pid);

/// An argument as a shell reads it back: quoted where it holds anything but safe characters.
std::string shell_word(const std::string& a);

}  // namespace fsilab::app
