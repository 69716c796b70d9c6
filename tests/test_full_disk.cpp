// A disk that fills up at a later write (issue 22): the run stops at the write that fails with
// an error naming the file, exits 1, and leaves nothing that looks like a complete result:
// summary.json says "failed" and why, history.csv holds the complete rows before the failure
// and no half row, and a checkpoint that could not be written neither takes the checkpoint's
// name nor stays behind as a .partial file.
// The full disk is a file-size limit (RLIMIT_FSIZE, set with prlimit on the running process),
// with SIGXFSZ ignored, so that the write(2) or fallocate(2) that would pass it fails with
// EFBIG ("File too large") where a full disk's fails with ENOSPC: the same failing call, no
// root, no mount, nothing outside the test's directory. Every file meets the same limit, so
// one limit picks the write that fails first: the history (a few hundred bytes a row), the
// field output, or the checkpoint (the largest file). The small summary.json stays under every
// limit used here.
// Runs the fsilab binary (FSILAB_BINARY), so CMake builds it first.
#include "core/run_record.hpp"
#include "support/fsi1_coarse.hpp"
#include "support/interrupted_run.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace fs = std::filesystem;
using namespace fsilab::test;

namespace {

/// FSI1 level 0 under the unified solver, 100 steps; standard output is not kept (it is not a
/// file the limit applies to), standard error is.
std::string fsi1_run(const fs::path& dir, const std::string& extra) {
  return launcher(1) + FSILAB_BINARY +
         fmt::format(
             " run turek-hron/fsi1 {} --level 0 --strategy unified --dt 0.1 --end 10 "
             "--set output.checkpoint_minutes=0 {} -o {}",
             fsi1_coarse_march_sets(), extra, dir.string()) +
         " > /dev/null 2> " + dir.string() + ".err";
}

/// Runs `command` (its process `exec`s the run) and, once the run has started (its provisional
/// summary is written, MPI is up: MPI's start-up writes shared-memory files the limit would
/// fail), limits every file it writes to `bytes`; returns its exit status.
int run_with_file_size_limit(const std::string& command, const fs::path& dir, rlim_t bytes) {
  const pid_t pid = fork();
  if (pid == 0) {
    std::signal(SIGXFSZ, SIG_IGN);  // inherited through exec: the write fails instead
    execl("/bin/sh", "sh", "-c", ("exec " + command).c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  bool ended = false;
  while (!fs::exists(dir / "summary.json") && !(ended = waitpid(pid, &status, WNOHANG) == pid))
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  const rlimit limit{bytes, bytes};
  EXPECT_TRUE(ended || prlimit(pid, RLIMIT_FSIZE, &limit, nullptr) == 0) << std::strerror(errno);
  if (!ended) waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

std::string text_of(const fs::path& file) {
  std::ifstream in(file);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

/// Every row of history.csv complete: as many cells as the header, the file ending in a newline.
void expect_whole_rows(const fs::path& history) {
  const std::string text = text_of(history);
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\n');
  std::stringstream lines(text);
  std::string line;
  std::getline(lines, line);
  const auto cells = [](const std::string& l) { return std::count(l.begin(), l.end(), ',') + 1; };
  const long columns = cells(line);
  for (long row = 1; std::getline(lines, line); ++row) EXPECT_EQ(cells(line), columns) << "row " << row;
}

/// The run stopped failing at a write of `file`: exit 1, the message on standard error and in
/// summary.json, nothing that says completed.
void expect_failed_writing(const fs::path& dir, const std::string& file, int exit) {
  EXPECT_EQ(exit, 1) << text_of(dir.string() + ".err");
  const std::string err = text_of(dir.string() + ".err");
  std::printf("  %s", err.c_str());
  EXPECT_NE(err.find((dir / file).string()), std::string::npos) << err;
  EXPECT_NE(err.find("File too large"), std::string::npos) << err;
  const nlohmann::json summary = read_json(dir / "summary.json");
  EXPECT_EQ(summary.at("status"), "failed");
  EXPECT_NE(summary.at("reason").get<std::string>().find((dir / file).string()), std::string::npos)
      << summary.at("reason");
  expect_whole_rows(dir / "history.csv");
}

}  // namespace

TEST(FullDisk, AtAHistoryRow) {
  const fs::path dir = scratch("history");
  const int exit = run_with_file_size_limit(fsi1_run(dir, "--set output.fields=false"), dir, 10 * 1024);
  expect_failed_writing(dir, "history.csv", exit);
  const long kept = rows(dir / "history.csv");
  EXPECT_GT(kept, 5);
  EXPECT_LT(kept, 100);
  EXPECT_NE(
      read_json(dir / "summary.json").at("reason").get<std::string>().find(fmt::format("the row of step {}", kept + 1)),
      std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "checkpoint.h5"));
}

TEST(FullDisk, AtAFieldOutput) {
  const fs::path dir = scratch("fields");
  const int exit = run_with_file_size_limit(fsi1_run(dir, "--set output.fields=true"), dir, 600 * 1024);
  expect_failed_writing(dir, "fields.h5", exit);
  EXPECT_GT(rows(dir / "history.csv"), 0);
  EXPECT_LT(rows(dir / "history.csv"), 100);
  EXPECT_FALSE(fs::exists(dir / "checkpoint.h5"));
}

TEST(FullDisk, AtACheckpoint) {
  const fs::path dir = scratch("checkpoint");
  const int exit = run_with_file_size_limit(
      fsi1_run(dir, "--set output.fields=false --set unified.checkpoint_interval=5"), dir, 256 * 1024);
  expect_failed_writing(dir, "checkpoint.h5.partial", exit);
  EXPECT_EQ(rows(dir / "history.csv"), 5);
  EXPECT_FALSE(fs::exists(dir / "checkpoint.h5"));
  EXPECT_FALSE(fs::exists(dir / "checkpoint.h5.partial"));
}
