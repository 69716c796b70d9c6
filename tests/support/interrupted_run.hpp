// A run stopped by SIGINT, SIGTERM or SIGUSR1 (to mpirun, which forwards it) finishes the step
// under way, leaves a checkpoint of it and a summary with status "interrupted" and the command
// that resumes it, and exits with 128 + the signal; running that command completes the run,
// and its history equals the uninterrupted run's bitwise in every column but the timings. Real
// signals to real processes, sent at whatever step the run has reached, on 1 and 2 ranks, for
// the unified solver and the partitioned coupling.
#pragma once
#include "support/fsi1_coarse.hpp"
#include "support/json_file.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <csignal>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

namespace fsilab::test {

namespace fs = std::filesystem;

struct Setup {
  std::string strategy, dt, end;
  int ranks;
  int signal;
  bool to_launcher = false;  ///< signal mpirun itself rather than its ranks
};

// A clean environment: this test process is an MPI singleton, whose variables would make a
// child mpirun take itself for one of its ranks.
inline std::string launcher(int ranks) {
  const std::string env = "env -i PATH=/usr/bin:/bin HOME=/root ";
  return ranks > 1 ? env + fmt::format("{} --allow-run-as-root --oversubscribe -np {} ", MPIEXEC, ranks) : env;
}

inline std::string arguments(const Setup& s, const fs::path& dir) {
  return fmt::format("run turek-hron/fsi1 --level 0 --strategy {} --dt {} --end {} --set output.fields=false {} -o {}",
                     s.strategy, s.dt, s.end, fsi1_coarse_march_sets(), dir.string());
}

inline fs::path scratch(const std::string& tag) {
  const fs::path dir = fs::path(FSILAB_TEST_OUTPUT_DIR) / tag;
  fs::remove_all(dir);
  fs::create_directories(dir.parent_path());
  return dir;
}

inline long rows(const fs::path& history) {
  std::ifstream in(history);
  long n = 0;
  for (std::string line; std::getline(in, line);) ++n;
  return n - 1;  // the header
}

/// history.csv without the timing columns, one string per row.
inline std::vector<std::string> untimed(const fs::path& history) {
  std::ifstream in(history);
  std::vector<std::string> out;
  std::vector<bool> keep;
  for (std::string line; std::getline(in, line);) {
    std::stringstream cells(line);
    std::string cell, row;
    for (std::size_t k = 0; std::getline(cells, cell, ','); ++k) {
      if (keep.size() <= k)
        keep.push_back(cell.find("seconds") == std::string::npos && cell.find("wall") == std::string::npos);
      if (keep[k]) row += cell + ",";
    }
    out.push_back(row);
  }
  return out;
}

/// Runs `resume`, which continues the cut run in `cut`, and expects it to complete with the
/// history of the uninterrupted run in `whole`, bitwise in every column but the timings.
inline void expect_resume_completes_the_whole_run(const std::string& resume, const fs::path& whole,
                                                  const fs::path& cut) {
  ASSERT_EQ(std::system((resume + " > " + cut.string() + "-resumed.log 2>&1").c_str()), 0) << resume;
  EXPECT_EQ(read_json(cut / "summary.json").at("status"), "completed");
  const auto expected = untimed(whole / "history.csv"), got = untimed(cut / "history.csv");
  ASSERT_EQ(got.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_EQ(got[i], expected[i]) << "row " << i;
}

/// Starts `command` in a process group of its own, sends `signal` to its ranks (every rank, as a
/// terminal or a batch system does) once `dir`'s history has `after` rows, and returns the
/// launcher's exit status.
inline int signalled_run(const std::string& command, int ranks, const fs::path& dir, long after, int signal,
                         std::chrono::milliseconds poll, std::chrono::seconds timeout, bool to_launcher = false) {
  const pid_t pid = fork();
  if (pid == 0) {
    setpgid(0, 0);
    execl("/bin/sh", "sh", "-c", ("exec " + command).c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  setpgid(pid, pid);
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (rows(dir / "history.csv") < after && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(poll);
  if (ranks > 1 && !to_launcher)  // the ranks themselves: mpirun answers SIGTERM with SIGKILL a second later
    std::system(fmt::format("pkill -{} -P {} -f fsilab", signal, pid).c_str());
  else kill(pid, signal);
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

/// Starts the run, signals it once it has finished `after` steps, and returns the launcher's
/// exit status.
inline int interrupted_run(const Setup& s, const fs::path& dir, long after) {
  const std::string command =
      launcher(s.ranks) + FSILAB_BINARY + " " + arguments(s, dir) + " > " + (dir.string() + ".log") + " 2>&1";
  return signalled_run(command, s.ranks, dir, after, s.signal, std::chrono::milliseconds(20),
                       std::chrono::seconds(300), s.to_launcher);
}

inline void expect_resume_equals_whole_run(const Setup& s, const std::string& tag) {
  const fs::path whole = scratch(tag + "-whole"), cut = scratch(tag + "-cut");
  ASSERT_EQ(
      std::system((launcher(s.ranks) + FSILAB_BINARY + " " + arguments(s, whole) + " > " + whole.string() + ".log 2>&1")
                      .c_str()),
      0);
  const long total = rows(whole / "history.csv");
  const int status = interrupted_run(s, cut, 3);
  EXPECT_EQ(status, 128 + s.signal) << "see " << cut << ".log";

  const nlohmann::json summary = read_json(cut / "summary.json");
  ASSERT_EQ(summary.at("status"), "interrupted") << summary.dump(1);
  const long stopped = rows(cut / "history.csv");
  EXPECT_GE(stopped, 3);
  EXPECT_LT(stopped, total) << "the run ended before the signal reached it: lengthen it";
  EXPECT_TRUE(fs::exists(summary.at("resume").at("checkpoint").get<std::string>()));
  std::string resume = summary.at("resume").at("command");
  const std::string mpirun = fmt::format("mpirun -np {} ", s.ranks);
  if (s.ranks > 1) {  // as a user types it; here as root and from a clean environment
    ASSERT_EQ(resume.rfind(mpirun, 0), 0u) << resume;
    resume = launcher(s.ranks) + resume.substr(mpirun.size());
  } else {
    resume = launcher(1) + resume;
  }
  expect_resume_completes_the_whole_run(resume, whole, cut);
}

}  // namespace fsilab::test
