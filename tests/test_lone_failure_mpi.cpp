// An exception thrown by one rank alone (core/lone_failure.hpp): the job ends, with the rank,
// step and cause on standard error, instead of hanging; a failure every rank shares (on 2
// ranks, the _np2 entry) returns to be rethrown as before. The lone failure runs in a child job
// on 2 ranks (this executable again, its disabled case), started from the 1-rank entry, since
// MPI_Abort ends every process of the job it is called in.
#include "core/lone_failure.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <stdexcept>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

namespace {

std::string self() {
  std::array<char, 4096> path{};
  const ssize_t n = readlink("/proc/self/exe", path.data(), path.size() - 1);
  return n > 0 ? std::string(path.data(), static_cast<std::size_t>(n)) : std::string();
}

}  // namespace

TEST(LoneFailure, AFailureOfOneRankAloneEndsTheJobWithItsCause) {
  int size = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  if (size > 1) GTEST_SKIP() << "the 1-rank entry starts the child job";
  // A clean environment: this process is an MPI singleton (see support/interrupted_run.hpp).
  const std::string command = fmt::format(
      "env -i PATH=/usr/bin:/bin HOME=/root timeout 120 {} --allow-run-as-root --oversubscribe -np 2 {} "
      "--gtest_also_run_disabled_tests --gtest_filter=LoneFailure.DISABLED_RankOneFailsAlone 2>&1",
      MPIEXEC, self());
  const auto start = std::chrono::steady_clock::now();
  FILE* pipe = popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string output;
  for (std::array<char, 512> buffer{}; fgets(buffer.data(), buffer.size(), pipe);) output += buffer.data();
  const int status = pclose(pipe);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_TRUE(WIFEXITED(status)) << output;
  EXPECT_NE(WEXITSTATUS(status), 0) << output;
  EXPECT_NE(WEXITSTATUS(status), 124) << "the job hung until the timeout:\n" << output;
  EXPECT_NE(output.find("rank 1 of 2 failed alone in step 7 (t = 0.35): the solver's own error"), std::string::npos)
      << output;
  EXPECT_LT(seconds, 60.0);
}

// The child: rank 1 fails alone while rank 0 goes on to its next collective.
TEST(LoneFailure, DISABLED_RankOneFailsAlone) {
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank == 1)
    fsilab::agree_on_failure_or_abort(std::runtime_error("the solver's own error"), 7, 0.35, MPI_COMM_WORLD, 1.0);
  MPI_Barrier(MPI_COMM_WORLD);
  ADD_FAILURE() << "the job was not aborted";
}

TEST(LoneFailure, AFailureEveryRankSharesReturnsToBeRethrown) {
  const std::runtime_error e("everyone's");
  fsilab::agree_on_failure_or_abort(e, 3, 0.1, MPI_COMM_WORLD, 30.0);
  SUCCEED();
}
